"""Signal helpers against their references: scipy's Savitzky-Golay filter and closed-form derivatives."""

import numpy as np
import pytest
from scipy.signal import savgol_filter

from steerid.core.signal import fit_percent, savgol


@pytest.mark.parametrize("window,order,deriv", [(5, 2, 0), (11, 3, 0), (11, 3, 1), (21, 3, 2), (15, 4, 1), (7, 3, 3)])
def test_savgol_matches_scipy(window, order, deriv):
    rng = np.random.default_rng(window * 10 + order)
    y = np.cumsum(rng.normal(size=300))
    ref = savgol_filter(y, window, order, deriv=deriv, delta=0.01, mode="interp")
    got = savgol(y, window, order, deriv=deriv, delta=0.01)
    assert np.allclose(got, ref, rtol=1e-9, atol=1e-9 * np.max(np.abs(ref)))


def test_savgol_is_exact_on_polynomials():
    t = np.linspace(0, 1, 101)
    y = 2 - 3 * t + 4 * t**2 - t**3
    dt = t[1] - t[0]
    assert np.allclose(savgol(y, 9, 3, 1, dt), -3 + 8 * t - 3 * t**2, atol=1e-9)
    assert np.allclose(savgol(y, 9, 3, 2, dt), 8 - 6 * t, atol=1e-7)


def test_savgol_checks_its_window():
    with pytest.raises(ValueError, match="window must be odd"):
        savgol(np.zeros(10), 4, 2)


def test_fit_percent_is_matlab_compare():
    y = np.array([0.0, 1.0, 2.0, 3.0])
    assert fit_percent(y, y) == 100.0
    assert fit_percent(y, np.full(4, y.mean())) == pytest.approx(0.0)
    yh = y + np.array([0.1, -0.1, 0.1, -0.1])
    assert fit_percent(y, yh) == pytest.approx(100 * (1 - 0.2 / np.sqrt(5.0)))
