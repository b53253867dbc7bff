"""``fit-load``: the steering-column load (J, b, Tc) fitted to loaded experiments.

1. Start: inverse-dynamics least squares (:mod:`.idim`, IDIM-LS) on filtered states; the
   break-away voltage of ``loaded-breakaway`` experiments, when present, gives Tc's start.
2. Refine by simulation: the exact kernel simulates every experiment from its logged state
   (one shot per open-loop experiment, windows with fitted initial speeds for long logs,
   :mod:`.shots`) and bounded least squares fits the simulated position to the encoder
   (:mod:`.oe`), the motor constants held at the motor file's values.
3. Judge: fit % per experiment as MATLAB's ``compare`` (NRMSE), leave-one-experiment-out
   hold-out, closed-loop experiments replayed with their own controller, break-away cross-check.

For a voltage-driven rig J, b, Tc are column-side (shaft: J/N^2, b/N^2, Tc/N on top of the
motor's); for an effort-driven rig (no motor) they are the totals the effort sees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from ..errors import InputError, NoAnswerError
from ..models.params import Model
from ..models.reprs import short_repr
from ..core.idim import moving_mask, regress
from ..core.load_data import SINGLE_SHOT, ExpData, LoadData, make_shots, measured_speed, per_experiment, select
from ..core.lsq import FitResult
from ..motor.fit import NoMotion, fit_breakaway
from ..core.oe import OEFit, fit_oe, predict
from ..core.pid import simulate_closed_loop
from ..core.plant import LOAD, FreeParameters, context, ext_params
from ..core.recording import RecordingSet
from ..core.shots import Packed, Shot, pack
from ..core.signal import fit_percent
from ..core.threads import tasks
from ..core.adequacy import Adequacy, Fitted, assess, held_motor_models, judged_runs, motor_sensitivity, set_signal
from ..core.floors import shot_floor
from ..core.freerun import FreeRun, free_run, judged_signal, warnings_of
from ..core.repeat import groups, reaches, repeatability
from . import refine
from .levels import level_covariance, with_levels

NAMES = ("J", "b", "Tc")
WIDE_STD = 0.10  # a standard error above this share of its value is named in the summary
WINDOW_TAU = 0.4  # multiple-shooting window, in time constants of the IDIM start
WINDOW_MAX_S = 1.0
MOVING_FRACTION = 0.02  # IDIM uses samples faster than this share of the top speed
FIT_NFEV = 300  # solver evaluations of a load fit: a right structure converges in well under a hundred;
# a wrong one (gravity unmodelled) wanders for thousands, minutes of time, to no answer
REFIT_NFEV = 30  # a leave-out refit starts at the full fit: it needs few steps (a wrong structure's would
#                           run to scipy's 100 per unknown, window speeds included: minutes on a pendulum log)


@dataclass(frozen=True)
class Quality:
    """How well the fitted model reproduces one experiment."""

    id: str
    kind: str
    role: str  # fit | held-out (not fitted, predicted) | validation (controller replayed)
    n: int
    fit_pct: float  # position, NRMSE fit % (MATLAB compare)
    rms: float  # position error RMS (rad or m)
    speed_fit_pct: float  # speed against the smoothed derivative (plots only)
    heldout_fit_pct: float | None = None
    heldout_rms: float | None = None
    outliers: object = None  # the logged input's spikes, repaired (core.load_data.Outliers)


@dataclass(frozen=True, eq=False)
class FitTrace:
    """Measured and simulated signals of one experiment, for the report."""

    id: str
    kind: str
    t: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    speed_meas: np.ndarray
    speed_sim: np.ndarray
    starts: np.ndarray  # times where a shot starts from the logged state


@dataclass(frozen=True)
class BreakawayCheck:
    """A loaded break-away ramp's Tc beside the fitted one.

    Attributes
    ----------
    id : str
        The experiment.
    Tc : float
        Coulomb friction at break-away (N m, column side).
    std : float
        Its standard error.
    voltage : float
        The break-away voltage.
    """

    id: str
    Tc: float
    std: float
    voltage: float  # break-away voltage


@dataclass(frozen=True, eq=False)
class LoadFit:
    """What fit-load found (``steerid fit-load``).

    Attributes
    ----------
    model : Model
        The loaded model (motor, load, extensions).
    result : FitResult
        J, b, Tc with the covariance of the data and the motor constants' share.
    data : FitResult
        The same from the data alone (white noise and the restored levels as errors in variables).
    start : FitResult
        The IDIM-LS start.
    tc_start : str
        Where Tc's start came from (IDIM-LS or a loaded break-away).
    quality : tuple[Quality, ...]
        Fit, hold-out and validation figures per experiment.
    traces : tuple[FitTrace, ...]
        Measured and simulated signals per experiment.
    breakaways : tuple[BreakawayCheck, ...]
        The loaded break-away checks.
    window_s : float | None
        The shooting windows' length (None: whole experiments).
    holdout : str
        How the experiments were held out.
    jackknife_std : np.ndarray | None
        Leave-one-out spread of J, b, Tc (None with fewer than three experiments).
    effort : bool
        Whether the fit is on the applied effort (no motor model).
    warnings : tuple[str, ...]
        What the command prints as warnings.
    notes : tuple[str, ...]
        What the fit noticed.
    free_runs : tuple[FreeRun, ...]
        The free-run figure (MATLAB compare) of every experiment: a k-step prediction where the free run is no
        judge (:mod:`steerid.core.adequacy`).
    refinement : tuple[refine.Scored, ...]
        The answers weighed (load/refine.py), the kept one marked.
    adequacy : Adequacy or None
        Whether the model is adequate by the one rule (:mod:`steerid.core.adequacy`).
    no_answer : tuple[str, ...]
        Why the fit is no answer (a parameter at its bound, every free run below 0 %): fit-load exits 1.
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)
    model: Model
    result: FitResult  # J, b, Tc; covariance from the Jacobian plus the motor constants' share
    data: FitResult  # the same from the data alone (the Jacobian)
    start: FitResult  # IDIM-LS start
    tc_start: str  # where Tc's start value came from
    quality: tuple[Quality, ...]
    traces: tuple[FitTrace, ...]
    breakaways: tuple[BreakawayCheck, ...]
    window_s: float | None
    holdout: str
    jackknife_std: np.ndarray | None
    effort: bool
    warnings: tuple[str, ...]
    notes: tuple[str, ...]
    free_runs: tuple[FreeRun, ...] = ()  # the free-run figure (MATLAB compare) of every experiment
    refinement: tuple[refine.Scored, ...] = ()  # the answers weighed (load/refine.py), the kept one marked
    adequacy: Adequacy | None = None
    no_answer: tuple[str, ...] = ()

    def summary(self) -> str:
        """The lines ``steerid fit-load`` prints."""
        u = ("kg", "N s/m", "N") if self.model.axis == "linear" else ("kg m^2", "N m s/rad", "N m")
        side = "totals" if self.effort else "column side"
        lines = [f"load ({side}):"]
        loose = []
        for i, k in enumerate(NAMES):
            jk = self.jackknife_std[i] if self.jackknife_std is not None else math.nan
            over = jk > JACKKNIFE_OVER * self.data.std[i] and jk > self.result.std[i]
            # (the std the data alone give beside it where the motor constants' own errors add to it: next-experiment
            # predicts the data's part, the one more experiments lower)
            dstd = self.data.std[i]
            part = f": data {dstd:.2g}, the rest the motor constants'" if self.result.std[i] > 1.1 * dstd else ""
            lines.append(
                f"  {k:3s} = {self.result.x[i]:.5g} {u[i]}  (std {self.result.std[i]:.2g}{part}"
                + (f", jackknife {jk:.2g})" if over else ")")
            )
            if over:
                loose.append(k)
        if loose:
            lines.append(
                f"  {', '.join(loose)}: the experiments left out one at a time move the answer "
                f"more than {JACKKNIFE_OVER:g}x the data's std: they disagree beyond their noise (the "
                "model lacks an effect or the rig changed between them); the jackknife is the honest "
                "spread, and steerid diagnose names what is missing"
            )
        runs = {r.id: r for r in self.free_runs}
        for q in self.quality:
            ho = f", held out {q.heldout_fit_pct:.1f} %" if q.heldout_fit_pct is not None else ""
            fr = runs.get(q.id)
            how = "free run" if fr is None or fr.horizon_s is None else f"{fr.horizon_s:g} s k-step"
            free = f"{how} {fr.figure:6.2f} % ({fr.judged_on})  " if fr is not None else ""
            lines.append(f"  {q.id:18s} {q.role:10s} {free}windowed fit {q.fit_pct:6.2f} %{ho}")
        if self.adequacy is not None:
            lines.append(f"  {self.adequacy.line()}")
            if not self.adequacy.adequate and self.model.extensions:
                lines.append(
                    "  (fit-load holds the drive effects the motor file measured: "
                    + ", ".join(e.name for e in self.model.extensions)
                    + "; steerid diagnose refits them "
                    "with the load, tries each away, and names what the model lacks)"
                )
        for why in self.no_answer:
            lines.append(f"  no answer: {why}")
        kept = [a for a in self.refinement if a.kept]
        if kept and kept[0] is not self.refinement[0]:
            lines.append(
                f"  kept: {kept[0].name} (held-out free run {kept[0].heldout_free_run_pct:.1f} % against "
                f"{self.refinement[0].heldout_free_run_pct:.1f} % for {self.refinement[0].name})"
            )
        for b in self.breakaways:
            lines.append(f"  break-away {b.id}: Tc = {b.Tc:.4g} +- {b.std:.2g} {u[2]} (fitted {self.result.x[2]:.4g})")
        wide = [
            k
            for i, k in enumerate(NAMES)
            if self.result.x[i] != 0 and self.result.std[i] > WIDE_STD * abs(self.result.x[i])
        ]
        if wide and not self.effort:
            lines.append(
                f"  {', '.join(wide)}: std above {WIDE_STD:.0%} of the value; steerid next-experiment "
                "proposes the open-loop steps that lower it, with the std predicted"
            )
        return "\n".join(lines)


