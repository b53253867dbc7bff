"""The moves a tuned loop is run on, and what a run of them measures.

A :class:`Scenario` is a list of commanded targets (time, motor-shaft angle) with the
controller's rate, profile, derivative filter, the drive's voltage limit and the encoder
resolution. With a recorded closed-loop experiment (``--baseline``) it is that log's own
moves: targets, directions, hold times, start and profile (:func:`from_log`). Without one
it spans small and large moves both ways (:data:`DEFAULT_TARGETS`).

:func:`run` is the loop as the rig runs it (:func:`steerid.models.closed_loop.closed_loop`,
the quantised encoder, the clamp, conditional anti-windup, the model's dead time) and
returns an :class:`Outcome`: the index J = sum (Q e^2 + R u^2) dt over every controller
update (holds included, so a loop that sticks short of a target pays for it), whether the
loop stayed bounded, the worst overshoot, the error left at the end of each hold, the peak
demand. :func:`simulate` adds MATLAB ``stepinfo`` per move for the report.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..core.plant import ext_params
from ..core.recording import Controller, Profile, Recording
from ..core.stepinfo import StepInfo, stepinfo
from ..models.closed_loop import closed_loop
from ..models.layout import kernel_array
from ..models.params import Model

# motor-shaft rad: small (5 rad, 1 rad at a 5:1 column) and large (30 rad) moves, both ways
DEFAULT_TARGETS = ((0.0, 0.0), (0.5, 5.0), (3.5, 0.0), (6.5, -5.0), (9.5, 0.0), (12.5, 30.0), (16.5, 0.0),
                   (20.5, -30.0), (24.5, 0.0))
DEFAULT_DURATION = 28.5
PENALTY = 1e12                  # a diverging loop's index: finite, and above anything a bounded loop scores
LOG_PER_TICK = 10               # samples per controller period in the reported responses
SEARCH_LOG_PER_TICK = 2         # ... and in the search, where only the updates and the peaks count


@dataclass(frozen=True)
class Scenario:
    targets: tuple[tuple[float, float], ...] = DEFAULT_TARGETS
    duration: float = DEFAULT_DURATION
    start: float = 0.0
    rate_hz: float = 20.0
    v_limit: float = 24.0
    quantum: float = 0.0
    profile: Profile | None = None
    d_filter: float = 0.0
    Q: float = 1.0
    R: float | None = None           # None: auto (Bryson's rule, see tune.search)
    source: str = "default"          # "default", "config" or the recorded experiment's id

    def largest_move(self) -> float:
        levels = np.array([self.start] + [b for _, b in self.targets], float)
        return float(max(np.max(np.abs(np.diff(levels))), 1e-9))


@dataclass(frozen=True, eq=False)
class Outcome:
    """What one run of the scenario measures (cheap: no stepinfo)."""

    index: float
    bounded: bool                    # finite, never 10 moves away, still following at the end
    overshoot_pct: float             # worst move
    final_errors: np.ndarray         # |error| the encoder reads at the end of each hold (rad)
    peak_demand: float               # largest |controller output| before the clamp
    peak_u: float                    # ... after it
    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    sp: np.ndarray


@dataclass(frozen=True, eq=False)
class Response:
    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    sp: np.ndarray
    index: float
    peak_u: float
    peak_demand: float
    steps: tuple[StepInfo, ...]
    stable: bool
    final_errors: np.ndarray


def from_log(rec: Recording, v_limit: float, quantum: float) -> Scenario:
    """The recorded loop's own moves: its targets as commanded, start, duration, rate and profile."""
    t, ref = rec.t, rec["reference"]
    change = np.flatnonzero(np.diff(ref) != 0.0) + 1
    targets = [(0.0, float(ref[0]))] + [(float(t[k] - t[0]), float(ref[k])) for k in change]
    ctrl = rec.controller
    start = float(rec["position"][0]) + 0.5 * quantum
    return Scenario(targets=tuple(targets), duration=float(t[-1] - t[0]), start=start, rate_hz=ctrl.rate_hz,
                    v_limit=v_limit, quantum=quantum, profile=ctrl.profile, source=rec.id)


def move_sizes(sc: Scenario) -> np.ndarray:
    """|size| of every move of the scenario (the first is the hold at the start when its target is there)."""
    levels = [sc.start] + [b for _, b in sc.targets]
    return np.abs(np.diff(np.array(levels, float)))


def _still(sc: Scenario) -> float:
    """A move no larger than this (two encoder counts) is a hold, not a step."""
    return max(2.0 * sc.quantum, 1e-9)


def _moves(sc: Scenario):
    """(start time, end time, target) of every move of the scenario."""
    out = []
    for i, (ts, target) in enumerate(sc.targets):
        te = sc.targets[i + 1][0] if i + 1 < len(sc.targets) else sc.duration
        out.append((ts, te, target))
    return out


