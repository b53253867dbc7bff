"""Beyond the registry: a term no effect of the registry names, found in the data, end to end from the files.

Whole sets of the independent reference plant (tests/support/reference_effects.py, which shares no code with
steerid's kernels) with an effect the registry lacks: a tight spot (extra Coulomb friction over a few radians of
travel) and drag growing with the square of the speed. fit-motor -> fit-load -> diagnose names ``discovered`` with
the term's parameters near the plant's, the model is adequate, and compare simulates the discovered term from
diagnosis.yaml. The kernel's terms are checked against the reference simulator directly.
"""

import numpy as np
import pytest
import yaml

from steerid import steps
from steerid.core.plant import simulate_model
from steerid.effects.discovered import EFFECT, equation, from_terms, terms
from steerid.io.writeset import write_set
from steerid.models.params import Extension, LoadParams, Model
from support.reference_effects import ref_params, ref_simulate
from support.reference_sets import whole_set


def test_the_kernels_discovered_terms_match_the_reference_simulator():
    """An effort-driven axis with a tight spot and quadratic drag: steerid's fine-step kernel against the
    independent microsecond Euler reference, within 0.5 % of the travel."""
    J, b, Tc = 0.01, 0.002, 0.05
    t = np.arange(0, 6.0, 0.002)
    breaks, vals = np.array([0.0, 0.5, 2.5, 3.0, 5.0]), np.array([0.0, 0.4, 0.0, -0.4, 0.0])
    ref = ref_params(Jm=J, bm=b, Tcm=Tc, effort=1.0, spot_h=0.06, spot_c=20.0, spot_w=4.0, drag2=2e-5)
    th_ref = ref_simulate(t, breaks, vals, ref, 0.0, 5e-6, 0.0)
    p = {"bump1_height": 0.06, "bump1_center": 20.0, "bump1_width": 4.0,
         "drag_pos": 2e-5, "drag_neg": 2e-5, "drag_power": 2.0}
    m = Model(motor=None, load=LoadParams(J, b, Tc), extensions=(Extension("discovered", p),))
    th, _ = simulate_model(m, True, breaks, vals, t)
    plain, _ = simulate_model(Model(motor=None, load=LoadParams(J, b, Tc)), True, breaks, vals, t)
    span = np.ptp(th_ref)
    assert np.max(np.abs(th - th_ref)) < 0.005 * span
    assert np.max(np.abs(plain - th_ref)) > 0.05 * span          # (the terms matter on this log)


def test_a_discovered_extension_reads_back_from_its_terms():
    p = {"bump1_height": 0.1, "bump1_center": 9.0, "bump1_width": 3.5, "drag_pos": 2e-5, "drag_neg": 3e-5,
         "drag_power": 2.0, "knot1_rad": -1.0, "knot1_torque": 0.1, "knot2_rad": 1.0, "knot2_torque": -0.1}
    assert from_terms(terms(p)) == p and EFFECT.check(p) is None
    assert "exp(-((theta - 9 rad) / 3.5 rad)^2)" in equation(p) and "|w / 1 rad/s|^2" in equation(p)
    assert EFFECT.check({"knot1_rad": 1.0, "knot1_torque": 0.0, "knot2_rad": 0.0, "knot2_torque": 0.0})
    assert EFFECT.check({"bump1_height": 0.1, "bump1_center": 0.0, "bump1_width": 0.0})
    assert EFFECT.check({"frobnicate": 1.0})


def _whole(tmp_path, effect, seed):
    sim, plant = whole_set(effect, seed)
    folder = tmp_path / "set"
    write_set(sim, folder)
    assert steps.fit_motor_step(folder, tmp_path / "motor.yaml").exit_code == 0
    assert steps.fit_load_step(folder, tmp_path / "motor.yaml", tmp_path / "model.yaml").exit_code == 0
    diag = steps.diagnose_step(folder, tmp_path / "model.yaml", tmp_path / "diagnosis.yaml")
    doc = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())
    return folder, plant, diag, doc


@pytest.mark.slow
@pytest.mark.parametrize("effect", ["tight-spot", "quadratic-drag"])
def test_a_term_beyond_the_registry_is_found_with_its_gain(tmp_path, effect):
    """The tight spot: centre within 20 % of its width, height within 25 %; the drag: power 2, coefficient within
    25 %. Named ``discovered`` (its equation in units in diagnosis.yaml's model), adequate (exit 0), the gain on
    held-out data; compare reads the discovered term back and its free run is the diagnosis's."""
    folder, plant, diag, doc = _whole(tmp_path, effect, 0)
    d, truth = doc["diagnosis"], plant["truth"]
    assert d["cause"] == "discovered", d["verdict"]
    assert d["adequate"] is True and diag.exit_code == 0, d["verdict"]
    assert d["gain"]["improvement_pct"] > 90
    p = d["parameters"]
    if effect == "tight-spot":
        assert abs(p["bump1_center"] - truth["center"]) < 0.2 * truth["width"]
        assert p["bump1_height"] == pytest.approx(truth["height"], rel=0.25)
    else:
        assert p["drag_power"] == 2.0
        for k in ("drag_pos", "drag_neg"):
            assert p[k] == pytest.approx(truth["coefficient"], rel=0.25), k
    ext = next(e for e in doc["model"]["extensions"] if e["name"] == "discovered")
    assert ext["equation"] and ext["terms"]
    cmp = steps.compare_step(folder, tmp_path / "diagnosis.yaml", tmp_path / "compare.yaml")
    assert cmp.exit_code == 0
    got = yaml.safe_load((tmp_path / "compare.yaml").read_text())
    fits = [e["free_run"]["position_fit_pct"] for e in got["experiments"]]
    assert min(fits) > 99.0


@pytest.mark.slow
def test_a_torque_of_the_angle_in_no_registry_shape_is_tabulated(tmp_path):
    """A pull a tanh((theta - c)/w) across the travel (no spring, gravity or cogging shape): diagnose tabulates it
    on knots (``position-torque``), the torque's sign change within a width of c and its two levels within 25 % of
    a; the knots' spacing leaves it partly explained (exit 1), with its gain."""
    folder, plant, diag, doc = _whole(tmp_path, "position-torque", 0)
    d, truth = doc["diagnosis"], plant["truth"]
    assert d["cause"] == "discovered", d["verdict"]
    assert d["gain"]["improvement_pct"] > 90 and diag.exit_code in (0, 1)
    p = d["parameters"]
    n = sum(k.endswith("_rad") for k in p)
    knots = np.array([p[f"knot{i}_rad"] for i in range(1, n + 1)])
    tq = np.array([p[f"knot{i}_torque"] for i in range(1, n + 1)])
    assert tq[0] == pytest.approx(-truth["amplitude"], rel=0.25) and tq[-1] == pytest.approx(truth["amplitude"], rel=0.25)
    j = int(np.argmax(np.diff(np.sign(tq)) != 0))
    zero = knots[j] - tq[j] * (knots[j + 1] - knots[j]) / (tq[j + 1] - tq[j])
    assert abs(zero - truth["center"]) < truth["width"]
