"""``fit-motor``: motor constants from the bare-motor experiments, the G-CART way but better.

* K (rad/s per V): speed-vs-voltage line w = K (V - sgn(V) V0), robust (Huber) regression.
* kg (V s/rad): generated voltage against encoder speed (Savitzky-Golay derivative, both
  signals through the same filter), robust regression with an offset.
* kt (N m/A): torque-arm current against m g l, robust line; its intercept is the friction.
* Tcf (N m): kt times the break-away current, the onset refined by fitting the cubic start
  of motion theta ~ (t - t_b)^3 of a current ramp, not by a threshold crossing.
* tau (s): every voltage step fitted in closed form (:mod:`.motor_steps`) with a delay and,
  when the data show it, a drive current limit or an electrical lag (L/R); the mean over the
  steps whose fit determines tau (relative standard error at most TAU_REL_MAX), with its spread.
* b = kt (1/K - kg) / R and Jm = tau kt / (R K): the steady-state and first-order relations.
  A b that is not positive beyond its standard error is reported as an upper bound and the
  model gets b = 0 (no viscous friction measurable beside the back-EMF).
* The drive effects the steps show (current limit, inductance, a dead time longer than
  DELAY_MIN and 3 standard errors) go into motor.yaml's extensions, so that fit-load and
  diagnose start from them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, NoAnswerError
from ..models.params import MotorParams
from ..models.reprs import short_repr
from ..core.lsq import FitResult, fit, robust_linear
from .step_response import StepData, StepFit, cut_step, fit_steps
from ..core.recording import Recording, RecordingSet
from ..core.signal import sg_derivative, sg_smooth, uniform

G = 9.80665
TAU_REL_MAX = 0.10  # a step whose tau has a larger relative standard error does not determine it
DELAY_MIN = 1e-3  # a drive dead time shorter than this (or than 2 samples) is not modelled
MOTOR_KINDS = ("speed-vs-voltage", "generator", "torque-arm", "breakaway", "motor-step", "no-load-current")


@dataclass(frozen=True, eq=False)
class LineFit:
    """A regression of one experiment, with what the report plots."""

    id: str
    x: np.ndarray
    y: np.ndarray
    used: np.ndarray
    result: FitResult
    predict: np.ndarray


@dataclass(frozen=True, eq=False)
class BreakawayFit:
    """A bare-motor break-away ramp's onset fit.

    Attributes
    ----------
    id : str
        The experiment.
    t : np.ndarray
        Times (s).
    current : np.ndarray
        Measured current (A).
    theta : np.ndarray
        Measured shaft angle.
    t_break : float
        When the shaft starts to turn (s).
    i_break : float
        The current then (A).
    i_break_std : float
        Its standard error.
    window : slice
        The samples the onset model is fitted on.
    model : np.ndarray
        The cubic onset model over the window.
    """

    id: str
    t: np.ndarray
    current: np.ndarray
    theta: np.ndarray
    t_break: float
    i_break: float
    i_break_std: float
    window: slice
    model: np.ndarray  # cubic onset model over the window


@dataclass(frozen=True)
class ConsistencyCheck:
    """One cross-check between fit-motor's experiments.

    Attributes
    ----------
    name : str
        The check (``kt_equals_kg``, ...).
    passed : bool
        Whether it holds.
    message : str
        What it found, in numbers.
    values : dict
        The numbers, for motor.yaml.
    """

    name: str
    passed: bool
    message: str
    values: dict = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class MotorFit:
    """What fit-motor found (``steerid fit-motor``).

    Attributes
    ----------
    motor : MotorParams
        K, kg, kt, b, Tcf, tau, Jm, R.
    std : dict
        Their standard errors by name.
    tau_spread : float
        Spread of tau over the steps that determine it.
    tau_trials : int
        Steps tried for tau.
    current_limit : float | None
        The drive's current limit (A), when the steps show one.
    current_limit_std : float | None
        Its standard error.
    delay : float
        The drive's dead time (s).
    delay_std : float
        Its standard error.
    delay_modelled : bool
        The dead time is significant and goes into the extensions.
    inductance : float | None
        H, when the steps show an electrical lag.
    inductance_std : float | None
        Its standard error.
    b_upper : float | None
        b not positive beyond its standard error: the bound reported.
    tau_steps : tuple[str, ...]
        The steps whose fit determines tau.
    speed : LineFit | None
        The speed-vs-voltage line.
    generator : LineFit | None
        The generator line.
    arm : LineFit | None
        The torque-arm line.
    no_load : LineFit | None
        The no-load currents' line, i = (b w + Tcf sgn(w)) / kt (its x: b/kt, Tcf/kt).
    breakaways : tuple[BreakawayFit, ...]
        The break-away ramps' onsets.
    steps : StepFit | None
        The voltage steps' fits.
    excluded_steps : tuple[str, ...]
        Steps left out, and why in the notes.
    V0 : float | None
        The speed line's voltage intercept (break-away).
    Tcf_arm : float | None
        Coulomb friction from the torque arm's intercept.
    Tcf_arm_std : float | None
        Its standard error.
    checks : tuple[ConsistencyCheck, ...]
        The cross-checks between experiments.
    warnings : tuple[str, ...]
        What the command prints as warnings.
    notes : tuple[str, ...]
        What the fit noticed.
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)
    motor: MotorParams
    std: dict
    tau_spread: float
    tau_trials: int
    current_limit: float | None
    current_limit_std: float | None
    delay: float
    delay_std: float
    delay_modelled: bool  # the dead time is significant and goes into the extensions
    inductance: float | None  # H, when the steps show an electrical lag
    inductance_std: float | None
    b_upper: float | None  # b not positive beyond its standard error: the bound reported
    tau_steps: tuple[str, ...]  # the steps whose fit determines tau
    speed: LineFit | None
    generator: LineFit | None
    arm: LineFit | None
    no_load: LineFit | None
    breakaways: tuple[BreakawayFit, ...]
    steps: StepFit | None
    excluded_steps: tuple[str, ...]
    V0: float | None
    Tcf_arm: float | None
    Tcf_arm_std: float | None
    checks: tuple[ConsistencyCheck, ...]
    warnings: tuple[str, ...]
    notes: tuple[str, ...]

    def summary(self) -> str:
        """The lines ``steerid fit-motor`` prints."""
        m, s = self.motor, self.std
        rows = [
            ("K", m.K, "rad/s/V"),
            ("kg", m.kg, "V s/rad"),
            ("kt", m.kt, "N m/A"),
            ("b", m.b, "N m s/rad"),
            ("Tcf", m.Tcf, "N m"),
            ("tau", m.tau, "s"),
            ("Jm", m.Jm, "kg m^2"),
            ("R", m.R, "ohm"),
        ]
        lines = ["motor constants:"]
        for k, v, u in rows:
            sd = s.get(k)
            lines.append(f"  {k:4s} = {v:11.5g} {u:10s}" + (f" +- {sd:.2g}" if sd and math.isfinite(sd) else ""))
        if self.current_limit is not None:
            lines.append(
                f"  drive current limit detected: {self.current_limit:.3g} A "
                f"+- {self.current_limit_std:.2g} (modelled in the step fits)"
            )
        if self.inductance is not None:
            lines.append(
                f"  electrical lag detected: L = {self.inductance:.3g} H +- {self.inductance_std:.2g} "
                f"(L/R = {self.inductance / self.motor.R * 1e3:.3g} ms, modelled in the step fits)"
            )
        if self.delay_modelled:
            lines.append(f"  drive dead time detected: {self.delay * 1e3:.3g} ms +- {self.delay_std * 1e3:.2g}")
        if self.b_upper is not None:
            lines.append(f"  b not measurable: below {self.b_upper:.3g} N m s/rad (model uses 0)")
        lines.append(f"  tau spread over {self.tau_trials} steps: {self.tau_spread:.3g} s")
        bad = [c for c in self.checks if not c.passed]
        lines.append(f"  checks: {len(self.checks) - len(bad)} of {len(self.checks)} passed")
        return "\n".join(lines)


