"""Voltage-step fits of the bare motor: first order with Coulomb friction, a small delay and a
drive current limit, in closed form (independent of the simulation kernel).

For a step of V > 0 from rest, with tau and the steady speed w_ss of that step and the
motor's K (speed per volt) and kg, the speed obeys (docs/model.md base model)::

    dw/dt = (w_ss - w) / tau                                    current below the limit
    dw/dt = (w_ss - K (V - R Ilim) - (1 - K kg) w) / tau        while (V - kg w)/R > Ilim

(the second line is J dw/dt = kt Ilim - b w - Tc rewritten with J = tau kt/(R K) and
Tc = kt V/R - w_ss kt/(R K)). Both are linear, so the position is a closed form in each phase.
The fit is on the *position* (encoder), never on a differentiated speed.
"""

from __future__ import annotations

import cmath
from dataclasses import dataclass

import numpy as np
from scipy.sparse import lil_matrix

from ..errors import NoAnswerError
from ..core.lsq import FitResult, fit
from ..core.recording import Recording


def _phi(B: float, h: np.ndarray) -> np.ndarray:
    x = B * h
    small = np.abs(x) < 1e-6
    with np.errstate(divide="ignore", invalid="ignore"):
        big = -np.expm1(-x) / B if B != 0 else h
    return np.where(small, h * (1 - x / 2 + x * x / 6), big)


def _psi(B: float, h: np.ndarray) -> np.ndarray:
    x = B * h
    small = np.abs(x) < 1e-4
    with np.errstate(divide="ignore", invalid="ignore"):
        big = (x + np.expm1(-x)) / (B * B) if B != 0 else h * h / 2
    return np.where(small, h * h * (0.5 - x / 6 + x * x / 24), big)


def _eig2(a: float, b: float, c: float, d: float) -> tuple[complex, complex]:
    """The eigenvalues of [[a, b], [c, d]] (complex ones included)."""
    half = 0.5 * (a + d)
    root = cmath.sqrt(half * half - (a * d - b * c))
    return complex(half + root), complex(half - root)


def step_position(
    t: np.ndarray, V: float, tau: float, wss: float, td: float, K: float, kg: float, R: float, ilim: float = np.inf
) -> tuple[np.ndarray, np.ndarray]:
    """Position and speed after a step of ``V`` (either sign) applied at t = td, from rest at 0."""
    s = 1.0 if V >= 0 else -1.0
    V = abs(V)
    wss = abs(wss)
    h = np.maximum(np.asarray(t, float) - td, 0.0)
    theta = np.zeros_like(h)
    w = np.zeros_like(h)
    w_sw = (V - R * ilim) / kg if np.isfinite(ilim) else -1.0
    t1 = 0.0
    th1 = 0.0
    if w_sw > 0 and wss > 0:
        A1 = (wss - K * (V - R * ilim)) / tau
        B1 = (1.0 - K * kg) / tau
        if A1 <= 0:
            return theta, w  # the limited torque cannot beat friction
        x = B1 * w_sw / A1
        t1 = np.inf if x >= 1 else (w_sw / A1 if abs(x) < 1e-9 else -np.log1p(-x) / B1)
        ph1 = h < t1
        hh = h[ph1]
        theta[ph1] = A1 * _psi(B1, hh)
        w[ph1] = A1 * _phi(B1, hh)
        if not np.isfinite(t1):
            return s * theta, s * w
        th1 = float(A1 * _psi(B1, np.array([t1]))[0])
        w0 = w_sw
    else:
        w0 = 0.0
    ph2 = h >= t1
    r = h[ph2] - t1
    e = np.exp(-r / tau)
    theta[ph2] = th1 + wss * r + (w0 - wss) * tau * (1 - e)
    w[ph2] = wss + (w0 - wss) * e
    w[h <= 0] = 0.0
    return s * theta, s * w


