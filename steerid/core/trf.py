"""Trust-region reflective least squares with scipy's two-dimensional subspace steps, their Gauss-Newton
direction solved exactly from the normal matrix instead of by LSMR.

scipy's ``least_squares(method="trf", tr_solver="lsmr")`` takes each step in the plane of the scaled gradient and a
regularized Gauss-Newton direction, which LSMR finds in tens of iterations (two sparse products and a dozen vector
operations each). An output-error fit of packed shots has a tall sparse Jacobian (120,000 rows, tens of columns,
a few nonzeros a row) whose LSMR iterations cost about what its Jacobian's simulations do. Everything the step
needs of the Jacobian is its normal matrix J'J and the gradient J'f: the direction solves
(D J'J D + diag(c + reg)) p = D J'f, n x n, and the quadratic model's values need only a square R with R'R = J'J.
:func:`minimize_normal` is scipy's ``trf_bounds`` with its ``lsmr`` branch written that way (the same scaling,
regularization, reflections, radius updates and stopping rules, scipy's own helpers), so a step costs one sparse
product J'J and two small eigen-decompositions. Forming J'J squares the condition number; each decomposition
scales its matrix to a unit diagonal first, so only directions below 1e-7 of the largest singular value are lost,
which LSMR's own tolerance (1e-6) leaves unresolved too. A test holds it to scipy's iterates.

Adapted from scipy/optimize/_lsq/trf.py (BSD-3-Clause, Copyright (c) 2001-2002 Enthought, Inc. and
2003-2024 SciPy Developers).
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from numpy.linalg import norm
from scipy.optimize import OptimizeResult
from scipy.optimize._lsq.common import (
    CL_scaling_vector,
    build_quadratic_1d,
    check_termination,
    find_active_constraints,
    make_strictly_feasible,
    minimize_quadratic_1d,
    solve_trust_region_2d,
    update_tr_radius,
)
from scipy.optimize._lsq.least_squares import TERMINATION_MESSAGES
from scipy.optimize._lsq.trf import select_step

from ..models.jacobian import gradient, normal

# at most this many unknowns: two eigen-decompositions of n x n a step (n^3 flops) stay below a Jacobian's cost
NORMAL_MAX = 1500


def _factor(N: np.ndarray, eps: float = 1e-300) -> np.ndarray:
    """A square R with R'R = N, from the eigen-decomposition of N with its columns scaled to unit norm."""
    c = np.sqrt(np.maximum(np.diag(N), eps))
    lam, W = np.linalg.eigh(N / np.outer(c, c))
    return (np.sqrt(np.clip(lam, 0.0, None))[:, None] * W.T) * c


