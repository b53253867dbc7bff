"""Step-response characteristics as MATLAB's ``stepinfo`` defines them, interpolated between samples.

For a response y(t) to a step from yinit to yfinal at t = 0 (d = yfinal - yinit):
rise time from 10 % to 90 % of d; settling time: when e(t) = |y(t) - yfinal| last falls below
2 % of the peak of e(t); overshoot and undershoot in % of |d|; peak = max |y| and its time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class StepInfo:
    """MATLAB ``stepinfo`` of one step response (its default 10-90 % rise, 2 % settling).

    Attributes
    ----------
    rise_time : float
        Rise time (s).
    settling_time : float
        Settling time (s; inf when it never settles).
    overshoot_pct : float
        Overshoot (% of the step).
    undershoot_pct : float
        Undershoot (% of the step).
    peak : float
        Peak absolute value.
    peak_time : float
        Time of the peak (s).
    steady_state_error : float
        Final value's distance from the target.
    """

    rise_time: float
    settling_time: float
    overshoot_pct: float
    undershoot_pct: float
    peak: float
    peak_time: float
    steady_state_error: float


def _first_crossing(t: np.ndarray, z: np.ndarray, level: float) -> float:
    """First time the rising signal z reaches ``level`` (linear interpolation); nan if never."""
    idx = np.flatnonzero(z >= level)
    if idx.size == 0:
        return math.nan
    k = int(idx[0])
    if k == 0:
        return float(t[0])
    z0, z1 = z[k - 1], z[k]
    return float(t[k - 1] + (level - z0) / (z1 - z0) * (t[k] - t[k - 1]))


def stepinfo(
    t,
    y,
    yinit: float = 0.0,
    yfinal: float | None = None,
    target: float | None = None,
    settling_threshold: float = 0.02,
    rise_limits: tuple[float, float] = (0.1, 0.9),
) -> StepInfo:
    """Characteristics of the step response ``y`` at times ``t`` (t[0] = the step).

    ``yfinal`` defaults to the last sample (as stepinfo(y, t)); ``target`` (the commanded
    value) gives the steady-state error |target - yfinal|.
    """
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    yf = float(y[-1]) if yfinal is None else float(yfinal)
    d = yf - yinit
    if d == 0.0:
        return StepInfo(math.nan, math.nan, math.nan, math.nan, float(np.max(np.abs(y))), float(t[0]), 0.0)
    s = 1.0 if d > 0 else -1.0
    z = s * (y - yinit) / abs(d)  # normalised: 0 -> 1
    t_lo = _first_crossing(t, z, rise_limits[0])
    t_hi = _first_crossing(t, z, rise_limits[1])
    rise = t_hi - t_lo
    e = np.abs(y - yf)
    thr = settling_threshold * float(np.max(e))
    above = np.flatnonzero(e > thr)
    if above.size == 0:
        settle = 0.0
    else:
        k = int(above[-1])
        if k + 1 >= len(t):
            settle = math.nan
        else:
            e0, e1 = e[k], e[k + 1]
            settle = float(t[k] + (e0 - thr) / (e0 - e1) * (t[k + 1] - t[k])) - float(t[0])
    over = 100.0 * max(0.0, float(np.max(z)) - 1.0)
    under = 100.0 * max(0.0, -float(np.min(z)))
    ip = int(np.argmax(np.abs(y)))
    sse = abs((target if target is not None else yf) - yf)
    return StepInfo(rise, settle, over, under, float(abs(y[ip])), float(t[ip] - t[0]), sse)
