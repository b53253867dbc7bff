"""next-experiment's separations, checked, not promised: for a cause hidden in a reference plant and a rival the
data of a short set hardly tell apart, the open-loop step next-experiment proposes to separate them is run on the
reference plant (tests/support/reference_effects.py, no steerid code), and the separation the recording shows is
compared with the one predicted (in noise floors, docs/next-experiment.md)."""

import math
import warnings

import numpy as np
import pytest

from steerid.core.load_data import select
from steerid.core.plant import simulate_model
from steerid.models.params import LoadParams, Model
from steerid.nextexp.discriminate import _rival
from steerid.nextexp.document import plan_doc
from steerid.nextexp.search import next_experiment
from steerid.simulation.plan import simulate_plan
from support.reference_sets import CPR, N, draw_plant, motor_of, read_written
from support.open_loop import ramp as _ramp, step as _step

# a short set that hardly tells the pairs apart: pulses of one level both ways from one place in the steering
# range (a spring's, gravity's and a constant load's torque alike over a short travel; Coulomb and viscous
# friction per direction alike at one speed)
SET = {
    "ol-a": [[0, 0.2], [8, 0.25], [0, 0.4], [-8, 0.25], [0, 0.4]],
    "ol-b": [[0, 0.2], [-8, 0.25], [0, 0.4], [8, 0.25], [0, 0.4]],
}
# (the cause hidden in the plant, its rival, the rival's start values)
CASES = [
    ("constant-load", "centering-spring", {"stiffness": 1e-4, "center": 0.0}, 2),
    ("constant-load", "centering-spring", {"stiffness": 1e-4, "center": 0.0}, 7),
    ("gravity", "centering-spring", {"stiffness": 1e-4, "center": 0.0}, 5),
    ("dead-time", "inductance", {"inductance": 2e-3}, 10),
    ("dead-time", "inductance", {"inductance": 2e-3}, 12),
]


def _case(tmp, cause, rival, start, seed):
    plant = draw_plant(cause, seed)
    rng = np.random.default_rng(300 + seed)
    exps = [_step(plant, eid, seq, 30.0, rng) for eid, seq in SET.items()]
    rs, _ = read_written(f"sep-{seed}", plant, exps, tmp / f"sep-{seed}")
    motor = motor_of(plant)
    J, b, Tc = plant["load"]
    base = Model(motor, N, LoadParams(J, b, Tc))
    data = select(rs, base).fitted
    q = rs.rig.position_quantum
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        diagnosed = _rival(base, "-", cause, dict(plant["truth"]), data, q)  # the cause fitted to the set
        plan = next_experiment(rs, diagnosed, 20.0, (cause, {rival: start}))
    pair = plan.pairs[0]
    # the plan as written runs in simulate as it is (a slow ramp's entry among them)
    sim = simulate_plan(diagnosed, plan_doc(plan, f"sep-{seed}"))
    out = {"pair": pair, "plan": plan, "measured": None, "simulated": [e.kind for e in sim.experiments]}
    if pair.separable:
        c = next(c for c in plan.chosen if c.purpose.startswith("separates"))
        out["kind"] = c.kind
        if c.kind == "loaded-breakaway":  # a slow ramp: the models run on the voltage as logged
            exp = _ramp(plant, "new", c.ramp_V_per_s, c.duration_s, c.start_rad, rng)
            t = exp.columns["time_s"]
            starts, u = t, exp.columns["voltage_V"]
        else:
            exp = _step(plant, "new", [list(s) for s in c.sequence], c.start_rad, rng)
            t = exp.columns["time_s"]
            starts = np.concatenate([[0.0], np.cumsum([d for _, d in c.sequence])])[:-1]
            u = np.array([v for v, _ in c.sequence])
        y = exp.columns["position_counts"] * 2 * math.pi / CPR
        rp = dict(pair.rival_parameters)
        other = _rival(diagnosed, cause, rival, {k: rp[k] for k in start}, data, q)
        th_r, _ = simulate_model(other, False, starts, u, t, float(y[0]))
        th_c, _ = simulate_model(diagnosed, False, starts, u, t, float(y[0]))
        extra = float(np.mean((y - th_r) ** 2) - np.mean((y - th_c) ** 2))
        out["measured"] = math.sqrt(max(extra, 0.0)) / plan.floor_rad
    return out


@pytest.fixture(scope="module")
def cases(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sep")
    return [(c, _case(tmp, *c)) for c in CASES]


@pytest.mark.slow
def test_the_step_proposed_for_a_near_tie_separates_the_pair_as_predicted(cases):
    """Five near-ties (the set separates the pair by less than 3 noise floors): each gets an experiment predicted
    to separate it, and the recording of that experiment on the reference plant leaves the rival more than one noise
    floor further from the data than the diagnosed model, sqrt(RMS(y - rival)^2 - RMS(y - cause)^2) / s.
    Measured (2026-12-22, slow ramps through zero speed among the candidates): now 0.34-2.7; predicted 26.6 and
    18.8 (the constant load against the spring: a slow ramp from one end of the travel, where the spring's pull
    differs most from the constant load), 7.8, 32.9, 1080 (open-loop steps); measured 30.1, 12.2, 2.5, 24.4, 1096
    noise floors (the steps proposed before for the first two: predicted 6.3 and 17.2, measured 8.5 and 9.7).
    2026-12-22, square sweeps among the candidates: the first dead time against the inductance takes a 2-25 Hz
    sweep, predicted 89.8 (range 43.5-119), measured 66.0 where the step's was 24.4; the others unchanged.
    The point prediction is within 30 % on 2 of 5 (ratios 0.32-1.13): it is the difference of the two fitted
    models, and a set that could not separate them hardly determined the diagnosed model's own parameters, whose
    error on the new experiment moves the measured figure. separation_range counts that error (the diagnosed
    model's covariance on the set, levels and starts included, propagated to the experiment): every measured
    separation lies within it (5 of 5), where the white-noise covariance alone covered 2 of 5."""
    rows = []
    for (cause, rival, _, _), r in cases:
        pr = r["pair"]
        rows.append(
            (cause, rival, pr.separable, pr.separation_now, pr.separation_after, r["measured"], pr.separation_range)
        )
    assert all(row[3] < 3.0 for row in rows), rows  # near-ties: the set itself does not separate them
    assert all(row[2] for row in rows), rows
    assert all(row[5] > 1.0 for row in rows), rows
    inside = [row[6][0] <= row[5] <= row[6][1] for row in rows]
    assert np.mean(inside) >= 0.8, rows
    ratios = np.array([row[5] / row[4] for row in rows])
    assert np.all((ratios > 0.25) & (ratios < 4.0)), rows
    # the slow ramps take the constant load against the spring (they separate it three times further than a step)
    assert [r.get("kind") for (cause, _, _, _), r in cases if cause == "constant-load"] == ["loaded-breakaway"] * 2
    assert all(r["simulated"] == [c.kind for c in r["plan"].chosen] for _, r in cases)
