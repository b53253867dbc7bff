"""Rigs shaped like the measured ones users reported (tests/support/real_like.py), end to end through the
commands' steps: a pendulum whose torque estimate carries single-sample spikes (diagnose used to stop with exit 3 in
the kernel; fit-load, without gravity, answered an inertia 3.5x the published one), and replicate torque-step runs whose
friction differs run to run (the rig's repeatability, not its sensor noise, is the floor)."""

import yaml
import pytest

from steerid import steps
from steerid.io.writeset import write_set

from support.real_like import pendulum_set, torque_step_set


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_spiky_pendulum_is_diagnosed_as_gravity_with_its_published_inertia(tmp_path):
    sim, pl = pendulum_set(0, duration=8.0)
    folder = tmp_path / sim.name
    write_set(sim, folder)
    run = steps.fit_load_step(folder, None, tmp_path / "model.yaml")
    assert run.exit_code == 0
    model = yaml.safe_load((tmp_path / "model.yaml").read_text())
    assert any("input outlier" in n for n in model["notes"])  # said, not silently repaired
    assert any("free-run position fit only" in w for w in model["warnings"])  # the base model is wrong: it says so
    run = steps.diagnose_step(folder, tmp_path / "model.yaml", tmp_path / "diagnosis.yaml")
    assert run.exit_code == 0, run
    d = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())
    assert d["diagnosis"]["cause"] == "gravity", d["diagnosis"]["verdict"]
    assert d["diagnosis"]["effects"] == ["gravity"]
    p = d["diagnosis"]["parameters"]
    assert p["gravity_torque"] == pytest.approx(pl["G"], rel=0.05)
    assert abs(p["zero_angle"] - pl["zero"]) < 0.05
    assert d["model"]["load"]["J"]["value"] == pytest.approx(pl["J"], rel=0.05)
    assert d["diagnosis"]["free_run"]["after"]["median_fit_pct"] > 90


@pytest.mark.slow
@pytest.mark.scorecard
def test_replicates_whose_friction_differs_run_to_run_set_the_floor(tmp_path):
    """Three runs of each of two torque-step sequences, the friction drawn +-10 % per run: the replicates repeat
    to far more than the encoder's noise, the verdict is judged against that, and the base model (right in
    structure) is adequate at the rig's repeatability rather than 'unexplained, thousands of noise floors'."""
    sim, _ = torque_step_set(
        3,
        replicates=3,
        rate=500.0,
        duration=12.0,
        run_to_run=0.1,
        plant=dict(tc_neg=0.012, b_neg=9.5e-5, tc_pos=0.012),
        levels=((0.03, 1.3), (-0.03, 1.4)),
    )
    folder = tmp_path / sim.name
    write_set(sim, folder)
    assert steps.fit_load_step(folder, None, tmp_path / "model.yaml").exit_code == 0
    run = steps.diagnose_step(folder, tmp_path / "model.yaml", tmp_path / "diagnosis.yaml")
    d = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())["diagnosis"]
    rep = d["repeatability"]
    assert d["repeatability_floor"] == pytest.approx(rep["value"])
    assert sorted(len(g) for g in rep["groups"]) == [3, 3]
    assert rep["value"] > 10 * d["noise_floor"]
    assert d["floor"] == {"value": pytest.approx(rep["value"]), "judged_against": "repeatability floor"}
    assert "repeatability" in d["verdict"]
    assert d["cause"] == "none", d["verdict"]
    assert run.exit_code == 0


@pytest.mark.slow
@pytest.mark.scorecard
def test_torque_steps_with_friction_per_direction_in_both_parts(tmp_path):
    """The measured torque-driven motor (catalogue J 1.2e-4; forward Coulomb 0.037 N m and viscous 9.5e-5, backward
    0.003 and 1.75e-4), one run of each of four torque-step sequences at 500 Hz: the base model's windowed fit
    hides an inertia 8x too large; the pair is named, fitted together, and the inertia comes out at the catalogue's."""
    sim, pl = torque_step_set(0, replicates=1, rate=500.0, duration=12.0)
    folder = tmp_path / sim.name
    write_set(sim, folder)
    fit = steps.fit_load_step(folder, None, tmp_path / "model.yaml")
    model = yaml.safe_load((tmp_path / "model.yaml").read_text())
    # (the base model's Coulomb friction ends at its bound 0: no answer, exit 1, and diagnose names what it lacks)
    assert fit.exit_code == 1 and "bound" in fit.error and model["fit"]["no_answer"]
    assert any("the model settles at" in w for w in model["warnings"])  # the base model's steady speeds are off
    run = steps.diagnose_step(folder, tmp_path / "model.yaml", tmp_path / "diagnosis.yaml")
    assert run.exit_code == 0
    doc = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())
    d = doc["diagnosis"]
    assert set(d["effects"]) in (
        {"asymmetric-friction", "asymmetric-viscous"},
        {"constant-load", "asymmetric-viscous"},
    ), d["verdict"]  # (the same model)
    ext = {e["name"]: e["parameters"] for e in doc["model"]["extensions"]}
    assert ext["asymmetric-viscous"]["viscous_pos"] == pytest.approx(pl["b_pos"], rel=0.03)
    assert ext["asymmetric-viscous"]["viscous_neg"] == pytest.approx(pl["b_neg"], rel=0.03)
    if "asymmetric-friction" in ext:
        assert ext["asymmetric-friction"]["coulomb_pos"] == pytest.approx(pl["tc_pos"], rel=0.03)
        assert ext["asymmetric-friction"]["coulomb_neg"] == pytest.approx(pl["tc_neg"], abs=0.03 * pl["tc_pos"])
    assert doc["model"]["load"]["J"]["value"] == pytest.approx(pl["J"], rel=0.05)
    assert d["free_run"]["after"]["median_fit_pct"] > 95
    assert any(c["qualifies"] for c in d["combinations"])


@pytest.mark.slow
def test_same_input_with_its_cheap_refusal_is_the_plain_definition():
    """The probe that refuses most pairs from 64 samples never changes an answer: against the definition
    (the 0.999 quantile of |a - b| within 1 % of the span plus six times the two logs' noise) on random pairs,
    spikes included."""
    import numpy as np
    from steerid.core import repeat as R

    rng = np.random.default_rng(1)
    same = 0
    for _ in range(3000):
        n = int(rng.integers(3, 3000))
        a = rng.normal(size=n) * rng.choice([0.001, 0.01, 1])
        b = a + rng.normal(size=n) * rng.choice([0, 1e-4, 1e-2, 1])
        if rng.random() < 0.5:
            idx = rng.integers(0, n, int(rng.integers(0, max(2, n // 200))))
            b[idx] += rng.normal(size=idx.size) * 10
        span = max(np.max(np.abs(a)), np.max(np.abs(b)))
        tol = R.SAME_INPUT * span + 6 * np.hypot(R._noise(a), R._noise(b))
        want = bool(np.quantile(np.abs(a - b), 0.999) <= tol)
        assert R.same_input(a, b) == want
        same += want
    assert 300 < same < 2700  # both answers drawn often