def step_position_lag(
    t: np.ndarray, V: float, tau: float, wss: float, td: float, K: float, kg: float, taue: float
) -> tuple[np.ndarray, np.ndarray]:
    """Position and speed after a step of ``V`` at t = td, from rest at 0, with an electrical lag.

    With the current as a state (time constant ``taue`` = L/R) and j = R i in volts, the base
    model's step (tau, w_ss, K, kg as in :func:`step_position`) becomes, while moving::

        dw/dt = (K j - (1 - K kg) w - (K V - w_ss)) / tau
        taue dj/dt = V - j - kg w

    The shaft stays at rest while K j <= K V - w_ss (friction holds it), i.e. until
    t_b = taue ln(K V / w_ss) after the step; from there the linear system is solved in closed
    form through the eigenvalues of its 2x2 matrix (complex ones included).
    """
    s = 1.0 if V >= 0 else -1.0
    V, wss = abs(V), abs(wss)
    h = np.maximum(np.asarray(t, float) - td, 0.0)
    theta = np.zeros_like(h)
    w = np.zeros_like(h)
    if wss <= 0 or K * V <= wss or taue <= 0:
        return theta, w
    tb = taue * np.log(K * V / wss)
    # A = [[a, b], [c, d]]: eigenvalues in closed form, eigenvectors (b, lam - a) (b = K / tau > 0)
    a, b, c, d = -(1.0 - K * kg) / tau, K / tau, -kg / taue, -1.0 / taue
    lam1, lam2 = _eig2(a, b, c, d)
    if abs(lam1 - lam2) < 1e-9 * max(abs(lam1), 1.0):  # repeated root: nudge (error ~1e-9)
        a *= 1 + 1e-6
        lam1, lam2 = _eig2(a, b, c, d)
    y0, y1 = -wss, (V - wss / K) - (V - kg * wss)  # deviation from equilibrium
    # (b, b; lam1 - a, lam2 - a) (c1, c2)' = (y0, y1)'
    det = b * (lam2 - lam1)
    c1 = (y0 * (lam2 - a) - b * y1) / det
    c2 = (b * y1 - y0 * (lam1 - a)) / det
    moving = h > tb
    r = h[moving] - tb
    e1, e2 = np.exp(lam1 * r), np.exp(lam2 * r)
    w[moving] = wss + np.real(b * c1 * e1 + b * c2 * e2)
    theta[moving] = wss * r + np.real(b * c1 * (e1 - 1.0) / lam1 + b * c2 * (e2 - 1.0) / lam2)
    return s * theta, s * w


SKIP_SHARE = 0.99  # a shared effect is not fitted where every step with its own value keeps this share of the SSE


def _own_sse(steps, fn, x_start, lb, ub, lo, hi, own) -> float:
    """The steps' summed squared error with every step fitted alone, its shared parameter its own (started at
    ``own(step)``): a lower bound of any joint fit's, which shares one value."""
    total = 0.0
    for i, si in enumerate(steps):
        sli = slice(3 * i, 3 * i + 3)
        one = fit(
            lambda x, si=si: fn(si, x[:3], x[3]) - si.theta,
            list(x_start[sli]) + [min(max(own(si), lo), hi)],
            bounds=(lb[sli] + [lo], ub[sli] + [hi]),
            method="trf",
        )
        total += one.sse
    return total


PROFILED = 2  # shared values whose profile (every step refitted under it) is computed


