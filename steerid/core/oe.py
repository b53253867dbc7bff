"""Output-error fits: simulated position against the encoder, over packed shots.

The unknowns are the physical parameters plus the initial speed of every shot that does not
start at rest (multiple shooting) and, for a model with backlash, where in the slack every
shot starts (a state the log does not show: a fraction of half the gap, -1 to 1). scipy's
bounded ``least_squares`` is told the Jacobian's sparsity: a shot's initial state moves only
that shot's samples, so all of them cost one extra simulation per Jacobian. Standard errors and
correlations of the physical parameters come from the Jacobian at the solution
(:func:`steerid.core.lsq.fit`).
"""

from __future__ import annotations

import itertools
import threading
from dataclasses import dataclass
from functools import cached_property
from typing import Callable, Sequence

import numpy as np

from ..errors import NoAnswerError
from scipy import sparse
from scipy.sparse import csr_matrix, hstack

from ..models.jacobian import gradient, normal
from .lsq import SHOTS_DENSE_MAX, FitResult, fit, solve, sparse_jacobian
from .threads import columns
from .shots import Packed

# sim(x, packed, w0, s0) -> (theta, speed), both packed like packed.t_out; ``sim.slack``: s0 is fitted
Simulator = Callable[..., tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True, eq=False)
class OEFit:
    """A fitted output-error problem: the physical parameters and the simulation at them."""

    result: FitResult  # physical parameters (names, x, std, cov, corr)
    w0: np.ndarray  # every shot's initial speed
    theta: np.ndarray  # simulated positions, packed
    speed: np.ndarray  # simulated speeds, packed
    packed: Packed
    nfev: int = 0  # simulations the solver needed
    s0: np.ndarray | None = None  # every shot's start in the slack (backlash), else None
    full: FitResult | None = None  # every unknown (parameters, then initial states), with the Jacobian
    bounds: tuple[np.ndarray, np.ndarray] | None = None  # of every unknown
    eiv: bool = False  # result's std counts the errors in variables (steerid.load.levels), not white only

    def without(self, shots_out, clip: bool = False) -> np.ndarray | None:
        """The physical parameters refitted without ``shots_out`` (shots of ``packed``), by one
        Gauss-Newton step from this fit: exact for a model linear in its unknowns, and the standard
        approximate leave-out refit otherwise (the unknowns move little when one experiment of many
        is left out). Unknowns at a bound stay there; None when the step would cross a bound
        (then only a real refit answers; with ``clip`` the step cut at the bounds instead, the approximate
        answer where a real refit costs too much). The normal equations of all the data are formed once; each
        leave-out takes off the left-out rows' share, so n leave-outs cost n times those rows, not n
        times the data."""
        if self.full is None or self.full.jac is None:
            return None
        # (a shot by what it is, not by identity: a fit that came back from a cluster's worker holds copies)
        out = {_key(s) for s in shots_out}
        drop = np.array([_key(s) in out for s in self.packed.shots])
        left = drop[self._row_shot]
        N, g = self._normal
        No, go = normal_equations(self.full.jac, self.full.residuals, left)
        z = self.full.x
        step = gauss_newton_step(N - No, g - go, z, self.bounds, np.diag(N), n_dense=self.result.x.size, clip=clip)
        if step is None:
            return None
        return (z + step)[: self.result.x.size]

    @cached_property
    def _row_shot(self) -> np.ndarray:
        """The shot of every residual row."""
        return np.searchsorted(self.packed.o_out, np.flatnonzero(self.packed.fitted), side="right") - 1

    @cached_property
    def _normal(self) -> tuple[np.ndarray, np.ndarray]:
        """J'J and J'r of every unknown over all the data (:meth:`without`'s start)."""
        return normal_equations(self.full.jac, self.full.residuals, None)


def _key(shot) -> tuple:
    """What names a shot: its experiment, its first sample and its length."""
    return shot.exp, shot.start, shot.t.size


