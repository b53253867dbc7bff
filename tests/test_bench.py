"""calibrate-bench on simulated benches with known mass, loop and delay (not the paper's numbers).

The bench simulator is checked against an independent solve_ivp reference and the closed-form
frequency response; the calibration against the optimum that a brute-force search over the
simulated bench finds, through the whole path (plan -> recording set on disk -> reader -> calibrate).
"""

import math

import numpy as np
import pytest
from scipy import signal

from steerid.bench.calibrate import calibrate
from steerid.bench.criteria import amplitude_deviation_nominal, g_ff, harmonic_phase, phase_error, stiffness_error
from steerid.bench.model import BenchModel, bench_from_yaml, g_ff_model
from steerid.bench.sim import Sweep, feedback, guidance
from steerid.bench.tf import h1
from steerid.simulation.plan import simulate_plan
from steerid.errors import InputError
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from support.reference_bench import guidance_reference

QUIET = {"angle_rad": 0.0, "rack_m": 0.0, "force_N": 0.0}

# two benches unlike the paper's (200 kg, ~6 ms, 400 N/mm)
BENCHES = {
    "light-fast": dict(
        yaml={
            "moving_mass_kg": 170.0,
            "loop_frequency_Hz": 70.0,
            "loop_damping": 0.6,
            "delay_ms": 4.0,
            "ratio_mm_per_rad": 7.5,
            "gimbal_error": 0.04,
        },
        k=300.0,
        masses=[130, 150, 170, 190, 210],
        delays=[6.0, 7.5, 9.0, 10.5, 12.0],
    ),
    "heavy-slow": dict(
        yaml={
            "moving_mass_kg": 240.0,
            "loop_frequency_Hz": 45.0,
            "loop_damping": 0.8,
            "delay_ms": 2.5,
            "ratio_mm_per_rad": 9.0,
            "gimbal_error": 0.02,
        },
        k=250.0,
        masses=[190, 215, 240, 265, 290],
        delays=[8.0, 10.0, 12.0, 14.0, 16.0],
    ),
}
SWEEP = dict(duration_s=30.0, rate_hz=500.0, amplitude_deg=20.0)


@pytest.mark.slow
@pytest.mark.scorecard
def test_guidance_simulation_matches_an_independent_ode_reference():
    m = BenchModel(
        moving_mass=170,
        loop_frequency=70,
        loop_damping=0.6,
        delay=4e-3,
        ratio=8e-3,
        gimbal_error=0.03,
        gimbal_phase=0.2,
    )
    sw = Sweep(2.0, 1.0, 5.0, math.radians(20))
    d = guidance(m, sw, 300e3, 165.0, 0.008, 1000, np.random.default_rng(0), QUIET)
    ref = guidance_reference(
        d["time"],
        mass=170,
        loop_hz=70,
        zeta=0.6,
        delay=4e-3,
        k=300e3,
        mass_c=165,
        t_dc=0.008,
        A=math.radians(20),
        f0=1.0,
        f1=5.0,
        T=2.0,
        i0=8e-3,
        e=0.03,
        ph=0.2,
        hold=0.5 * m.period,
    )
    assert np.max(np.abs(d["force_meas"] - ref)) < 1e-4 * np.max(np.abs(ref))


@pytest.mark.parametrize("mass_c, t_dc", [(0.0, 0.0), (180.0, 0.0), (180.0, 0.009)])
def test_guidance_fft_ratio_is_the_closed_form_response(mass_c, t_dc):
    m = BenchModel(moving_mass=200, loop_frequency=50, loop_damping=0.7, delay=5e-3)
    d = guidance(m, Sweep(50.0, 0.1, 5.0, math.radians(20)), 400e3, mass_c, t_dc, 1000, np.random.default_rng(0), QUIET)
    f, G = g_ff(d["time"], d["rack_position"], d["force_meas"])
    Gm = g_ff_model(m, f, 400e3, mass_c, t_dc)
    # the whole-record FFT ratio of a sweep that stops at 5 Hz leaks about 1 % (docs/calibrate-bench.md's estimator)
    assert np.median(np.abs(G - Gm)) / 400e3 < 0.015
    assert stiffness_error(G, 400e3) == pytest.approx(stiffness_error(Gm, 400e3), rel=0.1, abs=0.01)


