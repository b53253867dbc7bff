"""next-experiment on an effort-driven rig (a current-controlled drive, effort-log experiments): checked, not
promised. A weak set of a reference plant (two short torque pulses logged at 1 kHz, from the independent reference
simulator of tests/support/reference_effects.py, no steerid code), fit-load on it, the effort pulses next-experiment
proposes run on the same plant, the set refitted with them: the measured standard errors against the predicted."""

import math
import warnings

import numpy as np
import pytest
import yaml

import steerid
from steerid.core.simexp import SimExperiment, SimSet
from steerid.io.writeset import write_set
from support.commands import run
from support.reference_effects import ref_params, ref_simulate

CPR = 4096
RATE = 1000.0
NOISE = 5e-4  # N m of logged torque noise (a drive's current estimate)
WEAK = {
    "tq-a": [[0, 0.1], [0.05, 0.4], [0, 0.3], [-0.05, 0.4], [0, 0.3]],
    "tq-b": [[0, 0.1], [0.08, 0.3], [0, 0.3], [-0.08, 0.3], [0, 0.3]],
}


def _plant(seed: int) -> dict:
    rng = np.random.default_rng(900 + seed)
    return {
        "J": float(rng.uniform(1e-3, 4e-3)),
        "b": float(rng.uniform(5e-4, 3e-3)),
        "Tc": float(rng.uniform(0.01, 0.03)),
    }


def _log(plant: dict, eid: str, seq, theta0: float, rng) -> SimExperiment:
    starts = np.concatenate([[0.0], np.cumsum([d for _, d in seq])])
    t = np.arange(int(round(starts[-1] * RATE)) + 1) / RATE
    breaks = t[np.minimum(np.searchsorted(t, starts[:-1] - 1e-12), len(t) - 1)]  # (levels start on a sample)
    vals = np.array([float(v) for v, _ in seq])
    p = ref_params(Jl=plant["J"], bl=plant["b"], Tcl_pos=plant["Tc"], Tcl_neg=plant["Tc"], effort=1.0)
    th = ref_simulate(t, breaks, vals, p, 0.0, 2e-5, theta0)
    tq = vals[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, NOISE, t.shape)
    return SimExperiment(
        eid,
        "effort-log",
        f"logs/{eid}.csv",
        {"time_s": t, "position_counts": np.floor(th * CPR / (2 * math.pi)).astype(np.int64), "torque_N_m": tq},
    )


def _fit(tmp, name, exps):
    folder = write_set(SimSet(name, {"gear_ratio": 1.0, "encoder_counts_per_rev": CPR}, tuple(exps)), tmp / name)
    rs = steerid.read_set(folder)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rs, folder, steerid.fit_load(rs)


def _case(tmp, seed):
    plant = _plant(seed)
    rng = np.random.default_rng(700 + seed)
    exps = [_log(plant, eid, seq, float(rng.uniform(-5, 5)), rng) for eid, seq in WEAK.items()]
    rs, folder, before = _fit(tmp, f"weak-effort-{seed}", exps)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        doc = steerid.next_experiment(rs, before, budget_s=10.0).to_dict()
    new = [_log(plant, e["id"], e["sequence"], e["start_rad"], rng) for e in doc["experiments"]]
    _, _, after = _fit(tmp, f"weak-effort-{seed}-more", exps + new)
    return plant, before.value, doc, after.value, folder


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("next-effort")
    return [_case(tmp, seed) for seed in range(1, 7)]


@pytest.mark.scorecard
def test_an_effort_rigs_std_now_is_fit_loads_own(cases):
    """The same shots (fit-load's shooting windows of the effort logs, its window from the IDIM-LS start) and the
    same simulator: std_now is fit-load's std_data within 2 %."""
    for _, before, doc, _, _ in cases:
        pred = doc["prediction"]["parameters"]
        for k, std in zip(("J", "b", "Tc"), before.data.std):
            assert pred[k]["std_now"] == pytest.approx(std, rel=0.02), k


