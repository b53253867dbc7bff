"""Random but realistic bare motors and the plans that test them (seeded)."""

import numpy as np

from steerid.models.params import Extension, Model, MotorParams


def random_motor(seed: int) -> tuple[Model, dict]:
    rng = np.random.default_rng(seed)
    kt = rng.uniform(0.02, 0.15)
    R = rng.uniform(0.5, 4.0)
    frac = rng.uniform(0.05, 0.3)  # share of viscous friction in the total damping
    b = frac * kt * kt / R
    tau = rng.uniform(0.01, 0.1)
    Jm = tau * (b + kt * kt / R)
    vr = float(rng.choice([12.0, 24.0, 30.0]))
    V0 = rng.uniform(0.03, 0.1) * vr  # break-away voltage
    Tcf = kt * V0 / R
    exts = ()
    if rng.random() < 0.5:
        exts = (Extension("current-limit", {"current_limit": float(rng.uniform(0.3, 0.7) * vr / R)}),)
    model = Model(MotorParams(kt=kt, kg=kt, R=R, Jm=Jm, b=b, Tcf=Tcf), extensions=exts)
    K = model.motor.K
    cpr = int(rng.choice([1024, 2048, 4096]))
    t_max = 0.3 * kt * vr / R
    i_break = Tcf / kt
    plan = {
        "name": f"random-motor-{seed}",
        "seed": seed,
        "rig": {"encoder_counts_per_rev": cpr, "voltage_limit_V": vr},
        "noise": {"voltage_V": 0.02, "current_A": 0.005, "speed_rel": 0.003, "speed_rpm": 1.0},
        "experiments": [
            {
                "kind": "speed-vs-voltage",
                "id": "sv",
                "voltages_V": [float(v) for v in np.linspace(vr / 20, vr, 16)] + [-vr / 2, -vr],
            },
            {
                "kind": "generator",
                "id": "gen",
                "duration_s": 8,
                "rate_hz": 1000,
                "peak_speed_rad_per_s": float(0.8 * K * vr),
            },
            {
                "kind": "torque-arm",
                "id": "arm",
                "arm_length_m": 0.05,
                "masses_kg": [float(m) for m in np.linspace(0.1, 1.0, 8) * t_max / (9.80665 * 0.05)],
            },
            {"kind": "breakaway", "id": "brk-1", "ramp_A_per_s": float(i_break / 1.5)},
            {"kind": "breakaway", "id": "brk-2", "ramp_A_per_s": float(i_break / 1.5)},
            {
                "kind": "motor-step",
                "id": "step",
                "voltages_V": [float(v) for v in np.linspace(vr / 8, vr, 8)],
                "trials": 2,
                "duration_s": float(max(0.4, 8 * tau)),
                "rate_hz": 1000,
                "step_at_s": 0.05,
            },
        ],
    }
    return model, plan