def _solve_sym(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """A^+ b for a symmetric positive semi-definite A, scaled to a unit diagonal first."""
    c = np.sqrt(np.maximum(np.diag(A), 1e-300))
    lam, W = np.linalg.eigh(A / np.outer(c, c))
    inv = np.where(lam > 1e-14 * lam[-1], 1.0 / np.where(lam > 0, lam, 1.0), 0.0)
    return (W @ (inv * (W.T @ (b / c)))) / c


def minimize_normal(
    fun: Callable[[np.ndarray], np.ndarray],
    jac: Callable[[np.ndarray], object],
    x0: np.ndarray,
    bounds: tuple[np.ndarray, np.ndarray],
    ftol: float = 1e-8,
    xtol: float = 1e-8,
    gtol: float = 1e-8,
    max_nfev: int | None = None,
    x_scale="jac",
) -> OptimizeResult:
    """Bounded nonlinear least squares of ``fun(x)`` by trust-region reflective steps in scipy's subspace.

    The arguments mean what they mean to ``scipy.optimize.least_squares(method="trf", tr_solver="lsmr")``
    (no loss function, no callback); ``jac`` may return a sparse matrix. Returns scipy's OptimizeResult
    (``x``, ``cost``, ``fun``, ``jac``, ``grad``, ``optimality``, ``active_mask``, ``nfev``, ``njev``, ``status``,
    ``message``, ``success``), ``status`` and ``message`` as scipy's.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1, 50)
    >>> y = 2.0 * np.exp(-3.0 * t)
    >>> fun = lambda x: x[0] * np.exp(-x[1] * t) - y
    >>> jac = lambda x: np.column_stack([np.exp(-x[1] * t), -x[0] * t * np.exp(-x[1] * t)])
    >>> r = minimize_normal(fun, jac, np.array([1.0, 1.0]), (np.zeros(2), np.full(2, 10.0)))
    >>> bool(r.success), np.round(r.x, 6)
    (True, array([2., 3.]))
    """
    lb, ub = (np.asarray(b, float) for b in bounds)
    x = make_strictly_feasible(np.asarray(x0, float), lb, ub)
    f = np.atleast_1d(fun(x))
    if not np.all(np.isfinite(f)):
        raise ValueError("Residuals are not finite in the initial point.")
    J = jac(x)
    nfev = njev = 1
    n = J.shape[1]
    N = normal(J)
    cost = 0.5 * np.dot(f, f)
    g = gradient(J, f)
    jac_scale = isinstance(x_scale, str) and x_scale == "jac"
    if jac_scale:
        scale_inv = np.sqrt(np.diag(N)).copy()
        scale_inv[scale_inv == 0] = 1
        scale = 1 / scale_inv
    else:
        scale = np.asarray(x_scale, float) * np.ones(n)
        scale_inv = 1 / scale
    v, dv = CL_scaling_vector(x, g, lb, ub)
    v[dv != 0] *= scale_inv[dv != 0]
    Delta = norm(x * scale_inv / v**0.5) or 1.0
    max_nfev = x.size * 100 if max_nfev is None else max_nfev
    status, R = None, _factor(N)
    while True:
        v, dv = CL_scaling_vector(x, g, lb, ub)
        g_norm = norm(g * v, ord=np.inf)
        if g_norm < gtol:
            status = 1
        if status is not None or nfev == max_nfev:
            break
        v[dv != 0] *= scale_inv[dv != 0]
        d = v**0.5 * scale
        diag_h = g * dv * scale
        g_h = d * g
        R_h = R * d  # R_h'R_h = D J'J D: what the step's quadratic model needs of J D
        # scipy's regularization (the Gauss-Newton direction damped as the gradient's best step within the radius),
        # the direction, and the plane it spans with the gradient
        a, b = build_quadratic_1d(R_h, g_h, -g_h, diag=diag_h)
        reg = -minimize_quadratic_1d(a, b, 0, Delta / norm(g_h))[1] / Delta**2
        gn_h = _solve_sym(d[:, None] * N * d + np.diag(diag_h + reg), g_h)
        S, _ = np.linalg.qr(np.vstack((g_h, gn_h)).T)
        RS = R_h @ S
        B_S = RS.T @ RS + (S.T * diag_h) @ S
        g_S = S.T @ g_h
        theta = max(0.995, 1 - g_norm)
        actual_reduction = -1
        while actual_reduction <= 0 and nfev < max_nfev:
            p_h = S @ solve_trust_region_2d(B_S, g_S, Delta)[0]
            p = d * p_h
            step, step_h, predicted_reduction = select_step(x, R_h, diag_h, g_h, p, p_h, d, Delta, lb, ub, theta)
            x_new = make_strictly_feasible(x + step, lb, ub, rstep=0)
            f_new = np.atleast_1d(fun(x_new))
            nfev += 1
            step_h_norm = norm(step_h)
            if not np.all(np.isfinite(f_new)):
                Delta = 0.25 * step_h_norm
                continue
            cost_new = 0.5 * np.dot(f_new, f_new)
            actual_reduction = cost - cost_new
            Delta_new, ratio = update_tr_radius(
                Delta, actual_reduction, predicted_reduction, step_h_norm, step_h_norm > 0.95 * Delta
            )
            status = check_termination(actual_reduction, cost, norm(step), norm(x), ratio, ftol, xtol)
            if status is not None:
                break
            Delta = Delta_new
        if actual_reduction > 0:
            x, f, cost = x_new, f_new, cost_new
            J = jac(x)
            njev += 1
            N = normal(J)
            R = _factor(N)
            g = gradient(J, f)
            if jac_scale:
                scale_inv = np.maximum(scale_inv, np.sqrt(np.diag(N)))
                scale = 1 / scale_inv
    status = 0 if status is None else status
    return OptimizeResult(
        x=x,
        cost=cost,
        fun=f,
        jac=J,
        grad=g,
        optimality=g_norm,
        active_mask=find_active_constraints(x, lb, ub, rtol=xtol),
        nfev=nfev,
        njev=njev,
        status=status,
        message=TERMINATION_MESSAGES[status],
        success=status > 0,
    )
