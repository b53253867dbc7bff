"""The one adequacy rule, end to end from the files on sets of the independent reference plant: a verdict its
own figures cannot contradict.

- replicate torque-step runs whose base model lacks friction per direction are judged not adequate (the floor on
  speed, where a torque step's position ramps), and a base model that is right is adequate;
- a motor file's current limit the rig does not have is tried away and dropped, and the load comes out right;
- a pendulum swung up to its inverted position, whose free run noise alone decides, is judged on a k-step
  prediction with gravity named, and the drive's torque estimate with spikes to 17 N m on a 12 N m actuator
  gives the spike-free answer within two standard errors;
- degrees in a `position_rad` column, a misspelt rig key, and `compare --horizon-s`.
"""

import math
import shutil

import numpy as np
import pytest
import yaml

from steerid import steps
from steerid.io.writeset import write_set
from support import EXAMPLE
from support.commands import run
from support.real_like import swing_up_set, torque_step_set
from support.reference_sets import whole_set


def _diagnosed(tmp_path, sim, name="d"):
    folder = tmp_path / sim.name
    write_set(sim, folder)
    fit = steps.fit_load_step(folder, None, tmp_path / f"{name}-model.yaml")
    diag = steps.diagnose_step(folder, tmp_path / f"{name}-model.yaml", tmp_path / f"{name}-diagnosis.yaml")
    return (
        fit,
        yaml.safe_load((tmp_path / f"{name}-model.yaml").read_text()),
        diag,
        yaml.safe_load((tmp_path / f"{name}-diagnosis.yaml").read_text()),
    )


@pytest.mark.slow
@pytest.mark.scorecard
def test_replicate_torque_steps_judge_a_wrong_base_not_adequate_and_a_right_one_adequate(tmp_path):
    """Three runs each of two torque-step sequences, the friction 3 % apart run to run: the positions ramp over
    hundreds of radians, so the verdict is on speed, against the replicates' repeatability in speed. Forward
    Coulomb 0.037 and backward 0.003 N m (the measured motor): the base model is not adequate (free runs far
    below what the replicates reach) and diagnose names friction per direction; the same rig with friction the
    same both ways: adequate, nothing named."""
    wrong, _ = torque_step_set(
        3, replicates=3, rate=500.0, duration=12.0, run_to_run=0.03, levels=((0.05, 1.3), (-0.02, 1.4)), name="wrong"
    )
    fit, model, diag, d = _diagnosed(tmp_path, wrong, "wrong")
    ade = model["fit"]["adequacy"]
    assert ade["adequate"] is False and ade["judged_on"]["signal"] == "speed"
    assert ade["judged_on"]["floor"] == "repeatability"
    assert any(not e["ok"] and e["reach_from"] == "replicates" for e in ade["judged_on"]["experiments"])
    assert fit.exit_code == 1 and "bound" in fit.error  # the base's Coulomb friction ends at 0: no answer
    dd = d["diagnosis"]
    assert set(dd["effects"]) in (
        {"asymmetric-friction", "asymmetric-viscous"},
        {"constant-load", "asymmetric-viscous"},
    ), dd["verdict"]
    assert dd["adequate"] is True and dd["explained"] == "fully" and diag.exit_code == 0
    assert dd["judged_on"]["signal"] == "speed" and dd["gain"]["unit"] == "rad/s"

    right, _ = torque_step_set(
        3,
        replicates=3,
        rate=500.0,
        duration=12.0,
        run_to_run=0.03,
        plant=dict(tc_neg=0.012, b_neg=9.5e-5, tc_pos=0.012),
        levels=((0.03, 1.3), (-0.03, 1.4)),
        name="right",
    )
    fit, model, diag, d = _diagnosed(tmp_path, right, "right")
    dd = d["diagnosis"]
    assert dd["cause"] == "none" and dd["adequate"] is True and diag.exit_code == 0, dd["verdict"]
    assert dd["judged_on"]["floor"] == "repeatability" and dd["remaining"]["floors"] <= 3
    assert "repeatability" in dd["verdict"]


