"""``tune-pid``'s front door: PID gains by Nelder-Mead under robustness constraints.

:func:`tune` minimises J = sum (Q e^2 + R u^2) dt over the scenario (fminsearch's rules,
:mod:`steerid.core.fminsearch`) subject to constraints a control engineer signs for
(:class:`Constraints`, all configurable in tune.yaml):

- on the loop linearised as the rig runs it (:mod:`.linear`: discrete PID at the
  controller's rate, held output, the model's dead time, the derivative filter), gain
  margin >= 6 dB, phase margin >= 45 deg and peak sensitivity Ms <= 2 on the model; a stable
  linear loop on every perturbed plant (inertia and friction +-20 %, the base model when an
  extended one is tuned, one more sample of dead time);
- on the nonlinear loop (friction, clamp, quantised encoder), bounded on every perturbed
  plant, overshoot at most 20 % on the model, and every move reached on every perturbed plant:
  the error the encoder reads at the end of its hold within 5 % of the move or the
  steady-state tolerance (3 counts by default), whichever is larger (the tolerance itself is
  reported: friction creep after a profiled move can outlast a recorded hold).

A candidate that violates one scores 1e9 (1 + its violations), a penalty no index buys back,
so the simplex walks back to feasibility and then minimises J. The search starts from the
best of the initial gains (the original controller's with ``--baseline``), the SIMC reference
design (:mod:`.design`) and a coarse grid around it, and answers the best feasible point it
evaluated, polished by one restart. When no start ends feasible,
:class:`~steerid.errors.NoAnswerError` names the binding constraint and the best margins.

``R: auto`` is Bryson's rule, R = Q (largest move / voltage limit)^2, scaled by 1e-2: a volt
at the limit costs what an error of a hundredth of the largest move costs, so the effort term
orders candidates of equal error without making the loop sluggish (docs/tune-pid.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..core.fminsearch import fminsearch
from ..core.recording import Controller
from ..errors import InputError, NoAnswerError
from ..models.params import Extension, LoadParams, Model
from .design import Design, simc
from .linear import LinearPlant, LoopMargins, analyse, linear_plant
from .scenario import Metrics, Response, Scenario, metrics, move_sizes, run, simulate

INFEASIBLE = 1e9
BRYSON_SCALE = 1e-2


@dataclass(frozen=True)
class Constraints:
    gain_margin_dB: float = 6.0
    phase_margin_deg: float = 45.0
    peak_sensitivity: float = 2.0
    max_overshoot_pct: float = 20.0
    reach_pct: float = 5.0                # a move is reached when the error left at the end of its hold is
                                          # within 5 % of the move or within the tolerance
    tolerance_counts: float = 3.0         # steady-state tolerance (reported), in encoder counts
    tolerance_rad: float = 0.005          # ... where the encoder resolution is not known
    perturbation: float = 0.2             # inertia and friction +-
    extra_delay_samples: float = 1.0

    def tolerance(self, quantum: float) -> float:
        return self.tolerance_counts * quantum if quantum > 0 else self.tolerance_rad


@dataclass(frozen=True, eq=False)
class Case:
    """A plant the loop must hold on: its model, its linearisation, whether the margins apply."""

    name: str
    model: Model
    linear: LinearPlant
    margins_apply: bool


@dataclass(frozen=True, eq=False)
class Check:
    violation: float
    parts: dict                            # constraint name -> violation (0 where met)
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
    constraints: Constraints
    margins: LoopMargins
    design: Design
    design_metrics: Metrics
    design_response: Response
    cases: tuple[tuple[str, LoopMargins, Metrics, bool], ...]      # name, linear margins, metrics, holds
    start: str
    R_rule: str
    plant: LinearPlant                     # the model's sampled loop plant (the margins' frequency response)
    baseline: tuple[Controller, Metrics, Response, LoopMargins] | None = None
    baseline_plant: LinearPlant | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)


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


def _margin_parts(m: LoopMargins, c: Constraints) -> dict:
    return {"gain margin": max(0.0, c.gain_margin_dB - m.gain_margin_dB) / c.gain_margin_dB,
            "phase margin": max(0.0, c.phase_margin_deg - m.phase_margin_deg) / c.phase_margin_deg,
            "peak sensitivity": max(0.0, m.peak_sensitivity - c.peak_sensitivity) / c.peak_sensitivity}


class Problem:
    """The constrained index of one scenario on one model, evaluated by :meth:`check`."""

    def __init__(self, model: Model, sc: Scenario, c: Constraints):
        self.model, self.sc, self.c = model, sc, c
        self.cases = cases(model, 1.0 / sc.rate_hz, c)
        self.tol = c.tolerance(sc.quantum)
        self.reach = 0.01 * c.reach_pct * move_sizes(sc)
        self.nfev = 0
        self.best: tuple[float, np.ndarray] | None = None     # the best feasible point evaluated (index, gains)
        self.closest: tuple[Check, np.ndarray] | None = None  # ... and the least infeasible one

    def _sim_parts(self, o, nominal: bool) -> dict:
        band = np.maximum(self.reach, self.tol)
        tail = np.maximum(o.final_errors - band, 0.0) / band
        parts = {"bounded": 0.0 if o.bounded else 1.0,
                 "steady-state error": float(np.sum(np.log1p(tail))) if np.all(np.isfinite(tail)) else 10.0}
        if nominal:
            parts["overshoot"] = max(0.0, o.overshoot_pct - self.c.max_overshoot_pct) / self.c.max_overshoot_pct
        return parts

    def check(self, x) -> Check:
        self.nfev += 1
        g = np.abs(np.asarray(x, float))
        parts: dict = {}

        def add(d):
            for k, v in d.items():
                parts[k] = parts.get(k, 0.0) + float(v)

        for cs in self.cases:
            m = analyse(cs.linear, g, self.sc.d_filter)
            if not m.stable:
                add({"stability": 1.0})
            if cs.margins_apply:
                add(_margin_parts(m, self.c))
        if sum(parts.values()) > 0:                      # the simulations are not run for a loop the
            add({"not simulated": 1.0})                  # linear checks already reject
            return Check(sum(parts.values()), parts, math.inf)
        o = run(self.model, g, self.sc)
        add(self._sim_parts(o, True))
        if sum(parts.values()) > 0:
            add({"not simulated": 1.0})
            return Check(sum(parts.values()), parts, o.index)
        for cs in self.cases[1:]:
            add(self._sim_parts(run(cs.model, g, self.sc), False))
        return Check(sum(parts.values()), parts, o.index)

    def objective(self, x) -> float:
        ch = self.check(x)
        g = np.abs(np.asarray(x, float))
        if ch.violation == 0:
            if self.best is None or ch.index < self.best[0]:
                self.best = (ch.index, g)
            return ch.index
        if self.closest is None or ch.violation < self.closest[0].violation:
            self.closest = (ch, g)
        return INFEASIBLE * (1.0 + ch.violation)


def auto_R(sc: Scenario) -> float:
    """Bryson's rule (scaled, see the module docstring)."""
    return BRYSON_SCALE * sc.Q * (sc.largest_move() / sc.v_limit) ** 2


