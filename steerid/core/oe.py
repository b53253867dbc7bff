"""Output-error fits: simulated position against the encoder, over packed shots.

The unknowns are the physical parameters plus the initial speed of every shot that does not
start at rest (multiple shooting). scipy's bounded ``least_squares`` is told the Jacobian's
sparsity: a shot's initial speed moves only that shot's samples, so all of them cost one
extra simulation per Jacobian. Standard errors and correlations of the physical parameters
come from the Jacobian at the solution (:func:`steerid.core.lsq.fit`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from scipy.optimize import least_squares
from scipy.sparse import csr_matrix, hstack

from .lsq import FitResult, fit
from .shots import Packed

# sim(x, packed, w0) -> (theta, speed), both packed like packed.t_out
Simulator = Callable[[np.ndarray, Packed, np.ndarray], tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class OEFit:
    """A fitted output-error problem: the physical parameters and the simulation at them."""

    result: FitResult            # physical parameters (names, x, std, cov, corr)
    w0: np.ndarray               # every shot's initial speed
    theta: np.ndarray            # simulated positions, packed
    speed: np.ndarray            # simulated speeds, packed
    packed: Packed
    nfev: int = 0                # simulations the solver needed


def _sparsity(packed: Packed, n_phys: int):
    rows = np.flatnonzero(packed.fitted)
    shot_of_row = np.searchsorted(packed.o_out, rows, side="right") - 1
    col_of_shot = np.full(len(packed.shots), -1)
    col_of_shot[packed.free] = np.arange(packed.n_free)
    cols = col_of_shot[shot_of_row]
    keep = cols >= 0
    free_part = csr_matrix((np.ones(int(keep.sum())), (np.flatnonzero(keep), cols[keep])),
                           shape=(rows.size, packed.n_free))
    return hstack([csr_matrix(np.ones((rows.size, n_phys))), free_part]).tocsr()


def fit_oe(sim: Simulator, packed: Packed, x0: Sequence[float], lb: Sequence[float], ub: Sequence[float],
           names: Sequence[str], max_nfev: int | None = None, diff_step: float | None = None) -> OEFit:
    """Fit the physical parameters (and free initial speeds) to the packed positions.

    ``max_nfev`` caps the solver's function evaluations (scipy's default: 100 per unknown);
    ``diff_step`` is the relative finite-difference step of the Jacobian (a fine-step model
    is piecewise smooth at the scale of its sub-step, so it needs a larger one than the
    default square root of the machine epsilon).
    """
    n_phys = len(x0)
    nf = packed.n_free
    y = packed.y[packed.fitted]

    def resid(z):
        th, _ = sim(z[:n_phys], packed, packed.w0_with(z[n_phys:]))
        return th[packed.fitted] - y

    calls = [0]

    def counted(z):
        calls[0] += 1
        return resid(z)

    z0 = np.concatenate([np.asarray(x0, float), packed.w0[packed.free]])
    lo = np.concatenate([np.asarray(lb, float), np.full(nf, -np.inf)])
    hi = np.concatenate([np.asarray(ub, float), np.full(nf, np.inf)])
    opts = {"jac_sparsity": _sparsity(packed, n_phys)} if nf else {"method": "trf"}
    if max_nfev is not None:
        opts["max_nfev"] = max_nfev
    if diff_step is not None:
        opts["diff_step"] = diff_step
    full = fit(counted, z0, tuple(names) + tuple(f"w0[{i}]" for i in packed.free), (lo, hi), **opts)
    sub = slice(0, n_phys)
    res = FitResult(full.x[sub], full.std[sub], full.cov[sub, sub], full.residuals, full.dof, tuple(names),
                    None, full.success, full.message)
    w0 = packed.w0_with(full.x[n_phys:])
    th, om = sim(res.x, packed, w0)
    return OEFit(res, w0, th, om, packed, calls[0])


def predict(sim: Simulator, packed: Packed, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Simulate at ``x``; free initial speeds (states, not parameters) are fitted with ``x`` held."""
    x = np.asarray(x, float)
    w0 = packed.w0
    if packed.n_free:
        y = packed.y[packed.fitted]

        def resid(wf):
            return sim(x, packed, packed.w0_with(wf))[0][packed.fitted] - y

        # (scipy's sparse trust-region step fails for a single unknown: dense then)
        opts = {"jac_sparsity": _sparsity(packed, 0)} if packed.n_free > 1 else {}
        sol = least_squares(resid, packed.w0[packed.free], x_scale="jac", **opts)
        w0 = packed.w0_with(sol.x)
    th, om = sim(x, packed, w0)
    return th, om, w0
