"""next-experiment on a rig whose loaded experiments are closed-loop logs: closed-loop moves with the set's own
controller, predicted as fit-load fits the logs (their logged voltage, in its shooting windows), checked on the
independent reference plant (tests/support/reference_effects.py: its own closed loop, no steerid code): the plan
run there, the set refitted with the new logs, the measured standard errors against the predicted ones."""

import warnings

import numpy as np
import pytest
import yaml

import steerid
from steerid.core.load_data import select
from steerid.models.params import Extension, LoadParams, Model
from steerid.nextexp.search import next_experiment
from support.commands import run
from support.found_effect import found_effect_fit
from support.reference_sets import (
    CONTROLLER as CTRL,
    N,
    closed_loop_move,
    draw_plant,
    fit_written,
    motor_of,
    read_written,
)


def _case(tmp, seed):
    """One closed-loop log of a single +-20 rad move (6 s); the plan of 20 s; the plan's moves run on the plant."""
    plant = draw_plant(None, seed)
    rng = np.random.default_rng(700 + seed)
    th0 = float(rng.uniform(-10, 10))
    exps = [closed_loop_move(plant, "cl-a", [(0.0, th0), (0.3, th0 + 20.0), (2.3, th0 - 20.0), (4.3, th0)], 6.0, th0)]
    rs, folder, before = fit_written(tmp, f"cl-{seed}", plant, exps)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        doc = steerid.next_experiment(rs, before, budget_s=20.0).to_dict()
    new = [
        closed_loop_move(plant, e["id"], [tuple(p) for p in e["targets"]], e["duration_s"], e["start_rad"])
        for e in doc["experiments"]
    ]
    _, _, after = fit_written(tmp, f"cl-{seed}-more", plant, exps + new)
    return plant, before, doc, after, folder


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("closed")
    return [_case(tmp, seed) for seed in range(1, 11)]


@pytest.mark.scorecard
def test_the_candidates_are_closed_loop_moves_with_the_sets_controller(cases):
    """An open-loop step would make fit-load fit it instead of the logs: the plan keeps the loop closed, runs the
    set's controller, stays within the budget and the travel the set covered, and says why."""
    for _, _, doc, _, _ in cases:
        assert doc["experiments"] and doc["used_s"] <= doc["budget_s"]
        lo, hi = doc["prediction"]["travel_rad"]
        for e in doc["experiments"]:
            assert e["kind"] == "closed-loop" and e["controller"] == CTRL
            assert all(lo <= p <= hi for _, p in e["targets"])
        assert any("closed-loop moves" in n for n in doc["notes"])


@pytest.mark.slow
def test_the_prediction_now_is_fit_loads_own_standard_error(cases):
    """The set's closed-loop log in fit-load's shooting windows: std_now is fit-load's std_data (whole-log shots,
    as before 2026-12-22, gave b's std 2.8 times too small and Tc's 4.3 times on the example's log)."""
    for _, before, doc, _, _ in cases:
        pred = doc["prediction"]["parameters"]
        for k, std in zip(("J", "b", "Tc"), before.value.data.std):
            assert pred[k]["std_now"] == pytest.approx(std, rel=0.02), k


@pytest.mark.slow
def test_the_moves_run_on_the_reference_plant_give_the_predicted_standard_errors(cases):
    """The scorecard over ten rigs: the std the refit reports against std_after, within 30 % on at least 80 % of
    the 30 cases (measured: 30 of 30, ratios 0.89-1.18), and every plan lowering the worst relative std."""
    ratios = []
    for _, _, doc, after, _ in cases:
        assert doc["prediction"]["criterion_after"] < doc["prediction"]["criterion_now"]
        pred = doc["prediction"]["parameters"]
        ratios += [std / pred[k]["std_after"] for k, std in zip(("J", "b", "Tc"), after.value.data.std)]
    ratios = np.array(ratios)
    assert np.mean((ratios >= 0.7) & (ratios <= 1.3)) >= 0.8, ratios
    assert np.all((ratios > 0.5) & (ratios < 2.0)), ratios


@pytest.mark.slow
def test_the_standard_errors_are_honest_against_the_truth(cases):
    """fit-load's std against the plant's truth, before and after the plan: the errors over their std stay of
    order one (RMS below 3 on each parameter over the ten rigs; measured 0.90-0.97 before, 1.1-1.7 after)."""
    for which in (1, 3):
        z = np.array([(c[which].value.result.x - np.array(c[0]["load"])) / c[which].value.data.std for c in cases])
        rms = np.sqrt(np.mean(z**2, axis=0))
        assert np.all(rms < 3.0), (which, rms)