def run(model: Model, gains, sc: Scenario, log_per_tick: int = SEARCH_LOG_PER_TICK,
        ctrl: Controller | None = None) -> Outcome:
    """Run the scenario with ``gains`` (taken as |gains|) on ``model``; ``ctrl`` gives a recorded
    controller's derivative and anti-windup variants (default: error derivative, conditional)."""
    E, delay = ext_params(model, model.motor is None)
    dt = 1.0 / sc.rate_hz
    n_ticks = int(round(sc.duration * sc.rate_hz))
    t = np.arange(n_ticks * log_per_tick + 1) * (dt / log_per_tick)
    t_ref = np.array([a for a, _ in sc.targets], float)
    ref = np.array([b for _, b in sc.targets], float)
    vp, ap = (sc.profile.max_speed, sc.profile.max_accel) if sc.profile else (0.0, 0.0)
    kp, ki, kd = (abs(float(g)) for g in gains)
    dmeas = 1 if ctrl is not None and ctrl.derivative == "measurement" else 0
    aw = 0 if ctrl is not None and ctrl.anti_windup == "none" else 1
    y, w, u, sp, t_tick, e, raw = closed_loop(kernel_array(E), float(delay), kp, ki, kd,
                                              float(sc.d_filter), dmeas, aw, float(sc.rate_hz), t, t_ref, ref,
                                              float(sc.v_limit), float(sc.start), float(sc.quantum), float(vp),
                                              float(ap))
    u_tick = np.clip(raw, -sc.v_limit, sc.v_limit)
    R = sc.R if sc.R is not None else 0.0
    big = 10.0 * sc.largest_move()
    finite = bool(np.all(np.isfinite(y)) and np.all(np.isfinite(e)))
    ok = finite and float(np.max(np.abs(e))) < big
    tail = np.abs(sp - y)[-max(len(y) // 10, 2):]
    ok = ok and bool(np.max(tail) <= 0.5 * big / 10.0 + 1e-9)
    if finite and float(np.max(np.abs(e))) < big:
        index = float(np.sum(sc.Q * e**2 + R * u_tick**2) * dt)
    else:
        index = PENALTY * (1.0 + (float(np.nanmax(np.abs(e))) if np.any(np.isfinite(e)) else 1e6))
    over, finals = 0.0, []
    y0 = sc.start
    for ts, te, target in _moves(sc):
        m = (t >= ts - 1e-9) & (t <= te + 1e-9)
        if not np.any(m):
            continue
        start = float(np.interp(ts, t, y)) if ts > 0 else y0
        step = target - start
        if abs(step) > _still(sc) and finite:
            over = max(over, 100.0 * float(np.max((y[m] - target) * math.copysign(1.0, step))) / abs(step))
        k = np.flatnonzero(t_tick <= te - 1e-9)
        finals.append(abs(float(e[k[-1]])) if k.size and finite else math.inf)
    return Outcome(index, ok, over, np.array(finals), float(np.max(np.abs(raw))) if finite else math.inf,
                   float(np.max(np.abs(u))) if finite else math.inf, t, y, u, sp)


def simulate(model: Model, gains, sc: Scenario, ctrl: Controller | None = None) -> Response:
    """:func:`run` sampled finely, with MATLAB ``stepinfo`` of every move."""
    o = run(model, gains, sc, LOG_PER_TICK, ctrl)
    t, y = o.t, o.y
    steps = []
    for i, (ts, te, target) in enumerate(_moves(sc)):
        m = (t >= ts - 1e-9) & (t <= te + 1e-9)
        if m.sum() < 3:
            continue
        y0 = float(np.interp(ts, t, y))
        if abs(target - y0) <= _still(sc):
            continue
        s = stepinfo(t[m] - ts, y[m], yinit=y0, yfinal=target, target=target)
        steps.append(replace(s, steady_state_error=abs(target - float(y[m][-1]))))
    return Response(t, y, o.u, o.sp, o.index, o.peak_u, o.peak_demand, tuple(steps), o.bounded, o.final_errors)


@dataclass(frozen=True)
class Metrics:
    rise_time_s: float
    overshoot_pct: float
    settling_time_s: float
    peak_voltage_V: float
    steady_state_error: float
    index: float
    peak_demand_V: float = math.nan


def metrics(r: Response) -> Metrics:
    """Worst case over the scenario's moves."""
    def worst(attr):
        vals = [getattr(s, attr) for s in r.steps]
        return float(max(vals)) if vals and all(math.isfinite(v) for v in vals) else math.inf
    sse = float(np.max(r.final_errors)) if r.final_errors.size else math.nan
    return Metrics(worst("rise_time"), worst("overshoot_pct"), worst("settling_time"), r.peak_u, sse, r.index,
                   r.peak_demand)


@dataclass(frozen=True, eq=False)
class Replay:
    id: str
    t: np.ndarray
    recorded: np.ndarray
    model: np.ndarray
    fit_pct: float
    rms: float


def replay(model: Model, rec: Recording, v_limit: float, quantum: float | None) -> Replay:
    """A recorded closed-loop experiment simulated on ``model`` with its own controller."""
    from ..core.pid import simulate_closed_loop
    from ..core.signal import fit_percent
    E, delay = ext_params(model, False)
    y = rec["position"] + (0.5 * quantum if quantum else 0.0)
    res = simulate_closed_loop(E, rec.controller, rec.t, rec.t, rec["reference"], v_limit, theta0=float(y[0]),
                               quantum=quantum or 0.0, delay=delay)
    err = res.position - y
    return Replay(rec.id, rec.t, y, res.position, fit_percent(y, res.position), float(np.sqrt(np.mean(err**2))))
