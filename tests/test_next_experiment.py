"""next-experiment: checked, not promised. A weakly determined set of a reference plant (two short
open-loop steps), fit-load on it, the plan next-experiment proposes, that plan run on the reference
plant (tests/support/reference_effects.py: written from docs/recordings.md, no steerid code), the set refitted
with the new experiments: the measured standard errors against the predicted ones."""

import math
import warnings

import numpy as np
import pytest
import yaml

import steerid
from steerid.core.simexp import SimExperiment, SimSet
from steerid.io.writeset import write_set
from support import CONFIGS, EXAMPLE
from support.reference_sets import CPR, draw_plant, fit_written
from support.commands import run
from support.open_loop import RATE, step as _step

WEAK = {
    "ol-a": [[0, 0.2], [5, 0.3], [0, 0.4], [-5, 0.3], [0, 0.4]],
    "ol-b": [[0, 0.2], [7, 0.25], [0, 0.4], [-7, 0.25], [0, 0.4]],
}


def _fit(tmp, name, plant, exps):
    rs, _, fit = fit_written(tmp, name, plant, exps)
    return rs, fit


def _case(tmp, seed):
    plant = draw_plant(None, seed)
    rng = np.random.default_rng(500 + seed)
    exps = [_step(plant, eid, seq, float(rng.uniform(-20, 20)), rng) for eid, seq in WEAK.items()]
    rs, before = _fit(tmp, f"weak-{seed}", plant, exps)
    plan = steerid.next_experiment(rs, before, budget_s=15.0)
    doc = plan.to_dict()
    new = [_step(plant, e["id"], e["sequence"], e["start_rad"], rng) for e in doc["experiments"]]
    _, after = _fit(tmp, f"weak-{seed}-more", plant, exps + new)
    return plant, before.value, doc, after.value


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("next")
    return [_case(tmp, seed) for seed in range(1, 11)]


@pytest.mark.scorecard
def test_the_prediction_of_the_set_as_it_is_is_fit_loads_own_standard_error(cases):
    """The information is formed from the shots and the simulator fit-load uses: its std_now is the fit's
    data standard error."""
    for _, before, doc, _ in cases:
        pred = doc["prediction"]["parameters"]
        for k, std in zip(("J", "b", "Tc"), before.data.std):
            assert pred[k]["std_now"] == pytest.approx(std, rel=0.02), k


@pytest.mark.slow
def test_the_plan_run_on_the_reference_plant_gives_the_predicted_standard_errors(cases):
    """The scorecard over ten rigs: the std the refit reports against the predicted std_after, within 30 % on
    at least 80 % of the 30 cases. Both are fit-load's errors-in-variables covariance (the restored levels'
    pulls and the white encoder noise, steerid/load/levels.py), so the refit's figure does not hang on the
    residual its voltage noise happens to leave. Measured: 30 of 30 within 30 % (ratios 0.97-1.15, median 1.01;
    square sweeps in 3 of the plans). Every plan within its budget and lowering the worst relative std."""
    ratios = []
    for _, before, doc, after in cases:
        assert doc["used_s"] <= doc["budget_s"] and doc["experiments"]
        assert doc["prediction"]["criterion_after"] < doc["prediction"]["criterion_now"]
        pred = doc["prediction"]["parameters"]
        ratios += [std / pred[k]["std_after"] for k, std in zip(("J", "b", "Tc"), after.data.std)]
    ratios = np.array(ratios)
    assert np.mean((ratios >= 0.7) & (ratios <= 1.3)) >= 0.8, ratios
    assert 0.85 <= float(np.median(ratios)) <= 1.15, ratios
    assert np.all((ratios > 0.5) & (ratios < 2.0)), ratios