@pytest.mark.slow
def test_the_worst_determined_parameter_gets_closer_to_the_truth(cases):
    """The parameter with the largest relative std before (b on every rig here): its error against the truth
    shrinks on at least seven of the ten rigs and in the median (measured: 8 of 10, median 0.022 % -> 0.015 %)."""
    before_err, after_err = [], []
    for plant, before, doc, after, _ in cases:
        pred = doc["prediction"]["parameters"]
        i = ("J", "b", "Tc").index(max(pred, key=lambda n: pred[n]["std_now"] / pred[n]["value"]))
        truth = plant["load"][i]
        before_err.append(abs(before.value.result.x[i] - truth) / truth)
        after_err.append(abs(after.value.result.x[i] - truth) / truth)
    assert sum(a < b for a, b in zip(after_err, before_err)) >= 7
    assert float(np.median(after_err)) < float(np.median(before_err))


@pytest.mark.slow
def test_the_command_writes_a_closed_loop_plan_simulate_runs(cases, tmp_path):
    """On the command line, from the files: the plan's closed-loop entries run in simulate as written."""
    _, before, _, _, folder = cases[0]
    model = tmp_path / "model.yaml"
    before.to_yaml(model)
    out = tmp_path / "next-plan.yaml"
    p = run("next-experiment", folder, "--model", model, "--budget-s", "10", "-o", out, "--report", tmp_path / "fig")
    assert p.returncode == 0, p.stderr
    assert "closed-loop move" in p.stdout and (tmp_path / "fig" / "next-experiment.png").is_file()
    doc = yaml.safe_load(out.read_text())
    assert doc["experiments"] and all(e["kind"] == "closed-loop" for e in doc["experiments"])
    sim = run("simulate", "--model", model, "--plan", out, "--out", tmp_path / "sim", "-q")
    assert sim.returncode == 0, sim.stderr
    assert len(list((tmp_path / "sim" / "loaded").glob("*.csv"))) == len(doc["experiments"])


def _joint_fit(model, cause, rs):
    """The effect with the load terms free, as diagnose's final fit on a closed-loop log: its logged voltage in
    diagnose's windows, the std with the errors in variables: (the model, std by 'effect.parameter')."""
    loaded = select(rs, model)
    found, std, _ = found_effect_fit(
        model, cause, loaded.fitted + loaded.validation, rs.rig.position_quantum, windowed=True
    )
    return found, std


@pytest.mark.parametrize("cause,seeds", [("centering-spring", range(1, 6)), ("gravity", range(1, 5))])
@pytest.mark.scorecard
def test_a_found_effects_std_falls_as_predicted_with_closed_loop_moves(tmp_path, cause, seeds):
    """A spring or gravity found on a closed-loop rig (one +-10 rad move): the effect planned with the load, the
    moves run on the reference plant's loop, the effect refitted. std_now is the fit's own (within 2 %), the
    measured std after within 30 % of the prediction on every one of the 18 (measured 0.93-1.05), and every
    plan keeps the loop closed."""
    for seed in seeds:
        plant = draw_plant(cause, seed)
        exps = [closed_loop_move(plant, "cl-a", [(0.0, 0.0), (0.3, 10.0), (2.3, -10.0), (4.3, 0.0)], 6.0, 0.0)]
        rs, _ = read_written(f"c{seed}", plant, exps, tmp_path / f"{cause}-{seed}")
        truth = Model(
            motor_of(plant), N, LoadParams(*plant["load"]), extensions=(Extension(cause, dict(plant["truth"])),)
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            found, std_now = _joint_fit(truth, cause, rs)
            plan = next_experiment(rs, found, 20.0, None, (cause,))
        assert plan.chosen and all(c.kind == "closed-loop" for c in plan.chosen)
        new = [
            closed_loop_move(plant, f"new-{i}", c.targets, c.duration_s, c.start_rad) for i, c in enumerate(plan.chosen)
        ]
        rs2, _ = read_written(f"c{seed}b", plant, exps + new, tmp_path / f"{cause}-{seed}b")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            _, std_after = _joint_fit(found, cause, rs2)
        for k, a, b in zip(plan.effect_names, plan.effect_std_now, plan.effect_std_after):
            assert a == pytest.approx(std_now[k], rel=0.02), (seed, k)
            assert 0.7 <= std_after[k] / b <= 1.3, (seed, k, std_after[k], b)


@pytest.mark.slow
def test_a_move_chosen_to_separate_two_causes_keeps_its_description(cases):
    """A plan entry's notes say what the operator runs and why: for a move chosen to separate a pair, both (the
    purpose once replaced the whole note)."""
    from dataclasses import replace
    from steerid.nextexp.document import plan_doc, plan_lines

    _, before, _, _, folder = cases[0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plan = next_experiment(steerid.read_set(folder), before.model, 10.0)
    why = "separates constant-load from centering-spring"
    plan = replace(plan, chosen=(replace(plan.chosen[0], purpose=why),))
    note = plan_doc(plan, "cl")["experiments"][0]["notes"]
    assert note.startswith("the position loop closed with the set's controller: a move of") and note.endswith(why)
    assert any(why in line and "closed-loop move" in line for line in plan_lines(plan))
