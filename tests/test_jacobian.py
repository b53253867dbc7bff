"""The sparse Jacobian's kernels (steerid.models.jacobian) against scipy's own products, to the bit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import sparse

from steerid.core.fdjac import Differences
from steerid.models.jacobian import gradient, normal, quotients


def _shots_like(rng, rows: int, dense: int, windows: int) -> sparse.csr_matrix:
    """A Jacobian shaped as a packed fit's: ``dense`` columns in every row, then each row's window (some rows
    also the window before it), random values over several decades."""
    cols = []
    for r in range(rows):
        k = dense + r * windows // rows
        cols.append(list(range(dense)) + ([k - 1] if k > dense and rng.random() < 0.3 else []) + [k])
    indptr = np.cumsum([0] + [len(c) for c in cols])
    indices = np.concatenate([np.array(c) for c in cols]).astype(np.int32)
    data = rng.standard_normal(indices.size) * 10.0 ** rng.uniform(-6, 3, indices.size)
    return sparse.csr_matrix((data, indices, indptr), shape=(rows, dense + windows))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_normal_and_gradient_are_scipys_to_the_bit(seed):
    rng = np.random.default_rng(seed)
    J = _shots_like(rng, 3000, 4 + seed, 12)
    assert J.has_canonical_format
    f = rng.standard_normal(J.shape[0])
    want_N = (J.T @ J).toarray()
    got_N = normal(J)
    assert got_N.shape == want_N.shape
    assert np.array_equal(got_N, want_N)  # (the same products summed in the same order)
    assert np.array_equal(gradient(J, f), J.T.dot(f))


def test_rows_without_a_common_lead():
    """A Jacobian whose rows share no leading columns (some rows empty) is summed through its indices alone."""
    rng = np.random.default_rng(11)
    J = sparse.random(500, 9, density=0.3, format="csr", random_state=rng)
    J = J[np.r_[0:100, 400:500]]  # (fewer rows)
    J = sparse.vstack([J, sparse.csr_matrix((3, 9))], format="csr")
    J.sort_indices()
    assert J.has_canonical_format
    assert np.array_equal(normal(J), (J.T @ J).toarray())


def test_other_forms_take_scipys_products():
    rng = np.random.default_rng(5)
    J = _shots_like(rng, 400, 3, 5)
    dense = J.toarray()
    f = rng.standard_normal(J.shape[0])
    np.testing.assert_allclose(normal(dense), dense.T @ dense, rtol=1e-12, atol=0)
    np.testing.assert_allclose(gradient(dense, f), dense.T @ f, rtol=1e-12, atol=0)
    # a CSR matrix with an entry stored twice (not canonical): the product of what it means, J'J of its sums
    twice = sparse.csr_matrix(
        (np.array([1.0, 2.0, 3.0, 4.0]), np.array([0, 0, 1, 1], dtype=np.int32), np.array([0, 2, 4])), shape=(2, 2)
    )
    assert not twice.has_canonical_format
    m = twice.toarray()  # [[3, 0], [0, 7]]
    np.testing.assert_array_equal(normal(twice), m.T @ m)
    np.testing.assert_array_equal(gradient(twice, np.array([1.0, 1.0])), m.T @ np.ones(2))
    np.testing.assert_array_equal(normal(J.tocsc()), (J.T @ J).toarray())


def test_quotients_are_numpys_take_and_divide():
    rng = np.random.default_rng(3)
    df = rng.standard_normal(5000)
    entry = rng.integers(0, df.size, 2000).astype(np.intp)
    dx = rng.uniform(1e-9, 1e-3, 40)
    col = rng.integers(0, dx.size, entry.size).astype(np.int32)
    assert np.array_equal(quotients(df, entry, dx, col), np.take(df, entry) / np.take(dx, col))


def test_differences_jacobian_is_canonical_and_scipys():
    """The finite-difference Jacobian comes back as canonical CSR (the kernels' form), with scipy's entries."""
    from scipy.optimize._numdiff import approx_derivative

    rng = np.random.default_rng(7)
    S = _shots_like(rng, 600, 3, 6)
    A = S.toarray()
    x0 = rng.uniform(0.5, 2.0, S.shape[1])

    def fun(x):
        return np.sin(A @ x) + 0.1 * (A @ x) ** 2

    bounds = (np.full(x0.size, -np.inf), np.full(x0.size, np.inf))
    d = Differences(fun, S != 0, bounds)
    J = d.jac(x0)
    assert J.format == "csr" and J.has_canonical_format
    ref = approx_derivative(fun, x0, method="2-point", sparsity=S != 0, bounds=bounds)
    np.testing.assert_array_equal(J.toarray(), ref.toarray())
    np.testing.assert_array_equal(normal(J), (J.T @ J).toarray())