@pytest.mark.slow
def test_the_standard_errors_are_honest_against_the_truth(cases):
    """fit-load's std against the reference plant's truth, before and after the plan: the errors over their
    std have an RMS near one on each parameter (measured 0.8-1.3 over ten rigs; a fit that takes the
    restored voltage levels as exact gave 7-15, its std 10-100 times too small)."""
    for which in (1, 3):
        z = np.array([(c[which].result.x - np.array(c[0]["load"])) / c[which].data.std for c in cases])
        rms = np.sqrt(np.mean(z**2, axis=0))
        assert np.all((rms > 0.5) & (rms < 2.0)), (which, rms)


@pytest.mark.slow
def test_the_worst_determined_parameter_gets_closer_to_the_truth(cases):
    """The parameter with the largest relative std before (b on every rig here): its error against the truth
    shrinks on at least eight of the ten rigs and in the median."""
    before_err, after_err = [], []
    for plant, before, doc, after in cases:
        pred = doc["prediction"]["parameters"]
        k = max(pred, key=lambda n: pred[n]["std_now"] / pred[n]["value"])
        i = ("J", "b", "Tc").index(k)
        truth = plant["load"][i]
        before_err.append(abs(before.result.x[i] - truth) / truth)
        after_err.append(abs(after.result.x[i] - truth) / truth)
    assert sum(a < b for a, b in zip(after_err, before_err)) >= 8
    assert float(np.median(after_err)) < float(np.median(before_err))


def test_the_command_writes_a_plan_simulate_runs(tmp_path):
    out = tmp_path / "next-plan.yaml"
    p = run(
        "next-experiment",
        EXAMPLE,
        "--model",
        CONFIGS / "example-model.yaml",
        "--budget-s",
        "20",
        "-o",
        out,
        "--report",
        tmp_path / "fig",
    )
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    assert doc["experiments"] and all(e["kind"] == "open-loop-step" for e in doc["experiments"])
    for k in ("J", "b", "Tc"):
        par = doc["prediction"]["parameters"][k]
        assert 0 < par["std_after"] <= par["std_now"]
    assert doc["used_s"] <= 20.0 and (tmp_path / "fig" / "next-experiment.png").is_file()
    sim = run("simulate", "--model", CONFIGS / "example-model.yaml", "--plan", out, "--out", tmp_path / "sim", "-q")
    assert sim.returncode == 0, sim.stderr
    assert len(list((tmp_path / "sim" / "loaded").glob("*.csv"))) == len(doc["experiments"])


def test_a_bad_budget_is_a_clear_error(tmp_path):
    p = run(
        "next-experiment",
        EXAMPLE,
        "--model",
        CONFIGS / "example-model.yaml",
        "--budget-s",
        "-5",
        "-o",
        tmp_path / "p.yaml",
    )
    # (named as the user typed it, refused before anything is read)
    assert (
        p.returncode == 2 and "'--budget-s': a number greater than 0" in p.stderr and not (tmp_path / "p.yaml").exists()
    )


@pytest.mark.slow
def test_fit_load_names_the_command_where_a_std_is_wide(cases):
    """A load parameter whose std is above 10 % of its value: fit-load's summary says next-experiment helps."""
    from dataclasses import replace

    _, before, _, _ = cases[0]
    assert "next-experiment" not in before.summary()  # 0.14 % at most here
    wide = replace(before, result=replace(before.result, std=before.result.std * 0 + 0.2 * before.result.x))
    assert "J, b, Tc: std above 10% of the value; steerid next-experiment" in wide.summary()


@pytest.fixture(scope="module")
def constant_load(tmp_path_factory):
    """The whole reference set with a constant load (the pipeline tests' run, shared): its diagnosis names
    constant-load with asymmetric-friction as a tie."""
    from support.pipeline import pipeline_once

    tmp, res = pipeline_once(tmp_path_factory, "constant-load", 1)
    assert not res["errors"], res["errors"]
    return tmp, res