def _need_points(n: int, need: int, rec_id: str, kind: str, what: str) -> None:
    if n < need:
        raise NoAnswerError(f"experiment '{rec_id}' ({kind}): {n} usable {what}, at least {need} needed")


def speed_line(V: np.ndarray, K: float, V0: float) -> np.ndarray:
    """Steady speed of the speed-vs-voltage model: K (V - sgn(V) V0), at rest for |V| <= V0."""
    V = np.asarray(V, float)
    return np.where(np.abs(V) > V0, K * (V - np.sign(V) * V0), 0.0)


def _ids(recs) -> str:
    return "+".join(r.id for r in recs)


def _many(recs) -> list[Recording]:
    return [recs] if isinstance(recs, Recording) else list(recs)


def _turning(w: np.ndarray, x: np.ndarray, rid: str, kind: str, what: str) -> np.ndarray:
    """The points with the shaft turning (``w`` not 0), at least 3 of them at 2 values of ``x`` (one: no slope,
    NoAnswerError naming the experiment and ``what`` the points share)."""
    moving = np.abs(w) > 1e-9 * max(1.0, float(np.max(np.abs(w))))
    _need_points(int(moving.sum()), 3, rid, kind, "points with the shaft turning")
    if len(np.unique(np.round(x[moving], 6))) < 2:
        raise NoAnswerError(f"experiment '{rid}' ({kind}): {what}; no slope")
    return moving


