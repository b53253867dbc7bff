"""An independent reference of the steering test bench: the continuous-time equations integrated
by scipy.s solve_ivp (RK45, 50 us steps), sharing nothing with steerid.bench.sim but the physics.

States: the acceleration filter's lag z (a_est = K_D (v - z) / T_D, T_D z' = v - z) and the force
loop (f_mot'' + 2 zeta w f_mot' + w^2 f_mot = w^2 f_ref(t - tau)). The reference force is
continuous here (no 125 us hold), so the comparison allows for that half-period.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp


def chirp(t, A, f0, f1, T):
    ph = 2 * math.pi * (f0 * t + 0.5 * (f1 - f0) / T * t**2)
    dph = 2 * math.pi * (f0 + (f1 - f0) / T * t)
    ddph = 2 * math.pi * (f1 - f0) / T
    return A * np.sin(ph), A * np.cos(ph) * dph, -A * np.sin(ph) * dph**2 + A * np.cos(ph) * ddph


def gear(d, i0, e, ph):
    """rack position, dx/d delta, d2x/d delta2 of the universal-joint gear."""
    x = i0 * (d + 0.5 * e * (np.sin(2 * (d - ph)) + math.sin(2 * ph)))
    r1 = i0 * (1 + e * np.cos(2 * (d - ph)))
    r2 = -2 * i0 * e * np.sin(2 * (d - ph))
    return x, r1, r2


def guidance_reference(
    t_out, *, mass, loop_hz, zeta, delay, k, mass_c, t_dc, A, f0, f1, T, i0, e, ph, T_D=1.25e-3, K_D=1.0, hold=0.0
):
    """Load-cell force of a noise-free guidance sweep at times ``t_out`` (uniform)."""
    wl = 2 * math.pi * loop_hz
    dt = 50e-6
    tf = np.linspace(0.0, T, int(round(T / dt)) + 1)

    def vel(tt):
        d, dd, _ = chirp(tt, A, f0, f1, T)
        return gear(d, i0, e, ph)[1] * dd

    # 1. the acceleration filter: T_D z' = v - z from rest at v(0)
    sol = solve_ivp(
        lambda tt, z: (vel(tt) - z) / T_D, (0.0, T), [vel(0.0)], t_eval=tf, max_step=dt, rtol=1e-9, atol=1e-12
    )
    v = vel(tf)
    a_est = K_D * (v - sol.y[0]) / T_D
    d, dd, ddd = chirp(tf, A, f0, f1, T)
    x, _, _ = gear(d, i0, e, ph)
    f_ref = k * (x + t_dc * v) - mass_c * a_est

    def u(tt):
        return np.interp(tt - delay - hold, tf, f_ref, left=f_ref[0])

    def rhs(tt, s):
        return [s[1], wl**2 * (u(tt) - s[0]) - 2 * zeta * wl * s[1]]

    loop = solve_ivp(rhs, (0.0, T), [f_ref[0], 0.0], t_eval=t_out, max_step=dt, rtol=1e-9, atol=1e-9)
    d, dd, ddd = chirp(t_out, A, f0, f1, T)
    _, r1, r2 = gear(d, i0, e, ph)
    xdd = r2 * dd**2 + r1 * ddd
    return loop.y[0] + mass * xdd