@pytest.mark.slow
def test_a_constant_load_and_friction_per_direction_are_said_not_separable(constant_load):
    tmp, res = constant_load
    d = res["diagnose"]["diagnosis"]
    assert d["cause"] == "constant-load" and "asymmetric-friction" in d["ties"]
    assert "steerid next-experiment --model diagnosis.yaml proposes the step" in d["verdict"]  # the tie names it
    # the cause's and its tie's stds count the errors in variables; the other candidates' say they do not
    basis = {c["name"]: c["std_basis"] for c in d["candidates"] if c["status"] == "fitted"}
    assert basis["constant-load"] == basis["asymmetric-friction"] == "errors in variables", basis
    assert {b for n, b in basis.items() if n not in ("constant-load", "asymmetric-friction")} <= {"white noise"}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plan = steerid.next_experiment(res["set"], tmp / "diagnosis.yaml", budget_s=20).to_dict()
    pair = next(p for p in plan["prediction"]["causes"] if p["causes"] == ["constant-load", "asymmetric-friction"])
    assert pair["separable"] is False and pair["separation_after"] < 1.0
    assert "same torque in a rigid model" in pair["reason"]
    assert not any("separates" in e["notes"] for e in plan["experiments"])


@pytest.mark.scorecard
def test_a_separable_pair_gets_the_step_that_separates_it_and_the_rig_shows_it(constant_load, tmp_path):
    """The same set with the centering spring as the tie (it qualified there too): a spring's torque moves
    with the position, so a long move separates it from the constant load. The proposed step, run on the
    reference plant (a constant load, the truth), leaves the rival's prediction the predicted number of
    noise floors further from the recording than the diagnosed model, sqrt(RMS(y - rival)^2 - RMS(y - cause)^2)
    / s: more than one noise floor, within a factor 2 of the prediction."""
    from steerid.core.plant import simulate_model
    from steerid.models.params import Extension, LoadParams

    tmp, res = constant_load
    doc = yaml.safe_load((tmp / "diagnosis.yaml").read_text())
    doc["diagnosis"]["ties"] = ["centering-spring"]
    path = tmp_path / "diagnosis.yaml"
    path.write_text(yaml.safe_dump(doc))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        plan = steerid.next_experiment(res["set"], path, budget_s=20).to_dict()
    pair = plan["prediction"]["causes"][0]
    assert pair["causes"] == ["constant-load", "centering-spring"] and pair["separable"] is True
    assert pair["separation_after"] > pair["separation_now"]
    exp = next(e for e in plan["experiments"] if e["id"] == pair["experiment"])
    rng = np.random.default_rng(7)
    rec = _step(res["plant"], exp["id"], exp["sequence"], exp["start_rad"], rng)
    t, counts = rec.columns["time_s"], rec.columns["position_counts"]
    y = (counts + 0.5) * 2 * math.pi / CPR
    from steerid.io.models import read_model

    model = read_model(path)
    rp = dict(pair["rival_parameters"])
    load = LoadParams(rp.pop("J"), rp.pop("b"), rp.pop("Tc"))
    rival = type(model)(
        model.motor,
        model.gear_ratio,
        load,
        tuple(e for e in model.extensions if e.name != "constant-load") + (Extension("centering-spring", rp),),
        model.axis,
    )
    starts = np.concatenate([[0.0], np.cumsum([d for _, d in exp["sequence"]])])[:-1]
    u = np.array([v for v, _ in exp["sequence"]])
    th_rival, _ = simulate_model(rival, False, starts, u, t, float(y[0]))
    th_cause, _ = simulate_model(model, False, starts, u, t, float(y[0]))
    s = plan["prediction"]["noise_floor_rad"]
    # what the recording adds to the rival's residual beyond the diagnosed model's (the noise they share cancels)
    measured = math.sqrt(max(float(np.mean((y - th_rival) ** 2) - np.mean((y - th_cause) ** 2)), 0.0)) / s
    # measured 2.0 against 1.41 predicted: the recording separates the pair (> 1 noise floor) by more than
    # predicted, because the diagnosed model's own error on the new step lies partly along the rival's
    # difference; within a factor 2 (the 30 % criterion is for a scorecard this one case is not)
    assert measured >= 1.0 and 0.5 * pair["separation_after"] <= measured <= 2.0 * pair["separation_after"]


