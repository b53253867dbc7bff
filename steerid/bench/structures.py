"""The one-sweep bench model's structure, chosen from the data: which force loop explains G_FF.

A guidance sweep's dynamic stiffness is G_FF = F(s) [L(s) e^(-s T/2) (k (1 + s t_dc) + m_c w^2 D(s)) - m w^2]:
L the force loop from reference to motor force (its delay included), T/2 the controller's hold, D the
acceleration estimate's filter, m the moving mass, F a frame mode between stator and ground (1 without
one). The loop's structure is not known in advance; the plausible ones are fitted and compared:

- ``second-order``: w_L^2 / (s^2 + 2 zeta w_L s + w_L^2) e^(-s tau), unit static gain;
- ``second-order, gain``: the same times a static gain g (a load cell that reads high or low, a
  feed-forward gain that is not one);
- ``delay and lag``: g e^(-s tau) / (1 + s t_lag);
- ``feed-forward + PI``: (k_ff + C) P / (1 + C P), C = k_p + k_i / s, P = e^(-s tau) / (1 + s t_lag);
- ``second-order, gain + frame``: the second with F = 1 / (1 - (f / f_r)^2 + 2 j zeta_r f / f_r).

Each is fitted by bounded least squares of the complex misfit relative to k_virt, from several starts.
The structure is chosen by held-out frequency bands (four contiguous bands of the sweep's bins, each
predicted by the fit on the other three, as diagnose chooses effects on held-out experiments): the
fewest parameters within 10 % of the best held-out misfit. Its optimum compensation (the mass that
minimises the stiffness error, then the delay that minimises the phase error, on the sweep's bins)
carries two standard errors: the fit's (a parametric bootstrap of the bins by the fit's residual noise,
refitted), and the jackknife over the four band fits; the larger is stated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.optimize import minimize_scalar

from ..core.lsq import fit
from .criteria import BREAKPOINTS, HALF_WIDTH, phase_error, stiffness_error
from .model import CONTROLLER_PERIOD, K_D, T_D

BANDS = 4  # held-out frequency bands
PARSIMONY = 1.10  # a simpler structure within this factor of the best held-out misfit is chosen


@dataclass(frozen=True)
class Structure:
    """One plausible force-loop structure: its parameters (after the moving mass), their bounds, the loop
    L(theta, s) and whether a frame mode divides G_FF."""

    name: str
    params: tuple[str, ...]
    lb: tuple[float, ...]
    ub: tuple[float, ...]
    loop: Callable[[np.ndarray, np.ndarray], np.ndarray]
    frame: bool = False

    def g_ff(self, p: np.ndarray, f: np.ndarray, k: float, mass_c: float = 0.0, t_dc: float = 0.0) -> np.ndarray:
        """G_FF at ``f`` (Hz) for the parameters ``p`` = (moving mass, the loop's, the frame's)."""
        f = np.asarray(f, float)
        w = 2 * math.pi * f
        s = 1j * w
        n = len(self.params) - 1 - (2 if self.frame else 0)  # the loop's parameters
        ref = k * (1 + s * t_dc) + mass_c * w**2 * K_D / (1 + s * T_D)
        G = self.loop(p[1 : 1 + n], s) * np.exp(-s * 0.5 * CONTROLLER_PERIOD) * ref - p[0] * w**2
        if self.frame:
            fr, zr = p[1 + n], p[2 + n]
            G = G / (1 - (f / fr) ** 2 + 2j * zr * f / fr)
        return G


def _second(th, s):
    wl = 2 * math.pi * th[0]
    return wl**2 / (s**2 + 2 * th[1] * wl * s + wl**2) * np.exp(-s * th[2])


def _second_gain(th, s):
    return th[0] * _second(th[1:], s)


def _delay_lag(th, s):
    return th[0] * np.exp(-s * th[2]) / (1 + s * th[1])


def _ff_pi(th, s):
    kff, kp, ki, lag, tau = th
    P = np.exp(-s * tau) / (1 + s * lag)
    C = kp + ki / s
    return (kff + C) * P / (1 + C * P)


_LOOP2 = (("loop_frequency_Hz", 2.0, 2000.0), ("loop_damping", 0.05, 5.0), ("delay_s", 0.0, 0.1))
_GAIN = (("gain", 0.2, 5.0),)
_FRAME = (("frame_frequency_Hz", 0.5, 500.0), ("frame_damping", 0.005, 2.0))


def _make(name, spec, loop, frame=False) -> Structure:
    spec = tuple(spec) + (_FRAME if frame else ())
    return Structure(
        name,
        ("moving_mass_kg",) + tuple(n for n, _, _ in spec),
        (0.0,) + tuple(lo for _, lo, _ in spec),
        (1e4,) + tuple(hi for _, _, hi in spec),
        loop,
        frame,
    )


STRUCTURES = (
    _make("second-order", _LOOP2, _second),
    _make("delay and lag", _GAIN + (("lag_s", 0.0, 0.05), ("delay_s", 0.0, 0.1)), _delay_lag),
    _make("second-order, gain", _GAIN + _LOOP2, _second_gain),
    _make(
        "feed-forward + PI",
        (
            ("feed_forward_gain", 0.0, 5.0),
            ("kp", 0.0, 50.0),
            ("ki_per_s", 0.0, 5000.0),
            ("lag_s", 0.0, 0.05),
            ("delay_s", 0.0, 0.1),
        ),
        _ff_pi,
    ),
    _make("second-order, gain + frame", _GAIN + _LOOP2, _second_gain, frame=True),
)
SECOND_ORDER = STRUCTURES[0]  # the bench model's own loop (bench/model.py)


def starts_for(st: Structure, m0: float, lag: float) -> list[list[float]]:
    """Starting points: the mass from G_FF's omega^2 term, the phase's slope as the loop's total lag."""
    out = []
    if st.name.startswith("second-order"):
        for fl in (15.0, 40.0, 100.0, 250.0):
            tau = max(lag - 2 * 0.7 / (2 * math.pi * fl), 0.0)
            p = [m0] + ([1.0] if "gain" in st.name else []) + [fl, 0.7, tau]
            out += [p + [f_r, 0.1] for f_r in (3.0, 8.0, 30.0)] if st.frame else [p]
    elif st.name == "delay and lag":
        out = [[m0, 1.0, a * lag, (1 - a) * lag] for a in (0.2, 0.5)]
    else:
        out = [[m0, 1.0, kp, ki, 0.3 * lag, 0.7 * lag] for kp, ki in ((0.1, 5.0), (0.5, 30.0), (2.0, 200.0))]
    return out


