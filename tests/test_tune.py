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
from support import CONFIGS, EXAMPLE
from support.commands import run


def banana(x):
    return 100 * (x[1] - x[0] ** 2) ** 2 + (1 - x[0]) ** 2


def test_nelder_mead_is_set_up_as_fminsearch():
    s = initial_simplex([2.0, 0.0, -4.0])
    assert np.allclose(s, [[2, 0, -4], [2.1, 0, -4], [2, 0.00025, -4], [2, 0, -4.2]])
    o = options([1.0, 2.0, 3.0])
    assert o["xatol"] == 1e-4 and o["fatol"] == 1e-4
    assert o["maxiter"] == 600 and o["maxfev"] == 600 and o["adaptive"] is False


def test_banana_as_published_by_mathworks():
    r = fminsearch(banana, [-1.9, 2.0])  # "Banana Function Minimization": 210 function evaluations
    assert r.nfev == 210 and r.nit == 114
    r = fminsearch(banana, [-1.2, 1.0])  # fminsearch reference page: fval = 8.1777e-10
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
    assert abs(s.rise_time - ref["RiseTime"]) <= 2 * dt  # python-control does not interpolate
    assert abs(s.settling_time - ref["SettlingTime"]) <= 2 * dt
    assert s.overshoot_pct == pytest.approx(ref["Overshoot"], rel=1e-3)


def _frictionless(T: float = 0.05):
    """The example without friction or current limit, and its ZOH discretisation (Ad, Bd) at period T, by hand."""
    from dataclasses import replace
    from scipy.linalg import expm
    from steerid.models.params import LoadParams

    model = replace(read_model(CONFIGS / "example-model.yaml"), extensions=())
    model = replace(model, motor=replace(model.motor, Tcf=0.0), load=LoadParams(0.05, 0.05, 0.0))
    J, b, _ = model.shaft()
    m = model.motor
    a, B = m.kt / m.R, b + m.kt * m.kg / m.R
    M = expm(np.block([[np.array([[0.0, 1.0], [0.0, -B / J]]), np.array([[0.0], [a / J]])], [np.zeros((1, 3))]]) * T)
    return model, M[:2, :2], M[:2, 2]


def test_closed_loop_matches_the_discrete_linear_recursion():
    """Without friction and clamp the loop is linear: x+ = Ad x + Bd u, u = PID(e) held (ZOH) -- by hand."""
    T = 0.05
    model, Ad, Bd = _frictionless(T)
    E, _ = ext_params(model, False)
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


def test_the_forms_setpoint_weight_measured_derivative_and_friction_compensation_by_hand():
    """The tuning loop's other forms against the same hand recursion: u = kp (b r - y) + ki sum(e T)
    - kd (y - y_prev) / T + uf sign(e) while |e| > deadband."""
    from steerid.tune.scenario import Form, Pid, run_scenario

    T = 0.05
    model, Ad, Bd = _frictionless(T)
    kp, ki, kd, bw, uf, band, r = 1.2, 0.4, 0.08, 0.6, 0.3, 0.05, 3.0
    x, integ, y_prev, ys = np.zeros(2), 0.0, 0.0, []
    for _ in range(61):
        y = x[0]
        e = r - y
        integ += e * T
        u = kp * (bw * r - y) + ki * integ - kd * (y - y_prev) / T + (uf * np.sign(e) if abs(e) > band else 0.0)
        y_prev = y
        ys.append(y)
        x = Ad @ x + Bd * u
    form = Form(derivative="measurement", setpoint_weight=None, friction_compensation_V=None, deadband_rad=band)
    sc = Scenario(targets=((0.0, r),), duration=3.0, start=0.0, v_limit=1e6, form=form)
    o = run_scenario(model, Pid(kp, ki, kd, bw, uf), sc, log_per_tick=1)
    assert np.max(np.abs(o.y - np.array(ys))) < 1e-9 * r
    assert form.free == ("setpoint_weight", "friction_compensation_V")
    assert form.settings((kp, ki, kd, 1.7, -uf)) == Pid(kp, ki, kd, 1.0, uf)  # b clipped to 1, |uf|


