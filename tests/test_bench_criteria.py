"""The docs/calibrate-bench.md criteria against closed forms (foundations)."""

import math

import numpy as np
import pytest

from steerid.bench.criteria import (
    amplitude_deviation,
    delay_table,
    g_ff,
    optimum_between,
    peaks,
    phase_error,
    pvc_reference,
    pvc_update,
    stiffness_error,
)


def _sweep(fs=1000.0, T=50.0, f0=0.1, f1=5.0):
    t = np.arange(int(T * fs)) / fs
    phase = 2 * math.pi * (f0 * t + (f1 - f0) / (2 * T) * t**2)
    return t, np.sin(phase), phase


def test_g_ff_of_a_delayed_spring_is_its_stiffness_and_phase_lag():
    t, x, phase = _sweep()
    k, tau = 400.0, 0.006
    F = k * np.interp(t - tau, t, x)  # F(t) = k x(t - tau)
    f, G = g_ff(t, x, F)
    assert f.min() >= 0.5 and f.max() <= 4.5
    assert np.median(np.abs(np.abs(G) / k - 1)) < 0.01
    lag = -np.angle(G) / (2 * math.pi * f)
    assert np.median(lag) == pytest.approx(tau, rel=0.05)
    assert stiffness_error(k * np.ones(5), k) == 0.0 and phase_error(np.ones(5)) == 0.0


def test_optimum_between_grid_points_is_the_parabola_vertex():
    m = np.array([150.0, 175.0, 200.0, 225.0, 250.0])
    err = 3.0 * (m - 211.3) ** 2 + 7.0
    assert optimum_between(m, err) == pytest.approx(211.3, abs=1e-9)
    assert optimum_between(m[::-1], err[::-1]) == pytest.approx(211.3, abs=1e-9)  # any order


def test_delay_table_finds_a_frequency_dependent_delay():
    f = np.linspace(0.5, 4.5, 81)
    true = 0.0056 + (f - 0.5) * (0.0062 - 0.0056) / 4.0  # like the paper: 5.6 ms -> 6.2 ms
    G = {d: np.exp(-1j * 2 * math.pi * f * (true - d)) for d in (0.004, 0.005, 0.006, 0.007, 0.008)}
    table = delay_table(f, G)
    assert [fb for fb, _ in table] == [0.5 * k for k in range(1, 10)]
    for fb, d in table:
        assert d == pytest.approx(0.0056 + (fb - 0.5) * 0.0006 / 4.0, abs=5e-5)


def test_peak_detector_ignores_noise_below_the_threshold():
    rng = np.random.default_rng(3)
    t = np.linspace(0, 10, 5001)
    y = 100 * np.sin(2 * math.pi * 0.5 * t) + 20 + rng.normal(0, 2.0, t.size)
    hi, lo = peaks(y, threshold=20.0)
    assert len(hi) == 5 and len(lo) == 5
    assert np.all(np.abs(y[hi] - 120) < 10) and np.all(np.abs(y[lo] + 80) < 10)


def test_pvc_restores_the_amplitude_of_a_loop_that_loses_gain():
    """A bench whose force loop passes 70 % of the high and 80 % of the low half-waves."""
    t = np.linspace(0, 4, 4001)
    offset = 50.0
    ref = offset + 100 * np.sin(2 * math.pi * 1.0 * t)
    lam_hi = lam_lo = 1.0

    def bench(r):
        h = r - offset
        return offset + np.where(h >= 0, 0.7, 0.8) * h

    before = amplitude_deviation(ref, bench(ref), 10.0, offset)
    assert before > 19
    for _ in range(3):
        cmd = pvc_reference(ref, offset, lam_hi, lam_lo)
        meas = bench(cmd)
        hr, lr = peaks(ref, 10.0)
        hm, lm = peaks(meas, 10.0)
        lam_hi, lam_lo = pvc_update(lam_hi, lam_lo, ref[hr[0]], meas[hm[0]], ref[lr[0]], meas[lm[0]], offset)
    after = amplitude_deviation(ref, bench(pvc_reference(ref, offset, lam_hi, lam_lo)), 10.0, offset)
    assert after < 1.0
    assert lam_hi == pytest.approx(1 / 0.7, rel=1e-3) and lam_lo == pytest.approx(1 / 0.8, rel=1e-3)


def test_ratio_table_keeps_the_gimbal_error():
    """rack = r0 (phi + e sin 2 phi): the ratio r0 (1 + 2 e cos 2 phi) varies twice per revolution."""
    from steerid.bench.criteria import ratio_table

    r0, e = 8.0, 0.03  # mm per rad, gimbal error amplitude
    phi = np.linspace(-8.0, 8.0, 20001)  # lock to lock, about +-460 degrees
    rng = np.random.default_rng(5)
    rack = r0 * (phi + e * np.sin(2 * phi)) + rng.normal(0, 0.002, phi.size)
    table = ratio_table(phi, rack)
    assert len(table) > 80
    for a, ratio in table:
        assert ratio == pytest.approx(r0 * (1 + 2 * e * math.cos(2 * a)), rel=0.005)
