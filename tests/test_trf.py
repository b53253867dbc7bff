"""core.trf: scipy's trust-region reflective subspace steps with the Gauss-Newton direction solved from the normal
matrix. The reference is scipy itself: its LSMR solver's iterates (the same algorithm, LSMR's solve inexact to
1e-6) and its exact solver's optimum."""

import numpy as np
import pytest
from scipy import sparse
from scipy.optimize import least_squares
from scipy.optimize._numdiff import approx_derivative

from steerid.core.lsq import fit, sparse_jacobian
from steerid.core.trf import minimize_normal


def _damped_cosine(seed=1):
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 4, 400)

    def model(x):
        return x[0] * np.exp(-x[1] * t) * np.cos(x[2] * t + x[3]) + x[4]

    y = model(np.array([2.0, 0.7, 3.0, 0.3, 0.1])) + 0.01 * rng.standard_normal(t.size)
    return lambda x: model(x) - y


def _shots(n_shots=8, seed=2):
    """Decays sharing a rate and a gain, each shot with its own initial value: a block-sparse Jacobian, as packed
    shots have (a shot's own unknown moves its samples only)."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2, 300)
    a0 = rng.uniform(0.5, 2.0, n_shots)
    u = rng.uniform(-1, 1, n_shots)

    def model(z):
        k, g, a = z[0], z[1], z[2:]
        return np.concatenate([a[i] * np.exp(-k * t) + g * u[i] * (1 - np.exp(-k * t)) for i in range(n_shots)])

    y = model(np.concatenate([[1.7, 0.8], a0])) + 0.005 * rng.standard_normal(n_shots * t.size)
    sp = np.zeros((n_shots * t.size, n_shots + 2))
    sp[:, :2] = 1
    for i in range(n_shots):
        sp[i * t.size : (i + 1) * t.size, 2 + i] = 1
    z0 = np.concatenate([[0.5, 0.2], np.ones(n_shots)])
    lb = np.concatenate([[0.0, -5.0], np.full(n_shots, -10.0)])
    ub = np.concatenate([[10.0, 5.0], np.full(n_shots, 10.0)])
    return (lambda z: model(z) - y), sp, z0, (lb, ub)


def _recording(fun):
    """``fun`` and the list of the points it was evaluated at."""
    seen = []

    def f(x):
        seen.append(np.array(x, copy=True))
        return fun(x)

    return f, seen


@pytest.mark.parametrize("low", [0.0, 0.12])  # the offset free, and held at its lower bound
def test_every_trial_point_is_scipys_lsmr_step(low):
    fun = _damped_cosine()

    def jac(x):
        return sparse.csr_matrix(approx_derivative(fun, x, method="2-point"))

    bounds = (np.array([0, 0, 0, -1, low]), np.array([5, 5, 5, 1, 1.0]))
    x0 = np.array([1, 1, 2.5, 0, 0.5])
    f_ref, ref_points = _recording(fun)
    ref = least_squares(f_ref, x0, jac=jac, bounds=bounds, x_scale="jac", tr_solver="lsmr")
    f_got, got_points = _recording(fun)
    got = minimize_normal(f_got, jac, x0, bounds)
    assert got.nfev == ref.nfev and got.njev == ref.njev
    assert got.success and ref.success
    assert len(got_points) == len(ref_points)
    for a, b in zip(got_points, ref_points):  # (LSMR's solve is inexact to about 1e-6 of the step)
        np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(got.cost, ref.cost, rtol=1e-9)
    # the bound held where the data want the offset below it
    assert (got.active_mask[4] == -1) == (low > 0.1)


def test_block_sparse_shots_reach_scipys_exact_optimum():
    fun, sp, z0, bounds = _shots()
    f, opts = sparse_jacobian(fun, sp, bounds, dense_max=0)
    assert opts["tr_solver"] == "normal"
    got = minimize_normal(f, opts["jac"], z0, bounds)
    dense = least_squares(
        fun, z0, jac=lambda z: approx_derivative(fun, z, method="2-point"), bounds=bounds, x_scale="jac", ftol=1e-12
    )
    assert got.success
    np.testing.assert_allclose(got.x, dense.x, rtol=1e-5, atol=1e-7)
    lsmr = least_squares(f, z0, jac=opts["jac"], bounds=bounds, x_scale="jac", tr_solver="lsmr")
    assert got.nfev <= lsmr.nfev + 2


def test_fit_takes_the_normal_step_for_a_tall_sparse_jacobian_and_reports_as_scipy():
    fun, sp, z0, bounds = _shots(12)
    res = fit(fun, z0, bounds=bounds, jac_sparsity=sp, dense_max=0)
    ref = least_squares(fun, z0, jac_sparsity=sp, bounds=bounds, x_scale="jac", tr_solver="lsmr")
    assert res.success and res.status > 0
    np.testing.assert_allclose(res.x, ref.x, rtol=1e-5, atol=1e-7)
    assert sparse.issparse(res.jac)
    assert np.all(np.isfinite(res.std)) and res.std[0] > 0


def test_non_finite_start_is_refused():
    with pytest.raises(ValueError, match="not finite"):
        minimize_normal(
            lambda x: np.array([np.nan, x[0]]), lambda x: np.eye(2)[:, :1], np.array([1.0]), (-np.ones(1), np.ones(1))
        )
