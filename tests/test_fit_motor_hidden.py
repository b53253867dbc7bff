"""Hide a problem in the data and require fit-motor to see through it or to say so."""

import dataclasses

import pandas as pd
import pytest

from steerid.motor.fit import fit_motor
from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from support import CONFIGS

EXPS = [
    {"kind": "speed-vs-voltage", "id": "sv", "voltages_V": [2, 4, 6, 8, 10, 12, 14, 16, 18, 20]},
    {"kind": "generator", "id": "gen", "duration_s": 6},
    {"kind": "torque-arm", "id": "arm", "masses_kg": [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]},
    {"kind": "breakaway", "id": "brk"},
    {"kind": "motor-step", "id": "step", "voltages_V": [4, 8, 12, 16, 20], "duration_s": 0.3},
]


def make(tmp_path, model=None, noise=None, exps=EXPS):
    model = model or read_model(CONFIGS / "example-model.yaml").without_load()
    plan = {
        "seed": 11,
        "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24},
        "noise": noise or {},
        "experiments": exps,
    }
    return model, write_set(simulate_plan(model, plan), tmp_path / "set")


def test_gross_outliers_do_not_move_the_robust_lines(tmp_path):
    model, s = make(tmp_path)
    clean = fit_motor(read_set(s)).motor
    sv = pd.read_csv(s / "motor" / "sv.csv")
    sv.loc[3, "speed_rpm"] *= 1.5  # a misread tachometer
    sv.to_csv(s / "motor" / "sv.csv", index=False)
    arm = pd.read_csv(s / "motor" / "arm.csv")
    arm.loc[5, "current_A"] += 1.0  # a weight caught on the bench
    arm.to_csv(s / "motor" / "arm.csv", index=False)
    dirty = fit_motor(read_set(s)).motor
    assert dirty.K == pytest.approx(clean.K, rel=0.005)
    assert dirty.kt == pytest.approx(clean.kt, rel=0.005)
    assert dirty.K == pytest.approx(model.motor.K, rel=0.01)


def test_jittered_logger_time_is_resampled_and_still_accurate(tmp_path):
    model, s = make(tmp_path, noise={"time_jitter_s": 2e-4})
    res = fit_motor(read_set(s))
    assert any("resampled" in n for n in res.notes)
    for k in ("K", "kg", "kt", "tau", "Jm"):
        assert getattr(res.motor, k) == pytest.approx(getattr(model.motor, k), rel=0.05), k


def test_kt_kg_disagreement_is_a_warning_with_figures(tmp_path):
    base = read_model(CONFIGS / "example-model.yaml").without_load()
    odd = dataclasses.replace(base, motor=dataclasses.replace(base.motor, kt=0.066))  # 10 % off kg
    _, s = make(tmp_path, model=odd)
    res = fit_motor(read_set(s))
    check = next(c for c in res.checks if c.name == "kt_equals_kg")
    assert not check.passed and "0.066" in check.message and "0.06" in check.message
    assert any("kt_equals_kg" in w for w in res.warnings)


def test_no_current_limit_where_there_is_none(tmp_path):
    base = read_model(CONFIGS / "example-model.yaml").without_load()
    _, s = make(tmp_path, model=dataclasses.replace(base, extensions=()))
    res = fit_motor(read_set(s))
    assert res.current_limit is None
    assert res.motor.tau == pytest.approx(base.motor.tau, rel=0.01)


def test_step_below_breakaway_is_excluded_with_a_warning(tmp_path):
    exps = [e if e["kind"] != "motor-step" else {**e, "voltages_V": [0.5, 4, 8, 12]} for e in EXPS]
    _, s = make(tmp_path, exps=exps)
    res = fit_motor(read_set(s))
    assert res.excluded_steps == ("step-00p5V-1",)
    assert any("did not move" in w and "step-00p5V-1" in w for w in res.warnings)


def test_dead_time_in_the_drive_is_measured(tmp_path):
    base = read_model(CONFIGS / "example-model.yaml").without_load()
    from steerid.models.params import Extension

    model = dataclasses.replace(base, extensions=base.extensions + (Extension("dead-time", {"delay": 0.004}),))
    _, s = make(tmp_path, model=model)
    res = fit_motor(read_set(s))
    assert res.delay == pytest.approx(0.004, abs=0.0006)  # within about half a 1 kHz sample
    assert res.motor.tau == pytest.approx(base.motor.tau, rel=0.02)
