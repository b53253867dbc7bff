"""Signal helpers: uniform resampling and Savitzky-Golay smoothing derivatives.

The Savitzky-Golay filter is written out in numpy (the same numbers as scipy.signal's
``savgol_filter(..., mode="interp")``, which tests/test_signal.py checks) because importing
scipy.signal costs more start-up time than every fit-load computation together.
"""

from __future__ import annotations

import math

import numpy as np


def savgol(y: np.ndarray, window: int, order: int, deriv: int = 0, delta: float = 1.0) -> np.ndarray:
    """Savitzky-Golay filter of odd length ``window``: a least-squares polynomial of ``order``
    through each window, its ``deriv``-th derivative at the centre; the first and last half
    windows use the polynomial of the first and last full window (scipy's mode="interp")."""
    y = np.asarray(y, float)
    n = len(y)
    if window % 2 != 1 or window <= order or window > n:
        raise ValueError(f"window must be odd, above order {order} and at most {n}, not {window}")
    half = window // 2
    x = np.arange(-half, half + 1, dtype=float)
    V = np.vander(x, order + 1, increasing=True)  # columns x^0 .. x^order
    pinv = np.linalg.pinv(V)  # coefficients c = pinv @ y_window
    coef = pinv[deriv] * math.factorial(deriv) / delta**deriv
    out = np.convolve(y, coef[::-1], mode="same") if n >= window else np.empty(n)
    # edges: derivative of the fitted polynomial of the first / last window, at each edge point
    powers = np.arange(order + 1)
    for sl, xs in ((slice(0, window), x[:half]), (slice(n - window, n), x[half + 1 :])):
        c = pinv @ y[sl]
        dc = c[deriv:] * np.array([math.factorial(k) / math.factorial(k - deriv) for k in powers[deriv:]])
        vals = np.vander(xs, order + 1 - deriv, increasing=True) @ dc / delta**deriv
        if sl.start == 0:
            out[:half] = vals
        else:
            out[n - half :] = vals
    return out


def uniform(t: np.ndarray, *ys: np.ndarray, tol: float = 0.01) -> tuple[np.ndarray, list[np.ndarray], bool]:
    """Return (t_u, ys_u, resampled): the signals on a uniform grid at the median step.

    Nothing is changed when every step is within ``tol`` (relative) of the median; otherwise
    the signals are linearly interpolated and ``resampled`` is True (the caller says so).
    """
    dt = np.diff(t)
    med = float(np.median(dt))
    if np.all(np.abs(dt - med) <= tol * med):
        return t, list(ys), False
    n = int(np.floor((t[-1] - t[0]) / med)) + 1
    tu = t[0] + med * np.arange(n)
    return tu, [np.interp(tu, t, y) for y in ys], True


def window_samples(dt: float, window_s: float, order: int) -> int:
    """An odd Savitzky-Golay window of about ``window_s`` seconds, long enough for ``order``."""
    n = int(round(window_s / dt))
    n = max(n, order + 2)
    return n if n % 2 == 1 else n + 1


def _fit_window(t: np.ndarray, n_samples: int, window_s: float, order: int) -> int | None:
    """The window for a signal of ``n_samples``; None when it is too short for a filter."""
    n = window_samples(float(t[1] - t[0]), window_s, order)
    if n > n_samples:
        n = n_samples if n_samples % 2 == 1 else n_samples - 1
    return n if n > order else None


def sg_derivative(t: np.ndarray, y: np.ndarray, window_s: float = 0.05, order: int = 3) -> np.ndarray:
    """Smoothing first derivative of ``y`` on the uniform grid ``t`` (no quantisation amplification)."""
    dt = float(t[1] - t[0])
    n = _fit_window(t, len(y), window_s, order)
    if n is None:
        return np.gradient(y, dt)
    return savgol(y, n, order, deriv=1, delta=dt)


def sg_smooth(t: np.ndarray, y: np.ndarray, window_s: float = 0.05, order: int = 3) -> np.ndarray:
    """The same Savitzky-Golay filter without differentiation (equal bandwidth for regressions)."""
    n = _fit_window(t, len(y), window_s, order)
    if n is None:
        return y.copy()
    return savgol(y, n, order)


def level_starts(t: np.ndarray, durations) -> np.ndarray:
    """The logged sample each of a held sequence's levels starts on (``durations`` s each, from ``t[0]``): the
    first sample at or after its start, so that a cumulative sum's last digit cannot move a start past a sample.

    Examples
    --------
    >>> level_starts(np.arange(13) / 10.0, [0.3, 0.9]).tolist()
    [0.0, 0.3]
    """
    starts = t[0] + np.concatenate([[0.0], np.cumsum(np.asarray(durations, float))])[:-1]
    return t[np.minimum(np.searchsorted(t, starts - 1e-12), t.size - 1)]


def fit_percent(y: np.ndarray, yhat: np.ndarray) -> float:
    """Normalised RMSE fit as MATLAB's ``compare`` reports it: 100 (1 - |y - yhat| / |y - mean(y)|)."""
    y = np.asarray(y, float)
    den = float(np.linalg.norm(y - np.mean(y)))
    if den == 0.0:
        return float("nan")
    return 100.0 * (1.0 - float(np.linalg.norm(y - np.asarray(yhat, float))) / den)