JACKKNIFE_OVER = 3.0  # a leave-one-out spread this many times the data's std is shown beside the std


# --- the model as a function of the load parameters -------------------------------------


def _plant(base: Model, effort: bool) -> FreeParameters:
    """The load terms J, b, Tc free over ``base`` (motor, gear, drive extensions)."""
    return FreeParameters(base, effort, [(LOAD, k) for k in NAMES], context(base, effort))


def drive_torque(plant: FreeParameters, d: ExpData) -> np.ndarray:
    """The torque (or force) that drives the axis, smoothed as the states are: the effort, or kt/R (V - kg w)
    clipped at a current limit the model carries."""
    st = d.st
    base = plant.base
    if base.motor is None or plant.effort:
        return st.smooth(d.u)
    m = base.motor
    T = m.kt / m.R * (st.smooth(d.u) - m.kg * st.speed)
    lim = base.extension("current-limit")
    if lim is not None:
        Tl = m.kt * lim.parameters["current_limit"]
        T = np.clip(T, -Tl, Tl)
    return T


def _regressors(plant: FreeParameters, d: ExpData):
    """IDIM rows: (X, y) with y = effort minus the motor's own terms, X = [a, w, sgn w] reflected."""
    st = d.st
    w, a = st.speed, st.accel
    base = plant.base
    T = drive_torque(plant, d)
    if base.motor is None:
        return np.column_stack([a, w, np.sign(w)]), T
    m = base.motor
    N = base.gear_ratio
    y = T - m.Jm * a - m.b * w - m.Tcf * np.sign(w)
    return np.column_stack([a / N**2, w / N**2, np.sign(w) / N]), y