def normal_equations(jac, resid: np.ndarray, rows: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """(J'J dense, J'r) of the residual ``rows`` (a mask; None: all of them)."""
    if rows is not None:
        jac = jac[rows] if sparse.issparse(jac) else np.asarray(jac)[rows]
        resid = resid[rows]
    return normal(jac), gradient(jac, resid)


def gauss_newton_step(
    N: np.ndarray,
    g: np.ndarray,
    z: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray] | None,
    scale: np.ndarray | None = None,
    n_dense: int | None = None,
    clip: bool = False,
) -> np.ndarray | None:
    """The Gauss-Newton step from ``z`` of the least-squares problem with normal equations N = J'J, g = J'r:
    unknowns the rows do not depend on, and unknowns at a bound, do not move. None when the step leaves the
    bounds or the problem does not determine it (the normal matrix, scaled to a unit diagonal, has an eigenvalue
    below 1e-10 of its largest). An unknown counts as independent of the rows when its column's square norm
    (N's diagonal) is below 1e-12 of ``scale`` (its square norm before rows were taken off; default: no rows
    were).

    ``n_dense``: the unknowns after the first ``n_dense`` may be coupled only to those (each shot's initial
    speed moves its own rows only); where their block of N is diagonal the step is solved through the Schur
    complement of that block, p x p instead of the whole matrix (120 effort logs: 400 unknowns, 21 ms an
    eigendecomposition, for 3 parameters).

    ``clip``: a step that leaves the bounds is cut at them (each unknown on its own) instead of None."""
    sq = np.diag(N).copy()
    ref = sq if scale is None else scale
    free = sq > 1e-12 * ref
    free &= ref > 0
    if bounds is not None:
        lo, hi = bounds
        span = np.where(np.isfinite(hi - lo), hi - lo, np.maximum(np.abs(z), 1.0))
        free &= (z - lo > 1e-9 * span) & (hi - z > 1e-9 * span)
    cols = np.flatnonzero(free)
    if not cols.size:
        return np.zeros_like(z)
    d = 1.0 / np.sqrt(sq[cols])
    M = N[np.ix_(cols, cols)] * np.outer(d, d)
    gs = g[cols] * d
    dz = np.zeros_like(z)
    k = int(np.searchsorted(cols, n_dense)) if n_dense is not None else cols.size
    Q = M[k:, k:]
    if 0 < k < cols.size and not np.any(Q - np.diag(np.diag(Q))):
        # a diagonal block q (ones, to round-off): S = A - B q^-1 B', x_p = S^-1 (g_p - B q^-1 g_w),
        # x_w = q^-1 (g_w - B' x_p)
        B, q = M[:k, k:], np.diag(Q)
        lam, v = np.linalg.eigh(M[:k, :k] - (B / q) @ B.T)
        if lam[0] <= 1e-10 * max(lam[-1], 1.0):
            return None
        xp = v @ ((v.T @ (gs[:k] - B @ (gs[k:] / q))) / lam)
        x = np.concatenate([xp, (gs[k:] - B.T @ xp) / q])
    else:
        lam, v = np.linalg.eigh(M)
        if lam[0] <= 1e-10 * lam[-1]:
            return None
        x = v @ ((v.T @ gs) / lam)
    dz[cols] = -x * d
    if bounds is not None and (np.any(z + dz < bounds[0]) or np.any(z + dz > bounds[1])):
        return np.clip(z + dz, bounds[0], bounds[1]) - z if clip else None
    return dz


def _slack_shots(sim: Simulator, packed: Packed) -> np.ndarray:
    """The shots whose start in the slack is an unknown (with backlash: those that do not continue another)."""
    if not getattr(sim, "slack", False):
        return np.zeros(0, np.int64)
    return np.flatnonzero(packed.chain == 0)


