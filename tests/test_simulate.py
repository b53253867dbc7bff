"""simulate: sensors, the closed loop as docs/recordings.md defines it, and the report."""

import math

import numpy as np
import pytest

from steerid.core.plant import ext_params
from steerid.core.pid import simulate_closed_loop, trapezoid
from steerid.core.recording import Controller, Profile
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from support import CONFIGS, EXAMPLE


def test_speed_line_points_follow_the_closed_form():
    m = read_model(CONFIGS / "example-model.yaml").motor
    r = read_set(EXAMPLE).by_id("speed-sweep")
    V, w = r["voltage"], r["speed"]
    V0 = m.Tcf * m.R / m.kt
    moving = np.abs(V) > V0 * 1.05
    pred = m.K * (V - np.sign(V) * V0)
    assert np.all(w[~moving] == 0.0)  # below break-away: at rest
    assert np.allclose(w[moving], pred[moving], rtol=0.02, atol=0.5)


def test_encoder_is_quantised_to_counts():
    r = read_set(EXAMPLE).by_id("ol-06V")
    counts = r["position"] / (2 * math.pi / 4096)
    assert np.allclose(counts, np.round(counts), atol=1e-6)


def test_trapezoid_profile():
    prof = Profile(max_speed=60.0, max_accel=400.0)
    t = np.linspace(0, 2, 20001)
    s = np.array([trapezoid(30.0, prof, x) for x in t])
    v = np.gradient(s, t)
    assert s[-1] == pytest.approx(30.0)
    assert v.max() == pytest.approx(60.0, rel=1e-3)
    assert np.max(np.abs(np.gradient(v, t))) < 400.0 * 1.05
    assert trapezoid(-1.0, prof, 10.0) == pytest.approx(-1.0)  # short move, triangular, negative


def test_closed_loop_pid_clamp_and_friction_deadband():
    model = read_model(CONFIGS / "example-model.yaml")
    p, _ = ext_params(model, False)
    t = np.arange(0, 6, 0.005)
    ctrl = Controller(kp=2.0, ki=0.0, kd=0.0, rate_hz=20)
    res = simulate_closed_loop(p, ctrl, t, np.array([0.0, 0.5]), np.array([0.0, 30.0]), 24.0)
    assert np.max(np.abs(res.voltage)) == pytest.approx(24.0)  # clamped at the rig's limit
    # a P controller stops where kp e no longer beats friction: |e| <= Tc R / (kt kp)
    m = model.motor
    _, _, Tc = model.shaft()
    e_final = 30.0 - res.position[-1]
    assert abs(e_final) <= Tc * m.R / (m.kt * ctrl.kp) + 1e-9
    # the voltage is held between controller updates (20 Hz = every 10 log samples)
    changes = np.flatnonzero(np.diff(res.voltage) != 0) + 1
    assert np.all(np.isclose((t[changes] * 20) % 1, 0, atol=1e-6) | np.isclose((t[changes] * 20) % 1, 1, atol=1e-6))


def test_integral_removes_the_friction_offset_and_anti_windup_limits_overshoot():
    model = read_model(CONFIGS / "example-model.yaml")
    p, _ = ext_params(model, False)
    t = np.arange(0, 12, 0.005)
    kw = dict(kp=1.5, ki=1.0, kd=0.1, rate_hz=20)
    aw = simulate_closed_loop(p, Controller(**kw), t, np.array([0.0, 0.5]), np.array([0.0, 30.0]), 24.0)
    wind = simulate_closed_loop(
        p, Controller(**kw, anti_windup="none"), t, np.array([0.0, 0.5]), np.array([0.0, 30.0]), 24.0
    )
    assert abs(30.0 - aw.position[-1]) < 0.5
    assert wind.position.max() > aw.position.max()


@pytest.mark.slow
def test_simulate_report(tmp_path):
    import subprocess
    import sys

    p = subprocess.run(
        [
            sys.executable,
            "-m",
            "steerid",
            "simulate",
            "--model",
            str(CONFIGS / "example-model.yaml"),
            "--plan",
            str(CONFIGS / "example-plan.yaml"),
            "--out",
            str(tmp_path / "s"),
            "--report",
            str(tmp_path / "fig"),
            "-q",
        ],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    assert {f.name for f in (tmp_path / "fig").iterdir()} >= {"motor-step.png", "closed-loop.png", "generator.png"}


def test_a_loaded_breakaway_ramp_runs_either_way_and_a_zero_rate_is_an_input_error():
    # (next-experiment proposes ramps both ways from places in the travel; a rate of 0 never breaks away)
    from steerid.errors import InputError
    from steerid.simulation.plan import simulate_plan

    model = read_model(CONFIGS / "example-model.yaml")
    m = model.motor
    v_slide = model.shaft()[2] * m.R / m.kt
    plan = {
        "name": "ramps",
        "seed": 1,
        "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24.0, "gear_ratio": 5.0},
        "experiments": [
            {"kind": "loaded-breakaway", "id": "up", "ramp_V_per_s": 2.0, "start_rad": 3.0},
            {"kind": "loaded-breakaway", "id": "down", "ramp_V_per_s": -2.0, "start_rad": 3.0},
        ],
    }
    up, down = simulate_plan(model, plan).experiments
    for e, sign in ((up, 1.0), (down, -1.0)):
        v, th = e.columns["voltage_V"], e.columns["position_counts"] * 2 * math.pi / 4096
        assert sign * v[-1] > v_slide  # past the model's sliding friction
        moved = np.abs(th - th[0]) > 2 * 2 * math.pi / 4096
        assert moved.any() and sign * (th[-1] - th[0]) > 0  # broke away, in the ramp's direction
        k = int(np.argmax(moved))
        assert sign * v[k] >= 0.95 * v_slide  # ... not before the friction gave way
    plan["experiments"] = [{"kind": "loaded-breakaway", "ramp_V_per_s": 0}]
    with pytest.raises(InputError, match="ramp_V_per_s"):
        simulate_plan(model, plan)