# --- steps of the fit -----------------------------------------------------------------------


def idim_fit(plant: FreeParameters, data: tuple[ExpData, ...]) -> FitResult:
    """The inverse-dynamics least-squares fit (IDIM-LS) of J, b, Tc on the moving samples: the output-error fit's
    start."""
    top = max(float(np.percentile(np.abs(d.st.speed), 99)) for d in data)
    rows, rhs = [], []
    for d in data:
        X, y = _regressors(plant, d)
        m = moving_mask(d.st, MOVING_FRACTION * top)
        rows.append(X[m])
        rhs.append(y[m])
    n = sum(len(r) for r in rhs)
    if n < 10:
        raise NoAnswerError(
            "the loaded experiments hardly move: too few moving samples for a fit "
            f"({n}; experiments {', '.join(d.id for d in data)})"
        )
    return regress(rows, rhs, NAMES)


def _breakaways(loaded_data: LoadData, base: Model, quantum: float, warnings: list) -> tuple[BreakawayCheck, ...]:
    """The loaded break-away ramps' Coulomb friction; a ramp along which the shaft never turned (an unbalanced
    load or static friction above what the drive gave) is left out of it with a warning, not the whole fit."""
    m = base.motor
    out = []
    for rec in loaded_data.breakaways:
        try:
            bf = fit_breakaway(rec, quantum, current=rec["voltage"] / m.R)
        except NoMotion as exc:
            warnings.append(
                f"{exc}: the static torque there is above what the ramp gave; left out of the "
                "Coulomb friction's start (diagnose still simulates it)"
            )
            continue
        Tc = loaded_data.gear_ratio * (m.kt * bf.i_break - m.Tcf)
        out.append(BreakawayCheck(rec.id, Tc, loaded_data.gear_ratio * m.kt * bf.i_break_std, bf.i_break * m.R))
    return tuple(out)


