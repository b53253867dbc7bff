"""Whole recording sets from one independent reference plant: bare-motor and loaded experiments.

Every experiment of a set comes from the same plant (motor, drive, chain, steering column,
one or two hidden effects), simulated by tests/support/reference_effects.py (semi-implicit Euler at
microsecond steps, two real bodies) or by closed forms of the physics, never by steerid's
kernels. Each effect acts wherever it physically acts: the drive's dead time, current limit
and electrical lag in the bare-motor steps as in the loaded logs; the friction effects, the
load, the spring and the two-body effects on the steering side. A two-body log starts wherever
the previous motion left the slack. The ranges are wider than the hidden-effect sets':
motor time constants 20-250 ms with step levels as short as 2.5 tau, L/R 2-25 ms, static over
sliding friction 1.3-2.5 with Stribeck speeds 0.5-5 rad/s, backlash 0.05-0.6 rad, a constant
load up to 60 % of the friction, a spring centred anywhere in the travel.

The sets are written as a bench would record them (counts floored, noisy voltages and currents)
and read back by steerid as a user's files are.
"""

from __future__ import annotations

import math

import numpy as np

from steerid.core.simexp import SimExperiment, SimSet
from support.hidden import WHOLE_RANGES, Clock, hide, open_loop_logs, tones
from support.reference_effects import ref_closed_loop, ref_params, ref_simulate

G = 9.80665
N = 5.0
CPR = 4096
NOISE_V, NOISE_I = 0.02, 0.005
ORIGINAL = (1.5, 1.0, 0.1)  # the rig's original position controller (V/rad, V/(rad s), V s/rad)
LOOP_RATE = 20.0
PROFILE = (30.0, 60.0)  # its trapezoidal move profile: rad/s, rad/s^2 at the motor
WHOLE_EFFECTS = (
    "dead-time",
    "current-limit",
    "inductance",
    "backlash",
    "stribeck",
    "asymmetric-friction",
    "asymmetric-viscous",
    "constant-load",
    "centering-spring",
    "compliance",
    "gravity",
)


def draw_plant(effect: str | None, seed: int, also: str | None = None) -> dict:
    """A random plant (motor, drive, load on the motor shaft) with ``effect`` (and ``also``) hidden."""
    rng = np.random.default_rng(1000 + seed)
    kt = 0.06 * rng.uniform(0.85, 1.15)
    R = 2.0 * rng.uniform(0.85, 1.15)
    bm = 2.0e-4 * rng.uniform(0.7, 1.4)
    Tcm = 0.02 * rng.uniform(0.8, 1.25)
    tau_m = float(rng.uniform(0.02, 0.25))
    Jm = tau_m * (R * bm + kt * kt) / R
    J_L, b_L, Tc_L = 0.05 * rng.uniform(0.8, 1.25), 0.05 * rng.uniform(0.8, 1.25), 0.4 * rng.uniform(0.85, 1.15)
    p = dict(Jm=Jm, bm=bm, Tcm=Tcm, Jl=J_L / N**2, bl=b_L / N**2, Tcl_pos=Tc_L / N, Tcl_neg=Tc_L / N, kt=kt, kg=kt, R=R)
    plant = {
        "params": p,
        "delay": 0.0,
        "h": 4e-6,
        "truth": {},
        "effects": [e for e in (effect, also) if e],
        "load": (J_L, b_L, Tc_L),
        "motor": {
            "kt": kt,
            "kg": kt,
            "R": R,
            "Jm": Jm,
            "b": bm,
            "Tcf": Tcm,
            "tau": tau_m,
            "K": kt / (R * bm + kt * kt),
        },
        "rng_seed": seed,
    }
    plant["truth"], plant["delay"], plant["h"] = hide(plant["effects"], rng, p, WHOLE_RANGES)
    return plant


def rig_of(plant: dict) -> dict:
    """The rig facts of a set recorded on ``plant`` (its gear, encoder, drive limit and motor resistance)."""
    return {
        "gear_ratio": N,
        "encoder_counts_per_rev": CPR,
        "voltage_limit_V": 24.0,
        "motor_resistance_ohm": plant["motor"]["R"],
    }


