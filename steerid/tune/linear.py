"""The position loop as the rig runs it, linearised: margins, peak sensitivity, stability.

The plant is the (extended) model about its sliding regime: Coulomb friction, the current
limit and the clamp drop out; viscous friction, back-EMF, the electrical lag, a centering
spring and a compliant chain stay (a chain with backlash is linearised in contact, rigid).
The drive's dead time is exact, not a Pade approximation: with tau = l T + m (0 <= m < T)
the held input reaches the plant as x[k+1] = Phi x[k] + G0 u[k-l] + G1 u[k-l-1]
(the modified z-transform, Astrom and Wittenmark, Computer-Controlled Systems, ch. 2).
The controller is the discrete PID of docs/recordings.md with the derivative filter of
tune.yaml; the loop is closed at the sample instants.

Margins follow MATLAB's ``margin``: the gain margin is the smallest gain increase that
brings the Nyquist curve onto -1 (20 log10 of 1/|L| where L crosses the negative real axis
with |L| < 1); the phase margin is the angular distance of L from -1 at every gain
crossover, the smallest reported; Ms = max |1 / (1 + L)|. Stability is read from the
closed loop's eigenvalues, not from the margins.

Examples
--------
>>> import numpy as np
>>> p = plant_from_matrices(np.array([[0.0, 1.0], [0.0, -1.0]]), np.array([0.0, 10.0]), 0.0, 0.05)
>>> m = analyse(p, (1.0, 0.0, 0.1))
>>> m.stable, round(m.phase_margin_deg), round(m.gain_margin_dB, 1)
(True, 30, 28.1)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import expm

from ..core.plant import ext_params
from ..models.layout import MODE_COMPLIANCE, X_A, X_BL, X_BM, X_C, X_DBN, X_DC, X_JL, X_JM, X_K, X_KC, X_MODE, X_TAUE
from ..models.params import Model

N_FREQ = 1500


@dataclass(frozen=True, eq=False)
class LinearPlant:
    """A sampled plant from the held controller output (V) to the measured motor angle (rad)."""

    Phi: np.ndarray
    G0: np.ndarray
    G1: np.ndarray
    C: np.ndarray
    lag: int  # whole samples of dead time, l
    T: float  # controller period
    w: np.ndarray  # frequency grid (rad/s), up to the Nyquist frequency
    P: np.ndarray  # frequency response on the grid
    _bases: dict = field(default_factory=dict, repr=False)

    def loop_bases(self, tf: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(P, I P, D P) on the grid, I and D the discrete PID's integral and (filtered) derivative, so that
        the loop gain of kp, ki, kd is kp P + ki I P + kd D P."""
        key = float(tf)
        if key not in self._bases:
            integ, deriv = pid_terms(self.T, self.w, tf)
            self._bases[key] = (self.P, integ * self.P, deriv * self.P)
        return self._bases[key]

    def loop_matrix_terms(self, tf: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(M0, Mp, Mi, Md): the loop's state matrix is M0 + kp Mp + ki Mi + kd Md (it is affine in the
        gains), so a stability check per gains is a sum and the eigenvalues."""
        key = ("M", float(tf))
        if key not in self._bases:
            M0 = _loop_matrix(self, (0.0, 0.0, 0.0), tf)
            self._bases[key] = (
                M0,
                *(_loop_matrix(self, g, tf) - M0 for g in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))),
            )
        return self._bases[key]


@dataclass(frozen=True)
class LoopMargins:
    """A sampled loop's margins and stability.

    Attributes
    ----------
    gain_margin_dB : float
        Gain margin (dB; inf when the phase never crosses -180 deg).
    phase_margin_deg : float
        Phase margin (deg).
    peak_sensitivity : float
        Ms, the peak of |1 / (1 + L)|.
    crossover_rad_per_s : float
        Gain crossover (rad/s).
    stable : bool
        Whether the closed loop is stable (its eigenvalues).
    """

    gain_margin_dB: float
    phase_margin_deg: float
    peak_sensitivity: float
    crossover_rad_per_s: float
    stable: bool

    def to_dict(self) -> dict:
        """The margins as pid.yaml writes them."""
        return {
            "gain_margin_dB": self.gain_margin_dB,
            "phase_margin_deg": self.phase_margin_deg,
            "peak_sensitivity": self.peak_sensitivity,
            "crossover_rad_per_s": self.crossover_rad_per_s,
            "stable": self.stable,
        }


def continuous_plant(model: Model) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C) of ``model`` linearised about its sliding regime: u (V or effort) -> motor angle."""
    E, _ = ext_params(model, model.motor is None)
    a, c, taue, k = E[X_A], E[X_C], E[X_TAUE], E[X_K]
    bl = E[X_BL] + min(E[X_DBN], 0.0)  # direction-dependent viscous friction: the lighter one
    if E[X_MODE] == MODE_COMPLIANCE:  # compliance: two bodies, states th_m, w_m, th_l, w_l
        Jm, Jl, kc, dc = E[X_JM], E[X_JL], E[X_KC], E[X_DC]
        A = np.array(
            [
                [0, 1, 0, 0],
                [-kc / Jm, -(E[X_BM] + dc) / Jm, kc / Jm, dc / Jm],
                [0, 0, 0, 1],
                [kc / Jl, dc / Jl, -(kc + k) / Jl, -(bl + dc) / Jl],
            ],
            float,
        )
        Jd = Jm
    else:  # one rigid body (backlash linearised in contact)
        Jd = E[X_JM] + E[X_JL]
        A = np.array([[0, 1], [-k / Jd, -(E[X_BM] + bl) / Jd]], float)
    n = A.shape[0]  # the drive acts on the motor body: row 1 is its acceleration
    if taue > 0.0:  # lagged drive torque T as a state: taue T' = a u - c w - T
        A = np.pad(A, ((0, 1), (0, 1)))
        A[1, n] = 1.0 / Jd
        A[n, 1] = -c / taue
        A[n, n] = -1.0 / taue
        B = np.zeros(n + 1)
        B[n] = a / taue
    else:
        A[1, 1] -= c / Jd
        B = np.zeros(n)
        B[1] = a / Jd
    C = np.zeros(A.shape[0])
    C[0] = 1.0
    return A, B, C


