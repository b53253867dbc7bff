"""fit-motor recovers the generating model: on the shipped example and on random motors."""

import numpy as np
import pytest

from steerid.motor.fit import fit_motor
from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from support import CONFIGS, EXAMPLE
from support.motors import random_motor

TIGHT = ("K", "kg", "kt", "tau", "Jm")  # within 5 %
LOOSE = ("b", "Tcf")  # within 20 %


def _compare(fitted, truth):
    errs = {}
    for k in TIGHT + LOOSE:
        errs[k] = (getattr(fitted, k) - getattr(truth, k)) / getattr(truth, k)
    return errs


def _assert_recovered(res, truth, label):
    errs = _compare(res.motor, truth)
    bad = {k: f"{e * 100:+.1f} %" for k, e in errs.items() if abs(e) > (0.05 if k in TIGHT else 0.20)}
    assert not bad, f"{label}: outside tolerance: {bad}"


def test_example_set_recovers_generating_model(example_motor_fit):
    truth = read_model(CONFIGS / "example-model.yaml")
    res = example_motor_fit
    _assert_recovered(res, truth.motor, "example")
    # the drive's 5 A limit is found and modelled
    assert res.current_limit == pytest.approx(truth.extension("current-limit").parameters["current_limit"], rel=0.05)
    assert all(c.passed for c in res.checks), [c.message for c in res.checks if not c.passed]
    # the standard errors are honest: the true value lies within 5 sigma
    for k in TIGHT + LOOSE:
        est, sd = getattr(res.motor, k), res.std[k]
        assert abs(est - getattr(truth.motor, k)) < 5 * sd + 1e-3 * abs(est), k


@pytest.mark.parametrize("seed", [101] + [pytest.param(s, marks=pytest.mark.slow) for s in range(102, 111)])
def test_random_motors(tmp_path, seed):
    model, plan = random_motor(seed)
    write_set(simulate_plan(model, plan), tmp_path / "set")
    res = fit_motor(read_set(tmp_path / "set"))
    _assert_recovered(res, model.motor, f"seed {seed}")
    lim = model.extension("current-limit")
    affected = (
        lim is not None
        and max(plan["experiments"][-1]["voltages_V"]) / model.motor.R > 1.15 * lim.parameters["current_limit"]
    )
    if affected:
        assert res.current_limit == pytest.approx(lim.parameters["current_limit"], rel=0.1)
    if lim is None:
        assert res.current_limit is None, "a current limit was reported where there is none"


@pytest.mark.slow
def test_without_current_limit_modelling_the_high_steps_bias_tau():
    """Why the limit matters: ignoring it inflates tau on the example's high-voltage steps."""
    truth = read_model(CONFIGS / "example-model.yaml").motor
    rset = read_set(EXAMPLE)
    naive = fit_motor(rset, model_limit=False)
    good = fit_motor(rset)
    Vs = np.array([s.V for s in naive.steps.steps])
    top = Vs > 19
    assert np.all(naive.steps.tau[top] > 1.1 * truth.tau)  # +12 %: the ramp reads as lag
    assert np.all(np.abs(good.steps.tau[top] / truth.tau - 1) < 0.01)
    assert np.all(naive.steps.rms[top] > 3 * good.steps.rms[top])  # and the fit is visibly wrong


@pytest.mark.slow
def test_every_speed_sweep_counts(tmp_path):
    """A set with two speed-vs-voltage experiments (the old sweep and a new one): both enter one line (the
    second was silently dropped before), so K is known about sqrt(2) better than from either alone and the
    figure shows every point; the note names both."""
    import yaml

    model = read_model(CONFIGS / "example-model.yaml")
    plan = yaml.safe_load((CONFIGS / "example-plan.yaml").read_text())
    motor_kinds = [
        e
        for e in plan["experiments"]
        if e["kind"] in ("speed-vs-voltage", "generator", "torque-arm", "breakaway", "motor-step")
    ]
    sweep2 = dict(motor_kinds[0], id="speed-sweep-2")
    one = dict(plan, experiments=motor_kinds)
    two = dict(plan, experiments=motor_kinds + [sweep2])
    write_set(simulate_plan(model, one), tmp_path / "one")
    write_set(simulate_plan(model, two), tmp_path / "two")
    r1, r2 = fit_motor(read_set(tmp_path / "one")), fit_motor(read_set(tmp_path / "two"))
    n = len(motor_kinds[0]["voltages_V"])
    assert r1.speed.x.size == n and r2.speed.x.size == 2 * n and r2.speed.id == "speed-sweep+speed-sweep-2"
    assert any("speed-sweep, speed-sweep-2" in note for note in r2.notes)
    assert r2.std["K"] == pytest.approx(r1.std["K"] / np.sqrt(2), rel=0.35)
    assert abs(r2.motor.K - model.motor.K) < 4 * r2.std["K"]


