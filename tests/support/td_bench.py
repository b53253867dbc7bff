"""A time-domain reference of the steering test bench with the frame as a second body (no steerid.bench code).

The steering-wheel actuator turns the steering through a tapered chirp; the rack follows, x(t) = i0 delta(t)
(ground frame). The linear actuator's stator sits on a frame of mass m_f on a spring k_f and damper c_f to ground
(position y): the actuator's force F pushes the mover and, as its reaction, the frame. The actuator's own encoder
measures the mover against the stator, x_enc = x - y: that is the logged rack position, and the virtual spring's
input. The controller runs at 8 kHz: f_ref = k (x_enc + t_dc v_enc) - m_c a_est, a_est the rack acceleration from
the steering-wheel speed through K_D s / (1 + s T_D) (docs/calibrate-bench.md), held for the period; a force loop of
feed-forward plus PI on the actuator force, u = k_ff f_ref + k_p e + k_i int e, e = f_ref - F; the actuator a
delay tau and a lag. The load cell reads gain (F + m xdd) (the moving mass m behind it; the sign convention of the
closed-form references, tests/support/bench_benches.py), a drift and noise. Integrated at 25 us: the frame and
the lag exactly over a step (the force held), the acceleration filter exactly with the speed linear over it.

The brute force simulates the bench itself, noise- and drift-free, at trial compensations and minimises
the criteria of docs/calibrate-bench.md on its own G_FF (mass by golden section; then the delay with that mass).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from numba import njit

DT = 25e-6
CTRL_STEPS = 5  # 125 us controller period
K_D, T_D = 1.0, 1.25e-3
I0 = 8e-3  # m of rack per rad of steering
BAND = (0.5, 4.5)


def rack(t: np.ndarray, duration: float, amplitude_m: float = 0.01, f0: float = 0.3, f1: float = 5.0):
    """(x, xdot, xddot) of the chirp the rack follows, tapered by sin^2(pi t / T) (analytic derivatives): position
    and speed vanish at both ends, so over the record FFT(xdot) = s FFT(x) and FFT(xddot) = s FFT(xdot) hold (a
    speed left at the end leaks into every bin of the acceleration)."""
    T = duration
    ph = 2 * math.pi * (f0 * t + 0.5 * (f1 - f0) / T * t**2)
    dph = 2 * math.pi * (f0 + (f1 - f0) / T * t)
    ddph = 2 * math.pi * (f1 - f0) / T
    w = math.pi / T
    tp, dtp, ddtp = np.sin(w * t) ** 2, w * np.sin(2 * w * t), 2 * w * w * np.cos(2 * w * t)
    x = amplitude_m * tp * np.sin(ph)
    v = amplitude_m * (dtp * np.sin(ph) + tp * np.cos(ph) * dph)
    a = amplitude_m * (ddtp * np.sin(ph) + 2 * dtp * np.cos(ph) * dph + tp * (-np.sin(ph) * dph**2 + np.cos(ph) * ddph))
    return x, v, a


@njit(cache=True)
def _run(x, v, a, k, mc, tdc, kff, kp, ki, tau_steps, lag, m, mf, kf, cf, ff_frame):
    n = x.shape[0]
    F = 0.0
    integ = 0.0
    z = v[0]
    y, yd = 0.0, 0.0
    buf = np.zeros(tau_steps + 1)
    head = 0
    u = 0.0
    fref = 0.0
    f_meas = np.empty(n)
    x_enc = np.empty(n)
    f_ref_out = np.empty(n)
    el = math.exp(-DT / lag) if lag > 0 else 0.0
    ez = math.exp(-DT / T_D)
    # the frame's exact step (force held): y'' = (-F - cf y' - kf y) / mf
    if ff_frame:
        A00, A01, A10, A11 = 0.0, 1.0, -kf / mf, -cf / mf
        # exp(A DT) by scaling and squaring of a 12-term Taylor series
        s = DT / 1024.0
        M00, M01, M10, M11 = 1.0, 0.0, 0.0, 1.0
        T00, T01, T10, T11 = 1.0, 0.0, 0.0, 1.0
        for j in range(1, 13):
            T00, T01, T10, T11 = (
                (T00 * A00 + T01 * A10) * s / j,
                (T00 * A01 + T01 * A11) * s / j,
                (T10 * A00 + T11 * A10) * s / j,
                (T10 * A01 + T11 * A11) * s / j,
            )
            M00 += T00
            M01 += T01
            M10 += T10
            M11 += T11
        for _ in range(10):
            M00, M01, M10, M11 = (
                M00 * M00 + M01 * M10,
                M00 * M01 + M01 * M11,
                M10 * M00 + M11 * M10,
                M10 * M01 + M11 * M11,
            )
        # the held force's share: y_ss = -F / kf, so the step is y1 = y_ss + M (y0 - y_ss)
    for i in range(n):
        xe = x[i] - y
        ve = v[i] - yd
        x_enc[i] = xe
        if i % CTRL_STEPS == 0:
            a_est = K_D * (v[i] - z) / T_D
            fref = k * (xe + tdc * ve) - mc * a_est
            e = fref - F
            integ += ki * e * DT * CTRL_STEPS
            u = kff * fref + kp * e + integ
        f_ref_out[i] = fref
        f_meas[i] = F + m * a[i]
        # advance one step
        buf[head] = u
        head = (head + 1) % (tau_steps + 1)
        ud = buf[head]  # u of tau_steps steps ago
        F = ud + (F - ud) * el if lag > 0 else ud
        if i + 1 < n:  # the speed linear over the step (a held speed lags z by half a step,
            beta = (v[i + 1] - v[i]) / DT  # 1 % of a_est at T_D = 1.25 ms)
            z = v[i + 1] - beta * T_D + (z - v[i] + beta * T_D) * ez
        if ff_frame:
            yss = -F / kf
            d0, d1 = y - yss, yd
            y = yss + M00 * d0 + M01 * d1
            yd = M10 * d0 + M11 * d1
    return f_meas, x_enc, f_ref_out


@functools.lru_cache(maxsize=4)
def _motion(duration: float):
    t = np.arange(int(round(duration / DT))) * DT
    return (t, *rack(t, duration))


def simulate(bench: dict, k: float, mc: float, tdc: float, duration: float = 30.0):
    """Noise-free (t, x_enc, f_ref, force, x) at the integrator's steps of one guidance sweep of ``bench``."""
    t, x, v, a = _motion(duration)
    frame = bench.get("frame")
    mf, kf, cf = (1.0, 1.0, 0.0) if not frame else frame_constants(*frame, bench.get("frame_mass", 400.0))
    f, xe, fr = _run(
        x,
        v,
        a,
        k,
        mc,
        tdc,
        bench["kff"],
        bench["kp"],
        bench["ki"],
        int(round(bench["tau"] / DT)),
        bench["lag"],
        bench["m"],
        mf,
        kf,
        cf,
        bool(frame),
    )
    return t, xe, fr, f, x