def test_uncompensated_bench_loses_stiffness_like_the_paper():
    """About 200 kg against 400 N/mm: -20 % by 3 Hz and -50 % by 5 Hz (Haas et al.)."""
    m = BenchModel(moving_mass=200, loop_frequency=80, loop_damping=0.7, delay=6e-3)
    G = g_ff_model(m, np.array([3.0, 5.0]), 400e3)
    loss = 1 - np.abs(G) / 400e3
    assert 0.15 < loss[0] < 0.25 and 0.4 < loss[1] < 0.6


def test_h1_agrees_with_scipy_welch_and_tolerates_output_noise():
    rng = np.random.default_rng(4)
    fs = 1000.0
    x = rng.normal(0, 1, 200_000)
    b, a = signal.butter(2, 30.0, fs=fs)
    y = signal.lfilter(b, a, x)
    yn = y + rng.normal(0, 1.0, x.size)  # noise as large as the output
    est = h1(np.arange(x.size) / fs, x, yn, resolution_hz=2.0, band=(2.0, 20.0))
    _, H = signal.freqz(b, a, worN=est.f, fs=fs)
    rel = (est.H - H) / H
    assert np.median(np.abs(rel)) < 0.07  # its standard error is about 0.035 per component
    assert abs(np.mean(rel.real)) < 0.01 and abs(np.mean(rel.imag)) < 0.01  # and no bias from the noise
    f, pxy = signal.csd(x, yn, fs=fs, nperseg=2048)
    _, pxx = signal.welch(x, fs=fs, nperseg=2048)
    ref = np.interp(est.f, f, (pxy / pxx).real)
    assert np.median(np.abs(est.H.real - ref)) < 0.05
    assert 0.3 < np.median(est.coherence) < 0.7  # |H|^2 / (|H|^2 + 1) about 0.5 at these frequencies


def test_harmonic_phase_is_unchanged_by_scaled_half_waves():
    t = np.arange(0, 30, 1e-3)
    sw = Sweep(30.0, 0.1, 5.0, 1.0)
    ph = sw.phase(t)[0]
    h = np.sin(ph)
    scaled = 40.0 + 300.0 * np.where(h >= 0, 1.3, 0.8) * h
    est = harmonic_phase(t, scaled, 40.0)
    assert np.max(np.abs(np.sin(est) - h)) < 0.01


def _plan(bench: dict, k: float, masses, delays, delay_mass: float, seed: int) -> dict:
    exps = [
        {
            "kind": "guidance-sweep",
            "id": "plain",
            "virtual_stiffness_N_per_mm": k,
            "compensation": {"inertia_mass_kg": 0, "delay_ms": 0},
            **SWEEP,
        }
    ]
    exps += [
        {
            "kind": "guidance-sweep",
            "id": f"ic-{mc:g}",
            "virtual_stiffness_N_per_mm": k,
            "compensation": {"inertia_mass_kg": mc, "delay_ms": 0},
            **SWEEP,
        }
        for mc in masses
    ]
    exps += [
        {
            "kind": "guidance-sweep",
            "id": f"dc-{td:g}",
            "virtual_stiffness_N_per_mm": k,
            "compensation": {"inertia_mass_kg": delay_mass, "delay_ms": td},
            **SWEEP,
        }
        for td in delays
    ]
    exps += [{"kind": "ratio-sweep", "id": "ratio", "lock_deg": 500, "duration_s": 60, "rate_hz": 50}]
    return {"name": "bench-test", "seed": seed, "bench": bench, "experiments": exps}


