"""Least squares with standard errors: robust linear regression (Huber IRLS) and bounded
nonlinear fits (scipy.optimize.least_squares) with the parameter covariance from the Jacobian."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from scipy import sparse
from scipy.optimize import least_squares

from ..errors import NoAnswerError
from ..models.jacobian import normal
from .fdjac import Differences
from .trf import NORMAL_MAX, minimize_normal

# a sparse-structured Jacobian is solved dense (the exact trust-region step, one SVD per iteration) while that SVD
# costs less than LSMR's iterations: rows x columns^2 up to this (fit-motor's shared step fits, 7101 x 61: 20-28 ms
# an SVD, 29 + 24 evaluations against 202 + 79 with LSMR's inexact steps; 2 SVDs since the joint fit starts
# from every step refitted alone under the shared value, and the lag's joint fit is skipped where no step's own
# lag could beat the limit: motor/step_response.py)
DENSE_MAX = 50_000_000
# ... the output-error fits of shots (fit-load, diagnose) take LSMR sooner: a state fitted per shot (backlash's
# place in the slack, the windows' speeds) makes the columns grow with the shots while each row keeps a few
# nonzeros, and LSMR's steps serve them as well as the SVD's: the SVDs (9 ms each, 737) were half of a backlash
# set's diagnose, 15.1 -> 3.8 s with LSMR, the gap 0.134667 -> 0.134672 rad; EMPS 13.9 -> 12.0 s, the same answer
SHOTS_DENSE_MAX = 5_000_000
# ... and while it has at most this many rows: the SVD's cost per row (forming U, rows x columns, at 20-30 ns a
# row and column on one core) grows with the rows where LSMR's grows with the nonzeros only; twelve whole 10k-sample
# effort logs (120,000 x 15, four nonzeros a row) took 80 ms an SVD, 1.83 s a fit, 0.78 s with LSMR for the same
# answer within 0.1 of its std (LSMR's steps, since 2026-12-24 with their direction solved from the normal matrix,
# core/trf.py: the twelve logs' LSMR iterations were a third of their fits' time)
DENSE_ROWS = 60_000
DENSE_COV_MAX = 20_000_000  # entries of a sparse Jacobian that may be made dense for its covariance (160 MB)


@dataclass(frozen=True, eq=False)
class FitResult:
    """Outcome of a fit: estimates, standard errors, covariance and correlations, residuals."""

    x: np.ndarray
    std: np.ndarray
    cov: np.ndarray
    residuals: np.ndarray
    dof: int
    names: tuple[str, ...] = ()
    weights: np.ndarray | None = None  # robust weights (1 = full inlier)
    success: bool = True
    message: str = ""
    jac: object = None  # Jacobian at the solution (a nonlinear fit's; sparse or dense)
    status: int = 1  # scipy's: 0 stopped at max_nfev, < 0 failed, > 0 converged

    @property
    def corr(self) -> np.ndarray:
        """The parameters' correlation matrix (from ``cov``)."""
        d = np.sqrt(np.clip(np.diag(self.cov), 1e-300, None))
        return self.cov / np.outer(d, d)

    @property
    def rms(self) -> float:
        """Root mean square of the residuals."""
        return float(np.sqrt(np.mean(self.residuals**2)))

    @property
    def sse(self) -> float:
        """Sum of the squared residuals."""
        return float(np.sum(self.residuals**2))

    def __getitem__(self, name: str) -> float:
        return float(self.x[self.names.index(name)])

    def std_of(self, name: str) -> float:
        """The standard error of the parameter ``name``."""
        return float(self.std[self.names.index(name)])


def column_norms(J) -> np.ndarray:
    """The Euclidean norm of every column of a dense or sparse matrix."""
    if sparse.issparse(J):
        return np.sqrt(np.asarray(J.multiply(J).sum(axis=0)).ravel())
    return np.sqrt(np.sum(np.asarray(J) ** 2, axis=0))