def tune(model: Model, sc: Scenario, x0=None, baseline: Controller | None = None,
         constraints: Constraints = Constraints()) -> Tuning:
    """Tune kp, ki, kd for ``model`` on scenario ``sc`` under ``constraints``.

    Parameters
    ----------
    model : Model
        A voltage-driven model (model.yaml or a diagnosis's extended model).
    sc : Scenario
        The moves, controller rate and profile, weights (``sc.R`` None: auto), limit, encoder.
    x0 : tuple of 3 floats, optional
        Initial gains; default the baseline controller's, else the SIMC design's only.
    baseline : Controller, optional
        The original controller, run on the same scenario for comparison.

    Returns
    -------
    Tuning

    Raises
    ------
    NoAnswerError
        When no gains the search evaluated meet every constraint (the message names the
        binding one and the margins the least infeasible gains reached).
    """
    if model.motor is None or model.load is None:
        raise InputError("tune-pid needs a voltage-driven model with a motor and a load block (model.yaml)")
    R = sc.R if sc.R is not None else auto_R(sc)
    r_rule = "given" if sc.R is not None else "auto: 0.01 Q (largest move / voltage limit)^2 (Bryson's rule scaled)"
    sc = replace(sc, R=R)
    c = constraints
    prob = Problem(model, sc, c)
    design = simc(model, prob.cases[0].linear, sc.d_filter,
                  (c.gain_margin_dB, c.phase_margin_deg, c.peak_sensitivity))
    # the start: the best of the initial gains, the SIMC design and a scan around it (a multi-start:
    # the constrained index has islands a simplex started at one point can miss)
    starts = [("SIMC reference design", tuple(design.gains))]
    if x0 is not None:
        starts.insert(0, ("original controller" if baseline is not None else "initial gains", tuple(x0)))
    starts += [("scan around the SIMC design", g) for g in _grid(design.gains)]
    name, s0 = min(starts, key=lambda st: prob.objective(st[1]))
    res = fminsearch(prob.objective, np.asarray(s0, float))
    nit, message = int(res.nit), str(res.message)
    if prob.best is None:
        ch, g = prob.closest
        raise NoAnswerError(_no_answer(prob, g, ch, sc))
    # the simplex ends on the boundary of the feasible set when a constraint binds: the answer is
    # the best feasible point it evaluated, polished by one restart from there (fminsearch's advice)
    res = fminsearch(prob.objective, prob.best[1])
    nit += int(res.nit)
    g = prob.best[1]
    gains = tuple(float(v) for v in g)
    resp = simulate(model, gains, sc)
    table = []
    for cs in prob.cases:
        r = resp if cs.model is model else simulate(cs.model, gains, sc)      # the first case is the model
        m = analyse(cs.linear, gains, sc.d_filter)
        holds = bool(r.stable and np.all(r.final_errors <= np.maximum(prob.reach, prob.tol)) and m.stable)
        table.append((cs.name, m, metrics(r), holds))
    dr = simulate(model, design.gains, sc)
    base = bl = None
    notes = []
    if not design.meets:
        notes.append(f"the SIMC reference design did not reach the margins (tau_c up to {design.tau_c:.3g} s)")
    if baseline is not None:
        bs = replace(sc, rate_hz=baseline.rate_hz, profile=baseline.profile or sc.profile)
        br = simulate(model, (baseline.kp, baseline.ki, baseline.kd), bs, ctrl=baseline)
        bl = linear_plant(model, 1.0 / baseline.rate_hz)
        bm = analyse(bl, (baseline.kp, baseline.ki, baseline.kd))
        base = (baseline, metrics(br), br, bm)
        if not bm.stable or any(_margin_parts(bm, c).values()):
            notes.append(f"the original controller misses the margins on the model: gain margin "
                         f"{bm.gain_margin_dB:.3g} dB, phase margin {bm.phase_margin_deg:.3g} deg, Ms "
                         f"{bm.peak_sensitivity:.3g}{'' if bm.stable else ', unstable as linearised'}")
    return Tuning(gains, float(R), metrics(resp), resp, prob.nfev, nit, message, c, table[0][1], design,
                  metrics(dr), dr, tuple(table), name, r_rule, prob.cases[0].linear, base, bl, tuple(notes))


