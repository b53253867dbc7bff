"""The residual analysis's detent hint: the period a speed ripple carries, found under slow mismatch and noise."""

import numpy as np
import pytest

from steerid.diagnosis.residuals import Series, analyse


def _series(n_detents: int | None, amp: float, seed: int) -> list[Series]:
    """Constant-speed runs at three speeds with a slow model mismatch (a first-order error after each start, as
    a missed friction leaves) plus quantisation-like noise; with ``n_detents``, the ripple a detent torque makes
    in the speed, amp / speed cos(n theta)."""
    rng = np.random.default_rng(seed)
    out = []
    for w0 in (10.0, -20.0, 40.0):
        t = np.arange(0, 4.0, 0.005)
        th = 5.0 + w0 * t
        w_sim = np.full_like(t, w0)
        w = w_sim + 0.4 * np.exp(-t / 0.3) * np.sign(w0) + rng.normal(0, 0.12, t.size)
        if n_detents:
            w = w + amp / abs(w0) * np.cos(n_detents * th + 0.7)
        out.append(Series(t, np.full_like(t, w0), th, w, th, w_sim))
    return out


@pytest.mark.parametrize("n", [4, 6, 12])
def test_the_hint_finds_the_detent_count_of_a_ripple_below_the_noise(n):
    an = analyse(_series(n, 0.5, seed=n))  # ripple 0.0125-0.05 rad/s against noise 0.12 rad/s
    assert an.hint[0] == n and an.hint[1] < 0.01


def test_without_detents_the_hint_is_not_significant():
    ps = [analyse(_series(None, 0.0, seed=s)).hint[1] for s in range(8)]
    # the best of ten periods by chance: p is small sometimes (0.005-0.22 on these seeds), never tiny
    assert min(ps) > 1e-3 and np.median(ps) > 0.02