def frame_constants(f_hz: float, zeta: float, mass: float) -> tuple[float, float, float]:
    """(m_f, k_f, c_f) of a frame mode at ``f_hz`` with damping ratio ``zeta``."""
    w = 2 * math.pi * f_hz
    return mass, mass * w * w, 2 * zeta * mass * w


def logged(
    bench: dict,
    k: float,
    mc: float,
    tdc: float,
    seed: int,
    duration: float = 30.0,
    rate: float = 200.0,
    noise_N: float = 15.0,
    drift_N: float = 0.0,
    gain: float = 1.0,
):
    """(t, x_enc, f_ref, f_meas, delta) as the bench logs them at ``rate``: the load cell's gain, drift and noise."""
    t, xe, fr, f, x = simulate(bench, k, mc, tdc, duration)
    step = int(round(1.0 / (rate * DT)))
    t, xe, fr, f, x = t[::step], xe[::step], fr[::step], f[::step], x[::step]
    rng = np.random.default_rng(seed)
    drift = drift_N * (t / duration + 0.5 * (1 - np.exp(-t / (0.3 * duration))))
    return t, xe, fr, gain * f + drift + rng.normal(0.0, noise_N, t.size), x / I0


def g_ff(bench: dict, k: float, mc: float, tdc: float, gain: float = 1.0, duration: float = 30.0, rate: float = 200.0):
    """(f, G_FF) of the noise-free bench as its load cell reads it, at the band's FFT bins of the logged sweep."""
    t, xe, _, f, _ = logged(bench, k, mc, tdc, 0, duration, rate, noise_N=0.0, gain=gain)
    fr = np.fft.rfftfreq(t.size, 1.0 / rate)
    sel = (fr >= BAND[0] - 1e-9) & (fr <= BAND[1] + 1e-9)
    return fr[sel], (np.fft.rfft(f) / np.fft.rfft(xe))[sel]