@pytest.mark.scorecard
def test_a_motor_files_current_limit_the_rig_lacks_is_dropped_and_the_load_is_right(tmp_path):
    """A clean rig of the reference plant (no current limit), fitted with a motor file that carries one at 5 A:
    fit-load's load is far off and not adequate; diagnose tries the inherited limit away, drops it (listed in
    diagnosis.dropped, with why) and answers with the load within 1 % of the plant's."""
    sim, plant = whole_set(None, 0)
    folder = tmp_path / sim.name
    write_set(sim, folder)
    assert steps.fit_motor_step(folder, tmp_path / "motor.yaml").exit_code == 0
    motor = yaml.safe_load((tmp_path / "motor.yaml").read_text())
    assert not motor.get("extensions")
    motor["extensions"] = [{"name": "current-limit", "parameters": {"current_limit": 5.0}}]
    (tmp_path / "motor-5A.yaml").write_text(yaml.safe_dump(motor))
    assert steps.fit_load_step(folder, tmp_path / "motor-5A.yaml", tmp_path / "model.yaml").exit_code == 0
    model = yaml.safe_load((tmp_path / "model.yaml").read_text())
    assert model["fit"]["adequacy"]["adequate"] is False
    assert abs(model["load"]["J"]["value"] / plant["load"][0] - 1) > 0.1  # (the limit biases it)
    diag = steps.diagnose_step(folder, tmp_path / "model.yaml", tmp_path / "diagnosis.yaml")
    doc = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())
    d = doc["diagnosis"]
    assert [x["name"] for x in d["dropped"]] == ["current-limit"], d["verdict"]
    assert d["dropped"][0]["parameters"]["current_limit"] == 5.0 and d["dropped"][0]["why"]
    assert "dropped the inherited current-limit" in d["verdict"]
    assert doc["model"]["extensions"] == []
    for k, truth in zip(("J", "b", "Tc"), plant["load"]):
        assert doc["model"]["load"][k]["value"] == pytest.approx(truth, rel=0.01), k
    assert d["cause"] == "none" and d["adequate"] is True and diag.exit_code == 0


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_swing_up_is_judged_on_k_step_with_gravity_and_its_spikes_change_nothing(tmp_path):
    """The pendulum swung up to its inverted position by its energy (12 N m actuator, 8 N m of unbalance): near the
    top noise alone decides which way it falls, so no model's free run can judge it. Diagnose judges on a k-step
    prediction and says so, names gravity with its torque within 2 %, and is adequate. The drive's torque estimate
    of the first log carries isolated spikes to 17 N m on 5 % of its samples (the rig states effort_limit 12):
    they are counted per experiment in model.yaml, and the answer is the spike-free one within 2 std."""
    answers = {}
    for share in (0.05, 0.0):
        sim, pl = swing_up_set(0, logs=3, duration=10.0, spike_share=share, name=f"swing-{share:g}")
        fit, model, diag, d = _diagnosed(tmp_path, sim, f"s{share:g}")
        dd = d["diagnosis"]
        assert dd["cause"] == "gravity", dd["verdict"]
        assert dd["adequate"] is True and diag.exit_code == 0, dd["verdict"]
        assert "k-step" in dd["judged_on"]["method"] and "k-step" in dd["verdict"]
        assert any(e["method"] == "k-step" for e in dd["judged_on"]["experiments"])
        p = dd["parameters"]
        assert p["gravity_torque"] == pytest.approx(pl["G"], rel=0.02)
        std = next(c["std"] for c in dd["candidates"] if c["name"] == "gravity")
        answers[share] = (p, std, d["model"]["load"])
        outl = {e["id"]: e["input_outliers"] for e in model["fit"]["experiments"]}
        if share:
            assert outl["swing-1"]["count"] > 0.03 * 5000 and outl["swing-1"]["beyond_limit"] > 0
            assert any("input outlier" in n for n in model["notes"])
        # (the clean logs: at most a sample or two, where the controller's own output flips for one sample)
        assert outl["swing-2"]["count"] <= 3 and outl["swing-3"]["count"] <= 3
    (p1, s1, l1), (p0, s0, l0) = answers[0.05], answers[0.0]
    for k in ("gravity_torque", "zero_angle"):
        assert abs(p1[k] - p0[k]) <= 2 * math.hypot(s1[k], s0[k]), k
    assert l1["J"]["value"] == pytest.approx(l0["J"]["value"], rel=0.01)


