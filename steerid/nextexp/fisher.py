"""What a set of experiments tells about the load parameters: the output-error problem's information.

fit-load fits an open-loop step as one shot, its simulated position against the encoder from the
logged start (tests/test_load_fit.py); its standard errors come from the Jacobian of those residuals
at the solution, s^2 (J'J)^-1 with s^2 = RSS / dof (:func:`steerid.core.lsq.fit`). The information
here is the same matrix, J'J / s^2, formed from the same shots (:func:`steerid.core.load_data.make_shots`,
whole experiments) and the same simulator (:class:`steerid.core.plant.FreeParameters`), by central
differences at the model's parameters. Initial speeds that a shot leaves free are nuisance unknowns:
their rows are taken out by the Schur complement, as the fit's covariance of the physical parameters
does. J'J adds over independent experiments, so the covariance after recording new ones is
s_after^2 (J'J_now + J'J_new)^-1: a prediction from sensitivities, no refit.

The noise model is fit-load's: white encoder noise (sigma_y, what the set's residual leaves beyond the
levels' share, at least the encoder's rounding q^2/12) plus the logged voltage's noise, which the fit
averages over each held level: a level of n samples is known to sigma_u / sqrt(n), an error in a variable
that moves the simulated position by dtheta/du_level times it over the rest of the experiment
(:func:`level_terms`, :mod:`steerid.load.levels`). The covariance is S^-1 (sigma_y^2 S + L L') S^-1
(:func:`eiv_cov`), S the information of the experiments and L the levels' pulls, both adding over
experiments: a fast, long pulse carries a larger pull than a slow one, and the prediction says so before
the rig runs it.

Examples
--------
>>> import numpy as np
>>> J = np.array([[1.0, 0.0], [0.0, 2.0], [1.0, 1.0]])
>>> schur(J.T @ J, np.zeros((2, 0)), np.zeros((0, 0))).round(3).tolist()
[[2.0, 1.0], [1.0, 5.0]]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..core.load_data import ExpData, make_shots
from ..core.plant import FreeParameters
from ..core.oe import predict
from ..core.shots import pack
from ..load.levels import NEGLIGIBLE, input_noise_draws, start_indicator

REL_STEP = 1e-3  # central differences, relative to the parameter (a fine-step model is piecewise smooth)


def schur(Axx: np.ndarray, Axz: np.ndarray, Azz: np.ndarray) -> np.ndarray:
    """Axx - Axz Azz^-1 Azx: the information on x with the nuisance unknowns z fitted too."""
    if Azz.size == 0:
        return Axx
    return Axx - Axz @ np.linalg.solve(Azz, Axz.T)


def jacobians(
    plant: FreeParameters, x: np.ndarray, data: tuple[ExpData, ...], quantum: float | None, window: float | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(residuals at x, dtheta/dx, dtheta/dz) over the fitted samples of ``data``'s shots (whole experiments, or
    shooting windows of ``window`` s for long logs, as fit-load cuts them); z the free initial speeds."""
    packed = pack(make_shots(data, window, quantum))
    w0 = packed.w0.copy()
    if packed.n_free:  # free initial speeds (windows', a step not from rest) as the fit ends with them
        w0 = np.array(predict(plant, packed, x)[2], float)
    fit = packed.fitted

    def sim(xx, ww):
        return plant(xx, packed, ww)[0][fit]

    base = sim(x, w0)
    cols = []
    for j in range(x.size):
        h = REL_STEP * max(abs(x[j]), 1e-9)
        lo = max(x[j] - h, 0.0) if x[j] >= 0 else x[j] - h  # (a parameter at its zero bound: one-sided)
        hi = x[j] + h
        xp, xm = x.copy(), x.copy()
        xp[j], xm[j] = hi, lo
        cols.append((sim(xp, w0) - sim(xm, w0)) / (hi - lo))
    zcols = []
    for i in packed.free:
        h = 1e-3 * max(abs(w0[i]), 1.0)
        wp, wm = w0.copy(), w0.copy()
        wp[i] += h
        wm[i] -= h
        zcols.append((sim(x, wp) - sim(x, wm)) / (2 * h))
    Jx = np.column_stack(cols) if cols else np.zeros((base.size, 0))
    Jz = np.column_stack(zcols) if zcols else np.zeros((base.size, 0))
    return base - packed.y[fit], Jx, Jz


