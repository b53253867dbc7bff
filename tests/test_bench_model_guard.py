"""The one-sweep bench model's answer is an answer only where it holds: a feed-forward + PI force loop (a
structure the bench model does not have, written here in closed form, independent of steerid.bench.model),
a frame mode inside the band, and a collapsed fit."""

from dataclasses import replace

import numpy as np
import pytest

from steerid.bench.calibrate import _model, _over_repeats, _withheld, calibrate
from steerid.bench.criteria import stiffness_error
from steerid.io.recordings import read_set
from support import ROOT

K = 1e5  # N/m: a 100 N/mm virtual spring


def _g_ff(f, m, kff, kp, ki, tau, lag, mc=0.0, frame=None):
    """G_FF of a bench whose force loop is feed-forward plus PI around an actuator with delay and lag:
    G_L = (kff + C) P / (1 + C P), C = kp + ki/s, P = exp(-s tau) / (lag s + 1); optionally a frame mode."""
    s = 2j * np.pi * f
    P = np.exp(-s * tau) / (lag * s + 1)
    C = kp + ki / s
    G = (kff + C) * P / (1 + C * P) * (K + mc * (2 * np.pi * f) ** 2) - m * (2 * np.pi * f) ** 2
    if frame is not None:
        fr, zeta = frame
        G = G / (1 - (f / fr) ** 2 + 2j * zeta * f / fr)
    return G


@pytest.fixture(scope="module")
def sweep():
    return calibrate(read_set(ROOT / "recordings" / "bench-example")).guidance[0]


BENCHES = [
    (200, 1.0, 0.3, 20, 6e-3, 1.5e-3),
    (175, 1.0, 0.2, 10, 8e-3, 2e-3),
    (216, 0.9, 0.5, 30, 4e-3, 1e-3),
    (190, 1.0, 0.1, 5, 5e-3, 1e-3),
    # a weak PI, and a feed-forward gain of 0.9 (a structure without a free static gain fits it 4.5 % off
    # and its mass 228 kg against the brute force's 248)
    (200, 1.0, 0.05, 2, 6e-3, 1.5e-3),
    (216, 0.9, 0.1, 3, 4e-3, 1e-3),
]


@pytest.mark.parametrize("bench", BENCHES)
@pytest.mark.scorecard
def test_a_feed_forward_pi_bench_gets_the_brute_force_mass_or_none(sweep, bench):
    """The force loop's structure is chosen by held-out bands; its optimum against the brute force on the
    closed form. Measured: within 0.6-2 % of it (e.g. 244.0 against 247.8 kg, 170.6 against 172.7 kg, where
    the second-order structure alone gave 228.3 and 168.0), within three of the stated std; never withheld."""
    f = sweep.f
    grid = np.arange(100.0, 300.0, 0.1)
    best = grid[int(np.argmin([stiffness_error(_g_ff(f, *bench, mc=mc), K) for mc in grid]))]
    rng = np.random.default_rng(0)
    G = _g_ff(f, *bench) + rng.normal(0, 300, f.shape) + 1j * rng.normal(0, 300, f.shape)
    mo = _model(replace(sweep, id="pi", G=G, k_virt=K, mass_c=0.0, t_dc=0.0), np.random.default_rng(1))
    assert {r.name for r in mo.structures} >= {"second-order", "feed-forward + PI"}
    if mo.usable:
        assert abs(mo.mass - best) < max(3 * mo.mass_std, 0.025 * best), (mo.structure, mo.mass, mo.mass_std, best)
        assert mo.mass_std >= mo.mass_std_jackknife
    else:
        assert mo.withheld


@pytest.mark.scorecard
def test_the_example_bench_keeps_its_structure_and_answer(sweep):
    """The shipped bench (a second-order loop): that structure chosen, the mass 202.8 kg as before; its std now
    carries the other structures that explain the sweep (feed-forward + PI puts 185.7 kg): 8.6 kg, where the
    bootstrap alone said 2.8 and the band jackknife 0.6."""
    plain = next(
        g for g in calibrate(read_set(ROOT / "recordings" / "bench-example")).guidance if g.mass_c == 0 and g.t_dc == 0
    )
    mo = _model(plain, np.random.default_rng(0))
    assert mo.structure == "second-order" and mo.usable
    assert mo.mass == pytest.approx(202.8, abs=1.0) and 4.0 < mo.mass_std < 15.0
    assert mo.mass_std == pytest.approx(mo.mass_std_structures) and mo.mass_std_jackknife < mo.mass_std