def _sparsity(packed: Packed, n_phys: int, n_slack: int = 0):
    """Which unknowns move which residual rows: the parameters all of them; a shot's initial states
    its own samples and those of the windows that continue its speed (``packed.chain``)."""
    rows = np.flatnonzero(packed.fitted)
    shot_of_row = np.searchsorted(packed.o_out, rows, side="right") - 1
    n_shots = len(packed.shots)
    head = np.arange(n_shots)  # the first shot of each chain of continued windows
    for i in range(1, n_shots):
        if packed.chain[i] == 1:
            head[i] = head[i - 1]
    col_of_shot = np.full(n_shots, -1)
    col_of_shot[packed.free] = np.arange(packed.n_free)
    cols = col_of_shot[head[shot_of_row]]
    keep = cols >= 0
    parts = [
        csr_matrix(np.ones((rows.size, n_phys))),
        csr_matrix((np.ones(int(keep.sum())), (np.flatnonzero(keep), cols[keep])), shape=(rows.size, packed.n_free)),
    ]
    if n_slack:  # a fresh shot's start in the slack moves every shot that runs on
        fresh = np.arange(n_shots)
        for i in range(1, n_shots):
            if packed.chain[i] != 0:
                fresh[i] = fresh[i - 1]
        col_of_fresh = np.full(n_shots, -1)
        col_of_fresh[np.flatnonzero(packed.chain == 0)] = np.arange(n_slack)
        c_idx = col_of_fresh[fresh[shot_of_row]]
        parts.append(csr_matrix((np.ones(rows.size), (np.arange(rows.size), c_idx)), shape=(rows.size, n_slack)))
    return hstack(parts).tocsr()


def _split(z: np.ndarray, n_phys: int, packed: Packed, slack: np.ndarray):
    """(physical parameters, every shot's w0, every shot's s0 or None) of an unknown vector."""
    nf = packed.n_free
    w0 = packed.w0_with(z[n_phys : n_phys + nf])
    if not slack.size:
        return z[:n_phys], w0, None
    s0 = np.zeros(len(packed.shots))
    s0[slack] = z[n_phys + nf :]
    return z[:n_phys], w0, s0


class _Last:
    """The last simulation a solver's own thread ran (its trial points; a Jacobian's columns run on other threads),
    by its unknowns, so that the simulation at the answer is not run a second time."""

    def __init__(self):
        self.owner, self.z, self.out = threading.get_ident(), None, None

    def keep(self, z: np.ndarray, out: tuple) -> None:
        if threading.get_ident() == self.owner:
            self.z, self.out = np.array(z, copy=True), out

    def at(self, z: np.ndarray) -> tuple | None:
        """The simulation at unknowns ``z`` if it was the last one kept, else None."""
        return self.out if self.z is not None and np.array_equal(self.z, z) else None


def fit_oe(
    sim: Simulator,
    packed: Packed,
    x0: Sequence[float],
    lb: Sequence[float],
    ub: Sequence[float],
    names: Sequence[str],
    max_nfev: int | None = None,
    diff_step: float | None = None,
    ftol: float | None = None,
) -> OEFit:
    """Fit the physical parameters (and free initial states) to the packed positions.

    ``max_nfev`` caps the solver's function evaluations (scipy's default: 100 per unknown);
    ``diff_step`` is the relative finite-difference step of the Jacobian (a fine-step model
    is piecewise smooth at the scale of its sub-step, so it needs a larger one than the
    default square root of the machine epsilon); ``ftol`` the relative change of the cost at which the
    solver stops (scipy's default 1e-8).
    """
    n_phys = len(x0)
    slack = _slack_shots(sim, packed)
    nf, ns = packed.n_free, slack.size
    y = packed.y[packed.fitted]
    calls = itertools.count()  # (thread-safe: the Jacobian's columns run on several threads)
    cap = residual_cap(y)
    last = _Last()

    def resid(z):
        next(calls)
        x, w0, s0 = _split(z, n_phys, packed, slack)
        out = sim(x, packed, w0, s0)
        last.keep(z, out)
        return finite_residual(out[0][packed.fitted] - y, y, cap)

    z0 = np.concatenate([np.asarray(x0, float), packed.w0[packed.free], np.zeros(ns)])
    lo = np.concatenate([np.asarray(lb, float), np.full(nf, -np.inf), np.full(ns, -1.0)])
    hi = np.concatenate([np.asarray(ub, float), np.full(nf, np.inf), np.full(ns, 1.0)])
    opts = (
        {"jac_sparsity": _sparsity(packed, n_phys, ns), "dense_max": SHOTS_DENSE_MAX} if nf + ns else {"method": "trf"}
    )
    if max_nfev is not None:
        opts["max_nfev"] = max_nfev
    if diff_step is not None:
        opts["diff_step"] = diff_step
    if ftol is not None:
        opts["ftol"] = ftol
    opts["workers"] = columns()
    labels = tuple(names) + tuple(f"w0[{i}]" for i in packed.free) + tuple(f"s0[{i}]" for i in slack)
    full = fit(resid, z0, labels, (lo, hi), **opts)
    sub = slice(0, n_phys)
    res = FitResult(
        full.x[sub],
        full.std[sub],
        full.cov[sub, sub],
        full.residuals,
        full.dof,
        tuple(names),
        None,
        full.success,
        full.message,
        status=full.status,
    )
    _, w0, s0 = _split(full.x, n_phys, packed, slack)
    th, om = last.at(full.x) or sim(res.x, packed, w0, s0)
    if not np.all(np.isfinite(th[packed.fitted])):
        raise NoAnswerError(
            f"the model cannot be simulated at the parameters the fit ended at "
            f"({', '.join(f'{k} {v:.4g}' for k, v in zip(names, res.x))}): its positions are not "
            f"finite (a vanishing inertia or a degenerate stiffness)"
        )
    return OEFit(res, w0, th, om, packed, next(calls), s0, full, (lo, hi))


