"""Beyond the registry: a term no effect of the registry names, found in the data, end to end from the files.

Whole sets of the independent reference plant (tests/support/reference_effects.py, which shares no code with
steerid's kernels) with an effect the registry lacks: a tight spot (extra Coulomb friction over a few radians of
travel), drag growing with the square of the speed and a friction drifting over the session (each experiment with its
``started_at``). fit-motor -> fit-load -> diagnose names ``discovered`` with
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
    p = {
        "bump1_height": 0.06,
        "bump1_center": 20.0,
        "bump1_width": 4.0,
        "drag_pos": 2e-5,
        "drag_neg": 2e-5,
        "drag_power": 2.0,
    }
    m = Model(motor=None, load=LoadParams(J, b, Tc), extensions=(Extension("discovered", p),))
    th, _ = simulate_model(m, True, breaks, vals, t)
    plain, _ = simulate_model(Model(motor=None, load=LoadParams(J, b, Tc)), True, breaks, vals, t)
    span = np.ptp(th_ref)
    assert np.max(np.abs(th - th_ref)) < 0.005 * span
    assert np.max(np.abs(plain - th_ref)) > 0.05 * span  # (the terms matter on this log)


def test_a_drifting_friction_matches_the_reference_at_its_session_time():
    """The Coulomb friction drifting with the session time: the kernel's, a log recorded 200 s into the session,
    against the reference's (its own clock), within 0.5 % of the travel, in one shot and packed beside another."""
    from steerid.core.plant import ext_params
    from steerid.core.shots import Shot, pack
    from steerid.models.ext_kernel import simulate_ext_packed

    J, b, Tc, rate = 0.01, 0.002, 0.12, -3e-4  # the friction falls to half over 200 s
    t = np.arange(0, 6.0, 0.002)
    breaks, vals = np.array([0.0, 0.5, 2.5, 3.0, 5.0]), np.array([0.0, 0.4, 0.0, -0.4, 0.0])
    ref = ref_params(Jm=J, bm=b, Tcm=0.0, Tcl_pos=Tc, Tcl_neg=Tc, effort=1.0, sdrift=rate, t0=200.0)
    th_ref = ref_simulate(t, breaks, vals, ref, 0.0, 5e-6, 0.0)
    m = Model(motor=None, load=LoadParams(J, b, Tc), extensions=(Extension("discovered", {"drift_rate": rate}),))
    th, _ = simulate_model(m, True, breaks, vals, t, session_s=200.0)
    early, _ = simulate_model(m, True, breaks, vals, t, session_s=0.0)
    span = np.ptp(th_ref)
    assert np.max(np.abs(th - th_ref)) < 0.005 * span
    assert np.max(np.abs(early - th_ref)) > 0.05 * span  # (the session time matters on this log)
    u = vals[np.searchsorted(breaks, t, side="right") - 1]
    shots = [
        Shot("a", 0, t, th_ref, t, u, 0.0, False, session_s=0.0),
        Shot("b", 0, t, th_ref, t, u, 0.0, False, session_s=200.0),
    ]
    P = pack(shots)
    E, delay = ext_params(m, True)
    both, _ = simulate_ext_packed(
        P.t_out, P.o_out, P.t_in, P.u_in, P.o_in, P.theta0, P.w0, E, delay, np.zeros(2), P.chain, P.session_s
    )
    n = len(t)
    assert np.max(np.abs(both[n:] - th_ref)) < 0.005 * span and np.max(np.abs(both[:n] - early)) < 1e-9 * span
    assert E[np.flatnonzero(E == rate)].size == 1  # (the caller's parameters untouched by the kernel)


def test_session_times_come_from_started_at_or_the_manifests_order(tmp_path):
    """Every experiment's session time: from started_at where all have one; else back to back in manifest order;
    a started_at that is no time is an input error naming the experiment and the key."""
    from steerid.errors import InputError
    from steerid.io.recordings import read_set

    folder = tmp_path / "set"
    folder.mkdir()
    t = np.arange(0, 2.0, 0.01)
    for k in range(3):
        np.savetxt(
            folder / f"e{k}.csv",
            np.column_stack([t, np.full_like(t, 1.0), t * 0.0]),
            delimiter=",",
            header="time_s,torque_N_m,position_rad",
            comments="",
        )

    def manifest(stamps):
        exps = "".join(
            f"  - {{file: e{k}.csv, kind: effort-log" + (f", started_at: {s}" if s else "") + "}\n"
            for k, s in enumerate(stamps)
        )
        (folder / "manifest.yaml").write_text(f"format: steerid/1\nname: s\nrig: {{}}\nexperiments:\n{exps}")
        return read_set(folder)

    times = manifest(["2026-03-10T09:00:00Z", "'2026-03-10T09:01:30+00:00'", "2026-03-10T09:00:30Z"]).session_times()
    assert times == {"e0": 0.0, "e1": 90.0, "e2": 30.0}
    times = manifest(["2026-03-10T09:00:00Z", None, None]).session_times()  # (not every experiment has one)
    assert times == pytest.approx({"e0": 0.0, "e1": float(t[-1]), "e2": 2 * float(t[-1])})
    with pytest.raises(InputError, match=r"e1.*started_at.*not an ISO 8601 time"):
        manifest([None, "yesterday", None])


