"""Compile (or load from numba's cache) every kernel: ``python -m steerid.models.warm`` (make install)."""

from __future__ import annotations

import numpy as np
from scipy import sparse

from .closed_loop import closed_loop, loop_outcome, loop_outcomes
from .ext_kernel import simulate_ext, simulate_ext_packed
from .jacobian import gradient, normal, quotients
from .layout import ext_array
from .kernel import kernel_params, simulate_zoh


def warm() -> None:
    """Compile (or load from numba's cache) every kernel, so that the first fit does not pay for it."""
    t = np.array([0.0, 0.01, 0.02])
    u = np.array([1.0, -1.0, 0.0])
    p = kernel_params(1.0, 0.1, 0.1, 1.0, 0.1, 5.0)
    simulate_zoh(t, u, 0.0, 0.0, p)
    o = np.array([0, 3], dtype=np.int64)
    for E in (ext_array(JM=1.0, A=1.0, TLIM=5.0), ext_array(JM=1.0, JL=1.0, A=1.0, MODE=2, GAP=0.1, TAUE=0.01)):
        simulate_ext_packed(
            t, o, t, u, o, np.zeros(1), np.zeros(1), E, 0.0, np.zeros(1), np.zeros(1, np.int64), np.zeros(1)
        )
        simulate_ext(t, u, t, 0.0, 0.0, E, 0.0, 0.0)
    # the closed loop as fit-load's replays, simulate and tune-pid run it: their wrappers (core/pid.py,
    # tune/scenario.py) pass these types, so that this is the one signature compiled
    closed_loop(
        ext_array(JM=1.0, A=1.0, TLIM=5.0),
        0.0,
        1.0,
        0.1,
        0.01,
        0.0,
        0,
        1,
        1.0,
        0.0,
        0.0,
        100.0,
        t,
        t[:1].copy(),
        u[:1].copy(),
        24.0,
        0.0,
        0.0,
        1.0,
        1.0,
    )
    # a fit's sparse Jacobian as core.fdjac builds it (int32 indices, as scipy's CSR): its entries, J'J and J'f
    ptr, col = np.array([0, 2, 3], dtype=np.int32), np.array([0, 1, 1], dtype=np.int32)
    data = quotients(np.ones(6), np.array([0, 3, 4], dtype=np.intp), np.ones(2), col)
    J = sparse.csr_matrix((data, col, ptr), shape=(2, 2))
    normal(J)
    gradient(J, np.ones(2))
    i = np.array([0], dtype=np.int64)
    loop_outcome(t, u, u, u, u, 24.0, 1.0, 0.1, 0.01, 10.0, 0.0, 0.0, t[:1].copy(), u[:1].copy(), i, i + 2, i, i + 2)
    Es = np.stack([ext_array(JM=1.0, A=1.0, TLIM=5.0)] * 2)
    loop_outcomes(
        Es,
        np.zeros(2),
        1.0,
        0.1,
        0.01,
        0.0,
        0,
        1,
        1.0,
        0.0,
        0.0,
        100.0,
        t,
        t[:1].copy(),
        u[:1].copy(),
        24.0,
        0.0,
        0.0,
        1.0,
        1.0,
        1.0,
        0.1,
        10.0,
        0.0,
        t[:1].copy(),
        u[:1].copy(),
        i,
        i + 2,
        i,
        i + 2,
    )


if __name__ == "__main__":
    warm()
