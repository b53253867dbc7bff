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
BENCHES = {"ff-pi, frame 25 Hz": dict(FF_PI, frame=(25.0, 0.05), frame_mass=100.0),
           "ff-pi, frame 70 Hz": dict(FF_PI, frame=(70.0, 0.05), frame_mass=100.0),
           "ff-pi weak, frame 40 Hz": dict(WEAK, frame=(40.0, 0.05), frame_mass=100.0)}


def test_the_time_domain_bench_is_its_closed_form():
    """The integrator against the bench's G_FF in closed form (rigid: tests/support/bench_benches.py's, written
    separately; with the frame: td_bench.closed_form): within 0.3 % of k_virt at every bin of the band, with the
    inertia and delay compensation on. (A zero-order hold of the speed in the acceleration filter was 1 % off
    at 4.5 Hz: the speed is taken linear over a step.)"""
    for b in (FF_PI, WEAK, *BENCHES.values()):
        f, G = td_bench.g_ff(b, K, 150.0, 0.004)
        ref = bench_benches.g_ff(f, b, K, 150.0, 0.004) if "frame" not in b else td_bench.closed_form(f, b, K, 150.0,
                                                                                                         0.004)
        assert np.max(np.abs(G - ref)) / K < 3e-3


@pytest.mark.slow
@pytest.mark.parametrize("name", list(BENCHES))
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
