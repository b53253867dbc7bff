"""The moves a tuned loop is run on, and what a run of them measures.

A :class:`Scenario` is a list of commanded targets (time, motor-shaft angle) with the
controller's rate, profile, derivative filter, the drive's voltage limit and the encoder
resolution. With a recorded closed-loop experiment (``--baseline``) it is that log's own
moves: targets, directions, hold times, start and profile (:func:`from_log`). Without one
it spans small and large moves both ways (:data:`DEFAULT_TARGETS`).

:func:`run_scenario` is the loop as the rig runs it (:func:`steerid.models.closed_loop.closed_loop`,
the quantised encoder, the clamp, conditional anti-windup, the model's dead time) and
returns an :class:`Outcome`: the index J = sum (Q e^2 + R u^2) dt over every controller
update (holds included, so a loop that sticks short of a target pays for it), whether the
loop stayed bounded, the worst overshoot, the error left at the end of each hold (the largest
the encoder reads over the hold's last :data:`FINAL_WINDOW_S`, so a loop that hunts across the
target is not judged by the instant it passes it), the peak demand and the time the drive is
saturated. :func:`simulate` adds MATLAB ``stepinfo`` per move for the report.

The controller's form (:class:`Form`, tune.yaml's ``controller`` block) is the textbook PID by
default; a rig whose controller allows it may take the derivative of the measurement (no kick
on a new target), weight the setpoint in the proportional term (kp (b r - y)) and add a Coulomb
friction compensation (uf sign(e) while |e| exceeds a deadband): the parameters a form leaves
free (``None``) are tuned with the gains (:class:`Pid` holds one setting).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from ..core.plant import ext_params
from ..core.recording import Controller, Profile, Recording
from ..core.stepinfo import StepInfo, stepinfo
from ..models.closed_loop import closed_loop, loop_outcome, loop_outcomes
from ..models.layout import kernel_array
from ..models.params import Model

# motor-shaft rad: small (5 rad, 1 rad at a 5:1 column) and large (30 rad) moves, both ways
DEFAULT_TARGETS = (
    (0.0, 0.0),
    (0.5, 5.0),
    (3.5, 0.0),
    (6.5, -5.0),
    (9.5, 0.0),
    (12.5, 30.0),
    (16.5, 0.0),
    (20.5, -30.0),
    (24.5, 0.0),
)
DEFAULT_DURATION = 28.5
PENALTY = 1e12  # a diverging loop's index: finite, and above anything a bounded loop scores
LOG_PER_TICK = 10  # samples per controller period in the reported responses
SEARCH_LOG_PER_TICK = 2  # ... and in the search, where only the updates and the peaks count
FINAL_WINDOW_S = 0.25  # the final error of a hold: the largest over its last 0.25 s (at least 3
FINAL_TICKS = 3  # controller updates, at most half the hold)


@dataclass(frozen=True)
class Form:
    """The controller the rig runs, as tune.yaml declares it; ``None`` marks a parameter tuned.

    Attributes
    ----------
    derivative : str
        ``"error"`` (the textbook PID) or ``"measurement"`` (minus the measured angle's derivative).
    anti_windup : str
        ``"conditional"`` (no integration while clamped) or ``"none"``.
    setpoint_weight : float or None
        b of kp (b r - y), in [0, 1]; 1 is the textbook PID; None: tuned.
    friction_compensation_V : float or None
        Volts added in the direction of the error while |e| > ``deadband_rad`` (0: none); None: tuned.
    deadband_rad : float
        Where the friction compensation stops (tune-pid sets it to the steady-state tolerance).
    """

    derivative: str = "error"
    anti_windup: str = "conditional"
    setpoint_weight: float | None = 1.0
    friction_compensation_V: float | None = 0.0
    deadband_rad: float = 0.0

    @property
    def free(self) -> tuple[str, ...]:
        """The form's parameters tuned with kp, ki, kd, in the order of the search vector."""
        return tuple(
            k
            for k, v in (
                ("setpoint_weight", self.setpoint_weight),
                ("friction_compensation_V", self.friction_compensation_V),
            )
            if v is None
        )

    @property
    def plain(self) -> bool:
        """The textbook PID of a closed-loop log (docs/recordings.md)."""
        return self.derivative == "error" and self.setpoint_weight == 1.0 and self.friction_compensation_V == 0.0

    def settings(self, x) -> "Pid":
        """The :class:`Pid` of a search vector (kp, ki, kd, then the free parameters; |x| taken, b clipped to 1)."""
        x = [abs(float(v)) for v in x]
        extra = dict(zip(self.free, x[3:]))
        b = extra.get("setpoint_weight", self.setpoint_weight)
        uf = extra.get("friction_compensation_V", self.friction_compensation_V)
        return Pid(x[0], x[1], x[2], min(float(b), 1.0), float(uf))


@dataclass(frozen=True)
class Pid:
    """One controller setting: the gains and the form's tuned parameters.

    Attributes
    ----------
    kp, ki, kd : float
        V/rad, V/(rad s), V s/rad.
    setpoint_weight : float
        b of kp (b r - y).
    friction_V : float
        The friction compensation (0: none).
    """

    kp: float
    ki: float
    kd: float
    setpoint_weight: float = 1.0
    friction_V: float = 0.0

    @property
    def gains(self) -> tuple[float, float, float]:
        """(kp, ki, kd)."""
        return (self.kp, self.ki, self.kd)


def as_pid(gains) -> Pid:
    """A :class:`Pid` from a Pid or a (kp, ki, kd) sequence."""
    if isinstance(gains, Pid):
        return gains
    kp, ki, kd = (abs(float(g)) for g in gains)
    return Pid(kp, ki, kd)


@dataclass(frozen=True)
class Scenario:
    """What tune-pid simulates and judges: the moves, the loop's rate and limits, the index.

    Attributes
    ----------
    targets : tuple[tuple[float, float], ...]
        (time s, target rad) of every move.
    duration : float
        Length (s).
    start : float
        The starting position (rad).
    rate_hz : float
        The controller's rate.
    v_limit : float
        The drive's voltage limit.
    quantum : float
        The encoder's count (rad; 0 for none).
    profile : Profile | None
        The setpoint profile, if the rig's controller has one.
    d_filter : float
        The derivative filter's time constant (s).
    Q : float
        Weight of e^2 in J.
    R : float | None
        Weight of u^2 (None: Bryson's rule).
    source : str
        "default", "config" or the recorded experiment's id.
    form : Form
        The controller's form (derivative, setpoint weight, friction compensation, anti-windup).
    """

    targets: tuple[tuple[float, float], ...] = DEFAULT_TARGETS
    duration: float = DEFAULT_DURATION
    start: float = 0.0
    rate_hz: float = 20.0
    v_limit: float = 24.0
    quantum: float = 0.0
    profile: Profile | None = None
    d_filter: float = 0.0
    Q: float = 1.0
    R: float | None = None  # None: auto (Bryson's rule, see tune.search)
    source: str = "default"  # "default", "config" or the recorded experiment's id
    form: Form = Form()

    def largest_move(self) -> float:
        """The largest step between successive targets (rad)."""
        levels = [self.start] + [b for _, b in self.targets]
        return float(max(max(abs(b - a) for a, b in zip(levels, levels[1:])), 1e-9))


@dataclass(frozen=True, eq=False)
class Outcome:
    """What one run of the scenario measures (cheap: no stepinfo)."""

    index: float
    bounded: bool  # finite, never 10 moves away, the last hold ending within half a move
    overshoot_pct: float  # worst move
    final_errors: np.ndarray  # |error| the encoder reads at the end of each hold (rad)
    peak_demand: float  # largest |controller output| before the clamp
    peak_u: float  # ... after it
    saturated_s: float  # time the controller's output is at the clamp
    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    sp: np.ndarray


@dataclass(frozen=True, eq=False)
class Response:
    """One closed-loop simulation of a scenario.

    Attributes
    ----------
    t : np.ndarray
        Times (s).
    y : np.ndarray
        Position.
    u : np.ndarray
        Controller output after the clamp.
    sp : np.ndarray
        Setpoint.
    index : float
        J = sum(Q e^2 + R u^2).
    peak_u : float
        Largest output after the clamp.
    peak_demand : float
        Largest output asked before the clamp.
    saturated_s : float
        Time spent at the clamp (s).
    steps : tuple[StepInfo, ...]
        stepinfo of every move.
    stable : bool
        Whether it stayed bounded.
    final_errors : np.ndarray
        Each hold's final error (rad).
    """

    t: np.ndarray
    y: np.ndarray
    u: np.ndarray
    sp: np.ndarray
    index: float
    peak_u: float
    peak_demand: float
    saturated_s: float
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
    return Scenario(
        targets=tuple(targets),
        duration=float(t[-1] - t[0]),
        start=start,
        rate_hz=ctrl.rate_hz,
        v_limit=v_limit,
        quantum=quantum,
        profile=ctrl.profile,
        source=rec.id,
        form=Form(derivative=ctrl.derivative, anti_windup=ctrl.anti_windup),
    )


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


def step_holds(sc: Scenario) -> list[float]:
    """How long the loop holds each step's target (s): the moves larger than a hold (two encoder counts), each until
    the next target or the scenario's end."""
    sizes = move_sizes(sc)
    return [te - ts for (ts, te, _), size in zip(_moves(sc), sizes) if size > _still(sc)]


@dataclass(frozen=True, eq=False)
class _Grid:
    """What every run of one scenario shares: the log and tick times and each move's slices of them."""

    t: np.ndarray
    t_ref: np.ndarray
    ref: np.ndarray
    moves: tuple  # per move: (start time, target, slice of t, slice of the ticks)
    arrays: tuple  # the same as arrays for the compiled outcome (models.closed_loop.loop_outcome)


@lru_cache(maxsize=32)
def _grid(sc: Scenario, log_per_tick: int) -> _Grid:
    dt = 1.0 / sc.rate_hz
    n_ticks = int(round(sc.duration * sc.rate_hz))
    t = np.arange(n_ticks * log_per_tick + 1) * (dt / log_per_tick)
    t_tick = np.arange(int(math.floor(t[-1] / dt + 1e-9)) + 1) * dt  # the kernel's update times
    moves = []
    for ts, te, target in _moves(sc):
        i0, i1 = np.searchsorted(t, ts - 1e-9, "left"), np.searchsorted(t, te + 1e-9, "right")
        if i1 <= i0:
            continue
        k0, k1 = np.searchsorted(t_tick, ts - 1e-9, "left"), np.searchsorted(t_tick, te - 1e-9, "right")
        if k1 > k0:
            window = min(max(FINAL_WINDOW_S, FINAL_TICKS * dt), 0.5 * (te - ts))
            k0 = max(k0, int(np.searchsorted(t_tick, t_tick[k1 - 1] - window - 1e-9, "left")))
        moves.append((float(ts), float(target), slice(int(i0), int(i1)), slice(int(k0), int(k1))))
    arrays = (
        np.array([m[0] for m in moves], float),
        np.array([m[1] for m in moves], float),
        np.array([m[2].start for m in moves], np.int64),
        np.array([m[2].stop for m in moves], np.int64),
        np.array([m[3].start for m in moves], np.int64),
        np.array([m[3].stop for m in moves], np.int64),
    )
    return _Grid(
        t,
        np.array([a for a, _ in sc.targets], float),
        np.array([b for _, b in sc.targets], float),
        tuple(moves),
        arrays,
    )


def kernel_plant(model: Model) -> tuple[np.ndarray, float]:
    """(kernel parameter array, dead time) of ``model``, as :func:`run_scenario` takes them precomputed."""
    E, delay = ext_params(model, model.motor is None)
    return kernel_array(E), float(delay)


def run_scenario(
    model: Model,
    gains,
    sc: Scenario,
    log_per_tick: int = SEARCH_LOG_PER_TICK,
    ctrl: Controller | None = None,
    plant: tuple[np.ndarray, float] | None = None,
) -> Outcome:
    """Run the scenario with ``gains`` (a :class:`Pid`, or kp, ki, kd taken as |gains|) on ``model``
    under the scenario's :class:`Form`; ``ctrl`` gives a recorded controller's derivative and
    anti-windup variants instead (a textbook PID otherwise); ``plant`` is ``kernel_plant(model)``
    where the caller runs one model many times."""
    E, delay = plant if plant is not None else kernel_plant(model)
    dt = 1.0 / sc.rate_hz
    g = _grid(sc, int(log_per_tick))
    t = g.t
    vp, ap = (sc.profile.max_speed, sc.profile.max_accel) if sc.profile else (0.0, 0.0)
    pid = as_pid(gains)
    derivative, anti_windup = (
        (ctrl.derivative, ctrl.anti_windup) if ctrl is not None else (sc.form.derivative, sc.form.anti_windup)
    )
    dmeas, aw = _switches(derivative, anti_windup)
    uf = pid.friction_V if ctrl is None else 0.0
    bw = pid.setpoint_weight if ctrl is None else 1.0
    y, w, u, sp, t_tick, e, raw = closed_loop(
        E,
        delay,
        pid.kp,
        pid.ki,
        pid.kd,
        float(sc.d_filter),
        dmeas,
        aw,
        float(bw),
        float(uf),
        float(sc.form.deadband_rad),
        float(sc.rate_hz),
        t,
        g.t_ref,
        g.ref,
        float(sc.v_limit),
        float(sc.start),
        float(sc.quantum),
        float(vp),
        float(ap),
    )
    R = sc.R if sc.R is not None else 0.0
    big = 10.0 * sc.largest_move()
    finite, index, e_max, over, finals, peak_d, peak_u, sat = loop_outcome(
        t, y, u, e, raw, float(sc.v_limit), float(sc.Q), float(R), dt, big, _still(sc), float(sc.start), *g.arrays
    )
    if finite:
        index, ok = _verdict(index, e_max, finals, big)
        return Outcome(index, ok, over, finals, peak_d, peak_u, sat, t, y, u, sp)
    # a loop whose simulation blew up: no overshoot or final error to speak of, a penalty above any index
    index = PENALTY * (1.0 + (float(np.nanmax(np.abs(e))) if np.any(np.isfinite(e)) else 1e6))
    return Outcome(index, False, 0.0, np.full(len(g.moves), math.inf), math.inf, math.inf, math.inf, t, y, u, sp)


def _verdict(index: float, e_max: float, finals: np.ndarray, big: float) -> tuple[float, bool]:
    """(index, bounded) of a finite run: never ``big`` (10 moves) away, the last hold ending within half the
    largest move; a run that went that far scores the penalty instead of its index."""
    ok = bool(e_max < big and (finals.size == 0 or finals[-1] <= 0.5 * big / 10.0 + 1e-9))
    return (float(index) if e_max < big else PENALTY * (1.0 + float(e_max))), ok


def _switches(derivative: str, anti_windup: str) -> tuple[int, int]:
    """The compiled loop's flags: derivative of the measurement, conditional anti-windup."""
    return (1 if derivative == "measurement" else 0), (0 if anti_windup == "none" else 1)


@dataclass(frozen=True, eq=False)
class Brief:
    """What the search needs of one perturbed plant's run (:func:`run_plants`)."""

    bounded: bool
    overshoot_pct: float
    final_errors: np.ndarray


def run_plants(plants: list[tuple[np.ndarray, float]], gains, sc: Scenario) -> list[Brief]:
    """The scenario on several plants (``kernel_plant`` of each) with one setting, in one compiled call: the
    same bounded, overshoot and final errors :func:`run_scenario` gives, without its logs."""
    pid = as_pid(gains)
    g = _grid(sc, SEARCH_LOG_PER_TICK)
    vp, ap = (sc.profile.max_speed, sc.profile.max_accel) if sc.profile else (0.0, 0.0)
    big = 10.0 * sc.largest_move()
    Es = np.ascontiguousarray(np.stack([E for E, _ in plants]))
    delays = np.array([d for _, d in plants], float)
    finite, index, e_max, over, finals = loop_outcomes(
        Es,
        delays,
        pid.kp,
        pid.ki,
        pid.kd,
        float(sc.d_filter),
        *_switches(sc.form.derivative, sc.form.anti_windup),
        float(pid.setpoint_weight),
        float(pid.friction_V),
        float(sc.form.deadband_rad),
        float(sc.rate_hz),
        g.t,
        g.t_ref,
        g.ref,
        float(sc.v_limit),
        float(sc.start),
        float(sc.quantum),
        float(vp),
        float(ap),
        float(sc.Q),
        float(sc.R if sc.R is not None else 0.0),
        big,
        _still(sc),
        *g.arrays,
    )
    out = []
    for j in range(len(plants)):
        if not finite[j]:
            out.append(Brief(False, 0.0, np.full(finals.shape[1], math.inf)))
            continue
        _, ok = _verdict(index[j], e_max[j], finals[j], big)
        out.append(Brief(ok, float(over[j]), finals[j].copy()))
    return out


def simulate(model: Model, gains, sc: Scenario, ctrl: Controller | None = None) -> Response:
    """:func:`run_scenario` sampled finely, with MATLAB ``stepinfo`` of every move."""
    o = run_scenario(model, gains, sc, LOG_PER_TICK, ctrl)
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
    return Response(
        t, y, o.u, o.sp, o.index, o.peak_u, o.peak_demand, o.saturated_s, tuple(steps), o.bounded, o.final_errors
    )


@dataclass(frozen=True)
class Metrics:
    """The figures a tuned or original loop is judged by.

    Attributes
    ----------
    rise_time_s : float
        Worst rise time over the moves.
    overshoot_pct : float
        Worst overshoot.
    settling_time_s : float
        Worst settling time (inf: not reached).
    peak_voltage_V : float
        Largest output after the clamp.
    steady_state_error : float
        Largest final error (rad).
    index : float
        J.
    peak_demand_V : float
        Largest output asked before the clamp.
    saturated_s : float
        Time at the clamp (s).
    """

    rise_time_s: float
    overshoot_pct: float
    settling_time_s: float
    peak_voltage_V: float
    steady_state_error: float
    index: float
    peak_demand_V: float = math.nan
    saturated_s: float = 0.0


def metrics(r: Response) -> Metrics:
    """Worst case over the scenario's moves."""

    def worst(attr):
        vals = [getattr(s, attr) for s in r.steps]
        return float(max(vals)) if vals and all(math.isfinite(v) for v in vals) else math.inf

    sse = float(np.max(r.final_errors)) if r.final_errors.size else math.nan
    return Metrics(
        worst("rise_time"),
        worst("overshoot_pct"),
        worst("settling_time"),
        r.peak_u,
        sse,
        r.index,
        r.peak_demand,
        r.saturated_s,
    )


@dataclass(frozen=True, eq=False)
class Replay:
    """The original controller replayed on the model against its recorded log.

    Attributes
    ----------
    id : str
        The closed-loop experiment.
    t : np.ndarray
        Times (s).
    recorded : np.ndarray
        Recorded position.
    model : np.ndarray
        Position the model gives with the same controller.
    fit_pct : float
        NRMSE fit (%).
    rms : float
        RMS difference (rad).
    """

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
    res = simulate_closed_loop(
        E,
        rec.controller,
        rec.t,
        rec.t,
        rec["reference"],
        v_limit,
        theta0=float(y[0]),
        quantum=quantum or 0.0,
        delay=delay,
    )
    err = res.position - y
    return Replay(rec.id, rec.t, y, res.position, fit_percent(y, res.position), float(np.sqrt(np.mean(err**2))))
