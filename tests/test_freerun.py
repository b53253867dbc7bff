"""The free-run figure (MATLAB compare): a model simulated from each experiment's start, never
restarted, against closed-form solutions; the fit figure that a wrong inertia or friction cannot hide;
`steerid compare` and fit-load's free_run keys (docs/cli.md)."""

import math

import numpy as np
import pandas as pd
import pytest
import yaml

from steerid.core.freerun import free_run
from steerid.core.load_data import select
from steerid.io.recordings import recording_set
from steerid.models.params import LoadParams, Model
from support import CONFIGS, EXAMPLE
from support.commands import cli as run

J, B = 1.2e-4, 1.35e-4  # a torque-driven motor: tau = J/b = 0.89 s
RATE = 1000.0


def _torque_steps(levels, hold=8.0):
    """Closed form of J w' = T - b w (no Coulomb friction) under held torques, from rest: (t, theta, T)."""
    t = np.arange(int(len(levels) * hold * RATE)) / RATE
    T = np.repeat(levels, int(hold * RATE))[: len(t)]
    theta, w = np.zeros_like(t), np.zeros_like(t)
    a = math.exp(-B / (J * RATE))
    for k in range(1, len(t)):  # exact discretisation of the first-order speed, torque held per sample
        ws = T[k - 1] / B
        w[k] = ws + (w[k - 1] - ws) * a
        theta[k] = theta[k - 1] + ws / RATE + (w[k - 1] - ws) * (1 - a) * J / B
    return t, theta, T


def _set(levels):
    t, theta, T = _torque_steps(levels)
    frame = pd.DataFrame({"time_s": t, "position_rad": theta, "torque_N_m": T})
    return recording_set({"log": frame}, rig={}, experiments=[{"id": "log", "kind": "effort-log"}])


def _run(model, rs):
    data = select(rs, None)
    return free_run(model, data.fitted[0], data.effort, None)


def test_the_true_model_runs_free_to_the_closed_form():
    rs = _set([0.01, 0.02, -0.015])
    r = _run(Model(motor=None, load=LoadParams(J, B, 0.0)), rs)
    assert r.position_fit_pct > 99.9 and r.speed_fit_pct > 99.0
    assert r.w0 == 0.0 and len(r.steady_speeds) == 3
    for s, T in zip(r.steady_speeds, (0.01, 0.02, -0.015)):
        assert s.measured == pytest.approx(T / B, rel=2e-3) and s.predicted == pytest.approx(T / B, rel=2e-3)


def test_a_wrong_inertia_or_friction_shows_in_the_free_run():
    """The 8x inertia the windowed fit hid: its time constant is 8x the rig's, its steady speeds right; a
    friction half the rig's doubles them. Both show in the free run, not only in a hidden speed figure."""
    rs = _set([0.01, 0.02, -0.015])
    right = _run(Model(motor=None, load=LoadParams(J, B, 0.0)), rs)
    heavy = _run(Model(motor=None, load=LoadParams(8 * J, B, 0.0)), rs)
    slippery = _run(Model(motor=None, load=LoadParams(J, B / 2, 0.0)), rs)
    assert heavy.speed_fit_pct < right.speed_fit_pct - 20, (heavy.speed_fit_pct, right.speed_fit_pct)
    assert slippery.speed_fit_pct < right.speed_fit_pct - 50 and slippery.position_fit_pct < 50
    for s in slippery.steady_speeds:
        assert s.predicted == pytest.approx(2 * s.measured, rel=0.1)  # 4.5 of its own time constants


def test_a_position_that_ramps_over_many_revolutions_is_judged_on_speed():
    rs = _set([0.02, 0.03])  # 150-220 rad/s for 16 s: hundreds of revolutions
    r = _run(Model(motor=None, load=LoadParams(2 * J, B, 0.0)), rs)
    assert r.judged_on == "speed" and r.figure == r.speed_fit_pct
    assert r.speed_fit_pct < r.position_fit_pct - 10  # the position figure flatters the wrong inertia


def test_a_moving_start_has_its_speed_estimated():
    t, theta, T = _torque_steps([0.02, 0.01])
    k = int(2.5 * RATE)  # start the log in the middle of the first acceleration
    frame = pd.DataFrame({"time_s": t[k:] - t[k], "position_rad": theta[k:], "torque_N_m": T[k:]})
    rs = recording_set({"log": frame}, rig={}, experiments=[{"id": "log", "kind": "effort-log"}])
    r = _run(Model(motor=None, load=LoadParams(J, B, 0.0)), rs)
    w_true = (theta[k + 1] - theta[k - 1]) * RATE / 2
    assert r.w0 == pytest.approx(w_true, rel=0.01) and r.position_fit_pct > 99.5


@pytest.mark.slow
def test_compare_writes_the_free_run_keys(tmp_path):
    p = run(
        "compare",
        EXAMPLE,
        "--model",
        CONFIGS / "example-model.yaml",
        "-o",
        tmp_path / "compare.yaml",
        "--report",
        tmp_path / "fig",
    )
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load((tmp_path / "compare.yaml").read_text())
    exps = {e["id"]: e for e in doc["experiments"]}
    assert "ol-06V" in exps and "closed-loop" in exps
    fr = exps["ol-06V"]["free_run"]
    assert fr["position_fit_pct"] > 99 and fr["speed_fit_pct"] > 99
    moving = [s for s in fr["steady_speeds"] if abs(s["measured"]) > 1]
    assert moving and all(set(s) == {"t_from", "t_to", "measured", "predicted"} for s in fr["steady_speeds"])
    assert all(abs(s["predicted"] - s["measured"]) < 0.01 * abs(s["measured"]) for s in moving)
    assert (tmp_path / "fig" / "compare-ol-06V.png").is_file()
    assert "free run" in p.stdout and "median fit" in p.stdout


def test_fit_load_reports_the_free_run_beside_the_windowed_figure(tmp_path):
    from steerid.load.fit import fit_load
    from steerid.load.document import load_yaml_doc
    from steerid.io.models import read_model
    from steerid.io.recordings import read_set

    rs = read_set(EXAMPLE)
    res = fit_load(rs, read_model(CONFIGS / "example-model.yaml"))
    doc = load_yaml_doc(res, rs)
    for e in doc["fit"]["experiments"]:
        assert {"position_fit_pct", "speed_fit_pct", "steady_speeds", "judged_on"} <= set(e["free_run"])
    assert doc["fit"]["free_run"]["median_fit_pct"] > 99
    assert "free run" in res.summary() and "windowed fit" in res.summary()


@pytest.mark.scorecard
def test_diagnose_reports_the_free_run_before_and_after_and_every_effect_named():
    from steerid.diagnosis.document import diagnosis_doc
    from steerid.diagnosis.run import diagnose
    from steerid.io.models import read_model
    from steerid.io.recordings import read_set

    rs = read_set(EXAMPLE)
    d = diagnose(rs, read_model(CONFIGS / "example-model.yaml"), max_effects=1)
    doc = diagnosis_doc(d, rs)["diagnosis"]
    assert doc["cause"] == "none" and doc["effects"] == []
    fr = doc["free_run"]
    # (after: the base refitted on the set, which is the final model when nothing is found)
    assert (
        fr["before"]["median_fit_pct"] > 99
        and abs(fr["after"]["median_fit_pct"] - fr["before"]["median_fit_pct"]) < 0.1
    )
    assert {e["id"] for e in fr["experiments"]} >= {"ol-06V", "closed-loop"}
    assert "free run from each start (MATLAB compare)" in doc["verdict"]