@pytest.mark.slow
@pytest.mark.scorecard
def test_an_unknown_structure_frame_and_gain_error_stay_within_the_stated_std(sweep):
    """Closed-form benches (three feed-forward + PI loops x load-cell gain 1 and 0.99 x no frame and a frame
    mode at 25 Hz; docs/calibrate-bench.md has all 27 with gain 1.01 and a 70 Hz frame): the answer against the
    brute force on the measured criteria, every one within two of its stated std (measured: at most 1.7 over
    the 27). With the chosen structure's bootstrap alone, 4-16 stds off on the frame modes: a structure that
    fits at the noise can still split G_FF wrongly into loop and mass."""
    f = sweep.f
    grid = np.arange(50.0, 350.0, 0.2)
    z = []
    for bench in ((200, 1.0, 0.3, 20, 6e-3, 1.5e-3), (216, 0.9, 0.1, 3, 4e-3, 1e-3), (175, 1.0, 0.2, 10, 8e-3, 2e-3)):
        for gain in (1.0, 0.99):
            for frame in (None, (25.0, 0.05)):

                def g(mc):
                    return gain * _g_ff(f, *bench, mc=mc, frame=frame)

                best = grid[int(np.argmin([stiffness_error(g(mc), K) for mc in grid]))]
                rng = np.random.default_rng(0)
                G = g(0.0) + rng.normal(0, 300, f.shape) + 1j * rng.normal(0, 300, f.shape)
                mo = _model(replace(sweep, id="b", G=G, k_virt=K, mass_c=0.0, t_dc=0.0), np.random.default_rng(1))
                if mo.usable:
                    z.append((mo.mass - best) / mo.mass_std)
    assert len(z) >= 10 and max(abs(v) for v in z) <= 2.0, z


@pytest.mark.slow
def test_a_frame_mode_in_the_band_withholds_the_model_answer(sweep):
    G = _g_ff(sweep.f, 200, 1.0, 0.3, 20, 6e-3, 1.5e-3, frame=(3.0, 0.05))
    mo = _model(replace(sweep, id="frame", G=G, k_virt=K, mass_c=0.0, t_dc=0.0), np.random.default_rng(1))
    # the frame structure explains the sweep (held-out bands), and no compensation puts the mass at the
    # omega^2 term with a frame resonance inside the band: withheld, the reason named
    assert mo.structure == "second-order, gain + frame"
    assert not mo.usable and ("collapsed" in mo.withheld or "explains the sweep poorly" in mo.withheld)


def test_a_collapsed_fit_is_withheld_not_answered():
    """The independent benches users reported: 0.000596 +- 5e-5 kg where the omega^2 term says 200 kg."""
    why = _withheld(0.01, 0.000596, 5e-5, 6e-3, 5e-5, 200.0)
    assert why and "collapsed" in why
    assert _withheld(0.01, 202.8, 2.7, 7.24e-3, 1e-4, 210.1) is None  # the shipped bench's figures
    assert "not determined" in _withheld(0.01, 20.0, 25.0, 7e-3, 1e-4, 25.0)


@pytest.mark.slow
def test_repeated_sweeps_check_the_model_answer(sweep):
    """Two uncompensated sweeps of one bench (new noise): the answer's std covers their spread; two sweeps that
    disagree (the second of a bench 25 % heavier: the rig changed between them) widen it past the answer's
    own spread, named in std_sweeps."""
    bench = (200, 1.0, 0.3, 20, 6e-3, 1.5e-3)

    def sweep_of(b, seed):
        rng = np.random.default_rng(seed)
        G = _g_ff(sweep.f, *b) + rng.normal(0, 300, sweep.f.shape) + 1j * rng.normal(0, 300, sweep.f.shape)
        return replace(sweep, id=f"s{seed}", G=G, k_virt=K, mass_c=0.0, t_dc=0.0)

    first = sweep_of(bench, 0)
    mo = _model(first, np.random.default_rng(1))
    same = _over_repeats(mo, first, [sweep_of(bench, 1), sweep_of(bench, 2)])
    assert same.sweeps == ("s0", "s1", "s2") and np.isfinite(same.mass_std_sweeps)
    assert same.mass == mo.mass and same.mass_std >= max(mo.mass_std, same.mass_std_sweeps)
    heavier = _over_repeats(mo, first, [sweep_of((250,) + bench[1:], 3)])
    assert heavier.mass_std_sweeps > 10.0 and heavier.mass_std >= heavier.mass_std_sweeps