@dataclass(frozen=True, eq=False)
class SetTerms:
    """What a set of experiments tells about the physical parameters, one experiment at a time (each one's free
    initial speeds are its own, so these add over experiments).

    Attributes
    ----------
    jtj : ndarray
        J'J of the physical parameters, the nuisance initial speeds taken out (Schur complements).
    pulls : ndarray
        The errors in variables' pulls (columns): the restored levels and the shots' rounded starts.
    left : float
        The residual those errors leave beyond the nuisance's share.
    rss : float
        The residual sum of squares at ``x``.
    n, p : int
        The residuals, and the unknowns (physical parameters and free initial speeds).
    parts : list of (ndarray, ndarray)
        Each experiment's (dtheta/dx, dtheta/dz).
    """

    jtj: np.ndarray
    pulls: np.ndarray
    left: float
    rss: float
    n: int
    p: int
    parts: list


def set_terms(
    plant: FreeParameters, x: np.ndarray, data: tuple[ExpData, ...], quantum: float | None, window: float | None = None
) -> SetTerms:
    """The :class:`SetTerms` of ``data`` over fit-load's shots (whole experiments, or windows of ``window`` s)."""
    k = len(plant.names)
    jtj, pulls, left, rss, n, p, parts = np.zeros((k, k)), [], 0.0, 0.0, 0, k, []
    for d in data:
        r_d, Jx, Jz = jacobians(plant, x, (d,), quantum, window)
        rss += float(r_d @ r_d)
        n += r_d.size
        p += Jz.shape[1]
        jtj += schur(Jx.T @ Jx, Jx.T @ Jz, Jz.T @ Jz)
        for L_d, left_d in (
            level_terms(plant, x, d, quantum, d.u_sigma, Jx, Jz),
            start_terms(d, quantum, window, Jx, Jz),
        ):
            pulls.append(L_d)
            left += left_d
        parts.append((Jx, Jz))
    return SetTerms(jtj, np.hstack(pulls) if pulls else np.zeros((k, 0)), left, rss, n, p, parts)


def level_terms(
    plant: FreeParameters,
    x: np.ndarray,
    d: ExpData,
    quantum: float | None,
    sigma_u: float,
    Jx: np.ndarray,
    Jz: np.ndarray,
) -> tuple[np.ndarray, float]:
    """The restored levels of ``d`` as errors in variables (:mod:`steerid.load.levels`): (the p x L matrix whose
    column l is sqrt(var_l) b_l, b_l = Jx~' g_l the level's pull on the physical parameters with ``d``'s
    nuisance initial speeds taken out, var_l = sigma_u^2 / n_l; the residual the levels leave beyond the
    nuisance's share, sum_l var_l (|g_l|^2 - g_l' P_z g_l)). ``Jx``, ``Jz``: ``d``'s own Jacobians."""
    p = Jx.shape[1]
    if sigma_u <= 0 or d.u_cuts is None:
        return np.zeros((p, 0)), 0.0
    cols, left = [], 0.0
    for (a, b), g in zip(zip(d.u_cuts[:-1], d.u_cuts[1:]), jacobians_u(plant, x, d, quantum)):
        var = sigma_u**2 / max(int(b - a), 1)
        bz = Jz.T @ g
        if Jz.shape[1]:
            proj = np.linalg.solve(Jz.T @ Jz, bz)
            bx = Jx.T @ g - Jx.T @ Jz @ proj
            left += var * max(float(g @ g - bz @ proj), 0.0)
        else:
            bx = Jx.T @ g
            left += var * float(g @ g)
        cols.append(np.sqrt(var) * bx)
    return (np.column_stack(cols) if cols else np.zeros((p, 0))), left