def test_diverging_gains_get_a_finite_penalty():
    from dataclasses import replace

    model = replace(read_model(CONFIGS / "example-model.yaml"), extensions=())  # no current limit: truly unstable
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
    base, base_margins = tu.baseline.metrics, tu.baseline.margins
    assert sc.targets[1:] == ((0.5, 30.0), (4.5, -30.0), (8.5, 10.0), (12.5, 0.0))  # the recorded moves
    m = tu.margins
    assert m.stable and m.gain_margin_dB >= c.gain_margin_dB and m.phase_margin_deg >= c.phase_margin_deg
    assert m.peak_sensitivity <= c.peak_sensitivity
    assert base_margins.phase_margin_deg < c.phase_margin_deg  # the original misses them (24.9 deg) ...
    assert any("original controller misses the margins" in n for n in tu.notes)
    assert tu.metrics.overshoot_pct <= c.max_overshoot_pct < base.overshoot_pct  # ... and overshoots 44 %
    assert tu.metrics.steady_state_error < base.steady_state_error
    assert tu.metrics.peak_voltage_V <= 24.0
    assert all(q.stable for q in tu.plants) and len(tu.plants) == 7  # model, 4 perturbed, base model, +1 sample
    assert tu.design.meets and tu.design.margins.phase_margin_deg >= c.phase_margin_deg
    # a textbook PID cannot finish the recorded moves against 3.3 V of Coulomb friction within their holds
    # (0.24 rad left on the model, 0.52 rad on a plant without the current limit; the tolerance is 3 counts):
    # the best gains are answered, said not to reach it, with the friction and the error named
    assert not tu.within_tolerance and tu.metrics.steady_state_error > tu.tolerance_rad
    note = next(n for n in tu.notes if "steady-state tolerance" in n)
    assert "Coulomb friction of 3.33 V" in note and "counts" in note and "within_tolerance: false" in note
    assert any("saturates the drive" in n for n in tu.notes)  # 60 rad steps: the clamp is named
    assert tu.metrics.saturated_s > 0 and tu.metrics.peak_demand_V > 24.0


@pytest.mark.slow
def test_tune_pid_command_writes_the_contract_keys(tmp_path):
    out = tmp_path / "pid.yaml"
    p = run(
        "tune-pid",
        "--model",
        CONFIGS / "example-model.yaml",
        "--baseline",
        EXAMPLE,
        "-o",
        out,
        "--report",
        tmp_path / "fig",
    )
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
    rob = d["robustness"]
    assert [r["plant"] for r in rob][0] == "model" and all(r["stable"] for r in rob)
    assert all(r["meets_constraints"] == (r["margins_met"] and r["within_tolerance"]) for r in rob)
    assert d["metrics"]["within_tolerance"] is False and d["constraints"]["tolerance_met"] is False
    assert d["saturation"]["saturates"] is True and d["saturation"]["peak_demand_V"] > 24.0
    assert d["pid"]["derivative"] == "error" and d["pid"]["setpoint_weight"] == 1.0
    # the summary says what pid.yaml says: no "inf", the tolerance missed, stable and meets apart
    assert " inf " not in p.stdout and "NOT within the tolerance" in p.stdout
    assert "stable on 7/7 plants, meets the constraints" in p.stdout
    assert "steady-state tolerance" in p.stderr and "saturates the drive" in p.stderr
    assert d["baseline"]["model_vs_recorded"]["fit_pct"] > 99
    assert {f.name for f in (tmp_path / "fig").glob("*.png")} == {
        "tune-scenario.png",
        "tune-baseline-replay.png",
        "tune-robustness.png",
        "tune-loop.png",
        "tune-forms.png",  # (the rig's form misses its tolerance: the best form beside it)
    }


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


def test_a_hard_tolerance_refuses_what_a_soft_one_warns_about(tmp_path):
    """tune.yaml's tolerance_hard: the example's textbook PID leaves 0.24 rad: exit 1, the friction named."""
    cfg = tmp_path / "tune.yaml"
    cfg.write_text("constraints: {tolerance_hard: true}\n")
    out = tmp_path / "pid.yaml"
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--baseline", EXAMPLE, "--config", cfg, "-o", out)
    assert p.returncode == 1, p.stderr
    assert "no PID gains reach the steady-state tolerance" in p.stderr and "Coulomb friction" in p.stderr
    assert not out.exists()
    cfg.write_text("constraints: {tolerance_hard: 1}\n")
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--config", cfg, "-o", out)
    assert p.returncode == 2 and "tolerance_hard" in p.stderr


