"""steerid fit-load on the command line: the keys scripts read (docs/cli.md), figures, exit statuses and messages."""

import pytest
import yaml

from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.writeset import write_set
from support import CONFIGS, EMPS, EXAMPLE
from support.commands import run

STEPS = [
    {"kind": "open-loop-step", "id": "ol-a", "sequence": [[0, 0.2], [8, 1.0], [0, 0.5], [-8, 1.0], [0, 0.5]]},
    {"kind": "open-loop-step", "id": "ol-b", "sequence": [[0, 0.2], [14, 0.6], [0, 0.5], [-6, 1.0], [0, 0.5]]},
]


def loaded_set(tmp_path, experiments, name="set"):
    model = read_model(CONFIGS / "example-model.yaml")
    plan = {"seed": 5, "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24}, "experiments": experiments}
    return write_set(simulate_plan(model, plan), tmp_path / name)


@pytest.mark.slow
def test_fit_load_writes_contract_keys_and_figures(tmp_path, motor_yaml):
    out = tmp_path / "model.yaml"
    p = run("fit-load", EXAMPLE, "--motor", motor_yaml, "-o", out, "--report", tmp_path / "fig")
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    for k in ("K", "kg", "kt", "b", "Tcf", "tau", "Jm", "R"):
        assert isinstance(doc["motor"][k]["value"], float)
    assert doc["gear_ratio"] == 5.0
    for k, u in {"J": "kg_m2", "b": "N_m_s_per_rad", "Tc": "N_m"}.items():
        assert doc["load"][k]["unit"] == u and doc["load"][k]["std"] > 0
    assert isinstance(doc["extensions"], list)
    # the drive's limit found by fit-motor is part of the model the load was fitted with
    assert [e["name"] for e in doc["extensions"]] == ["current-limit"]
    exps = {e["id"]: e for e in doc["fit"]["experiments"]}
    assert exps["ol-20V"]["role"] == "fit" and exps["ol-20V"]["heldout_fit_pct"] > 99
    assert exps["closed-loop"]["role"] == "validation"
    figs = sorted(f.name for f in (tmp_path / "fig").glob("*.png"))
    assert "load-summary.png" in figs and "load-ol-mixed.png" in figs and "load-closed-loop.png" in figs
    # model.yaml is a model: steerid simulate runs it
    plan = tmp_path / "plan.yaml"
    plan.write_text(yaml.safe_dump({"experiments": [STEPS[0]]}))
    s = run("simulate", "--model", out, "--plan", plan, "--out", tmp_path / "sim", "-q")
    assert s.returncode == 0, s.stderr


def test_effort_log_needs_no_motor_file(tmp_path):
    """EMPS's effort logs need no motor file. Its base model (viscous friction the same both ways, where the rig's
    differs) runs free below 0 % on both logs: fit-load writes the model and exits 1, no answer, naming them."""
    out = tmp_path / "model.yaml"
    p = run("fit-load", EMPS, "-o", out, "--holdout", "validation-pulses", "-q")
    assert p.returncode == 1, p.stderr
    assert "no answer" in p.stderr and "estimation" in p.stderr and "validation-pulses" in p.stderr
    doc = yaml.safe_load(out.read_text())
    assert doc["fit"]["adequacy"]["adequate"] is False and doc["fit"]["no_answer"]
    assert "motor" not in doc and doc["axis"] == "linear"
    assert (
        doc["load"]["J"]["unit"] == "kg"
        and doc["load"]["b"]["unit"] == "N_s_per_m"
        and doc["load"]["Tc"]["unit"] == "N"
    )
    assert doc["fit"]["window_s"] > 0


def test_voltage_driven_set_without_motor_exits_2(tmp_path):
    out = tmp_path / "model.yaml"
    p = run("fit-load", EXAMPLE, "-o", out)
    assert p.returncode == 2 and "--motor" in p.stderr and "ol-04V" in p.stderr
    assert not out.exists()


WEAK = {"kind": "open-loop-step", "id": "ol-weak", "sequence": [[0, 0.2], [1.0, 1.0], [0, 0.5]]}


@pytest.mark.parametrize(
    "exps,fragments",
    [
        ([WEAK], ["no motion in any loaded experiment", "ol-weak", "never broke away"]),
        (
            STEPS + [{"kind": "open-loop-step", "id": "ol-sat", "sequence": [[24, 0.8]]}],
            ["experiment 'ol-sat'", "saturated", "column 'voltage'"],
        ),
    ],
)
def test_unfittable_experiment_exits_1(tmp_path, motor_yaml, exps, fragments):
    s = loaded_set(tmp_path, exps)
    out = tmp_path / "model.yaml"
    p = run("fit-load", s, "--motor", motor_yaml, "-o", out)
    assert p.returncode == 1, p.stdout + p.stderr
    for f in fragments:
        assert f in p.stderr, p.stderr
    assert "Traceback" not in p.stderr and not out.exists()


def test_a_log_the_steering_never_moved_in_is_fitted_as_evidence(tmp_path, motor_yaml):
    """A voltage below break-away holds the steering: that is evidence of the friction, not an error."""
    s = loaded_set(tmp_path, STEPS + [WEAK])
    out = tmp_path / "model.yaml"
    p = run("fit-load", s, "--motor", motor_yaml, "-o", out)
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    assert any("ol-weak" in n and "never broke away" in n for n in doc["notes"]), doc["notes"]


def test_nan_in_a_loaded_log_exits_2_naming_file_column_row(tmp_path, motor_yaml):
    s = loaded_set(tmp_path, STEPS)
    f = s / "loaded" / "ol-a.csv"
    lines = f.read_text().splitlines()
    cells = lines[10].split(",")
    cells[1] = "nan"
    lines[10] = ",".join(cells)
    f.write_text("\n".join(lines) + "\n")
    p = run("fit-load", s, "--motor", motor_yaml, "-o", tmp_path / "m.yaml")
    assert p.returncode == 2
    assert "ol-a" in p.stderr and "voltage_V" in p.stderr and "row" in p.stderr


def test_missing_gear_ratio_and_bad_holdout_exit_2(tmp_path, motor_yaml):
    s = loaded_set(tmp_path, STEPS)
    p = run("fit-load", s, "--motor", motor_yaml, "--holdout", "nope", "-o", tmp_path / "m.yaml")
    assert p.returncode == 2 and "--holdout 'nope'" in p.stderr and "ol-a" in p.stderr
    man = s / "manifest.yaml"
    doc = yaml.safe_load(man.read_text())
    del doc["rig"]["gear_ratio"]
    man.write_text(yaml.safe_dump(doc))
    p = run("fit-load", s, "--motor", motor_yaml, "-o", tmp_path / "m.yaml")
    assert p.returncode == 2 and "rig.gear_ratio" in p.stderr


def test_set_without_loaded_experiments_exits_1(tmp_path, motor_yaml):
    model = read_model(CONFIGS / "example-model.yaml").without_load()
    s = write_set(simulate_plan(model, {"experiments": [{"kind": "breakaway", "id": "brk"}]}), tmp_path / "s")
    p = run("fit-load", s, "--motor", motor_yaml, "-o", tmp_path / "m.yaml")
    assert p.returncode == 1 and "no loaded experiments" in p.stderr
