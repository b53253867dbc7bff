"""Signal helpers: uniform resampling and Savitzky-Golay smoothing derivatives."""

from __future__ import annotations

import numpy as np
from scipy.signal import savgol_filter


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
    return savgol_filter(y, n, order, deriv=1, delta=dt, mode="interp")


def sg_smooth(t: np.ndarray, y: np.ndarray, window_s: float = 0.05, order: int = 3) -> np.ndarray:
    """The same Savitzky-Golay filter without differentiation (equal bandwidth for regressions)."""
    n = _fit_window(t, len(y), window_s, order)
    if n is None:
        return y.copy()
    return savgol_filter(y, n, order, mode="interp")