def closed_form(f: np.ndarray, bench: dict, k: float, mc: float, tdc: float) -> np.ndarray:
    """G_FF in closed form, for the integrator's check: Y = -F H_f (H_f = 1 / (m_f s^2 + c_f s + k_f)), X_enc = X - Y,
    F = L (k (1 + s t_dc) X_enc - m_c a_est), a_est = K_D s^2 X / (1 + s T_D), both through the controller's hold,
    L = (k_ff + C) P / (1 + C P), C = k_p + k_i / s, P = exp(-s tau) / (1 + s lag); f_meas = F + m s^2 X:
    F = L (k' - m_c a) X / (1 - L k' H_f), G_FF = f_meas / X_enc."""
    s = 2j * math.pi * np.asarray(f, float)
    P = np.exp(-s * bench["tau"]) / (1 + s * bench["lag"])
    C = bench["kp"] + bench["ki"] / s
    L = (bench["kff"] + C) * P / (1 + C * P) * np.exp(-s * 0.5 * DT * CTRL_STEPS)
    kk = k * (1 + s * tdc)
    acc = K_D * s * s / (1 + s * T_D)
    frame = bench.get("frame")
    H = 0.0
    if frame:
        mf, kf, cf = frame_constants(*frame, bench.get("frame_mass", 400.0))
        H = 1.0 / (mf * s * s + cf * s + kf)
    F = L * (kk - mc * acc) / (1 - L * kk * H)
    return (F + bench["m"] * s * s) / (1 + F * H)


def _golden(fun, lo: float, hi: float, tol: float) -> float:
    g = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = fun(c), fun(d)
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = fun(d)
    return 0.5 * (a + b)


def brute_force(bench: dict, k: float, gain: float = 1.0) -> tuple[float, float]:
    """(mass, delay) minimising the stiffness error, then the phase error with that mass, on the bench itself."""

    def stiff(mc):
        return float(np.sum((np.abs(g_ff(bench, k, mc, 0.0, gain)[1]) / k - 1) ** 2))

    mass = _golden(stiff, 0.0, 400.0, 0.05)

    def phase(td):
        return float(np.sum(np.angle(g_ff(bench, k, mass, td, gain)[1]) ** 2))

    return mass, _golden(phase, 0.0, 0.03, 2e-6)