def test_degrees_in_a_radian_column_are_an_input_error_naming_the_column_and_the_unit(tmp_path):
    """A set whose position_rad column holds degrees: its steps are whole encoder counts of degrees, not of
    radians: exit 2 naming the column and the likely unit, before any fit."""
    sim, _ = torque_step_set(0, replicates=1, rate=500.0, duration=4.0, levels=((0.05, 1.3),))
    e = sim.experiments[0]
    deg = e.columns["position_counts"] * 360.0 / 4096
    cols = {"time_s": e.columns["time_s"], "position_rad": deg, "torque_N_m": e.columns["torque_N_m"]}
    bad = type(sim)(sim.name, sim.rig, (type(e)(e.id, e.kind, e.file, cols, e.keys),))
    folder = write_set(bad, tmp_path / "deg")
    p = run("fit-load", folder, "-o", tmp_path / "model.yaml")
    assert p.returncode == 2, p.stderr
    assert "position_rad" in p.stderr and "deg" in p.stderr and "step0-run1" in p.stderr
    assert not (tmp_path / "model.yaml").exists()


@pytest.mark.slow
def test_a_misspelt_rig_key_warns_with_the_nearest_known_one(tmp_path):
    """Unknown keys are kept and each warned of with the nearest known key; where the misspelt fact is one a kind
    needs, the error that it is missing names the misspelling."""
    import steerid
    from support import EMPS

    folder = tmp_path / "emps"
    shutil.copytree(EMPS, folder)
    man = yaml.safe_load((folder / "manifest.yaml").read_text())
    man["rig"]["effort_limt"] = 300.0
    man["experiments"][0]["note"] = "a misspelt optional key"
    (folder / "manifest.yaml").write_text(yaml.safe_dump(man, sort_keys=False))
    p = run("fit-load", folder, "-o", tmp_path / "model.yaml")
    assert "effort_limt" in p.stderr and "did you mean 'effort_limit'" in p.stderr
    assert "'note'" in p.stderr and "did you mean 'notes'" in p.stderr
    with pytest.warns(steerid.errors.SteeridWarning, match="effort_limt"):
        steerid.read_set(folder)
    folder = tmp_path / "example"
    shutil.copytree(EXAMPLE, folder)
    man = yaml.safe_load((folder / "manifest.yaml").read_text())
    man["rig"]["voltage_limt_V"] = man["rig"].pop("voltage_limit_V")
    (folder / "manifest.yaml").write_text(yaml.safe_dump(man, sort_keys=False))
    p = run("fit-motor", folder, "-o", tmp_path / "motor.yaml")
    assert p.returncode == 2 and "rig.voltage_limit_V" in p.stderr and "'voltage_limt_V'" in p.stderr


def test_compare_with_a_horizon_gives_the_k_step_prediction_beside_the_free_run(tmp_path):
    from support import CONFIGS

    out = tmp_path / "compare.yaml"
    p = run("compare", EXAMPLE, "--model", CONFIGS / "example-model.yaml", "--horizon-s", "0.5", "-o", out)
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    for e in doc["experiments"]:
        assert e["kstep"]["horizon_s"] == 0.5 and {"position_fit_pct", "speed_fit_pct"} <= set(e["kstep"])
        assert e["kstep"]["position_fit_pct"] > 99
        assert "initial_speed" in e["free_run"]
    assert doc["adequate"] is True and doc["judged_on"]["method"] == "k-step"
    assert "k-step prediction" in p.stdout
    bad = run("compare", EXAMPLE, "--model", CONFIGS / "example-model.yaml", "--horizon-s", "-1", "-o", out)
    assert bad.returncode == 2 and "--horizon-s" in bad.stderr


def test_input_outliers_beyond_the_limit_are_repaired_and_counted():
    from steerid.core.load_data import input_outliers

    rng = np.random.default_rng(0)
    u = np.repeat(rng.uniform(-8, 8, 20), 50) + rng.normal(0, 0.05, 1000)
    spiky = u.copy()
    hit = np.array([k for k in range(7, 1000, 37) if 2 < k % 50 < 48])  # (a spike on a step's edge hides it)
    spiky[hit] = 17.0 * np.sign(rng.normal(size=hit.size))
    spiky[520:522] = 30.0  # two in a row, beyond the limit
    clean, found = input_outliers(spiky, limit=12.0)
    assert found.beyond_limit == hit.size + 2 - np.isin([520, 521], hit).sum()
    assert float(np.max(np.abs(clean - u))) < 1.0  # each replaced by its neighbours
    assert input_outliers(u, limit=12.0)[1] is None  # nothing found on the clean input
