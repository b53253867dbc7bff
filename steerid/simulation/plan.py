"""``steerid simulate``: recording sets made from a model and a plan (the example's and the tests' data).

A plan is a mapping::

    name: my-set
    seed: 1                      # every random draw comes from numpy's Generator(PCG64(seed))
    rig: {encoder_counts_per_rev: 4096, voltage_limit_V: 20}
    noise: {voltage_V: 0.02, current_A: 0.005, speed_rel: 0.003, speed_rpm: 1.0}
    experiments:
      - {kind: motor-step, voltages_V: [4, 8, 12], trials: 2, duration_s: 0.5, rate_hz: 1000}
      ...

The simulation is the exact kernel (:mod:`steerid.models.kernel`); sensors are modelled as
docs/recordings.md says: the encoder is floored to whole counts, voltages and currents carry
Gaussian noise, the speed reading of a speed-vs-voltage point a relative and an absolute error.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..errors import InputError
from .. import effects
from ..bench import plan as bench_plan
from ..bench.model import bench_from_yaml
from ..models.params import Model
from ..core.pid import simulate_closed_loop
from ..core.plant import ext_params, simulate_model
from ..core.recording import KINDS
from ..core.signal import level_starts
from ..io.recordings import read_controller, read_rig
from ..core.simexp import SimExperiment, SimSet, get_key as _get, number_pairs

G = 9.80665
MAX_SAMPLES = 5e7  # samples of one simulated experiment (400 MB per column)
DEFAULT_NOISE = {
    "voltage_V": 0.02,
    "current_A": 0.005,
    "speed_rel": 0.003,
    "speed_rpm": 1.0,
    "time_jitter_s": 0.0,
    # bench sensors: load cell, rack position, steering angle
    "force_N": 2.0,
    "rack_mm": 0.0005,
    "angle_deg": 0.002,
    # a current-controlled drive's logged effort (N m, or N on a linear axis): its current estimate
    "effort": 0.0005,
}


class _PlanFacts:
    """Plan-level facts every experiment generator needs."""

    def __init__(self, model: Model | None, plan: dict, where: str):
        self.model, self.where = model, where
        seed = plan.get("seed", 0)
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise InputError(f"{where}: key 'seed': a non-negative whole number expected, not {seed!r}")
        self.rng = np.random.Generator(np.random.PCG64(seed))
        noise = plan.get("noise") or {}
        if not isinstance(noise, dict) or set(noise) - set(DEFAULT_NOISE):
            raise InputError(f"{where}: key 'noise': a mapping of {', '.join(DEFAULT_NOISE)} expected, not {noise!r}")
        self.noise = {**DEFAULT_NOISE, **{k: _get(noise, k, f"{where}: noise") for k in noise}}
        if any(v < 0 for v in self.noise.values()):
            raise InputError(f"{where}: key 'noise': noise levels cannot be negative ({noise!r})")
        raw_rig = plan.get("rig") or {}
        read_rig(where, raw_rig)  # the facts the manifest will carry must read back
        rig = {k: v for k, v in raw_rig.items() if v is not None}  # a null fact reads as absent
        if model is not None:
            if model.motor is not None:
                rig.setdefault("motor_resistance_ohm", model.motor.R)
            rig.setdefault("gear_ratio", model.gear_ratio)
            rig.setdefault("encoder_counts_per_rev", 4096)
            if model.motor is not None:  # (an effort-driven rig has no voltage limit)
                rig.setdefault("voltage_limit_V", 24.0)
            if model.axis == "linear":
                rig["axis"] = "linear"
        self.rig = rig
        self.bench = bench_from_yaml(plan.get("bench"), f"{where}: key 'bench'")
        self.cpr = float(rig.get("encoder_counts_per_rev", 4096))
        self.vmax = float(rig.get("voltage_limit_V", 24.0))

    def counts(self, theta: np.ndarray) -> np.ndarray:
        return np.floor(theta * self.cpr / (2 * math.pi)).astype(np.int64)

    def free_angle(self) -> float:
        """Where a free motor shaft happens to rest: a random fraction of a count past zero."""
        return float(self.rng.uniform(0.0, 2 * math.pi / self.cpr))

    def times(self, duration: float, rate: float) -> np.ndarray:
        n = duration * rate
        if not (duration > 0 and rate > 0 and 1 <= n <= MAX_SAMPLES):
            raise InputError(
                f"{self.where}: duration {duration:g} s at {rate:g} Hz: between 1 and {MAX_SAMPLES:g} "
                "samples per experiment can be simulated"
            )
        t = np.arange(int(round(n)) + 1) / rate
        jit = float(self.noise["time_jitter_s"])
        if jit > 0:
            # logger jitter, bounded so that time still increases after rounding to 9 digits
            j = np.clip(self.rng.normal(0.0, jit, t.shape), -0.4 / rate, 0.4 / rate)
            j[0] = 0.0
            t = t + j
        return t

    def volts_logged(self, v: np.ndarray) -> np.ndarray:
        return v + self.rng.normal(0.0, float(self.noise["voltage_V"]), np.shape(v))


def _check_volts(facts: _PlanFacts, volts, where: str) -> None:
    for v in volts:
        if abs(v) > facts.vmax + 1e-12:
            raise InputError(f"{where}: voltage {v:g} V exceeds rig.voltage_limit_V = {facts.vmax:g} V")


def _run_voltage(
    model: Model, t: np.ndarray, seg_t: np.ndarray, seg_u: np.ndarray, theta0: float = 0.0
) -> tuple[np.ndarray, np.ndarray]:
    """Simulate a voltage-driven experiment, every extension of the model included."""
    return simulate_model(model, False, seg_t, seg_u, t, theta0)


def _need_motor(facts: _PlanFacts, where: str) -> None:
    if facts.model is None:
        raise InputError(f"{where}: needs a model (--model): only bench kinds are simulated without one")
    if facts.model.motor is None:
        raise InputError(f"{where}: needs a model with a motor block")


def _speed_vs_voltage(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    volts = _get(exp, "voltages_V", where, kind=list)
    _check_volts(facts, volts, where)
    settle = _get(exp, "settle_s", where, 3.0)
    bare = facts.model.without_load()
    speeds = []
    for v in volts:
        t = np.array([0.0, settle])
        _, w = _run_voltage(bare, t, np.array([0.0]), np.array([v]))
        speeds.append(w[-1])
    speeds = np.array(speeds)
    moving = speeds != 0.0
    noisy = speeds * (1 + facts.rng.normal(0, facts.noise["speed_rel"], speeds.shape))
    noisy += facts.rng.normal(0, facts.noise["speed_rpm"] * 2 * math.pi / 60, speeds.shape)
    rpm = np.where(moving, noisy * 60 / (2 * math.pi), 0.0)
    return SimExperiment(
        eid,
        "speed-vs-voltage",
        f"motor/{eid}.csv",
        {"voltage_V": facts.volts_logged(np.array(volts)), "speed_rpm": rpm},
    )


def _no_load_current(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    """The bare motor at steady speeds, with the current it draws there: the torque balance kt i = b w + Tcf sgn(w)
    (a current meter's noise on i; the speed read as a speed-vs-voltage point's)."""
    _need_motor(facts, where)
    volts = _get(exp, "voltages_V", where, kind=list)
    _check_volts(facts, volts, where)
    settle = _get(exp, "settle_s", where, 3.0)
    bare = facts.model.without_load()
    m = facts.model.motor
    speeds = np.array(
        [_run_voltage(bare, np.array([0.0, settle]), np.array([0.0]), np.array([v]))[1][-1] for v in volts]
    )
    cur = np.where(speeds != 0.0, (m.b * speeds + m.Tcf * np.sign(speeds)) / m.kt, 0.0)
    cur = cur + facts.rng.normal(0, facts.noise["current_A"], cur.shape)
    noisy = speeds * (1 + facts.rng.normal(0, facts.noise["speed_rel"], speeds.shape))
    noisy += facts.rng.normal(0, facts.noise["speed_rpm"] * 2 * math.pi / 60, speeds.shape)
    rpm = np.where(speeds != 0.0, noisy * 60 / (2 * math.pi), 0.0)
    return SimExperiment(
        eid,
        "no-load-current",
        f"motor/{eid}.csv",
        {"voltage_V": facts.volts_logged(np.array(volts)), "speed_rpm": rpm, "current_A": cur},
    )


def _generator(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    dur = _get(exp, "duration_s", where, 8.0)
    rate = _get(exp, "rate_hz", where, 1000.0)
    peak = _get(exp, "peak_speed_rad_per_s", where, 150.0)
    t = facts.times(dur, rate)
    f = facts.rng.uniform(0.2, 1.2, 3)
    ph = facts.rng.uniform(0, 2 * math.pi, 3)
    amp = facts.rng.uniform(0.5, 1.0, 3)
    env = np.sin(math.pi * t / dur) ** 2  # hand starts and ends at rest
    raw = sum(a * np.sin(2 * math.pi * fi * t + p) for a, fi, p in zip(amp, f, ph))
    w = env * raw
    w *= peak / max(np.max(np.abs(w)), 1e-12)
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
    return SimExperiment(
        eid,
        "generator",
        f"motor/{eid}.csv",
        {
            "time_s": t,
            "position_counts": facts.counts(theta),
            "voltage_V": facts.volts_logged(facts.model.motor.kg * w),
        },
    )


def _torque_arm(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    arm = _get(exp, "arm_length_m", where, 0.05)
    masses = np.array(_get(exp, "masses_kg", where, kind=list))
    m = facts.model.motor
    cur = (masses * G * arm + m.Tcf) / m.kt
    cur = cur + facts.rng.normal(0, facts.noise["current_A"], cur.shape)
    return SimExperiment(
        eid, "torque-arm", f"motor/{eid}.csv", {"mass_kg": masses, "current_A": cur}, {"arm_length_m": arm}
    )


def _breakaway(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    m = facts.model.motor
    ramp = _get(exp, "ramp_A_per_s", where, 0.2)
    rate = _get(exp, "rate_hz", where, 1000.0)
    i_break = m.Tcf / m.kt
    dur = _get(exp, "duration_s", where, 1.5 * i_break / ramp + 0.2)
    t = facts.times(dur, rate)
    i = ramp * t
    # a current-controlled test: the torque kt i is the applied effort, no back-EMF, no drive effects
    bare = replace(facts.model.without_load(), extensions=())
    th, _ = simulate_model(bare, True, t, m.kt * i, t, facts.free_angle())
    turned = np.flatnonzero(th >= 4 * math.pi)  # the operator stops after two turns
    cut = slice(0, int(turned[0]) + 1 if turned.size else len(t))
    cur = i + facts.rng.normal(0, facts.noise["current_A"], i.shape)
    return SimExperiment(
        eid,
        "breakaway",
        f"motor/{eid}.csv",
        {"time_s": t[cut], "current_A": cur[cut], "position_counts": facts.counts(th)[cut]},
    )


def _motor_steps(facts: _PlanFacts, exp: dict, eid: str, where: str) -> list[SimExperiment]:
    _need_motor(facts, where)
    volts = _get(exp, "voltages_V", where, kind=list)
    _check_volts(facts, volts, where)
    trials = _get(exp, "trials", where, 1, kind=int)
    dur = _get(exp, "duration_s", where, 0.5)
    rate = _get(exp, "rate_hz", where, 1000.0)
    t_step = _get(exp, "step_at_s", where, 0.05)
    bare = facts.model.without_load()
    out = []
    for v in volts:
        for k in range(trials):
            t = facts.times(dur, rate)
            ks = int(np.searchsorted(t, t_step))
            # the operator's command reaches the drive between two logger samples
            t_cmd = t[ks] - facts.rng.uniform(0.0, 1.0) * (t[ks] - t[ks - 1])
            th, _ = _run_voltage(bare, t, np.array([0.0, t_cmd]), np.array([0.0, v]), facts.free_angle())
            logged = np.where(np.arange(len(t)) >= ks, v, 0.0)
            sid = f"{eid}-{'m' if v < 0 else ''}{abs(v):04.1f}V-{k + 1}".replace(".", "p")
            out.append(
                SimExperiment(
                    sid,
                    "motor-step",
                    f"motor/steps/{sid}.csv",
                    {"time_s": t, "voltage_V": facts.volts_logged(logged), "position_counts": facts.counts(th)},
                )
            )
    return out


def _sequence(exp: dict, where: str, level: str = "voltage_V") -> list[tuple[float, float]]:
    out = number_pairs(exp.get("sequence"), f"{where}: key 'sequence'", f"[{level}, duration_s]")
    for j, (_, dur) in enumerate(out):
        if dur <= 0:
            raise InputError(
                f"{where}: key 'sequence[{j}]': [{level}, duration_s > 0] expected, not {exp['sequence'][j]!r}"
            )
    return out


def _open_loop(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    seq = _sequence(exp, where)
    _check_volts(facts, [v for v, _ in seq], where)
    rate = _get(exp, "rate_hz", where, 200.0)
    start = _get(exp, "start_rad", where, 0.0)
    t = facts.times(sum(d for _, d in seq), rate)
    seg_t = level_starts(t, [d for _, d in seq])
    seg_u = np.array([v for v, _ in seq])
    th, _ = _run_voltage(facts.model, t, seg_t, seg_u, start)
    logged = seg_u[np.searchsorted(seg_t, t, side="right") - 1]
    return SimExperiment(
        eid,
        "open-loop-step",
        f"loaded/{eid}.csv",
        {"time_s": t, "voltage_V": facts.volts_logged(logged), "position_counts": facts.counts(th)},
    )


def _loaded_breakaway(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    ramp = _get(exp, "ramp_V_per_s", where, 1.0)  # either sign: a negative ramp breaks away backwards
    if ramp == 0.0:
        raise InputError(f"{where}: key 'ramp_V_per_s': a rate other than 0 expected (V/s, either sign)")
    rate = _get(exp, "rate_hz", where, 200.0)
    start = _get(exp, "start_rad", where, 0.0)
    m = facts.model.motor
    _, _, Tc = facts.model.shaft()
    v_break = Tc * m.R / m.kt
    dur = _get(exp, "duration_s", where, min(1.3 * v_break / abs(ramp) + 0.3, facts.vmax / abs(ramp)))
    t = facts.times(dur, rate)
    v = np.clip(ramp * t, -facts.vmax, facts.vmax)
    th, _ = _run_voltage(facts.model, t, t, v, start)
    return SimExperiment(
        eid,
        "loaded-breakaway",
        f"loaded/{eid}.csv",
        {"time_s": t, "voltage_V": facts.volts_logged(v), "position_counts": facts.counts(th)},
    )


def _closed_loop(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    _need_motor(facts, where)
    raw = exp.get("controller")
    ctrl = read_controller(where, raw)  # as the reader will read it back
    targets = number_pairs(exp.get("targets"), f"{where}: key 'targets'", "[time_s, position_rad]")
    rate = _get(exp, "rate_hz", where, 200.0)
    dur = _get(exp, "duration_s", where)
    start = _get(exp, "start_rad", where, 0.0)
    t = facts.times(dur, rate)
    tt = np.array([float(a) for a, _ in targets])
    rr = np.array([float(b) for _, b in targets])
    E, delay = ext_params(facts.model, False)
    res = simulate_closed_loop(
        E, ctrl, t, tt, rr, facts.vmax, theta0=start, quantum=2 * math.pi / facts.cpr, delay=delay
    )
    ref_logged = rr[np.maximum(np.searchsorted(tt, t, side="right") - 1, 0)]
    ctrl_doc = {k: v for k, v in raw.items()}
    return SimExperiment(
        eid,
        "closed-loop",
        f"loaded/{eid}.csv",
        {
            "time_s": t,
            "reference_rad": ref_logged,
            "position_counts": facts.counts(res.position),
            "voltage_V": res.voltage,
        },
        {"controller": ctrl_doc},
    )


def _effort_log(facts: _PlanFacts, exp: dict, eid: str, where: str) -> SimExperiment:
    """A current-controlled drive applying the ``sequence`` of [effort, duration_s] (N m, or N on a linear axis)."""
    if facts.model is None:
        raise InputError(f"{where}: needs a model (--model): only bench kinds are simulated without one")
    seq = _sequence(exp, where, "effort")
    rate = _get(exp, "rate_hz", where, 1000.0)
    start = _get(exp, "start_rad", where, 0.0)
    t = facts.times(sum(d for _, d in seq), rate)
    seg_t = level_starts(t, [d for _, d in seq])
    seg_u = np.array([v for v, _ in seq])
    th, _ = simulate_model(facts.model, True, seg_t, seg_u, t, start)
    applied = seg_u[np.searchsorted(seg_t, t, side="right") - 1]
    logged = applied + facts.rng.normal(0.0, float(facts.noise["effort"]), t.shape)
    if facts.model.axis == "linear":
        cols = {"time_s": t, "position_m": th, "force_N": logged}
    else:
        cols = {"time_s": t, "position_counts": facts.counts(th), "torque_N_m": logged}
    return SimExperiment(eid, "effort-log", f"loaded/{eid}.csv", cols)


_GENERATORS = {
    "speed-vs-voltage": _speed_vs_voltage,
    "generator": _generator,
    "torque-arm": _torque_arm,
    "breakaway": _breakaway,
    "motor-step": _motor_steps,
    "no-load-current": _no_load_current,
    "open-loop-step": _open_loop,
    "loaded-breakaway": _loaded_breakaway,
    "closed-loop": _closed_loop,
    "effort-log": _effort_log,
    **bench_plan.GENERATORS,
}


def simulate_plan(model: Model | None, plan: dict, plan_name: str = "plan") -> SimSet:
    """Run every experiment of ``plan`` on ``model`` (None for a plan of bench kinds only, whose
    bench is the plan's ``bench`` block); deterministic for a given seed."""
    if not isinstance(plan, dict) or not isinstance(plan.get("experiments"), list) or not plan["experiments"]:
        raise InputError(f"{plan_name}: key 'experiments': a plan needs a non-empty list of experiments")
    known = effects.known()
    for ext in model.extensions if model is not None else ():
        if ext.name not in known:
            raise InputError(f"model extension '{ext.name}' is not an effect steerid knows (known: {', '.join(known)})")
    facts = _PlanFacts(model, plan, plan_name)
    out: list[SimExperiment] = []
    for i, exp in enumerate(plan["experiments"]):
        where = f"{plan_name}: experiment #{i + 1}"
        if not isinstance(exp, dict) or "kind" not in exp:
            raise InputError(f"{where}: key 'kind': missing required key")
        kind = exp["kind"]
        if not isinstance(kind, str):
            raise InputError(f"{where}: key 'kind': a kind's name expected, not {kind!r}")
        where = f"{where} ({kind})"
        if kind not in _GENERATORS:
            known = ", ".join(_GENERATORS)
            extra = " (a known kind, but not simulated)" if kind in KINDS else ""
            raise InputError(f"{where}: key 'kind': cannot simulate {kind!r}{extra}; simulated kinds: {known}")
        eid = exp.get("id", kind)
        if not isinstance(eid, str) or not eid.strip() or "/" in eid or "\\" in eid or eid in (".", ".."):
            raise InputError(f"{where}: key 'id': a name without slashes expected, not {eid!r}")
        res = _GENERATORS[kind](facts, exp, eid, where)
        for r in res if isinstance(res, list) else [res]:
            if "notes" in exp:
                r.keys["notes"] = exp["notes"]
            out.append(r)
    ids = [e.id for e in out]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise InputError(f"{plan_name}: experiment id(s) used twice: {', '.join(sorted(dup))}")
    return SimSet(name=str(plan.get("name", "simulated")), rig=facts.rig, experiments=tuple(out))
