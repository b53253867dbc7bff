"""The whole pipeline end to end, from the files, on whole sets from the independent reference plant.

fit-motor -> fit-load -> diagnose through the commands' step functions, on sets where every
effect acts wherever it physically acts (tests/support/reference_sets.py): one seed per effect, two
clean sets, and friction that falls as the steering warms up (`drift`, no effect of the registry:
the answer must be `unexplained` with exit status 1, never "adequate"). The criteria are the scorecard's
(tests/support/pipeline.py).
"""

import pytest

from support.pipeline import judge, pipeline_once, run_pipeline, text
from support.reference_sets import WHOLE_EFFECTS


@pytest.mark.slow
@pytest.mark.parametrize("effect,seed", [(e, 1) for e in WHOLE_EFFECTS] + [(None, 1), (None, 2)])
@pytest.mark.scorecard
def test_pipeline_names_the_cause_and_measures_it(tmp_path_factory, effect, seed):
    _, res = pipeline_once(tmp_path_factory, effect, seed)
    verdict = judge(res)
    assert all(ok for ok, _ in verdict.values()), text(res, verdict)


@pytest.mark.slow
@pytest.mark.scorecard
def test_an_effect_outside_the_registry_is_partly_explained_not_adequate(tmp_path):
    """Friction drifting down by 30-45 % with the travel (seed 2): every known effect removes part of it, friction
    per direction in its viscous part most (half the held-out error), and no pair more; the verdict is partly
    explained by it, not adequate, with what remains in rad, as a share of the range and in floors, and the
    experiments whose free runs are below what the rig allows (exit 1)."""
    res = run_pipeline(tmp_path, "drift", 2)
    d = res["diagnose"]["diagnosis"]
    assert d["explained"] == "partly" and d["adequate"] is False, d["verdict"]
    assert d["cause"] == "asymmetric-viscous"  # the best explanation found, not the answer
    assert res["exit"][:2] == ("diagnose", 1)
    assert d["remaining"]["floors"] > 3 and d["remaining"]["unit"] == "rad" and 0 < d["remaining"]["share_of_range"]
    assert "partly explained by asymmetric-viscous" in d["verdict"] and "what remains: position" in d["verdict"]
    assert "below what the rig allows" in d["verdict"]
    assert d["combinations"], "pairs were tried before settling on a partial explanation"


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_resonance_between_the_starts_is_found():
    """Compliance seed 3 (25 Hz): with starts an octave apart the fit converged to 41 Hz (+177 % stiffness,
    and confident: 1 % standard error); the half-octave grid of starts finds it."""
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as td:
        res = run_pipeline(Path(td), "compliance", 3)
    verdict = judge(res)
    assert all(ok for ok, _ in verdict.values()), text(res, verdict)


@pytest.mark.slow
@pytest.mark.parametrize("effect", ["compliance", None])
@pytest.mark.scorecard
def test_a_current_driven_axis_without_motor_constants(tmp_path, effect):
    """Open-loop torque sines 0.5-20 Hz on an axis with a belt: the rigid model fits the slow sines and
    fails the fast ones; diagnose tries compliance with the split of the inertia fitted and names it (or
    finds the rigid model adequate when the belt is stiff)."""
    from support.pipeline import run_effort_pipeline

    res = run_effort_pipeline(tmp_path, effect, 1)
    d = res["diagnose"]["diagnosis"]
    if effect is None:
        assert d["cause"] == "none", d["verdict"]
        return
    assert d["cause"] == "compliance", d["verdict"]
    for k, v in res["plant"]["truth"].items():
        assert d["parameters"][k] == pytest.approx(v, rel=0.25), k
    assert d["gain"]["improvement_pct"] > 80
    fits = {e["id"]: e["fit_pct"] for e in res["fit-load"]["fit"]["experiments"]}
    assert fits["sine-0p5Hz"] > 95 > fits["sine-20Hz"]  # the symptom: rigid at low, not at high frequency


@pytest.mark.slow
@pytest.mark.scorecard
def test_what_fit_motor_writes_on_a_warning_path_the_next_steps_read(tmp_path):
    """A motor with no viscous friction of its own: b = kt (1/K - kg)/R comes out at zero within its
    standard error (it was written negative before, and fit-load refused the file). fit-motor reports an
    upper bound, gives the model b = 0, and fit-load and diagnose take the file."""
    res = run_pipeline(tmp_path, None, 2, motor_b=0.0)
    assert not res["errors"], res["errors"]
    b = res["fit-motor"]["motor"]["b"]
    assert b["value"] == 0.0 and 0 < b["upper_bound"] < 1e-4
    assert any("not positive beyond its standard error" in w for w in res["fit-motor"]["warnings"])
    assert res["fit-load"]["motor"]["b"]["value"] == 0.0
    assert res["diagnose"]["diagnosis"]["cause"] == "none"
