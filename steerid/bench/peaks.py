"""The peak detector of peak value control, one compiled step shared by the offline detector
(:func:`steerid.bench.criteria.peaks`) and the bench's online PVC loop (:mod:`steerid.bench.sim`).

A high point is confirmed when the signal has fallen ``threshold`` below it, a low point when it
has risen ``threshold`` above it; noise smaller than the threshold makes no peak, and the start
of a record is not an extreme.
"""

from __future__ import annotations

import numpy as np
from numba import njit

# state: what it looks for (+1 a high point, -1 a low one, 0 undecided), the highest value since and its index,
# the lowest and its index, the last confirmed peak's value and index
P_LOOKING, P_MAX, P_IMAX, P_MIN, P_IMIN, P_PEAK, P_IPEAK = 0, 1, 2, 3, 4, 5, 6
STATE_SIZE = 7


@njit(cache=True, nogil=True, error_model="numpy")
def new_state(y0: float) -> np.ndarray:
    st = np.zeros(STATE_SIZE)
    st[P_MAX] = y0
    st[P_MIN] = y0
    return st


@njit(cache=True, nogil=True, error_model="numpy")
def peak_step(st: np.ndarray, i: int, y: float, threshold: float) -> int:
    """Feed sample ``i`` with value ``y``; +1 when a high point is confirmed, -1 a low point, else 0
    (the confirmed peak's value and index are left in st[P_PEAK], st[P_IPEAK])."""
    if y > st[P_MAX]:
        st[P_MAX] = y
        st[P_IMAX] = i
    if y < st[P_MIN]:
        st[P_MIN] = y
        st[P_IMIN] = i
    if st[P_LOOKING] == 0:
        if y - st[P_MIN] > threshold:
            st[P_LOOKING] = 1
            st[P_MAX] = y
            st[P_IMAX] = i
        elif st[P_MAX] - y > threshold:
            st[P_LOOKING] = -1
            st[P_MIN] = y
            st[P_IMIN] = i
    elif st[P_LOOKING] > 0 and st[P_MAX] - y > threshold:
        st[P_PEAK] = st[P_MAX]
        st[P_IPEAK] = st[P_IMAX]
        st[P_LOOKING] = -1
        st[P_MIN] = y
        st[P_IMIN] = i
        return 1
    elif st[P_LOOKING] < 0 and y - st[P_MIN] > threshold:
        st[P_PEAK] = st[P_MIN]
        st[P_IPEAK] = st[P_IMIN]
        st[P_LOOKING] = 1
        st[P_MAX] = y
        st[P_IMAX] = i
        return -1
    return 0


@njit(cache=True, nogil=True, error_model="numpy")
def find_peaks(y: np.ndarray, threshold: float):
    """Indices of the confirmed high points and low points of ``y``."""
    hi = np.empty(len(y), np.int64)
    lo = np.empty(len(y), np.int64)
    nh = nl = 0
    if len(y) == 0:
        return hi[:0], lo[:0]
    st = new_state(y[0])
    for i in range(1, len(y)):
        ev = peak_step(st, i, y[i], threshold)
        if ev > 0:
            hi[nh] = int(st[P_IPEAK])
            nh += 1
        elif ev < 0:
            lo[nl] = int(st[P_IPEAK])
            nl += 1
    return hi[:nh], lo[:nl]
