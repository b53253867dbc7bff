"""What a simulation gets wrong: residual analysis as a system-identification expert does it.

* whiteness: the autocorrelation of the position residual with its 99 % band +-2.58/sqrt(N);
* the cross-correlation of the residual with the input (a model that misses an input effect
  leaves the residual correlated with the input at some lag);
* the speed residual (measured minus simulated speed) conditioned on what physical effects
  depend on: input level, direction, time since a direction reversal, speed near zero,
  position in the steering range, time since an input step. A condition "carries
  structure" when its bin means explain a real share of the residual (eta^2 >= 2 %) and a
  one-way analysis of variance, with the sample count reduced to the effective number of
  independent samples (residuals are correlated), gives p < 1e-3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import uniform_filter1d
from scipy.special import fdtrc

CONDITIONS = (
    "input level",
    "direction",
    "direction reversal",
    "speed near zero",
    "position in the range",
    "time since a step",
)
PERIODIC = "position, periodic"  # the speed residual by the angle modulo a period (cogging, gravity)
PERIODS_PER_REV = (1, 2, 3, 4, 6, 8, 12, 18, 24, 36)
PHASE_BINS = 6
ETA2_MIN = 0.02
P_MAX = 1e-3
MAX_LAG = 40
HINT_WINDOW_S = 0.055  # the detent hint's high-pass: the speed residual less its moving mean over this long


@dataclass(frozen=True)
class Condition:
    """The speed residual binned by one condition (direction, input level, position, ...).

    Attributes
    ----------
    name : str
        The condition.
    labels : tuple[str, ...]
        The bins' labels.
    means : tuple[float, ...]
        Mean speed residual per bin (measured - model).
    counts : tuple[int, ...]
        Samples per bin.
    eta2 : float
        The share of the residual's variance the bins explain.
    p : float
        The F test's p-value.
    per_rev : int
        The periodic condition's period: this many per revolution (0: not periodic).
    """

    name: str
    labels: tuple[str, ...]
    means: tuple[float, ...]  # mean speed residual per bin (measured - model)
    counts: tuple[int, ...]
    eta2: float
    p: float
    per_rev: int = 0  # the periodic condition's period: this many per revolution (0: not periodic)

    @property
    def structured(self) -> bool:
        """Whether the residual depends on this condition (effect size and p-value both past their bars)."""
        return self.eta2 >= ETA2_MIN and self.p < P_MAX


@dataclass(frozen=True, eq=False)
class Analysis:
    """What a model's residual shows: whiteness, input correlation, structure by condition.

    Attributes
    ----------
    lags : np.ndarray
        Autocorrelation lags (samples).
    acf : np.ndarray
        Autocorrelation of the position residual.
    ccf_lags : np.ndarray
        Cross-correlation lags.
    ccf : np.ndarray
        Cross-correlation with the input.
    band : float
        The 99 % band of a white residual.
    conditions : tuple[Condition, ...]
        The residual by each condition.
    rms : float
        Position residual RMS.
    speed_rms : float
        Speed residual RMS.
    n_eff : float
        Effective number of independent samples.
    n : int
        Samples analysed.
    hint : tuple[int, float]
        (detents per revolution, p) of the fastest speed ripple.
    """

    lags: np.ndarray
    acf: np.ndarray
    ccf_lags: np.ndarray
    ccf: np.ndarray
    band: float
    conditions: tuple[Condition, ...]
    rms: float  # position residual RMS
    speed_rms: float
    n_eff: float  # effective number of independent samples
    n: int = 0  # samples analysed
    hint: tuple[int, float] = (0, 1.0)  # (detents per revolution, p) of the fastest speed ripple (_detent_hint)

    @property
    def eff_ratio(self) -> float:
        """Effective independent samples per sample analysed."""
        return self.n_eff / self.n if self.n else 1.0

    @property
    def white(self) -> bool:
        """Whether the residual's autocorrelation stays within its band (at most 5 % of lags outside)."""
        return float(np.mean(np.abs(self.acf[1:]) > self.band)) <= 0.05

    @property
    def input_correlated(self) -> bool:
        """Whether the residual correlates with the input at any lag beyond the band."""
        return bool(np.any(np.abs(self.ccf) > self.band))

    @property
    def structured(self) -> list[str]:
        """The names of the conditions the residual depends on."""
        return [c.name for c in self.conditions if c.structured]

    def condition(self, name: str) -> Condition:
        """The condition ``name``."""
        return next(c for c in self.conditions if c.name == name)


@dataclass(frozen=True, eq=False)
class Series:
    """One experiment: time, input, measured position and speed, simulated position and speed."""

    t: np.ndarray
    u: np.ndarray
    y: np.ndarray
    w: np.ndarray
    y_sim: np.ndarray
    w_sim: np.ndarray


def _acf(x: np.ndarray, L: int) -> np.ndarray:
    x = x - x.mean()
    d = float(x @ x)
    if d == 0.0:
        return np.zeros(L + 1)
    return np.array([float(x[: len(x) - k] @ x[k:]) / d for k in range(L + 1)])


