"""Random but realistic loaded steering rigs, simulated by the independent reference (seeded)."""

import math

import numpy as np

from steerid.simulation.plan import SimExperiment, SimSet
from steerid.models.params import LoadParams, Model
from support.motors import random_motor
from support.reference import reference_piecewise


def random_rig(seed: int) -> tuple[Model, float]:
    """A motor of :func:`random_motor` driving a load through a gear; returns (model, voltage range)."""
    motor_model, plan = random_motor(seed)
    m = motor_model.motor
    vr = float(plan["rig"]["voltage_limit_V"])
    rng = np.random.default_rng(seed + 1000)
    N = float(rng.uniform(3.0, 15.0))
    kk = m.kt * m.kg / m.R  # electrical damping on the motor shaft
    J_L = N**2 * m.Jm * rng.uniform(2.0, 30.0)
    b_L = N**2 * kk * rng.uniform(0.2, 1.5)
    v_break_motor = m.Tcf * m.R / m.kt
    v_break = v_break_motor + rng.uniform(0.04, 0.12) * vr
    Tc_L = N * (m.kt * v_break / m.R - m.Tcf)
    load = LoadParams(J=float(J_L), b=float(b_L), Tc=float(Tc_L))
    return Model(m, gear_ratio=N, load=load, extensions=motor_model.extensions), vr


def rig_set(model: Model, vr: float, seed: int, cpr: int | None = None, rate: float = 200.0) -> SimSet:
    """Open-loop voltage steps of both signs from several voltages, logged with noise and quantisation."""
    rng = np.random.default_rng(seed + 2000)
    cpr = cpr or int(rng.choice([1024, 2048, 4096]))
    J, b, Tc = model.shaft()
    m = model.motor
    a, c = m.kt / m.R, m.kt * m.kg / m.R
    lim = model.extension("current-limit")
    Tlim = m.kt * lim.parameters["current_limit"] if lim else math.inf
    tau = J / (b + c)
    exps = []
    for i, frac in enumerate((0.25, 0.4, 0.6, 0.8, 1.0)):
        V = round(frac * vr, 3)
        d = float(np.clip(3.0 * tau, 0.3, 2.0))
        seq = [(0.0, 0.2), (V, d), (0.0, max(0.5, 2 * tau)), (-V, d), (0.0, max(0.5, 2 * tau))]
        exps.append((f"ol-{i}", seq))
    exps.append(
        (
            "ol-mixed",
            [
                (0.0, 0.2),
                (0.5 * vr, 1.5 * tau),
                (-0.3 * vr, 2 * tau),
                (0.7 * vr, tau),
                (0.0, 1.0),
                (-0.9 * vr, 1.5 * tau),
                (0.0, 1.0),
            ],
        )
    )
    out = []
    for eid, seq in exps:
        starts = np.concatenate([[0.0], np.cumsum([s[1] for s in seq])])
        t = np.arange(int(round(starts[-1] * rate)) + 1) / rate
        k = np.searchsorted(t, starts[:-1] - 1e-12)
        breaks = t[np.minimum(k, len(t) - 1)]
        vals = np.array([s[0] for s in seq])
        theta0 = float(rng.uniform(-20, 20))
        th = reference_piecewise(t, breaks, vals, J, b, Tc, a, c, Tlim, theta0)
        logged = vals[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 0.02, t.shape)
        counts = np.floor(th * cpr / (2 * math.pi)).astype(np.int64)
        out.append(
            SimExperiment(
                eid,
                "open-loop-step",
                f"loaded/{eid}.csv",
                {"time_s": t, "voltage_V": logged, "position_counts": counts},
            )
        )
    rig = {
        "gear_ratio": model.gear_ratio,
        "encoder_counts_per_rev": cpr,
        "voltage_limit_V": vr,
        "motor_resistance_ohm": m.R,
    }
    return SimSet(f"random-rig-{seed}", rig, tuple(out))


def effort_axis(seed: int) -> tuple[tuple[float, float, float], SimSet]:
    """A current-controlled linear axis (EMPS-like ranges) excited by random force levels.

    Returns ((M, Fv, Fc), set): one long effort-log (20 s at 1 kHz, 1 um encoder) and a short
    second one, both simulated by the reference; the axis is free, so it drifts.
    """
    rng = np.random.default_rng(seed + 3000)
    M = float(rng.uniform(20.0, 150.0))
    Fv = float(rng.uniform(50.0, 400.0))
    Fc = float(rng.uniform(5.0, 40.0))
    out = []
    for eid, dur in (("long", 20.0), ("short", 6.0)):
        levels, times, t_now, sign = [], [], 0.0, 1.0
        while t_now < dur:
            levels.append(sign * rng.uniform(1.2, 4.0) * Fc)
            times.append(t_now)
            t_now += rng.uniform(0.05, 0.6)
            sign = -sign if rng.random() < 0.7 else sign
        t = np.arange(int(dur * 1000) + 1) / 1000.0
        k = np.searchsorted(t, np.array(times) - 1e-12)
        breaks = t[np.minimum(k, len(t) - 1)]
        vals = np.array(levels)
        th = reference_piecewise(t, breaks, vals, M, Fv, Fc, 1.0, 0.0, math.inf, 0.0)
        force = vals[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 0.2, t.shape)
        pos = np.round(th / 1e-6) * 1e-6
        out.append(SimExperiment(eid, "effort-log", f"{eid}.csv", {"time_s": t, "position_m": pos, "force_N": force}))
    return (M, Fv, Fc), SimSet(f"effort-axis-{seed}", {"axis": "linear", "gear_ratio": 1.0}, tuple(out))
