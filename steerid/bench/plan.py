"""The bench kinds of ``steerid simulate``: ratio, guidance and feedback sweeps from a plan.

The plan's ``bench:`` block holds the bench's parameters (docs/calibrate-bench.md, YAML units:
``moving_mass_kg``, ``loop_frequency_Hz``, ``loop_damping``, ``delay_ms``,
``steering_stiffness_N_per_mm``, ``steering_damping_N_s_per_mm``, ``ratio_mm_per_rad``,
``gimbal_error``, ``gimbal_phase_deg``, ...); missing ones take the defaults of
:class:`steerid.bench.model.BenchModel`. Logged values are rounded to the sensors' resolution
(0.0001 deg, 0.01 um, 0.01 N) so that the files stay small.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.simexp import SimExperiment, get_key as get
from ..errors import InputError
from .sim import Sweep, feedback, grid, guidance, ratio_sweep


def _noise(facts) -> dict:
    n = facts.noise
    return {
        "angle_rad": math.radians(float(n["angle_deg"])),
        "rack_m": float(n["rack_mm"]) * 1e-3,
        "force_N": float(n["force_N"]),
    }


def _sweep(exp, where, amplitude, offset, unit_scale=1.0) -> tuple[Sweep, float]:
    dur = get(exp, "duration_s", where, 50.0)
    f0 = get(exp, "f0_Hz", where, 0.1)
    f1 = get(exp, "f1_Hz", where, 5.0)
    rate = get(exp, "rate_hz", where, 1000.0)
    if not (dur > 0 and 0 < f0 < f1 and rate > 0):
        raise InputError(f"{where}: keys 'duration_s', 'f0_Hz', 'f1_Hz', 'rate_hz': need duration > 0 and 0 < f0 < f1")
    return Sweep(dur, f0, f1, amplitude * unit_scale, offset * unit_scale), rate


def _check_rate(facts, rate, where):
    try:
        grid(0.0, rate, facts.bench.period)
    except ValueError as exc:
        raise InputError(f"{where}: key 'rate_hz': {exc}") from None


def ratio(facts, exp, eid, where):
    """A simulated ratio sweep (steering angle -> rack position) from a plan entry."""
    lock = get(exp, "lock_deg", where, 540.0)
    dur = get(exp, "duration_s", where, 60.0)
    rate = get(exp, "rate_hz", where, 100.0)
    d = ratio_sweep(facts.bench, math.radians(lock), dur, rate, facts.rng, _noise(facts))
    return SimExperiment(
        eid,
        "ratio-sweep",
        f"bench/{eid}.csv",
        {
            "time_s": d["time"],
            "steering_angle_deg": np.round(np.degrees(d["steering_angle"]), 4),
            "rack_position_mm": np.round(d["rack_position"] * 1e3, 5),
        },
    )


def guidance_sweep(facts, exp, eid, where):
    """A simulated guidance sweep (virtual spring, optional compensation) from a plan entry."""
    k = get(exp, "virtual_stiffness_N_per_mm", where, 400.0)
    comp = exp.get("compensation") or {}
    if not isinstance(comp, dict):
        raise InputError(f"{where}: key 'compensation': a mapping with inertia_mass_kg and delay_ms expected")
    mc = get(comp, "inertia_mass_kg", f"{where}: compensation", 0.0)
    td = get(comp, "delay_ms", f"{where}: compensation", 0.0)
    sweep, rate = _sweep(
        exp, where, get(exp, "amplitude_deg", where, 20.0), get(exp, "center_deg", where, 0.0), math.pi / 180
    )
    _check_rate(facts, rate, where)
    d = guidance(facts.bench, sweep, k * 1e3, mc, td * 1e-3, rate, facts.rng, _noise(facts))
    return SimExperiment(
        eid,
        "guidance-sweep",
        f"bench/{eid}.csv",
        {
            "time_s": d["time"],
            "steering_angle_deg": np.round(np.degrees(d["steering_angle"]), 4),
            "rack_position_mm": np.round(d["rack_position"] * 1e3, 5),
            "force_ref_N": np.round(d["force_ref"], 2),
            "force_meas_N": np.round(d["force_meas"], 2),
        },
        {"virtual_stiffness_N_per_mm": k, "compensation": {"inertia_mass_kg": mc, "delay_ms": td}},
    )


def feedback_sweep(facts, exp, eid, where):
    """A simulated feedback sweep (force reference, optional peak-value control) from a plan entry."""
    amp = get(exp, "amplitude_N", where, 500.0)
    off = get(exp, "offset_N", where, 0.0)
    pvc = exp.get("pvc", False)
    if not isinstance(pvc, bool):
        raise InputError(f"{where}: key 'pvc': true or false expected, not {pvc!r}")
    thr = get(exp, "pvc_threshold_N", where, 0.05 * amp)
    sweep, rate = _sweep(exp, where, amp, off)
    _check_rate(facts, rate, where)
    d = feedback(facts.bench, sweep, rate, facts.rng, _noise(facts), pvc, thr)
    keys = {"amplitude_N": amp, "offset_N": off}
    if pvc:
        keys["pvc"] = {"on": True, "threshold_N": thr}
    return SimExperiment(
        eid,
        "feedback-sweep",
        f"bench/{eid}.csv",
        {"time_s": d["time"], "force_ref_N": np.round(d["force_ref"], 2), "force_meas_N": np.round(d["force_meas"], 2)},
        keys,
    )


GENERATORS = {"ratio-sweep": ratio, "guidance-sweep": guidance_sweep, "feedback-sweep": feedback_sweep}