def _hold(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(e^{A h}, integral_0^h e^{A s} ds B)."""
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n] = A, B
    X = expm(M * h)
    return X[:n, :n], X[:n, n]


def plant_from_matrices(
    A: np.ndarray, B: np.ndarray, delay: float, T: float, C: np.ndarray | None = None
) -> LinearPlant:
    """The sampled plant of x' = A x + B u(t - delay), y = C x (default: the first state), input held over T."""
    if not (T > 0 and math.isfinite(T)):
        raise ValueError(f"T: the controller period must be positive, not {T!r}")
    if not (delay >= 0 and math.isfinite(delay)):
        raise ValueError(f"delay: must be a non-negative number of seconds, not {delay!r}")
    A, B = np.asarray(A, float), np.asarray(B, float)
    C = np.eye(A.shape[0])[0] if C is None else np.asarray(C, float)
    lag = int(math.floor(delay / T + 1e-9))
    m = max(delay - lag * T, 0.0)
    Phi, _ = _hold(A, B, T)
    Em, G0 = _hold(A, B, T - m)  # the input of this period acts over its last T - m
    Pm, Im = _hold(A, B, m)
    G1 = Em @ Im  # the previous period's input acts over the first m
    w = np.logspace(math.log10(1e-3 * math.pi / T), math.log10(math.pi / T * 0.9995), N_FREQ)
    z = np.exp(1j * w * T)
    eye = np.eye(A.shape[0])
    X = np.linalg.solve(z[:, None, None] * eye - Phi, np.stack([G0, G1], axis=1)[None, :, :] + 0j)
    resp = C @ X  # (n_freq, 2)
    P = (resp[:, 0] + resp[:, 1] / z) * z ** (-lag)
    return LinearPlant(Phi, G0, G1, C, lag, float(T), w, P)


def linear_plant(model: Model, T: float, extra_delay: float = 0.0) -> LinearPlant:
    """The sampled, linearised loop plant of ``model`` at controller period ``T``."""
    A, B, C = continuous_plant(model)
    _, delay = ext_params(model, model.motor is None)
    return plant_from_matrices(A, B, delay + extra_delay, T, C)


def to_control(model: Model, pade_order: int = 3):
    """The linearised loaded plant as a python-control StateSpace: input u (V, or the effort), output the motor
    angle (rad; m on a linear axis), continuous time.

    Parameters
    ----------
    model : Model
        Linearised about its sliding regime (module docstring: Coulomb friction, the current limit and the
        clamp drop out).
    pade_order : int
        The order of the Pade approximant of the drive's dead time (python-control has no exact delay);
        steerid's own margins use the exact sampled delay instead.

    Returns
    -------
    control.StateSpace
        States: motor angle and speed (then the load's angle and speed for a compliant chain, then the drive
        torque where it lags), then the approximant's.

    Raises
    ------
    InputError
        When python-control is not installed (``pip install 'steerid[control]'``).

    Examples
    --------
    >>> from steerid.io.models import read_model
    >>> P = to_control(read_model("configs/example-model.yaml"))
    >>> P.nstates, P.ninputs, P.noutputs
    (2, 1, 1)
    """
    try:
        import control
    except ImportError:
        from ..errors import InputError

        raise InputError("to_control needs python-control: pip install 'steerid[control]'") from None
    if int(pade_order) < 1:
        raise ValueError(f"pade_order: at least 1, not {pade_order!r}")
    A, B, C = continuous_plant(model)
    unit = "m" if model.axis == "linear" else "rad"
    P = control.ss(A, B[:, None], C[None, :], np.zeros((1, 1)), inputs=["u"], outputs=[f"motor angle ({unit})"])
    _, delay = ext_params(model, model.motor is None)
    if delay > 0.0:
        num, den = control.pade(delay, int(pade_order))
        P = control.series(control.tf2ss(control.tf(num, den)), P)
    return P


def pid_matrices(gains, T: float, tf: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(Ac, Bc, Cc, Dc) of the discrete PID from e to u; states (integral before, e before, filtered d before)."""
    kp, ki, kd = (abs(float(g)) for g in gains)
    al = tf / (tf + T) if tf > 0 else 0.0
    g = (1.0 - al) / T
    Ac = np.array([[1.0, 0, 0], [0, 0, 0], [0, -g, al]])
    Bc = np.array([T, 1.0, g])
    Cc = np.array([ki, -kd * g, kd * al])
    return Ac, Bc, Cc, kp + ki * T + kd * g


def pid_terms(T: float, w: np.ndarray, tf: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(I, D) on e^{j w T}: the discrete PID's integral T / (1 - z^-1) and its derivative through the filter
    of time constant ``tf``, so that C = kp + ki I + kd D."""
    zi = np.exp(-1j * w * T)
    al = tf / (tf + T) if tf > 0 else 0.0
    return T / (1 - zi), (1 - al) * (1 - zi) / (T * (1 - al * zi))


def pid_response(gains, T: float, w: np.ndarray, tf: float = 0.0) -> np.ndarray:
    """C(e^{j w T}) of the discrete PID."""
    kp, ki, kd = (abs(float(g)) for g in gains)
    integ, deriv = pid_terms(T, w, tf)
    return kp + ki * integ + kd * deriv


def closed_loop_matrix(p: LinearPlant, gains, tf: float = 0.0) -> np.ndarray:
    """The loop's state matrix: plant, the input's delay line u[k-1..k-l-1], the PID's states (without the
    integral's when ``ki`` is 0: unobserved, not a mode)."""
    kp, ki, kd = (abs(float(g)) for g in gains)
    M0, Mp, Mi, Md = p.loop_matrix_terms(tf)
    M = M0 + kp * Mp + ki * Mi + kd * Md
    if ki == 0.0:
        keep = np.arange(M.shape[0]) != M.shape[0] - 3
        M = M[np.ix_(keep, keep)]
    return M


def _loop_matrix(p: LinearPlant, gains, tf: float) -> np.ndarray:
    """:func:`closed_loop_matrix` built from its blocks, the integral's state always kept."""
    n, lag = p.Phi.shape[0], p.lag
    nb = lag + 1
    Ac, Bc, Cc, Dc = pid_matrices(gains, p.T, tf)
    N = n + nb + 3
    M = np.zeros((N, N))
    # u[k] = Cc xc - Dc C x
    u_x = -Dc * p.C
    M[:n, :n] = p.Phi
    if lag == 0:
        M[:n, :n] += np.outer(p.G0, u_x)
        M[:n, n + nb :] += np.outer(p.G0, Cc)
    else:
        M[:n, n + lag - 1] += p.G0
    M[:n, n + lag] += p.G1
    M[n, :n] = u_x  # delay line: b1+ = u[k], bj+ = b(j-1)
    M[n, n + nb :] = Cc
    for j in range(1, nb):
        M[n + j, n + j - 1] = 1.0
    M[n + nb :, :n] = -np.outer(Bc, p.C)
    M[n + nb :, n + nb :] = Ac
    return M


def is_stable(p: LinearPlant, gains, tf: float = 0.0) -> bool:
    """Whether the loop of ``gains`` around ``p`` is stable (its eigenvalues; :func:`analyse` without margins)."""
    return are_stable((p,), gains, tf)[0]


def are_stable(plants, gains, tf: float = 0.0) -> list[bool]:
    """:func:`is_stable` for each of ``plants``, the loops of one size in one eigenvalue call."""
    mats = [closed_loop_matrix(p, gains, tf) for p in plants]
    out = [False] * len(mats)
    for size in {m.shape[0] for m in mats}:
        idx = [i for i, m in enumerate(mats) if m.shape[0] == size]
        radius = np.max(np.abs(np.linalg.eigvals(np.stack([mats[i] for i in idx]))), axis=1)
        for i, r in zip(idx, radius):
            out[i] = bool(r < 1.0 - 1e-9)
    return out


def analyse(p: LinearPlant, gains, tf: float = 0.0) -> LoopMargins:
    """Margins, Ms and stability of the loop of ``gains`` around ``p``."""
    kp, ki, kd = (abs(float(g)) for g in gains)
    P, IP, DP = p.loop_bases(tf)
    L = kp * P + ki * IP + kd * DP
    stable = is_stable(p, gains, tf)
    ms = float(np.max(np.abs(1.0 / (1.0 + L))))
    mag = np.abs(L)
    # gain crossovers: the phase margin is L's angular distance from -1 there
    ic = np.flatnonzero((mag[:-1] - 1.0) * (mag[1:] - 1.0) <= 0.0)
    pm, wc = math.inf, math.nan
    for k in ic:
        f = (1.0 - mag[k]) / (mag[k + 1] - mag[k]) if mag[k + 1] != mag[k] else 0.0
        Lc = L[k] + f * (L[k + 1] - L[k])
        d = 180.0 - abs(math.degrees(math.atan2(Lc.imag, Lc.real)))
        if d < pm:
            pm, wc = d, float(p.w[k] + f * (p.w[k + 1] - p.w[k]))
    # crossings of the negative real axis inside the unit circle: the gain margin
    im = L.imag
    ix = np.flatnonzero((im[:-1] * im[1:] <= 0.0) & (im[:-1] != im[1:]))
    gm = math.inf
    for k in ix:
        f = im[k] / (im[k] - im[k + 1])
        re = L[k].real + f * (L[k + 1].real - L[k].real)
        if -1.0 < re < 0.0:
            gm = min(gm, -20.0 * math.log10(-re))
    return LoopMargins(float(gm), float(pm), ms, wc, stable)