def bench_set(bench: dict, k: float, masses, delays_ms, seed: int, **effects):
    """A recording set of guidance sweeps of ``bench``: uncompensated, one per mass, one per delay at the middle
    mass (as tests/support/bench_benches.py's)."""
    import pandas as pd

    import steerid

    plan = [(0.0, 0.0)] + [(mc, 0.0) for mc in masses] + [(masses[len(masses) // 2], d * 1e-3) for d in delays_ms]
    frames, exps = {}, []
    for i, (mc, tdc) in enumerate(plan):
        t, xe, fr, meas, delta = logged(bench, k, mc, tdc, seed + i, **effects)
        eid = f"g{i:02d}"
        frames[eid] = pd.DataFrame(
            {
                "time_s": t,
                "steering_angle_deg": np.degrees(delta),
                "rack_position_mm": 1e3 * xe,
                "force_ref_N": fr,
                "force_meas_N": meas,
            }
        )
        exps.append(
            {
                "id": eid,
                "kind": "guidance-sweep",
                "virtual_stiffness_N_per_mm": k / 1e3,
                "compensation": {"inertia_mass_kg": float(mc), "delay_ms": float(tdc * 1e3)},
            }
        )
    return steerid.recording_set(frames, rig={}, experiments=exps, name="time-domain reference bench")


# --- feedback sweeps and peak value control -----------------------------------------------------------------


@njit(cache=True)
def _feedback(h, offset, kff, kp, ki, tau_steps, lag, m, ks, cs, pvc, thr):
    """The rack held by the steering (m x'' = -k_s x - c_s x' - F; the load cell reads f_meas = -(k_s x + c_s x'),
    which is F + m x''), the force loop as in _run, the reference offset + lambda h held for the controller period.

    Peak value control, from docs/calibrate-bench.md's definition alone: a high point of a signal (offset
    removed) is its largest value since it was last below zero, confirmed once it has fallen ``thr`` below it (low
    points likewise);
    at a measured high point confirmed, lambda_hi <- lambda_hi HP_target / HP_meas, HP_target the high point of
    the nominal target h of the same half-wave (low points: lambda_lo). A half-wave of h is scaled by the lambda
    latched when it began (positive half-waves lambda_hi, negative lambda_lo)."""
    n = h.shape[0]
    F, integ, u, fref = 0.0, 0.0, 0.0, offset
    x, xd = 0.0, 0.0
    buf = np.zeros(tau_steps + 1)
    head = 0
    el = math.exp(-DT / lag) if lag > 0 else 0.0
    ref = np.empty(n)
    meas = np.empty(n)
    lam_hi, lam_lo, lam = 1.0, 1.0, 1.0
    t_hi, t_lo = 0.0, 0.0  # the target's extreme of the current half-wave
    m_hi, m_lo, armed_hi, armed_lo = 0.0, 0.0, False, False
    seek_hi, seek_lo = True, True  # a high point is sought again only after the signal went below zero
    last_t_hi, last_t_lo = 0.0, 0.0
    for i in range(n):
        fm = -(ks * x + cs * xd)
        meas[i] = fm
        if i % CTRL_STEPS == 0:
            hv = h[i]
            if i > 0 and (hv >= 0.0) != (h[i - CTRL_STEPS] >= 0.0):  # a half-wave of the target begins
                if hv >= 0.0:
                    last_t_lo, t_hi = t_lo, 0.0
                    lam = lam_hi
                else:
                    last_t_hi, t_lo = t_hi, 0.0
                    lam = lam_lo
            t_hi = max(t_hi, hv)
            t_lo = min(t_lo, hv)
            if pvc:
                y = fm - offset
                if y < 0.0:
                    seek_hi = True
                if y > 0.0:
                    seek_lo = True
                if seek_hi and y > m_hi:
                    m_hi, armed_hi = y, True
                if armed_hi and y < m_hi - thr and m_hi > thr:
                    ref_hp = max(t_hi, last_t_hi) if hv >= 0.0 else last_t_hi
                    if ref_hp > 0.0:
                        lam_hi = lam_hi * ref_hp / m_hi
                    armed_hi, m_hi, seek_hi = False, 0.0, False
                if seek_lo and y < m_lo:
                    m_lo, armed_lo = y, True
                if armed_lo and y > m_lo + thr and m_lo < -thr:
                    ref_lp = min(t_lo, last_t_lo) if hv < 0.0 else last_t_lo
                    if ref_lp < 0.0:
                        lam_lo = lam_lo * ref_lp / m_lo
                    armed_lo, m_lo, seek_lo = False, 0.0, False
            fref = offset + (lam if pvc else 1.0) * hv
            e = fref - F
            integ += ki * e * DT * CTRL_STEPS
            u = kff * fref + kp * e + integ
        ref[i] = fref
        buf[head] = u
        head = (head + 1) % (tau_steps + 1)
        ud = buf[head]
        F = ud + (F - ud) * el if lag > 0 else ud
        # the rack: semi-implicit step (a 3 Hz mode at 25 us)
        xdd = (-ks * x - cs * xd - F) / m
        xd += xdd * DT
        x += xd * DT
    return ref, meas


def feedback_sweep(
    bench: dict,
    amplitude: float,
    offset: float,
    duration: float,
    pvc: bool,
    thr: float,
    f0: float = 0.5,
    f1: float = 5.0,
):
    """(t, reference, measured) at the integrator's steps of a feedback sweep: the target offset + amplitude
    sin(chirp) from f0 to f1 Hz, with or without peak value control."""
    t = np.arange(int(round(duration / DT))) * DT
    ph = 2 * math.pi * (f0 * t + 0.5 * (f1 - f0) / duration * t**2)
    h = amplitude * np.sin(ph)
    ref, meas = _feedback(
        h,
        offset,
        bench["kff"],
        bench["kp"],
        bench["ki"],
        int(round(bench["tau"] / DT)),
        bench["lag"],
        bench["m"],
        bench["ks"],
        bench["cs"],
        pvc,
        thr,
    )
    return t, ref, meas


def peak_deviation(y: np.ndarray, offset: float, amplitude: float, thr: float, skip: float = 0.0):
    """(mean %, max %, peaks): the deviation of the measured high and low points (offset removed; the detector
    above, confirmed ``thr`` past the extreme) from the nominal amplitude, peaks after ``skip`` samples."""
    out = []
    m_hi, m_lo, armed_hi, armed_lo, seek_hi, seek_lo = 0.0, 0.0, False, False, True, True
    for i, v in enumerate(np.asarray(y, float) - offset):
        seek_hi, seek_lo = seek_hi or v < 0.0, seek_lo or v > 0.0
        if seek_hi and v > m_hi:
            m_hi, armed_hi = v, True
        if armed_hi and v < m_hi - thr and m_hi > thr:
            if i >= skip:
                out.append(m_hi)
            armed_hi, m_hi, seek_hi = False, 0.0, False
        if seek_lo and v < m_lo:
            m_lo, armed_lo = v, True
        if armed_lo and v > m_lo + thr and m_lo < -thr:
            if i >= skip:
                out.append(-m_lo)
            armed_lo, m_lo, seek_lo = False, 0.0, False
    d = 100.0 * np.abs(np.array(out) - amplitude) / amplitude
    return float(np.mean(d)), float(np.max(d)), len(out)
