"""Reference test benches for calibrate-bench, written from the physics in closed form (no steerid.bench code):
a force loop of feed-forward plus PI (or a second-order loop) around an actuator with delay and lag, the
moving mass behind the load cell, optionally a frame mode between stator and ground, a load cell that reads
``gain`` times the force and drifts (linear plus a thermal exponential), and noise.

A guidance sweep is synthesised in the frequency domain: the rack follows a tapered chirp x(t), the load
cell reads irfft(G_FF(f) X(f)) + drift(t) + noise, G_FF of the bench with the sweep's compensation: the
controller's reference k (x + t_dc v) - m_c a_est, a_est the acceleration filter K_D s^2 / (1 + s T_D), held
for one controller period. The brute force: the compensation that minimises the criteria on the bench's own
G_FF (drift and noise free) at the FFT bins of the band.
"""

from __future__ import annotations

import math

import numpy as np

K_D, T_D, PERIOD = 1.0, 1.25e-3, 125e-6
BAND = (0.5, 4.5)


def g_ff(f, bench: dict, k: float, mc: float = 0.0, tdc: float = 0.0) -> np.ndarray:
    """The bench's dynamic stiffness f_meas / x (before the load cell's gain) at ``f`` Hz."""
    f = np.asarray(f, float)
    s = 2j * math.pi * f
    w = 2 * math.pi * f
    P = np.exp(-s * bench["tau"]) / (1 + s * bench["lag"])
    if bench["loop"] == "ff-pi":
        C = bench["kp"] + bench["ki"] / np.where(s == 0, 1e-12, s)
        L = (bench["kff"] + C) * P / (1 + C * P)
    else:  # a second-order loop with its delay
        wl, z = 2 * math.pi * bench["fl"], bench["zeta"]
        L = wl**2 / (s**2 + 2 * z * wl * s + wl**2) * np.exp(-s * bench["tau"])
    ref = k * (1 + s * tdc) + mc * w**2 * K_D / (1 + s * T_D)
    G = L * np.exp(-s * 0.5 * PERIOD) * ref - bench["m"] * w**2
    if bench.get("frame"):
        fr, zr = bench["frame"]
        G = G / (1 - (f / fr) ** 2 + 2j * zr * f / fr)
    return G


def guidance(
    bench: dict,
    k: float,
    mc: float,
    tdc: float,
    seed: int,
    duration: float = 30.0,
    rate: float = 200.0,
    amplitude_m: float = 0.01,
    drift_N: float = 0.0,
    gain: float = 1.0,
    noise_N: float = 15.0,
):
    """(t, x, force_ref, force_meas) of one guidance sweep of ``bench``."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(duration * rate))) / rate
    f0, f1 = 0.3, 5.0
    ph = 2 * math.pi * (f0 * t + 0.5 * (f1 - f0) / duration * t**2)
    taper = np.sin(math.pi * t / duration) ** 0.5
    x = amplitude_m * taper * np.sin(ph)
    f = np.fft.rfftfreq(t.size, 1 / rate)
    G = g_ff(np.where(f == 0, 1e-6, f), bench, k, mc, tdc)
    force = np.fft.irfft(G * np.fft.rfft(x), t.size)
    drift = drift_N * (t / duration + 0.5 * (1 - np.exp(-t / (0.3 * duration))))
    meas = gain * force + drift + rng.normal(0.0, noise_N, t.size)
    return t, x, k * x, meas


def brute_force(bench: dict, k: float, f: np.ndarray, gain: float = 1.0) -> tuple[float, float]:
    """(mass, delay): the compensation minimising the stiffness error (then the phase error with that mass) of
    the bench as the load cell reads it, on the bins ``f``, by a fine grid."""
    masses = np.arange(0.0, 400.0, 0.1)
    e = [np.sum((np.abs(gain * g_ff(f, bench, k, mc)) / k - 1) ** 2) for mc in masses]
    mass = float(masses[int(np.argmin(e))])
    delays = np.arange(0.0, 0.03, 1e-5)
    p = [np.sum(np.angle(g_ff(f, bench, k, mass, td)) ** 2) for td in delays]
    return mass, float(delays[int(np.argmin(p))])


def bench_set(bench: dict, k: float, masses, delays_ms, seed: int, **effects):
    """A recording set (steerid.recording_set) of guidance sweeps: uncompensated, one per inertia-compensation
    mass, one per delay at the middle mass."""
    import pandas as pd

    import steerid

    plan = [(0.0, 0.0)] + [(mc, 0.0) for mc in masses] + [(masses[len(masses) // 2], d * 1e-3) for d in delays_ms]
    frames, exps = {}, []
    for i, (mc, tdc) in enumerate(plan):
        t, x, ref, meas = guidance(bench, k, mc, tdc, seed + i, **effects)
        eid = f"g{i:02d}"
        frames[eid] = pd.DataFrame(
            {
                "time_s": t,
                "steering_angle_deg": np.degrees(x / 8e-3),
                "rack_position_mm": 1e3 * x,
                "force_ref_N": ref,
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
    return steerid.recording_set(frames, rig={}, experiments=exps, name="reference bench")