def _tilde(Jx: np.ndarray, Jz: np.ndarray, G: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Jx~' G, the columns' |g|^2 - g' P_z g): ``G``'s columns' pulls on the physical parameters with the nuisance
    initial speeds taken out, and the residual each leaves beyond the nuisance's share."""
    gg = np.sum(G * G, axis=0)
    if not Jz.shape[1]:
        return Jx.T @ G, gg
    zg = Jz.T @ G
    proj = np.linalg.solve(Jz.T @ Jz, zg)
    return Jx.T @ G - (Jx.T @ Jz) @ proj, gg - np.sum(zg * proj, axis=0)


def start_terms(
    d: ExpData, quantum: float | None, window: float | None, Jx: np.ndarray, Jz: np.ndarray
) -> tuple[np.ndarray, float]:
    """The shots' logged start positions as errors in variables (:mod:`steerid.load.levels`): each rounded by the
    encoder (q^2/12), moving its shot's samples. (p x shots pulls, the residual they leave beyond the nuisance's
    share)."""
    if not quantum:
        return np.zeros((Jx.shape[1], 0)), 0.0
    G = start_indicator(pack(make_shots((d,), window, quantum))).toarray()
    B, left = _tilde(Jx, Jz, G)
    var = quantum * quantum / 12.0
    return math.sqrt(var) * B, var * float(np.sum(np.maximum(left, 0.0)))


def noise_terms(
    plant: FreeParameters,
    x: np.ndarray,
    data: tuple[ExpData, ...],
    quantum: float | None,
    window: float | None,
    sigmas: dict[str, float],
    parts: list,
    white: np.ndarray | None,
) -> tuple[np.ndarray, float]:
    """An effort log's logged input noise as errors in variables, by fit-load's very draws
    (:func:`steerid.load.levels.input_noise_draws`) over ``data`` packed as the fit packs it: (p x K pulls / sqrt(K),
    the residual they leave beyond the nuisance's share). ``parts``: each experiment's (Jx, Jz); ``white``: the
    white-noise variances for the rule that stops after the first draws (None: every draw)."""
    p = parts[0][0].shape[1]
    if not any(v > 0 for v in sigmas.values()):
        return np.zeros((p, 0)), 0.0
    packed = pack(make_shots(data, window, quantum))
    w0 = np.array(predict(plant, packed, x)[2], float) if packed.n_free else packed.w0
    fit = packed.fitted
    base = plant(x, packed, w0)[0][fit]
    sizes = np.cumsum([0] + [Jx.shape[0] for Jx, _ in parts])
    S = sum(schur(Jx.T @ Jx, Jx.T @ Jz, Jz.T @ Jz) for Jx, Jz in parts)
    Si = np.linalg.pinv(S)

    def respond(e):
        g = plant(x, replace(packed, u_in=packed.u_in + e), w0)[0][fit] - base
        if not np.all(np.isfinite(g)):
            return np.zeros(p), 0.0, np.zeros(p)
        b, left = np.zeros(p), 0.0
        for (Jx, Jz), a, z in zip(parts, sizes[:-1], sizes[1:]):
            bd, ld = _tilde(Jx, Jz, g[a:z, None])
            b += bd[:, 0]
            left += float(ld[0])
        dz = Si @ b
        return dz * dz, left, b

    negligible = (
        (lambda rs: False)
        if white is None
        else (lambda rs: np.sum([r[0] for r in rs], axis=0) / len(rs) <= NEGLIGIBLE * white)
    )
    got = input_noise_draws(packed, sigmas, respond, negligible)
    B = np.column_stack([r[2] for r in got]) / math.sqrt(len(got))
    return B, sum(r[1] for r in got) / len(got)


def eiv_cov(S: np.ndarray, L: np.ndarray, sigma_y2: float) -> np.ndarray:
    """S^-1 (sigma_y^2 S + L L') S^-1: white noise on the information ``S`` and the levels' pulls ``L``."""
    try:
        Si = np.linalg.inv(S)
    except np.linalg.LinAlgError:
        Si = np.linalg.pinv(S)
    SL = Si @ L
    return sigma_y2 * Si + SL @ SL.T


def jacobians_u(
    plant: FreeParameters, x: np.ndarray, d: ExpData, quantum: float | None, h: float = 0.01
) -> list[np.ndarray]:
    """dtheta/du of each held level of ``d`` (central differences of ``h`` volts)."""
    out = []
    for a, b in zip(d.u_cuts[:-1], d.u_cuts[1:]):
        cols = []
        for sgn in (1.0, -1.0):
            u = d.u.copy()
            u[a:b] += sgn * h
            packed = pack(make_shots((replace(d, u=u),), None, quantum))
            cols.append(plant(x, packed, packed.w0)[0][packed.fitted])
        out.append((cols[0] - cols[1]) / (2 * h))
    return out
