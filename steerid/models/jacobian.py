"""A sparse Jacobian's entries from its finite differences, its normal matrix J'J and its gradient J'f, as
scipy computes them.

An output-error fit of packed shots has a tall Jacobian (120,000 rows, tens of columns, a few nonzeros a
row), and every step of its solver (core/trf.py) needs J'J. scipy forms ``J.T @ J`` by converting J to CSC,
counting the product's nonzeros and then multiplying: on such a Jacobian that costs about as much as one of
its simulations. The kernels here read J's CSR arrays once. Each entry is summed over J's rows in ascending
order, the order scipy's ``csc_matmat`` and ``csc_matvec`` add them in, so the answers are scipy's to the bit
(tests/test_jacobian.py holds them to it). The entries themselves are the residuals' changes over the steps,
gathered in one pass (:func:`quotients`, NumPy's two ``take`` and a division otherwise).

Examples
--------
>>> import numpy as np
>>> from scipy import sparse
>>> J = sparse.csr_matrix(np.array([[1.0, 2.0, 0.0], [0.0, 3.0, 4.0]]))
>>> normal(J)
array([[ 1.,  2.,  0.],
       [ 2., 13., 12.],
       [ 0., 12., 16.]])
>>> gradient(J, np.array([1.0, -1.0]))
array([ 1., -1., -4.])
"""

from __future__ import annotations

import numpy as np
from numba import njit
from scipy import sparse


@njit(cache=True, nogil=True, error_model="numpy")
def _leading(indptr, indices, n):
    """How many columns 0, 1, ... every row stores first (a packed fit's physical parameters: every row has them)."""
    lead = n
    for r in range(indptr.size - 1):
        a, end = indptr[r], indptr[r + 1]
        k = 0
        while k < lead and a + k < end and indices[a + k] == k:
            k += 1
        lead = k
        if lead == 0:
            break
    return lead


@njit(cache=True, nogil=True, error_model="numpy")
def _normal_csr(indptr, indices, data, n):
    """J'J of the CSR arrays of J (n columns; each row's column indices ascending, none twice). The columns every
    row leads with are addressed by their place in the row (twice as fast as through the indices, the same sums)."""
    lead = _leading(indptr, indices, n)
    N = np.zeros((n, n))
    for r in range(indptr.size - 1):
        a, end = indptr[r], indptr[r + 1]
        d = a + lead
        for u in range(a, d):
            i, v = u - a, data[u]
            for w in range(u, d):
                N[i, w - a] += v * data[w]
            for w in range(d, end):
                N[i, indices[w]] += v * data[w]
        for u in range(d, end):
            i, v = indices[u], data[u]
            for w in range(u, end):
                N[i, indices[w]] += v * data[w]
    for i in range(n):
        for j in range(i + 1, n):
            N[j, i] = N[i, j]
    return N


@njit(cache=True, nogil=True, error_model="numpy")
def _gradient_csr(indptr, indices, data, f, n):
    """J'f of the CSR arrays of J (n columns)."""
    g = np.zeros(n)
    for r in range(indptr.size - 1):
        fr = f[r]
        for u in range(indptr[r], indptr[r + 1]):
            g[indices[u]] += data[u] * fr
    return g


@njit(cache=True, nogil=True, error_model="numpy")
def quotients(df, entry, dx, col):
    """``df[entry] / dx[col]``: a Jacobian's stored entries from the flattened residual changes ``df`` (the place
    of each entry's change in it, ``entry``) and the steps ``dx`` of the unknowns (each entry's column, ``col``)."""
    out = np.empty(entry.size)
    for e in range(entry.size):
        out[e] = df[entry[e]] / dx[col[e]]
    return out


def _canonical_csr(J) -> bool:
    return sparse.issparse(J) and J.format == "csr" and J.has_canonical_format


def normal(J) -> np.ndarray:
    """J'J as a dense array, from a sparse or dense ``J``."""
    if _canonical_csr(J):
        return _normal_csr(J.indptr, J.indices, J.data, J.shape[1])
    N = J.T @ J
    return N.toarray() if sparse.issparse(N) else np.asarray(N)


def gradient(J, f: np.ndarray) -> np.ndarray:
    """J'f as a one-dimensional array, from a sparse or dense ``J``."""
    f = np.asarray(f, float)
    if _canonical_csr(J):
        return _gradient_csr(J.indptr, J.indices, J.data, f, J.shape[1])
    return np.asarray(J.T @ f).ravel()
