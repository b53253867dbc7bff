"""core.polar: a (magnitude, angle) pair fitted on its Cartesian components. The references are the output-error
fit on the pair itself (core.oe.fit_oe, the same optimum), scipy's finite differences for the Jacobian the answer
carries, and the covariance that fit's own Jacobian gives at the optimum (the delta method is exact there)."""

import numpy as np
import pytest
from scipy.optimize._numdiff import approx_derivative

from steerid.core.oe import fit_oe
from steerid.core.polar import fit_polar, from_components, to_components
from steerid.core.shots import Shot, pack

PAIR = ((1, 2),)  # (offset, G, z): G and z the pair


def _pendulum(seed=3, travel=0.6):
    """An offset plus a pendulum torque G sin(q - z) seen over ``travel`` rad: near its extreme the pendulum
    mimics the offset, and the pair's valley in (G, z) is curved."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 2.0, 401)
    q = -2.4 + travel * np.sin(1.3 * t)

    def sim(x, packed, w0, s0=None):
        y = x[0] + x[1] * np.sin(q - x[2])
        return y, y

    y = sim(np.array([0.02, 0.087, -2.68 + np.pi / 2]), None, None)[0] + 1e-4 * rng.standard_normal(t.size)
    return sim, pack([Shot("a", 0, t, y, t, np.zeros_like(t), 0.0, False)])


LB, UB = [-1.0, 0.0, -2 * np.pi], [1.0, 1.0, 2 * np.pi]
NAMES = ["c", "G", "z"]


def test_components_round_trip():
    x = np.array([0.5, 0.3, -2.9])
    np.testing.assert_allclose(from_components(to_components(x, PAIR), PAIR), x, rtol=1e-14)


def test_same_optimum_as_the_pair_itself_and_its_covariance():
    sim, packed = _pendulum()
    f = fit_polar(sim, packed, [0.0, 0.01, 0.0], LB, UB, NAMES, PAIR)
    assert f.result.names == tuple(NAMES)
    # the fit on the pair itself, polished from that answer, ends at the same optimum
    ref = fit_oe(sim, packed, f.result.x, LB, UB, NAMES)
    np.testing.assert_allclose(f.result.x, ref.result.x, rtol=1e-6, atol=1e-9)
    assert f.result.sse == pytest.approx(ref.result.sse, rel=1e-9)
    # the covariance carried back (delta method) is the pair's own at the optimum
    np.testing.assert_allclose(f.result.cov, ref.result.cov, rtol=1e-4, atol=1e-14)
    np.testing.assert_allclose(f.result.std, ref.result.std, rtol=1e-4)
    # the Jacobian it keeps is d(residual)/d(parameters), as scipy's finite differences give it
    fd = approx_derivative(lambda x: sim(x, packed, None)[0][packed.fitted], f.full.x, method="3-point")
    jac = f.full.jac.toarray() if hasattr(f.full.jac, "toarray") else np.asarray(f.full.jac)
    np.testing.assert_allclose(jac, fd, rtol=1e-5, atol=1e-8)
    # reported in the parameters' bounds, the angle's at least (-pi, pi]
    lo, hi = f.bounds
    assert lo[1] == 0.0 and hi[1] == 1.0 and lo[2] <= -np.pi and hi[2] >= np.pi


def test_the_components_straighten_the_valley():
    # from a small start of the magnitude, the components' fit needs fewer evaluations than the pair's
    sim, packed = _pendulum()
    on_pair = fit_oe(sim, packed, [0.0, 0.01, 0.0], LB, UB, NAMES)
    on_components = fit_polar(sim, packed, [0.0, 0.01, 0.0], LB, UB, NAMES, PAIR)
    assert on_components.result.sse <= on_pair.result.sse * (1 + 1e-6)
    assert on_components.nfev < on_pair.nfev


def test_a_magnitude_bounded_away_from_zero_is_refused():
    sim, packed = _pendulum()
    with pytest.raises(ValueError, match="bounded below by 0"):
        fit_polar(sim, packed, [0.0, 0.1, 0.0], [-1.0, 0.05, -7.0], UB, NAMES, PAIR)
