"""The command line: help texts, exit statuses, messages, outputs (docs/cli.md)."""

import pytest
import yaml

from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.writeset import write_set
from support.tolerance import set_differences
from support import CONFIGS, EXAMPLE
from support.commands import run, run_process

COMMANDS = ["fit-motor", "fit-load", "diagnose", "tune-pid", "calibrate-bench", "simulate", "batch"]


def small_set(tmp_path, experiments, name="set"):
    model = read_model(CONFIGS / "example-model.yaml").without_load()
    plan = {"seed": 3, "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24}, "experiments": experiments}
    return write_set(simulate_plan(model, plan), tmp_path / name)


GOOD = [
    {"kind": "speed-vs-voltage", "id": "sv", "voltages_V": [2, 4, 6, 8, 10]},
    {"kind": "generator", "id": "gen", "duration_s": 4},
    {"kind": "torque-arm", "id": "arm", "masses_kg": [0.1, 0.2, 0.3, 0.4]},
    {"kind": "breakaway", "id": "brk"},
    {"kind": "motor-step", "id": "step", "voltages_V": [4, 8], "duration_s": 0.3},
]


def test_help_explains_with_an_example():
    top = run("--help")
    assert top.returncode == 0 and "Example" in top.stdout
    for cmd in COMMANDS:
        assert cmd in top.stdout
        h = run(cmd, "--help")
        assert h.returncode == 0, h.stderr
        assert "Example:" in h.stdout and f"steerid {cmd}" in h.stdout


@pytest.mark.slow
def test_fit_motor_writes_contract_keys_and_figures(tmp_path):
    out = tmp_path / "motor.yaml"
    p = run("fit-motor", EXAMPLE, "-o", out, "--report", tmp_path / "fig")
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    units = {
        "K": "rad_per_s_per_V",
        "kg": "V_s_per_rad",
        "kt": "N_m_per_A",
        "b": "N_m_s_per_rad",
        "Tcf": "N_m",
        "tau": "s",
        "Jm": "kg_m2",
        "R": "ohm",
    }
    for k, u in units.items():
        assert isinstance(doc["motor"][k]["value"], float) and doc["motor"][k]["unit"] == u
        if k != "R":
            assert doc["motor"][k]["std"] > 0
    assert doc["motor"]["tau"]["trials"] == 20 and doc["motor"]["tau"]["spread"] > 0
    figs = sorted(f.name for f in (tmp_path / "fig").glob("*.png"))
    assert figs == ["breakaway.png", "generator.png", "motor-step.png", "speed-vs-voltage.png", "torque-arm.png"]
    for f in (tmp_path / "fig").glob("*.png"):
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_no_figures_without_report(tmp_path, monkeypatch):
    s = small_set(tmp_path / "in", GOOD)
    monkeypatch.chdir(tmp_path)
    p = run("fit-motor", s, "-o", "m.yaml")
    assert p.returncode == 0, p.stderr
    assert sorted(f.name for f in tmp_path.iterdir()) == ["in", "m.yaml"]


@pytest.mark.parametrize(
    "change,fragments",
    [
        ({"kind": "speed-vs-voltage", "id": "sv", "voltages_V": [3, 6]}, ["experiment 'sv'", "at least 3"]),
        (
            {"kind": "breakaway", "id": "brk", "ramp_A_per_s": 0.01, "duration_s": 1.0},
            ["experiment 'brk'", "no motion"],
        ),
        (
            {"kind": "motor-step", "id": "step", "voltages_V": [4, 8], "duration_s": 0.058, "step_at_s": 0.05},
            ["experiment 'step-", "(motor-step): no step determines tau", "relative standard error"],
        ),
    ],
)
def test_data_without_an_answer_exits_1(tmp_path, change, fragments):
    exps = [change if e["kind"] == change["kind"] else e for e in GOOD]
    s = small_set(tmp_path, exps)
    out = tmp_path / "motor.yaml"
    p = run("fit-motor", s, "-o", out)
    assert p.returncode == 1, p.stdout + p.stderr
    for f in fragments:
        assert f in p.stderr
    assert "Traceback" not in p.stderr
    assert not out.exists()  # nothing half-written


def test_good_small_set_fits(tmp_path):
    s = small_set(tmp_path, GOOD)
    p = run("fit-motor", s, "-o", tmp_path / "m.yaml")
    assert p.returncode == 0, p.stderr


def test_bad_input_exits_2_with_names(tmp_path):
    p = run("fit-motor", tmp_path / "nowhere")
    assert p.returncode == 2 and "no recording set here" in p.stderr
    s = small_set(tmp_path, GOOD)
    (s / "motor" / "sv.csv").write_text("voltage_V,speed_furlongs\n1,2\n")
    p = run("fit-motor", s, "-o", tmp_path / "m.yaml")
    assert p.returncode == 2
    assert "experiment 'sv'" in p.stderr and "column 'speed_furlongs'" in p.stderr
    assert "Traceback" not in p.stderr


def test_bad_usage_exits_2():
    """Through the real entry point (python -m steerid), as a script calls it."""
    assert run_process("fit-motor").returncode == 2
    assert run_process("no-such-command").returncode == 2


def test_simulate_is_deterministic_and_reads_back(tmp_path):
    args = ["--model", CONFIGS / "example-model.yaml", "--plan", CONFIGS / "example-plan.yaml"]
    a = run("simulate", *args, "--out", tmp_path / "a")
    b = run("simulate", *args, "--out", tmp_path / "b")
    assert a.returncode == 0 and b.returncode == 0, a.stderr
    for f in (tmp_path / "a").rglob("*.csv"):
        assert f.read_bytes() == (tmp_path / "b" / f.relative_to(tmp_path / "a")).read_bytes()
    # and the shipped example is this output, to within another CPU's rounding (tests/support/tolerance.py)
    assert set_differences(EXAMPLE, tmp_path / "a") == []


def test_simulate_bad_plan_names_the_key(tmp_path):
    plan = tmp_path / "plan.yaml"
    plan.write_text("experiments:\n  - kind: motor-step\n    voltages_V: [40]\n")
    p = run("simulate", "--model", CONFIGS / "example-model.yaml", "--plan", plan, "--out", tmp_path / "o")
    assert p.returncode == 2 and "experiment #1 (motor-step)" in p.stderr and "exceeds" in p.stderr
    plan.write_text("experiments:\n  - kind: motor-step\n")
    p = run("simulate", "--model", CONFIGS / "example-model.yaml", "--plan", plan, "--out", tmp_path / "o")
    assert p.returncode == 2 and "key 'voltages_V'" in p.stderr
    assert not (tmp_path / "o").exists()


def test_a_null_rig_fact_in_a_plan_reads_as_absent(tmp_path):
    """Found by the property tests in CI: `encoder_counts_per_rev: null` was a TypeError (exit 3)."""
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "rig: {encoder_counts_per_rev: null, voltage_limit_V: null}\n"
        "experiments:\n  - kind: motor-step\n    voltages_V: [6]\n    duration_s: 1\n"
    )
    p = run("simulate", "--model", CONFIGS / "example-model.yaml", "--plan", plan, "--out", tmp_path / "o")
    assert p.returncode == 0, p.stderr
    man = yaml.safe_load((tmp_path / "o" / "manifest.yaml").read_text())
    assert man["rig"]["encoder_counts_per_rev"] == 4096


def test_a_defect_is_exit_3_one_line_and_the_traceback_only_with_debug(monkeypatch, capsys, tmp_path):
    """docs/cli.md: exit 3 names command and input in one line; --debug (anywhere) adds the traceback."""
    import dataclasses
    import sys
    from steerid import cli
    from steerid import steps

    def broken(*a, **k):
        raise ZeroDivisionError("a defect")

    monkeypatch.setitem(steps.STEPS, "fit-motor", dataclasses.replace(steps.STEPS["fit-motor"], runner=broken))
    for extra, traceback in (([], False), (["--debug"], True)):
        monkeypatch.setattr(sys, "argv", ["steerid", "fit-motor", str(EXAMPLE), "-o", str(tmp_path / "m.yaml")] + extra)
        with pytest.raises(SystemExit) as exc:
            cli.main()
        assert exc.value.code == 3
        err = capsys.readouterr().err
        assert f"internal error in 'steerid fit-motor {EXAMPLE}" in err and "ZeroDivisionError: a defect" in err
        assert ("Traceback" in err) == traceback
        assert not (tmp_path / "m.yaml").exists()
