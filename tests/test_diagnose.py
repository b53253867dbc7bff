"""diagnose: the effect registry (docs/model.md), the effects against the independent reference, hidden effects
found (and named right, parameters within 25 %), clean sets answered 'none', and EMPS."""

from dataclasses import replace

import math

import numpy as np
import pytest

from steerid import effects
from steerid.diagnosis.run import diagnose
from steerid.load.fit import fit_load
from steerid.core.plant import context, simulate_model
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from steerid.models.params import Extension, LoadParams
from support import CONFIGS, EMPS
from support.hidden import EFFECT_NAMES, hidden_set, motor
from support.reference_effects import ref_params, ref_simulate

CONTRACT_PARAMS = {  # docs/model.md
    "dead-time": ("delay",),
    "current-limit": ("current_limit",),
    "inductance": ("inductance",),
    "backlash": ("backlash",),
    "stribeck": ("static_friction", "stribeck_speed"),
    "asymmetric-friction": ("coulomb_pos", "coulomb_neg"),
    "asymmetric-viscous": ("viscous_pos", "viscous_neg"),
    "constant-load": ("load",),
    "centering-spring": ("stiffness", "center"),
    "compliance": ("stiffness", "damping"),
    "gravity": ("gravity_torque", "zero_angle"),
    "cogging": ("cogging_torque", "cogging_period", "cogging_phase"),
}


def _example_model():
    m = read_model(CONFIGS / "example-model.yaml")
    return replace(m, extensions=())


def _ctx(model):
    return context(
        model, False, u_max=20.0, w_max=300.0, pos_min=-40.0, pos_max=40.0, dt=0.005, per_rev=6
    )  # (a periodic residual: cogging is tried)


def test_registry_holds_the_twelve_effects_of_the_contract():
    reg = effects.registry()
    assert set(reg) == set(CONTRACT_PARAMS)
    for name, eff in reg.items():
        assert eff.params == CONTRACT_PARAMS[name], name


@pytest.mark.parametrize("name", sorted(CONTRACT_PARAMS))
@pytest.mark.scorecard
def test_registry_contract(name):
    """Every member: units per parameter, bounds that hold its starts, and a change to the simulation."""
    eff = effects.get(name)
    model = _example_model()
    ctx = _ctx(model)
    assert eff.description and len(eff.units) == len(eff.params)
    assert eff.step_s > 0 and eff.usable(ctx) is None
    bounds = eff.bounds(ctx)
    assert set(bounds) == set(eff.params)
    for p, (lo, hi) in bounds.items():
        assert lo < hi, (name, p)
    starts = eff.starts(ctx)
    assert starts
    # what a model file may hold for it (io/models.py): its starts pass, a negative or missing value does not
    for start in starts:
        assert eff.check({p: float(start[p]) for p in eff.params}) is None, (name, start)
    assert eff.check({}) is not None and eff.check({p: math.nan for p in eff.params}) is not None
    if set(eff.params) - set(eff.signed):
        assert eff.check({p: -1.0 for p in eff.params}) is not None, name
    t = np.arange(0, 3.0, 0.005)
    breaks, vals = np.array([0.0, 0.2, 1.2, 1.7, 2.5]), np.array([0.0, 16.0, 0.0, -9.0, 0.0])
    base, _ = simulate_model(model, False, breaks, vals, t, 2.0)
    changes = []
    for s in starts:
        s = {k: v for k, v in s.items() if not k.startswith("load.")}  # a start may rescale the base's terms
        assert set(s) == set(eff.params)
        for p, v in s.items():
            assert bounds[p][0] <= v <= bounds[p][1], (name, p, v)
        ext = replace(model, extensions=(Extension(name, s),))
        th, _ = simulate_model(ext, False, breaks, vals, t, 2.0)
        assert np.all(np.isfinite(th))
        changes.append(float(np.max(np.abs(th - base))))
    assert max(changes) > 1e-3, f"{name}: no starting value changes the simulation"


def test_compliance_starts_an_octave_apart_then_the_half_octaves_next_to_the_best():
    eff = effects.get("compliance")
    ctx = _ctx(_example_model())  # 200 Hz: 5, 10, 20, 40 Hz (below 0.4 x the rate)
    jred = ctx.Jm * ctx.J_load / ctx.J

    def hz(s):
        return math.sqrt(s["stiffness"] / jred) / (2 * math.pi)

    assert [round(hz(s), 6) for s in eff.starts(ctx)] == [5.0, 10.0, 20.0, 40.0]
    best = eff.starts(ctx)[3]
    assert [round(hz(s), 4) for s in eff.refine_starts(ctx, best)] == [
        round(40 / math.sqrt(2), 4),
        round(40 * math.sqrt(2), 4),
    ]
    assert [round(hz(s), 4) for s in eff.refine_starts(ctx, eff.starts(ctx)[0])] == [round(5 * math.sqrt(2), 4)]
    # a log too slow for any resonance the grid holds: no start (diagnose then lists it as not tried)
    assert eff.starts(replace(ctx, dt=0.1)) == []


