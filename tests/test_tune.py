"""tune-pid: fminsearch's rules and MathWorks' published results, stepinfo against closed forms
and python-control, the compiled loop against the replay loop, and the tuning on the example."""

import math

import numpy as np
import pytest
import yaml

from steerid.core.fminsearch import fminsearch, initial_simplex, options
from steerid.core.pid import simulate_closed_loop
from steerid.core.plant import ext_params
from steerid.core.recording import Controller
from steerid.core.stepinfo import stepinfo
from steerid.tune.scenario import Scenario, from_log, simulate
from steerid.tune.search import tune
from steerid.io.models import read_model
from conftest import CONFIGS, EXAMPLE
from test_cli import run


def banana(x):
    return 100 * (x[1] - x[0] ** 2) ** 2 + (1 - x[0]) ** 2


def test_nelder_mead_is_set_up_as_fminsearch():
    s = initial_simplex([2.0, 0.0, -4.0])
    assert np.allclose(s, [[2, 0, -4], [2.1, 0, -4], [2, 0.00025, -4], [2, 0, -4.2]])
    o = options([1.0, 2.0, 3.0])
    assert o["xatol"] == 1e-4 and o["fatol"] == 1e-4
    assert o["maxiter"] == 600 and o["maxfev"] == 600 and o["adaptive"] is False


def test_banana_as_published_by_mathworks():
    r = fminsearch(banana, [-1.9, 2.0])        # "Banana Function Minimization": 210 function evaluations
    assert r.nfev == 210 and r.nit == 114
    r = fminsearch(banana, [-1.2, 1.0])        # fminsearch reference page: fval = 8.1777e-10
    assert r.fun == pytest.approx(8.17766e-10, rel=1e-4)
    assert np.allclose(r.x, [1.0, 1.0], atol=1e-4)


def test_stepinfo_first_order_closed_form():
    tau = 0.3
    t = np.linspace(0, 3, 301)
    y = 2.0 * (1 - np.exp(-t / tau))
    s = stepinfo(t, y, 0.0, 2.0)
    assert s.rise_time == pytest.approx(tau * math.log(9), rel=2e-3)
    assert s.settling_time == pytest.approx(tau * math.log(50), rel=2e-3)
    assert s.overshoot_pct == 0.0


@pytest.mark.parametrize("zeta", [0.2, 0.5, 0.8])
def test_stepinfo_second_order_against_closed_form_and_python_control(zeta):
    control = pytest.importorskip("control")
    wn = 2.0
    t = np.linspace(0, 15, 6001)
    tt, y = control.step_response(control.tf([wn**2], [1, 2 * zeta * wn, wn**2]), t)
    s = stepinfo(tt, y, 0.0, 1.0)
    assert s.overshoot_pct == pytest.approx(100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=1e-3)
    ref = control.step_info(y, tt, yfinal=1.0)
    dt = tt[1] - tt[0]
    assert abs(s.rise_time - ref["RiseTime"]) <= 2 * dt            # python-control does not interpolate
    assert abs(s.settling_time - ref["SettlingTime"]) <= 2 * dt
    assert s.overshoot_pct == pytest.approx(ref["Overshoot"], rel=1e-3)


def test_closed_loop_matches_the_discrete_linear_recursion():
    """Without friction and clamp the loop is linear: x+ = Ad x + Bd u, u = PID(e) held (ZOH) -- by hand."""
    from dataclasses import replace
    from scipy.linalg import expm
    from steerid.models.params import LoadParams
    model = replace(read_model(CONFIGS / "example-model.yaml"), extensions=())
    model = replace(model, motor=replace(model.motor, Tcf=0.0), load=LoadParams(0.05, 0.05, 0.0))
    E, _ = ext_params(model, False)
    J, b, _ = model.shaft()
    m = model.motor
    a, B = m.kt / m.R, b + m.kt * m.kg / m.R
    T = 0.05
    M = expm(np.block([[np.array([[0.0, 1.0], [0.0, -B / J]]), np.array([[0.0], [a / J]])], [np.zeros((1, 3))]]) * T)
    Ad, Bd = M[:2, :2], M[:2, 2]
    kp, ki, kd, r = 1.2, 0.4, 0.08, 3.0
    x, integ, e_prev, ys = np.zeros(2), 0.0, None, []
    for _ in range(60):
        e = r - x[0]
        e_prev = e if e_prev is None else e_prev
        integ += e * T
        u = kp * e + ki * integ + kd * (e - e_prev) / T
        e_prev = e
        ys.append(x[0])
        x = Ad @ x + Bd * u
    t = np.arange(60) * T
    res = simulate_closed_loop(E, Controller(kp, ki, kd, 20.0), t, np.array([0.0]), np.array([r]), 1e6)
    assert np.max(np.abs(res.position - np.array(ys))) < 1e-9 * r


def test_diverging_gains_get_a_finite_penalty():
    from dataclasses import replace
    model = replace(read_model(CONFIGS / "example-model.yaml"), extensions=())     # no current limit: truly unstable
    r = simulate(model, (500.0, 500.0, 50.0), Scenario(v_limit=1e6))
    assert math.isfinite(r.index) and r.index >= 1e12 and not r.stable


