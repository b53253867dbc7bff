"""calibrate-bench on reference benches it was not written for (tests/support/bench_benches.py: closed-form
physics, no steerid.bench code): two feed-forward + PI force loops and a second-order loop, each clean, with a
load cell drifting 40 N over the record, reading 1 % high, and with a frame mode at 40 Hz; 15 N of noise. Every
answer against the brute-force optimum of the bench as its load cell reads it."""

import warnings

import numpy as np
import pytest

from steerid.bench.calibrate import calibrate
from support.bench_benches import bench_set, brute_force

K = 1e5
BENCHES = {
    "ff-pi": dict(loop="ff-pi", m=200, kff=1.0, kp=0.3, ki=20, tau=6e-3, lag=1.5e-3),
    "ff-pi weak": dict(loop="ff-pi", m=216, kff=0.9, kp=0.1, ki=3, tau=4e-3, lag=1e-3),
    "second-order": dict(loop="second", m=190, fl=35.0, zeta=0.7, tau=6e-3, lag=0.0),
}
EFFECTS = {"clean": {}, "drift 40 N": {"drift_N": 40.0}, "gain 1.01": {"gain": 1.01}, "frame 40 Hz": {}}


@pytest.mark.slow
@pytest.mark.parametrize("bench", list(BENCHES))
@pytest.mark.scorecard
def test_calibrate_bench_against_the_brute_force(bench):
    """Measured (mass kg; brute force / sweeps / model +- std): ff-pi 172.0 / 172.0 / 152.3 +- 27.0, with drift
    172.0 / 172.0 / 153.4 +- 28.3; ff-pi weak 247.0 / 247.4 / 234.7 +- 8.7; second-order 170.7 / 170.5 /
    170.9 +- 0.9, with the frame 169.0 / 168.8 / 175.8 +- 4.6. The sweeps within 0.5 kg of the brute force on
    all twelve; the model within 2.5 of its stated std (at most 1.5 seen on the mass, 2.1 on the delay). G_FF
    as estimated within 1 % of k_virt RMS of the bench's (the noise: up to 3 % in a bin); a load cell drifting
    40 N leaks up to 5 % into the lowest bins, and the answers hold."""
    for name, eff in EFFECTS.items():
        b = dict(BENCHES[bench], frame=(40.0, 0.05)) if name.startswith("frame") else BENCHES[bench]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = calibrate(bench_set(b, K, [150, 175, 200, 225, 250], [0, 4, 8, 12], 7, **eff))
        mass_bf, delay_bf = brute_force(b, K, res.guidance[0].f, eff.get("gain", 1.0))
        from support.bench_benches import g_ff

        for g in res.guidance:  # G_FF as estimated, against the bench's as its load cell reads it
            truth = eff.get("gain", 1.0) * g_ff(g.f, b, K, g.mass_c, g.t_dc)
            err = np.abs(g.G - truth) / K  # (a drifting cell leaks into the lowest bins: up to 5 % of k)
            rms = float(np.sqrt(np.mean(err**2)))
            assert rms < (0.02 if "drift" in name else 0.01) and np.max(err) < (0.06 if "drift" in name else 0.03), (
                name,
                g.id,
                rms,
                float(np.max(err)),
            )
        assert res.mass[1] == "sweeps" and res.mass[0] == pytest.approx(mass_bf, abs=max(1.0, 0.005 * mass_bf)), name
        mo = res.model
        if mo.usable:
            assert abs(mo.mass - mass_bf) <= 2.5 * mo.mass_std, (name, mo.structure, mo.mass, mo.mass_std, mass_bf)
            assert abs(mo.delay - delay_bf) <= 2.5 * mo.delay_std, (name, mo.delay, mo.delay_std, delay_bf)
        else:
            assert mo.withheld


@pytest.mark.slow
@pytest.mark.scorecard
def test_the_dcvar_table_against_the_brute_force():
    """The frequency-dependent delay table (per breakpoint, bins within +-0.25 Hz) from delay sweeps at 0-28 ms
    against the brute force at the same inertia-compensation mass. Measured: within 0.07 ms at 1.5-4.5 Hz on
    both loops where the grid brackets the optimum; at 0.5-1 Hz the bins carry little phase and the table is off
    by up to 1 ms; where the optimum is beyond the grid (the second-order loop at 4-4.5 Hz: 30.8 and 34.4 ms) the
    table stops at its edge and a note says so. The model's table on the second-order loop: within 0.03 ms;
    on a feed-forward + PI loop within 2.5 of its stated std per breakpoint."""
    from support.bench_benches import g_ff

    tds = np.arange(0.0, 0.04, 1e-5)
    for name in ("ff-pi", "second-order"):
        b = BENCHES[name]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = calibrate(bench_set(b, K, [150, 175, 200, 225, 250], [0, 4, 8, 12, 16, 20, 24, 28], 7))
        f, mc = res.guidance[0].f, res.delay_grid.held

        def brute(fb, mass):
            sel = f[np.abs(f - fb) <= 0.25 + 1e-12]
            return tds[int(np.argmin([np.sum(np.angle(g_ff(sel, b, K, mass, td)) ** 2) for td in tds]))]

        edge = res.delay_grid.settings[-1]
        for fb, d in res.table_grid:
            bf = brute(fb, mc)
            if fb >= 1.5 and bf < edge - 1e-9:
                assert d == pytest.approx(bf, abs=0.2e-3), (name, fb, d, bf)
            elif bf >= edge:
                assert d == pytest.approx(edge) and any("edge of the sweeps' grid" in n for n in res.notes)
        for (fb, d), sd in zip(res.model.table, res.model.table_std):  # the model's, at its own mass
            tol = 0.1e-3 if name == "second-order" else max(2.5 * sd, 0.1e-3)
            assert d == pytest.approx(brute(fb, res.model.mass), abs=tol), (name, fb, d, sd)