def motor_of(plant: dict):
    """The plant's true motor constants as steerid's MotorParams (what a perfect fit-motor would give)."""
    from steerid.models.params import MotorParams

    m = plant["motor"]
    return MotorParams(kt=m["kt"], kg=m["kg"], R=m["R"], Jm=m["Jm"], b=m["b"], Tcf=m["Tcf"])


def read_written(name: str, plant: dict, exps, folder):
    """(the set of ``exps`` on ``plant``'s rig written to ``folder`` as a bench would, read back; the folder)."""
    import steerid
    from steerid.io.writeset import write_set

    out = write_set(SimSet(name, rig_of(plant), tuple(exps)), folder)
    return steerid.read_set(out), out


def _counts(th, cpr: int = CPR):
    return np.floor(th * cpr / (2 * math.pi)).astype(np.int64)


def _bare(plant: dict, effort: bool = False) -> np.ndarray:
    """The motor alone: no steering body, no load-side friction or effects; the drive's effects stay."""
    p = plant["params"]
    keep = {k: p[k] for k in ("Jm", "bm", "Tcm", "kt", "kg", "R", "L", "ilim") if k in p}
    return ref_params(**keep, effort=1.0 if effort else 0.0)


def _motor_experiments(plant: dict, rng) -> list[SimExperiment]:
    m = plant["motor"]
    kt, kg, R, bm, Tcm = m["kt"], m["kg"], m["R"], m["b"], m["Tcf"]
    out = []
    # speed vs voltage: steady state of the physics (the drive's effects have died away)
    volts = np.array([1.0, 2, 3.5, 5, 6.5, 8, 10, 12, 14, 16, 18, 20, -5, -10, -15, -20])
    w = np.where(kt * np.abs(volts) / R > Tcm, np.sign(volts) * (kt * np.abs(volts) / R - Tcm) / (bm + kt * kg / R), 0)
    w_noisy = np.where(w != 0, w * (1 + rng.normal(0, 0.003, w.shape)) + rng.normal(0, 2 * math.pi / 60, w.shape), 0)
    out.append(
        SimExperiment(
            "speed-sweep",
            "speed-vs-voltage",
            "motor/speed.csv",
            {"voltage_V": volts + rng.normal(0, NOISE_V, volts.shape), "speed_rpm": w_noisy * 60 / (2 * math.pi)},
        )
    )
    # generator: the shaft turned by hand, open terminals
    t = np.arange(0, 8.0, 1e-3)
    prof = np.sin(math.pi * t / 8.0) ** 2 * (np.sin(2 * math.pi * 0.4 * t) + 0.6 * np.sin(2 * math.pi * 1.1 * t + 1))
    wg = 200.0 * prof / np.max(np.abs(prof))
    th = np.concatenate([[0.0], np.cumsum(0.5 * (wg[1:] + wg[:-1]) * 1e-3)])
    out.append(
        SimExperiment(
            "generator",
            "generator",
            "motor/generator.csv",
            {"time_s": t, "position_counts": _counts(th), "voltage_V": kg * wg + rng.normal(0, NOISE_V, t.shape)},
        )
    )
    # torque arm: lifting slowly, friction against the lift
    masses = np.linspace(0.05, 0.5, 10)
    cur = (masses * G * 0.05 + Tcm) / kt + rng.normal(0, NOISE_I, masses.shape)
    out.append(
        SimExperiment(
            "torque-arm", "torque-arm", "motor/arm.csv", {"mass_kg": masses, "current_A": cur}, {"arm_length_m": 0.05}
        )
    )
    # break-away: a current ramp from rest (current controlled: no back-EMF, no drive effects)
    for k in range(2):
        ramp = 0.2
        t = np.arange(0, 1.5 * Tcm / kt / ramp + 0.3, 1e-3)
        i = ramp * t
        th = ref_simulate(t, t, kt * i, _bare(plant, effort=True), 0.0, 2e-5, 0.0)
        out.append(
            SimExperiment(
                f"breakaway-{k + 1}",
                "breakaway",
                f"motor/breakaway-{k + 1}.csv",
                {"time_s": t, "current_A": i + rng.normal(0, NOISE_I, t.shape), "position_counts": _counts(th)},
            )
        )
    # voltage steps: the drive's dead time, current limit and lag act; levels from 2.5 tau
    for v in (3.0, 6.0, 10.0, 14.0, 18.0):
        dur = float(rng.uniform(2.5, 4.0)) * m["tau"] + 0.05
        out.append(motor_step(plant, v, dur, f"step-{v:04.1f}V".replace(".", "p"), rng))
    return out