@pytest.fixture(scope="module")
def example_tuning():
    from steerid.io.recordings import read_set
    model = read_model(CONFIGS / "example-model.yaml")
    rs = read_set(EXAMPLE)
    rec = rs.of_kind("closed-loop")[0]
    sc = from_log(rec, 24.0, rs.rig.position_quantum)
    return tune(model, sc, x0=(1.5, 1.0, 0.1), baseline=rec.controller), sc


def test_tuned_gains_meet_the_constraints_and_beat_the_original(example_tuning):
    tu, sc = example_tuning
    c = tu.constraints
    _, base, _, base_margins = tu.baseline
    assert sc.targets[1:] == ((0.5, 30.0), (4.5, -30.0), (8.5, 10.0), (12.5, 0.0))    # the recorded moves
    m = tu.margins
    assert m.stable and m.gain_margin_dB >= c.gain_margin_dB and m.phase_margin_deg >= c.phase_margin_deg
    assert m.peak_sensitivity <= c.peak_sensitivity
    assert base_margins.phase_margin_deg < c.phase_margin_deg       # the original misses them (24.9 deg) ...
    assert any("original controller misses the margins" in n for n in tu.notes)
    assert tu.metrics.overshoot_pct <= c.max_overshoot_pct < base.overshoot_pct          # ... and overshoots 44 %
    assert tu.metrics.steady_state_error < base.steady_state_error
    assert tu.metrics.peak_voltage_V <= 24.0
    assert all(ok for *_, ok in tu.cases) and len(tu.cases) == 7     # model, 4 perturbed, base model, +1 sample
    assert tu.design.meets and tu.design.margins.phase_margin_deg >= c.phase_margin_deg


def test_tune_pid_command_writes_the_contract_keys(tmp_path):
    out = tmp_path / "pid.yaml"
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--baseline", EXAMPLE, "-o", out,
            "--report", tmp_path / "fig", "-q")
    assert p.returncode == 0, p.stderr
    d = yaml.safe_load(out.read_text())
    for k in ("kp", "ki", "kd", "rate_hz"):
        assert isinstance(d["pid"][k], float)
    for k in ("rise_time_s", "overshoot_pct", "settling_time_s", "peak_voltage_V", "index"):
        assert k in d["metrics"] and k in d["baseline"]
    for k in ("gain_margin_dB", "phase_margin_deg", "peak_sensitivity"):
        assert isinstance(d["margins"][k], float) and k in d["baseline"]["margins"]
        assert k in d["reference_design"]["margins"]
    assert d["margins"]["phase_margin_deg"] >= d["constraints"]["phase_margin_deg"] == 45.0
    assert d["constraints"]["met"] is True
    assert "steady_state_error_counts" in d["metrics"] and "within_tolerance" in d["metrics"]
    assert [r["plant"] for r in d["robustness"]][0] == "model" and all(r["holds"] for r in d["robustness"])
    assert d["baseline"]["model_vs_recorded"]["fit_pct"] > 99
    assert {f.name for f in (tmp_path / "fig").glob("*.png")} == {"tune-scenario.png", "tune-baseline-replay.png",
                                                             "tune-robustness.png", "tune-loop.png"}


def test_no_gains_meet_the_constraints_exit_1_naming_the_binding_one(tmp_path):
    """A 0.3 s dead time under a 5 Hz loop: no PID reaches 45 degrees with Ms <= 2 and the moves reached."""
    model = tmp_path / "model.yaml"
    doc = yaml.safe_load((CONFIGS / "example-model.yaml").read_text())
    doc["extensions"] = [{"name": "dead-time", "parameters": {"delay": 0.3}}]
    model.write_text(yaml.safe_dump(doc))
    cfg = tmp_path / "tune.yaml"
    cfg.write_text("controller: {rate_hz: 5}\n")
    out = tmp_path / "pid.yaml"
    p = run("tune-pid", "--model", model, "--config", cfg, "-o", out)
    assert p.returncode == 1, p.stderr
    assert "no PID gains meet the constraints at 5 Hz: the binding constraint is the" in p.stderr
    assert "phase margin" in p.stderr and "Ms" in p.stderr
    assert not out.exists()