def _profile_start(steps, fn, x_start, lb, ub, top, best, shared):
    """(start of every step's unknowns, the shared value) for a joint fit. The top step's own answer ``best``
    and the other candidate ``shared`` values ranked by the whole set's squared error at ``x_start`` (the top
    step at ``best``): under it and the PROFILED - 1 best of them, every step is refitted alone, and the value
    whose summed squared error is then lowest wins. Each step starts near its answer, so the joint fit of all
    steps needs a few SVDs of its whole Jacobian instead of twenty-five, and a value the top step alone does
    not determine (a short level's current limit) cannot mislead it."""
    cands = []
    for v in shared:
        if all(abs(v - c) > 1e-3 * max(abs(c), 1e-12) for c in cands):
            cands.append(v)
    x_top = np.array(x_start, float)
    x_top[3 * top : 3 * top + 3] = best.x[:3]

    def sse_at(v):
        return sum(float(np.sum((fn(si, x_top[3 * i : 3 * i + 3], v) - si.theta) ** 2)) for i, si in enumerate(steps))

    first = float(best.x[3])  # the top step's own answer, and the others by the ranking
    others = [v for v in cands if abs(v - first) > 1e-3 * max(abs(first), 1e-12)]
    ranked = [first] + sorted(others, key=lambda v: (not np.isfinite(e := sse_at(v)), e))[: PROFILED - 1]
    out = None
    for v in ranked:
        x0, sse = x_top.copy(), 0.0
        for i, si in enumerate(steps):
            sli = slice(3 * i, 3 * i + 3)
            one = fit(lambda x, si=si: fn(si, x, v) - si.theta, x0[sli], bounds=(lb[sli], ub[sli]), method="trf")
            x0[sli] = one.x
            sse += one.sse
            if out is not None and sse >= out[2]:
                break  # (already worse than the best candidate)
        else:
            out = (x0, v, sse) if out is None or sse < out[2] else out
    return out[0], out[1]


@dataclass(frozen=True, eq=False)
class StepData:
    """One voltage step cut out of a motor-step experiment."""

    id: str
    t: np.ndarray  # time since the logged step (s)
    theta: np.ndarray  # position relative to the rest position before the step (rad)
    V: float  # step voltage (mean of the logged level)
    dt: float
    t_end: float  # time from the step to the end of the level