def _quality(d: ExpData, th: np.ndarray, om: np.ndarray, role: str) -> Quality:
    return Quality(
        d.id,
        d.kind,
        role,
        len(d.t),
        fit_percent(d.y[1:], th[1:]),
        float(np.sqrt(np.mean((d.y[1:] - th[1:]) ** 2))),
        fit_percent(d.st.speed, om),
        outliers=d.outliers,
    )


def _replay(plant: FreeParameters, x, d: ExpData, v_limit: float, quantum: float | None):
    rec = d.rec
    E, delay = ext_params(plant.model(x), plant.effort, plant.ctx)
    res = simulate_closed_loop(
        E,
        rec.controller,
        d.t,
        d.t,
        np.interp(d.t, rec.t, rec["reference"]),
        v_limit,
        theta0=float(d.y[0]),
        quantum=quantum or 0.0,
        delay=delay,
        session_s=d.session_s,
    )
    return res.position, res.speed


def _start(plant, loaded_data, base: Model, q, notes: list, warnings: list):
    """(IDIM-LS start, the start used, where its Tc came from, the break-away checks, the inertia floor): Tc from the
    loaded break-away where there is one; a start that is not physical clipped."""
    start = idim_fit(plant, loaded_data.fitted)
    x0 = np.array(start.x, float)
    tc_start = "IDIM-LS"
    brk = _breakaways(loaded_data, base, q or 1e-4, warnings) if loaded_data.breakaways else ()
    if brk:
        x0[2] = float(np.mean([b.Tc for b in brk]))
        tc_start = "loaded-breakaway"
    floor = np.abs(x0) * 1e-3 + 1e-12  # an effort rig's inertia bound, from the start before clipping
    if np.any(x0 <= 0):
        bad = [NAMES[i] for i in range(3) if x0[i] <= 0]
        notes.append(f"IDIM-LS start not physical for {', '.join(bad)} ({x0.round(6).tolist()}); clipped")
        x0 = np.maximum(x0, np.where(x0 > 0, x0, [max(abs(start.x[0]), 1e-9), 1e-9, 1e-9]))
    return start, x0, tc_start, brk, floor


def _window(plant: FreeParameters, x0: np.ndarray) -> float:
    """The shooting windows' length: WINDOW_TAU time constants of the start, at most WINDOW_MAX_S."""
    return min(WINDOW_TAU * plant.tau(x0), WINDOW_MAX_S)


def shooting_window(loaded_data: LoadData, base: Model, quantum: float | None) -> float:
    """The windows (s) fit-load cuts ``loaded_data``'s long logs into over ``base`` (its load ignored): from the
    IDIM-LS start, so that a prediction of fit-load's standard errors (next-experiment) uses its very shots."""
    plant = _plant(replace(base, gear_ratio=loaded_data.gear_ratio, load=None), loaded_data.effort)
    x0 = _start(plant, loaded_data, base, quantum, [], [])[1]
    return _window(plant, x0)


