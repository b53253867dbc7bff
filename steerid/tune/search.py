"""``tune-pid``'s front door: PID gains by Nelder-Mead under robustness constraints.

:func:`tune` minimises J = sum (Q e^2 + R u^2) dt over the scenario (fminsearch's rules,
:mod:`steerid.core.fminsearch`) subject to constraints a control engineer signs for
(:class:`Constraints`, all configurable in tune.yaml), in two tiers:

- **hard** (a loop that breaks one is never answered): on the loop linearised as the rig runs
  it (:mod:`.linear`: discrete PID at the controller's rate, held output, the model's dead
  time, the derivative filter) gain margin >= 6 dB, phase margin >= 45 deg and peak
  sensitivity Ms <= 2 on the model, and a stable linear loop on every perturbed plant (inertia
  and friction +-20 %, the base model when an extended one is tuned, one more sample of dead
  time); on the nonlinear loop (friction, clamp, quantised encoder) bounded on every plant and
  overshoot at most 20 % on the model;
- **the tolerance** (soft unless tune.yaml makes it hard): every move ends within the rig's
  steady-state tolerance (3 encoder counts by default) on the model and on every perturbed
  plant, within the hold the scenario gives it.

A candidate that breaks a hard constraint scores above any that breaks only the tolerance,
and that above any that meets everything (:class:`Problem`), so the simplex walks back to
feasibility, then towards the tolerance, then minimises J. The search starts from the best of
the initial gains (the original controller's with ``--baseline``), the SIMC reference design
(:mod:`.design`) and a coarse grid around it, and answers the best point it evaluated,
polished by one restart. When no point reached the tolerance, the one that came closest
while meeting every hard constraint is answered with ``within_tolerance`` false and a warning
naming the friction and the error left (an error where the tolerance is hard). When no point
met the hard constraints, the least infeasible one is evaluated in full: within
:data:`ACCEPT` of every bound it is accepted (said so), otherwise
:class:`~steerid.errors.NoAnswerError` names the binding constraint with its value.

``R: auto`` is Bryson's rule, R = Q (largest move / voltage limit)^2, scaled by 1e-2: a volt
at the limit costs what an error of a hundredth of the largest move costs, so the effort term
orders candidates of equal error without making the loop sluggish (docs/tune-pid.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from ..core.fminsearch import fminsearch
from ..core.plant import ext_params
from ..core.recording import Controller
from ..errors import InputError, NoAnswerError
from ..models.layout import X_A, X_TCM, X_TCN, X_TCP, X_TSX
from ..models.params import Extension, LoadParams, Model
from ..models.reprs import short_repr
from .design import Design, simc
from .linear import LinearPlant, LoopMargins, analyse, are_stable, linear_plant
from .scenario import (
    Form,
    Metrics,
    Pid,
    Response,
    Scenario,
    kernel_plant,
    metrics,
    move_sizes,
    run_plants,
    run_scenario,
    simulate,
)

HARD = 1e9  # objective scale of a point that breaks a hard constraint ...
SOFT = 1e5  # ... and of one that breaks only the tolerance (times the reference index)
BRYSON_SCALE = 1e-2
ACCEPT = 5e-3  # a point within 0.5 % of every bound it misses is accepted (said so)
SETPOINT_WEIGHT_START = 0.8
NOMINAL_WEIGHT = 10.0  # the model's excess over the tolerance against a perturbed plant's
FRICTION_START = 0.8  # the friction compensation starts at 0.8 of the model's break-away voltage


@dataclass(frozen=True)
class Constraints:
    """What a tuned loop must meet (tune.yaml's ``constraints`` and ``robustness`` blocks).

    Attributes
    ----------
    gain_margin_dB, phase_margin_deg, peak_sensitivity : float
        Bounds on the model's linearised loop (>=, >=, <=).
    max_overshoot_pct : float
        The worst move's overshoot on the model.
    tolerance_counts : float
        The steady-state tolerance in encoder counts (``tolerance_rad`` where the encoder is not known).
    tolerance_hard : bool
        True: a loop that leaves a move outside the tolerance is refused (exit 1) rather than answered
        with ``within_tolerance: false``.
    reach_pct : float
        A hard floor under the tolerance: every move on every plant ends within this % of its size
        (50 by default: a loop that does not get half-way is no answer; 0: none).
    perturbation : float
        Inertia and friction +- this fraction on the perturbed plants.
    extra_delay_samples : float
        One more plant with this many controller periods more dead time.
    """

    gain_margin_dB: float = 6.0
    phase_margin_deg: float = 45.0
    peak_sensitivity: float = 2.0
    max_overshoot_pct: float = 20.0
    reach_pct: float = 50.0
    tolerance_counts: float = 3.0
    tolerance_rad: float = 0.005
    tolerance_hard: bool = False
    perturbation: float = 0.2
    extra_delay_samples: float = 1.0

    def tolerance(self, quantum: float) -> float:
        """The steady-state tolerance (rad): the counts times the encoder's ``quantum``, else tolerance_rad."""
        return self.tolerance_counts * quantum if quantum > 0 else self.tolerance_rad


@dataclass(frozen=True, eq=False)
class Case:
    """A plant the loop must hold on: its model, its linearisation, whether the margins apply."""

    name: str
    model: Model
    linear: LinearPlant
    margins_apply: bool

    @cached_property
    def kernel(self) -> tuple[np.ndarray, float]:
        return kernel_plant(self.model)


@dataclass(frozen=True, eq=False)
class Evaluation:
    """One evaluation: ``hard`` and ``soft`` (tolerance) violations, by constraint in ``parts``."""

    hard: float
    soft: float
    parts: dict  # constraint name -> violation (0 where met)
    index: float


@dataclass(frozen=True, eq=False)
class PlantCheck:
    """The tuned loop on one plant.

    Attributes
    ----------
    name : str
        "model", or the perturbation.
    margins : LoopMargins
        The linearised loop's.
    metrics : Metrics
        The nonlinear loop's, on the scenario.
    stable : bool
        Linearised and simulated.
    margins_met : bool
        The margin constraints hold on this plant (they bind only on the model).
    within_tolerance : bool
        Every move ends within the tolerance.
    """

    name: str
    margins: LoopMargins
    metrics: Metrics
    stable: bool
    margins_met: bool
    within_tolerance: bool

    @property
    def meets(self) -> bool:
        """Stable, within the margins and the tolerance."""
        return self.stable and self.margins_met and self.within_tolerance


@dataclass(frozen=True, eq=False)
class BaselineRun:
    """The original controller on the model: its controller, metrics, response, margins, sampled plant."""

    controller: Controller
    metrics: Metrics
    response: Response
    margins: LoopMargins
    plant: LinearPlant


@dataclass(frozen=True, eq=False)
class Tuning:
    """What :func:`tune` found.

    Attributes
    ----------
    pid : Pid
        The tuned setting (gains and the form's tuned parameters); ``gains`` is (kp, ki, kd).
    form : Form
        The controller form the setting is for.
    R : float
        The effort weight used.
    metrics, response : Metrics, Response
        The tuned loop on the model.
    margins : LoopMargins
        The model's linearised loop.
    within_tolerance : bool
        Every move on the model and every perturbed plant ends within ``tolerance_rad``.
    tolerance_rad : float
    plants : tuple of PlantCheck
        The model first, then the perturbed plants.
    design, design_metrics, design_response : Design, Metrics, Response
        The SIMC reference design and its loop on the model.
    baseline : BaselineRun or None
        The original controller, with ``--baseline``.
    start, R_rule, message : str
        The search's start, the effort weight's rule, the optimiser's last message.
    nfev, nit : int
    constraints : Constraints
    plant : LinearPlant
        The model's sampled loop plant (the margins' frequency response).
    notes : tuple of str
        Warnings: tolerance missed, saturation, perturbed plants that miss the margins, ...
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)

    pid: Pid
    form: Form
    R: float
    metrics: Metrics
    response: Response
    margins: LoopMargins
    within_tolerance: bool
    tolerance_rad: float
    plants: tuple[PlantCheck, ...]
    design: Design
    design_metrics: Metrics
    design_response: Response
    start: str
    R_rule: str
    message: str
    nfev: int
    nit: int
    constraints: Constraints
    plant: LinearPlant
    baseline: BaselineRun | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def gains(self) -> tuple[float, float, float]:
        """(kp, ki, kd)."""
        return self.pid.gains


def with_delay(model: Model, extra: float) -> Model:
    """``model`` with ``extra`` seconds more dead time."""
    ext = list(model.extensions)
    for i, e in enumerate(ext):
        if e.name == "dead-time":
            ext[i] = Extension("dead-time", {**e.parameters, "delay": float(e.parameters["delay"]) + extra})
            return replace(model, extensions=tuple(ext))
    return replace(model, extensions=tuple(ext) + (Extension("dead-time", {"delay": extra}),))


def cases(model: Model, T: float, c: Constraints) -> list[Case]:
    """The nominal plant and the perturbed ones the tuned loop must hold on."""
    out = [Case("model", model, linear_plant(model, T), True)]
    L, p = model.load, c.perturbation
    for fj in (1 - p, 1 + p):
        for ff in (1 - p, 1 + p):
            m = replace(model, load=LoadParams(L.J * fj, L.b * ff, L.Tc * ff))
            out.append(Case(f"inertia {fj:.0%}, friction {ff:.0%}", m, linear_plant(m, T), False))
    if model.extensions:
        m = replace(model, extensions=())
        out.append(Case("base model (no extensions)", m, linear_plant(m, T), False))
    if c.extra_delay_samples > 0:
        m = with_delay(model, c.extra_delay_samples * T)
        out.append(Case(f"{c.extra_delay_samples:g} more sample of dead time", m, linear_plant(m, T), False))
    return out


def margin_parts(m: LoopMargins, c: Constraints) -> dict:
    """Relative violation of each margin constraint (0 where met)."""
    return {
        "gain margin": max(0.0, c.gain_margin_dB - m.gain_margin_dB) / c.gain_margin_dB,
        "phase margin": max(0.0, c.phase_margin_deg - m.phase_margin_deg) / c.phase_margin_deg,
        "peak sensitivity": max(0.0, m.peak_sensitivity - c.peak_sensitivity) / c.peak_sensitivity,
    }


def breakaway_voltage(model: Model) -> float:
    """The drive voltage that just overcomes the model's Coulomb friction and stiction (the larger direction)."""
    E, _ = ext_params(model, model.motor is None)
    torque = E[X_TCM] + max(E[X_TCP], E[X_TCN]) + max(E[X_TSX], 0.0)
    return float(torque / E[X_A]) if E[X_A] > 0 else 0.0


class Problem:
    """The constrained index of one scenario on one model, evaluated by :meth:`check`."""

    def __init__(self, model: Model, sc: Scenario, c: Constraints):
        self.model, self.sc, self.c = model, sc, c
        self.cases = cases(model, 1.0 / sc.rate_hz, c)
        self.tol = c.tolerance(sc.quantum)
        self.reach = 0.01 * c.reach_pct * move_sizes(sc)
        self.scale = 1.0  # the objective's tiers scale with a reference index (set by tune)
        self.nfev = 0
        self.best: tuple[float, np.ndarray] | None = None  # the best point meeting everything (index, x)
        self.near: tuple[float, np.ndarray] | None = None  # ... meeting the hard constraints (soft, x)
        self.closest: tuple[Evaluation, np.ndarray] | None = None  # the least infeasible point

    def _sim_parts(self, o, nominal: bool) -> tuple[dict, dict]:
        hard = {"bounded": 0.0 if o.bounded else 1.0}
        # the tolerance's shortfall, linear in the error so that the worst moves weigh most: where no gains
        # reach the tolerance, the answer is the one whose moves end closest to it
        tail = np.maximum(o.final_errors - self.tol, 0.0) / self.tol
        err = float(np.sum(tail)) if np.all(np.isfinite(tail)) else 1e6
        if self.c.reach_pct > 0:
            band = np.maximum(self.reach, self.tol)
            over = np.maximum(o.final_errors - band, 0.0) / band
            hard["reach"] = float(np.sum(np.log1p(over))) if np.all(np.isfinite(over)) else 10.0
        if nominal:
            hard["overshoot"] = max(0.0, o.overshoot_pct - self.c.max_overshoot_pct) / self.c.max_overshoot_pct
        # hard or not, tune's answer decides (a hard tolerance refuses the best point that misses it); the
        # model, the best estimate of the rig, weighs NOMINAL_WEIGHT times a perturbed plant
        return hard, {"steady-state tolerance": err * (NOMINAL_WEIGHT if nominal else 1.0)}

    def check(self, x, full: bool = False) -> Evaluation:
        """Evaluate the search vector ``x``; ``full`` runs every simulation even where a cheaper check
        already fails (the refusal message's numbers)."""
        self.nfev += 1
        pid = self.sc.form.settings(x)
        hard: dict = {}
        soft: dict = {}

        def add(into, d):
            for k, v in d.items():
                into[k] = into.get(k, 0.0) + float(v)

        stable_plain = None  # the plants without margins: one batched check
        for i, cs in enumerate(self.cases):
            if cs.margins_apply:
                m = analyse(cs.linear, pid.gains, self.sc.d_filter)
                stable = m.stable
                add(hard, margin_parts(m, self.c))
            else:
                if stable_plain is None:
                    stable_plain = iter(
                        are_stable(
                            [c.linear for c in self.cases[i:] if not c.margins_apply], pid.gains, self.sc.d_filter
                        )
                    )
                stable = next(stable_plain)
            if not stable:
                add(hard, {"stability": 1.0})
            if i == 0 and sum(hard.values()) > 0 and not full:
                break  # the perturbed plants are not analysed either
        if sum(hard.values()) > 0 and not full:  # the simulations are not run for a loop the
            add(hard, {"not simulated": 1.0})  # linear checks already reject
            return Evaluation(sum(hard.values()), 0.0, {**hard}, math.inf)
        o = run_scenario(self.model, pid, self.sc, plant=self.cases[0].kernel)
        h, sft = self._sim_parts(o, True)
        add(hard, h)
        add(soft, sft)
        if sum(hard.values()) > 0 and not full:
            add(hard, {"not simulated": 1.0})
            return Evaluation(sum(hard.values()), sum(soft.values()), {**hard, **soft}, o.index)
        for other in run_plants([cs.kernel for cs in self.cases[1:]], pid, self.sc) if len(self.cases) > 1 else ():
            h, sft = self._sim_parts(other, False)
            add(hard, h)
            add(soft, sft)
        return Evaluation(sum(hard.values()), sum(soft.values()), {**hard, **soft}, o.index)

    def objective(self, x) -> float:
        """fminsearch's objective: the index J where every constraint is met, else a penalty above every feasible J."""
        ch = self.check(x)
        x = np.abs(np.asarray(x, float))
        if ch.hard > 0:
            if self.closest is None or ch.hard < self.closest[0].hard:
                self.closest = (ch, x)
            return HARD * self.scale * (1.0 + ch.hard)
        if ch.soft > 0:
            if self.near is None or ch.soft < self.near[0]:
                self.near = (ch.soft, x)
            return SOFT * self.scale * (1.0 + ch.soft)
        if self.best is None or ch.index < self.best[0]:
            self.best = (ch.index, x)
        return ch.index

    def answer(self) -> np.ndarray | None:
        """The best point evaluated: meeting everything, else the hard constraints, else None."""
        if self.best is not None:
            return self.best[1]
        return self.near[1] if self.near is not None else None


def auto_R(sc: Scenario) -> float:
    """Bryson's rule (scaled, see the module docstring)."""
    return BRYSON_SCALE * sc.Q * (sc.largest_move() / sc.v_limit) ** 2


def _vector(gains, sc: Scenario, vb: float) -> tuple[float, ...]:
    """A search vector from (kp, ki, kd): the form's free parameters at their starts."""
    extra = {"setpoint_weight": SETPOINT_WEIGHT_START, "friction_compensation_V": FRICTION_START * vb}
    return tuple(float(g) for g in gains) + tuple(extra[k] for k in sc.form.free)


def tune(
    model: Model, sc: Scenario, x0=None, baseline: Controller | None = None, constraints: Constraints = Constraints()
) -> Tuning:
    """Tune kp, ki, kd (and the form's free parameters) for ``model`` on scenario ``sc``.

    Parameters
    ----------
    model : Model
        A voltage-driven model (model.yaml or a diagnosis's extended model).
    sc : Scenario
        The moves, controller rate, form and profile, weights (``sc.R`` None: auto), limit, encoder.
    x0 : tuple of 3 floats, optional
        Initial gains; default the baseline controller's, else the SIMC design's only.
    baseline : Controller, optional
        The original controller, run on the same scenario for comparison.
    constraints : Constraints

    Returns
    -------
    Tuning

    Raises
    ------
    NoAnswerError
        When no gains the search evaluated meet the hard constraints within :data:`ACCEPT` (the
        message names the binding one with its value), or, with ``tolerance_hard``, none reach
        the tolerance.

    Examples
    --------
    >>> from steerid.io.models import read_model
    >>> from steerid.tune.scenario import Scenario
    >>> tu = tune(read_model("configs/example-model.yaml"), Scenario())
    >>> tu.margins.phase_margin_deg >= 45.0
    True
    """
    if model.motor is None or model.load is None:
        raise InputError("tune-pid needs a voltage-driven model with a motor and a load block (model.yaml)")
    c = constraints
    R = sc.R if sc.R is not None else auto_R(sc)
    r_rule = "given" if sc.R is not None else "auto: 0.01 Q (largest move / voltage limit)^2 (Bryson's rule scaled)"
    sc = replace(sc, R=R)
    if sc.form.friction_compensation_V != 0.0 and sc.form.deadband_rad <= 0.0:
        sc = replace(sc, form=replace(sc.form, deadband_rad=c.tolerance(sc.quantum)))
    prob = Problem(model, sc, c)
    vb = breakaway_voltage(model)
    design = simc(model, prob.cases[0].linear, sc.d_filter, (c.gain_margin_dB, c.phase_margin_deg, c.peak_sensitivity))
    ref = run_scenario(
        model, design.gains, replace(sc, form=replace(sc.form, setpoint_weight=1.0, friction_compensation_V=0.0))
    ).index
    prob.scale = max(1.0, ref) if math.isfinite(ref) else 1.0
    # the start: the best of the initial gains, the SIMC design and a scan around it (a multi-start:
    # the constrained index has islands a simplex started at one point can miss)
    starts = [("SIMC reference design", _vector(design.gains, sc, vb))]
    if x0 is not None:
        starts.insert(0, ("original controller" if baseline is not None else "initial gains", _vector(x0, sc, vb)))
    starts += [("scan around the SIMC design", _vector(g, sc, vb)) for g in _grid(design.gains)]
    name, s0 = min(starts, key=lambda st: prob.objective(st[1]))
    res = fminsearch(prob.objective, np.asarray(s0, float))
    nit, message = int(res.nit), str(res.message)
    notes = []
    x = prob.answer()
    if x is not None:
        # the simplex ends on the boundary of the feasible set when a constraint binds: the answer is
        # the best point it evaluated, polished by one restart from there (fminsearch's advice)
        res = fminsearch(prob.objective, x)
        nit += int(res.nit)
        x = prob.answer()
    else:
        _, x = prob.closest
        full = prob.check(x, full=True)
        missed = {k: v for k, v in full.parts.items() if v > 0}
        if any(v > ACCEPT for k, v in missed.items() if k != "steady-state tolerance"):
            raise NoAnswerError(_no_answer(prob, x, full, sc))
        notes.append(
            "accepted within 0.5 % of a bound: "
            + ", ".join(_violation(prob, x, k) for k in missed if k != "steady-state tolerance")
        )
    pid = sc.form.settings(x)
    return _result(model, sc, prob, pid, design, baseline, name, r_rule, message, nit, vb, notes)


def _result(
    model, sc, prob: Problem, pid: Pid, design: Design, baseline, start, r_rule, message, nit, vb, notes
) -> Tuning:
    c = prob.c
    resp = simulate(model, pid, sc)
    plants = []
    for cs in prob.cases:
        r = resp if cs.model is model else simulate(cs.model, pid, sc)  # the first case is the model
        m = analyse(cs.linear, pid.gains, sc.d_filter)
        plants.append(
            PlantCheck(
                cs.name,
                m,
                metrics(r),
                bool(r.stable and m.stable),
                m.stable and not any(margin_parts(m, c).values()),
                bool(np.all(r.final_errors <= prob.tol)),
            )
        )
    within = all(p.within_tolerance for p in plants)
    if not within and c.tolerance_hard:
        raise NoAnswerError(_tolerance_message(prob, plants, sc, vb, hard=True))
    if not within:
        notes.append(_tolerance_message(prob, plants, sc, vb, hard=False))
    mt = plants[0].metrics
    if mt.overshoot_pct > c.max_overshoot_pct:  # the search samples twice per update, the report ten times
        notes.append(
            f"the overshoot sampled finely is {_fmt(mt.overshoot_pct, c.max_overshoot_pct)} % against a "
            f"bound of {c.max_overshoot_pct:g} % ("
            + ("within 0.5 %: accepted" if mt.overshoot_pct <= c.max_overshoot_pct * (1 + ACCEPT) else "beyond it")
            + ")"
        )
    if mt.saturated_s > 0:
        notes.append(
            f"the controller saturates the drive: it asks for up to {mt.peak_demand_V:.3g} V for a "
            f"{sc.v_limit:g} V limit, clamped for {mt.saturated_s:.3g} s of the {sc.duration:g} s "
            f"scenario (simulated: the metrics are what the clamped drive gives)"
        )
    weak = [p for p in plants[1:] if p.stable and not p.margins_met]
    if weak:
        notes.append(
            "stable but short of the margins on "
            + "; ".join(
                f"{p.name} ({p.margins.gain_margin_dB:.3g} dB, {p.margins.phase_margin_deg:.3g} deg, Ms "
                f"{p.margins.peak_sensitivity:.3g})"
                for p in weak
            )
        )
    unstable = [p.name for p in plants if not p.stable]
    if unstable:
        notes.append("unstable on " + ", ".join(unstable))
    dr = simulate(
        model, design.gains, replace(sc, form=replace(sc.form, setpoint_weight=1.0, friction_compensation_V=0.0))
    )
    if not design.meets:
        notes.append(f"the SIMC reference design did not reach the margins (tau_c up to {design.tau_c:.3g} s)")
    base = None
    if baseline is not None:
        bs = replace(sc, rate_hz=baseline.rate_hz, profile=baseline.profile or sc.profile)
        br = simulate(model, (baseline.kp, baseline.ki, baseline.kd), bs, ctrl=baseline)
        bl = linear_plant(model, 1.0 / baseline.rate_hz)
        bm = analyse(bl, (baseline.kp, baseline.ki, baseline.kd))
        base = BaselineRun(baseline, metrics(br), br, bm, bl)
        if not bm.stable or any(margin_parts(bm, c).values()):
            notes.append(
                f"the original controller misses the margins on the model: gain margin "
                f"{bm.gain_margin_dB:.3g} dB, phase margin {bm.phase_margin_deg:.3g} deg, Ms "
                f"{bm.peak_sensitivity:.3g}{'' if bm.stable else ', unstable as linearised'}"
            )
    return Tuning(
        pid,
        sc.form,
        float(sc.R),
        metrics(resp),
        resp,
        plants[0].margins,
        within,
        prob.tol,
        tuple(plants),
        design,
        metrics(dr),
        dr,
        start,
        r_rule,
        message,
        prob.nfev,
        nit,
        c,
        prob.cases[0].linear,
        base,
        tuple(notes),
    )


def _tolerance_message(prob: Problem, plants, sc: Scenario, vb: float, hard: bool) -> str:
    worst = max(plants, key=lambda p: p.metrics.steady_state_error)
    err = worst.metrics.steady_state_error
    counts = f" ({err / sc.quantum:.0f} counts)" if sc.quantum > 0 else ""
    tol = f"{prob.tol:.3g} rad" + (f" ({prob.c.tolerance_counts:g} counts)" if sc.quantum > 0 else "")
    where = "the model" if worst.name == "model" else f"the plant with {worst.name}"
    form = "the textbook PID" if sc.form.plain else "this controller form"
    head = (
        f"no gains of {form} reach the steady-state tolerance {tol}"
        if not hard
        else f"no PID gains reach the steady-state tolerance {tol}, which tune.yaml makes hard"
    )
    fix = (
        "a longer hold, a friction compensation or a form with the integral finishing faster (tune.yaml "
        "controller: friction_compensation_V: auto)"
        if sc.form.friction_compensation_V == 0.0
        else "longer holds in the scenario or a looser tolerance"
    )
    return (
        f"{head}: Coulomb friction of {vb:.3g} V break-away (the model's) stops the axis short, leaving up "
        f"to {err:.3g} rad{counts} on {where} at the end of a hold; the best gains are written"
        f"{'' if not hard else ' nowhere'}{' with within_tolerance: false' if not hard else ''}; consider {fix}"
    )


def _fmt(v: float, bound: float) -> str:
    """``v`` with the digits that tell it from ``bound`` (44.98, not 45, beside a bound of 45)."""
    for d in range(4, 9):
        txt = f"{v:.{d}g}"
        if float(txt) != bound:
            return txt
    return f"{v:.9g}"


def _violation(prob: Problem, x, key: str) -> str:
    """``key``'s value against its bound at ``x``."""
    pid = prob.sc.form.settings(x)
    m = analyse(prob.cases[0].linear, pid.gains, prob.sc.d_filter)
    c = prob.c
    if key == "gain margin":
        return f"gain margin {_fmt(m.gain_margin_dB, c.gain_margin_dB)} dB (>= {c.gain_margin_dB:g})"
    if key == "phase margin":
        return f"phase margin {_fmt(m.phase_margin_deg, c.phase_margin_deg)} deg (>= {c.phase_margin_deg:g})"
    if key == "peak sensitivity":
        return f"Ms {_fmt(m.peak_sensitivity, c.peak_sensitivity)} (<= {c.peak_sensitivity:g})"
    if key == "overshoot":
        o = run_scenario(prob.model, pid, prob.sc)
        return f"overshoot {_fmt(o.overshoot_pct, c.max_overshoot_pct)} % (<= {c.max_overshoot_pct:g})"
    if key == "bounded":
        bad = [cs.name for cs in prob.cases if not run_scenario(cs.model, pid, prob.sc).bounded]
        return "bounded loop (not on " + ", ".join(bad) + ")"
    if key == "stability":
        bad = [cs.name for cs in prob.cases if not analyse(cs.linear, pid.gains, prob.sc.d_filter).stable]
        return "stability (unstable on " + ", ".join(bad) + ")"
    if key == "reach":
        sizes = np.maximum(move_sizes(prob.sc), 1e-12)
        worst, name = 0.0, ""
        for cs in prob.cases:
            f = run_scenario(cs.model, pid, prob.sc).final_errors
            r = float(np.max(np.where(sizes > prob.tol, f / sizes, 0.0))) if f.size == sizes.size else math.inf
            if r > worst:
                worst, name = r, cs.name
        where = "the model" if name == "model" else name
        return f"reach: a move ends {100 * worst:.3g} % of its size away on {where} (<= {c.reach_pct:g} %)"
    if key == "steady-state tolerance":
        return f"steady-state tolerance ({prob.tol:.3g} rad)"
    return key


SCAN = ((0.6, 0.8, 1.0, 1.25), (0.5, 1.0, 2.0, 3.0), (0.7, 1.0, 1.3))


def _grid(g0) -> list[tuple[float, float, float]]:
    """A coarse grid of gains around ``g0`` (factors SCAN on kp, ki, kd)."""
    return [(g0[0] * fp, g0[1] * fi, g0[2] * fd) for fp in SCAN[0] for fi in SCAN[1] for fd in SCAN[2]]


def _no_answer(prob: Problem, x, ch: Evaluation, sc: Scenario) -> str:
    missed = {k: v for k, v in ch.parts.items() if v > 0 and k not in ("not simulated", "steady-state tolerance")}
    worst = max(missed, key=lambda k: missed[k], default="?")
    pid = sc.form.settings(x)
    m = analyse(prob.cases[0].linear, pid.gains, sc.d_filter)
    c = prob.c
    others = [_violation(prob, x, k) for k in missed if k != worst and missed[k] > ACCEPT]
    return (
        f"no PID gains meet the constraints at {sc.rate_hz:g} Hz: the binding constraint is the "
        f"{_violation(prob, x, worst)}{' (also ' + '; '.join(others) + ')' if others else ''} for the least "
        f"infeasible gains kp {pid.kp:.4g}, ki {pid.ki:.4g}, kd {pid.kd:.4g}, which reach gain margin "
        f"{_fmt(m.gain_margin_dB, c.gain_margin_dB)} dB (>= {c.gain_margin_dB:g}), phase margin "
        f"{_fmt(m.phase_margin_deg, c.phase_margin_deg)} deg (>= {c.phase_margin_deg:g}), Ms "
        f"{_fmt(m.peak_sensitivity, c.peak_sensitivity)} (<= {c.peak_sensitivity:g})"
        f"{'' if m.stable else ', unstable'}; relax the constraints in tune.yaml, raise the controller rate "
        f"or reduce the dead time"
    )
