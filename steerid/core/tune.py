"""``tune-pid``: PID gains by fminsearch-style Nelder-Mead on J = sum (Q e^2 + R u^2) dt.

The closed loop is :func:`steerid.models.closed_loop.closed_loop` on the (possibly extended)
model. With ``R: auto`` the effort weight is the smallest for which the tuned loop's
controller output never exceeds the voltage limit (bisection in log R), so the loop uses the
drive without saturating, which the G-CART team reached by trying values of R by hand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.linalg import expm

from ..errors import InputError, NoAnswerError
from ..models.closed_loop import closed_loop
from ..models.params import LoadParams, Model
from .fminsearch import fminsearch
from .plant import ext_params
from .recording import Controller, Profile
from .stepinfo import StepInfo, stepinfo

# motor-shaft rad: 1 rad at a 5:1 column, in both directions, from and back to the centre
DEFAULT_TARGETS = ((0.0, 0.0), (0.5, 5.0), (3.5, 0.0), (6.5, -5.0), (9.5, 0.0))
SATURATION_TOLERANCE = 1.01      # the integrator held at the clamp (conditional anti-windup) touches the limit
PENALTY = 1e12
LOG_PER_TICK = 10


@dataclass(frozen=True)
class Scenario:
    targets: tuple[tuple[float, float], ...] = DEFAULT_TARGETS
    duration: float = 12.5
    start: float = 0.0
    rate_hz: float = 20.0
    v_limit: float = 24.0
    quantum: float = 0.0
    profile: Profile | None = None
    d_filter: float = 0.0
    Q: float = 1.0
    R: float | None = None           # None: auto


@dataclass(frozen=True, eq=False)
class Response:
    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    sp: np.ndarray
    index: float
    peak_u: float                    # largest |controller output| after the clamp
    peak_demand: float               # largest |output| before the clamp
    steps: tuple[StepInfo, ...]
    stable: bool


@dataclass(frozen=True)
class Metrics:
    rise_time_s: float
    overshoot_pct: float
    settling_time_s: float
    peak_voltage_V: float
    steady_state_error: float
    index: float


@dataclass(frozen=True, eq=False)
class Tuning:
    gains: tuple[float, float, float]
    R: float
    metrics: Metrics
    response: Response
    nfev: int
    nit: int
    message: str
    r_search: tuple[tuple[float, float], ...]        # (R, peak demand) tried
    baseline: tuple[Controller, Metrics, Response] | None = None
    robustness: tuple[tuple[str, Metrics, bool], ...] = ()
    margins: dict = field(default_factory=dict)
    notes: tuple[str, ...] = ()


def simulate(model: Model, gains, sc: Scenario) -> Response:
    E, delay = ext_params(model, False)
    dt = 1.0 / sc.rate_hz
    n_ticks = int(round(sc.duration * sc.rate_hz))
    t = np.arange(n_ticks * LOG_PER_TICK + 1) * (dt / LOG_PER_TICK)
    t_ref = np.array([a for a, _ in sc.targets], float)
    ref = np.array([b for _, b in sc.targets], float)
    vp, ap = (sc.profile.max_speed, sc.profile.max_accel) if sc.profile else (0.0, 0.0)
    kp, ki, kd = (abs(float(g)) for g in gains)
    y, w, u, sp, _, e, raw = closed_loop(E, delay, kp, ki, kd, sc.d_filter, 0, 1, sc.rate_hz, t, t_ref, ref,
                                         sc.v_limit, sc.start, sc.quantum, vp, ap)
    u_tick = np.clip(raw, -sc.v_limit, sc.v_limit)
    R = sc.R if sc.R is not None else 0.0
    big = 10.0 * max(float(np.max(np.abs(np.diff(np.concatenate([[sc.start], ref]))))), 1e-9)
    ok = bool(np.all(np.isfinite(y)) and np.max(np.abs(e)) < big)
    index = float(np.sum(sc.Q * e**2 + R * u_tick**2) * dt) if ok else PENALTY * (1.0 + float(np.nanmax(np.abs(e))))
    steps = []
    for i, (ts, target) in enumerate(sc.targets):
        if i == 0 and target == sc.start:
            continue
        te = sc.targets[i + 1][0] if i + 1 < len(sc.targets) else t[-1]
        m = (t >= ts - 1e-9) & (t <= te + 1e-9)
        if m.sum() < 3:
            continue
        y0 = float(np.interp(ts, t, y))
        if abs(target - y0) < 1e-9:
            continue
        steps.append(stepinfo(t[m] - ts, y[m], yinit=y0, yfinal=target, target=target))
        steps[-1] = replace(steps[-1], steady_state_error=abs(target - float(y[m][-1])))
    # stable: bounded and still following at the end (friction may keep it off the 2 % band)
    tail = np.abs(sp - y)[-max(len(y) // 10, 2):]
    still = bool(np.max(tail) <= 0.5 * big / 10.0 + 1e-9)
    return Response(t, y, u, sp, index, float(np.max(np.abs(u))), float(np.max(np.abs(raw))), tuple(steps),
                    ok and still)


def metrics(r: Response) -> Metrics:
    """Worst case over the scenario's steps."""
    def worst(attr):
        vals = [getattr(s, attr) for s in r.steps]
        return float(max(vals)) if vals and all(math.isfinite(v) for v in vals) else math.inf
    return Metrics(worst("rise_time"), worst("overshoot_pct"), worst("settling_time"), r.peak_u,
                   worst("steady_state_error"), r.index)


def _tune_once(model: Model, sc: Scenario, x0) -> tuple[np.ndarray, object]:
    res = fminsearch(lambda x: simulate(model, x, sc).index, x0)
    return np.abs(res.x), res