def _ccf(x: np.ndarray, u: np.ndarray, L: int) -> np.ndarray:
    x = x - x.mean()
    u = u - u.mean()
    d = math.sqrt(float(x @ x) * float(u @ u))
    if d == 0.0:
        return np.zeros(2 * L + 1)
    n = len(x)
    return np.array(
        [float(x[max(0, -k) : n - max(0, k)] @ u[max(0, k) : n - max(0, -k)]) / d for k in range(-L, L + 1)]
    )


def _since(events: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Time since the last True of ``events`` (inf before the first)."""
    last = np.where(events, t, -np.inf)
    return t - np.maximum.accumulate(last)


def _bins(s: Series, w_max: float, u_max: float, pos: tuple[float, float]):
    """Per condition: (labels, bin index per sample, -1 = not counted)."""
    moving = np.abs(s.w) > 0.05 * w_max
    out = {}
    au = np.abs(s.u)
    on = au > 0.05 * u_max
    edges = np.array([0.05, 0.35, 0.65, 1.01]) * u_max
    idx = np.where(on, np.clip(np.searchsorted(edges, au) - 1, 0, 2), -1)
    out["input level"] = (("low |input|", "mid |input|", "high |input|"), np.where(moving, idx, -1))
    out["direction"] = (("negative", "positive"), np.where(moving, (s.w > 0).astype(int), -1))
    sgn = np.sign(np.where(moving, s.w, 0.0))
    nz = np.flatnonzero(sgn)
    rev = np.zeros(len(sgn), bool)
    if nz.size > 1:
        flips = nz[1:][sgn[nz[1:]] != sgn[nz[:-1]]]  # first moving sample in the new direction
        rev[flips] = True
    since = _since(rev, s.t)
    ridx = np.select([since < 0.05, since < 0.2, np.isfinite(since)], [0, 1, 2], 3)
    out["direction reversal"] = (
        ("< 50 ms after", "50-200 ms after", "> 200 ms after", "no reversal yet"),
        np.where(on | moving, ridx, -1),
    )
    slow = np.abs(s.w) < 0.05 * w_max
    out["speed near zero"] = (("near zero", "moving"), np.where(on | moving, np.where(slow, 0, 1), -1))
    lo, hi = pos
    pidx = np.clip(((s.y - lo) / max(hi - lo, 1e-12) * 5).astype(int), 0, 4)
    out["position in the range"] = (tuple(f"position {k + 1}/5" for k in range(5)), np.where(moving, pidx, -1))
    du = np.abs(np.diff(s.u, prepend=s.u[0])) > 0.05 * u_max
    st = _since(du, s.t)
    sidx = np.select([st < 0.02, st < 0.1, st < 0.5, np.isfinite(st)], [0, 1, 2, 3], 3)
    out["time since a step"] = (("< 20 ms", "20-100 ms", "0.1-0.5 s", "> 0.5 s"), np.where(on | moving, sidx, -1))
    return out


def _anova(r: np.ndarray, idx: np.ndarray, k: int, n_eff_ratio: float) -> tuple[tuple, tuple, float, float]:
    use = idx >= 0
    r, idx = r[use], idx[use]
    counts = np.bincount(idx, minlength=k)
    sums = np.bincount(idx, weights=r, minlength=k)
    means = np.where(counts > 0, sums / np.maximum(counts, 1), np.nan)
    n = len(r)
    groups = int(np.sum(counts > 0))
    if n < 10 or groups < 2:
        return tuple(means), tuple(int(c) for c in counts), 0.0, 1.0
    grand = float(r.mean())
    ss_b = float(np.nansum(counts * (np.nan_to_num(means) - grand) ** 2))
    ss_t = float(np.sum((r - grand) ** 2))
    if ss_t <= 0.0:
        return tuple(means), tuple(int(c) for c in counts), 0.0, 1.0
    eta2 = ss_b / ss_t
    ne = max(n * n_eff_ratio, groups + 1.0)
    # correlated samples inflate the between-group sum by about n / n_eff: scale F and its dof
    F = (ss_b / (groups - 1)) / max((ss_t - ss_b) / (n - groups), 1e-300) * (ne / n)
    p = float(fdtrc(groups - 1, ne - groups, F))
    return tuple(float(m) for m in means), tuple(int(c) for c in counts), eta2, p


def _periodic(series: list[Series], r_all: np.ndarray, ratio: float) -> Condition:
    """The speed residual by the measured angle modulo 2 pi / n, for the n per revolution that structures it most
    (the label names the period); moving samples only."""
    w_max = max(float(np.max(np.abs(s.w))) for s in series) or 1.0
    best = None
    for n in PERIODS_PER_REV:
        period = 2.0 * math.pi / n
        idx = np.concatenate(
            [
                np.where(
                    np.abs(s.w) > 0.02 * w_max,
                    np.minimum((np.mod(s.y, period) / period * PHASE_BINS).astype(int), PHASE_BINS - 1),
                    -1,
                )
                for s in series
            ]
        )
        means, counts, eta2, p = _anova(r_all, idx, PHASE_BINS, ratio)
        if best is None or eta2 > best[3]:
            labels = tuple(f"{n}/rev phase {k + 1}/{PHASE_BINS}" for k in range(PHASE_BINS))
            best = (labels, means, counts, eta2, p, n)
    labels, means, counts, eta2, p, n = best
    return Condition(PERIODIC, labels, means, counts, eta2, p, n)


def _detent_hint(series: list[Series], w_max: float) -> tuple[int, float]:
    """(n, p): the detents per revolution whose ripple the speed residual carries most, and its p.

    A detent torque -C sin(n theta + phi) makes the speed ripple at n times the shaft's speed, far above the
    slow mismatch of a model that misses it (which also absorbs its mean drag into the friction): the residual
    less its moving mean over HINT_WINDOW_S is regressed on cos(n theta) and sin(n theta) of the moving samples,
    an F test with the effective samples of the high-passed residual. At 200 Hz logs of open-loop steps the
    ripple is below a count of speed quantisation, so this is a hint that makes cogging worth a fit, not the
    structure that names it (p < 1e-3 rarely comes)."""
    rs, ths = [], []
    ne = 0.0
    for s in series:
        if len(s.t) < 8:
            continue
        dt = float(np.median(np.diff(s.t))) if len(s.t) > 1 else 0.0
        k = max(3, int(round(HINT_WINDOW_S / dt))) if dt > 0 else 3
        r = s.w - s.w_sim
        hp = r - uniform_filter1d(r, k, mode="nearest")
        a = _acf(hp, min(MAX_LAG, len(hp) // 4))[1:]
        cut = int(np.argmax(a <= 0)) if np.any(a <= 0) else len(a)
        moving = np.abs(s.w) > 0.02 * w_max
        ne += float(np.sum(moving)) / (1.0 + 2.0 * float(np.sum(a[:cut])))
        rs.append(hp[moving])
        ths.append(s.y[moving])
    r = np.concatenate(rs) if rs else np.zeros(0)
    th = np.concatenate(ths) if ths else np.zeros(0)
    N = r.size
    ss_t = float(r @ r)
    if N < 20 or ss_t <= 0.0 or ne <= 4.0:
        return 0, 1.0
    best = (1.0, 0)
    for n in PERIODS_PER_REV:  # (every whole count 1-36 was tried: more chances to pick a wrong one, 7 for 6)
        X = np.column_stack([np.cos(n * th), np.sin(n * th)])
        beta = np.linalg.lstsq(X, r, rcond=None)[0]
        ss_b = float(np.sum((X @ beta) ** 2))
        F = (ss_b / 2.0) / max((ss_t - ss_b) / (N - 2), 1e-300) * (ne / N)
        best = min(best, (float(fdtrc(2, ne - 2.0, F)), n))
    return best[1], best[0]


def analyse(series: list[Series]) -> Analysis:
    """Residual analysis pooled over experiments."""
    e = [s.y - s.y_sim for s in series]
    ew = [s.w - s.w_sim for s in series]
    L = max(1, min(MAX_LAG, min(len(x) for x in e) // 4))
    weights = np.array([len(x) for x in e], float)
    acf = sum(wt * _acf(x, L) for wt, x in zip(weights, e)) / weights.sum()
    ccf = sum(wt * _ccf(x, s.u, L) for wt, x, s in zip(weights, e, series)) / weights.sum()
    N = float(weights.sum())
    band = 2.58 / math.sqrt(N)
    # effective sample ratio of the speed residual: 1 / (1 + 2 sum of its positive autocorrelations)
    acw = sum(wt * _acf(x, L) for wt, x in zip(weights, ew)) / weights.sum()
    pos = acw[1:]
    cut = int(np.argmax(pos <= 0)) if np.any(pos <= 0) else len(pos)
    ratio = 1.0 / (1.0 + 2.0 * float(np.sum(pos[:cut])))
    w_max = max(float(np.max(np.abs(s.w))) for s in series) or 1.0
    u_max = max(float(np.max(np.abs(s.u))) for s in series) or 1.0
    prange = (min(float(s.y.min()) for s in series), max(float(s.y.max()) for s in series))
    r_all = np.concatenate(ew)
    per = [_bins(s, w_max, u_max, prange) for s in series]
    conds = []
    for name in CONDITIONS:
        labels = per[0][name][0]
        idx = np.concatenate([p[name][1] for p in per])
        means, counts, eta2, p = _anova(r_all, idx, len(labels), ratio)
        conds.append(Condition(name, labels, means, counts, eta2, p))
    conds.append(_periodic(series, r_all, ratio))
    e_all = np.concatenate(e)
    return Analysis(
        np.arange(L + 1),
        acf,
        np.arange(-L, L + 1),
        ccf,
        band,
        tuple(conds),
        float(np.sqrt(np.mean(e_all**2))),
        float(np.sqrt(np.mean(r_all**2))),
        N * ratio,
        int(N),
        _detent_hint(series, w_max),
    )
