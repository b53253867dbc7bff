"""Where the rig's textbook PID cannot reach its tolerance on the recorded moves, tune-pid says by how much and why,
tunes the best form the rig's controller can take beside it, and says what would reach the tolerance."""

import pytest
import yaml

import steerid
from support import CONFIGS, EXAMPLE


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    """tune-pid on the example's generating model and its closed-loop log (the rig's textbook PID)."""
    r = steerid.tune_pid(CONFIGS / "example-model.yaml", EXAMPLE)
    folder = tmp_path_factory.mktemp("tune")
    r.to_yaml(folder / "pid.yaml")
    return r, yaml.safe_load((folder / "pid.yaml").read_text()), r.save(folder / "fig")


@pytest.mark.slow
def test_the_summary_says_by_how_much_why_and_the_best_form(short):
    r, doc, figures = short
    tu = r.value
    assert not tu.within_tolerance  # (the example: 0.245 rad left against 0.0046 rad)
    text = "\n".join(r.lines)
    factor = tu.metrics.steady_state_error / tu.tolerance_rad
    assert f"({factor:.3g} x)" in text and "Coulomb friction" in text and "holds of 3.5-4 s" in text
    # the demand of a setpoint step beyond the drive is named, with its source: the derivative of the step
    assert tu.metrics.peak_demand_V > 24 and "the derivative of each setpoint step" in text
    alt = doc["alternative"]
    assert alt["pid"]["derivative"] == "measurement" and alt["pid"]["friction_compensation_V"] > 0
    # the best form leaves far less than the rig's, and the page shows both on the same moves
    assert alt["metrics"]["steady_state_error_rad"] < 0.1 * doc["metrics"]["steady_state_error_rad"]
    assert "best form the rig's controller can take" in text and any(p.name == "tune-forms.png" for p in figures)
    # what remains is measured, not guessed: the best form tuned again on holds twice as long
    assert "on holds 2 x as long" in text and "tuned again on them" in text
    lo = alt["on_longer_holds"]
    assert lo["hold_factor"] == 2.0 and lo["tuned_again_error_rad"] <= alt["metrics"]["steady_state_tolerance_rad"]
    assert lo["tuned_again_within_tolerance"] is True


@pytest.mark.slow
def test_a_loop_within_its_tolerance_gets_no_alternative(tmp_path):
    """A tolerance the rig's form meets: no alternative block, no way-forward lines, no extra figure."""
    r = steerid.tune_pid(CONFIGS / "example-model.yaml", EXAMPLE, {"constraints": {"tolerance_counts": 400}})
    assert r.value.within_tolerance
    r.to_yaml(tmp_path / "pid.yaml")
    assert "alternative" not in yaml.safe_load((tmp_path / "pid.yaml").read_text())
    assert not any("best form" in line for line in r.lines)
    assert not any(p.name == "tune-forms.png" for p in r.save(tmp_path / "fig"))