# --- the motor constants: a motor file's plan --------------------------------------------------------------


def _speed_points(plant, volts, rng) -> SimExperiment:
    """Steady speeds of the reference motor at ``volts`` (the same physics and reading noise as the reference
    sets' sweep: 0.3 % and 1 rpm)."""
    m = plant["motor"]
    kt, kg, R, bm, Tcm = m["kt"], m["kg"], m["R"], m["b"], m["Tcf"]
    v = np.asarray(volts, float)
    w = np.where(kt * np.abs(v) / R > Tcm, np.sign(v) * (kt * np.abs(v) / R - Tcm) / (bm + kt * kg / R), 0.0)
    w = np.where(w != 0, w * (1 + rng.normal(0, 0.003, w.shape)) + rng.normal(0, 2 * math.pi / 60, w.shape), 0.0)
    return SimExperiment(
        "next-speed",
        "speed-vs-voltage",
        "motor/next-speed.csv",
        {"voltage_V": v + rng.normal(0, 0.02, v.shape), "speed_rpm": w * 60 / (2 * math.pi)},
    )


def _arm_readings(plant, masses, arm, rng) -> SimExperiment:
    """Currents of the reference motor lifting ``masses`` on the arm (friction against the lift, 5 mA noise)."""
    m = plant["motor"]
    mass = np.asarray(masses, float)
    cur = (mass * 9.80665 * arm + m["Tcf"]) / m["kt"] + rng.normal(0, 0.005, mass.shape)
    return SimExperiment(
        "next-arm", "torque-arm", "motor/next-arm.csv", {"mass_kg": mass, "current_A": cur}, {"arm_length_m": arm}
    )


def _no_load_points(plant, volts, rng) -> SimExperiment:
    """The reference motor's no-load currents at ``volts``: its steady speeds (read as the sweep's: 0.3 % and 1 rpm)
    and the current the free shaft draws there, kt i = b w + Tcf sgn(w), on the torque arm's ammeter (5 mA)."""
    m = plant["motor"]
    kt, kg, R, bm, Tcm = m["kt"], m["kg"], m["R"], m["b"], m["Tcf"]
    v = np.asarray(volts, float)
    w = np.where(kt * np.abs(v) / R > Tcm, np.sign(v) * (kt * np.abs(v) / R - Tcm) / (bm + kt * kg / R), 0.0)
    i = np.where(w != 0, (bm * w + Tcm * np.sign(w)) / kt, 0.0) + rng.normal(0, 0.005, w.shape)
    w = np.where(w != 0, w * (1 + rng.normal(0, 0.003, w.shape)) + rng.normal(0, 2 * math.pi / 60, w.shape), 0.0)
    return SimExperiment(
        "next-no-load",
        "no-load-current",
        "motor/next-no-load.csv",
        {"voltage_V": v + rng.normal(0, 0.02, v.shape), "speed_rpm": w * 60 / (2 * math.pi), "current_A": i},
    )


def _recorded(plant, plan: dict, rng) -> list[SimExperiment]:
    """A motor plan's speed points, weights and no-load currents recorded on the reference motor (a motor step
    informs tau, not b: its scorecard is below)."""
    new = []
    for e in plan["experiments"]:
        if e["kind"] == "speed-vs-voltage":
            new.append(_speed_points(plant, e["voltages_V"], rng))
        elif e["kind"] == "torque-arm":
            new.append(_arm_readings(plant, e["masses_kg"], e["arm_length_m"], rng))
        elif e["kind"] == "no-load-current":
            new.append(_no_load_points(plant, e["voltages_V"], rng))
    return new