def test_an_effort_rig_tries_two_body_effects_with_the_inertia_split_fitted():
    """No motor constants: the voltage-drive effects cannot apply; backlash and compliance fit the driven
    body's share of the inertia beside their own parameters."""
    from steerid.models.params import Model

    m = Model(None, load=LoadParams(95.0, 200.0, 20.0), axis="linear")
    ctx = context(m, True, u_max=100, w_max=0.2, pos_min=0, pos_max=0.25, dt=0.001)
    usable = {n for n, e in effects.registry().items() if e.usable(ctx) is None}
    assert usable == {
        "dead-time",
        "stribeck",
        "asymmetric-friction",
        "asymmetric-viscous",
        "constant-load",
        "centering-spring",
        "backlash",
        "compliance",
    }
    for name in ("backlash", "compliance"):
        eff = effects.get(name)
        assert eff.fitted_params(ctx) == eff.params + (effects.INERTIA_SHARE,)
        assert set(eff.bounds(ctx)) == set(eff.fitted_params(ctx))
        assert all(
            set(k for k in s if not k.startswith("load.")) == set(eff.fitted_params(ctx)) for s in eff.starts(ctx)
        )


REF_CASES = {
    "dead-time": ({}, {"delay": 0.01}, 0.01),
    "current-limit": ({"ilim": 3.0}, {"current_limit": 3.0}, 0.0),
    "inductance": ({"L": 0.012}, {"inductance": 0.012}, 0.0),
    "backlash": ({"bodies": 2, "gap": 0.15}, {"backlash": 0.15}, 0.0),
    "stribeck": ({"Ts_extra": 0.05, "ws": 2.0}, {"static_friction": 0.15, "stribeck_speed": 2.0}, 0.0),
    "asymmetric-friction": ({"Tcl_pos": 0.1, "Tcl_neg": 0.06}, {"coulomb_pos": 0.12, "coulomb_neg": 0.08}, 0.0),
    "asymmetric-viscous": (
        {"bl": 0.003, "bl_neg": 0.0012},
        {"viscous_pos": 0.003 + 2.0e-4, "viscous_neg": 0.0012 + 2.0e-4},
        0.0,
    ),
    "constant-load": ({"load": 0.03}, {"load": 0.03}, 0.0),
    "centering-spring": ({"k": 0.004, "x0": -5.0}, {"stiffness": 0.004, "center": -5.0}, 0.0),
    "compliance": ({"bodies": 1, "kc": 0.8, "dc": 0.001}, {"stiffness": 0.8, "damping": 0.001}, 0.0),
}


@pytest.mark.parametrize("name", sorted(REF_CASES))
@pytest.mark.slow
def test_simulate_runs_every_effect_as_the_independent_reference(name):
    """steerid's extended kernel against tests/support/reference_effects.py (fine Euler steps, two real bodies)."""
    model = _example_model()
    m = model.motor
    rp, params, delay = REF_CASES[name]
    base = dict(
        Jm=m.Jm, bm=m.b, Tcm=m.Tcf, Jl=0.05 / 25, bl=0.05 / 25, Tcl_pos=0.08, Tcl_neg=0.08, kt=m.kt, kg=m.kg, R=m.R
    )
    t = np.arange(0, 4.0, 0.005)
    breaks, vals = np.array([0, 0.2, 1.0, 1.5, 2.3, 3.0]), np.array([0, 12.0, 0, -8.0, 4.0, 0])
    h = 2e-6 if name in ("backlash", "compliance") else 4e-6
    ref = ref_simulate(t, breaks, vals, ref_params(**{**base, **rp}), delay, h, 0.0)
    th, _ = simulate_model(replace(model, extensions=(Extension(name, params),)), False, breaks, vals, t, 0.0)
    plain, _ = simulate_model(model, False, breaks, vals, t, 0.0)
    travel = np.ptp(ref)
    err = np.max(np.abs(th - ref))
    assert err < 0.005 * travel, f"{name}: {err / travel * 100:.3f} % of travel"
    assert np.max(np.abs(plain - ref)) > 5 * err, f"{name}: the effect is not what makes the difference"


def _diagnosed(tmp_path, effect, seed):
    sim, truth, _ = hidden_set(effect, seed)
    write_set(sim, tmp_path / "set")
    rset = read_set(tmp_path / "set")
    model = fit_load(rset, motor()).model  # the base model as fit-load hands it on
    return diagnose(rset, model), truth


def _named(d, effect):
    """The effect is the cause, or exactly tied with it (constant-load and asymmetric-friction are
    indistinguishable in a rigid model: the same torques while moving and the same break-away)."""
    first = d.rounds[0]
    return d.cause == effect or (effect in first.ties and first.winner is not None)


