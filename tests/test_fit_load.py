"""fit-load recovers generating loads (example, random rigs, an effort-driven axis) and the
published EMPS parameters; the data of the random cases come from the independent reference."""

from dataclasses import replace

import numpy as np
import pytest

from steerid.load.fit import fit_load
from steerid.motor.fit import fit_motor
from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from support import CONFIGS, EMPS, EXAMPLE
from support.motors import random_motor
from support.rigs import effort_axis, random_rig, rig_set

TOL = np.array([0.10, 0.25, 0.10])  # J, b, Tc


def _errors(res, truth):
    return (res.result.x - truth) / truth


def _motor_from_fit(mf):
    """The model fit-motor hands on (its constants, its detected drive limit) and the std."""
    from steerid.models.params import Extension, Model

    exts = (Extension("current-limit", {"current_limit": mf.current_limit}),) if mf.current_limit else ()
    return Model(mf.motor, extensions=exts), dict(mf.std)


@pytest.fixture(scope="module")
def example_fit():
    rset = read_set(EXAMPLE)
    motor, std = _motor_from_fit(fit_motor(rset))
    return fit_load(rset, motor, std)


@pytest.mark.slow
def test_example_recovers_the_generating_load(example_fit):
    truth = read_model(CONFIGS / "example-model.yaml")
    tr = np.array([truth.load.J, truth.load.b, truth.load.Tc])
    err = _errors(example_fit, tr)
    assert np.all(np.abs(err) < TOL), err
    assert np.all(np.abs(err) < 0.01), err  # what it actually achieves: within 1 %
    # honest standard errors: they carry the motor constants' uncertainty, so the truth is inside 4 sigma
    assert np.all(np.abs(example_fit.result.x - tr) < 4 * example_fit.result.std)
    # the data's own share (the restored voltage levels counted as errors in variables) is a real part of it,
    # of the order of the leave-one-out spread (a white-residual std was 10-50x below that)
    assert np.all(example_fit.data.std <= example_fit.result.std)
    jk = example_fit.jackknife_std
    assert np.all((example_fit.data.std > jk / 3) & (example_fit.data.std < 3 * jk)), (example_fit.data.std, jk)


@pytest.mark.slow
def test_example_quality_holdout_and_validation(example_fit):
    q = {x.id: x for x in example_fit.quality}
    fitted = [x for x in example_fit.quality if x.role == "fit"]
    assert len(fitted) == 7 and example_fit.holdout == "leave-one-experiment-out"
    for x in fitted:
        assert x.fit_pct > 99.0 and x.heldout_fit_pct is not None and x.heldout_fit_pct > 99.0
        assert x.heldout_rms >= 0.9 * x.rms  # held-out error is not better than in-sample
    # the closed-loop log is replayed with its own controller, not fitted
    assert q["closed-loop"].role == "validation" and q["closed-loop"].fit_pct > 99.0
    assert example_fit.jackknife_std is not None


@pytest.mark.slow
def test_loaded_breakaway_starts_and_checks_tc(example_fit):
    truth = read_model(CONFIGS / "example-model.yaml").load.Tc
    (b,) = example_fit.breakaways
    assert example_fit.tc_start == "loaded-breakaway"
    assert b.Tc == pytest.approx(truth, rel=0.02)
    assert not [w for w in example_fit.warnings if "break-away" in w]


@pytest.mark.parametrize("seed", [201] + [pytest.param(s, marks=pytest.mark.slow) for s in range(202, 211)])
def test_random_rigs_through_fit_motor(tmp_path, seed):
    """Bare-motor experiments -> fit-motor -> motor constants; loaded steps from the reference -> fit-load."""
    model, vr = random_rig(seed)
    _, plan = random_motor(seed)
    write_set(simulate_plan(model.without_load(), plan), tmp_path / "motor")
    motor, std = _motor_from_fit(fit_motor(read_set(tmp_path / "motor")))
    write_set(rig_set(model, vr, seed), tmp_path / "loaded")
    res = fit_load(read_set(tmp_path / "loaded"), motor, std)
    tr = np.array([model.load.J, model.load.b, model.load.Tc])
    err = _errors(res, tr)
    assert np.all(np.abs(err) < TOL), f"seed {seed}: errors {np.round(err * 100, 2)} %"
    assert np.all(np.abs(res.result.x - tr) < 5 * res.result.std + 0.002 * tr), (
        f"seed {seed}: std {res.result.std} does not cover the error {res.result.x - tr}"
    )


@pytest.mark.parametrize("seed", [1, pytest.param(2, marks=pytest.mark.slow), pytest.param(4, marks=pytest.mark.slow)])
def test_effort_axis_multiple_shooting(tmp_path, seed):
    truth, sim = effort_axis(seed)
    write_set(sim, tmp_path / "set")
    res = fit_load(read_set(tmp_path / "set"))
    assert res.effort and res.model.motor is None and res.window_s is not None
    err = _errors(res, np.array(truth))
    assert np.all(np.abs(err) < 0.02), err
    assert all(q.heldout_fit_pct > 99.0 for q in res.quality)


