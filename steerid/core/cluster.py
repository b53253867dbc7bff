"""A Dask distributed scheduler as an executor: batch's sets and diagnose's candidate fits on a cluster.

Install the ``dask`` extra (``pip install 'steerid[dask]'``) and give the scheduler's address
(``tcp://host:8786``); every worker needs steerid installed. The executor's ``map`` and ``submit`` are
concurrent.futures' own, so the callers treat a cluster and a local pool alike.
"""

from __future__ import annotations

from concurrent.futures import Executor
from typing import Callable

from ..errors import InputError


def dask_executor(scheduler: str, option: str = "--scheduler") -> tuple[Executor, Callable[[], None], str]:
    """(executor, close, description) of the Dask scheduler at ``scheduler``.

    Raises InputError (naming ``option``) when the ``distributed`` package is missing or the scheduler does not
    answer within 20 s."""
    try:
        from distributed import Client
    except ImportError:
        raise InputError(f"{option} needs the 'distributed' package: pip install 'steerid[dask]'") from None
    try:
        client = Client(scheduler, timeout=20)
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"{option} {scheduler}: cannot connect ({exc})") from None
    n = len(client.scheduler_info().get("workers", {}))
    return client.get_executor(pure=False), client.close, f"Dask scheduler {scheduler} ({n} workers)"
