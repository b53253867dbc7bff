"""Rigs shaped like the measured ones users reported, simulated by the independent reference
(tests/support/reference_effects.py): long torque-step logs of a free motor with friction per direction in
both parts, replicates that differ run to run, and a pendulum under gravity.

None of these shares code with steerid's kernels; the logs are written as a bench would (counts
floored, a noisy torque estimate).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from steerid.core.simexp import SimExperiment, SimSet
from support.reference_effects import _contact, _step, ref_params, ref_simulate

CPR = 4096


def _counts(th: np.ndarray, cpr: int = CPR) -> np.ndarray:
    return np.floor(th * cpr / (2 * math.pi)).astype(np.int64)


# the measured torque-step motor: J 1.2e-4 (catalogue), forward Tc 0.037 / b 9.5e-5, backward 0.003 / 1.75e-4
TORQUE_STEP_MOTOR = dict(J=1.2e-4, tc_pos=0.037, b_pos=9.5e-5, tc_neg=0.003, b_neg=1.75e-4)


def torque_step_set(
    seed: int = 0,
    replicates: int = 3,
    rate: float = 1000.0,
    duration: float = 20.0,
    run_to_run: float = 0.0,
    levels=((0.05, 1.3), (0.045, 1.5), (-0.02, 1.4), (-0.025, 1.25)),
    plant: dict | None = None,
    name: str = "torque-steps",
) -> tuple[SimSet, dict]:
    """Torque held for half the log, then stepped up by a factor, both directions, ``replicates`` runs each.

    ``run_to_run``: the relative spread of the friction between replicate runs (the rig's repeatability;
    drawn per run, uniform in +- run_to_run)."""
    pl = dict(TORQUE_STEP_MOTOR, **(plant or {}))
    rng = np.random.default_rng(7000 + seed)
    t = np.arange(0.0, duration, 1.0 / rate)
    exps = []
    for li, (T0, up) in enumerate(levels):
        for r in range(replicates):
            f = 1.0 + (float(rng.uniform(-run_to_run, run_to_run)) if run_to_run else 0.0)
            p = ref_params(
                Jm=pl["J"],
                Tcl_pos=pl["tc_pos"] * f,
                Tcl_neg=pl["tc_neg"] * f,
                bl=pl["b_pos"] * f,
                bl_neg=pl["b_neg"] * f,
                effort=1.0,
            )
            tq = np.where(t < duration / 2, T0, T0 * up)
            th = ref_simulate(t, t, tq, p, 0.0, 2e-5, 0.0)
            eid = f"step{li}-run{r + 1}"
            exps.append(
                SimExperiment(
                    eid,
                    "effort-log",
                    f"loaded/{eid}.csv",
                    {"time_s": t, "position_counts": _counts(th), "torque_N_m": tq + rng.normal(0.0, 2e-4, t.shape)},
                )
            )
    rig = {"gear_ratio": 1.0, "encoder_counts_per_rev": CPR}
    return SimSet(f"{name}-{seed}", rig, tuple(exps)), pl


# a pendulum on a direct-drive motor (J 0.063 published; fit-load without gravity answered 0.22)
PENDULUM = dict(J=0.063, b=0.012, Tc=0.03, G=1.2, zero=0.0)


def pendulum_set(
    seed: int = 0,
    rates=(300.0, 400.0, 500.0),
    duration: float = 12.0,
    spikes: float = 1e-3,
    plant: dict | None = None,
    name: str = "pendulum",
) -> tuple[SimSet, dict]:
    """Three effort logs of a pendulum (-G sin(theta - zero)) swung by torque sines of rising amplitude, from
    hanging to near the top (0 to about pi), torque estimated from the drive current: a little noise and a
    share ``spikes`` of single-sample spikes ten times the torque's range."""
    pl = dict(PENDULUM, **(plant or {}))
    rng = np.random.default_rng(8000 + seed)
    exps = []
    for i, rate in enumerate(rates):
        t = np.arange(0.0, duration, 1.0 / rate)
        f = (0.3, 0.45, 0.6)[i % 3]
        amp = pl["G"] * np.minimum(0.2 + 0.8 * t / duration, 1.0) * 0.35
        tq = amp * np.sin(2 * math.pi * f * t) + 0.15 * pl["G"] * np.sin(2 * math.pi * 2.3 * f * t + i)
        p = ref_params(Jm=pl["J"], bm=pl["b"], Tcm=pl["Tc"], effort=1.0, grav=pl["G"], gn=1.0, gz=pl["zero"])
        th = ref_simulate(t, t, tq, p, 0.0, 2e-5, 0.0)
        logged = tq + rng.normal(0.0, 0.005 * pl["G"], t.shape)
        hit = rng.random(t.shape) < spikes
        logged[hit] += rng.choice([-1.0, 1.0], hit.sum()) * 10.0 * float(np.ptp(tq))
        eid = f"swing-{int(rate)}Hz"
        exps.append(
            SimExperiment(
                eid,
                "effort-log",
                f"loaded/{eid}.csv",
                {"time_s": t, "position_counts": _counts(th, 8192), "torque_N_m": logged},
            )
        )
    rig = {"gear_ratio": 1.0, "encoder_counts_per_rev": 8192}
    return SimSet(f"{name}-{seed}", rig, tuple(exps)), pl


