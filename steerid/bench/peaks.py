"""The peak detector of peak value control, one compiled step shared by the offline detector
(:func:`steerid.bench.criteria.peaks`) and the bench's online PVC loop (:mod:`steerid.bench.sim`).

A high point is confirmed when the signal has fallen ``threshold`` below it, a low point when it
has risen ``threshold`` above it; noise smaller than the threshold makes no peak, and the start
of a record is not an extreme.
"""

from __future__ import annotations

import numpy as np
from numba import njit

# state: [looking (+1 high, -1 low, 0 undecided), y_max, i_max, y_min, i_min, peak value, peak index]
STATE_SIZE = 7


@njit(cache=True, nogil=True, error_model="numpy")
def new_state(y0: float) -> np.ndarray:
    st = np.zeros(STATE_SIZE)
    st[1] = y0
    st[3] = y0
    return st


@njit(cache=True, nogil=True, error_model="numpy")
def peak_step(st: np.ndarray, i: int, y: float, threshold: float) -> int:
    """Feed sample ``i`` with value ``y``; +1 when a high point is confirmed, -1 a low point, else 0
    (the confirmed peak's value and index are left in st[5], st[6])."""
    if y > st[1]:
        st[1] = y
        st[2] = i
    if y < st[3]:
        st[3] = y
        st[4] = i
    if st[0] == 0:
        if y - st[3] > threshold:
            st[0] = 1
            st[1] = y
            st[2] = i
        elif st[1] - y > threshold:
            st[0] = -1
            st[3] = y
            st[4] = i
    elif st[0] > 0 and st[1] - y > threshold:
        st[5] = st[1]
        st[6] = st[2]
        st[0] = -1
        st[3] = y
        st[4] = i
        return 1
    elif st[0] < 0 and y - st[3] > threshold:
        st[5] = st[3]
        st[6] = st[4]
        st[0] = 1
        st[1] = y
        st[2] = i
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
            hi[nh] = int(st[6])
            nh += 1
        elif ev < 0:
            lo[nl] = int(st[6])
            nl += 1
    return hi[:nh], lo[:nl]