def _brute_force(m: BenchModel, k: float) -> tuple[float, ...]:
    """The optimum mass (1 kg grid, then 0.1 kg) and delay (0.1 ms grid, then 0.01 ms), each setting
    simulated on the bench, noise-free; and the errors uncompensated and at the optimum."""
    sw = Sweep(SWEEP["duration_s"], 0.1, 5.0, math.radians(SWEEP["amplitude_deg"]))

    def G(mc, td):
        d = guidance(m, sw, k, mc, td, SWEEP["rate_hz"], np.random.default_rng(0), QUIET)
        return g_ff(d["time"], d["rack_position"], d["force_meas"])[1]

    def search(fun, lo, hi, step):
        for _ in range(2):
            grid = np.arange(lo, hi + step / 2, step)
            errs = [fun(s) for s in grid]
            best = grid[int(np.argmin(errs))]
            lo, hi, step = best - step, best + step, step / 10
        return float(best), float(min(errs))

    mass, se = search(lambda mc: stiffness_error(G(mc, 0.0), k), 0.6 * m.moving_mass, 1.4 * m.moving_mass, 4.0)
    delay, pe = search(lambda td: phase_error(G(mass, td)), 0.0, 0.02, 0.0005)
    G0 = G(0.0, 0.0)
    return mass, delay, stiffness_error(G0, k), phase_error(G0), se, pe


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BENCHES))
@pytest.mark.scorecard
def test_calibration_finds_the_brute_force_optimum(tmp_path, name):
    spec = BENCHES[name]
    m = bench_from_yaml(spec["yaml"], "test")
    k = spec["k"] * 1e3
    mass_bf, delay_bf, se0, pe0, se_bf, pe_bf = _brute_force(m, k)
    # the paper's orders of magnitude: IC removes > 80 % of the stiffness error, IC + DC > 80 % of the phase error
    assert se_bf < 0.2 * se0 and pe_bf < 0.2 * pe0
    plan = _plan(spec["yaml"], spec["k"], spec["masses"], spec["delays"], round(mass_bf), seed=7)
    rs = read_set(write_set(simulate_plan(None, plan), tmp_path / name))
    res = calibrate(rs)
    assert res.mass_grid.value == pytest.approx(mass_bf, abs=5.0)
    assert res.model.mass == pytest.approx(mass_bf, abs=5.0)
    assert res.delay_grid.value == pytest.approx(delay_bf, abs=0.5e-3)
    assert res.model.delay == pytest.approx(delay_bf, abs=0.5e-3)
    assert not res.mass_grid.at_edge and not res.delay_grid.at_edge
    # the model's spread is honest: the miss is within three of its standard deviations or 1 kg
    assert abs(res.model.mass - mass_bf) < max(3 * res.model.mass_std, 1.0)
    # the recorded sweeps say the same as the brute force about the reduction
    plain = next(g for g in res.guidance if g.id == "plain")
    best_ic = min((g for g in res.guidance if g.t_dc == 0 and g.mass_c > 0), key=lambda g: g.stiffness_error)
    best_dc = min((g for g in res.guidance if g.t_dc > 0), key=lambda g: g.phase_error)
    assert best_ic.stiffness_error < 0.2 * plain.stiffness_error
    assert best_dc.phase_error < 0.2 * plain.phase_error
    # DCvar: nine breakpoints, the sweeps' and the model's tables agree within 0.5 ms
    assert [f for f, _ in res.table_grid] == [0.5 * i for i in range(1, 10)]
    for (_, a), (_, b) in zip(res.table_grid, res.model.table):
        assert a == pytest.approx(b, abs=0.5e-3)
    # ratio table with the universal-joint error, against the generating gear
    angles = np.array([a for a, _ in res.ratio])
    ratios = np.array([r for _, r in res.ratio])
    assert np.ptp(angles) > math.radians(800)
    assert np.max(np.abs(ratios / m.ratio_at(angles) - 1)) < 0.005
    assert np.ptp(ratios) / m.ratio > 1.5 * m.gimbal_error  # the gimbal error is in the table


@pytest.mark.scorecard
def test_calibration_from_one_uncompensated_sweep_alone(tmp_path):
    spec = BENCHES["light-fast"]
    plan = _plan(spec["yaml"], spec["k"], [], [], 0, seed=11)
    plan["experiments"] = plan["experiments"][:1]
    res = calibrate(read_set(write_set(simulate_plan(None, plan), tmp_path / "one")))
    assert res.mass_grid is None and res.delay_grid is None
    assert res.mass[1] == "model" and res.delay[1] == "model" and res.table[1] == "model"
    m = bench_from_yaml(spec["yaml"], "test")
    f = res.guidance[0].f
    from steerid.bench.fit import optimum_delay, optimum_mass

    true_mass = optimum_mass(m, f, spec["k"] * 1e3)
    assert res.mass[0] == pytest.approx(true_mass, abs=3.0)
    assert res.delay[0] == pytest.approx(optimum_delay(m, f, spec["k"] * 1e3, true_mass), abs=0.3e-3)
    assert res.model.stiffness_error[1] < 0.2 * res.model.stiffness_error[0]


RESONANT = {
    "moving_mass": 210.0,
    "loop_frequency": 80.0,
    "loop_damping": 0.7,
    "delay": 3e-3,
    "steering_stiffness": 90e3,
    "steering_damping": 4000.0,
}