def test_linearised_margins_match_python_control(tmp_path):
    """steerid's sampled loop (exact dead time, electrical lag) against python-control's (ZOH of the ODE,
    the dead time as a 9th-order Pade approximant), on reference plants."""
    pytest.importorskip("control")
    from pipeline import truth_margins
    from reference_sets import draw_plant
    from steerid.models.params import Extension, LoadParams, Model, MotorParams
    from steerid.tune.linear import analyse, linear_plant
    for effect, seed in (("dead-time", 1), ("inductance", 2), (None, 3)):
        plant = draw_plant(effect, seed)
        mt = plant["motor"]
        ext = ()
        if plant["delay"]:
            ext = (Extension("dead-time", {"delay": plant["delay"]}),)
        if "inductance" in plant["truth"]:
            ext = (Extension("inductance", {"inductance": plant["truth"]["inductance"]}),)
        model = Model(MotorParams(kt=mt["kt"], kg=mt["kg"], R=mt["R"], Jm=mt["Jm"], b=mt["b"], Tcf=mt["Tcf"]), 5.0,
                      LoadParams(*plant["load"]), ext)
        for gains in ((1.5, 1.0, 0.1), (3.0, 4.0, 0.5)):
            mine = analyse(linear_plant(model, 0.05), gains)
            ref = truth_margins(plant, gains, 0.05)
            assert mine.stable == ref["stable"]
            assert mine.phase_margin_deg == pytest.approx(ref["pm"], abs=0.05), (effect, gains)
            assert mine.gain_margin_dB == pytest.approx(ref["gm"], abs=0.05), (effect, gains)
            assert mine.peak_sensitivity == pytest.approx(ref["ms"], rel=1e-3), (effect, gains)


def test_the_reference_loop_and_steerids_loop_agree():
    """Two implementations of the rig's loop (tests/reference_effects.ref_closed_loop and steerid's compiled
    loop) on the same plant, controller, profile and encoder: within one encoder count over 16 s."""
    from reference_sets import CPR, ORIGINAL, PROFILE, draw_plant, run_loop
    from steerid.core.recording import Profile
    from steerid.models.params import Extension, LoadParams, Model, MotorParams
    plant = draw_plant("dead-time", 1)
    mt = plant["motor"]
    model = Model(MotorParams(kt=mt["kt"], kg=mt["kg"], R=mt["R"], Jm=mt["Jm"], b=mt["b"], Tcf=mt["Tcf"]), 5.0,
                  LoadParams(*plant["load"]), (Extension("dead-time", {"delay": plant["delay"]}),))
    targets = [(0.0, 0.0), (0.5, 30.0), (4.5, -30.0), (8.5, 10.0), (12.5, 0.0)]
    t, _, y, u = run_loop(plant, ORIGINAL, targets, 16.0, 0.005)
    E, delay = ext_params(model, False)
    res = simulate_closed_loop(E, Controller(*ORIGINAL, 20.0, Profile(*PROFILE)), t, np.array([a for a, _ in targets]),
                               np.array([b for _, b in targets]), 24.0, quantum=2 * np.pi / CPR, delay=delay)
    assert np.max(np.abs(res.position - y)) < 2 * np.pi / CPR
    assert np.max(np.abs(res.voltage - u)) < 0.05


def test_tune_pid_bad_input_exits_2(tmp_path):
    cfg = tmp_path / "tune.yaml"
    cfg.write_text("weights: {R: -1}\n")
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--config", cfg, "-o", tmp_path / "p.yaml")
    assert p.returncode == 2 and "weights" in p.stderr and "'R'" in p.stderr
    p = run("tune-pid", "--model", tmp_path / "none.yaml", "-o", tmp_path / "p.yaml")
    assert p.returncode == 2 and not (tmp_path / "p.yaml").exists()


# one plant per kind of effect and a clean one (the compliant chain below gets no controller); more seeds in
# benchmarks/tune_cases.py (docs/tune-pid.md)
TRUTH_CASES = ["dead-time", "current-limit", "inductance", "backlash", "stribeck", "asymmetric-friction",
               "asymmetric-viscous", "constant-load", "centering-spring", None]


@pytest.mark.slow
@pytest.mark.parametrize("effect", TRUTH_CASES)
def test_tuned_on_the_fitted_model_judged_on_the_truth(tmp_path_factory, effect):
    """fit-motor -> fit-load -> diagnose -> tune-pid --baseline SET on a whole reference set (one seed per
    effect), the tuned and the original controllers then run on the truth plant's own loop (the reference
    simulator, never the fitted model) on the recorded moves: issue 13's criteria (tests/pipeline.py)."""
    from pipeline import judge_tune, pipeline_once, run_tune
    tmp, res = pipeline_once(tmp_path_factory, effect, 1)
    assert not res["errors"], res["errors"]
    tuned = run_tune(tmp, res)
    verdict = judge_tune(res, tuned)
    assert all(ok for ok, _ in verdict.values()), "; ".join(f"{k} {'ok' if ok else 'FAIL'} ({m})"
                                                           for k, (ok, m) in verdict.items())


@pytest.mark.slow
def test_a_compliant_chain_at_20_hz_gets_no_controller_rather_than_a_failing_one(tmp_path_factory):
    """The compliance plant (a spring of 0.67 N m/rad): no PID at 20 Hz keeps Ms <= 2 with every move
    reached; tune-pid says so (exit 1, the binding constraint), and the original controller does not
    meet the constraints on the truth either."""
    from pipeline import pipeline_once, run_tune, truth_margins
    from reference_sets import ORIGINAL
    from steerid.errors import NoAnswerError
    tmp, res = pipeline_once(tmp_path_factory, "compliance", 1)
    with pytest.raises(NoAnswerError, match="the binding constraint is the"):
        run_tune(tmp, res)
    m = truth_margins(res["plant"], ORIGINAL, 0.05)
    assert m["pm"] < 45 or m["ms"] > 2
