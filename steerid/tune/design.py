"""A classical reference design beside the optimised gains: SIMC PID (Skogestad 2003).

The linearised plant (:mod:`.linear`) is read as an integrating process with lag,
g(s) = k' e^{-theta s} / (s (tau2 s + 1)), k' = a / B and tau2 = J / B (a the drive's torque
per volt, B the viscous friction with back-EMF, J the inertia on the motor shaft), with the
effective delay theta = dead time + T/2 (the hold) + the electrical lag + the derivative
filter. SIMC's series PID (Skogestad, J. Process Control 13 (2003) 291, table 1) is
Kc = 1 / (k' (tau_c + theta)), tau_I = 4 (tau_c + theta), tau_D = tau2; where tau2 exceeds
8 (tau_c + theta) the process is taken as double integrating, k'' = k'/tau2:
Kc = 1 / (4 k'' (tau_c + theta)^2), tau_I = tau_D = 4 (tau_c + theta). The closed-loop time
constant tau_c starts at SIMC's tight setting theta and grows by 20 % until the design meets the
margin constraints on the sampled loop, so it is SIMC at the same margins as the search.
Parallel gains: kp = Kc (1 + tau_D / tau_I), ki = Kc / tau_I, kd = Kc tau_D.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.plant import ext_params
from ..models.params import Model
from ..models.layout import X_A, X_BL, X_BM, X_C, X_JL, X_JM, X_TAUE
from .linear import LinearPlant, LoopMargins, analyse


@dataclass(frozen=True)
class Design:
    """A rule-based PID design (SIMC) with its margins.

    Attributes
    ----------
    gains : tuple[float, float, float]
        (kp, ki, kd).
    tau_c : float
        The closed-loop time constant asked (s).
    theta : float
        The effective dead time (s).
    margins : LoopMargins
        Its margins on the model.
    meets : bool
        The margins meet the constraints.
    rule : str
        Which rule.
    """

    gains: tuple[float, float, float]
    tau_c: float
    theta: float
    margins: LoopMargins
    meets: bool  # the margins meet the constraints
    rule: str


def simc(model: Model, plant: LinearPlant, d_filter: float, limits, steps: int = 40) -> Design:
    """SIMC gains for ``model`` sampled as ``plant``; ``limits`` = (gain margin dB, phase margin deg, Ms)."""
    E, delay = ext_params(model, model.motor is None)
    J = E[X_JM] + E[X_JL]  # the rigid equivalent: one body, the drive's damping included
    damp = (E[X_BM] + E[X_BL] + E[X_C]) / J  # 1 / tau2
    a_over_J = E[X_A] / J  # k' / tau2
    theta = delay + 0.5 * plant.T + E[X_TAUE] + d_filter
    gm_min, pm_min, ms_max = limits
    tau_c = theta
    best = None
    for _ in range(steps):
        h = tau_c + theta
        if damp <= 0 or 1.0 / damp > 8 * h:  # double integrating: k'' = a / J
            Kc, ti, td = 1.0 / (4 * a_over_J * h * h), 4 * h, 4 * h
            rule = "SIMC, double integrating process"
        else:
            kprime, tau2 = a_over_J / damp, 1.0 / damp
            Kc, ti, td = 1.0 / (kprime * h), 4 * h, tau2
            rule = "SIMC, integrating process with lag"
        g = (Kc * (1 + td / ti), Kc / ti, Kc * td)
        m = analyse(plant, g, d_filter)
        meets = (
            m.stable and m.gain_margin_dB >= gm_min and m.phase_margin_deg >= pm_min and m.peak_sensitivity <= ms_max
        )
        best = Design(g, tau_c, theta, m, meets, rule)
        if meets:
            break
        tau_c *= 1.2
    return best
