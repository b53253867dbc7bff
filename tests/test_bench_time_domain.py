"""calibrate-bench on a time-domain reference bench with the frame as a second body (tests/support/td_bench.py:
integrated at 25 us, no steerid.bench code): the actuator's stator on a frame of 100 kg at 25, 40 or 70 Hz, its
encoder measuring the mover against the stator. Every answer against the brute force on the bench itself (the
compensation that minimises the criteria on its own simulated sweeps)."""

import warnings

import numpy as np
import pytest

from steerid.bench.calibrate import calibrate
from support import bench_benches, td_bench

K = 1e5
FF_PI = dict(loop="ff-pi", m=200, kff=1.0, kp=0.3, ki=20, tau=6e-3, lag=1.5e-3)
WEAK = dict(loop="ff-pi", m=216, kff=0.9, kp=0.1, ki=3, tau=4e-3, lag=1e-3)
BENCHES = {
    "ff-pi, frame 25 Hz": dict(FF_PI, frame=(25.0, 0.05), frame_mass=100.0),
    "ff-pi, frame 70 Hz": dict(FF_PI, frame=(70.0, 0.05), frame_mass=100.0),
    "ff-pi weak, frame 40 Hz": dict(WEAK, frame=(40.0, 0.05), frame_mass=100.0),
}


def test_the_time_domain_bench_is_its_closed_form():
    """The integrator against the bench's G_FF in closed form (rigid: tests/support/bench_benches.py's, written
    separately; with the frame: td_bench.closed_form): within 0.3 % of k_virt at every bin of the band, with the
    inertia and delay compensation on. (A zero-order hold of the speed in the acceleration filter was 1 % off
    at 4.5 Hz: the speed is taken linear over a step.)"""
    for b in (FF_PI, WEAK, *BENCHES.values()):
        f, G = td_bench.g_ff(b, K, 150.0, 0.004)
        ref = (
            bench_benches.g_ff(f, b, K, 150.0, 0.004)
            if "frame" not in b
            else td_bench.closed_form(f, b, K, 150.0, 0.004)
        )
        assert np.max(np.abs(G - ref)) / K < 3e-3


@pytest.mark.slow
@pytest.mark.parametrize("name", list(BENCHES))
@pytest.mark.scorecard
def test_calibrate_bench_on_a_frame_that_moves(name):
    """Measured (mass kg / delay ms: brute force, sweeps, model +- std): 25 Hz 170.60 / 7.86, 170.41 / 8.16,
    126.1 +- 30.2 / 5.92 +- 1.68; 70 Hz 171.69 / 8.22, 171.38 / 8.59, 131.8 +- 30.2 / 5.80 +- 1.71; weak loop
    at 40 Hz 247.17 / 12.62, 247.39 / 11.68, 245.1 +- 10.4 / 13.09 +- 1.50. The sweeps within 0.5 % of the
    brute force's mass and 1 ms of its delay (the delay is found at the middle mass of the grid, as on the
    closed-form benches); the model within 2.5 of its stated std, or withheld with a reason."""
    b = BENCHES[name]
    mass_bf, delay_bf = td_bench.brute_force(b, K)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = calibrate(td_bench.bench_set(b, K, [150, 175, 200, 225, 250], [0, 4, 8, 12], 7))
    assert res.mass[1] == "sweeps" and res.mass[0] == pytest.approx(mass_bf, abs=max(1.0, 0.005 * mass_bf))
    assert res.delay[0] == pytest.approx(delay_bf, abs=1.0e-3)
    mo = res.model
    if mo.usable:
        assert abs(mo.mass - mass_bf) <= 2.5 * mo.mass_std, (mo.structure, mo.mass, mo.mass_std, mass_bf)
        assert abs(mo.delay - delay_bf) <= 2.5 * mo.delay_std, (mo.delay, mo.delay_std, delay_bf)
    else:
        assert mo.withheld


def _feedback_set(b: dict, amp: float, off: float, thr: float):
    """A set of one uncompensated guidance sweep and one feedback sweep (PVC off, logged at 1 kHz, 2 N of noise) of
    the time-domain bench ``b``."""
    import pandas as pd

    import steerid

    st = int(round(1.0 / (1000.0 * td_bench.DT)))
    t, ref, meas = td_bench.feedback_sweep(b, amp, off, 40.0, False, thr)
    meas_l = meas[::st] + np.random.default_rng(3).normal(0.0, 2.0, meas[::st].shape)
    tg, xe, frg, fm, delta = td_bench.logged(b, K, 0.0, 0.0, 5)
    frames = {
        "fb": pd.DataFrame({"time_s": t[::st], "force_ref_N": ref[::st], "force_meas_N": meas_l}),
        "g00": pd.DataFrame(
            {
                "time_s": tg,
                "steering_angle_deg": np.degrees(delta),
                "rack_position_mm": 1e3 * xe,
                "force_ref_N": frg,
                "force_meas_N": fm,
            }
        ),
    }
    exps = [
        {"id": "fb", "kind": "feedback-sweep", "amplitude_N": amp, "offset_N": off},
        {
            "id": "g00",
            "kind": "guidance-sweep",
            "virtual_stiffness_N_per_mm": K / 1e3,
            "compensation": {"inertia_mass_kg": 0.0, "delay_ms": 0.0},
        },
    ]
    return steerid.recording_set(frames, rig={}, experiments=exps, name="time-domain feedback"), meas_l