def _quality_traces(plant, loaded_data, held, shots, packed, oe, res, ho: dict, window: float, q, v_limit):
    """Fit % and traces of every experiment: fitted (with its hold-out figures), held out, replayed."""
    quality, traces = [], []
    for d in loaded_data.fitted:
        th, om = per_experiment(packed, d, oe.theta, oe.speed)
        qd = _quality(d, th, om, "fit")
        if d.id in ho:
            qd = replace(qd, heldout_fit_pct=ho[d.id][0], heldout_rms=ho[d.id][1])
        quality.append(qd)
        starts = np.array([d.t[s.start] for s in shots if s.exp == d.id])
        traces.append(FitTrace(d.id, d.kind, d.t, d.y, th, d.st.speed, om, starts))
    if held:
        hp = pack(make_shots(held, window, q))
        th_h, om_h = predict(plant, hp, res.x)[:2]
        for d in held:
            th, om = per_experiment(hp, d, th_h, om_h)
            quality.append(_quality(d, th, om, "held-out"))
            traces.append(
                FitTrace(
                    d.id,
                    d.kind,
                    d.t,
                    d.y,
                    th,
                    d.st.speed,
                    om,
                    np.array([d.t[s.start] for s in hp.shots if s.exp == d.id]),
                )
            )
    for d in loaded_data.validation:
        th, om = _replay(plant, res.x, d, v_limit, q)
        quality.append(_quality(d, th, om, "validation"))
        traces.append(FitTrace(d.id, d.kind, d.t, d.y, th, d.st.speed, om, d.t[:1]))
    return quality, traces


def _review(res, data_res, lb, x0, brk, quality, runs=()) -> list[str]:
    """The warnings a reviewer needs: bounds reached, parameters the data hardly separate, a break-away
    that disagrees, experiments the model does not fit."""
    warnings = []
    for i, k in enumerate(NAMES):
        if res.x[i] <= lb[i] + 1e-12 * max(1.0, abs(x0[i])):
            warnings.append(f"load {k} ended at its bound {lb[i]:g}: the data do not support a positive value")
    corr = data_res.corr
    for i in range(3):
        for j in range(i + 1, 3):
            if abs(corr[i, j]) > 0.95:
                warnings.append(
                    f"load {NAMES[i]} and {NAMES[j]} are strongly correlated ({corr[i, j]:+.3f}): "
                    "the experiments hardly separate them"
                )
    for b in brk:
        diff = abs(b.Tc - res.x[2])
        if diff > 3 * math.hypot(b.std, res.std[2]) + 0.1 * abs(res.x[2]):
            warnings.append(
                f"break-away {b.id} gives Tc = {b.Tc:.4g}, the fit {res.x[2]:.4g}: they disagree "
                "(breakaway friction above sliding friction points at Stribeck friction)"
            )
    for qd in quality:
        if qd.fit_pct < 80:
            warnings.append(
                f"experiment '{qd.id}': position fit only {qd.fit_pct:.1f} % ({qd.role}); run steerid diagnose"
            )
    warnings += warnings_of(runs)
    return warnings


def fit_load(
    rset: RecordingSet,
    motor: Model | None = None,
    motor_std: dict[str, float] | None = None,
    holdout: tuple[str, ...] = (),
) -> LoadFit:
    """Fit the load of ``rset``'s loaded experiments.

    ``motor`` holds the motor constants of a voltage-driven rig (and drive effects among its
    extensions); ``motor_std`` their standard errors, which are propagated into the load's.
    ``holdout`` names experiments to leave out of the fit and only predict.

    The stages: the experiments fitted and held out (:func:`_held_apart`), the IDIM-LS start, the output-error
    refinements and the one kept (:func:`_refined`), its covariance (:func:`_covariance`), then the hold-out,
    the quality per experiment and the adequacy.
    """
    loaded_data, held = _held_apart(rset, select(rset, motor), holdout)
    base = motor if motor is not None else Model(motor=None, axis=rset.rig.axis)
    if base.axis != rset.rig.axis:
        base = replace(base, axis=rset.rig.axis)
    plant = _plant(replace(base, gear_ratio=loaded_data.gear_ratio, load=None), loaded_data.effort)
    delay = ext_params(plant.base, loaded_data.effort)[1]
    q = rset.rig.position_quantum if not rset.rig.linear else None
    warnings: list[str] = []
    notes = list(loaded_data.notes)
    if delay > 0:
        notes.append(f"the model's dead time ({delay * 1e3:.3g} ms) is simulated; the IDIM start ignores it")

    start, x0, tc_start, brk, floor = _start(plant, loaded_data, base, q, notes, warnings)
    lb = [0.0 if base.motor is not None else floor[0], 0.0, 0.0]
    r = _refined(plant, loaded_data, x0, lb, q, start, tc_start, notes)
    long_logs = r.window is not None and any(d.kind != "open-loop-step" for d in loaded_data.fitted + held)
    oe = r.oe
    res, data_res, held_motor = _covariance(plant, loaded_data, r, q, motor_std if base.motor is not None else None)
    if oe.result.status == 0:
        warnings.append(
            f"the load fit stopped at its {FIT_NFEV} solver evaluations before converging: the base "
            "model does not settle on these data (an effect it lacks: run steerid diagnose); the "
            "free-run figures say how far its answer is from the rig"
        )

    # --- quality, hold-out, validation ---
    ho, jk, holdout = _holdout(plant, loaded_data.fitted, r.shots, oe, lb, r.refit)
    quality, traces = _quality_traces(
        plant, loaded_data, held, r.shots, oe.packed, oe, res, ho, r.window, q, rset.rig.voltage_limit_V
    )
    model = plant.model(res.x)
    # (the fitted experiments' free runs at the kept answer were run when it was chosen)
    runs = r.refinement[r.kept].runs + tuple(
        free_run(model, d, loaded_data.effort, q) for d in held + loaded_data.validation
    )
    fitted_as = Fitted(plant.model, res.x, data_res.cov, held_motor)
    adequacy, judged = _adequacy(
        plant, loaded_data, held, oe.packed, oe, fitted_as, ho, r.window, q, runs, rset.rig.linear
    )
    warnings += _review(res, data_res, lb, x0, brk, quality, judged)
    return LoadFit(
        model,
        res,
        data_res,
        start,
        tc_start,
        tuple(quality),
        tuple(traces),
        brk,
        r.window if long_logs else None,
        holdout,
        jk,
        loaded_data.effort,
        tuple(warnings),
        tuple(notes),
        judged,
        r.refinement,
        adequacy,
        _no_answer(res, lb, x0, judged),
    )


