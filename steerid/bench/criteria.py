"""The test-bench criteria of Haas et al. 2023 (Actuators 12, 186) as docs/calibrate-bench.md writes them.

Pure functions on uniformly sampled sweeps: the feed-forward transfer function G_FF from the
rack position to the load-cell force over the whole record (paper eq. 5), the stiffness and
phase errors over the 0.5-4.5 Hz bins, the optimum of a compensation setting between grid
points, the frequency-dependent delay table, and peak value control (PVC).
"""

from __future__ import annotations

import math

import numpy as np

from .peaks import find_peaks

BAND = (0.5, 4.5)
BREAKPOINTS = tuple(0.5 * k for k in range(1, 10))  # 0.5, 1.0, ..., 4.5 Hz
HALF_WIDTH = 0.25


def g_ff(t: np.ndarray, x: np.ndarray, force: np.ndarray, band=BAND) -> tuple[np.ndarray, np.ndarray]:
    """(frequencies, G) with G = FFT(force) / FFT(x) at the FFT bins inside ``band`` (Hz)."""
    t = np.asarray(t, float)
    dt = float(np.median(np.diff(t)))
    if np.max(np.abs(np.diff(t) - dt)) > 0.01 * dt:
        raise ValueError("g_ff needs a uniformly sampled record (resample first)")
    X = np.fft.rfft(np.asarray(x, float) - np.mean(x))
    F = np.fft.rfft(np.asarray(force, float) - np.mean(force))
    f = np.fft.rfftfreq(len(t), dt)
    m = (f >= band[0]) & (f <= band[1]) & (np.abs(X) > 0)
    return f[m], F[m] / X[m]


def stiffness_error(G: np.ndarray, k_virt: float) -> float:
    """Sum over the bins of (|G_FF| / k_virt - 1)^2."""
    return float(np.sum((np.abs(G) / k_virt - 1.0) ** 2))


def phase_error(G: np.ndarray) -> float:
    """Sum over the bins of (arg G_FF)^2 (radians)."""
    return float(np.sum(np.angle(G) ** 2))


def optimum_between(settings, errors) -> float:
    """The setting that minimises the error between grid points: the vertex of the parabola
    through the best grid point and its two neighbours (the error is close to a parabola in a
    linear compensation); at the edge of the grid, the edge point's three nearest."""
    s = np.asarray(settings, float)
    e = np.asarray(errors, float)
    order = np.argsort(s)
    s, e = s[order], e[order]
    if len(s) < 3:
        raise ValueError("optimum_between needs at least three settings")
    k = int(np.argmin(e))
    k = min(max(k, 1), len(s) - 2)
    a, b, c = np.polyfit(s[k - 1 : k + 2], e[k - 1 : k + 2], 2)
    if a <= 0:
        return float(s[int(np.argmin(e))])
    return float(min(max(-b / (2 * a), s[0]), s[-1]))


def delay_table(
    f: np.ndarray, G_by_delay: dict[float, np.ndarray], breakpoints=BREAKPOINTS, half_width: float = HALF_WIDTH
) -> list[tuple[float, float]]:
    """DCvar: per breakpoint the delay minimising the phase error over bins within +-half_width."""
    delays = sorted(G_by_delay)
    out = []
    for fb in breakpoints:
        m = np.abs(f - fb) <= half_width + 1e-12
        if not m.any():
            continue
        errs = [phase_error(G_by_delay[d][m]) for d in delays]
        out.append((fb, optimum_between(delays, errs)))
    return out