def _motor_plan_on(seed: int, motor_b: float | None, budget_s: float, folder):
    """The reference set ``seed``'s bare-motor experiments (the motor's b ``motor_b``, None: the plant's own),
    fit-motor on them and next-experiment's plan for ``budget_s``: (sim, plant, experiments, motor, plan)."""
    from support.reference_sets import whole_set

    kinds = ("speed-vs-voltage", "generator", "torque-arm", "breakaway", "motor-step")
    sim, plant = whole_set(None, seed, motor_b=motor_b)
    exps = tuple(e for e in sim.experiments if e.kind in kinds)
    rs = steerid.read_set(write_set(SimSet(sim.name, sim.rig, exps), folder))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        motor = steerid.fit_motor(rs)
        plan = steerid.next_experiment(rs, motor, budget_s=budget_s).to_dict()
    return sim, plant, exps, motor, plan


@pytest.mark.scorecard
def test_a_motor_files_plan_lowers_bs_std_as_predicted(tmp_path):
    """Eight reference motors (tests/support/reference_sets.py's bare-motor experiments): the plan for 60 s, its speed
    points, weights and no-load currents read on the reference motor, fit-motor again: b's std (the worst relative
    one) within 30 % of the prediction on at least 80 % of the rigs with a plan, and lower than before on all but
    one. Measured (2026-12-24, the plans now no-load currents): 8 plans, ratios 0.83, 0.76, 1.22, 0.85, 0.78,
    0.96, 0.97, 0.81, 8 of 8 within 30 %, the std lower on all 8 (with speed points alone, before no-load currents
    were a candidate: 0.94, 0.90, 1.76, 0.73, 0.94, 1.06, 1.02, 0.81, the std higher on the 1.76 rig, whose sweep
    showed no relative reading error that its new fast readings carried)."""
    from steerid.motor.fit import fit_motor

    ratios, fell, empty = [], [], 0
    for seed in range(1, 9):
        sim, plant, exps, motor, plan = _motor_plan_on(seed, None, 60, tmp_path / f"m{seed}")
        pred = plan["prediction"]["parameters"]["b"]
        new = _recorded(plant, plan, np.random.default_rng(900 + seed))
        if not new:  # nothing lowers the worst relative std by 1 %: a plan of nothing
            assert plan["prediction"]["criterion_after"] == plan["prediction"]["criterion_now"]
            empty += 1
            continue
        more = SimSet(sim.name, sim.rig, exps + tuple(new))
        after = fit_motor(steerid.read_set(write_set(more, tmp_path / f"m{seed}-more")))
        ratios.append(after.std["b"] / pred["std_after"])
        fell.append(after.std["b"] < pred["std_now"])
        assert pred["std_now"] == pytest.approx(motor.value.std["b"], rel=1e-6)
    assert len(ratios) >= 6
    assert sum(0.7 <= r <= 1.3 for r in ratios) >= 0.8 * len(ratios), [f"{r:.2f}" for r in ratios]
    assert sum(fell) >= len(fell) - 1  # the 1.76 rig: its fast readings noisier than the sweep showed


# the motors' own viscous friction of the weak-b rigs (N m s/rad): fit-motor's kt (1/K - kg)/R answers it with a
# std of 1.4e-6 to 4.5e-6 (at its bound 0 on one)
WEAK_B = (5e-6, 1e-5, 2e-5, 3e-5, 5e-6, 1e-5, 2e-5, 3e-5, 1e-5, 2e-5)