SCAN = ((0.6, 0.8, 1.0, 1.25), (0.5, 1.0, 2.0, 3.0), (0.7, 1.0, 1.3))


def _grid(g0) -> list[tuple[float, float, float]]:
    """A coarse grid of gains around ``g0`` (factors SCAN on kp, ki, kd)."""
    return [(g0[0] * fp, g0[1] * fi, g0[2] * fd) for fp in SCAN[0] for fi in SCAN[1] for fd in SCAN[2]]


def _no_answer(prob: Problem, g, ch: Check, sc: Scenario) -> str:
    worst = max((k for k in ch.parts if k != "not simulated"), key=lambda k: ch.parts[k], default="?")
    m = analyse(prob.cases[0].linear, g, sc.d_filter)
    c = prob.c
    return (f"no PID gains meet the constraints at {sc.rate_hz:g} Hz: the binding constraint is the {worst} "
            f"(best gains kp {g[0]:.4g}, ki {g[1]:.4g}, kd {g[2]:.4g} reach gain margin {m.gain_margin_dB:.3g} dB "
            f"(>= {c.gain_margin_dB:g}), phase margin {m.phase_margin_deg:.3g} deg (>= {c.phase_margin_deg:g}), "
            f"Ms {m.peak_sensitivity:.3g} (<= {c.peak_sensitivity:g}){'' if m.stable else ', unstable'}); "
            f"relax the constraints in tune.yaml, raise the controller rate or reduce the dead time")