def _held_apart(rset: RecordingSet, loaded_data: LoadData, holdout: tuple[str, ...]):
    """(the data to fit, the experiments ``holdout`` names, only predicted); InputError for an id that is not one
    of the fitted experiments, or a hold-out of all of them."""
    known = [d.id for d in loaded_data.fitted]
    for h in holdout:
        if h not in known:
            raise InputError(
                f"{rset.manifest}: --holdout {h!r}: not one of the fitted experiments ({', '.join(known)})"
            )
    held = tuple(d for d in loaded_data.fitted if d.id in holdout)
    loaded_data = replace(loaded_data, fitted=tuple(d for d in loaded_data.fitted if d.id not in holdout))
    if not loaded_data.fitted:
        raise InputError(f"{rset.manifest}: --holdout leaves no experiment to fit")
    return loaded_data, held


@dataclass(frozen=True)
class _Refinement:
    """The answer :func:`_refined` kept: its fit (``oe``, on ``shots``), the window its shots were cut in (None:
    each experiment whole), the refit without some experiments its hold-out uses (None: the output-error fit's
    own), which answer of ``refinement`` it is and whether that is the IDIM-LS start."""

    oe: OEFit
    shots: list
    window: float | None
    refit: Callable | None
    kept: int
    refinement: tuple
    is_start: bool


def _refined(plant, loaded_data: LoadData, x0, lb, q, start, tc_start, notes: list) -> _Refinement:
    """The output-error refinements of the IDIM-LS start ``x0`` (on windows of long logs and, beside it, each
    experiment whole) and the start itself, and the one that runs best on the free run of experiments it did
    not see (:func:`steerid.load.refine.choose`)."""
    window = _window(plant, x0)
    windowed = any(d.kind not in SINGLE_SHOT for d in loaded_data.fitted)
    shots = make_shots(loaded_data.fitted, window, q)
    packed = pack(shots)
    whole = None  # the index of the whole-experiment answer, where there is one
    if windowed:  # (the two refinements side by side)
        free_shots = make_shots(loaded_data.fitted, None, q)
        job = tasks().submit(fit_oe, plant, pack(free_shots), x0, lb, [np.inf] * 3, NAMES, max_nfev=FIT_NFEV)
    oe = fit_oe(plant, packed, x0, lb, [np.inf] * 3, NAMES, max_nfev=FIT_NFEV)
    answers = [
        refine.Answer(
            "output error, windows" if windowed else "output error", oe.result.x, _oe_refit(plant, shots, oe, lb)
        )
    ]
    if windowed:
        oe_free = job.result()
        whole = len(answers)
        answers.append(
            refine.Answer(
                "output error, each experiment whole", oe_free.result.x, _oe_refit(plant, free_shots, oe_free, lb)
            )
        )
    idim = len(answers)
    answers.append(
        refine.Answer("IDIM-LS start", x0, lambda held: _start_without(plant, loaded_data, held, x0, tc_start))
    )
    kept, refinement = refine.choose(answers, plant.model, loaded_data.fitted, loaded_data.effort, q)
    refit = None
    if kept == whole:
        oe, shots, window = oe_free, free_shots, None
    elif kept == idim:
        th, om, w0 = predict(plant, packed, x0)[:3]
        oe = OEFit(replace(start, x=x0), w0, th, om, packed)

        def refit(train):
            return _start_without(plant, loaded_data, _ids(loaded_data.fitted) - _ids(train), x0, tc_start)

        notes.append(
            "the output-error refinements ran worse than the IDIM-LS start on the free run of experiments "
            "they did not see: the start is the answer"
        )
    return _Refinement(oe, shots, window, refit, kept, refinement, kept == idim)