def test_a_discovered_extension_reads_back_from_its_terms():
    p = {
        "bump1_height": 0.1,
        "bump1_center": 9.0,
        "bump1_width": 3.5,
        "drag_pos": 2e-5,
        "drag_neg": 3e-5,
        "drag_power": 2.0,
        "knot1_rad": -1.0,
        "knot1_torque": 0.1,
        "knot2_rad": 1.0,
        "knot2_torque": -0.1,
    }
    assert from_terms(terms(p)) == p and EFFECT.check(p) is None
    assert "exp(-((theta - 9 rad) / 3.5 rad)^2)" in equation(p) and "|w / 1 rad/s|^2" in equation(p)
    assert EFFECT.check({"knot1_rad": 1.0, "knot1_torque": 0.0, "knot2_rad": 0.0, "knot2_torque": 0.0})
    assert EFFECT.check({"bump1_height": 0.1, "bump1_center": 0.0, "bump1_width": 0.0})
    assert EFFECT.check({"frobnicate": 1.0})
    drift = {"drift_rate": -2e-4}
    assert from_terms(terms(drift, 0.1)) == drift and EFFECT.check(drift) is None
    assert terms(drift, 0.1) == [{"kind": "drift", "parameter": "Tc", "rate_per_s": -2e-4, "value_at_start": 0.1}]
    assert "-0.0002 N m/s * t" in equation(drift)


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
@pytest.mark.scorecard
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
@pytest.mark.scorecard
def test_a_friction_drifting_over_the_session_is_found_with_its_rate(tmp_path):
    """The column's friction drifting 20-50 % over a session of experiments with their started_at: named
    ``discovered`` with its rate within 25 %, adequate (exit 0), and model.yaml's term says so in units."""
    folder, plant, diag, doc = _whole(tmp_path, "session-drift", 2)
    d, truth = doc["diagnosis"], plant["truth"]
    assert d["cause"] == "discovered" and d["adequate"] is True and diag.exit_code == 0, d["verdict"]
    assert d["parameters"]["drift_rate"] == pytest.approx(truth["drift_rate"], rel=0.25)
    ext = next(e for e in doc["model"]["extensions"] if e["name"] == "discovered")
    assert ext["terms"][0]["kind"] == "drift" and ext["terms"][0]["value_at_start"] > 0
    assert "N m/s * t" in ext["equation"]
    cmp = steps.compare_step(folder, tmp_path / "diagnosis.yaml", tmp_path / "compare.yaml")
    assert cmp.exit_code == 0
    got = yaml.safe_load((tmp_path / "compare.yaml").read_text())
    assert min(e["free_run"]["position_fit_pct"] for e in got["experiments"]) > 99.0


@pytest.mark.slow
@pytest.mark.scorecard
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
    assert tq[0] == pytest.approx(-truth["amplitude"], rel=0.25) and tq[-1] == pytest.approx(
        truth["amplitude"], rel=0.25
    )
    j = int(np.argmax(np.diff(np.sign(tq)) != 0))
    zero = knots[j] - tq[j] * (knots[j + 1] - knots[j]) / (tq[j + 1] - tq[j])
    assert abs(zero - truth["center"]) < truth["width"]


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_random_disturbance_stays_unexplained(tmp_path):
    """The unknown outside both the registry and the library: a torque of three random tones, new in every log (no
    function of the angle, the speed or the session time). diagnose finds no term for it: unexplained, not
    adequate, exit 1, with what remains; no discovered term in the model."""
    folder, plant, diag, doc = _whole(tmp_path, "disturbance", 0)
    d = doc["diagnosis"]
    assert d["cause"] == "unexplained" and d["adequate"] is False and diag.exit_code == 1, d["verdict"]
    assert d["remaining"]["floors"] > 10
    assert not any(e["name"] == "discovered" for e in doc["model"]["extensions"])
