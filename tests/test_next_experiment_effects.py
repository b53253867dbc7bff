"""next-experiment for a diagnosis's found effects, checked, not promised: a position-dependent effect (gravity, a
centering spring) hidden in a reference plant, a short set, the effect fitted to it with the load terms (as
diagnose's final fit does); the plan run on the reference plant (tests/support/reference_effects.py, no steerid
code), the effect refitted on the set with the new experiments, and the std that fit reports compared with the one
predicted (docs/next-experiment.md)."""

import math
import warnings

import numpy as np
import pytest

from steerid import effects
from steerid.core.load_data import breakaway_data, select
from steerid.models.params import Extension, LoadParams, Model
from steerid.nextexp.document import plan_doc
from steerid.nextexp.search import next_experiment
from steerid.simulation.plan import simulate_plan
from support.found_effect import found_effect_fit
from support.open_loop import ramp as _ramp, step as _step
from support.reference_sets import N, draw_plant, motor_of, read_written

# a short set: pulses of one level both ways from one place in the steering range
SET = {
    "ol-a": [[0, 0.2], [8, 0.25], [0, 0.4], [-8, 0.25], [0, 0.4]],
    "ol-b": [[0, 0.2], [-8, 0.25], [0, 0.4], [8, 0.25], [0, 0.4]],
}
CASES = [("gravity", s) for s in range(1, 9)] + [("centering-spring", s) for s in range(1, 8)]


def _joint_fit(model: Model, cause: str, rs):
    """The effect's parameters and the load terms fitted together on the set's steps and break-away ramps (the
    structure of diagnose's final fit): (the model, std by 'effect.parameter', values by the same)."""
    ld = select(rs, model)
    return found_effect_fit(model, cause, ld.fitted + breakaway_data(rs, ld), rs.rig.position_quantum)


def _case(tmp, cause, seed):
    plant = draw_plant(cause, seed)
    rng = np.random.default_rng(300 + seed)
    exps = [_step(plant, eid, seq, 30.0, rng) for eid, seq in SET.items()]
    rs, _ = read_written(f"eff-{seed}", plant, exps, tmp / f"{cause}-{seed}")
    motor = motor_of(plant)
    truth = Model(motor, N, LoadParams(*plant["load"]), extensions=(Extension(cause, dict(plant["truth"])),))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        diagnosed, std_now, x_now = _joint_fit(truth, cause, rs)
        plan = next_experiment(rs, diagnosed, 20.0, None, (cause,))
    new = [
        _ramp(plant, f"new-{i}", c.ramp_V_per_s, c.duration_s, c.start_rad, rng)
        if c.kind == "loaded-breakaway"
        else _step(plant, f"new-{i}", [list(s) for s in c.sequence], c.start_rad, rng)
        for i, c in enumerate(plan.chosen)
    ]
    rs2, _ = read_written(f"eff2-{seed}", plant, exps + new, tmp / f"{cause}-{seed}-after")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        _, std_after, x_after = _joint_fit(diagnosed, cause, rs2)
    sim = simulate_plan(diagnosed, plan_doc(plan, f"eff-{seed}"))  # the plan runs as written
    return {
        "plan": plan,
        "std_now": std_now,
        "std_after": std_after,
        "x_now": x_now,
        "x_after": x_after,
        "truth": {f"{cause}.{k}": v for k, v in plant["truth"].items()},
        "simulated": [e.kind for e in sim.experiments],
    }


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("effects")
    return [(c, _case(tmp, *c)) for c in CASES]


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_found_effects_parameters_get_their_std_predicted_as_the_refit_reports_it(cases):
    """Fifteen plants (gravity seeds 1-8, a centering spring seeds 1-7), 20 s of budget; the stds as diagnose reports
    a found effect's (errors in variables counted as fit-load counts them). std now: the set's, reproduced by the
    prediction. After (2026-12-22), measured / predicted per parameter: gravity 1.01/1.00, 1.00/1.05, 1.00/1.00,
    1.04/1.07, 0.94/0.98, 1.01/1.05, 1.00/0.99, 1.00/1.00 (torque/zero angle), the spring 0.97/0.97, 1.04/1.04,
    0.99/0.98, 1.05/1.05, 0.98/0.96, 1.05/1.05, 1.26/1.35 (stiffness/centre): 29 of 30 within 30 %. A slow ramp
    from an end of the travel was in every plan for the spring; since square sweeps are candidates too (2026-12-22)
    spring 2's plan takes four 2-25 Hz sweeps and five short steps instead (measured / predicted 1.13/1.13, its
    centre's error 0.26 -> 0.22 rad): a ramp in at least 5 of the 7.
    With the white noise's s^2 (J'J)^-1 alone (what diagnose reported before) 22 of 30 were within 30 % (0.62-1.81)
    and the stds were 5 to 40 times smaller than the errors."""
    ratios, now, ramped = [], [], []
    for (cause, seed), r in cases:
        p = r["plan"]
        assert p.effect_names and all(n.startswith(cause + ".") for n in p.effect_names)
        assert r["simulated"] == [c.kind for c in p.chosen]
        for k, a, b in zip(p.effect_names, p.effect_std_now, p.effect_std_after):
            now.append(a / r["std_now"][k])
            if p.chosen:
                ratios.append(r["std_after"][k] / b)
        if cause == "centering-spring":
            ramped.append(any(c.kind == "loaded-breakaway" for c in p.chosen))
    assert sum(ramped) >= 5, ramped
    now, ratios = np.array(now), np.array(ratios)
    assert np.all(np.abs(now - 1.0) < 0.1), now.round(3)  # the set's own std, reproduced
    assert np.mean(np.abs(ratios - 1.0) <= 0.3) >= 0.8, ratios.round(2)
    assert np.all((ratios > 0.5) & (ratios < 2.0)), ratios.round(2)


@pytest.mark.slow
def test_a_found_effects_std_is_honest_and_its_error_shrinks_with_the_plan(cases):
    """The found effect's magnitude (gravity_torque, the spring's stiffness) against the plant's. Its error over the
    std the fit reports: RMS 1.2 on the set, 1.4 after the plan (2026-12-22; the white noise's std alone left errors
    of 5 to 43 of it). Its error summed over the 15 plans: 9.52 % -> 4.76 % of the truth (larger on 3 of 15, each
    within 1.9 of its std after; the largest error over std after, 4.4, is spring 1's, whose error fell). With square
    sweeps among the candidates (2026-12-22, spring 2's and 6's plans take them): RMS 1.2 and 1.5, 9.52 % -> 4.83 %."""
    before = after = 0.0
    z_now, z_after = [], []
    for (cause, _), r in cases:
        k = f"{cause}.{effects.get(cause).params[0]}"
        t = r["truth"][k]
        z_now.append((r["x_now"][k] - t) / r["std_now"][k])
        if not r["plan"].chosen:
            continue
        z_after.append((r["x_after"][k] - t) / r["std_after"][k])
        before += abs(r["x_now"][k] - t) / t
        after += abs(r["x_after"][k] - t) / t
    assert after < 0.7 * before, (before, after)
    for z in (z_now, z_after):
        assert math.sqrt(np.mean(np.square(z))) < 2.0, np.round(z, 2)
