"""A compiled closed loop for tuning: the discrete PID of docs/recordings.md on any model.

Every 1/rate the controller reads the (quantised) encoder, computes
u = kp (bw r - y) + ki sum(e dt) + kd d (+ a friction compensation), clamps u to +-vmax
(conditional anti-windup: it stops
integrating while clamped), and holds u until the next update; the drive applies it
``delay`` later. d is the error's (or, with
``deriv_meas``, minus the measurement's) backward difference, through a first-order filter
of time constant ``tf`` (0: unfiltered, docs/recordings.md's textbook PID). A trapezoidal profile
(``vprof``, ``aprof`` > 0) turns each new target into a rest-to-rest move that starts where
the profile is. The plant is the fine-step kernel (:mod:`.ext_kernel`); the log times are arbitrary, so the
same loop replays recorded logs (fit-load, tune-pid's baseline, simulate) and runs tuning
scenarios.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .ext_kernel import _advance_p, _exact_params, _rigid_exact
from .kernel import N_CACHE
from .layout import N_S, S_KEY, S_THL, S_THM, S_WM, X_DRIFT, X_TNOW, X_TSESS

# the loop's events, at one instant in this order: a delayed output reaches the plant, the controller updates, a
# sample is logged
EV_APPLY, EV_UPDATE, EV_LOG = 0, 1, 2


@njit(cache=True, nogil=True, error_model="numpy")
def trapezoid_distance(D, v, a, t):
    """Distance travelled after ``t`` by a rest-to-rest trapezoidal move of ``D`` (speed v, acceleration a)."""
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


@njit(cache=True, nogil=True, error_model="numpy")
def _setpoint(state, t, t_ref, ref, vprof, aprof):
    """The controller's setpoint at ``t``; state = [target, move start, move start time]."""
    k = np.searchsorted(t_ref, t, side="right") - 1
    target = ref[k if k > 0 else 0]
    if vprof <= 0.0:
        return target
    if target != state[0]:  # a new target: start a move from where the profile is now
        state[1] = state[1] + trapezoid_distance(state[0] - state[1], vprof, aprof, t - state[2])
        state[2] = t
        state[0] = target
    return state[1] + trapezoid_distance(state[0] - state[1], vprof, aprof, t - state[2])


@njit(cache=True, nogil=True, error_model="numpy")
def closed_loop(
    E,
    delay,
    kp,
    ki,
    kd,
    tf,
    deriv_meas,
    aw_cond,
    bw,
    uf,
    dband,
    rate,
    t_log,
    t_ref,
    ref,
    vmax,
    theta0,
    quantum,
    vprof,
    aprof,
):
    """Run the loop from t_log[0] to t_log[-1] and sample it at ``t_log``.

    ``bw`` weights the setpoint in the proportional term (kp (bw r - y); 1: the textbook PID);
    ``uf`` > 0 adds a Coulomb friction compensation of ``uf`` volts in the direction of the error
    while |e| exceeds ``dband`` (0: none).

    Controller updates fall at t_log[0] + k / rate; an update and a log sample at the same
    instant (within 1 ns) are one instant, the update first. Returns position, speed, the
    controller's held output and the setpoint at the log times, and per update its time, the
    error and the output before the clamp.
    """
    dt = 1.0 / rate
    t0 = t_log[0]
    t_end = t_log[-1]
    n_ticks = int(math.floor((t_end - t0) / dt + 1e-9)) + 1
    n = t_log.shape[0]
    pos = np.empty(n)
    spd = np.empty(n)
    volt = np.empty(n)
    sp_log = np.empty(n)
    t_tick = np.empty(n_ticks)
    e_tick = np.empty(n_ticks)
    raw_tick = np.empty(n_ticks)
    st = np.zeros(N_S)
    p_exact, rigid = _exact_params(E), _rigid_exact(E)
    cc = np.full(N_CACHE, np.nan)  # the exact kernel's coefficient cache
    st[S_KEY + 3] = math.inf  # no exact link step cached yet
    st[S_THM] = theta0
    st[S_THL] = theta0
    sps = np.array([ref[0], ref[0], t_ref[0]])
    m = int(math.ceil(delay / dt)) + 3
    pend_t = np.empty(m)
    pend_u = np.empty(m)
    head = 0
    tail = 0
    integ = 0.0
    e_prev = 0.0
    y_prev = 0.0
    d_f = 0.0
    u_hold = 0.0
    applied = 0.0
    t_now = t0
    k = 0
    i = 0
    while k < n_ticks or i < n or head != tail:
        tk = t0 + k * dt if k < n_ticks else math.inf
        tl = t_log[i] if i < n else math.inf
        if tk <= tl + 1e-9:
            t_ev, kind = tk, EV_UPDATE
        else:
            t_ev, kind = tl, EV_LOG
        if head != tail and pend_t[head % m] <= t_ev:
            t_ev, kind = pend_t[head % m], EV_APPLY
        if t_ev > t_now:
            if E[X_DRIFT] != 0.0:  # (the caller's private copy: a drifting friction's session time)
                E[X_TNOW] = E[X_TSESS] + t_now
            _advance_p(st, applied, t_ev - t_now, E, p_exact, rigid, cc)
            t_now = t_ev
        if kind == EV_APPLY:
            applied = pend_u[head % m]
            head += 1
            continue
        if kind == EV_LOG:
            pos[i] = st[S_THM]
            spd[i] = st[S_WM]
            volt[i] = u_hold
            sp_log[i] = _setpoint(sps, t_now, t_ref, ref, vprof, aprof)
            i += 1
            continue
        y = math.floor(st[S_THM] / quantum) * quantum if quantum > 0.0 else st[S_THM]
        r = _setpoint(sps, t_now, t_ref, ref, vprof, aprof)
        e = r - y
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
        u = kp * (bw * r - y) + ki * cand + kd * d_f
        if uf > 0.0 and abs(e) > dband:
            u += uf if e > 0.0 else -uf
        t_tick[k] = t_now
        e_tick[k] = e
        raw_tick[k] = u
        if abs(u) > vmax:
            u = vmax if u > 0 else -vmax
            if aw_cond == 0:
                integ = cand
        else:
            integ = cand
        e_prev = e
        y_prev = y
        u_hold = u
        if delay > 0.0:
            if t_now + delay <= t_end:
                pend_t[tail % m] = t_now + delay
                pend_u[tail % m] = u
                tail += 1
        else:
            applied = u
        k += 1
    return pos, spd, volt, sp_log, t_tick, e_tick, raw_tick