def motor_step(
    plant: dict, v: float, dur: float, sid: str, rng, rate: float = 1000.0, theta0: float = 0.0, cpr: int = CPR
) -> SimExperiment:
    """A voltage step of ``v`` at 0.05 s on the bare motor from rest at ``theta0`` rad, logged for ``dur`` s (the
    command reaches the drive between two logger samples; the logged voltage noisy, the encoder of ``cpr``
    counts a turn floored). (The sets' steps start at 0, on a count's edge, where a rig at rest sits anywhere
    in a count: fit-motor's count refit leaves a short, slow step's tau -1.1 % there at 2 V over 1.5 tau, -2.9 %
    before it.)"""
    t = np.arange(0, dur, 1.0 / rate)
    ks = int(np.searchsorted(t, 0.05))
    t_cmd = t[ks] - float(rng.uniform(0, 1)) / rate
    th = ref_simulate(t, np.array([0.0, t_cmd]), np.array([0.0, v]), _bare(plant), plant["delay"], 2e-6, theta0)
    logged = np.where(np.arange(len(t)) >= ks, v, 0.0) + rng.normal(0, NOISE_V, t.shape)
    return SimExperiment(
        sid, "motor-step", f"motor/{sid}.csv", {"time_s": t, "voltage_V": logged, "position_counts": _counts(th, cpr)}
    )


def _loaded_experiments(plant: dict, rng, rate: float = 200.0, clock: Clock | None = None) -> list[SimExperiment]:
    p0 = plant["params"]
    gap = p0.get("gap", 0.0)
    out = open_loop_logs(p0, plant["delay"], plant["h"], rng, rate, gap, clock)
    # loaded break-away: the voltage raised slowly from rest until the steering moves
    m = plant["motor"]
    Ts = plant["truth"].get("static_friction", m["Tcf"] + plant["load"][2] / N)
    v_break = Ts * m["R"] / m["kt"]
    ramp = 2.0
    t = np.arange(int((1.3 * v_break / ramp + 0.5) * rate)) / rate
    v = ramp * t
    at = {} if clock is None else {"t0": clock.start("loaded-breakaway", float(t[-1]))}
    p = ref_params(**p0, slack0=float(rng.uniform(-0.5, 0.5)) * gap, **at, **tones(p0, "loaded-breakaway"))
    th = ref_simulate(t, t, v, p, plant["delay"], plant["h"], float(rng.uniform(-30, 30)))
    out.append(
        SimExperiment(
            "loaded-breakaway",
            "loaded-breakaway",
            "loaded/breakaway.csv",
            {"time_s": t, "voltage_V": v + rng.normal(0, NOISE_V, t.shape), "position_counts": _counts(th)},
        )
    )
    out.append(closed_loop_log(plant, rng, rate, t0=None if clock is None else clock.start("closed-loop", 16.0)))
    return out