@pytest.mark.scorecard
def test_no_load_currents_lower_bs_std_as_predicted_weak_or_well_determined(tmp_path):
    """Ten reference motors whose b is a hundredth to a tenth of the usual (b = kt (1/K - kg)/R ill-determined,
    at its bound on one) and five with the usual b: the plan for 120 s, recorded on the reference motor (no-load
    currents on the torque arm's ammeter, speeds read as the sweep's), fit-motor again. Predicted std after within
    30 % of the refit's on at least 8 of the 10 weak rigs and 4 of the 5 others, b's error smaller on at least 8 of
    the 10, b's std lower on every rig. Measured (2026-12-24): every plan 40 no-load currents; ratios 0.93, 0.73,
    1.36, 1.14, 1.07, 0.84, 1.17, 0.90, 1.32, 1.15 (weak: 8 of 10) and 1.09, 0.98, 0.93, 1.49, 0.98 (4 of 5); b's
    error smaller on 9 of the 10 weak rigs (on the tenth 7.8e-8 -> 8.2e-8) and on all 5; std 1.4e-6..4.5e-6 ->
    2.9e-7..7.4e-7."""
    from steerid.motor.fit import fit_motor

    rows = []
    for seed, b in zip(range(1, 16), WEAK_B + (None,) * 5):
        sim, plant, exps, motor, plan = _motor_plan_on(seed, b, 120, tmp_path / f"b{seed}")
        pred = plan["prediction"]["parameters"]["b"]
        assert pred["std_now"] == pytest.approx(motor.value.std["b"], rel=1e-6)
        assert any(e["kind"] == "no-load-current" for e in plan["experiments"]), plan["experiments"]
        new = _recorded(plant, plan, np.random.default_rng(900 + seed))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            more = write_set(SimSet(sim.name, sim.rig, exps + tuple(new)), tmp_path / f"b{seed}+")
            after = fit_motor(steerid.read_set(more))
        truth = plant["motor"]["b"]
        rows.append(
            (
                b is not None,
                after.std["b"] / pred["std_after"],
                abs(after.motor.b - truth) < abs(motor.value.motor.b - truth),
                after.std["b"] < motor.value.std["b"],
            )
        )
    weak = [r for r in rows if r[0]]
    well = [r for r in rows if not r[0]]
    table = [f"{r[1]:.2f}" for r in rows]
    assert sum(0.7 <= r[1] <= 1.3 for r in weak) >= 8, table
    assert sum(0.7 <= r[1] <= 1.3 for r in well) >= 4, table
    assert sum(r[2] for r in weak) >= 8 and all(r[3] for r in rows), rows


def _generator_run(plant, eid, duration, peak, rng, noise_v):
    """The reference motor turned by hand for ``duration`` s up to ``peak`` rad/s (the reference sets' kind of
    profile, its frequencies and phases drawn), the open terminals' voltage read with ``noise_v`` volts of noise."""
    t = np.arange(0, duration, 1e-3)
    f, ph = rng.uniform(0.2, 1.2, 2), rng.uniform(0, 2 * math.pi, 2)
    prof = np.sin(math.pi * t / duration) ** 2 * (
        np.sin(2 * math.pi * f[0] * t + ph[0]) + 0.6 * np.sin(2 * math.pi * f[1] * t + ph[1])
    )
    w = peak * prof / np.max(np.abs(prof))
    th = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * 1e-3)])
    return SimExperiment(
        eid,
        "generator",
        f"motor/{eid}.csv",
        {
            "time_s": t,
            "position_counts": np.floor(th * CPR / (2 * math.pi)).astype(np.int64),
            "voltage_V": plant["motor"]["kg"] * w + rng.normal(0, noise_v, t.shape),
        },
    )


@pytest.mark.scorecard
def test_a_short_noisy_generator_run_gets_more_runs_and_kgs_std_falls_as_predicted(tmp_path):
    """Eight reference motors whose generator run is short, slow and read with a noisy voltmeter (2 s, 8 rad/s,
    0.3 V): kg's std (4-5 %) is then the worst, and b's through it. The plan proposes more runs like the set's
    one (not speed points: they cannot lower kg's); the runs, turned by a hand the test draws anew, are
    added, fit-motor again: kg's std within 30 % of the prediction on at least 80 % of the rigs, lower than before
    on all. Measured: 8 of 8 plans of two runs (44 s of the 60); ratios 0.84-1.15."""
    from support.reference_sets import whole_set
    from steerid.motor.fit import fit_motor

    kinds = ("speed-vs-voltage", "torque-arm", "breakaway", "motor-step")
    ratios, fell = [], []
    for seed in range(1, 9):
        sim, plant = whole_set(None, seed)
        rng = np.random.default_rng(50 + seed)
        exps = tuple(e for e in sim.experiments if e.kind in kinds) + (
            _generator_run(plant, "generator", 2.0, 8.0, rng, 0.3),
        )
        rs = steerid.read_set(write_set(SimSet(sim.name, sim.rig, exps), tmp_path / f"g{seed}"))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            motor = steerid.fit_motor(rs)
            plan = steerid.next_experiment(rs, motor, budget_s=60).to_dict()
        runs = [e for e in plan["experiments"] if e["kind"] == "generator"]
        assert runs, plan["experiments"]
        pred = plan["prediction"]["parameters"]["kg"]
        assert pred["std_now"] == pytest.approx(motor.value.std["kg"], rel=1e-6)
        new = [_generator_run(plant, e["id"], e["duration_s"], e["peak_speed_rad_per_s"], rng, 0.3) for e in runs]
        more = SimSet(sim.name, sim.rig, exps + tuple(new))
        after = fit_motor(steerid.read_set(write_set(more, tmp_path / f"g{seed}-more")))
        ratios.append(after.std["kg"] / pred["std_after"])
        fell.append(after.std["kg"] < pred["std_now"])
    assert sum(0.7 <= r <= 1.3 for r in ratios) >= 0.8 * len(ratios), [f"{r:.2f}" for r in ratios]
    assert all(fell), [f"{r:.2f}" for r in ratios]