def test_a_rig_that_allows_it_gets_friction_compensation_and_no_derivative_kick(example_tuning, tmp_path):
    """Declared in tune.yaml (derivative of the measurement, friction compensation tuned): on the example the
    moves end within a few counts on the model (1-5 seen, 9 allowed, against 0.24 rad = 160 counts for the textbook
    PID; the 3-count tolerance on every perturbed plant too is out of reach in the recorded holds, and
    pid.yaml says so), and the demand is the proportional term's, not the derivative kick of a 60 rad
    step (1,060 V)."""
    plain, _ = example_tuning
    cfg = tmp_path / "tune.yaml"
    cfg.write_text("controller: {derivative: measurement, friction_compensation_V: auto}\n")
    out = tmp_path / "pid.yaml"
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--baseline", EXAMPLE, "--config", cfg, "-o", out)
    assert p.returncode == 0, p.stderr
    d = yaml.safe_load(out.read_text())
    pid, mt = d["pid"], d["metrics"]
    assert pid["derivative"] == "measurement" and 1.0 < pid["friction_compensation_V"] < 3.33  # below break-away
    assert pid["deadband_rad"] == pytest.approx(mt["steady_state_tolerance_rad"])
    assert mt["steady_state_error_rad"] <= 3.0 * mt["steady_state_tolerance_rad"]
    assert mt["steady_state_error_rad"] < 0.05 * plain.metrics.steady_state_error
    assert mt["within_tolerance"] == all(r["within_tolerance"] for r in d["robustness"])
    assert mt["peak_demand_V"] < 0.3 * plain.metrics.peak_demand_V
    assert d["margins"]["phase_margin_deg"] >= 45.0 and mt["overshoot_pct"] <= 20.0


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5, 6])
@pytest.mark.slow
def test_a_current_limited_rigid_plant_at_20_hz_is_tuned_not_refused(seed):
    """The refusal of a 4.8 A current-limited rig (every figure in its message met its bound) came from a
    final-error test the message did not name and a 'still following' test that took a slow last move for a
    diverging loop; plants with current limits of 3.3-4.9 A are now tuned, with the margins met."""
    from support.reference_sets import draw_plant
    from steerid.models.params import Extension, LoadParams, Model, MotorParams

    plant = draw_plant("current-limit", seed)
    mt = plant["motor"]
    model = Model(
        MotorParams(kt=mt["kt"], kg=mt["kg"], R=mt["R"], Jm=mt["Jm"], b=mt["b"], Tcf=mt["Tcf"]),
        5.0,
        LoadParams(*plant["load"]),
        (Extension("current-limit", {"current_limit": plant["truth"]["current_limit"]}),),
    )
    assert 3.0 <= plant["truth"]["current_limit"] <= 6.0
    tu = tune(model, Scenario())
    c = tu.constraints
    assert tu.margins.stable and tu.margins.phase_margin_deg >= c.phase_margin_deg * (1 - 5e-3)
    assert tu.margins.gain_margin_dB >= c.gain_margin_dB and tu.margins.peak_sensitivity <= c.peak_sensitivity
    assert tu.metrics.overshoot_pct <= c.max_overshoot_pct * (1 + 5e-3) and tu.response.stable
    if tu.metrics.overshoot_pct > c.max_overshoot_pct:  # on the boundary: said so
        assert any("within 0.5 %: accepted" in n for n in tu.notes)


@pytest.mark.scorecard
def test_plants_with_a_feasible_simc_design_are_never_refused():
    """A sweep of simple plants (inertia, friction, dead time): wherever the SIMC design itself meets every
    hard constraint, a feasible PID is known to exist, and tune-pid answers one at least as good."""
    from dataclasses import replace as dc_replace
    from steerid.models.params import Extension, LoadParams
    from steerid.tune.search import Constraints, Problem, auto_R

    base = dc_replace(read_model(CONFIGS / "example-model.yaml"), extensions=())
    known = 0
    for J, b, Tc, delay in (
        (0.02, 0.02, 0.1, 0.0),
        (0.05, 0.05, 0.4, 0.0),
        (0.1, 0.02, 0.2, 0.01),
        (0.05, 0.1, 0.0, 0.02),
        (0.2, 0.05, 0.3, 0.0),
        (0.03, 0.01, 0.05, 0.03),
    ):
        model = dc_replace(
            base, load=LoadParams(J, b, Tc), extensions=(Extension("dead-time", {"delay": delay}),) if delay else ()
        )
        sc = dc_replace(Scenario(), R=auto_R(Scenario()))
        prob = Problem(model, sc, Constraints())
        tu = tune(model, Scenario())  # never NoAnswerError
        from steerid.tune.design import simc

        d = simc(model, prob.cases[0].linear, 0.0, (6.0, 45.0, 2.0))
        if prob.check(d.gains, full=True).hard == 0:
            known += 1
            assert tu.metrics.index <= prob.check(d.gains).index * (1 + 1e-9) or not tu.within_tolerance
    assert known >= 3