@pytest.mark.parametrize(
    "tau, taue",
    [
        (0.05, 0.002),  # real eigenvalues, far apart
        (0.02, 0.02),  # complex pair (an underdamped current-speed loop)
        (0.05, 0.05 / (1.75 + 3**0.5)),
    ],
)  # a repeated root (the nudge)
def test_the_electrical_lag_step_is_the_ode_solution(tau, taue):
    """step_position_lag's closed form (eigenvalues in closed form) against solve_ivp of the same two ODEs,
    from rest: the current rises alone (the shaft held by friction) until K j = K V - w_ss, then both move."""
    from scipy.integrate import solve_ivp
    from steerid.motor.step_response import step_position_lag

    K, kg, V, td = 25.0, 0.03, -6.0, 0.004
    wss = 0.8 * K * abs(V)
    t = np.linspace(0.0, 0.4, 801)

    def rhs(_, y):  # y = (theta, w, j), for V > 0; the sign applied at the end
        th, w, j = y
        moving = K * j > K * abs(V) - wss or w > 0
        dw = (K * j - (1 - K * kg) * w - (K * abs(V) - wss)) / tau if moving else 0.0
        return [w, dw, (abs(V) - j - kg * w) / taue]

    ref = solve_ivp(
        rhs, (td, t[-1]), [0.0, 0.0, 0.0], t_eval=t[t >= td], method="LSODA", rtol=1e-10, atol=1e-12, max_step=1e-4
    )
    theta, w = step_position_lag(t, V, tau, wss, td, K, kg, taue)
    moved = t >= td
    assert np.all(theta[~moved] == 0.0)
    np.testing.assert_allclose(theta[moved], -ref.y[0], atol=1e-6 * np.ptp(ref.y[0]))
    np.testing.assert_allclose(w[moved], -ref.y[1], atol=1e-5 * np.ptp(ref.y[1]))


@pytest.mark.parametrize(
    "cpr, volts, level_tau",
    [
        (256, 4.0, 1.5),  # a coarse encoder
        (4096, 2.0, 1.5),
    ],
)  # a fine one, a slow short step
@pytest.mark.scorecard
def test_a_floored_encoders_steps_give_tau_without_bias_and_an_honest_std(tmp_path, cpr, volts, level_tau):
    """Forty steps of the reference motor (its own simulator), each from rest at a random place inside a
    count, the encoder floored: tau's mean within 0.4 % of the truth and each step's std as large as the
    steps' scatter (0.75-1.35 of it). The plain position fit (the counts taken for the position, before the
    count refit) read tau 0.75 % low at 256 counts with 2.3 times the scatter, and at 4096 counts its own std
    was 0.29 of the scatter."""
    from steerid.core.simexp import SimSet
    from support.reference_sets import motor_step, whole_set

    sim, plant = whole_set(None, 3)
    tau = plant["motor"]["tau"]
    rng = np.random.default_rng(5)
    q = 2 * np.pi / cpr
    steps = tuple(
        motor_step(plant, volts, level_tau * tau + 0.05, f"s{i}", rng, cpr=cpr, theta0=float(rng.uniform(0, q)))
        for i in range(40)
    )
    keep = tuple(e for e in sim.experiments if e.kind in ("speed-vs-voltage", "torque-arm"))
    rset = read_set(write_set(SimSet(sim.name, dict(sim.rig, encoder_counts_per_rev=cpr), keep + steps), tmp_path))
    res = fit_motor(rset)
    taus = res.steps.tau
    scatter = np.std(taus, ddof=1)
    assert abs(np.mean(taus) / tau - 1) < 0.004
    assert 0.75 < np.sqrt(np.mean(res.steps.tau_std**2)) / scatter < 1.35
    assert res.motor.tau == pytest.approx(tau, rel=0.004)