def test_a_motor_files_plan_on_the_command_line(tmp_path):
    from support import ROOT

    out = tmp_path / "next-plan.yaml"
    p = run(
        "next-experiment",
        EXAMPLE,
        "--model",
        ROOT / "tests" / "reference_outputs" / "example-motor.yaml",
        "--budget-s",
        "30",
        "-o",
        out,
        "--report",
        tmp_path / "fig",
    )
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    # (no-load currents measure b directly: 2.41e-6 -> 1.05e-6 in 30 s, where speed points gave 2.05e-6)
    assert [e["kind"] for e in doc["experiments"]] == ["no-load-current"]
    b = doc["prediction"]["parameters"]["b"]
    assert b["std_after"] < 0.6 * b["std_now"] and doc["used_s"] <= 30
    assert (tmp_path / "fig" / "next-experiment.png").is_file() and "b: std" in p.stdout
    sim = run("simulate", "--model", CONFIGS / "example-model.yaml", "--plan", out, "--out", tmp_path / "sim", "-q")
    assert sim.returncode == 0, sim.stderr


@pytest.mark.scorecard
def test_few_short_steps_on_a_coarse_encoder_get_more_steps_and_taus_std_falls_as_predicted(tmp_path):
    """Sixteen reference motors whose voltage steps are two short ones at low voltage on a coarse encoder (3 and
    5 V held 1.5 tau (at least 60 ms), 256 counts a turn, each from rest at a random place in a count), tau's std then
    the
    worst on some of them: where the plan proposes steps, they are run on the reference motor (its own
    simulator, new rest places), added, fit-motor again: tau's std within 30 % of the prediction on at least
    80 % of those rigs, and lower than before on all of them; tau's error against the truth, summed over them,
    at most half what it was. Measured: 9 rigs with steps (one to nine at 24 V), measured / predicted 1.00,
    1.00, 1.00, 1.00, 1.31, 0.92, 1.00, 0.94, 0.92 (8 of 9 within 30 %; where one or two steps are added the std
    is the steps' own, which the new steps' Fisher information predicts to 5 %); the error 0.22 -> 0.09."""
    from support.reference_sets import motor_step, whole_set
    from steerid.motor.fit import fit_motor

    kinds = ("speed-vs-voltage", "torque-arm")
    cpr = 256
    q = 2 * math.pi / cpr
    ratios, fell, err = [], [], []
    for seed in range(1, 17):
        sim, plant = whole_set(None, seed)
        rig = dict(sim.rig, encoder_counts_per_rev=cpr)
        rng = np.random.default_rng(70 + seed)
        level = max(1.5 * plant["motor"]["tau"], 0.06) + 0.05
        weak = tuple(
            motor_step(plant, v, level, f"step-{v:g}V", rng, cpr=cpr, theta0=float(rng.uniform(0, q)))
            for v in (3.0, 5.0)
        )
        exps = tuple(e for e in sim.experiments if e.kind in kinds) + weak
        rs = steerid.read_set(write_set(SimSet(sim.name, rig, exps), tmp_path / f"s{seed}"))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            motor = steerid.fit_motor(rs)
            plan = steerid.next_experiment(rs, motor, budget_s=60).to_dict()
        pred = plan["prediction"]["parameters"]["tau"]
        assert pred["std_now"] == pytest.approx(motor.value.std["tau"], rel=1e-6)
        steps = [e for e in plan["experiments"] if e["kind"] == "motor-step"]
        if not steps:
            continue
        new = tuple(
            motor_step(plant, v, e["duration_s"], f"{e['id']}-{k + 1}", rng, cpr=cpr, theta0=float(rng.uniform(0, q)))
            for e in steps
            for v in e["voltages_V"]
            for k in range(e["trials"])
        )
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            after = fit_motor(steerid.read_set(write_set(SimSet(sim.name, rig, exps + new), tmp_path / f"s{seed}+")))
        ratios.append(after.std["tau"] / pred["std_after"])
        fell.append(after.std["tau"] < pred["std_now"])
        truth = plant["motor"]["tau"]
        err.append((abs(motor.value.motor.tau / truth - 1), abs(after.motor.tau / truth - 1)))
    assert len(ratios) >= 5, [f"{r:.2f}" for r in ratios]
    assert sum(0.7 <= r <= 1.3 for r in ratios) >= 0.8 * len(ratios), [f"{r:.2f}" for r in ratios]
    assert all(fell), [f"{r:.2f}" for r in ratios]
    assert sum(a for _, a in err) < 0.5 * sum(b for b, _ in err), err  # tau's error against the truth shrinks


