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
from steerid.core.tune import Scenario, simulate, tune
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
    model = read_model(CONFIGS / "example-model.yaml")
    sc = Scenario(quantum=2 * math.pi / 4096, v_limit=24.0)
    return tune(model, sc, x0=(1.5, 1.0, 0.1), baseline=Controller(1.5, 1.0, 0.1, 20.0))


def test_tuned_gains_beat_the_original_controller(example_tuning):
    tu = example_tuning
    _, base, _ = tu.baseline
    assert tu.metrics.rise_time_s < base.rise_time_s
    assert tu.metrics.peak_voltage_V <= 24.0
    assert tu.response.peak_demand <= 1.01 * 24.0            # R found so that the loop does not saturate
    assert tu.metrics.index < base.index
    assert all(ok for _, _, ok in tu.robustness) and len(tu.robustness) == 5   # 4 perturbed + without the limit
    assert tu.margins["gain_margin_dB"] > 6 and tu.margins["phase_margin_deg"] > 20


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
    assert d["baseline"]["model_vs_recorded"]["fit_pct"] > 99
    assert {f.name for f in (tmp_path / "fig").iterdir()} == {"tune-scenario.png", "tune-baseline-replay.png",
                                                             "tune-robustness.png"}


def test_tune_pid_bad_input_exits_2(tmp_path):
    cfg = tmp_path / "tune.yaml"
    cfg.write_text("weights: {R: -1}\n")
    p = run("tune-pid", "--model", CONFIGS / "example-model.yaml", "--config", cfg, "-o", tmp_path / "p.yaml")
    assert p.returncode == 2 and "weights" in p.stderr and "'R'" in p.stderr
    p = run("tune-pid", "--model", tmp_path / "none.yaml", "-o", tmp_path / "p.yaml")
    assert p.returncode == 2 and not (tmp_path / "p.yaml").exists()
