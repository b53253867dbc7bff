"""The no-load-current kind: b measured directly, i = (b w + Tcf sgn(w)) / kt, where the speed line gives it only
as the small difference kt (1/K - kg) / R."""

import copy

import numpy as np
import pandas as pd
import pytest
import yaml

import steerid
from steerid.errors import NoAnswerError
from steerid.motor.fit import fit_motor, fit_no_load_current
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from steerid.simulation.plan import simulate_plan
from support import CONFIGS

KT, B, TCF = 0.06, 2.0e-4, 0.02


def test_the_line_gives_b_and_tcf_within_their_std():
    """Readings drawn here from the torque balance alone (no simulator, no fit code): the fitted b/kt and Tcf/kt
    lie within 3 std of the truth, and the std is that of a straight line through points of this scatter."""
    rng = np.random.default_rng(7)
    w = np.array([-300.0, -200, -100, -50, 0.0, 50, 100, 200, 300])
    i = np.where(w != 0, (B * w + TCF * np.sign(w)) / KT, 0.0) + rng.normal(0, 0.004, w.size)
    rset = steerid.recording_set(
        {"nl": pd.DataFrame({"speed_rad_per_s": w, "current_A": i})},
        experiments=[{"id": "nl", "kind": "no-load-current"}],
    )
    line = fit_no_load_current(rset.of_kind("no-load-current"))
    (slope, icpt), (s_slope, s_icpt) = line.result.x, line.result.std
    assert abs(slope - B / KT) < 3 * s_slope and abs(icpt - TCF / KT) < 3 * s_icpt
    # the point at rest is left out; 8 points of 0.004 A scatter over +-300 rad/s: std of the slope about
    # 0.004 / sqrt(sum w^2)
    assert int(line.used.sum()) == 8
    assert s_slope == pytest.approx(0.004 / np.sqrt(np.sum(w**2)), rel=0.6)


def test_one_speed_is_no_slope():
    rset = steerid.recording_set(
        {"nl": pd.DataFrame({"speed_rad_per_s": [100.0, 100.0, -100.0], "current_A": [0.6, 0.61, -0.6]})},
        experiments=[{"id": "nl", "kind": "no-load-current"}],
    )
    with pytest.raises(NoAnswerError, match="one speed"):
        fit_no_load_current(rset.of_kind("no-load-current"))


def _weak_b_plan() -> dict:
    """The example's bare-motor plan with a short speed sweep (five points): b = kt (1/K - kg)/R of a motor whose
    b is a hundredth of the example's is then not positive beyond its std."""
    plan = yaml.safe_load((CONFIGS / "example-plan.yaml").read_text())
    motor = [e for e in plan["experiments"] if e["kind"] in ("generator", "torque-arm", "breakaway", "motor-step")]
    sweep = {"kind": "speed-vs-voltage", "id": "speed-sweep", "voltages_V": [4, 8, 12, -8, 16]}
    return {**plan, "experiments": [sweep] + motor}


@pytest.mark.slow
def test_no_load_currents_measure_a_b_the_speed_line_cannot(tmp_path):
    """End to end from the files: the weak-b motor's speed line leaves b at its bound (0, an upper bound); with
    eight no-load currents b is found within 3 std of the truth, its std several times smaller, the two ways to
    b agree, and motor.yaml shows the direct line's b and Tcf."""
    model = read_model(CONFIGS / "example-model.yaml")
    weak = copy.deepcopy(model)
    weak = type(weak)(**{**vars(weak), "motor": type(weak.motor)(**{**vars(weak.motor), "b": 2.0e-6})})
    plan = _weak_b_plan()
    write_set(simulate_plan(weak, plan), tmp_path / "without")
    before = fit_motor(read_set(tmp_path / "without"))
    nl = {"kind": "no-load-current", "id": "no-load", "voltages_V": [-20, -14, -8, -4, 4, 8, 14, 20]}
    write_set(simulate_plan(weak, {**plan, "experiments": plan["experiments"] + [nl]}), tmp_path / "with")
    after = fit_motor(read_set(tmp_path / "with"))
    assert before.b_upper is not None and before.motor.b == 0.0, (before.motor.b, before.std["b"])
    assert after.b_upper is None
    assert abs(after.motor.b - 2.0e-6) < 3 * after.std["b"], (after.motor.b, after.std["b"])
    assert after.std["b"] < before.std["b"] / 3, (before.std["b"], after.std["b"], after.motor.b)
    check = next(c for c in after.checks if c.name == "no_load_current_b_agrees")
    assert check.passed, check.message
    out = tmp_path / "motor.yaml"
    p = steerid.fit_motor(tmp_path / "with")
    p.to_yaml(out)
    ev = yaml.safe_load(out.read_text())["evidence"]["no_load_current"]
    assert ev["points"] == 8 and ev["b"]["unit"] == "N_m_s_per_rad"
    assert abs(ev["Tcf"]["value"] - weak.motor.Tcf) < 3 * ev["Tcf"]["std"]
