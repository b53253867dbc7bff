"""fit-load keeps the answer a free run confirms (load/refine.py): never a refinement the rig's own steady
speeds and held-out free runs refute, never a free-run fit that buys its figure with a distorted inertia."""

import math

import numpy as np
import pytest

from steerid.core import freerun
from steerid.core.load_data import select
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from steerid.load import refine
from steerid.load.fit import NAMES, fit_load
from steerid.models.params import Model

from support.real_like import torque_step_set

SYMMETRIC = dict(tc_neg=0.012, b_neg=9.5e-5, tc_pos=0.012)
LEVELS = ((0.03, 1.3), (-0.03, 1.4))


@pytest.fixture(scope="module")
def steps(tmp_path_factory):
    sim, pl = torque_step_set(1, replicates=2, rate=500.0, duration=12.0, plant=SYMMETRIC, levels=LEVELS)
    folder = tmp_path_factory.mktemp("refine") / sim.name
    write_set(sim, folder)
    return read_set(folder), pl


def _plant(rset):
    data = select(rset, None)
    base = Model(motor=None, axis="rotary")
    return data, FreeParameters(base, True, [(LOAD, k) for k in NAMES], context(base, True))


def test_a_refinement_the_rig_refutes_is_not_kept(steps):
    """An answer 8x off in J with b and Tc that miss the steady speeds (the reported 99.8 % fit) loses to one
    near the truth, whatever order they come in: the rule needs both the free run and the steady speeds."""
    rset, pl = steps
    data, plant = _plant(rset)
    truth = np.array([pl["J"], pl["b_pos"], pl["tc_pos"]])
    wrong = np.array([8 * pl["J"], 2.1 * pl["b_pos"], 1e-12])
    answers = [
        refine.Answer("wrong", wrong, lambda held: wrong),
        refine.Answer("near", truth * [1.05, 1, 1], lambda held: truth * [1.05, 1, 1]),
    ]
    kept, scored = refine.choose(answers, plant.model, data.fitted, True, rset.rig.position_quantum)
    assert kept == 1 and scored[1].kept and not scored[0].kept
    assert scored[1].steady_speed_error < 0.03 < scored[0].steady_speed_error
    assert scored[1].heldout_free_run_pct > 95 > scored[0].heldout_free_run_pct
    # the true answer first stays first: a worse one never replaces it
    kept, _ = refine.choose(answers[::-1], plant.model, data.fitted, True, rset.rig.position_quantum)
    assert kept == 0


def test_a_better_free_run_without_steady_speeds_does_not_replace_the_first(steps, monkeypatch):
    """Without held segments to confirm it, a better free-run figure alone does not replace the first answer
    (EMPS: a free-run fit reaches its figure with twice the inertia)."""
    rset, pl = steps
    data, plant = _plant(rset)
    truth = np.array([pl["J"], pl["b_pos"], pl["tc_pos"]])
    wrong = truth * [3.0, 1.0, 1.0]
    answers = [refine.Answer("first", wrong, lambda held: wrong), refine.Answer("better", truth, lambda held: truth)]
    # inputs that are never held (a position-controlled log such as EMPS): no steady speed to confirm either
    monkeypatch.setattr(freerun, "held_segments", lambda d: [])
    kept, scored = refine.choose(answers, plant.model, data.fitted, True, rset.rig.position_quantum)
    assert all(math.isnan(s.steady_speed_error) for s in scored)
    assert scored[1].heldout_free_run_pct > scored[0].heldout_free_run_pct + refine.MARGIN_PCT
    assert kept == 0


def test_fit_load_on_torque_steps_is_right_and_says_what_it_weighed(steps):
    rset, pl = steps
    res = fit_load(rset)
    J, b, Tc = res.result.x
    assert J == pytest.approx(pl["J"], rel=0.05)
    assert b == pytest.approx(pl["b_pos"], rel=0.03)
    assert Tc == pytest.approx(pl["tc_pos"], rel=0.05)
    names = [a.name for a in res.refinement]
    assert names == ["output error, windows", "output error, each experiment whole", "IDIM-LS start"]
    assert sum(a.kept for a in res.refinement) == 1
    for r in res.free_runs:
        assert r.judged_on == "speed" and r.figure > 95
        assert r.steady_speeds and all(abs(s.predicted - s.measured) < 0.03 * abs(s.measured) for s in r.steady_speeds)