@pytest.mark.slow
def test_effort_pulses_run_on_the_reference_plant_give_the_predicted_std(cases):
    """Six rigs, eighteen parameters: the refit's std_data against std_after within 30 % on at least 80 % of
    them, every plan an effort-log plan within the budget, the worst relative std lowered, and the parameters'
    errors against the truth smaller after than before in the median."""
    ratios, err_before, err_after = [], [], []
    for plant, before, doc, after, _ in cases:
        assert doc["experiments"] and all(e["kind"] == "effort-log" for e in doc["experiments"])
        assert doc["used_s"] <= doc["budget_s"]
        assert doc["prediction"]["criterion_after"] < doc["prediction"]["criterion_now"]
        pred = doc["prediction"]["parameters"]
        ratios += [std / pred[k]["std_after"] for k, std in zip(("J", "b", "Tc"), after.data.std)]
        truth = np.array([plant["J"], plant["b"], plant["Tc"]])
        err_before.append(np.max(np.abs(before.result.x - truth) / truth))
        err_after.append(np.max(np.abs(after.result.x - truth) / truth))
    ratios = np.array(ratios)
    assert np.mean((ratios >= 0.7) & (ratios <= 1.3)) >= 0.8, ratios
    assert np.all((ratios > 0.5) & (ratios < 2.0)), ratios
    assert float(np.median(err_after)) < float(np.median(err_before)), (err_before, err_after)


@pytest.mark.slow
def test_an_effort_fits_std_is_honest_against_the_truth(cases):
    """fit-load's std_data against the reference plant's truth, before and after the plan: the errors over their std
    have an RMS near one on each parameter (measured 1.24-1.33 before, 0.82-1.48 after). Before the shots' rounded
    starts and the logged effort's noise were counted as errors in variables (steerid/load/levels.py) it was 9-31:
    the white-residual std of a windowed fit 10-30 times too small."""
    for which in (1, 3):
        z = np.array(
            [(c[which].result.x - np.array([c[0]["J"], c[0]["b"], c[0]["Tc"]])) / c[which].data.std for c in cases]
        )
        rms = np.sqrt(np.mean(z**2, axis=0))
        assert np.all((rms > 0.4) & (rms < 2.2)), (which, rms)


@pytest.mark.scorecard
def test_the_command_plans_an_effort_rig_and_simulate_runs_the_plan(cases, tmp_path):
    """From the files: fit-load's model.yaml of an effort set, next-experiment's plan of effort-log pulses,
    simulate running that plan on the fitted model (its effort logs read back as the set's kind); EMPS (real,
    a linear axis driven by force) gets a plan of force pulses whose std_now is its fit's."""
    from support import ROOT

    _, _, _, _, folder = cases[0]
    model = tmp_path / "model.yaml"
    assert run("fit-load", folder, "-o", model, "-q").returncode == 0
    out = tmp_path / "next-plan.yaml"
    p = run("next-experiment", folder, "--model", model, "--budget-s", "10", "-o", out)
    assert p.returncode == 0, p.stderr
    assert "effort pulse(s)" in p.stdout and "N m for" in p.stdout
    doc = yaml.safe_load(out.read_text())
    sim = run("simulate", "--model", model, "--plan", out, "--out", tmp_path / "sim", "-q")
    assert sim.returncode == 0, sim.stderr
    rs = steerid.read_set(tmp_path / "sim")
    assert [e.kind for e in rs.recordings] == ["effort-log"] * len(doc["experiments"])
    emps = tmp_path / "emps.yaml"
    p = run(
        "next-experiment",
        ROOT / "recordings" / "emps",
        "--model",
        ROOT / "tests" / "reference_outputs" / "emps-model.yaml",
        "--budget-s",
        "30",
        "-o",
        emps,
    )
    assert p.returncode == 0, p.stderr
    e = yaml.safe_load(emps.read_text())
    ref = yaml.safe_load((ROOT / "tests" / "reference_outputs" / "emps-model.yaml").read_text())["load"]
    assert e["rig"].get("axis") == "linear" and all(x["kind"] == "effort-log" for x in e["experiments"])
    for k in ("J", "b", "Tc"):
        assert e["prediction"]["parameters"][k]["std_now"] == pytest.approx(ref[k]["std_data"], rel=0.03)