def tune(model: Model, sc: Scenario, x0=(1.0, 0.1, 0.05), baseline: Controller | None = None,
         perturb: float = 0.2) -> Tuning:
    """Tune kp, ki, kd for ``model`` on scenario ``sc`` (R from ``sc.R`` or found)."""
    if model.motor is None or model.load is None:
        raise InputError("tune-pid needs a voltage-driven model with a motor and a load block (model.yaml)")
    tried: list[tuple[float, float]] = []
    notes = []
    if sc.R is not None:
        R = sc.R
        gains, res = _tune_once(model, sc, x0)
    else:
        # smallest R whose tuned loop never asks for more than the limit: bisection on log10 R
        lo, hi = -6.0, 3.0
        best = None
        x_start = np.asarray(x0, float)
        for _ in range(10):
            mid = 0.5 * (lo + hi)
            s = replace(sc, R=10.0**mid)
            g, r = _tune_once(model, s, x_start)
            peak = simulate(model, g, s).peak_demand
            tried.append((10.0**mid, peak))
            if peak <= SATURATION_TOLERANCE * sc.v_limit:
                hi, best = mid, (10.0**mid, g, r)
                x_start = g
            else:
                lo = mid
            if hi - lo < 0.1:
                break
        if best is None:
            g, r = _tune_once(model, replace(sc, R=10.0**hi), x_start)
            best = (10.0**hi, g, r)
            notes.append("no effort weight kept the output under the limit; the largest tried is used")
        R, gains, res = best
    s = replace(sc, R=R)
    resp = simulate(model, gains, s)
    if not resp.stable:
        raise NoAnswerError("the tuned loop does not follow the scenario (it diverges or ends far from its "
                            "target); check the model and the scenario")
    base = None
    if baseline is not None:
        bs = replace(s, rate_hz=baseline.rate_hz, profile=baseline.profile or s.profile)
        br = simulate(model, (baseline.kp, baseline.ki, baseline.kd), bs)
        base = (baseline, metrics(br), br)
    rob = tuple(_robustness(model, gains, s, perturb))
    return Tuning(tuple(float(g) for g in gains), float(R), metrics(resp), resp, int(res.nfev), int(res.nit),
                  str(res.message), tuple(tried), base, rob, margins(model, gains, s), tuple(notes))


def _robustness(model: Model, gains, sc: Scenario, p: float):
    L = model.load
    for fj in (1 - p, 1 + p):
        for ff in (1 - p, 1 + p):
            m = replace(model, load=LoadParams(L.J * fj, L.b * ff, L.Tc * ff))
            r = simulate(m, gains, sc)
            yield (f"inertia {fj:.0%}, friction {ff:.0%}", metrics(r), r.stable)
    if model.extensions:
        r = simulate(replace(model, extensions=()), gains, sc)
        yield ("base model (no extensions)", metrics(r), r.stable)


def margins(model: Model, gains, sc: Scenario) -> dict:
    """Gain and phase margins of the loop linearised (no friction, no clamp): ZOH plant a/(s (J s + B))."""
    J, b, _ = model.shaft()
    m = model.motor
    a, B = m.kt / m.R, b + m.kt * m.kg / m.R
    T = 1.0 / sc.rate_hz
    A = np.array([[0.0, 1.0], [0.0, -B / J]])
    Bv = np.array([[0.0], [a / J]])
    M = expm(np.block([[A, Bv], [np.zeros((1, 3))]]) * T)
    Ad, Bd = M[:2, :2], M[:2, 2:]
    _, delay = ext_params(model, False)
    kp, ki, kd = (abs(g) for g in gains)
    w = np.logspace(-2, math.log10(math.pi / T * 0.999), 4000)
    z = np.exp(1j * w * T)
    P = np.array([(np.array([1.0, 0.0]) @ np.linalg.solve(zi * np.eye(2) - Ad, Bd))[0] for zi in z])
    if sc.d_filter > 0:
        al = sc.d_filter / (sc.d_filter + T)
        D = (1 - al) * (1 - 1 / z) / (T * (1 - al / z))
    else:
        D = (1 - 1 / z) / T
    C = kp + ki * T / (1 - 1 / z) + kd * D
    Lw = C * P * np.exp(-1j * w * delay)
    mag, ph = np.abs(Lw), np.unwrap(np.angle(Lw))
    out = {"phase_margin_deg": math.nan, "gain_margin_dB": math.inf, "crossover_rad_per_s": math.nan}
    ic = np.flatnonzero((mag[:-1] >= 1) & (mag[1:] < 1))
    if ic.size:
        k = int(ic[0])
        out["crossover_rad_per_s"] = float(w[k])
        out["phase_margin_deg"] = float(180.0 + np.degrees(ph[k]))
    ip = np.flatnonzero((ph[:-1] > -math.pi) & (ph[1:] <= -math.pi))
    if ip.size:
        out["gain_margin_dB"] = float(-20 * np.log10(mag[int(ip[0])]))
    return out


@dataclass(frozen=True, eq=False)
class Replay:
    id: str
    t: np.ndarray
    recorded: np.ndarray
    model: np.ndarray
    fit_pct: float
    rms: float


def replay(model: Model, rec, v_limit: float, quantum: float | None) -> Replay:
    """A recorded closed-loop experiment simulated on ``model`` with its own controller."""
    from .pid import simulate_closed_loop
    from .signal import fit_percent
    E, delay = ext_params(model, False)
    y = rec["position"] + (0.5 * quantum if quantum else 0.0)
    res = simulate_closed_loop(E, rec.controller, rec.t, rec.t, rec["reference"], v_limit, theta0=float(y[0]),
                               quantum=quantum or 0.0, delay=delay)
    err = res.position - y
    return Replay(rec.id, rec.t, y, res.position, fit_percent(y, res.position), float(np.sqrt(np.mean(err**2))))