@njit(cache=True, nogil=True, error_model="numpy")
def loop_outcome(t, y, u, e, raw, vmax, Q, R, dt, big, still, start, m_ts, m_target, m_i0, m_i1, m_k0, m_k1):
    """What a tuning run measures, from :func:`closed_loop`'s output (tune/scenario.py ``run``): whether
    it is finite, the index sum (Q e^2 + R clamp(raw)^2) dt, the largest |e|, the worst overshoot in %
    of its move (moves larger than ``still``, from ``start`` or the position at the move's time), each
    move's largest |e| over its ticks m_k0..m_k1, the peak demand and output, and the updates at the clamp.
    """
    n = y.shape[0]
    finite = True
    for i in range(n):
        if not math.isfinite(y[i]):
            finite = False
            break
    e_max = 0.0
    index = 0.0
    peak_d = 0.0
    sat = 0
    for k in range(e.shape[0]):
        a = abs(e[k])
        if not math.isfinite(a):
            finite = False
        if a > e_max:
            e_max = a
        r = raw[k]
        ar = abs(r)
        if ar > peak_d:
            peak_d = ar
        if ar > vmax:
            sat += 1
            r = vmax if r > 0 else -vmax
        index += Q * e[k] * e[k] + R * r * r
    peak_u = 0.0
    for i in range(n):
        if abs(u[i]) > peak_u:
            peak_u = abs(u[i])
    nm = m_ts.shape[0]
    finals = np.empty(nm)
    over = 0.0
    h = t[1] - t[0] if n > 1 else 1.0
    for j in range(nm):
        ts, target = m_ts[j], m_target[j]
        if ts > 0:
            x = (ts - t[0]) / h
            i0 = min(max(int(math.floor(x)), 0), n - 2)
            f = x - i0
            s0 = y[i0] + f * (y[i0 + 1] - y[i0])
        else:
            s0 = start
        step = target - s0
        if abs(step) > still:
            pk = -math.inf
            for i in range(m_i0[j], m_i1[j]):
                v = y[i] - target if step > 0 else target - y[i]
                if v > pk:
                    pk = v
            over = max(over, 100.0 * pk / abs(step))
        fm = -1.0
        for k in range(m_k0[j], m_k1[j]):
            if abs(e[k]) > fm:
                fm = abs(e[k])
        finals[j] = fm if fm >= 0.0 else math.inf
    return finite, index * dt, e_max, over, finals, peak_d, peak_u, sat * dt


@njit(cache=True, nogil=True, error_model="numpy")
def loop_outcomes(
    Es,
    delays,
    kp,
    ki,
    kd,
    tf,
    deriv_meas,
    aw_cond,
    bw,
    uf,
    dband,
    rate,
    t_log,
    t_ref,
    ref,
    vmax,
    theta0,
    quantum,
    vprof,
    aprof,
    Q,
    R,
    big,
    still,
    m_ts,
    m_target,
    m_i0,
    m_i1,
    m_k0,
    m_k1,
):
    """:func:`closed_loop` and :func:`loop_outcome` for each plant (row of ``Es``, dead time in ``delays``)
    with one controller: per plant whether it is finite, its index, largest |e|, worst overshoot and the
    final error of every move (the tuning search's perturbed plants in one call)."""
    k = Es.shape[0]
    finite = np.empty(k, np.bool_)
    index = np.empty(k)
    e_max = np.empty(k)
    over = np.empty(k)
    finals = np.empty((k, m_ts.shape[0]))
    dt = 1.0 / rate
    for j in range(k):
        y, w, u, sp, t_tick, e, raw = closed_loop(
            Es[j],
            delays[j],
            kp,
            ki,
            kd,
            tf,
            deriv_meas,
            aw_cond,
            bw,
            uf,
            dband,
            rate,
            t_log,
            t_ref,
            ref,
            vmax,
            theta0,
            quantum,
            vprof,
            aprof,
        )
        f, ix, em, ov, fi, _, _, _ = loop_outcome(
            t_log, y, u, e, raw, vmax, Q, R, dt, big, still, theta0, m_ts, m_target, m_i0, m_i1, m_k0, m_k1
        )
        finite[j] = f
        index[j] = ix
        e_max[j] = em
        over[j] = ov
        finals[j, :] = fi
    return finite, index, e_max, over, finals