def scaled_normal(J, cols: np.ndarray, norms: np.ndarray):
    """Eigen-decomposition of the normal matrix of ``J``'s columns ``cols`` scaled to unit norm:
    (d, eigenvalues ascending, eigenvectors, the scaled columns), d the scale 1 / norm of each column."""
    d = 1.0 / norms[cols]
    if sparse.issparse(J):
        Js = (J[:, cols] @ sparse.diags(d)).tocsr()
        Js.sort_indices()  # (canonical: J'J by the kernel, scipy's sums)
    else:
        Js = np.asarray(J)[:, cols] * d
    lam, v = np.linalg.eigh(normal(Js))
    return d, lam, v, Js


def covariance(J, s2: float) -> np.ndarray:
    """s2 (J'J)^+ by the SVD pseudo-inverse: well defined when a parameter is poorly determined (its
    std is then large). A sparse ``J`` (multiple shooting: a window's start touches its samples only)
    goes through its small normal matrix with the columns scaled to unit norm, and to the dense SVD
    only when that matrix is too ill-conditioned to trust (condition above 1e10)."""
    if sparse.issparse(J):
        norms = column_norms(J)
        used = np.flatnonzero(norms > 0)
        if used.size:
            d, lam, v, _ = scaled_normal(J, used, norms)
            big = J.shape[0] * J.shape[1] > DENSE_COV_MAX
            if lam[0] > 1e-10 * lam[-1] or big:
                # (a Jacobian too big to make dense: the pseudo-inverse of its scaled normal matrix, directions
                # below the normal matrix's own precision left out as the SVD leaves out its small values)
                inv = np.where(lam > 1e-14 * lam[-1], 1.0 / np.where(lam > 0, lam, 1.0), 0.0)
                cov = np.zeros((J.shape[1], J.shape[1]))
                cov[np.ix_(used, used)] = (v * inv) @ v.T * np.outer(d, d) * s2
                return cov
        J = J.toarray()
    _, s, vt = np.linalg.svd(J, full_matrices=False)
    tol = np.finfo(float).eps * max(J.shape) * (s[0] if s.size else 0.0)
    inv = np.where(s > tol, 1.0 / np.where(s > tol, s, 1.0) ** 2, 0.0)
    return (vt.T * inv) @ vt * s2


def robust_linear(
    X: np.ndarray, y: np.ndarray, names: Sequence[str] = (), c: float = 1.345, iters: int = 50
) -> FitResult:
    """Huber M-estimate of y = X beta by iteratively reweighted least squares.

    The scale is the MAD of the residuals (1.4826 MAD, re-estimated each iteration); the
    covariance is s^2 (X' W X)^-1 with s^2 = sum(w r^2) / (sum(w) - p). With no outliers this
    is ordinary least squares to within a few percent of efficiency.
    """
    X = np.asarray(X, float)
    y = np.asarray(y, float)
    n, p = X.shape
    if n <= p:
        raise ValueError(f"{n} points cannot determine {p} parameters")
    w = np.ones(n)
    beta = np.linalg.lstsq(X, y, rcond=None)[0]
    for _ in range(iters):
        r = y - X @ beta
        scale = 1.4826 * np.median(np.abs(r - np.median(r)))
        if scale <= 1e-15 * max(1.0, float(np.max(np.abs(y)))):
            break
        u = np.abs(r) / (c * scale)
        w_new = np.where(u <= 1.0, 1.0, 1.0 / np.maximum(u, 1e-300))
        sw = np.sqrt(w_new)
        beta_new = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)[0]
        done = np.allclose(beta_new, beta, rtol=1e-10, atol=1e-14)
        beta, w = beta_new, w_new
        if done:
            break
    r = y - X @ beta
    s2 = float(np.sum(w * r**2) / max(np.sum(w) - p, 1.0))
    cov = covariance(X * np.sqrt(w)[:, None], s2)
    return FitResult(beta, np.sqrt(np.diag(cov)), cov, r, n - p, tuple(names), w)