@pytest.mark.parametrize("seed", [1])  # more seeds, on whole sets through the pipeline: test_pipeline.py
@pytest.mark.parametrize(
    "effect", [e if e == "dead-time" else pytest.param(e, marks=pytest.mark.slow) for e in EFFECT_NAMES]
)  # make check: one effect
@pytest.mark.scorecard
def test_hidden_effect_is_found_and_measured(tmp_path, effect, seed):
    d, truth = _diagnosed(tmp_path, effect, seed)
    assert _named(d, effect), f"{effect} seed {seed}: diagnosed {d.cause} (ties {d.ties})"
    cand = next(c for c in d.rounds[0].candidates if c.name == effect)
    for k, v in truth.items():
        assert abs(cand.parameters[k] - v) <= 0.25 * abs(v), f"{effect}.{k}: {cand.parameters[k]:.4g} vs {v:.4g}"
    assert d.improvement_pct > 50
    assert [n for n, _ in d.found] == [d.cause]  # no second effect invented
    assert d.model.extension(d.cause) is not None


@pytest.mark.parametrize("seed", [1, pytest.param(3, marks=pytest.mark.slow)])
@pytest.mark.scorecard
def test_cogging_at_200_hz_is_found_though_its_ripple_is_not_significant(tmp_path, seed):
    """Six detents a revolution, 0.3-0.5 of the Coulomb friction, in 200 Hz open-loop steps: the speed ripple
    is below a count of speed quantisation (its periodic condition never reaches p < 1e-3), the base model's
    friction absorbs the detents' mean drag, and nothing else explains the data. The detent count the ripple
    hints at (6) is tried last, its period held for a first fit: cogging named, within 25 % and its period
    within 0.5 %."""
    d, truth = _diagnosed(tmp_path, "cogging", seed)
    assert not d.rounds[0].analysis_before.condition("position, periodic").structured  # (what made it hard)
    assert d.rounds[0].analysis_before.hint[0] == 6
    assert d.cause == "cogging" and [n for n, _ in d.found] == ["cogging"], d.verdict()
    p = d.parameters
    assert p["cogging_torque"] == pytest.approx(truth["cogging_torque"], rel=0.25)
    assert p["cogging_period"] == pytest.approx(truth["cogging_period"], rel=0.005)
    assert abs(math.remainder(p["cogging_phase"] - truth["cogging_phase"], 2 * math.pi)) < 0.3
    assert d.improvement_pct > 80


@pytest.mark.parametrize(
    "seed", [11, pytest.param(12, marks=pytest.mark.slow), pytest.param(13, marks=pytest.mark.slow)]
)
@pytest.mark.slow
def test_clean_sets_are_adequate(tmp_path, seed):
    d, _ = _diagnosed(tmp_path, None, seed)
    assert d.cause == "none" and not d.found, d.verdict()
    assert d.after == d.before and "adequate" in d.verdict()


@pytest.mark.slow
@pytest.mark.scorecard
def test_emps_direction_dependent_friction_and_its_gain_on_the_pulses():
    """Real data: the benchmark's authors report friction per direction with no offset (screw fatigue),
    Fv+ 166.71 and Fv- 240.42 N s/m; diagnose arrives at their model and gains on the pulses file."""
    rset = read_set(EMPS)
    model = fit_load(rset, holdout=("validation-pulses",)).model
    d = diagnose(rset, model, max_effects=1)  # the first round is the claim (the demo runs both)
    assert d.cause == "asymmetric-viscous", d.verdict()
    assert d.parameters["viscous_pos"] == pytest.approx(166.71, rel=0.10)
    assert d.parameters["viscous_neg"] == pytest.approx(240.42, rel=0.10)
    per = {k: (b, a) for k, b, a in d.heldout}
    before, after = per["validation-pulses"]
    assert 100 * (before - after) / before > 50
    # the symmetric-viscous explanations (a force offset, Coulomb friction per direction) come second
    first = d.rounds[0]
    other = {c.name: c for c in first.candidates}
    assert other["constant-load"].heldout_rms > 1.2 * other["asymmetric-viscous"].heldout_rms
    # the free run (MATLAB compare: from the start, never restarted) shows what the windowed figure hid: the
    # symmetric model drifts off driven by the logged force, the extended one follows the rig
    free = {r.id: (r, a) for r, a in zip(d.free_before, d.free_after)}
    before, after = free["validation-pulses"]
    assert before.position_fit_pct < 0 < 90 < after.position_fit_pct, (before.position_fit_pct, after.position_fit_pct)
    assert d.effects == ("asymmetric-viscous",) and "free run from each start" in d.verdict()


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_second_effect_is_found_after_the_first(tmp_path):
    """Two effects hidden at once: the second round finds the one the first left."""
    sim, truth, _ = hidden_set("dead-time", 1, also="centering-spring")
    write_set(sim, tmp_path / "set")
    rset = read_set(tmp_path / "set")
    d = diagnose(rset, fit_load(rset, motor()).model)
    found = dict(d.found)
    assert set(found) == {"dead-time", "centering-spring"}, d.verdict()
    assert found["dead-time"]["delay"] == pytest.approx(truth["delay"], rel=0.25)
    assert found["centering-spring"]["stiffness"] == pytest.approx(truth["stiffness"], rel=0.25)
    assert {e.name for e in d.model.extensions} == {"dead-time", "centering-spring"}
