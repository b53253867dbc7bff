"""core.fdjac against scipy's own finite differences, and core.threads' nesting rule."""

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from scipy import sparse
from scipy.optimize._numdiff import approx_derivative

from steerid.core import threads
from steerid.core.fdjac import Differences


def _problem(seed):
    """Residuals of 3 shared unknowns and 5 per-block unknowns (each moves its own block of rows), nonlinear."""
    rng = np.random.default_rng(seed)
    m, blocks = 60, 5
    block = np.repeat(np.arange(blocks), m // blocks)
    A = rng.normal(size=(m, 3))

    def fun(z):
        p, w = z[:3], z[3:]
        return np.sin(A @ p) * np.exp(0.3 * w[block]) + p[0] * w[block] ** 2

    S = np.zeros((m, 3 + blocks))
    S[:, :3] = 1.0
    S[np.arange(m), 3 + block] = 1.0
    return fun, S, rng


@pytest.mark.parametrize("rel_step", [None, 1e-4])
@pytest.mark.parametrize("dense", [False, True])
def test_differences_are_scipys(rel_step, dense):
    fun, S, rng = _problem(1)
    x = rng.normal(size=S.shape[1])
    lb, ub = np.full(x.size, -np.inf), np.full(x.size, np.inf)
    lb[0], ub[4] = x[0], x[4]  # two unknowns at a bound: their steps go the other way (scipy's 1-sided rule)
    lb[6] = x[6] - 1e-12  # and one whose forward step is cut to the distance left
    ub[6] = x[6] + 1e-12
    ref = approx_derivative(
        fun, x, method="2-point", rel_step=rel_step, bounds=(lb, ub), sparsity=sparse.csr_matrix(S)
    ).toarray()
    d = Differences(fun, sparse.csr_matrix(S), (lb, ub), rel_step, dense=dense)
    d(x)  # remembered as the Jacobian's f0
    J = d.jac(x)
    J = J if dense else J.toarray()
    np.testing.assert_allclose(J, ref, rtol=1e-12, atol=1e-14)
    assert np.count_nonzero(J[:, 3:]) == S.shape[0]  # the structure kept: one per-block entry a row


def test_differences_on_threads_are_the_same():
    fun, S, rng = _problem(2)
    x = rng.normal(size=S.shape[1])
    bounds = (np.full(x.size, -np.inf), np.full(x.size, np.inf))
    with ThreadPoolExecutor(2) as pool:
        a = Differences(fun, S, bounds, workers=pool.map).jac(x).toarray()
    b = Differences(fun, S, bounds).jac(x).toarray()
    assert np.array_equal(a, b)


def test_a_task_that_waits_for_tasks_does_not_wait_for_ever(monkeypatch):
    monkeypatch.setattr(threads, "n_threads", lambda: 2)
    monkeypatch.setattr(threads, "_POOLS", {})
    names = []

    def inner():
        names.append(threading.current_thread().name)
        return 1

    def outer():
        # both task threads busy with outer(): the inner tasks run where they are asked for
        return sum(threads.tasks().map(lambda _: inner(), range(3)))

    out = list(threads.tasks().map(lambda _: outer(), range(2)))
    assert out == [3, 3]
    assert all(n.startswith(threads.TASK_PREFIX) for n in names)


def test_one_thread_runs_in_the_caller(monkeypatch):
    monkeypatch.setenv("STEERID_THREADS", "1")
    monkeypatch.setattr(threads, "_POOLS", {})
    assert threads.columns() is None
    fut = threads.tasks().submit(lambda: threading.current_thread().name)
    assert fut.result() == threading.current_thread().name


def test_the_schur_step_is_the_least_squares_step():
    """gauss_newton_step through the Schur complement of the initial states' diagonal block: the step lstsq
    takes, as the whole-matrix route gives it; and both refuse a problem that does not determine its step."""
    from steerid.core.oe import gauss_newton_step

    rng = np.random.default_rng(3)
    m, p, k = 400, 3, 30
    rows = np.arange(m)
    J = np.zeros((m, p + k))
    J[:, :p] = rng.normal(size=(m, p)) * [1.0, 1e3, 1e-3]  # badly scaled parameters
    J[rows, p + rows % k] = rng.normal(size=m)
    r = rng.normal(size=m)
    z = rng.normal(size=p + k)
    N, g = J.T @ J, J.T @ r
    ref = -np.linalg.lstsq(J, r, rcond=None)[0]
    for n_dense in (p, None):
        np.testing.assert_allclose(
            gauss_newton_step(N, g, z, None, None, n_dense=n_dense), ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max()
        )
    J[:, 1] = 2.0 * J[:, 0]  # two parameters the data cannot tell apart
    N, g = J.T @ J, J.T @ r
    assert gauss_newton_step(N, g, z, None, None, n_dense=p) is None
    assert gauss_newton_step(N, g, z, None, None) is None


@pytest.mark.parametrize("which", ["example", "emps"])
@pytest.mark.slow
def test_threads_do_not_change_an_answer(which, monkeypatch):
    """fit-load on one thread and on two (Jacobian columns, refinements, leave-outs and free runs side by side):
    the same numbers to the last bit."""
    from support import EMPS, EXAMPLE
    from steerid.io.recordings import read_set
    from steerid.load.fit import fit_load
    from steerid.motor.fit import fit_motor
    from steerid.models.params import Extension, Model

    rset = read_set(EXAMPLE if which == "example" else EMPS)
    kw = {"holdout": ("validation-pulses",)} if which == "emps" else {}
    if which == "example":
        mf = fit_motor(rset)
        exts = (Extension("current-limit", {"current_limit": mf.current_limit}),) if mf.current_limit else ()
        kw.update(motor=Model(mf.motor, extensions=exts), motor_std=dict(mf.std))
    runs = []
    for n in (1, 2):
        monkeypatch.setattr(threads, "n_threads", lambda n=n: n)
        monkeypatch.setattr(threads, "_POOLS", {})
        res = fit_load(rset, **kw)
        runs.append((res.result.x, res.result.std, [(q.id, q.rms, q.fit_pct) for q in res.quality]))
    (x1, s1, q1), (x2, s2, q2) = runs
    assert np.array_equal(x1, x2) and np.array_equal(s1, s2)
    assert q1 == q2
