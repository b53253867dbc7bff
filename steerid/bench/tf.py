"""Transfer functions of bench sweeps: the FFT ratio of docs/calibrate-bench.md and a noise-tolerant H1 estimate.

H1 = P_xy / P_xx (cross- and auto-spectra averaged over adjacent bins) is unbiased for noise on
the output; the coherence |P_xy|^2 / (P_xx P_yy) says where the estimate can be trusted.
The tables of Haas et al. (tables 5 and 6: maximum and average stiffness deviation and phase
delay) are computed on the FFT bins of docs/calibrate-bench.md from 0.5 to 4.5 Hz so that two tools agree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import uniform_filter1d


@dataclass(frozen=True, eq=False)
class Bode:
    """A frequency response estimate: frequencies (Hz), complex response and coherence (0..1)."""

    f: np.ndarray
    H: np.ndarray
    coherence: np.ndarray


def h1(t: np.ndarray, x: np.ndarray, y: np.ndarray, resolution_hz: float = 0.1, band=(0.2, 5.0)) -> Bode:
    """H1 estimate of y/x with its coherence, for a sweep: the whole record's spectra averaged over
    adjacent bins (Daniell, ``resolution_hz`` wide), H1 = <Y X*> / <X X*>. A sweep visits each
    frequency once, so Welch segments would smear it; averaging across bins keeps its resolution
    and, like Welch, leaves H1 unbiased by noise on the output."""
    dt = float(np.median(np.diff(t)))
    X = np.fft.rfft(np.asarray(x, float) - np.mean(x))
    Y = np.fft.rfft(np.asarray(y, float) - np.mean(y))
    f = np.fft.rfftfreq(len(x), dt)
    width = max(3, int(round(resolution_hz / (f[1] - f[0]))) | 1)
    pxy = uniform_filter1d(Y * np.conj(X), width, mode="nearest")
    pxx = uniform_filter1d(np.abs(X) ** 2, width, mode="nearest")
    pyy = uniform_filter1d(np.abs(Y) ** 2, width, mode="nearest")
    m = (f >= band[0]) & (f <= band[1]) & (pxx > 0)
    # keep one bin per averaging width: independent estimates
    idx = np.flatnonzero(m)[::width]
    return Bode(f[idx], pxy[idx] / pxx[idx], np.clip(np.abs(pxy[idx]) ** 2 / (pxx[idx] * pyy[idx]), 0.0, 1.0))


def sweep_table(f: np.ndarray, G: np.ndarray, k_virt: float) -> dict[str, float]:
    """Tables 5 and 6 of one guidance sweep: stiffness deviation and phase delay over the bins."""
    dev = 100.0 * (np.abs(G) / k_virt - 1.0)
    ph = -np.degrees(np.angle(G))
    w = 2 * math.pi * f
    return {
        "stiffness_deviation_max_pct": float(np.max(np.abs(dev))),
        "stiffness_deviation_mean_pct": float(np.mean(np.abs(dev))),
        "phase_delay_max_deg": float(ph[int(np.argmax(np.abs(ph)))]),
        "phase_delay_mean_deg": float(np.mean(ph)),
        "time_delay_mean_ms": float(1e3 * np.mean(np.radians(ph) / w)),
    }
