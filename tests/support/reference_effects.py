"""An independent fine-step simulator of every effect, for the hidden-effect tests.

It shares no code with steerid's kernels and is written straight from docs/model.md:
semi-implicit Euler at a step of a few microseconds, Karnopp stick-slip with a small speed
band, the current as a state when there is an inductance, and two real bodies for backlash
(a gap closed by a stiff, damped contact spring) and compliance (a spring-damper).
"""

import math

import numpy as np
from numba import njit

# parameter vector of the reference (motor shaft, SI)
NAMES = (
    "Jm",
    "bm",
    "Tcm",
    "Jl",
    "bl",
    "Tcl_pos",
    "Tcl_neg",
    "Ts_extra",
    "ws",
    "load",
    "k",
    "x0",
    "kt",
    "kg",
    "R",
    "L",
    "ilim",
    "bodies",
    "kc",
    "dc",
    "gap",
    "effort",
    "bl_neg",
    "slack0",
    "cog",
    "ncog",
    "grav",
    "gn",
    "gz",
    "drift",
    "spot_h",
    "spot_c",
    "spot_w",
    "drag2",
    "ptq_a",
    "ptq_c",
    "ptq_w",
    "sdrift",
    "t0",
    "dist_a",
    "dist_f1",
    "dist_p1",
    "dist_f2",
    "dist_p2",
    "dist_f3",
    "dist_p3",
)


def ref_params(**kw):
    p = np.zeros(len(NAMES))
    p[NAMES.index("ilim")] = np.inf
    p[NAMES.index("R")] = 1.0
    p[NAMES.index("bl_neg")] = np.nan  # nan: the same viscous friction both ways
    for k, v in kw.items():
        p[NAMES.index(k)] = v
    if np.isnan(p[NAMES.index("bl_neg")]):
        p[NAMES.index("bl_neg")] = p[NAMES.index("bl")]
    return p


DRIFT_TRAVEL = 150.0  # rad of travel over which the drifting friction warms up (e-folding)


@njit(cache=True)
def _friction(w, F, tcp, tcn, tsx, ws):
    """Friction torque of a body (opposing), Karnopp: returns (torque, stuck)."""
    band = 1e-5
    if abs(w) < band:
        if -(tcn + tsx) <= F <= tcp + tsx:
            return F, True
        s = 1.0 if F > 0 else -1.0
        return s * ((tcp if s > 0 else tcn) + tsx), False
    s = 1.0 if w > 0 else -1.0
    tc = tcp if s > 0 else tcn
    st = tsx * math.exp(-((w / ws) ** 2)) if ws > 0 else 0.0
    return s * (tc + st), False