def test_closed_loop_only_is_fitted_by_multiple_shooting():
    rset = read_set(EXAMPLE)
    only = replace(rset, recordings=tuple(r for r in rset.recordings if r.kind == "closed-loop"))
    truth = read_model(CONFIGS / "example-model.yaml")
    res = fit_load(only, truth.without_load())
    assert res.window_s is not None and any("closed-loop" in n for n in res.notes)
    err = _errors(res, np.array([truth.load.J, truth.load.b, truth.load.Tc]))
    assert np.all(np.abs(err) < TOL), err


def test_emps_recovers_the_published_parameters():
    """Real data: fit on the estimation file, the pulses file held out (EMPS, PROVENANCE.md)."""
    res = fit_load(read_set(EMPS), holdout=("validation-pulses",))
    published = np.array([95.1089, 203.5034, 20.3935])
    err = _errors(res, published)
    assert np.all(np.abs(err) < np.array([0.02, 0.05, 0.05])), err
    # the IDIM-LS start is the benchmark's own method: within 1 %
    assert np.all(np.abs(res.start.x / published - 1) < 0.01), res.start.x
    q = {x.id: x for x in res.quality}
    assert q["validation-pulses"].role == "held-out"
    # predicting the unseen file is as good as fitting the seen one (windows from the logged states)
    assert q["validation-pulses"].rms < 1.2 * q["estimation"].rms
    assert res.model.axis == "linear" and res.model.motor is None


@pytest.mark.parametrize("which", ["example", "emps"])
@pytest.mark.slow
def test_one_step_leave_out_refits_agree_with_real_refits(which, monkeypatch):
    """fit-load's leave-one-experiment-out refits each training set by one Gauss-Newton step from the full
    fit; against real refits (scipy to convergence from the full fit) the parameters agree within 2 % (1.3 %
    on EMPS, where the training set is one of two experiments) and the held-out RMS within 0.5 %."""
    import steerid.load.fit as lf
    from steerid.core.oe import fit_oe, predict
    from steerid.core.shots import pack

    seen = {}

    def spy(plant, data, shots, oe, lb, refit=None):
        seen.update(plant=plant, data=data, shots=shots, oe=oe, lb=lb)
        return orig(plant, data, shots, oe, lb, refit)

    orig = lf._holdout
    monkeypatch.setattr(lf, "_holdout", spy)
    if which == "example":
        fit_load(read_set(EXAMPLE), read_model(CONFIGS / "example-model.yaml"))
    else:
        fit_load(read_set(EMPS))
    plant, oe, shots = seen["plant"], seen["oe"], seen["shots"]
    for d in seen["data"]:
        test = [s for s in shots if s.exp == d.id]
        one = oe.without(test)
        assert one is not None, d.id
        real = fit_oe(
            plant, pack([s for s in shots if s.exp != d.id]), oe.result.x, seen["lb"], [np.inf] * 3, lf.NAMES
        ).result.x
        np.testing.assert_allclose(one, real, rtol=0.02, err_msg=d.id)
        tp = pack(test)
        rms = [float(np.sqrt(np.mean((predict(plant, tp, x)[0] - tp.y)[tp.fitted] ** 2))) for x in (one, real)]
        assert rms[0] == pytest.approx(rms[1], rel=0.005), d.id


def test_a_loaded_breakaway_that_never_turned_is_left_out_with_a_warning(tmp_path):
    """An unbalanced load (gravity seed 3 of the scorecard) holds the shaft through the whole break-away ramp:
    fit-load names the experiment and the current it reached, leaves it out of the Coulomb start and fits the rest,
    where it used to exit 1."""
    import pandas as pd
    from support import subset

    rs_dir = subset(EXAMPLE, tmp_path / "set", ("ol-04V", "ol-12V", "ol-20V", "loaded-breakaway"))
    f = rs_dir / "loaded" / "loaded-breakaway.csv"
    df = pd.read_csv(f)
    df["position_counts"] = df["position_counts"].iloc[0]
    df.to_csv(f, index=False)
    res = fit_load(read_set(rs_dir), motor=read_model(CONFIGS / "example-model.yaml"))
    assert any("'loaded-breakaway'" in w and "never turned" in w and "left out" in w for w in res.warnings)
    assert res.breakaways == () and res.tc_start == "IDIM-LS"
    truth = read_model(CONFIGS / "example-model.yaml").load
    assert res.model.load.J == pytest.approx(truth.J, rel=0.15)


@pytest.mark.slow
def test_a_base_model_that_lacks_an_effect_shows_the_jackknife_beside_its_std(example_fit, tmp_path):
    """Twelve effort logs of a rig with friction per direction, fitted with the base model (one Coulomb
    friction): the data's std says J to 0.1 %, the experiments left out one at a time move it 16x further; the
    summary shows that spread beside the std and says what it means. The example (the right model) does not."""
    from support.effort_logs import effort_logs

    res = fit_load(read_set(effort_logs(tmp_path / "logs", 12, seed=12, steps=5, step_s=2.0)))
    assert np.all(res.jackknife_std > 3 * res.data.std)
    text = res.summary()
    assert text.count("jackknife") >= 3 and "disagree beyond their noise" in text
    assert "jackknife" not in example_fit.summary()