def _covariance(plant, loaded_data: LoadData, r: _Refinement, q, motor_std: dict | None):
    """(the kept answer with its covariance: the restored step levels' errors in variables and the motor
    constants' errors propagated, the same with the data's alone, the models at the motor's held values);
    NoAnswerError where the fit did not converge."""
    res = r.oe.result
    if res.status != 0 and not res.success:
        raise NoAnswerError(f"the load fit did not converge: {res.message}")
    if not r.is_start:  # the restored step levels' errors (errors in variables)
        res = with_levels(res, level_covariance(plant, loaded_data.fitted, r.oe, q), q)
    data_res = res
    held_motor: tuple = ()
    if motor_std:
        keys, S, var = motor_sensitivity(plant, r.oe.packed, r.oe.result.x, r.oe.w0, motor_std)
        cov = res.cov + (S * var) @ S.T
        res = replace(res, cov=cov, std=np.sqrt(np.diag(cov)))
        held_motor = held_motor_models(plant, res.x, keys, S, var)
    return res, data_res, held_motor


def _adequacy(
    plant: FreeParameters,
    loaded_data: LoadData,
    held: tuple[ExpData, ...],
    packed: Packed,
    oe: OEFit,
    fitted_as: Fitted,
    ho: dict,
    window: float,
    q: float | None,
    runs,
    linear: bool,
):
    """(the fitted model's adequacy by the one rule (:mod:`steerid.core.adequacy`), every experiment's judging
    run): its held-out error against the floors on the signal the set is judged on, each experiment's free run
    (or k-step prediction) against what the rig allows it."""
    data = loaded_data.fitted
    signal = set_signal(runs)
    floor = shot_floor(plant, oe.result.x, data, packed, window, q, effort_noise=True, speed=signal == "speed")
    reps = groups(data + held)
    rep = repeatability(
        data, list(packed.shots), signal, [g for g in reps if all(d in data for d in g)], plant.tau(oe.result.x)
    )
    heldout = None
    if ho:
        k = 2 if signal == "speed" else 1
        n = sum(v[3] for v in ho.values())
        heldout = math.sqrt(sum(v[k] ** 2 * v[3] for v in ho.values()) / n)
    judged_data = data + held + loaded_data.validation
    judged, floors = judged_runs(
        fitted_as.model_of(fitted_as.x), judged_data, loaded_data.effort, q, runs=runs, fitted=fitted_as
    )
    reach = reaches(reps, lambda d: judged_signal(d, linear))
    return assess(judged, floors, signal, linear, floor.of(signal), rep.floor, heldout, reach), judged


def _no_answer(res: FitResult, lb, x0, judged) -> tuple[str, ...]:
    """Why the fit is no answer (docs/cli.md: fit-load exits 1): a parameter at its bound, or every experiment's
    free-run (or k-step) fit below 0 % (the mean of the data would predict it better)."""
    why = [
        f"load {k} = {res.x[i]:.3g} ended at its bound {lb[i]:g}"
        for i, k in enumerate(NAMES)
        if res.x[i] <= lb[i] + 1e-6 * max(abs(x0[i]), abs(lb[i]))
    ]
    if judged and all(r.figure < 0 for r in judged):
        why.append(
            "every experiment's "
            + ("free-run" if all(r.horizon_s is None for r in judged) else "judging")
            + " fit is below 0 % ("
            + ", ".join(f"{r.id} {r.figure:.1f} %" for r in judged[:4])
            + (", ..." if len(judged) > 4 else "")
            + ")"
        )
    return tuple(why)