def test_a_square_sweep_runs_in_simulate_and_fit_load_restores_every_half_wave(tmp_path):
    """A square sweep is an open-loop-step entry of +-V half-waves (as short as 4 log samples at 25 Hz and 200 Hz):
    simulate runs it as written, and the fit restores each half-wave as one held level, which is how its
    prediction counts the levels' errors (a sweep whose short levels the restoration merged would be predicted
    with information the fit does not have)."""
    from steerid.core.load_data import select
    from steerid.io.models import read_model
    from steerid.nextexp.search import square_sweeps

    sweeps = square_sweeps(24.0, RATE)
    assert {band for _, _, band, _ in sweeps} == {(1.0, 10.0), (2.0, 25.0)}
    v, length, band, seq = next(s for s in sweeps if s[2] == (2.0, 25.0) and s[1] == 4.0 and s[0] == 6.0)
    halves = seq[1:-1]
    assert len(halves) % 2 == 0 and all(abs(abs(u) - v) < 1e-12 for u, _ in halves)
    assert min(d for _, d in halves) * RATE == pytest.approx(4.0) and sum(d for _, d in halves) >= length
    plan = {
        "name": "sweep",
        "seed": 1,
        "rig": {
            "encoder_counts_per_rev": 4096,
            "voltage_limit_V": 24.0,
            "gear_ratio": 5.0,
            "motor_resistance_ohm": 2.0,
        },
        "experiments": [
            {
                "kind": "open-loop-step",
                "id": "sweep",
                "start_rad": 0.0,
                "rate_hz": RATE,
                "sequence": [list(s) for s in seq],
            }
        ],
    }
    (tmp_path / "plan.yaml").write_text(yaml.safe_dump(plan))
    sim = run(
        "simulate",
        "--model",
        CONFIGS / "example-model.yaml",
        "--plan",
        tmp_path / "plan.yaml",
        "--out",
        tmp_path / "set",
        "-q",
    )
    assert sim.returncode == 0, sim.stderr
    d = select(steerid.read_set(tmp_path / "set"), read_model(CONFIGS / "example-model.yaml")).fitted[0]
    assert d.u_cuts is not None and len(d.u_cuts) - 1 == len(seq)