@pytest.mark.parametrize("f_steer, zeta", [(2.9, 0.35), (3.5, 0.25)])
@pytest.mark.scorecard
def test_pvc_on_the_time_domain_bench(f_steer, zeta):
    """A feedback sweep (400 N about 150 N, 0.5-5 Hz over 40 s) on the time-domain bench with the steering as a
    spring-damper resonating in the band. calibrate-bench, from the sweep recorded without PVC: the measured
    deviation as the reference's own peak detector finds it (written from the definition in
    docs/calibrate-bench.md: within 0.5 points), its simulation on the fitted bench without PVC against the
    recording, and with PVC against the
    reference bench running peak value control itself (the brute force: the controller on the true bench).
    Measured: 30.7 / 30.8 % measured, 32.2 % simulated; with PVC 1.34 % simulated, 1.63 % on the reference
    bench (2.9 Hz, zeta 0.35); 51.5 / 51.5, 55.7; 1.43 against 1.76 % (3.5 Hz, zeta 0.25)."""
    import math

    m = 200.0
    ks = m * (2 * math.pi * f_steer) ** 2
    b = dict(WEAK, m=m, ks=ks, cs=2 * zeta * math.sqrt(ks * m))
    amp, off, thr = 400.0, 150.0, 20.0
    rs, meas = _feedback_set(b, amp, off, thr)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fb = calibrate(rs, pvc_threshold=thr / amp).feedback[0]
    mine = td_bench.peak_deviation(meas, off, amp, thr)
    assert fb.deviation[0] == pytest.approx(mine[0], abs=0.5) and abs(fb.deviation[2] - mine[2]) <= 2
    assert fb.deviation_without[0] == pytest.approx(fb.deviation[0], rel=0.15)
    st = int(round(1.0 / (1000.0 * td_bench.DT)))
    _, _, on = td_bench.feedback_sweep(b, amp, off, 40.0, True, thr)
    ref_on = td_bench.peak_deviation(on[::st], off, amp, thr, skip=500)  # (the first half second: the offset's step)
    assert ref_on[0] < 0.1 * fb.deviation[0]  # PVC works on the true bench
    assert fb.deviation_with[0] == pytest.approx(ref_on[0], abs=1.0)


@pytest.mark.slow
@pytest.mark.scorecard
def test_the_dcvar_table_and_a_drifting_cell_on_a_frame_that_moves():
    """The frequency-dependent delay table (breakpoints 0.5-4.5 Hz, bins within +-0.25 Hz) from delay sweeps at
    0-28 ms on the 25 Hz frame bench, against the brute force per breakpoint on the bench itself at the same
    inertia-compensation mass (golden section on its simulated sweeps): within 0.2 ms from 1.5 Hz on where the
    grid brackets the optimum (below, the bins carry little phase, as on the closed-form benches). And the 40 Hz
    frame bench with a load cell that drifts 40 N over the record and reads 1 % high: the sweeps' mass within
    0.5 % of the brute force of the bench as its cell reads it."""
    b = BENCHES["ff-pi, frame 25 Hz"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = calibrate(td_bench.bench_set(b, K, [150, 175, 200, 225, 250], [0, 4, 8, 12, 16, 20, 24, 28], 7))
    mc = res.delay_grid.held
    f, _ = td_bench.g_ff(b, K, mc, 0.0)

    def brute(fb):
        sel = np.abs(f - fb) <= 0.25 + 1e-12
        return td_bench._golden(
            lambda td: float(np.sum(np.angle(td_bench.g_ff(b, K, mc, td)[1][sel]) ** 2)), 0.0, 0.04, 2e-6
        )

    edge = res.delay_grid.settings[-1]
    checked = 0
    for fb, d in res.table_grid:
        if fb >= 1.5:
            bf = brute(fb)
            if bf < edge - 1e-9:
                assert d == pytest.approx(bf, abs=0.2e-3), (fb, d, bf)
                checked += 1
    assert checked >= 5
    b40 = BENCHES["ff-pi weak, frame 40 Hz"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = calibrate(
            td_bench.bench_set(b40, K, [200, 225, 250, 275, 300], [0, 4, 8, 12], 7, drift_N=40.0, gain=1.01)
        )
    mass_bf, _ = td_bench.brute_force(b40, K, gain=1.01)
    assert res.mass[0] == pytest.approx(mass_bf, abs=max(1.0, 0.005 * mass_bf)), (res.mass, mass_bf)