@pytest.mark.slow
def test_linearised_margins_match_python_control(tmp_path):
    """steerid's sampled loop (exact dead time, electrical lag) against python-control's (ZOH of the ODE,
    the dead time as a 9th-order Pade approximant), on reference plants."""
    pytest.importorskip("control")
    from support.pipeline import truth_margins
    from support.reference_sets import draw_plant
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
        model = Model(
            MotorParams(kt=mt["kt"], kg=mt["kg"], R=mt["R"], Jm=mt["Jm"], b=mt["b"], Tcf=mt["Tcf"]),
            5.0,
            LoadParams(*plant["load"]),
            ext,
        )
        for gains in ((1.5, 1.0, 0.1), (3.0, 4.0, 0.5)):
            mine = analyse(linear_plant(model, 0.05), gains)
            ref = truth_margins(plant, gains, 0.05)
            assert mine.stable == ref["stable"]
            assert mine.phase_margin_deg == pytest.approx(ref["pm"], abs=0.05), (effect, gains)
            assert mine.gain_margin_dB == pytest.approx(ref["gm"], abs=0.05), (effect, gains)
            assert mine.peak_sensitivity == pytest.approx(ref["ms"], rel=1e-3), (effect, gains)


@pytest.mark.slow
def test_the_reference_loop_and_steerids_loop_agree():
    """Two implementations of the rig's loop (tests/reference_effects.ref_closed_loop and steerid's compiled
    loop) on the same plant, controller, profile and encoder: within one encoder count over 16 s."""
    from support.reference_sets import CPR, ORIGINAL, PROFILE, draw_plant, run_loop
    from steerid.core.recording import Profile
    from steerid.models.params import Extension, LoadParams, Model, MotorParams

    plant = draw_plant("dead-time", 1)
    mt = plant["motor"]
    model = Model(
        MotorParams(kt=mt["kt"], kg=mt["kg"], R=mt["R"], Jm=mt["Jm"], b=mt["b"], Tcf=mt["Tcf"]),
        5.0,
        LoadParams(*plant["load"]),
        (Extension("dead-time", {"delay": plant["delay"]}),),
    )
    targets = [(0.0, 0.0), (0.5, 30.0), (4.5, -30.0), (8.5, 10.0), (12.5, 0.0)]
    t, _, y, u = run_loop(plant, ORIGINAL, targets, 16.0, 0.005)
    E, delay = ext_params(model, False)
    res = simulate_closed_loop(
        E,
        Controller(*ORIGINAL, 20.0, Profile(*PROFILE)),
        t,
        np.array([a for a, _ in targets]),
        np.array([b for _, b in targets]),
        24.0,
        quantum=2 * np.pi / CPR,
        delay=delay,
    )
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
TRUTH_CASES = [
    "dead-time",
    "current-limit",
    "inductance",
    "backlash",
    "stribeck",
    "asymmetric-friction",
    "asymmetric-viscous",
    "constant-load",
    "centering-spring",
    None,
]


@pytest.mark.slow
@pytest.mark.parametrize("effect", TRUTH_CASES)
@pytest.mark.scorecard
def test_tuned_on_the_fitted_model_judged_on_the_truth(tmp_path_factory, effect):
    """fit-motor -> fit-load -> diagnose -> tune-pid --baseline SET on a whole reference set (one seed per
    effect), the tuned and the original controllers then run on the truth plant's own loop (the reference
    simulator, never the fitted model) on the recorded moves: the tuning criteria (tests/support/pipeline.py)."""
    from support.pipeline import judge_tune, pipeline_once, run_tune

    tmp, res = pipeline_once(tmp_path_factory, effect, 1)
    assert not res["errors"], res["errors"]
    tuned = run_tune(tmp, res)
    verdict = judge_tune(res, tuned)
    assert all(ok for ok, _ in verdict.values()), "; ".join(
        f"{k} {'ok' if ok else 'FAIL'} ({m})" for k, (ok, m) in verdict.items()
    )


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_compliant_chain_at_20_hz_gets_the_best_slow_loop_with_its_shortfall_named(tmp_path_factory):
    """The compliance plant (a spring of 0.67 N m/rad): at 20 Hz the margins allow only a slow loop, which
    cannot finish the moves in their holds. That is not infeasible: tune-pid answers the best such loop
    (exit 0) with within_tolerance false and the error it leaves named, and the truth bears both out: the
    loop is stable with its margins on the truth's own linearisation, and it leaves errors of the size
    pid.yaml says for the model (within a factor 2), outside the tolerance."""
    from support.pipeline import pipeline_once, run_tune, truth_runs

    tmp, res = pipeline_once(tmp_path_factory, "compliance", 1)
    tuned = run_tune(tmp, res)
    pid = tuned["pid"]
    assert pid["metrics"]["within_tolerance"] is False
    r = truth_runs(res, tuned)
    m = r["margins"]
    assert m["stable"] and m["pm"] >= 45 - 3 and m["ms"] <= 2 + 0.1
    on_model = pid["metrics"]["steady_state_error_rad"]
    worst_truth = float(r["tuned"]["finals"].max())
    assert worst_truth > pid["metrics"]["steady_state_tolerance_rad"]
    assert 0.5 * on_model <= worst_truth <= 2.0 * on_model, (on_model, worst_truth)