def closed_loop_log(
    plant: dict,
    rng,
    rate: float = 200.0,
    gains=ORIGINAL,
    targets=None,
    theta0: float | None = None,
    t0: float | None = None,
) -> SimExperiment:
    """The rig's position loop with its original controller (20 Hz, trapezoidal profile) on the
    plant: moves of 30, 60, 40 and 10 rad at the motor, both ways, held 4 s each."""
    th0 = float(rng.uniform(-20, 20)) if theta0 is None else theta0
    slack0 = float(rng.uniform(-0.5, 0.5)) * plant["params"].get("gap", 0.0)
    if targets is None:
        targets = [(0.0, th0), (0.5, th0 + 30.0), (4.5, th0 - 30.0), (8.5, th0 + 10.0), (12.5, th0)]
    t, r, y, u = run_loop(plant, gains, targets, 16.0, 1.0 / rate, theta0=th0, slack0=slack0, t0=t0)
    ctrl = {
        "kp": gains[0],
        "ki": gains[1],
        "kd": gains[2],
        "rate_hz": LOOP_RATE,
        "profile": {"max_speed_rad_per_s": PROFILE[0], "max_accel_rad_per_s2": PROFILE[1]},
    }
    return SimExperiment(
        "closed-loop",
        "closed-loop",
        "loaded/closed-loop.csv",
        {"time_s": t, "reference_rad": r, "position_counts": _counts(y), "voltage_V": u},
        {"controller": ctrl},
    )


def run_loop(
    plant: dict,
    gains,
    targets,
    duration: float,
    log_dt: float,
    theta0: float = 0.0,
    slack0: float = 0.0,
    rate: float = LOOP_RATE,
    profile=PROFILE,
    v_limit: float = 24.0,
    t0: float | None = None,
):
    """(t, commanded target, shaft angle, controller output) of the loop on the reference plant; ``t0`` the
    session time it starts at (a drifting friction's)."""
    p = ref_params(
        **plant["params"], slack0=slack0, **({} if t0 is None else {"t0": t0}), **tones(plant["params"], "closed-loop")
    )
    tr = np.array([a for a, _ in targets], float)
    rv = np.array([b for _, b in targets], float)
    return ref_closed_loop(
        p,
        plant["delay"],
        plant["h"],
        float(gains[0]),
        float(gains[1]),
        float(gains[2]),
        rate,
        tr,
        rv,
        v_limit,
        2 * math.pi / CPR,
        profile[0],
        profile[1],
        theta0,
        duration,
        log_dt,
    )


def whole_set(
    effect: str | None, seed: int, also: str | None = None, motor_b: float | None = None
) -> tuple[SimSet, dict]:
    """(SimSet, plant) of one plant with ``effect`` hidden: bare-motor and loaded experiments.
    ``motor_b`` overrides the motor's own viscous friction (0: none to measure)."""
    plant = draw_plant(effect, seed, also)
    if motor_b is not None:
        plant["params"]["bm"] = plant["motor"]["b"] = motor_b
        m = plant["motor"]
        m["K"] = m["kt"] / (m["R"] * motor_b + m["kt"] * m["kg"])
        m["tau"] = m["Jm"] * m["R"] / (m["R"] * motor_b + m["kt"] * m["kg"])
    rng = np.random.default_rng(2000 + seed)
    if "session-drift" in plant["effects"]:  # a session on a clock: every experiment with its started_at
        clock = Clock()
        motor = _motor_experiments(plant, rng)
        for e in motor:
            t = next((v for k, v in e.columns.items() if k.startswith("time_")), None)
            clock.start(e.id, float(t[-1] - t[0]) if t is not None else 0.0)
        exps = list(clock.stamped(motor + _loaded_experiments(plant, rng, clock=clock)))
    else:
        exps = _motor_experiments(plant, rng) + _loaded_experiments(plant, rng)
    name = f"whole-{effect or 'clean'}-{seed}"
    return SimSet(name, rig_of(plant), tuple(exps)), plant