def _ids(items) -> frozenset:
    return frozenset(getattr(i, "exp", None) or i.id for i in items)


def _oe_refit(plant: FreeParameters, shots: list[Shot], oe: OEFit, lb):
    """refit(held): the output-error answer without the experiments ``held`` (one Gauss-Newton step, a real
    refit where it crosses a bound)."""

    def refit(held: frozenset) -> np.ndarray:
        test = [s for s in shots if s.exp in held]
        x = oe.without(test)
        if x is None:
            x = fit_oe(
                plant,
                pack([s for s in shots if s.exp not in held]),
                oe.result.x,
                lb,
                [np.inf] * 3,
                NAMES,
                max_nfev=REFIT_NFEV,
            ).result.x
        return x

    return refit


def _start_without(plant: FreeParameters, loaded_data: LoadData, held: frozenset, x0: np.ndarray, tc_start: str):
    """The IDIM-LS start from the experiments not in ``held`` (clipped as the start is; a break-away's Tc kept)."""
    x = np.array(idim_fit(plant, tuple(d for d in loaded_data.fitted if d.id not in held)).x, float)
    if tc_start != "IDIM-LS":
        x[2] = x0[2]
    return np.where(x > 0, x, x0)


def _holdout(plant: FreeParameters, data: tuple[ExpData, ...], shots: list[Shot], oe: OEFit, lb, refit=None):
    """Leave one experiment out (or, with one experiment, one half of its windows), each refit by one
    Gauss-Newton step from the full fit (:meth:`OEFit.without`; a real refit where the step would cross
    a bound): exact for a model linear in its unknowns, within 0.6 % of real refits in held-out RMS
    on the shipped example, EMPS and twelve effort logs (tests/test_fit_load.py checks the first two)."""
    groups: list[tuple[str, list[Shot], list[Shot]]] = []
    if len(data) >= 2:
        method = "leave-one-experiment-out"
        for d in data:
            groups.append((d.id, [s for s in shots if s.exp != d.id], [s for s in shots if s.exp == d.id]))
    elif len(shots) >= 4:
        method = "one experiment: fit on one half of its windows, predict the other"
        h = len(shots) // 2
        groups = [(data[0].id, shots[h:], shots[:h]), (data[0].id, shots[:h], shots[h:])]
    else:
        return {}, None, "none: a single open-loop experiment cannot be split"

    def one(group):
        eid, train, test = group
        x = refit(train) if refit is not None else oe.without(test)
        if x is None:  # the one-step refit crosses a bound: refit for real
            x = fit_oe(plant, pack(train), oe.result.x, lb, [np.inf] * 3, NAMES, max_nfev=REFIT_NFEV).result.x
        tp = pack(test)
        th, om = predict(plant, tp, x)[:2]
        return eid, x, tp.y[tp.fitted], th[tp.fitted], measured_speed(tp, data)[tp.fitted], om[tp.fitted]

    out: dict[str, list] = {}
    xs = []
    if refit is None:
        oe.without([])  # (the normal equations of all the data, once, before the threads need them)
    for eid, x, y, yh, w, wh in tasks().map(one, groups):  # (the leave-outs side by side, in their order)
        xs.append(x)
        out.setdefault(eid, []).append((y, yh, w, wh))
    ho = {}
    for eid, parts in out.items():
        y = np.concatenate([p[0] for p in parts])
        yh = np.concatenate([p[1] for p in parts])
        w = np.concatenate([p[2] for p in parts])
        wh = np.concatenate([p[3] for p in parts])
        ho[eid] = (
            fit_percent(y, yh),
            float(np.sqrt(np.mean((y - yh) ** 2))),
            float(np.sqrt(np.mean((w - wh) ** 2))),
            y.size,
        )
    jk = None
    if len(data) >= 3:
        X = np.array(xs)
        n = len(X)
        jk = np.sqrt((n - 1) / n * np.sum((X - X.mean(axis=0)) ** 2, axis=0))
    return ho, jk, method
