"""A compiled closed loop for tuning: the discrete PID of recordings-format.md on any model.

Every 1/rate the controller reads the (quantised) encoder, computes
u = kp e + ki sum(e dt) + kd d, clamps u to +-vmax (conditional anti-windup: it stops
integrating while clamped), and holds u until the next update; the drive applies it
``delay`` later (a delay below one controller period). d is the error's (or, with
``deriv_meas``, minus the measurement's) backward difference, through a first-order filter
of time constant ``tf`` (0: unfiltered, the contract's textbook PID). A trapezoidal profile
(``vprof``, ``aprof`` > 0) turns each new target into a rest-to-rest move that starts where
the profile is. The plant is the fine-step kernel (:mod:`.ext_kernel`). The pure-Python
:func:`steerid.core.pid.simulate_closed_loop` replays recorded logs at arbitrary log times;
tests/test_tune.py checks that both give the same loop.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .ext_kernel import _advance


@njit(cache=True, nogil=True)
def _trapezoid(D, v, a, t):
    s_abs = abs(D)
    if s_abs == 0.0 or t <= 0.0:
        return 0.0
    ta = v / a
    if s_abs < v * ta:
        ta = math.sqrt(s_abs / a)
        v = a * ta
    tc = (s_abs - v * ta) / v
    if t < ta:
        s = 0.5 * a * t * t
    elif t < ta + tc:
        s = 0.5 * v * ta + v * (t - ta)
    elif t < 2 * ta + tc:
        r = 2 * ta + tc - t
        s = s_abs - 0.5 * a * r * r
    else:
        s = s_abs
    return s if D >= 0 else -s


@njit(cache=True, nogil=True)
def closed_loop(E, delay, kp, ki, kd, tf, deriv_meas, aw_cond, rate, n_ticks, n_sub, t_ref, ref, vmax,
                theta0, quantum, vprof, aprof):
    """Simulate ``n_ticks`` controller periods; log ``n_sub`` times per period.

    Returns (t, position, speed, voltage applied by the controller, setpoint) at the log
    times, and per tick (error, controller output before the clamp).
    """
    dt = 1.0 / rate
    n_log = n_ticks * n_sub + 1
    t_log = np.empty(n_log)
    pos = np.empty(n_log)
    spd = np.empty(n_log)
    volt = np.empty(n_log)
    sp_log = np.empty(n_log)
    e_tick = np.empty(n_ticks)
    raw_tick = np.empty(n_ticks)
    st = np.zeros(6)
    st[0] = theta0
    st[2] = theta0
    integ = 0.0
    e_prev = 0.0
    y_prev = 0.0
    d_f = 0.0
    u_hold = 0.0
    applied = 0.0
    target = ref[0]
    start_pos = ref[0]
    start_t = t_ref[0]
    kref = 0
    t0 = 0.0
    sp = ref[0]
    for k in range(n_ticks):
        t = t0 + k * dt
        while kref + 1 < ref.shape[0] and t_ref[kref + 1] <= t + 1e-12:
            kref += 1
        new = ref[kref]
        if vprof > 0.0:
            if new != target:
                start_pos = start_pos + _trapezoid(target - start_pos, vprof, aprof, t - start_t)
                start_t = t
                target = new
            sp = start_pos + _trapezoid(target - start_pos, vprof, aprof, t - start_t)
        else:
            sp = new
        y = math.floor(st[0] / quantum) * quantum if quantum > 0.0 else st[0]
        e = sp - y
        if k == 0:
            e_prev = e
            y_prev = y
        dd = (e - e_prev) / dt if deriv_meas == 0 else -(y - y_prev) / dt
        if tf > 0.0:
            a = tf / (tf + dt)
            d_f = a * d_f + (1.0 - a) * dd
        else:
            d_f = dd
        cand = integ + e * dt
        u = kp * e + ki * cand + kd * d_f
        raw_tick[k] = u
        e_tick[k] = e
        if abs(u) > vmax:
            u = vmax if u > 0 else -vmax
            if aw_cond == 0:
                integ = cand
        else:
            integ = cand
        e_prev = e
        y_prev = y
        u_hold = u
        if delay <= 0.0:
            applied = u
        # log the state at the tick (before advancing), then advance the period in n_sub pieces
        i0 = k * n_sub
        for j in range(n_sub):
            tj = t + j * dt / n_sub
            t_log[i0 + j] = tj
            pos[i0 + j] = st[0]
            spd[i0 + j] = st[1]
            volt[i0 + j] = u_hold
            sp_log[i0 + j] = sp
            h = dt / n_sub
            if delay > 0.0:
                ts = t + delay
                if tj < ts < tj + h:
                    _advance(st, applied, ts - tj, E)
                    applied = u_hold
                    _advance(st, applied, tj + h - ts, E)
                    continue
                if ts <= tj:
                    applied = u_hold
            _advance(st, applied, h, E)
    t_log[n_log - 1] = t0 + n_ticks * dt
    pos[n_log - 1] = st[0]
    spd[n_log - 1] = st[1]
    volt[n_log - 1] = u_hold
    sp_log[n_log - 1] = sp
    return t_log, pos, spd, volt, sp_log, e_tick, raw_tick