def fit_speed_voltage(recs) -> LineFit:
    """K and V0 from the points of every speed-vs-voltage experiment in ``recs`` (a Recording or several):
    one line through all of them."""
    recs = _many(recs)
    V = np.concatenate([r["voltage"] for r in recs])
    w = np.concatenate([r["speed"] for r in recs])
    rid, kind = _ids(recs), recs[0].kind
    moving = _turning(w, V, rid, kind, "all points at one voltage")
    X = np.column_stack([V, -np.sign(V)])
    res = robust_linear(X[moving], w[moving], ("K", "K*V0"))
    return LineFit(rid, V, w, moving, res, np.where(moving, X @ res.x, 0.0))


def fit_generator(recs) -> tuple[LineFit, list[str]]:
    """kg from every generator experiment in ``recs``: the filtered speed and voltage of each, one line
    through all (each experiment filtered on its own, so no derivative spans two of them)."""
    notes = []
    ws, vs, wins = [], [], []
    recs = _many(recs)
    for rec in recs:
        t, (th, V), resampled = uniform(rec.t, rec["position"], rec["voltage"])
        if resampled:
            notes.append(f"{rec.id}: time not uniform; resampled to {1 / (t[1] - t[0]):.4g} Hz")
        if len(t) < 20:
            raise NoAnswerError(f"experiment '{rec.id}' (generator): {len(t)} samples, at least 20 needed")
        w = sg_derivative(t, th)
        if np.max(np.abs(w)) < 1.0:
            raise NoAnswerError(
                f"experiment '{rec.id}' (generator): the shaft hardly turned (peak speed {np.max(np.abs(w)):.2g} rad/s)"
            )
        ws.append(w)
        vs.append(sg_smooth(t, V))
        wins.append(max(int(round(0.05 / (t[1] - t[0]))), 1))
    w, Vs = np.concatenate(ws), np.concatenate(vs)
    X = np.column_stack([w, np.ones_like(w)])
    res = robust_linear(X, Vs, ("kg", "offset"))
    # neighbouring filtered samples are correlated: the effective number of points is about n / window, each
    # experiment's own window at its own rate
    win = w.size / sum(x.size / k for x, k in zip(ws, wins))
    res = FitResult(res.x, res.std * math.sqrt(win), res.cov * win, res.residuals, res.dof, res.names, res.weights)
    return LineFit(_ids(recs), w, Vs, np.ones_like(w, bool), res, X @ res.x), notes


def fit_torque_arm(recs) -> LineFit:
    """kt and Tcf from every torque-arm experiment in ``recs`` (each with its own arm length): one line."""
    recs = _many(recs)
    torque = np.concatenate([r["mass"] * G * float(r.keys["arm_length_m"]) for r in recs])
    i = np.concatenate([r["current"] for r in recs])
    rid, kind = _ids(recs), recs[0].kind
    _need_points(len(i), 3, rid, kind, "weights")
    if np.ptp(torque) <= 0:
        raise NoAnswerError(f"experiment '{rid}' (torque-arm): every row has the same weight; no slope")
    X = np.column_stack([torque, np.ones_like(torque)])
    res = robust_linear(X, i, ("1/kt", "Tcf/kt"))
    return LineFit(rid, torque, i, np.ones_like(i, bool), res, X @ res.x)


def fit_no_load_current(recs) -> LineFit:
    """b/kt and Tcf/kt from every no-load-current experiment in ``recs``: the current the bare motor draws at steady
    speeds, one line i = (b w + Tcf sgn(w)) / kt through the points of all of them (the shaft turning)."""
    recs = _many(recs)
    w = np.concatenate([r["speed"] for r in recs])
    i = np.concatenate([r["current"] for r in recs])
    rid, kind = _ids(recs), recs[0].kind
    moving = _turning(w, np.abs(w), rid, kind, "every point at one speed")
    X = np.column_stack([w, np.sign(w)])
    res = robust_linear(X[moving], i[moving], ("b/kt", "Tcf/kt"))
    return LineFit(rid, w, i, moving, res, np.where(moving, X @ res.x, 0.0))