@njit(cache=True)
def _step(s, u, dt, p, k_ct, d_ct):
    """One Euler step of length dt with the drive's input u; state s = [thm, wm, thl, wl, cur]."""
    Jm, bm, Tcm, Jl, bl = p[0], p[1], p[2], p[3], p[4]
    tcp, tcn, tsx, ws, load, k, x0 = p[5], p[6], p[7], p[8], p[9], p[10], p[11]
    kt, kg, R, L, ilim = p[12], p[13], p[14], p[15], p[16]
    bodies, kc, dc, gap, effort, bl_neg = p[17], p[18], p[19], p[20], p[21], p[22]
    cog, ncog = p[24], p[25]  # cogging torque cog sin(ncog theta_m)
    grav, gn, gz = p[26], p[27], p[28]  # gravity on the steering: grav sin(gn theta_l - gz)
    drift = p[29]  # no effect of the registry: the steering's friction falls as it warms up,
    if drift != 0.0:  # by up to drift, with its travel since the log began (s[5], rad)
        f = 1.0 - drift * (1.0 - math.exp(-s[5] / DRIFT_TRAVEL))
        tcp, tcn, bl, bl_neg = f * tcp, f * tcn, f * bl, f * bl_neg
    if p[37] != 0.0:  # beyond the registry: the column's Coulomb friction drifting with the session time
        extra = p[37] * (p[38] + s[6])  # (p[38] the session time the log began at, s[6] the time since)
        tcp, tcn = max(tcp + extra, 0.0), max(tcn + extra, 0.0)
    dist = 0.0  # outside the registry and the library: a random torque that never repeats (its
    if p[39] != 0.0:  # three tones drawn anew for every log), the unknown diagnose must not explain
        dist = (
            p[39]
            * (math.sin(p[40] * s[6] + p[41]) + math.sin(p[42] * s[6] + p[43]) + math.sin(p[44] * s[6] + p[45]))
            / 3.0
        )
    s[6] += dt
    thm, wm, thl, wl, cur = s[0], s[1], s[2], s[3], s[4]
    if effort > 0:
        T = u
    else:
        if L > 0:
            cur += dt * (u - R * cur - kg * wm) / L
        else:
            cur = (u - kg * wm) / R
        if cur > ilim:
            cur = ilim
        elif cur < -ilim:
            cur = -ilim
        T = kt * cur
    if cog != 0.0:
        T -= cog * math.sin(ncog * thm)
    T -= dist
    spot_h, spot_c, spot_w, drag2 = p[30], p[31], p[32], p[33]  # beyond the registry: a tight spot (extra Coulomb
    #                                 friction over a few radians of travel) and drag growing with the speed squared
    if bodies == 0:
        if spot_h != 0.0:
            extra = spot_h * math.exp(-(((thm - spot_c) / spot_w) ** 2))
            tcp, tcn = tcp + extra, tcn + extra
        F = T - load - k * (thm - x0) - grav * math.sin(gn * thm - gz) - drag2 * wm * abs(wm)
        if p[34] != 0.0:  # beyond the registry: a torque of the angle in no textbook shape (a step-like
            F -= p[34] * math.tanh((thm - p[35]) / p[36])  # pull across a detent of the rack)
        bv = bm + (bl if wm >= 0 else bl_neg)
        fr, stuck = _friction(wm, F - bv * wm, Tcm + tcp, Tcm + tcn, tsx, ws)
        if stuck:
            wm = 0.0
        else:
            w_new = wm + dt * (F - bv * wm - fr) / (Jm + Jl)
            wm = 0.0 if w_new * wm < 0 else w_new
        thm += dt * wm
        s[5] += dt * abs(wm)
    else:
        if bodies == 1:
            link = kc * (thm - thl) + dc * (wm - wl)
        else:
            d = thm - thl
            pen = abs(d) - 0.5 * gap
            link = 0.0
            if pen > 0:
                sg = 1.0 if d > 0 else -1.0
                link = sg * max(0.0, k_ct * pen + d_ct * sg * (wm - wl))
        Fm = T - link
        frm, stm = _friction(wm, Fm - bm * wm, Tcm, Tcm, 0.0, 0.0)
        Fl = link - load - k * (thl - x0) - grav * math.sin(gn * thl - gz)
        blv = bl if wl >= 0 else bl_neg
        frl, stl = _friction(wl, Fl - blv * wl, tcp, tcn, tsx, ws)
        if stm:
            wm = 0.0
        else:
            w_new = wm + dt * (Fm - bm * wm - frm) / Jm
            wm = 0.0 if w_new * wm < 0 else w_new
        if stl:
            wl = 0.0
        else:
            w_new = wl + dt * (Fl - blv * wl - frl) / Jl
            wl = 0.0 if w_new * wl < 0 else w_new
        thm += dt * wm
        thl += dt * wl
        s[5] += dt * abs(wl)
    s[0], s[1], s[2], s[3], s[4] = thm, wm, thl, wl, cur


@njit(cache=True)
def _contact(p):
    """(stiffness, damping) of the backlash model's contact spring."""
    k_ct = (2 * math.pi * 3000.0) ** 2 * p[0]
    return k_ct, 2.0 * math.sqrt(k_ct * p[0])


@njit(cache=True)
def ref_simulate(t_out, breaks, values, p, delay, h, theta0):
    n = t_out.shape[0]
    out = np.empty(n)
    s = np.array([theta0, 0.0, theta0 - p[23], 0.0, 0.0, 0.0, 0.0])  # slack0: where in the gap the steering starts
    t = t_out[0]
    j = 0
    sh = breaks + delay
    out[0] = theta0
    k_ct, d_ct = _contact(p)
    for i in range(1, n):
        while t < t_out[i] - 1e-12:
            dt = min(h, t_out[i] - t)
            while j + 1 < sh.shape[0] and sh[j + 1] <= t + 1e-12:
                j += 1
            u = values[j] if t >= sh[0] else values[0]
            _step(s, u, dt, p, k_ct, d_ct)
            t += dt
        out[i] = s[0]
    return out