@dataclass(frozen=True, eq=False)
class StepFit:
    """Result of fitting every step: per-step tau, steady speed, delay, and the shared drive effect
    (a current limit or an electrical lag) when the data show one."""

    steps: tuple[StepData, ...]
    tau: np.ndarray
    tau_std: np.ndarray
    wss: np.ndarray
    wss_std: np.ndarray
    delay: np.ndarray
    delay_std: np.ndarray
    rms: np.ndarray  # position residual rms per step (rad)
    ilim: float  # inf: none modelled
    ilim_std: float
    limited: np.ndarray  # bool per step: the limit acts at its start
    sse_free: float  # SSE of the first-order steps alone
    sse_limited: float  # SSE with the fitted limit
    detected: bool  # the current limit is detected and modelled
    F: float  # F statistic of the limit
    result: FitResult  # the joint least-squares fit (before the count refits)
    K: float
    kg: float
    R: float
    taue: float = 0.0  # electrical time constant L/R; 0: none modelled
    taue_std: float = float("nan")
    lag_detected: bool = False
    F_lag: float = 0.0
    sse_lag: float = float("nan")
    offset: np.ndarray | None = None  # per step: c of the count refit (rad; None or 0: none)

    def curve(self, t: np.ndarray, V: float, tau: float, wss: float, delay: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and speed of a step of ``V`` from rest under the drive effect fitted (the lag or the limit)."""
        if self.lag_detected:
            return step_position_lag(t, V, tau, wss, delay, self.K, self.kg, self.taue)
        return step_position(t, V, tau, wss, delay, self.K, self.kg, self.R, self.ilim)

    def position(self, i: int, t: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Fitted position (as the encoder logs it: minus the count refit's c after the step) and speed of step
        ``i`` (at its sample times, or at ``t``)."""
        s = self.steps[i]
        t = s.t if t is None else t
        th, w = self.curve(t, s.V, self.tau[i], self.wss[i], self.delay[i])
        if self.offset is not None:
            th = th - self.offset[i] * (np.asarray(t) >= 0)
        return th, w


def cut_step(rec: Recording, quantum: float) -> StepData | None:
    """The step of a motor-step experiment, or None when the shaft did not move (below breakaway)."""
    t, V, th = rec.t, rec["voltage"], rec["position"]
    if len(t) < 10:
        raise NoAnswerError(f"experiment '{rec.id}' (motor-step): only {len(t)} samples, too few for a step fit")
    hi = np.abs(V) > 0.5 * np.max(np.abs(V))
    if not hi.any() or np.max(np.abs(V)) < 1e-6:
        raise NoAnswerError(f"experiment '{rec.id}' (motor-step): the voltage never steps away from 0")
    k = int(np.argmax(hi))
    if k < 2:
        raise NoAnswerError(
            f"experiment '{rec.id}' (motor-step): the step is at the first samples; no rest level before it"
        )
    lvl = float(np.median(V[hi]))
    same = np.abs(V[k:] - lvl) <= max(0.25 * abs(lvl), 5 * float(np.std(V[:k])) + 1e-9)
    end = k + (int(np.argmin(same)) if not same.all() else len(same))
    # the logged step is seen at sample k, so it happened in (t[k-1], t[k]]: time zero is the
    # middle of that interval and the fitted delay is unbiased to within +-dt/2
    ts = 0.5 * (t[k - 1] + t[k])
    rest = float(np.median(th[:k]))
    tt = t[k - 1 : end] - ts
    rel = th[k - 1 : end] - rest
    if np.max(np.abs(rel)) < 3 * quantum:
        return None
    return StepData(rec.id, tt, rel, float(np.mean(V[k:end])), float(np.median(np.diff(t))), float(tt[-1]))


def _initial(step: StepData) -> tuple[float, float]:
    """Data-driven start: steady speed from the last third, tau from the position lag."""
    n = len(step.t)
    tail = slice(2 * n // 3, n)
    t, th = step.t[tail], step.theta[tail]
    if len(t) < 2 or np.ptp(t) <= 0:  # a tail of one instant: no slope to read (no RankWarning)
        return 0.0, max(2 * step.dt, 0.05)
    (a, c), *_ = np.linalg.lstsq(np.column_stack([t, np.ones_like(t)]), th, rcond=None)
    wss = float(a)
    # theta -> wss (t - td - tau) for t >> tau: the intercept gives td + tau
    lag = max(-c / wss, 2 * step.dt) if wss != 0 else 0.05
    return abs(wss), float(lag)


F_MIN = 30.0  # a shared drive effect needs an F statistic this large ...
SSE_GAIN = 0.95  # ... and at most this share of the first-order steps' squared error


def on_counts(st: StepData, q: float | None) -> bool:
    """The step's positions are whole encoder counts ``q`` from its rest (a floored encoder, as logged)."""
    if not q or not np.isfinite(q) or q <= 0:
        return False
    k = st.theta / q
    return bool(np.all(np.abs(k - np.round(k)) < 1e-6))


def count_refit(st: StepData, fn, x: np.ndarray, lb, ub, q: float) -> FitResult:
    """(tau, w_ss, delay, c) of one step refitted to what a floored encoder says (the shared effect held in
    ``fn``). A logged count n means the shaft is in [n q, (n + 1) q), so its position is best read as the
    count's middle, and the rest count holds the shaft at an unknown place phi q inside it: the move from
    rest is then the logged move plus c = (1/2 - phi) q, the same c for every sample after the step (for
    those still in the rest count too, whose move lies in [-phi q, (1 - phi) q)). c, in [-q/2, q/2] (bounded
    by [-q, q], so that a rest on a count's edge is not clipped), is fitted with the step; its std enters
    tau's.

    Fitting the logged counts as if they were the position is biased where the first counts matter (a
    short, slow step: every moving count lags the shaft by half a count, the rest count by phi: tau 1.6-3 %
    low at 2-3 V over 1.5-2 tau) and scatters with phi; the refit removes the bias
    (tests/test_fit_motor.py)."""
    after = (st.t >= 0).astype(float)
    return fit(
        lambda z: fn(st, z[:3]) - st.theta - z[3] * after,
        np.concatenate([x, [0.0]]),
        bounds=(list(lb) + [-q], list(ub) + [q]),
        method="trf",
    )


@dataclass(frozen=True, eq=False)
class _Steps:
    """The joint problem of :func:`fit_steps`: the steps stacked (``offs``, ``N`` samples), each step's (tau, w_ss,
    delay) with its bounds and names, the Jacobian's sparsity with one shared column last, and the two step models
    (first order with a current limit, and with an electrical lag)."""

    steps: list
    K: float
    kg: float
    R: float
    offs: np.ndarray
    N: int
    x0: list
    lb: list
    ub: list
    names: list
    sparsity: object

    def first(self, st, x, shared):
        """The first-order step's position with ``shared`` the drive's current limit (inf: none)."""
        return step_position(st.t, st.V, *x, self.K, self.kg, self.R, shared)[0]

    def lagged(self, st, x, shared):
        """The step's position with ``shared`` the electrical lag L/R."""
        return step_position_lag(st.t, st.V, *x, self.K, self.kg, shared)[0]

    def resid(self, x, fn, shared):
        """Every step's residual, stacked, at per-step parameters ``x`` and the ``shared`` one."""
        out = np.empty(self.N)
        for i, st in enumerate(self.steps):
            out[self.offs[i] : self.offs[i + 1]] = fn(st, x[3 * i : 3 * i + 3], shared) - st.theta
        return out


def _problem(steps: list[StepData], K: float, kg: float, R: float) -> _Steps:
    """Stage 1: the starts, bounds and sparsity of the joint fit."""
    n = len(steps)
    offs = np.concatenate([[0], np.cumsum([len(s.t) for s in steps])])
    x0, lb, ub, names = [], [], [], []
    for s in steps:
        wss, lag = _initial(s)
        tau0 = max(min(lag, s.t_end / 3), 3 * s.dt)
        x0 += [tau0, wss, 0.0]
        lb += [0.5 * s.dt, 0.0, -0.5 * s.dt]
        ub += [max(10 * s.t_end, s.dt), 10 * wss + 1.0, max(0.1 * s.t_end, 3 * s.dt)]
        names += [f"tau[{s.id}]", f"wss[{s.id}]", f"delay[{s.id}]"]
    sparsity = lil_matrix((offs[-1], 3 * n + 1), dtype=int)
    for i in range(n):
        sparsity[offs[i] : offs[i + 1], 3 * i : 3 * i + 3] = 1
        sparsity[offs[i] : offs[i + 1], 3 * n] = 1
    return _Steps(steps, K, kg, R, offs, int(offs[-1]), x0, lb, ub, names, sparsity)


def _first_order(pb: _Steps) -> tuple[np.ndarray, FitResult]:
    """Stage 2: without a shared effect the steps are independent: one small fit each, then the joint covariance;
    (every step's answer, the joint result)."""
    n, lb, ub = len(pb.steps), pb.lb, pb.ub
    x_free = np.array(pb.x0)
    for i, st in enumerate(pb.steps):
        sl = slice(3 * i, 3 * i + 3)
        one = fit(
            lambda x, st=st: pb.first(st, x, np.inf) - st.theta, x_free[sl], bounds=(lb[sl], ub[sl]), method="trf"
        )
        x_free[sl] = one.x
    free = fit(
        lambda x: pb.resid(x, pb.first, np.inf),
        x_free,
        pb.names,
        (lb, ub),
        jac_sparsity=pb.sparsity[:, : 3 * n],
        method="trf",
        max_nfev=5,
    )
    return x_free, free


def _shared_starts(pb: _Steps, x_free: np.ndarray) -> np.ndarray:
    """A drive effect distorts some steps' first-order tau (a long current-limited start looks like a slow motor):
    the shared fits start every step from the median tau where its own is far from it."""
    n = len(pb.steps)
    x_start = x_free.copy()
    taus = x_start[0 : 3 * n : 3]
    med = float(np.median(taus))
    x_start[0 : 3 * n : 3] = np.clip(
        np.where(np.abs(taus / med - 1.0) > 0.5, med, taus), pb.lb[0 : 3 * n : 3], pb.ub[0 : 3 * n : 3]
    )
    return x_start


def _shared_fit(pb: _Steps, free: FitResult, fn, name, fracs, scale, lo, hi, x_start, ub, own=None, bar=np.inf):
    """Joint fit with one shared parameter, started where the profile of the whole set's squared error is
    lowest among the top step's answers from ``fracs * scale`` and those values themselves; (None, 0) without
    fitting where every step given its own value (started at ``own(step)``) gains less than 1 - SKIP_SHARE of
    the first-order steps' squared error, or stays above ``bar`` (the squared error of a rival effect): one
    shared value cannot do better, so the effect could neither pass nor win. (The fit, its F statistic.)"""
    steps, lb = pb.steps, pb.lb
    top = int(np.argmax([abs(s.V) for s in steps]))
    st, sl = steps[top], slice(3 * top, 3 * top + 3)
    if own is not None and _own_sse(steps, fn, x_start, lb, ub, lo, hi, own) > min(SKIP_SHARE * free.sse, bar):
        return None, 0.0
    starts = [
        fit(
            lambda x: fn(st, x[:3], x[3]) - st.theta,
            list(x_start[sl]) + [f * scale],
            bounds=(lb[sl] + [lo], ub[sl] + [hi]),
            method="trf",
        )
        for f in fracs
    ]
    best = min(starts, key=lambda r: r.sse)
    x0, shared0 = _profile_start(
        steps, fn, x_start, lb, ub, top, best, [float(r.x[3]) for r in starts] + [f * scale for f in fracs]
    )
    res = fit(
        lambda x: pb.resid(x[:-1], fn, x[-1]),
        list(x0) + [shared0],
        pb.names + [name],
        (lb + [lo], list(ub) + [hi]),
        jac_sparsity=pb.sparsity,
        method="trf",
    )
    F = (free.sse - res.sse) / max(res.sse / max(pb.N - len(res.x), 1), 1e-300)
    return res, float(F)


def _current_limit(pb: _Steps, free: FitResult, x_start: np.ndarray):
    """Stage 3: one current limit shared by every step; (its fit or None, F, whether the data show it)."""
    vmax, R = max(abs(s.V) for s in pb.steps), pb.R
    # (no lower bound first: a step's own limit is flat above its V/R, and those fits cost more than the joint)
    lim, F = _shared_fit(
        pb, free, pb.first, "current_limit", (0.2, 0.4, 0.6, 0.8), vmax / R, 1e-6, 10 * vmax / R, x_start, pb.ub
    )
    detected = bool(lim is not None and lim.x[-1] < vmax / R * 0.98 and F > F_MIN and lim.sse < SSE_GAIN * free.sse)
    return lim, F, detected


def _electrical_lag(pb: _Steps, free: FitResult, x_start: np.ndarray, bar: float):
    """Stage 4: one electrical lag L/R shared by every step, skipped where it could not beat ``bar`` (the current
    limit's squared error); (its fit or None, F, whether the data show it, the bounds it was fitted in)."""
    steps, n, K, ub = pb.steps, len(pb.steps), pb.K, pb.ub
    dt = min(s.dt for s in steps)
    # an electrical lag looks like a delay to the first-order fit: start near the delays it found
    d_free = max(float(np.median(free.x[2 : 3 * n : 3])), 2 * dt)
    t_end = min(s.t_end for s in steps)
    x_nodelay = x_start.copy()
    x_nodelay[2 : 3 * n : 3] = 0.0  # the lag takes over what the first-order fits saw as a delay
    # friction makes w_ss < K |V| (the lagged current must reach K V - w_ss before the shaft moves);
    # a short level's first-order fit may overshoot it
    ub_lag = list(ub)
    for i, st in enumerate(steps):
        top_w = (1.0 - 1e-6) * K * abs(st.V)
        ub_lag[3 * i + 1] = min(ub[3 * i + 1], top_w)
        x_nodelay[3 * i + 1] = min(x_nodelay[3 * i + 1], 0.97 * top_w)
    lag, F_lag = _shared_fit(
        pb,
        free,
        pb.lagged,
        "taue",
        (0.3, 0.7, 1.2),
        d_free,
        0.1 * dt,
        0.5 * t_end,
        x_nodelay,
        ub_lag,
        own=lambda st: d_free,
        bar=bar,
    )
    ok = bool(lag is not None and lag.x[-1] > 0.5 * dt and F_lag > F_MIN and lag.sse < SSE_GAIN * free.sse)
    return lag, F_lag, ok, ub_lag


def fit_steps(
    steps: list[StepData],
    K: float,
    kg: float,
    R: float,
    model_limit: bool = True,
    model_lag: bool = True,
    quantum: float | None = None,
) -> StepFit:
    """Fit every step (tau, w_ss, delay each); then, sharing one parameter over all steps, a drive
    current limit and an electrical lag (L/R). The drive effect that the data show (F statistic
    above F_MIN and a clear drop in squared error) and that fits best is kept. With the encoder's count
    ``quantum`` (rad) and positions on whole counts, every step is then refitted with its rest's place inside
    its count (:func:`count_refit`, the shared effect held): its tau, speed and delay and their stds are that
    refit's.

    In named stages: the joint problem (:func:`_problem`), the first-order steps (:func:`_first_order`), the shared
    fits' starts (:func:`_shared_starts`), the current limit (:func:`_current_limit`) and the electrical lag
    (:func:`_electrical_lag`), the drive effect kept, and the count refits."""
    n = len(steps)
    pb = _problem(steps, K, kg, R)
    x_free, free = _first_order(pb)
    x_start = _shared_starts(pb, x_free)
    ilim, ilim_std, F, detected, lim = np.inf, np.nan, 0.0, False, None
    if model_limit:
        lim, F, detected = _current_limit(pb, free, x_start)
    taue, taue_std, F_lag, lag_ok, lag, ub_lag = 0.0, np.nan, 0.0, False, None, pb.ub
    if model_lag:
        lag, F_lag, lag_ok, ub_lag = _electrical_lag(pb, free, x_start, lim.sse if detected else np.inf)
    best = free
    if detected and lag_ok:  # both explain something: keep the one that fits better
        if lag.sse < lim.sse:
            detected = False
        else:
            lag_ok = False
    if detected:
        best, ilim, ilim_std = lim, float(lim.x[-1]), float(lim.std[-1])
    elif lag_ok:
        best, taue, taue_std = lag, float(lag.x[-1]), float(lag.std[-1])
    x, sd = best.x.copy(), best.std.copy()
    model = (lambda st, z: pb.lagged(st, z, taue)) if lag_ok else (lambda st, z: pb.first(st, z, ilim))
    offset = np.zeros(n)
    if quantum is not None:  # the count refits, the drive effect held
        for i, st in enumerate(steps):
            if on_counts(st, quantum):
                sl = slice(3 * i, 3 * i + 3)
                one = count_refit(st, model, x[sl], pb.lb[sl], (ub_lag if lag_ok else pb.ub)[sl], quantum)
                if one.success and np.all(np.isfinite(one.std)):
                    x[sl], sd[sl], offset[i] = one.x[:3], one.std[:3], one.x[3]
    tau, wss, td = x[0 : 3 * n : 3], x[1 : 3 * n : 3], x[2 : 3 * n : 3]
    rms = np.array(
        [
            np.sqrt(np.mean((model(st, x[3 * i : 3 * i + 3]) - st.theta - offset[i] * (st.t >= 0)) ** 2))
            for i, st in enumerate(steps)
        ]
    )
    limited = np.array([np.isfinite(ilim) and abs(s.V) / R > ilim for s in steps])
    return StepFit(
        tuple(steps),
        tau,
        sd[0 : 3 * n : 3],
        wss,
        sd[1 : 3 * n : 3],
        td,
        sd[2 : 3 * n : 3],
        rms,
        ilim,
        ilim_std,
        limited,
        free.sse,
        lim.sse if detected else free.sse,
        detected,
        float(F),
        best,
        K,
        kg,
        R,
        taue,
        taue_std,
        lag_ok,
        float(F_lag),
        lag.sse if lag is not None else float("nan"),
        offset,
    )