def peaks(y: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """(high points, low points) of ``y``: a high point is confirmed when the signal has fallen
    ``threshold`` below it, a low point when it has risen ``threshold`` above it (noise below the
    threshold makes no peak); the record's start is not an extreme."""
    return find_peaks(np.ascontiguousarray(y, dtype=float), float(threshold))


def pvc_update(
    lam_hi: float, lam_lo: float, hp_ref: float, hp_meas: float, lp_ref: float, lp_meas: float, offset: float
) -> tuple[float, float]:
    """lambda(i+1) = lambda(i) HP_ref / HP_meas (LP likewise), peaks taken with the offset removed."""
    hr, hm = hp_ref - offset, hp_meas - offset
    lr, lm = lp_ref - offset, lp_meas - offset
    new_hi = lam_hi * hr / hm if hm != 0 and hr / hm > 0 else lam_hi
    new_lo = lam_lo * lr / lm if lm != 0 and lr / lm > 0 else lam_lo
    return float(new_hi), float(new_lo)


def pvc_reference(ref: np.ndarray, offset: float, lam_hi: float, lam_lo: float) -> np.ndarray:
    """The harmonic part of the reference scaled by lambda (high half-waves by lam_hi, low ones
    by lam_lo); the offset is not scaled."""
    h = np.asarray(ref, float) - offset
    return offset + np.where(h >= 0, lam_hi, lam_lo) * h


def amplitude_deviation(ref: np.ndarray, meas: np.ndarray, threshold: float, offset: float) -> float:
    """Mean relative deviation (%) of the measured peaks from the reference's, peak by peak."""
    hr, lr = peaks(ref, threshold)
    hm, lm = peaks(meas, threshold)
    devs = []
    for a, b in ((hr, hm), (lr, lm)):
        n = min(len(a), len(b))
        for i in range(n):
            r, m = ref[a[i]] - offset, meas[b[i]] - offset
            if r != 0:
                devs.append(abs(m - r) / abs(r))
    return 100.0 * float(np.mean(devs)) if devs else math.nan


def ratio_table(
    angle: np.ndarray, rack: np.ndarray, step: float = math.radians(10.0), window: float = math.radians(20.0)
) -> list[tuple[float, float]]:
    """Rack travel per steering-wheel radian against the steering angle, from a slow lock-to-lock
    sweep: at every ``step`` of angle, the slope of a quadratic fitted to the samples within
    +-``window``/2 of it (so the universal joints' twice-per-revolution error stays in).
    Returns (steering angle rad, ratio in the rack's units per rad)."""
    a = np.asarray(angle, float)
    r = np.asarray(rack, float)
    order = np.argsort(a)
    a, r = a[order], r[order]
    if np.ptp(a) < window:
        raise ValueError("the sweep covers less steering angle than one fitting window")
    grid = np.arange(math.ceil((a[0] + window / 2) / step) * step, a[-1] - window / 2 + 1e-12, step)
    out = []
    for g in grid:
        m = np.abs(a - g) <= window / 2
        if m.sum() < 5:
            continue
        c = np.polyfit(a[m] - g, r[m], 2)
        out.append((float(g), float(c[1])))
    return out


def amplitude_deviation_nominal(
    meas: np.ndarray, threshold: float, offset: float, amplitude: float
) -> tuple[float, float, int]:
    """(mean %, max %, number of peaks): deviation of the measured peaks (offset removed) from the
    nominal amplitude of a harmonic reference, high and low points alike."""
    hi, lo = peaks(np.asarray(meas, float) - offset, threshold)
    y = np.asarray(meas, float) - offset
    p = np.abs(np.concatenate([y[hi], y[lo]]))
    if p.size == 0:
        return math.nan, math.nan, 0
    dev = 100.0 * np.abs(p - amplitude) / amplitude
    return float(np.mean(dev)), float(np.max(dev)), int(p.size)


def harmonic_phase(t: np.ndarray, ref: np.ndarray, offset: float, degree: int = 3) -> np.ndarray:
    """The phase of a harmonic reference from its zero crossings (rising at 2 pi n, falling at
    pi (2 n + 1)), a polynomial in time; unchanged by any scaling of the half-waves (PVC)."""
    h = np.asarray(ref, float) - offset
    s = np.signbit(h)
    k = np.flatnonzero(s[1:] != s[:-1])
    if k.size < degree + 2:
        raise ValueError("too few zero crossings to follow the reference's phase")
    tc = t[k] + (t[k + 1] - t[k]) * h[k] / (h[k] - h[k + 1])
    rising = h[k + 1] > h[k]
    # number the crossings: each one adds pi; the first rising one is at 2 pi n
    ph = math.pi * np.arange(k.size)
    ph = ph + (0.0 if rising[0] else math.pi)
    c = np.polyfit(tc - t[0], ph, degree)
    return np.polyval(c, np.asarray(t, float) - t[0])