@njit(cache=True)
def _profile(p0, target, t, vmax, amax):
    """Setpoint of a rest-to-rest trapezoidal move from p0 to target, t after its start."""
    dist = abs(target - p0)
    if vmax <= 0.0 or dist == 0.0:
        return target
    sgn = 1.0 if target > p0 else -1.0
    t_acc = vmax / amax
    if amax * t_acc * t_acc >= dist:  # never reaches vmax: a triangle
        t_acc = math.sqrt(dist / amax)
        t_flat = 0.0
    else:
        t_flat = (dist - amax * t_acc * t_acc) / (amax * t_acc)
    v_top = amax * t_acc
    if t <= 0.0:
        s = 0.0
    elif t < t_acc:
        s = 0.5 * amax * t * t
    elif t < t_acc + t_flat:
        s = 0.5 * amax * t_acc * t_acc + v_top * (t - t_acc)
    elif t < 2.0 * t_acc + t_flat:
        left = 2.0 * t_acc + t_flat - t
        s = dist - 0.5 * amax * left * left
    else:
        s = dist
    return p0 + sgn * s


@njit(cache=True)
def ref_closed_loop(p, delay, h, kp, ki, kd, rate, t_ref, ref, vmax, quantum, vprof, aprof, theta0, t_end, log_dt):
    """The rig's position loop around the reference plant, written from docs/recordings.md:
    every 1/rate the controller reads the encoder (floored to ``quantum``), e = setpoint - reading,
    u = kp e + ki sum(e dt) + kd (e - e_prev) / dt, clamps u to +-vmax and stops integrating while
    clamped, holds u; the drive applies it ``delay`` later. Each new target starts a trapezoidal
    move (vprof, aprof; 0: a step) from where the setpoint is. Logged every log_dt: the time, the
    commanded target, the shaft angle and the controller's output."""
    n_log = int(math.floor(t_end / log_dt + 1e-9)) + 1
    t_log = np.arange(n_log) * log_dt
    y_log = np.empty(n_log)
    r_log = np.empty(n_log)
    u_log = np.empty(n_log)
    s = np.array([theta0, 0.0, theta0 - p[23], 0.0, 0.0, 0.0, 0.0])
    k_ct, d_ct = _contact(p)
    T = 1.0 / rate
    n_tick = int(math.floor(t_end / T + 1e-9)) + 1
    # the controller's outputs, as applied at tick time + delay
    u_hist = np.zeros(n_tick)
    integ = 0.0
    e_prev = 0.0
    cur_target = ref[0]
    move_from = ref[0]
    move_t0 = 0.0
    sp = ref[0]
    t = 0.0
    i_log = 0
    for k in range(n_tick):
        tk = k * T
        if abs(t - tk) < 1e-7:  # the sum of the Euler steps lands on the tick
            t = tk
        # the controller at tick k
        j = 0
        while j + 1 < t_ref.shape[0] and t_ref[j + 1] <= tk + 1e-12:
            j += 1
        if ref[j] != cur_target:
            move_from = sp
            move_t0 = tk
            cur_target = ref[j]
        sp = _profile(move_from, cur_target, tk - move_t0, vprof, aprof)
        reading = math.floor(s[0] / quantum) * quantum if quantum > 0 else s[0]
        e = sp - reading
        if k == 0:
            e_prev = e
        trial = integ + e * T
        u = kp * e + ki * trial + kd * (e - e_prev) / T
        if u > vmax:
            u = vmax
        elif u < -vmax:
            u = -vmax
        else:
            integ = trial
        e_prev = e
        u_hist[k] = u
        # the plant until the next tick, logging on the way
        t_next = min((k + 1) * T, t_end)
        while True:
            while (
                i_log < n_log
                and t_log[i_log] <= t + 1e-12
                and (t_log[i_log] < t_next - 1e-9 or t_next >= t_end - 1e-12)
            ):
                y_log[i_log] = s[0]
                r_log[i_log] = cur_target
                u_log[i_log] = u
                i_log += 1
            if t >= t_next - 1e-12:
                break
            # applied input: the output of the last tick at least ``delay`` before t
            ka = int(math.floor((t - delay) / T + 1e-9))
            ua = u_hist[ka] if ka >= 0 else 0.0
            stop = t_next
            if delay > 0.0:  # the next change of the applied input
                tc = (ka + 1) * T + delay
                if tc < stop:
                    stop = tc
            while i_log < n_log and t_log[i_log] < stop - 1e-12 and t_log[i_log] > t + 1e-12:
                stop = t_log[i_log]
            while t < stop - 1e-12:
                dt = min(h, stop - t)
                _step(s, ua, dt, p, k_ct, d_ct)
                t += dt
            t = stop if abs(t - stop) < 1e-12 else t
        if t >= t_end - 1e-12:
            break
    while i_log < n_log:
        y_log[i_log] = s[0]
        r_log[i_log] = cur_target
        u_log[i_log] = u_hist[n_tick - 1]
        i_log += 1
    return t_log, r_log, y_log, u_log
