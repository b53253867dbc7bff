"""Forward-difference Jacobians of a residual vector whose sparsity is known, as scipy forms them.

scipy's ``approx_derivative`` with a sparsity structure perturbs groups of columns that share no row
and divides each group's change of the residuals by the steps. Its answer is what a fit of packed
shots needs, but it rebuilds the structure's index arrays and a COO matrix at every Jacobian, which on
100,000 residual rows costs more than the simulations themselves. :class:`Differences` does the same
arithmetic (the same steps, the same bounds rule, the same quotients) with the structure indexed once,
and evaluates the groups through ``workers`` (a map over threads: the simulation kernels release
the GIL). A test holds it to scipy's answer.
"""

from __future__ import annotations

from typing import Callable

import numpy as np
from scipy import sparse
from scipy.optimize._numdiff import _adjust_scheme_to_bounds, _compute_absolute_step, group_columns

from ..models.jacobian import quotients


class Differences:
    """``fun`` (remembering its last value) and its forward-difference Jacobian over ``sparsity``.

    Parameters
    ----------
    fun : callable
        The residual vector of the unknowns.
    sparsity : array_like or sparse matrix
        Which unknowns (columns) move which residuals (rows).
    bounds : (lb, ub)
        The unknowns' bounds: a step that would leave them goes the other way (scipy's 1-sided rule).
    rel_step : float, optional
        The relative step (scipy's ``diff_step``); default the square root of the machine epsilon.
    workers : map-like callable, optional
        Evaluates the perturbed residuals (default: the built-in ``map``).
    dense : bool
        Return the Jacobian as a dense array instead of a CSR matrix.

    Examples
    --------
    >>> import numpy as np
    >>> d = Differences(lambda x: np.array([x[0] ** 2, 3 * x[1]]), np.eye(2), (np.full(2, -9.), np.full(2, 9.)))
    >>> np.round(d.jac(np.array([1.0, 2.0])).toarray(), 6)
    array([[2., 0.],
           [0., 3.]])
    """

    def __init__(
        self,
        fun: Callable[[np.ndarray], np.ndarray],
        sparsity,
        bounds,
        rel_step: float | None = None,
        workers=None,
        dense: bool = False,
    ):
        self.fun, self.rel_step, self.workers, self.dense = fun, rel_step, workers or map, dense
        self.lb, self.ub = (np.asarray(b, float) for b in bounds)
        structure = sparse.csr_matrix(sparsity, dtype=float)
        structure.sum_duplicates()
        structure.sort_indices()
        self.shape = structure.shape
        self.indptr, self.indices = structure.indptr.copy(), structure.indices.copy()
        self.rows = np.repeat(np.arange(self.shape[0]), np.diff(self.indptr))
        self.groups = np.atleast_1d(group_columns(structure.tocsc()))
        self.n_groups = int(self.groups.max()) + 1 if self.groups.size else 0
        # each stored entry's place in the (groups x rows) array of residual changes, flattened (one gather)
        self.flat_entry = self.groups[self.indices].astype(np.intp) * self.shape[0] + self.rows
        self._last: tuple | None = None

    def __call__(self, x: np.ndarray) -> np.ndarray:
        """The residuals at ``x`` (remembered as the next Jacobian's f0)."""
        f = np.atleast_1d(self.fun(x))
        self._last = (np.array(x, copy=True), f)
        return f

    def jac(self, x: np.ndarray):
        """The Jacobian at ``x``: forward differences of each column group, scipy's steps."""
        x = np.asarray(x, float)
        last = self._last
        f0 = last[1] if last is not None and np.array_equal(last[0], x) else np.atleast_1d(self.fun(x))
        h = _compute_absolute_step(self.rel_step, x, f0, "2-point")
        h, _ = _adjust_scheme_to_bounds(x, h, 1, "1-sided", self.lb, self.ub)
        points = [x + h * (self.groups == g) for g in range(self.n_groups)]
        df = np.empty((self.n_groups, f0.size))
        for g, f in enumerate(self.workers(self.fun, points)):
            df[g] = np.atleast_1d(f) - f0
        dx = np.zeros(x.size)
        for g in range(self.n_groups):
            cols = self.groups == g
            dx[cols] = points[g][cols] - x[cols]
        data = quotients(df.ravel(), self.flat_entry, dx, self.indices)
        if self.dense:
            J = np.zeros(self.shape)
            J[self.rows, self.indices] = data
            return J
        J = sparse.csr_matrix((data, self.indices, self.indptr), shape=self.shape)
        J.has_canonical_format = True  # (the structure's: its duplicates summed, its indices sorted)
        return J
