"""The two thread pools of one steerid process: fits side by side, and a Jacobian's columns.

The simulation kernels release the GIL, so two threads keep the machines' two cores busy. Independent
fits (diagnose's candidates, fit-load's windowed and whole-experiment refinements) run on :func:`tasks`;
the finite-difference columns of any one fit run on :func:`columns`, a pool of their own, so that a fit
running on a task thread never waits for a thread that waits for it. ``STEERID_THREADS`` caps both
(1: everything in the calling thread).
"""

from __future__ import annotations

import contextlib
import os
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from typing import Callable

_POOLS: dict[str, ThreadPoolExecutor | None] = {}
_LOCK = threading.Lock()
TASK_PREFIX = "steerid-task"
JAC_PREFIX = "steerid-jac"


def n_threads() -> int:
    """Threads per pool: the cores, at most 2, at most STEERID_THREADS."""
    n = min(2, os.cpu_count() or 1)
    try:
        n = min(n, int(os.environ.get("STEERID_THREADS", n)))
    except ValueError:
        pass
    return max(n, 1)


def _pool(name: str) -> ThreadPoolExecutor | None:
    with _LOCK:
        if name not in _POOLS:
            n = n_threads()
            _POOLS[name] = ThreadPoolExecutor(max_workers=n, thread_name_prefix=f"steerid-{name}") if n > 1 else None
        return _POOLS[name]


class _InThread:
    """An executor's map and submit run in the calling thread (one core, or already on a task thread)."""

    @staticmethod
    def map(fn, *iterables):
        return list(map(fn, *iterables))

    @staticmethod
    def submit(fn, *args, **kwargs):
        fut: Future = Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 (handed to whoever asks for the result)
            fut.set_exception(exc)
        return fut


def tasks():
    """The executor for independent fits (``map`` and ``submit``). On a task thread itself, the calling
    thread: a task that waited for tasks queued behind it could wait for ever."""
    pool = _pool("task")
    if pool is None or threading.current_thread().name.startswith(TASK_PREFIX):
        return _InThread()
    return pool


def columns() -> Callable | None:
    """The map for a Jacobian's finite-difference columns (scipy's ``workers``), None on one core or on a
    columns thread itself (a map there could wait for the threads it occupies)."""
    pool = _pool("jac")
    if pool is None or threading.current_thread().name.startswith(JAC_PREFIX):
        return None
    return pool.map


def each(fn: Callable, items) -> list:
    """``[fn(x) for x in items]``, the calls side by side on the columns' threads (independent simulations outside
    a fit: an experiment's free run, a draw of the input's noise), the results in the items' order."""
    run = columns()
    return list(run(fn, items)) if run is not None else [fn(x) for x in items]


BLAS_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def one_blas_thread():
    """A context in which BLAS runs on one thread, unless the user chose its threads (one of BLAS_VARS set).

    steerid's matrices are small and its own two threads keep the cores busy: BLAS's threads beside them
    contend (diagnose on EMPS from Python: 25 s against 16 s with one BLAS thread). The command line sets
    the variables before numpy loads; the Python API, called where numpy is already loaded, limits here.
    """
    if any(v in os.environ for v in BLAS_VARS):
        return contextlib.nullcontext()
    from threadpoolctl import threadpool_limits

    return threadpool_limits(1, user_api="blas")