@dataclass(frozen=True, eq=False)
class StructureFit:
    """One structure fitted to a sweep.

    Attributes
    ----------
    structure : Structure
    x : ndarray
        Its parameters (moving mass first).
    cov : ndarray
        Their covariance.
    misfit : float
        RMS |G_model - G| / k_virt over the bins.
    heldout : float
        RMS misfit of each band predicted by the fit on the other bands.
    band_x : tuple of ndarray
        The parameters fitted without each band.
    """

    structure: Structure
    x: np.ndarray
    cov: np.ndarray
    misfit: float
    heldout: float
    band_x: tuple


def _fit_one(st: Structure, f, G, k, mc, tdc, starts):
    def resid(p):
        d = (st.g_ff(p, f, k, mc, tdc) - G) / k
        return np.concatenate([d.real, d.imag])

    best = None
    for x0 in starts:
        x0 = np.clip(np.asarray(x0, float), st.lb, st.ub)
        try:
            r = fit(resid, x0, st.params, (list(st.lb), list(st.ub)), max_nfev=300)
        except Exception:  # a start the solver cannot leave (a bound crossed): the others remain
            continue
        if best is None or r.sse < best.sse:
            best = r
    return best


def start_values(f, G, k, mc=0.0) -> tuple[float, float]:
    """(mass, total lag) to start a fit from: the mass from the omega^2 term of Re G_FF, the lag from the
    phase's slope."""
    w = 2 * math.pi * f
    c = np.linalg.lstsq(np.column_stack([np.ones_like(w), w**2]), G.real, rcond=None)[0]
    m0 = float(np.clip(-(c[1] - mc * c[0] / k), 1.0, 5000.0))
    lag = float(np.clip(np.median(-np.unwrap(np.angle(G)) / w), 1e-4, 0.04))
    return m0, lag


