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

The residual level s_after^2 the refit will report is predicted too, from a stated noise model: white
encoder noise (sigma_y, what the set's residual leaves after the next part, at least the encoder's
rounding q^2/12) plus the logged voltage's noise, which the fit averages over each held level: a level
of n samples is known to sigma_u / sqrt(n), and that error moves the simulated position by
dtheta/du_level times it over the rest of the experiment (:func:`input_variance`). A fast, long pulse
therefore carries more residual than a slow one: the prediction says so before the rig runs it.

Examples
--------
>>> import numpy as np
>>> J = np.array([[1.0, 0.0], [0.0, 2.0], [1.0, 1.0]])
>>> schur(J.T @ J, np.zeros((2, 0)), np.zeros((0, 0))).round(3).tolist()
[[2.0, 1.0], [1.0, 5.0]]
"""

from __future__ import annotations

import numpy as np

from dataclasses import replace

from ..core.load_data import ExpData, make_shots
from ..core.plant import FreeParameters
from ..core.shots import pack

REL_STEP = 1e-3          # central differences, relative to the parameter (a fine-step model is piecewise smooth)


def schur(Axx: np.ndarray, Axz: np.ndarray, Azz: np.ndarray) -> np.ndarray:
    """Axx - Axz Azz^-1 Azx: the information on x with the nuisance unknowns z fitted too."""
    if Azz.size == 0:
        return Axx
    return Axx - Axz @ np.linalg.solve(Azz, Axz.T)


def jacobians(plant: FreeParameters, x: np.ndarray, data: tuple[ExpData, ...], quantum: float | None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(residuals at x, dtheta/dx, dtheta/dz) over the fitted samples of ``data``'s shots; z the free
    initial speeds."""
    packed = pack(make_shots(data, None, quantum))
    w0 = packed.w0.copy()
    fit = packed.fitted

    def sim(xx, ww):
        return plant(xx, packed, ww)[0][fit]

    base = sim(x, w0)
    cols = []
    for j in range(x.size):
        h = REL_STEP * max(abs(x[j]), 1e-9)
        lo = max(x[j] - h, 0.0) if x[j] >= 0 else x[j] - h         # (a parameter at its zero bound: one-sided)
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


def information(plant: FreeParameters, x: np.ndarray, data: tuple[ExpData, ...], quantum: float | None,
                s2: float) -> np.ndarray:
    """J'J / s^2 of the physical parameters over ``data`` (nuisance initial speeds taken out)."""
    _, Jx, Jz = jacobians(plant, x, data, quantum)
    return schur(Jx.T @ Jx, Jx.T @ Jz, Jz.T @ Jz) / s2


def input_variance(plant: FreeParameters, x: np.ndarray, d: ExpData, quantum: float | None, sigma_u: float) -> float:
    """The expected residual sum of squares the voltage noise adds to ``d``'s shot: sum over its held levels
    of |dtheta/du_level|^2 sigma_u^2 / n_level (levels from the command the fit restored, ``d.u_cuts``)."""
    if sigma_u <= 0 or d.u_cuts is None:
        return 0.0
    base = jacobians_u(plant, x, d, quantum)
    total = 0.0
    for (a, b), col in zip(zip(d.u_cuts[:-1], d.u_cuts[1:]), base):
        total += float(col @ col) * sigma_u ** 2 / max(int(b - a), 1)
    return total


def jacobians_u(plant: FreeParameters, x: np.ndarray, d: ExpData, quantum: float | None, h: float = 0.01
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
