"""An independent fine-step simulator of every effect, for the hidden-effect tests.

It shares no code with steerid's kernels and is written straight from model-effects.md:
semi-implicit Euler at a step of a few microseconds, Karnopp stick-slip with a small speed
band, the current as a state when there is an inductance, and two real bodies for backlash
(a gap closed by a stiff, damped contact spring) and compliance (a spring-damper).
"""

import math

import numpy as np
from numba import njit

# parameter vector of the reference (motor shaft, SI)
NAMES = ("Jm", "bm", "Tcm", "Jl", "bl", "Tcl_pos", "Tcl_neg", "Ts_extra", "ws", "load", "k", "x0",
         "kt", "kg", "R", "L", "ilim", "bodies", "kc", "dc", "gap", "effort", "bl_neg", "slack0", "cog", "ncog")


def ref_params(**kw):
    p = np.zeros(len(NAMES))
    p[NAMES.index("ilim")] = np.inf
    p[NAMES.index("R")] = 1.0
    p[NAMES.index("bl_neg")] = np.nan          # nan: the same viscous friction both ways
    for k, v in kw.items():
        p[NAMES.index(k)] = v
    if np.isnan(p[NAMES.index("bl_neg")]):
        p[NAMES.index("bl_neg")] = p[NAMES.index("bl")]
    return p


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
    st = tsx * math.exp(-(w / ws) ** 2) if ws > 0 else 0.0
    return s * (tc + st), False


@njit(cache=True)
def ref_simulate(t_out, breaks, values, p, delay, h, theta0):
    Jm, bm, Tcm, Jl, bl = p[0], p[1], p[2], p[3], p[4]
    tcp, tcn, tsx, ws, load, k, x0 = p[5], p[6], p[7], p[8], p[9], p[10], p[11]
    kt, kg, R, L, ilim = p[12], p[13], p[14], p[15], p[16]
    bodies, kc, dc, gap, effort, bl_neg = p[17], p[18], p[19], p[20], p[21], p[22]
    cog, ncog = p[24], p[25]          # cogging torque cog sin(ncog theta_m): no effect of the registry
    n = t_out.shape[0]
    out = np.empty(n)
    thm, wm, thl, wl = theta0, 0.0, theta0 - p[23], 0.0      # slack0: where in the gap the steering starts
    cur = 0.0
    t = t_out[0]
    j = 0
    sh = breaks + delay
    out[0] = theta0
    k_ct = (2 * math.pi * 3000.0) ** 2 * Jm          # contact spring of the backlash model
    d_ct = 2.0 * math.sqrt(k_ct * Jm)
    for i in range(1, n):
        while t < t_out[i] - 1e-12:
            dt = min(h, t_out[i] - t)
            while j + 1 < sh.shape[0] and sh[j + 1] <= t + 1e-12:
                j += 1
            u = values[j] if t >= sh[0] else values[0]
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
            if bodies == 0:
                F = T - load - k * (thm - x0)
                bv = bm + (bl if wm >= 0 else bl_neg)
                fr, stuck = _friction(wm, F - bv * wm, Tcm + tcp, Tcm + tcn, tsx, ws)
                if stuck:
                    wm = 0.0
                else:
                    w_new = wm + dt * (F - bv * wm - fr) / (Jm + Jl)
                    wm = 0.0 if w_new * wm < 0 else w_new
                thm += dt * wm
            else:
                if bodies == 1:
                    link = kc * (thm - thl) + dc * (wm - wl)
                else:
                    d = thm - thl
                    pen = abs(d) - 0.5 * gap
                    link = 0.0
                    if pen > 0:
                        s = 1.0 if d > 0 else -1.0
                        link = s * max(0.0, k_ct * pen + d_ct * s * (wm - wl))
                Fm = T - link
                frm, stm = _friction(wm, Fm - bm * wm, Tcm, Tcm, 0.0, 0.0)
                Fl = link - load - k * (thl - x0)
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
            t += dt
        out[i] = thm
    return out