def fit_structure(st: Structure, f, G, k, mc=0.0, tdc=0.0, starts=None) -> StructureFit | None:
    """``st`` fitted to the bins, with its held-out band misfit; None when no start converges."""
    if starts is None:
        starts = starts_for(st, *start_values(f, G, k, mc))
    full = _fit_one(st, f, G, k, mc, tdc, starts)
    if full is None:
        return None
    bands = np.array_split(np.arange(f.size), BANDS)
    held, band_x = [], []
    for b in bands:
        keep = np.setdiff1d(np.arange(f.size), b)
        r = _fit_one(st, f[keep], G[keep], k, mc, tdc, [full.x])
        x = full.x if r is None else r.x
        band_x.append(x)
        held.append(np.abs((st.g_ff(x, f[b], k, mc, tdc) - G[b]) / k) ** 2)
    misfit = float(np.sqrt(np.mean(np.abs((st.g_ff(full.x, f, k, mc, tdc) - G) / k) ** 2)))
    return StructureFit(st, full.x, full.cov, misfit, float(np.sqrt(np.mean(np.concatenate(held)))), tuple(band_x))


def fit_all(f, G, k, mc=0.0, tdc=0.0) -> list[StructureFit]:
    """Every structure fitted to the bins (the frame mode's from the gain structure's answer)."""
    out = []
    for st in STRUCTURES:
        starts = None
        if st.frame:
            gain = next((sf for sf in out if sf.structure.name == "second-order, gain"), None)
            if gain is not None:
                starts = [list(gain.x) + [fr, 0.1] for fr in (3.0, 8.0, 30.0)]
        sf = fit_structure(st, f, G, k, mc, tdc, starts)
        if sf is not None:
            out.append(sf)
    return out


def choose(fits: list[StructureFit]) -> StructureFit:
    """The structure of fewest parameters whose held-out misfit is within PARSIMONY of the best."""
    best = min(sf.heldout for sf in fits)
    ok = [sf for sf in fits if sf.heldout <= PARSIMONY * best]
    return min(ok, key=lambda sf: (len(sf.structure.params), sf.heldout))


def optimum(st: Structure, x: np.ndarray, f: np.ndarray, k: float) -> tuple[float, float]:
    """(mass, delay): the inertia compensation minimising the stiffness error of ``st`` at ``x`` on ``f``, then
    the delay compensation minimising the phase error with it."""
    r = minimize_scalar(
        lambda mc: stiffness_error(st.g_ff(x, f, k, mc), k),
        bounds=(0.0, 4.0 * x[0] + 100.0),
        method="bounded",
        options={"xatol": 1e-3},
    )
    mass = float(r.x)
    r = minimize_scalar(
        lambda td: phase_error(st.g_ff(x, f, k, mass, td)), bounds=(0.0, 0.1), method="bounded", options={"xatol": 1e-7}
    )
    return mass, float(r.x)


def delay_table(st: Structure, x: np.ndarray, f: np.ndarray, k: float, mass: float) -> list[tuple[float, float]]:
    """Per breakpoint the delay compensation minimising the phase error within +-HALF_WIDTH."""
    out = []
    for fb in BREAKPOINTS:
        sel = f[np.abs(f - fb) <= HALF_WIDTH + 1e-12]
        if sel.size:
            r = minimize_scalar(
                lambda td: phase_error(st.g_ff(x, sel, k, mass, td)),
                bounds=(0.0, 0.1),
                method="bounded",
                options={"xatol": 1e-7},
            )
            out.append((fb, float(r.x)))
    return out


def optimum_std(
    sf: StructureFit,
    f: np.ndarray,
    G: np.ndarray,
    k: float,
    mc: float,
    tdc: float,
    rng: np.random.Generator,
    n: int = 30,
) -> tuple[np.ndarray, np.ndarray]:
    """((mass, delay) std from the fit: a parametric bootstrap, the bins perturbed by the fit's residual noise
    and refitted; the same from the jackknife over the bands). The loop's parameters are not all determined
    by 0.5-4.5 Hz (a linearised propagation of their covariance is meaningless), the optimum they predict
    is: the bootstrap carries the fit's uncertainty to it."""
    st, x = sf.structure, sf.x
    sigma = k * sf.misfit / math.sqrt(2.0)
    model_G = st.g_ff(x, f, k, mc, tdc)
    boot = []
    for _ in range(n):
        Gb = model_G + rng.normal(0.0, sigma, f.shape) + 1j * rng.normal(0.0, sigma, f.shape)
        r = _fit_one(st, f, Gb, k, mc, tdc, [x])
        if r is not None:
            boot.append(optimum(st, r.x, f, k))
    boot_std = np.std(np.array(boot), axis=0, ddof=1) if len(boot) > 2 else np.full(2, np.inf)
    jk = np.array([optimum(st, xb, f, k) for xb in sf.band_x])
    m = len(jk)
    jk_std = np.sqrt((m - 1) / m * np.sum((jk - jk.mean(axis=0)) ** 2, axis=0))
    return boot_std, jk_std
