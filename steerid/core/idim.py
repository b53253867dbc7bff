"""Inverse-dynamics least squares (IDIM-LS), the EMPS benchmark's method, as fit-load's start.

Speed and acceleration come from a Savitzky-Golay filter of the position (cubic, a window of
WINDOW samples, zero phase); the drive effort goes through the same smoothing filter
("parallel filtering" in the IDIM literature), so both sides of the regression see about the
same bandwidth. The regression

    effort - (known motor terms) = J * a + b * w + Tc * sgn(w)

uses the samples where the axis moves, away from the filter's edge transients.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lsq import FitResult, covariance
from .signal import savgol

WINDOW = 15  # samples; a cubic Savitzky-Golay filter of 15 samples passes up to about fs/25
ORDER = 3


@dataclass(frozen=True, eq=False)
class States:
    """Filtered position, speed and acceleration of one experiment, and the filter used."""

    t: np.ndarray
    theta: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    window: int

    def smooth(self, x: np.ndarray) -> np.ndarray:
        """``x`` through the same smoothing filter."""
        return savgol(x, self.window, ORDER)


def states(t: np.ndarray, theta: np.ndarray, window: int = WINDOW) -> States:
    """Filtered states on a uniform grid ``t`` (needs at least ORDER + 2 samples); ``window`` samples (odd)."""
    dt = float(t[1] - t[0])
    n = min(window, len(t) if len(t) % 2 else len(t) - 1)
    return States(t, savgol(theta, n, ORDER), savgol(theta, n, ORDER, 1, dt), savgol(theta, n, ORDER, 2, dt), n)


def moving_mask(st: States, threshold: float) -> np.ndarray:
    """Samples that move faster than ``threshold``, away from the filter's edge windows."""
    m = np.abs(st.speed) > threshold
    edge = st.window
    m[:edge] = False
    m[-edge:] = False
    return m


def regress(rows: list[np.ndarray], rhs: list[np.ndarray], names: tuple[str, ...]) -> FitResult:
    """Ordinary least squares of stacked regressors, covariance from the normal equations."""
    X = np.concatenate(rows)
    y = np.concatenate(rhs)
    n, p = X.shape
    if n <= p:
        raise ValueError(f"{n} moving samples cannot determine {p} parameters")
    beta = np.linalg.lstsq(X, y, rcond=None)[0]
    r = y - X @ beta
    cov = covariance(X, float(r @ r) / (n - p))
    return FitResult(beta, np.sqrt(np.diag(cov)), cov, r, n - p, names)