def test_pvc_keeps_a_resonant_feedback_sweep_within_10_percent():
    m = BenchModel(**RESONANT)
    sw = Sweep(40.0, 0.1, 5.0, 400.0, 150.0)
    noise = {"force_N": 2.0}
    off = feedback(m, sw, 1000, np.random.default_rng(1), noise, pvc=False)
    on = feedback(m, sw, 1000, np.random.default_rng(1), noise, pvc=True)
    dev_off = amplitude_deviation_nominal(off["force_meas"], 20.0, 150.0, 400.0)
    dev_on = amplitude_deviation_nominal(on["force_meas"], 20.0, 150.0, 400.0)
    assert dev_off[0] > 25.0
    assert dev_on[1] < 10.0 and dev_on[2] == dev_off[2]  # every peak within +-10 %
    # the offset is not scaled: the measured mean stays at the offset
    assert np.mean(on["force_meas"]) == pytest.approx(150.0, abs=10.0)


@pytest.mark.scorecard
def test_calibrate_predicts_pvc_from_a_recorded_feedback_sweep(tmp_path):
    bench = {
        "moving_mass_kg": 210.0,
        "loop_frequency_Hz": 80.0,
        "loop_damping": 0.7,
        "delay_ms": 3.0,
        "steering_stiffness_N_per_mm": 90.0,
        "steering_damping_N_s_per_mm": 4.0,
    }
    fb = {"kind": "feedback-sweep", "amplitude_N": 400, "offset_N": 150, "duration_s": 40, "rate_hz": 1000}
    plan = {
        "seed": 5,
        "bench": bench,
        "experiments": [
            {**fb, "id": "off"},
            {**fb, "id": "on", "pvc": True},
            {
                "kind": "guidance-sweep",
                "id": "plain",
                "virtual_stiffness_N_per_mm": 400,
                "compensation": {"inertia_mass_kg": 0, "delay_ms": 0},
                **SWEEP,
            },
        ],
    }
    res = calibrate(read_set(write_set(simulate_plan(None, plan), tmp_path / "fb")))
    off, on = res.feedback
    assert off.deviation[0] > 25.0 and on.deviation[1] < 10.0  # measured, as recorded
    assert off.deviation_without[0] == pytest.approx(off.deviation[0], abs=3.0)  # the fitted bench replays it
    assert off.deviation_with[1] < 10.0 and on.deviation_with[1] < 10.0


def test_bench_parameters_are_checked_by_name():
    with pytest.raises(InputError, match="moving_mass"):
        bench_from_yaml({"moving_mass_kg": -1.0}, "plan: key 'bench'")
    with pytest.raises(InputError, match="masss_kg"):
        bench_from_yaml({"masss_kg": 200.0}, "plan: key 'bench'")
    with pytest.raises(InputError, match="rate_hz"):
        simulate_plan(None, {"experiments": [{"kind": "guidance-sweep", "rate_hz": 3000.0}]})
    with pytest.raises(InputError, match="needs a model"):
        simulate_plan(None, {"experiments": [{"kind": "motor-step", "voltages_V": [1.0]}]})


def test_the_guidance_jacobian_is_the_derivative_of_the_model():
    """g_ff_jacobian against scipy's central differences of g_ff_model, with compensation on."""
    from scipy.optimize._numdiff import approx_derivative
    from dataclasses import replace
    from steerid.bench.model import g_ff_jacobian

    f = np.linspace(0.5, 30.0, 60)
    base = BenchModel(moving_mass=180.0, loop_frequency=42.0, loop_damping=0.6, delay=4e-3)
    x0 = np.array([base.moving_mass, base.loop_frequency, base.loop_damping, base.delay])
    names = ("moving_mass", "loop_frequency", "loop_damping", "delay")

    def g(x):
        G = g_ff_model(replace(base, **dict(zip(names, x))), f, 4e5, 150.0, 2e-3)
        return np.concatenate([G.real, G.imag])

    num = approx_derivative(g, x0, method="3-point", rel_step=1e-6)
    Ja = g_ff_jacobian(base, f, 4e5, 150.0, 2e-3)
    exact = np.concatenate([Ja.real, Ja.imag])
    assert np.allclose(exact, num, rtol=1e-5, atol=1e-6 * np.max(np.abs(num), axis=0))