# a pendulum on a direct-drive motor swung up to the inverted position by its energy (12 N m actuator, an
# unbalance of 8 N m): near the top noise alone decides which way it falls, so a free run diverges for any model
SWING_UP = dict(J=0.05, b=0.01, Tc=0.05, G=8.0, zero=0.0, limit=12.0)


@njit(cache=True)
def _swing_up(p, h, rate, duration, gain, top, limit, quantum, theta0, seed_noise):
    """(t, theta, applied torque) of the energy controller u = sat(gain (E* - E) sgn w) (E = J w^2 / 2 +
    G (1 - cos theta), E* = ``top`` times the energy at the inverted position), run at ``rate`` on the encoder's
    reading (and its backward-difference speed), the plant stepped by the reference's own Euler step."""
    n = int(duration * rate) + 1
    t = np.arange(n) / rate
    th = np.empty(n)
    u = np.empty(n)
    s = np.array([theta0, 0.0, theta0, 0.0, 0.0, 0.0, 0.0])
    k_ct, d_ct = _contact(p)
    J, G = p[0], p[26]
    prev = math.floor(theta0 / quantum) * quantum
    w_est = 0.0
    steps = int(round(1.0 / (rate * h)))
    for i in range(n):
        reading = math.floor(s[0] / quantum) * quantum
        if i > 0:
            w_est = 0.7 * w_est + 0.3 * (reading - prev) * rate
        prev = reading
        E = 0.5 * J * w_est * w_est + G * (1.0 - math.cos(reading))
        sg = 1.0 if w_est >= 0 else -1.0
        if abs(w_est) < 0.2:  # at rest: a kick to start the pumping
            sg = 1.0 if math.sin(7.0 * t[i] + seed_noise) >= 0 else -1.0
        ui = gain * (top * 2.0 * G - E) * sg
        ui = min(max(ui, -limit), limit)
        th[i] = s[0]
        u[i] = ui
        for _ in range(steps):
            _step(s, ui, h, p, k_ct, d_ct)
    return t, th, u


def swing_up_set(
    seed: int = 0,
    logs: int = 3,
    rate: float = 500.0,
    duration: float = 12.0,
    spike_share: float = 0.05,
    spike_to: float = 17.0,
    plant: dict | None = None,
    name: str = "swing-up",
) -> tuple[SimSet, dict]:
    """Effort logs of the pendulum swung up to (and over or back from) the inverted position: the drive's torque
    estimate from its current (a little noise); the first log carries isolated single-sample spikes to
    ``spike_to`` N m on ``spike_share`` of its samples (the rig's effort_limit is the actuator's 12 N m)."""
    pl = dict(SWING_UP, **(plant or {}))
    rng = np.random.default_rng(9000 + seed)
    cpr = 8192
    p = ref_params(Jm=pl["J"], bm=pl["b"], Tcm=pl["Tc"], effort=1.0, grav=pl["G"], gn=1.0, gz=pl["zero"])
    exps = []
    for k in range(logs):
        top = float(rng.uniform(0.97, 1.01))
        t, th, tq = _swing_up(
            p,
            1e-5,
            rate,
            duration,
            float(rng.uniform(1.5, 3.0)),
            top,
            pl["limit"],
            2 * math.pi / cpr,
            0.0,
            float(rng.uniform(0, 6)),
        )
        logged = tq + rng.normal(0.0, 0.01 * pl["limit"], t.shape)
        if k == 0 and spike_share > 0:
            hit = np.flatnonzero(rng.random(t.shape) < spike_share)
            hit = hit[np.diff(np.concatenate([[-2], hit])) > 1]  # isolated: no two in a row
            logged[hit] = rng.choice([-1.0, 1.0], hit.size) * spike_to * rng.uniform(0.8, 1.0, hit.size)
        eid = f"swing-{k + 1}"
        exps.append(
            SimExperiment(
                eid,
                "effort-log",
                f"loaded/{eid}.csv",
                {"time_s": t, "position_counts": _counts(th, cpr), "torque_N_m": logged},
            )
        )
    rig = {"gear_ratio": 1.0, "encoder_counts_per_rev": cpr, "effort_limit": pl["limit"]}
    return SimSet(f"{name}-{seed}", rig, tuple(exps)), pl