class NoMotion(NoAnswerError):
    """A break-away ramp along which the shaft never turned: its static torque is above what the ramp gave."""


def fit_breakaway(rec: Recording, quantum: float, current: np.ndarray | None = None) -> BreakawayFit:
    """Break-away current of a slow ramp from rest; ``current`` overrides the column (loaded-breakaway: V/R)."""
    t, (i, th), _ = uniform(rec.t, rec["current"] if current is None else current, rec["position"])
    n0 = max(3, len(t) // 20)
    th0 = float(np.median(th[:n0]))
    moved = np.abs(th - th0) >= 2 * quantum - 1e-12
    if not moved.any():
        raise NoMotion(
            f"experiment '{rec.id}' ({rec.kind}): no motion; the shaft never turned (current reached {np.max(i):.3g} A)"
        )
    kd = int(np.argmax(moved))
    if kd < 5:
        raise NoAnswerError(
            f"experiment '{rec.id}' ({rec.kind}): the shaft moves from the first samples; it was not at rest"
        )
    sgn = math.copysign(1.0, th[kd] - th0)
    far = np.abs(th - th0) >= 20 * quantum
    k_end = int(np.argmax(far)) if far.any() else len(t) - 1
    k_end = max(k_end, kd + 3)
    dt = float(t[1] - t[0])
    k_start = max(0, kd - int(round(0.3 / dt)))
    win = slice(k_start, k_end + 1)
    tw, yw = t[win], (th[win] - th0) * sgn

    def resid(x):
        tb, c = x
        return c * np.maximum(tw - tb, 0.0) ** 3 - yw

    tb0 = float(t[kd])
    span = max(t[k_end] - tb0, dt)
    c0 = max(float(yw[-1]) / span**3, 1e-12)
    res = fit(resid, [tb0 - 0.3 * span, c0], ("t_break", "c"), ([t[k_start], 0.0], [t[kd], np.inf]), method="trf")
    tb = float(res.x[0])
    # current at the onset: a robust line through the ramp just before it
    pre = (t <= tb) & (t >= tb - 0.3)
    if pre.sum() < 5:
        pre = np.zeros_like(t, bool)
        pre[max(0, kd - 10) : kd + 1] = True
    line = robust_linear(np.column_stack([t[pre] - tb, np.ones(pre.sum())]), i[pre])
    ib = float(line.x[1])
    slope = float(line.x[0])
    ib_std = float(math.hypot(line.std[1], slope * res.std[0]))
    model = th0 + sgn * res.x[1] * np.maximum(tw - tb, 0.0) ** 3
    return BreakawayFit(rec.id, t, i, th, tb, abs(ib), ib_std, win, model)


def _mean_spread(vals: np.ndarray) -> tuple[float, float, float]:
    """Mean, sample spread (std) and standard error of the mean."""
    n = len(vals)
    m = float(np.mean(vals))
    sp = float(np.std(vals, ddof=1)) if n > 1 else 0.0
    return m, sp, sp / math.sqrt(n) if n > 1 else math.nan


def _gains(gen, arm, std: dict, warnings: list, where) -> tuple[float, float, float | None, float | None]:
    """(kg, kt, Tcf from the torque arm, its std): each constant the other's stand-in (equal in SI units)."""
    if gen is None and arm is None:
        raise NoAnswerError(f"{where}: neither a generator nor a torque-arm experiment; kg and kt cannot be found")
    kg = kt = Tcf_arm = Tcf_arm_std = None
    if gen is not None:
        kg, std["kg"] = float(gen.result.x[0]), float(gen.result.std[0])
    if arm is not None:
        a, sa = float(arm.result.x[0]), float(arm.result.std[0])
        if a <= 0:
            raise NoAnswerError(f"experiment '{arm.id}' (torque-arm): current falls with the weight; no kt")
        kt, std["kt"] = 1.0 / a, sa / a**2
        Tcf_arm = float(arm.result.x[1]) / a
        Tcf_arm_std = math.hypot(float(arm.result.std[1]) / a, float(arm.result.x[1]) * sa / a**2)
    if gen is None:
        kg, std["kg"] = kt, std["kt"]
        warnings.append("no generator experiment: kg taken equal to kt (they agree in SI units)")
    if arm is None:
        kt, std["kt"] = kg, std["kg"]
        warnings.append("no torque-arm experiment: kt taken equal to kg (they agree in SI units)")
    return kg, kt, Tcf_arm, Tcf_arm_std


def _cut_steps(rset: RecordingSet, quantum: float, warnings: list) -> tuple[list[StepData], list[str]]:
    """The motor steps that moved the shaft, and the ids of those that did not."""
    steps: list[StepData] = []
    excluded = []
    for r in rset.of_kind("motor-step"):
        s = cut_step(r, quantum)
        if s is None:
            excluded.append(r.id)
            warnings.append(
                f"experiment '{r.id}' (motor-step): the shaft did not move at "
                f"{np.max(np.abs(r['voltage'])):.3g} V (below break-away); step excluded"
            )
        else:
            steps.append(s)
    return steps, excluded


def _speed_constant(speed, steps, kg: float, R: float, std: dict, warnings: list, where) -> tuple[float, float]:
    """(K, V0): the speed line, or the steps' steady speeds when there is no line."""
    if speed is not None:
        K, std["K"] = float(speed.result.x[0]), float(speed.result.std[0])
        return K, float(speed.result.x[1]) / K
    if steps:
        pre = fit_steps(steps, 1.0, kg, R, model_limit=False, model_lag=False)
        Vs = np.array([abs(s.V) for s in steps])
        line = robust_linear(np.column_stack([Vs, -np.ones_like(Vs)]), pre.wss)
        K, std["K"] = float(line.x[0]), float(line.std[0])
        warnings.append("no speed-vs-voltage experiment: K from the steady speeds of the voltage steps")
        return K, float(line.x[1]) / K
    raise NoAnswerError(f"{where}: neither speed-vs-voltage nor motor-step experiments; K cannot be found")


def _time_constant(rset, steps, K: float, kg: float, R: float, model_limit: bool, std: dict, warnings: list):
    """(step fits, the steps that determine tau, tau, its spread), with the drive's limit and lag."""
    if not steps:
        if rset.of_kind("motor-step"):
            raise NoAnswerError(f"{rset.manifest}: no motor-step experiment moved the shaft; tau cannot be found")
        raise NoAnswerError(f"{rset.manifest}: no motor-step experiment; tau and Jm cannot be found")
    step_fits = fit_steps(steps, K, kg, R, model_limit=model_limit, quantum=rset.rig.position_quantum)
    rel = step_fits.tau_std / np.maximum(step_fits.tau, 1e-300)
    good = np.isfinite(rel) & (rel <= TAU_REL_MAX)
    if not good.any():
        i = int(np.nanargmin(np.where(np.isfinite(rel), rel, np.inf))) if np.isfinite(rel).any() else 0
        raise NoAnswerError(
            f"experiment '{step_fits.steps[i].id}' (motor-step): no step determines tau; the best, "
            f"tau = {step_fits.tau[i]:.3g} s over a {step_fits.steps[i].t_end:.3g} s level, has a relative standard "
            f"error of {rel[i] * 100:.3g} % (at most {TAU_REL_MAX * 100:.0f} % needed: longer levels)"
        )
    for i in np.flatnonzero(~good):
        s = step_fits.steps[i]
        warnings.append(
            f"experiment '{s.id}' (motor-step): tau = {step_fits.tau[i]:.3g} s is not determined by a "
            f"{s.t_end:.3g} s level (relative standard error {rel[i] * 100:.3g} %); not used for tau"
        )
    tau, tau_spread, std["tau"] = _mean_spread(step_fits.tau[good])
    # the mean's std from the steps' spread, or from their own stds where those say more: two or three steps
    # can agree by chance far better than their noise allows (two steps of 1.6 % and 0.8 %: 0.036 % apart)
    own = float(np.sqrt(np.sum(step_fits.tau_std[good] ** 2)) / good.sum())
    if not own <= std["tau"]:  # (one step: no spread, the std of the mean is nan)
        std["tau"] = own
    if step_fits.detected:
        n_aff = int(step_fits.limited.sum())
        warnings.append(
            f"drive current limit detected at {step_fits.ilim:.3g} A (+- {step_fits.ilim_std:.2g}): "
            f"{n_aff} of {len(step_fits.steps)} steps start with a ramp (V/R above the limit); "
            f"modelled in their fits (F = {step_fits.F:.3g})"
        )
    if step_fits.lag_detected:
        warnings.append(
            f"electrical lag detected: L/R = {step_fits.taue * 1e3:.3g} ms (+- "
            f"{step_fits.taue_std * 1e3:.2g}), L = {step_fits.taue * R:.3g} H: the steps start smoothly, "
            f"not at once; modelled in their fits (F = {step_fits.F_lag:.3g})"
        )
    return step_fits, good, tau, tau_spread


def _coulomb(breaks, kt: float, Tcf_arm, Tcf_arm_std, V0: float, R: float, std: dict, warnings: list) -> float:
    """Tcf from the break-away current (else the torque arm's intercept, else the speed line's)."""
    if breaks:
        ib = np.array([b.i_break for b in breaks])
        ib_m, ib_sp, ib_se = _mean_spread(ib)
        if len(ib) == 1:
            ib_se = breaks[0].i_break_std
        std["Tcf"] = math.hypot(kt * ib_se, ib_m * std["kt"])
        return kt * ib_m
    if Tcf_arm is not None:
        std["Tcf"] = Tcf_arm_std
        warnings.append("no breakaway experiment: Tcf from the torque-arm intercept")
        return Tcf_arm
    std["Tcf"] = math.nan
    warnings.append("no breakaway or torque-arm experiment: Tcf from the speed line's intercept")
    return kt * V0 / R


def speed_line_b(kt: float, K: float, kg: float, R: float, std: dict) -> tuple[float, float]:
    """(b, its std) as the speed line and the generator give it: b = kt (1/K - kg)/R, the errors of K, kg and kt
    (``std``) propagated to first order."""
    b = kt * (1.0 / K - kg) / R
    s = math.sqrt(
        ((1.0 / K - kg) / R * std["kt"]) ** 2 + (kt / (R * K * K) * std["K"]) ** 2 + (kt / R * std["kg"]) ** 2
    )
    return b, s


def current_line(kt: float, s_kt: float, no_load: LineFit) -> tuple[float, float, float, float]:
    """(b, its std, Tcf, its std) from the no-load currents' line i = (b w + Tcf sgn(w))/kt: kt times its slope
    and intercept, kt's error ``s_kt`` and the line's propagated."""
    (slope, icpt), (s_slope, s_icpt) = no_load.result.x, no_load.result.std
    return (
        kt * float(slope),
        math.hypot(float(slope) * s_kt, kt * float(s_slope)),
        kt * float(icpt),
        math.hypot(float(icpt) * s_kt, kt * float(s_icpt)),
    )


def _viscous(
    kt: float, K: float, kg: float, R: float, no_load: LineFit | None, std: dict, warnings: list
) -> tuple[float, float | None]:
    """(b, an upper bound where b is not positive beyond its standard error): b = kt (1/K - kg)/R, and where
    no-load currents were measured b = kt (b/kt) from their line, the two combined by their variances."""
    b, std["b"] = speed_line_b(kt, K, kg, R, std)
    if no_load is not None:
        b_i, s_i = current_line(kt, std["kt"], no_load)[:2]
        # (inverse-variance weights; both share kt's error, which the speed line's b carries scaled by
        # (1/K - kg)/R and the current line's by its slope: small beside the lines' own where b matters)
        if s_i > 0 and std["b"] > 0:
            w1, w2 = 1.0 / std["b"] ** 2, 1.0 / s_i**2
            b, std["b"] = (w1 * b + w2 * b_i) / (w1 + w2), math.sqrt(1.0 / (w1 + w2))
        else:
            b, std["b"] = b_i, s_i
    if b > std["b"]:
        return b, None
    b_upper = max(b, 0.0) + 2.0 * std["b"]
    how = "b = kt (1/K - kg)/R" + (" and the no-load currents' line" if no_load is not None else "")
    warnings.append(
        f"{how}: b = {b:.3g} +- {std['b']:.2g} N m s/rad is not positive beyond its "
        f"standard error: the motor's viscous friction is below {b_upper:.3g} N m s/rad (b + 2 std), "
        "too small to separate from the back-EMF; the model uses b = 0"
    )
    return 0.0, b_upper


def _dead_time(step_fits: StepFit, good: np.ndarray, warnings: list) -> tuple[float, float, bool]:
    """(delay, its standard error, whether it is carried as an extension)."""
    d_good = step_fits.delay[good]
    delay = float(np.median(d_good))
    delay_se = (
        float(np.std(d_good, ddof=1)) / math.sqrt(len(d_good))
        if len(d_good) > 2
        else float(np.median(step_fits.delay_std[good]))
    )
    dt_steps = min(s.dt for s in step_fits.steps)
    delay_on = bool(delay > max(DELAY_MIN, 2 * dt_steps, 3 * delay_se))
    if delay_on:
        warnings.append(
            f"drive dead time detected: {delay * 1e3:.3g} ms (+- {delay_se * 1e3:.2g}) between the logged "
            "step and the motion; carried in the model's extensions"
        )
    return delay, delay_se, delay_on


def fit_motor(rset: RecordingSet, model_limit: bool = True) -> MotorFit:
    """Derive MotorParams with standard errors and consistency checks from ``rset``."""
    present = rset.kinds() & set(MOTOR_KINDS)
    if not present:
        raise NoAnswerError(f"{rset.manifest}: no bare-motor experiments (kinds {', '.join(MOTOR_KINDS)})")
    R = rset.rig.motor_resistance_ohm
    if R is None:
        raise InputError(
            f"{rset.manifest}: key 'rig.motor_resistance_ohm': fit-motor needs the measured terminal resistance"
        )
    quantum = rset.rig.position_quantum or 1e-4
    warnings: list[str] = []
    notes: list[str] = []
    std: dict[str, float] = {"R": math.nan}

    def every(kind):
        recs = rset.of_kind(kind)
        if len(recs) > 1:
            notes.append(
                f"{len(recs)} {kind} experiments ({', '.join(r.id for r in recs)}): one line through the "
                "points of all of them"
            )
        return recs

    sv_recs, gen_recs, arm_recs = every("speed-vs-voltage"), every("generator"), every("torque-arm")
    speed = fit_speed_voltage(sv_recs) if sv_recs else None
    gen = None
    if gen_recs:
        gen, n = fit_generator(gen_recs)
        notes += n
    arm = fit_torque_arm(arm_recs) if arm_recs else None
    nl_recs = every("no-load-current")
    no_load = fit_no_load_current(nl_recs) if nl_recs else None
    breaks = tuple(fit_breakaway(r, quantum) for r in rset.of_kind("breakaway"))

    kg, kt, Tcf_arm, Tcf_arm_std = _gains(gen, arm, std, warnings, rset.manifest)
    steps, excluded = _cut_steps(rset, quantum, warnings)
    K, V0 = _speed_constant(speed, steps, kg, R, std, warnings, rset.manifest)
    step_fits, good, tau, tau_spread = _time_constant(rset, steps, K, kg, R, model_limit, std, warnings)
    Tcf = _coulomb(breaks, kt, Tcf_arm, Tcf_arm_std, V0, R, std, warnings)
    b, b_upper = _viscous(kt, K, kg, R, no_load, std, warnings)
    Jm = tau * kt / (R * K)
    std["Jm"] = Jm * math.sqrt((std["tau"] / tau) ** 2 + (std["kt"] / kt) ** 2 + (std["K"] / K) ** 2)
    motor = MotorParams(kt=kt, kg=kg, R=R, Jm=Jm, b=b, Tcf=Tcf)
    # std of tau as reported is of the mean; K is then reported as measured
    checks = _checks(motor, std, K, V0, Tcf_arm, Tcf_arm_std, breaks, step_fits, no_load)
    for c in checks:
        if not c.passed:
            warnings.append(f"check {c.name} failed: {c.message}")
    delay, delay_se, delay_on = _dead_time(step_fits, good, warnings)
    return MotorFit(
        motor=motor,
        std=std,
        tau_spread=tau_spread,
        tau_trials=int(good.sum()),
        current_limit=step_fits.ilim if step_fits.detected else None,
        current_limit_std=step_fits.ilim_std if step_fits.detected else None,
        delay=delay,
        delay_std=delay_se,
        delay_modelled=delay_on,
        inductance=step_fits.taue * R if step_fits.lag_detected else None,
        inductance_std=step_fits.taue_std * R if step_fits.lag_detected else None,
        b_upper=b_upper,
        tau_steps=tuple(s.id for s, g in zip(step_fits.steps, good) if g),
        speed=speed,
        generator=gen,
        arm=arm,
        no_load=no_load,
        breakaways=breaks,
        steps=step_fits,
        excluded_steps=tuple(excluded),
        V0=V0,
        Tcf_arm=Tcf_arm,
        Tcf_arm_std=Tcf_arm_std,
        checks=tuple(checks),
        warnings=tuple(warnings),
        notes=tuple(notes),
    )


def _agree(a: float, b: float, sa: float, sb: float, rel: float) -> tuple[bool, float, float]:
    diff = abs(a - b)
    sig = math.hypot(sa if math.isfinite(sa) else 0.0, sb if math.isfinite(sb) else 0.0)
    ref = 0.5 * (abs(a) + abs(b))
    return diff <= max(rel * ref, 3.0 * sig), diff / ref * 100 if ref else 0.0, sig


def _checks(
    m: MotorParams,
    std: dict,
    K: float,
    V0: float,
    Tcf_arm,
    Tcf_arm_std,
    breaks,
    step_fits: StepFit,
    no_load: LineFit | None = None,
) -> list[ConsistencyCheck]:
    out = []
    ok, pct, _ = _agree(m.kt, m.kg, std["kt"], std["kg"], 0.05)
    out.append(
        ConsistencyCheck(
            "kt_equals_kg",
            ok,
            f"kt = {m.kt:.4g} N m/A and kg = {m.kg:.4g} V s/rad differ by {pct:.1f} % "
            "(equal in SI units for a PM motor; limit 5 % or 3 sigma)",
            {"kt": m.kt, "kg": m.kg, "diff_pct": pct},
        )
    )
    if Tcf_arm is not None and breaks:
        ok, pct, _ = _agree(Tcf_arm, m.Tcf, Tcf_arm_std, std["Tcf"], 0.25)
        out.append(
            ConsistencyCheck(
                "arm_intercept_equals_breakaway",
                ok,
                f"torque-arm intercept {Tcf_arm:.4g} N m vs break-away friction {m.Tcf:.4g} N m: "
                f"{pct:.1f} % apart (limit 25 % or 3 sigma)",
                {"arm_intercept_N_m": Tcf_arm, "breakaway_N_m": m.Tcf, "diff_pct": pct},
            )
        )
    if V0 is not None and breaks:
        Tc_line = m.kt * V0 / m.R
        ok, pct, _ = _agree(Tc_line, m.Tcf, 0.0, std["Tcf"], 0.25)
        out.append(
            ConsistencyCheck(
                "speed_line_intercept_equals_breakaway",
                ok,
                f"speed line starts at {V0:.3g} V, i.e. friction kt V0/R = {Tc_line:.4g} N m, vs break-away "
                f"{m.Tcf:.4g} N m: {pct:.1f} % apart (limit 25 %)",
                {"V0_V": V0, "friction_N_m": Tc_line, "diff_pct": pct},
            )
        )
    if step_fits is not None:
        Vs = np.array([abs(s.V) for s in step_fits.steps])
        pred = speed_line(Vs, K, V0)
        dev = (step_fits.wss - pred) / np.maximum(pred, 1e-12) * 100
        allowed = np.maximum(
            3.0, 300.0 * step_fits.wss_std / np.maximum(pred, 1e-12)
        )  # 3 %, or 3 sigma of a short step
        worst = int(np.argmax(np.abs(dev) / allowed))
        ok = bool(np.all(np.abs(dev) <= allowed))
        out.append(
            ConsistencyCheck(
                "step_speeds_follow_K",
                ok,
                f"steady speeds of the steps vs the speed line: worst {dev[worst]:+.1f} % at "
                f"{Vs[worst]:.3g} V ('{step_fits.steps[worst].id}'; limit 3 %)",
                {"worst_pct": float(dev[worst]), "worst_step": step_fits.steps[worst].id},
            )
        )
    ok = 1.0 / K - m.kg > 0
    b_raw = m.kt * (1.0 / K - m.kg) / m.R
    out.append(
        ConsistencyCheck(
            "viscous_friction_positive",
            ok,
            f"1/K - kg = {1 / K - m.kg:.4g} V s/rad gives b = {b_raw:.4g} "
            "N m s/rad (must be > 0: otherwise K and kg disagree)",
            {"b": b_raw},
        )
    )
    if no_load is not None:
        # the two ways to b: the small difference of the speed line and the generator, and the current the motor
        # draws turning free (they disagree where a reading is biased, not only scattered)
        b_i, s_i = current_line(m.kt, std["kt"], no_load)[:2]
        s_raw = speed_line_b(m.kt, K, m.kg, m.R, std)[1]
        ok, pct, sig = _agree(b_raw, b_i, s_raw, s_i, 0.25)
        out.append(
            ConsistencyCheck(
                "no_load_current_b_agrees",
                ok,
                f"b from the no-load currents {b_i:.4g} +- {s_i:.2g} vs kt (1/K - kg)/R {b_raw:.4g} +- "
                f"{s_raw:.2g} N m s/rad (limit 25 % or 3 sigma)",
                {"b_current": b_i, "b_speed_line": b_raw, "diff_pct": pct},
            )
        )
    return out
