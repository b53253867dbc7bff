"""Nelder-Mead set up exactly as MATLAB's fminsearch (scipy's implementation, MATLAB's rules).

fminsearch's defaults: the initial simplex is x0 and, for each component, x0 with that
component 5 % larger (0.00025 when it is zero); TolX = TolFun = 1e-4 (the simplex's spread
in x and in f); at most 200 n iterations and 200 n function evaluations; reflection 1,
expansion 2, contraction 0.5, shrink 0.5 (scipy's non-adaptive coefficients are the same).
tests/test_tune.py reproduces MathWorks' published banana-function results with it.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from scipy.optimize import OptimizeResult, minimize

USUAL_DELTA = 0.05
ZERO_TERM_DELTA = 0.00025


def initial_simplex(x0) -> np.ndarray:
    """MATLAB fminsearch's initial simplex around ``x0``: 5 % along each axis, 0.00025 for a zero entry."""
    x0 = np.asarray(x0, float)
    rows = [x0]
    for j in range(x0.size):
        y = x0.copy()
        y[j] = (1 + USUAL_DELTA) * y[j] if y[j] != 0 else ZERO_TERM_DELTA
        rows.append(y)
    return np.array(rows)


def options(x0, tol_x: float = 1e-4, tol_fun: float = 1e-4) -> dict:
    """scipy.optimize.minimize(method='Nelder-Mead') options that mean fminsearch's defaults."""
    n = np.asarray(x0).size
    return {
        "initial_simplex": initial_simplex(x0),
        "xatol": tol_x,
        "fatol": tol_fun,
        "maxiter": 200 * n,
        "maxfev": 200 * n,
        "adaptive": False,
    }


def fminsearch(fun: Callable[[np.ndarray], float], x0, tol_x: float = 1e-4, tol_fun: float = 1e-4) -> OptimizeResult:
    """Minimise ``fun`` from ``x0`` as ``fminsearch(fun, x0)`` does."""
    return minimize(fun, np.asarray(x0, float), method="Nelder-Mead", options=options(x0, tol_x, tol_fun))