def sparse_jacobian(
    fun: Callable[[np.ndarray], np.ndarray],
    sparsity,
    bounds,
    diff_step: float | None = None,
    workers=None,
    dense_max: float = DENSE_MAX,
) -> tuple[Differences, dict]:
    """(``fun`` remembering its last value, least_squares' ``jac`` and ``tr_solver`` options): the Jacobian scipy
    would form from ``sparsity``, its structure indexed once (core.fdjac); dense, with the exact trust-region step,
    while that SVD costs less than LSMR's iterations (rows x columns^2 up to ``dense_max``, rows up to
    DENSE_ROWS); else sparse, with LSMR's subspace step solved from the normal matrix (``"normal"``: core.trf) while
    the unknowns are at most NORMAL_MAX, LSMR's own beyond."""
    m, n = sparsity.shape
    dense = m * n * n <= dense_max and m <= DENSE_ROWS
    d = Differences(fun, sparsity, bounds, diff_step, workers, dense)
    return d, {"jac": d.jac, "tr_solver": "exact" if dense else "normal" if n <= NORMAL_MAX else "lsmr"}


def solve(fun: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, bounds, **options):
    """scipy's ``least_squares(fun, x0, bounds=bounds, **options)``, or :func:`steerid.core.trf.minimize_normal`
    where ``tr_solver`` is ``"normal"`` (its tolerances, ``max_nfev`` and ``x_scale`` taken from ``options``;
    ``diff_step`` is the Jacobian's own, ``method`` must be trf)."""
    if options.get("tr_solver") != "normal":
        return least_squares(fun, x0, bounds=bounds, **options)
    opts = dict(options)
    opts.pop("tr_solver")
    opts.pop("diff_step", None)
    if opts.pop("method", "trf") != "trf":
        raise ValueError("the normal-matrix step is a trust-region reflective one (method trf)")
    jac = opts.pop("jac")
    return minimize_normal(fun, jac, x0, bounds, **opts)


def fit(
    fun: Callable[[np.ndarray], np.ndarray],
    x0: Sequence[float],
    names: Sequence[str] = (),
    bounds: tuple[Sequence[float], Sequence[float]] | None = None,
    **options,
) -> FitResult:
    """Bounded nonlinear least squares of the residual vector ``fun(x)``.

    The covariance is s^2 (J'J)^-1 at the solution with s^2 = SSE / (n - p). Options go to
    scipy.optimize.least_squares (``x_scale='jac'`` unless given); ``workers`` (a map, as scipy's) evaluates
    the finite-difference columns, so ``fun`` must then be safe to call from several threads at once;
    ``dense_max`` (with ``jac_sparsity``) the size up to which the Jacobian is solved dense (DENSE_MAX).
    """
    x0 = np.asarray(x0, float)
    lb, ub = (np.full(x0.size, -np.inf), np.full(x0.size, np.inf)) if bounds is None else bounds
    lb, ub = np.asarray(lb, float), np.asarray(ub, float)
    crossed = np.flatnonzero(~(lb < ub))  # NaN bounds count as crossed
    if crossed.size:
        i = int(crossed[0])
        name = names[i] if i < len(names) else f"parameter {i + 1}"
        raise NoAnswerError(
            f"the data leave no range for {name} (from {lb[i]:g} to {ub[i]:g}): the experiment "
            f"is too short or its time column is not what its kind needs"
        )
    x0 = np.clip(x0, lb, ub)
    options.setdefault("x_scale", "jac")
    sp = options.pop("jac_sparsity", None)
    dense_max = options.pop("dense_max", DENSE_MAX)
    if sp is not None and "jac" not in options:
        fun, jac_opts = sparse_jacobian(
            fun, sp, (lb, ub), options.get("diff_step"), options.pop("workers", None), dense_max
        )
        options["jac"] = jac_opts["jac"]
        options.setdefault("tr_solver", jac_opts["tr_solver"])
    elif sp is not None:
        options["jac_sparsity"] = sp
    res = solve(fun, x0, (lb, ub), **options)
    r = res.fun
    n, p = r.size, x0.size
    s2 = float(np.sum(r**2) / max(n - p, 1))
    J = res.jac.tocsr() if sparse.issparse(res.jac) else np.asarray(res.jac)
    cov = covariance(J, s2)
    return FitResult(
        res.x,
        np.sqrt(np.diag(cov)),
        cov,
        r,
        n - p,
        tuple(names),
        None,
        bool(res.success),
        str(res.message),
        J,
        int(res.status),
    )
