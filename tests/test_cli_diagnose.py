"""steerid diagnose on the command line: the keys scripts read (docs/cli.md), figures, exit statuses; the G-CART
story."""

import pytest
import yaml

from support import EMPS, EXAMPLE
from support.commands import run


@pytest.mark.slow
@pytest.mark.scorecard
def test_diagnose_names_the_current_limit_a_motor_file_did_not_know(tmp_path, motor_yaml):  # noqa: F811
    """The G-CART story: a model without the drive's limit matches at 6 V, not at 20 V; diagnose says why."""
    doc = yaml.safe_load(motor_yaml.read_text())
    doc["extensions"] = []
    plain = tmp_path / "motor-plain.yaml"
    plain.write_text(yaml.safe_dump(doc))
    assert run("fit-load", EXAMPLE, "--motor", plain, "-o", tmp_path / "model.yaml", "-q").returncode == 0
    out = tmp_path / "diagnosis.yaml"
    p = run("diagnose", EXAMPLE, "--model", tmp_path / "model.yaml", "-o", out, "--report", tmp_path / "fig", "-q")
    assert p.returncode == 0, p.stderr
    d = yaml.safe_load(out.read_text())
    diag = d["diagnosis"]
    assert diag["cause"] == "current-limit"
    assert abs(diag["parameters"]["current_limit"] - 5.0) < 0.25
    assert isinstance(diag["parameters"]["current_limit"], float)
    g = diag["gain"]
    assert (
        g["after"] < g["before"] and abs(g["improvement_pct"] - 100 * (g["before"] - g["after"]) / g["before"]) < 1e-3
    )  # figures carry 6 digits
    names = {c["name"] for c in diag["candidates"]}
    assert names == {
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
        "cogging",
    }
    # the extended model is a model: it holds the extension, and simulate and fit-load's readers take it
    assert d["model"]["extensions"][0]["name"] == "current-limit"
    assert {"J", "b", "Tc"} <= set(d["model"]["load"])
    figs = {f.name for f in (tmp_path / "fig").glob("*.png")}
    assert {
        "diagnose-residuals-before.png",
        "diagnose-residuals-after.png",
        "diagnose-candidates.png",
        "diagnose-gain.png",
    } <= figs
    assert any(f.startswith("diagnose-overlay-") for f in figs)
    plan = tmp_path / "plan.yaml"
    plan.write_text(yaml.safe_dump({"experiments": [{"kind": "open-loop-step", "sequence": [[0, 0.1], [20, 0.4]]}]}))
    s = run("simulate", "--model", out, "--plan", plan, "--out", tmp_path / "sim", "-q")
    assert s.returncode == 0, s.stderr


@pytest.mark.slow
def test_diagnose_the_example_model_is_adequate(tmp_path, motor_yaml):  # noqa: F811
    assert run("fit-load", EXAMPLE, "--motor", motor_yaml, "-o", tmp_path / "model.yaml", "-q").returncode == 0
    out = tmp_path / "diagnosis.yaml"
    p = run("diagnose", EXAMPLE, "--model", tmp_path / "model.yaml", "-o", out)
    assert p.returncode == 0, p.stderr
    diag = yaml.safe_load(out.read_text())["diagnosis"]
    assert diag["cause"] == "none" and diag["parameters"] == {}
    assert diag["gain"]["improvement_pct"] == 0.0
    assert "adequate" in p.stdout
    assert "fitting" in p.stderr  # progress goes to stderr


def test_diagnose_bad_input_exits_2(tmp_path, motor_yaml):  # noqa: F811
    p = run("diagnose", EXAMPLE, "--model", tmp_path / "missing.yaml", "-o", tmp_path / "d.yaml")
    assert p.returncode == 2 and "missing.yaml" in p.stderr
    p = run("diagnose", EXAMPLE, "--model", motor_yaml, "-o", tmp_path / "d.yaml")
    assert p.returncode == 2 and "fit-load" in p.stderr  # a motor file has no load block
    p = run("diagnose", EMPS, "--model", motor_yaml, "--holdout", "nope", "-o", tmp_path / "d.yaml")
    assert p.returncode == 2
    assert not (tmp_path / "d.yaml").exists()