def effort_set(effect: str | None, seed: int, duration: float = 4.0) -> tuple[SimSet, dict]:
    """A current-driven rotary axis without motor constants (gearbox and belt to the steering):
    open-loop torque sines of 0.5-20 Hz at 1 kHz, the encoder on the driven (motor) side.

    ``effect`` "compliance": the belt is a spring-damper between the driven body (a share of the
    inertia, a tenth of the friction) and the steering, resonating at 6-12 Hz."""
    rng = np.random.default_rng(3000 + seed)
    J, b, Tc = 2e-3 * rng.uniform(0.8, 1.25), 4e-3 * rng.uniform(0.8, 1.25), 0.02 * rng.uniform(0.8, 1.25)
    truth: dict = {}
    kw = dict(Jm=J, bm=b, Tcm=Tc, effort=1.0)
    h = 2e-5
    if effect == "compliance":
        share = float(rng.uniform(0.2, 0.4))
        Jm, Jl = share * J, (1 - share) * J
        jred = Jm * Jl / J
        kc = (2 * math.pi * float(rng.uniform(6.0, 12.0))) ** 2 * jred
        dc = 2 * float(rng.uniform(0.1, 0.2)) * math.sqrt(kc * jred)
        kw = dict(
            Jm=Jm,
            bm=0.1 * b,
            Tcm=0.1 * Tc,
            Jl=Jl,
            bl=0.9 * b,
            Tcl_pos=0.9 * Tc,
            Tcl_neg=0.9 * Tc,
            bodies=1.0,
            kc=kc,
            dc=dc,
            effort=1.0,
        )
        truth = {"stiffness": kc, "damping": dc, "inertia_share": share}
        h = 5e-6
    elif effect is not None:
        raise ValueError(effect)
    p = ref_params(**kw)
    exps = []
    for f in (0.5, 1.0, 2.0, 5.0, 10.0, 20.0):
        t = np.arange(0, duration, 1e-3)
        amp = 3.0 * Tc
        tq = amp * np.sin(2 * math.pi * f * t) * np.minimum(t / 0.2, 1.0)
        th = ref_simulate(t, t, tq, p, 0.0, h, float(rng.uniform(-3, 3)))
        eid = f"sine-{f:g}Hz".replace(".", "p")
        exps.append(
            SimExperiment(
                eid,
                "effort-log",
                f"loaded/{eid}.csv",
                {"time_s": t, "position_counts": _counts(th), "torque_N_m": tq + rng.normal(0, 0.002 * amp, t.shape)},
            )
        )
    rig = {"gear_ratio": 1.0, "encoder_counts_per_rev": CPR}
    plant = {"load": (J, b, Tc), "truth": truth, "effects": [effect] if effect else []}
    return SimSet(f"effort-{effect or 'clean'}-{seed}", rig, tuple(exps)), plant


def fit_written(tmp, name: str, plant: dict, exps):
    """(the set, its folder, fit-load on it with the plant's true motor constants) of ``exps`` written under ``tmp``
    (warnings silenced: a weak set's fit says what it lacks)."""
    import warnings
    import steerid
    from steerid.models.params import Model

    rs, folder = read_written(name, plant, exps, tmp / name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rs, folder, steerid.fit_load(rs, Model(motor_of(plant), N))


CONTROLLER = {
    "kp": ORIGINAL[0],
    "ki": ORIGINAL[1],
    "kd": ORIGINAL[2],
    "rate_hz": LOOP_RATE,
    "profile": {"max_speed_rad_per_s": PROFILE[0], "max_accel_rad_per_s2": PROFILE[1]},
}


def closed_loop_move(
    plant: dict, eid: str, targets, duration: float, theta0: float, rate: float = 200.0
) -> SimExperiment:
    """A closed-loop log of ``targets`` ([time_s, position_rad] pairs) for ``duration`` s from ``theta0``: the rig's
    position loop (its original controller, 20 Hz, trapezoidal profile) on the reference plant."""
    t, r, y, u = run_loop(plant, ORIGINAL, targets, duration, 1.0 / rate, theta0=theta0)
    return SimExperiment(
        eid,
        "closed-loop",
        f"loaded/{eid}.csv",
        {"time_s": t, "reference_rad": r, "position_counts": _counts(y), "voltage_V": u},
        {"controller": CONTROLLER},
    )