PENALTY = 1e3  # a sample the model cannot simulate counts as this many times the data's span


def residual_cap(y: np.ndarray) -> float:
    """PENALTY times the span of the data ``y``: :func:`finite_residual`'s cap."""
    return PENALTY * (float(np.ptp(y)) + 1e-12)


def finite_residual(r: np.ndarray, y: np.ndarray, cap: float | None = None) -> np.ndarray:
    """``r`` with every non-finite entry (a trial point where the model's simulation breaks down: a
    vanishing inertia, a stiffness at a degenerate bound), and every one beyond PENALTY times the data's
    span, replaced by that much, so the solver turns away from it instead of stopping; ``cap``: that
    bound where it is already known (:func:`residual_cap` of ``y``)."""
    cap = residual_cap(y) if cap is None else cap
    bad = ~(np.abs(r) <= cap)  # (and a finite value beyond it: its square would overflow the cost)
    if bad.any():
        r = np.where(bad, np.where(r < 0, -cap, cap), r)
    return r


def predict(sim: Simulator, packed: Packed, x: np.ndarray, tol: float = 1e-8):
    """Simulate at ``x``; free initial states (states, not parameters: speeds of windows, starts in the
    slack) are fitted with ``x`` held, to the relative tolerance ``tol`` of the cost and of the states
    (least_squares' ftol and xtol). Returns (theta, speed, w0, s0)."""
    x = np.asarray(x, float)
    slack = _slack_shots(sim, packed)
    nf, ns = packed.n_free, slack.size
    w0, s0 = packed.w0, None
    if nf + ns:
        y = packed.y[packed.fitted]
        cap = residual_cap(y)
        last = _Last()

        def resid(z):
            out = sim(x, packed, *_split(np.concatenate([x, z]), x.size, packed, slack)[1:])
            last.keep(z, out)
            return finite_residual(out[0][packed.fitted] - y, y, cap)

        z0 = np.concatenate([packed.w0[packed.free], np.zeros(ns)])
        bounds = (
            np.concatenate([np.full(nf, -np.inf), np.full(ns, -1.0)]),
            np.concatenate([np.full(nf, np.inf), np.full(ns, 1.0)]),
        )
        # (scipy's sparse trust-region step fails for a single unknown: dense then)
        fun, opts = resid, {"workers": columns()}
        if nf + ns > 1:
            fun, opts = sparse_jacobian(resid, _sparsity(packed, 0, ns), bounds, None, columns(), SHOTS_DENSE_MAX)
        sol = solve(fun, z0, bounds, x_scale="jac", ftol=tol, xtol=tol, **opts)
        _, w0, s0 = _split(np.concatenate([x, sol.x]), x.size, packed, slack)
        done = last.at(sol.x)
        if done is not None:
            return done[0], done[1], w0, s0
    th, om = sim(x, packed, w0, s0)
    return th, om, w0, s0
