"""``next-experiment``'s front door: the open-loop steps that most reduce the load parameters' worst
relative standard error within a budget of rig time.

Candidates are what a steering rig runs without its position loop (docs/recordings.md's
``open-loop-step``): a rest, a voltage V held for d seconds, a rest, -V for d, a rest, at the
set's log rate, for V from a sixth of the drive's limit to the limit and d from 0.25 to 2 s. A
candidate is kept only where the model says it moves the axis (more than 20 encoder counts) and
stays within the travel the set's own loaded experiments covered (a steering column has end
stops: the start is placed so that the whole move lies inside that span, 5 % from its ends). Square sweeps
(:func:`square_sweeps`: +-V half-waves rising from 1-2 Hz to 10-25 Hz over 2 or 4 s, an open-loop-step log the
fit restores level by level) join them on a voltage-driven rig, for compliance and a two-body resonance; the
travel cuts their low frequencies, and the criterion decides.

A rig whose loaded experiments are closed-loop logs gets closed-loop moves with its own controller instead
(:mod:`.moves`), and where a set with open-loop steps has a closed-loop log, its controller's moves and holds
join the slow ramps as candidates for a diagnosis's effects and ties (diagnose fits the logs; fit-load does not).

The prediction (:mod:`.fisher`): the covariance fit-load will report, s^2 (J'J)^-1, from the model's
sensitivities on the set's experiments and the chosen ones, with s^2 the residual level predicted
from the set's (white encoder noise plus the logged voltage's noise averaged over each held level,
which weighs more in a fast, long pulse). The choice is greedy
and stated: each step adds the candidate that most lowers the worst relative standard error
(std / |value|) of J, b and Tc per second of rig time, until the budget is spent or a step would
lower it by less than 1 %.

For the pairs of causes a diagnosis could not tell apart, slow ramps through zero speed (``loaded-breakaway``,
:mod:`.ramps`) join the steps as candidates on a voltage-driven rig (a ramp adds no information on J, b, Tc:
fit-load does not fit it).

A diagnosis's found effects (``planned``) join the criterion with the std diagnose reports for them
(:mod:`.effect_plan`; the ramps are then candidates for them too), and where a torque depends on the position
(a spring, gravity, cogging) each step is also placed at the middle and the high end of the travel.

An effort-driven rig (effort-log experiments, no motor block) gets effort pulses instead, up to the largest effort
its logs applied, predicted with fit-load's shooting windows and its errors in variables (the shots' rounded starts,
the logged effort's noise): docs/next-experiment.md.

Examples
--------
>>> from steerid.io.models import read_model
>>> from steerid.io.recordings import read_set
>>> plan = next_experiment(read_set("recordings/example"), read_model("configs/example-model.yaml"), 20.0)
>>> plan.used_s <= 20.0 and all(a <= b for a, b in zip(plan.std_after, plan.std_now))
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .. import effects
from ..core.idim import states
from ..core.load_data import SINGLE_SHOT, ExpData, LoadData, breakaway_data, noise_of, select
from ..core.plant import LOAD, FreeParameters, context, simulate_model
from ..core.recording import Recording, RecordingSet
from ..core.signal import level_starts
from ..errors import InputError, NoAnswerError
from ..models.params import Model
from ..models.reprs import short_repr
from .discriminate import pairs
from .fisher import eiv_cov, jacobians, level_terms, noise_terms, schur, set_terms, start_terms
from .greedy import PlanBase, check_budget, greedy
from .effect_plan import effect_terms
from .moves import moves
from .ramps import ramps
from ..load.fit import WINDOW_MAX_S, WINDOW_TAU, shooting_window

NAMES = ("J", "b", "Tc")
DEFAULT_BUDGET_S = 120.0
LEVELS = (1 / 6, 0.25, 0.4, 0.6, 0.8, 1.0)  # of the drive's voltage limit
HOLDS_S = (0.25, 0.5, 1.0, 2.0)
PULSE_RESTS_S = (0.2, 0.5, 0.5)  # rest before, between and after the two pulses
MIN_COUNTS = 20  # a candidate must move the axis at least this far
TRAVEL_MARGIN = 0.05
MIN_GAIN = 0.01  # a step that lowers the criterion by less is not taken
MAX_STEPS = 12
SWEEP_LEVELS = (0.25, 0.5, 1.0)  # square sweeps: of the drive's voltage limit
SWEEP_BANDS = ((1.0, 10.0), (2.0, 25.0))  # Hz, rising
SWEEP_S = (2.0, 4.0)
PLACES = (0.0, 0.5, 1.0)  # where in the travel a step runs, for a position-dependent torque


@dataclass(frozen=True, eq=False)
class ExperimentCandidate:
    """One open-loop step the rig could run.

    Attributes
    ----------
    voltage_V, hold_s, start_rad : float
        The pulse's level (volts; on an effort-driven rig the effort, N m or N) and length, and where the motor
        shaft starts (rad).
    sequence : tuple of (float, float)
        (voltage or effort, duration) pairs, as simulate's plan writes them.
    jtj : ndarray
        Its J'J on (J, b, Tc) (free initial speeds taken out), unscaled.
    levels : ndarray
        The pulls of its restored levels on (J, b, Tc) (columns sqrt(var) b, :func:`~.fisher.level_terms`).
    span_rad : float
        How far it moves the motor shaft, peak to peak, on the model.
    data : ExpData
        The candidate as the fit would see it (the model's response).
    purpose : str
        "parameters", or which two causes it separates.
    kind : str
        Its kind in simulate's plan: open-loop-step, effort-log, loaded-breakaway or closed-loop.
    ramp_V_per_s : float
        A loaded-breakaway ramp's rate (its sequence: the voltage it ends at, its length).
    effect_info : Info or None
        What it tells of the load and a diagnosis's found effects (:class:`.effect_plan.Info`).
    targets : tuple of (float, float)
        A closed-loop move's reference, [time_s, position_rad] pairs (its sequence: the amplitude, its length;
        ``voltage_V`` the amplitude in rad, ``hold_s`` each hold).
    controller : dict or None
        ... and the set's controller block it runs with.
    sweep : (float, float) or None
        A square sweep's band (Hz, rising; ``hold_s`` its length): an open-loop-step log of +-V half-waves.
    """

    voltage_V: float
    hold_s: float
    start_rad: float
    sequence: tuple[tuple[float, float], ...]
    jtj: np.ndarray
    levels: np.ndarray
    span_rad: float
    data: ExpData | None = None
    purpose: str = "parameters"
    kind: str = "open-loop-step"
    ramp_V_per_s: float = 0.0
    effect_info: object = None
    targets: tuple = ()
    controller: dict | None = None
    sweep: tuple | None = None

    @property
    def duration_s(self) -> float:
        """The candidate's length of rig time (s)."""
        return float(sum(d for _, d in self.sequence))


@dataclass(frozen=True, eq=False)
class NextPlan(PlanBase):
    """What :func:`next_experiment` proposes and predicts.

    Attributes
    ----------
    names : tuple of str
        The parameters ("J", "b", "Tc": the load on the steering side, SI).
    values : ndarray
        Their values in the model.
    std_now, std_after : ndarray
        The predicted standard errors from the set as it is and with the chosen experiments added.
    chosen : tuple of ExperimentCandidate
        In the order the greedy choice took them (a candidate may be chosen more than once: replicates).
    criterion_now, criterion_after : float
        The worst relative standard error, before and after.
    budget_s, used_s : float
        Rig time allowed and used.
    noise_rad : float
        The white encoder-side noise the prediction assumes (what the set's residual leaves beyond the
        voltage noise's share).
    noise_V : float
        The logged voltage's noise (the set's), whose average over each held level the fit takes as exact.
    rate_hz : float
        The log rate of the proposed experiments (the set's).
    travel_rad : tuple of float
        The span of motor-shaft positions the set's loaded experiments covered.
    rig : dict
        The set's rig facts, for the plan.
    floor_rad : float
        The residual RMS the model leaves on the set: the unit of a separation.
    pairs : tuple of Pair
        For a diagnosis with ties: each (cause, tie) with its separation now and after, or why it is not
        separable (:mod:`.discriminate`).
    notes : tuple of str
    effort : bool
        Whether the rig is effort-driven (the candidates are effort-log pulses, their levels in N m or N).
    effect_names, effect_values, effect_std_now, effect_std_after : tuple of str, ndarray
        A diagnosis's found effects' parameters (``effect.parameter``), their values and their stds as diagnose
        reports them, now and predicted after (:mod:`.effect_plan`); empty for a model.yaml.
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)

    noise_rad: float
    noise_V: float
    rate_hz: float
    travel_rad: tuple[float, float]
    rig: dict
    pairs: tuple = ()
    floor_rad: float = 0.0
    notes: tuple[str, ...] = ()
    effort: bool = False
    effect_names: tuple[str, ...] = ()
    effect_values: np.ndarray = field(default_factory=lambda: np.zeros(0))
    effect_std_now: np.ndarray = field(default_factory=lambda: np.zeros(0))
    effect_std_after: np.ndarray = field(default_factory=lambda: np.zeros(0))


def _worst(cov: np.ndarray, values: np.ndarray) -> float:
    return float(np.max(np.sqrt(np.maximum(np.diag(cov), 0.0)) / np.maximum(np.abs(values), 1e-300)))


@dataclass(frozen=True)
class _Now:
    """The set as it is: its information, its levels' pulls, the white noise level."""

    jtj: np.ndarray
    levels: np.ndarray
    sigma_y2: float

    def cov(self, chosen) -> np.ndarray:
        """The covariance with the ``chosen`` candidates added (errors in variables, :func:`~.fisher.eiv_cov`)."""
        jtj = self.jtj + sum((c.jtj for c in chosen), np.zeros_like(self.jtj))
        L = np.hstack([self.levels] + [c.levels for c in chosen])
        return eiv_cov(jtj, L, self.sigma_y2)


def _now(
    plant: FreeParameters,
    x: np.ndarray,
    fitted: tuple[ExpData, ...],
    q: float | None,
    window: float | None,
    sigmas: dict[str, float] | None = None,
) -> tuple[_Now, float, int, int]:
    """(the information, errors-in-variables pulls and white noise level of ``fitted``; its RSS; its residual count;
    its unknowns, free initial speeds included) over fit-load's shots (whole experiments, or windows of ``window``
    s). The pulls are fit-load's (steerid/load/levels.py): the restored levels, the shots' rounded starts, an effort
    log's input noise (at ``sigmas``, default each log's own)."""
    st = set_terms(plant, x, fitted, q, window)
    pulls, left = [st.pulls], st.left
    Si = np.linalg.pinv(st.jtj)
    if sigmas is None:
        sigmas = {d.id: noise_of(d.u) for d in fitted if d.effort}
    if sigmas and st.parts:
        white = np.diag(Si) * st.rss / max(st.n - st.p, 1)
        L_n, left_n = noise_terms(plant, x, fitted, q, window, sigmas, st.parts, white)
        pulls.append(L_n)
        left += left_n
    L = np.hstack(pulls)
    v_in = max(left - float(np.sum(L * (Si @ L))), 0.0)  # what the pulls leave beyond the parameters
    floor = (q * q / 12.0) if q else 0.0
    return _Now(st.jtj, L, max((st.rss - v_in) / max(st.n - st.p, 1), floor, 1e-30)), st.rss, st.n, st.p


def _as_logged(chosen, fitted: tuple[ExpData, ...], q: float | None) -> tuple[ExpData, ...]:
    """The chosen effort pulses as the rig will log them: the set's effort noise added (seeded), the position
    floored to the encoder's counts (what the IDIM-LS start of fit-load sees: its differentiated states)."""
    rng = np.random.default_rng(0)
    sig = float(np.median([noise_of(d.u) for d in fitted]))
    out = []
    for c in chosen:
        d = c.data
        y = np.floor(d.y / q + 1e-9) * q if q else d.y
        u = d.u + rng.normal(0.0, sig, d.u.shape)
        out.append(replace(d, y=y, u=u, st=states(d.t, y)))
    return tuple(out)


def _rewindowed(plant, x, data: LoadData, base: Model, q, window: float, chosen, notes: list):
    """The covariance after the ``chosen`` effort pulses, as fit-load will fit the set with them: its windows from
    the IDIM-LS start of that set (the start moves with the new logs, and with it the windows and the information),
    the residual level from the set's own residual and the new logs' as the rig will log them (the set's effort
    noise, the encoder's counts: an effort log's residual is the effort noise integrated over a window, which
    depends on the log)."""
    logged = _as_logged(chosen, data.fitted, q)
    after = shooting_window(replace(data, fitted=data.fitted + logged), base, q)
    if abs(after - window) > 0.02 * window:
        notes.append(
            f"fit-load's shooting windows move from {window:.3g} s to {after:.3g} s with the new logs (its "
            "IDIM-LS start moves): the prediction is made with the new windows"
        )
    return _now(plant, x, data.fitted + logged, q, after)[0].cov(())


def _synthetic(
    model: Model, seq, t: np.ndarray, start: float, eid: str, effort: bool = False
) -> tuple[ExpData, np.ndarray]:
    """The candidate as the fit would see it: the model's noise-free response, logged at ``t``, its command
    restored to the held levels (an effort log's effort is the fit's input as logged: no levels)."""
    starts = level_starts(t, [d for _, d in seq])  # (as simulate runs the plan)
    seg_u = np.array([v for v, _ in seq], float)
    th, _ = simulate_model(model, effort, starts, seg_u, t, start)
    u = seg_u[np.searchsorted(starts, t, side="right") - 1]
    if effort:
        col = "force" if model.axis == "linear" else "torque"
        rec = Recording(eid, "effort-log", Path(f"{eid}.csv"), {"time": t, "position": th, col: u})
        return ExpData(rec, t, th, u, True, states(t, th), False, 0.0, None), th
    cuts = np.unique(np.concatenate([[0], np.searchsorted(t, starts - 1e-12), [t.size]]))
    rec = Recording(eid, "open-loop-step", Path(f"{eid}.csv"), {"time": t, "position": th, "voltage": u})
    return ExpData(rec, t, th, u, False, states(t, th), False, 0.0, cuts), th


def _candidates(
    plant: FreeParameters,
    x: np.ndarray,
    model: Model,
    rate: float,
    vmax: float,
    travel: tuple[float, float],
    quantum: float | None,
    sigma_u: float,
    window: float | None = None,
    places: tuple[float, ...] = (0.0,),
) -> list[ExperimentCandidate]:
    """The open-loop steps (effort pulses) the rig can run: each level and hold of LEVELS and HOLDS_S, placed at
    each of ``places`` (0: its move's lowest point at the travel's lower margin, 1: its highest at the upper one),
    kept where it moves the axis MIN_COUNTS and stays inside the travel the set covered."""
    lo, hi = travel
    room = (hi - lo) * (1 - 2 * TRAVEL_MARGIN)
    effort = plant.effort
    inputs = []
    for frac in LEVELS:
        for hold in HOLDS_S:
            v = float(f"{frac * vmax:.3g}") if effort else round(frac * vmax, 2)
            inputs.append(
                (
                    v,
                    hold,
                    ((0.0, PULSE_RESTS_S[0]), (v, hold), (0.0, PULSE_RESTS_S[1]), (-v, hold), (0.0, PULSE_RESTS_S[2])),
                    None,
                )
            )
    if not effort:  # square sweeps (compliance, a two-body resonance)
        inputs += [(v, d, seq, band) for v, d, band, seq in square_sweeps(vmax, rate)]
    out = []
    for v, hold, seq, band in inputs:
        dur = sum(d for _, d in seq)
        t = np.arange(int(round(dur * rate)) + 1) / rate
        _, th = _synthetic(model, seq, t, 0.0, "probe", effort)
        span = float(np.ptp(th))
        if not np.all(np.isfinite(th)) or span > room or (quantum and span < MIN_COUNTS * quantum):
            continue
        first = lo + TRAVEL_MARGIN * (hi - lo) - float(np.min(th))
        last = hi - TRAVEL_MARGIN * (hi - lo) - float(np.max(th))
        # (one place where the room left is a tenth of the travel or less: the places would hardly differ)
        starts = sorted({first + f * (last - first) for f in places} if last - first > 0.1 * (hi - lo) else {first})
        for start in starts:
            c = _candidate(plant, x, model, seq, t, start, v, hold, quantum, sigma_u, window, travel)
            if c is not None:
                out.append(replace(c, sweep=band) if band is not None else c)
    return out


def square_sweeps(vmax: float, rate: float) -> list[tuple[float, float, tuple[float, float], tuple]]:
    """Square sweeps an open-loop rig runs as an open-loop-step log: (level V, length s, (f_lo, f_hi) Hz, the
    sequence), +-V half-waves whose frequency rises geometrically from f_lo to f_hi over the length, an even count
    (as far one way as the other), each a whole number of log samples, between rests.

    Examples
    --------
    >>> v, d, band, seq = square_sweeps(24.0, 200.0)[0]
    >>> v, d, band, seq[0], seq[1], seq[-1]
    (6.0, 2.0, (1.0, 10.0), (0.0, 0.2), (6.0, 0.5), (0.0, 0.5))
    """
    out = []
    for frac in SWEEP_LEVELS:
        v = round(frac * vmax, 2)
        for f_lo, f_hi in SWEEP_BANDS:
            for length in SWEEP_S:
                halves, t, sign = [], 0.0, 1.0
                while t < length or len(halves) % 2:
                    f = f_lo * (f_hi / f_lo) ** min(t / length, 1.0)
                    h = max(round(rate / (2 * f)), 1) / rate
                    halves.append((sign * v, h))
                    sign, t = -sign, t + h
                out.append((v, length, (f_lo, f_hi), ((0.0, PULSE_RESTS_S[0]), *halves, (0.0, PULSE_RESTS_S[2]))))
    return out


def _candidate(
    plant: FreeParameters,
    x: np.ndarray,
    model: Model,
    seq,
    t: np.ndarray,
    start: float,
    v: float,
    hold: float,
    quantum: float | None,
    sigma_u: float,
    window: float | None,
    travel: tuple[float, float],
) -> ExperimentCandidate | None:
    """One step (effort pulse) from ``start``, with its information and pulls; None where the model's move from
    there leaves the travel (a position-dependent torque moves it otherwise than from the probe's place)."""
    effort = plant.effort
    d, _ = _synthetic(model, seq, t, start, f"candidate-{v:g}{'E' if effort else 'V'}-{hold:g}s-at-{start:.4g}", effort)
    if not (np.all(np.isfinite(d.y)) and travel[0] <= d.y.min() and d.y.max() <= travel[1]):
        return None
    jtj, L = _information(plant, x, d, quantum, sigma_u, window)
    return ExperimentCandidate(
        v, hold, start, seq, jtj, L, float(np.ptp(d.y)), d, kind="effort-log" if effort else "open-loop-step"
    )


def _information(
    plant: FreeParameters, x: np.ndarray, d: ExpData, quantum: float | None, sigma_u: float, window: float | None
) -> tuple[np.ndarray, np.ndarray]:
    """(J'J with the free initial speeds taken out, the errors in variables' pulls) of one candidate as fit-load
    fits it: its restored levels, its shots' rounded starts and, for an effort log, its logged effort's noise."""
    _, Jx, Jz = jacobians(plant, x, (d,), quantum, window)
    jtj = schur(Jx.T @ Jx, Jx.T @ Jz, Jz.T @ Jz)
    L = np.hstack(
        [level_terms(plant, x, d, quantum, sigma_u, Jx, Jz)[0], start_terms(d, quantum, window, Jx, Jz)[0]]
        + ([noise_terms(plant, x, (d,), quantum, window, {d.id: sigma_u}, [(Jx, Jz)], None)[0]] if plant.effort else [])
    )
    return jtj, L


def _move_candidates(
    plant: FreeParameters,
    x: np.ndarray,
    model: Model,
    ctrl: Recording,
    rate: float,
    vmax: float,
    travel: tuple[float, float],
    quantum: float | None,
    window: float | None,
    informative: bool = True,
) -> list[ExperimentCandidate]:
    """The closed-loop moves of :func:`.moves.moves` with the set's controller (``ctrl``: a closed-loop log of the
    set), each with its information in fit-load's windows (``informative``: fit-load fits the closed-loop logs;
    else none, as for a ramp: fit-load fits the set's open-loop steps and keeps the logs for validation)."""
    out = []
    k = len(plant.names)
    for amp, hold, start, tg, d in moves(model, ctrl.controller, rate, vmax, travel, TRAVEL_MARGIN, quantum):
        jtj, L = (
            _information(plant, x, d, quantum, 0.0, window) if informative else (np.zeros((k, k)), np.zeros((k, 0)))
        )
        out.append(
            ExperimentCandidate(
                amp,
                hold,
                start,
                ((amp, float(d.t[-1])),),
                jtj,
                L,
                float(np.ptp(d.y)),
                d,
                kind="closed-loop",
                targets=tg,
                controller=dict(ctrl.keys.get("controller", {})),
            )
        )
    return out


def _ramp_candidates(
    model: Model, rate: float, vmax: float, travel: tuple[float, float], quantum: float | None, n_params: int
) -> list[ExperimentCandidate]:
    """The slow ramps of :func:`.ramps.ramps` as candidates (zero information on the load parameters)."""
    out = []
    for r, start, dur, d in ramps(model, rate, vmax, travel, TRAVEL_MARGIN, quantum):
        v_end = float(np.clip(r * dur, -vmax, vmax))
        out.append(
            ExperimentCandidate(
                v_end,
                dur,
                start,
                ((v_end, dur),),
                np.zeros((n_params, n_params)),
                np.zeros((n_params, 0)),
                float(np.ptp(d.y)),
                d,
                kind="loaded-breakaway",
                ramp_V_per_s=r,
            )
        )
    return out


def next_experiment(
    rset: RecordingSet,
    model: Model,
    budget_s: float = DEFAULT_BUDGET_S,
    competing: tuple[str, dict[str, dict]] | None = None,
    planned: tuple[str, ...] = (),
) -> NextPlan:
    """Propose the experiments to record next on ``rset``'s rig for ``model``'s load parameters: open-loop steps,
    square sweeps and slow ramps on a voltage-driven rig, effort pulses on an effort-driven one, closed-loop moves
    where the set's loaded experiments are closed-loop logs.

    In named stages: the information the set holds now (:func:`_information_now`), the candidates the rig could run
    (:func:`_candidate_pool`), a diagnosis's found effects and what diagnose fits beyond fit-load
    (:func:`_found_effects`), the experiments that separate tied causes (:func:`_separating`), the greedy choice
    per second of rig time on the worst relative standard error (:func:`.greedy.greedy`), and the plan with its
    predictions (:func:`_plan`).

    Parameters
    ----------
    rset : RecordingSet
        The set the model was fitted to (its loaded experiments give the information now, the noise
        and the travel).
    model : Model
        A voltage-driven model with a load block (model.yaml from fit-load, or diagnosis.yaml: its
        effects are held at their values).
    budget_s : float
        Rig time for the new experiments, seconds (> 0).
    competing : (str, dict), optional
        A diagnosis's cause and its ties (name -> fitted effect parameters): the step that separates each
        pair best is proposed first, or the pair is said not separable.
    planned : tuple of str, optional
        The effects a diagnosis found (``diagnosis.effects``), carried by ``model``: their parameters join the
        criterion with the std diagnose reports (:mod:`.effect_plan`; on a voltage-driven rig, with slow ramps
        among the candidates).

    Returns
    -------
    NextPlan

    Raises
    ------
    InputError
        ``budget_s`` not a positive number; a model without a load block.
    NoAnswerError
        No candidate fits the rig's travel; the set's experiments do not determine the parameters.
    """
    budget_s = check_budget(budget_s)
    rig = _information_now(rset, model)
    notes: list[str] = []
    pool = _candidate_pool(rig, rset, competing, notes)
    et, extra = _found_effects(rig, rset, planned, competing, pool)
    cands = pool.cands
    if et is not None:  # (every candidate, and so every one chosen, then carries what it tells of them)
        cands = [replace(c, effect_info=et.of(c.data, rig.q)) for c in cands + extra]
        extra = []
    chosen, used, found = _separating(rig, competing, cands + extra, budget_s, notes)

    def criterion(ch) -> float:
        load = _worst(rig.now.cov(ch), rig.x)
        if et is None:
            return load
        return max(load, et.worst([c.effect_info for c in ch]))

    chosen, used, _ = greedy(cands, criterion, lambda c: c.duration_s, budget_s, chosen, used, MAX_STEPS, MIN_GAIN)
    if not chosen:
        notes.append("no candidate within the budget lowers the worst relative standard error by 1 % or more")
    return _plan(rig, rset, et, chosen, used, found, budget_s, notes)


@dataclass(frozen=True, eq=False)
class _Rig:
    """What the set tells now, the first stage of :func:`next_experiment`: the data as fit-load fits them, the plant
    on the load terms planned (``names`` at ``x``), the information now (``now``, its covariance ``cov_now``), the
    residual floor, the noise of the logged input, the travel and rate the new experiments keep."""

    data: LoadData
    effort: bool
    q: float | None
    base: Model
    names: tuple[str, ...]
    plant: FreeParameters
    x: np.ndarray
    window: float | None
    now: object
    floor: float
    sigma_u: float
    cov_now: np.ndarray
    travel: tuple[float, float]
    rate: float
    diagnose_window: float | None  # diagnose's shooting windows (WINDOW_TAU time constants, at most WINDOW_MAX_S)


def _information_now(rset: RecordingSet, model: Model) -> _Rig:
    """Stage 1: the set's loaded experiments as fit-load fits them, and the information they hold on the load."""
    if model.load is None:
        raise InputError(
            "next-experiment needs a model with a load block (model.yaml from fit-load or "
            "diagnosis.yaml), not a motor file alone"
        )
    data = select(rset, model if model.motor is not None else None)
    effort = data.effort
    if model.motor is None and not effort:
        raise InputError(
            f"{rset.manifest}: the model has no motor block (an effort-driven rig's) but the set's loaded "
            "experiments are voltage-driven: give the model fit-load made of this set"
        )
    q = rset.rig.position_quantum if not rset.rig.linear else None
    base = replace(model, gear_ratio=data.gear_ratio)
    # an effect that takes over the viscous or the Coulomb friction (asymmetric-viscous, stribeck, ...) leaves that
    # load term at zero: its std is the effect's, not planned here
    names = effects.load_terms([e.name for e in base.extensions])
    plant = FreeParameters(base, effort, [(LOAD, k) for k in names], context(base, effort))
    x = plant.x_of(base)
    # fit-load fits effort logs and closed-loop logs in shooting windows (docs/fit-load.md): the very same shots here
    windowed = any(d.kind not in SINGLE_SHOT for d in data.fitted)
    window = shooting_window(data, replace(base, load=None), q) if windowed else None
    if np.any(x <= 0):
        zeros = ", ".join(f"{k} {v:g}" for k, v in zip(names, x))
        raise NoAnswerError(
            f"the model's load has a zero parameter ({zeros}): its relative standard error is not defined"
        )
    now, rss, n, _ = _now(plant, x, data.fitted, q, window)
    if np.linalg.matrix_rank(now.jtj) < len(names):
        raise NoAnswerError(
            "the set's loaded experiments do not determine J, b and Tc together (the information "
            "matrix is singular): fit-load could not have fitted them"
        )
    sig_u = [d.u_sigma for d in data.fitted if d.u_cuts is not None and d.u_sigma > 0]
    sigma_u = float(np.median(sig_u)) if sig_u else 0.0
    if effort:  # (an effort log's noise: the set's, the new logs will carry it)
        sigma_u = float(np.median([noise_of(d.u) for d in data.fitted]))
    ys = np.concatenate([d.y for d in data.fitted])
    return _Rig(
        data=data,
        effort=effort,
        q=q,
        base=base,
        names=tuple(names),
        plant=plant,
        x=x,
        window=window,
        now=now,
        floor=math.sqrt(rss / max(n, 1)),
        sigma_u=sigma_u,
        cov_now=now.cov(()),
        travel=(float(np.min(ys)), float(np.max(ys))),
        rate=float(np.median([1.0 / (d.t[1] - d.t[0]) for d in data.fitted])),
        diagnose_window=None if effort else min(WINDOW_TAU * plant.tau(x), WINDOW_MAX_S),
    )


@dataclass(frozen=True, eq=False)
class _Pool:
    """Stage 2's answer: the candidates fit-load's parameters are planned from, the largest input they apply, and
    whether they are closed-loop moves (a rig whose loaded experiments are closed-loop logs)."""

    cands: list
    vmax: float
    closed: bool


def _candidate_pool(rig: _Rig, rset: RecordingSet, competing, notes: list[str]) -> _Pool:
    """Stage 2: the experiments the rig could run that fit the travel the set covered (steps or effort pulses, placed
    through the travel where a torque depends on the position; closed-loop moves on a closed-loop rig)."""
    data, effort, travel, base, q = rig.data, rig.effort, rig.travel, rig.base, rig.q
    if effort:  # no effort limit among the rig's facts: the largest the set's own logs applied (99.5th pct)
        vmax = float(np.percentile(np.abs(np.concatenate([d.u for d in data.fitted])), 99.5))
        notes.append(
            f"effort-driven rig: pulses up to the largest effort the set applied ({vmax:.4g}), the limit a "
            "recording has shown the drive gives"
        )
    else:
        vmax = rset.rig.voltage_limit_V or float(np.max(np.abs(np.concatenate([d.u for d in data.fitted]))))
    # where in the travel a step runs matters only where a torque depends on the position (a spring, gravity,
    # cogging: the model's, or a rival cause's): there the steps are placed at its low end, middle and high end
    rivals = (competing[0], *competing[1]) if competing is not None else ()
    positional = any(
        effects.get(n).positional for n in (*(e.name for e in base.extensions), *rivals) if n in effects.known()
    )
    # a rig whose loaded experiments are closed-loop logs runs closed-loop moves (an open-loop step in the set would
    # make fit-load fit it instead of the logs: :mod:`.moves`)
    closed = not effort and all(d.kind == "closed-loop" for d in data.fitted)
    if closed:
        cands = _move_candidates(rig.plant, rig.x, base, data.fitted[0].rec, rig.rate, vmax, travel, q, rig.window)
        notes.append(
            "the set's loaded experiments are closed-loop logs: closed-loop moves with the set's controller "
            f"({data.fitted[0].id}'s) are proposed, fitted as fit-load fits the logs (their logged voltage, "
            "in its shooting windows); an open-loop step would make fit-load fit the steps instead"
        )
    else:
        places = PLACES if positional else (0.0,)
        cands = _candidates(rig.plant, rig.x, base, rig.rate, vmax, travel, q, rig.sigma_u, rig.window, places)
    if not cands:
        what = "effort pulse" if effort else ("closed-loop move" if closed else "open-loop step")
        raise NoAnswerError(
            f"no {what} fits the travel the set covered ({travel[0]:.4g} to {travel[1]:.4g} rad "
            "at the motor) and moves the axis: record the set's own experiments again"
        )
    return _Pool(cands, vmax, closed)


def _found_effects(rig: _Rig, rset: RecordingSet, planned, competing, pool: _Pool):
    """Stage 3: a diagnosis's found effects as diagnose fits them (the steps, the break-away ramps and the closed-loop
    logs, these in diagnose's windows: WINDOW_TAU time constants of the model, at most WINDOW_MAX_S), and the
    candidates diagnose fits beyond fit-load's (slow ramps, closed-loop moves beside steps); (their terms or None,
    those extra candidates)."""
    data, effort, q = rig.data, rig.effort, rig.q
    seen = data.fitted + data.validation
    et = (
        effect_terms(rig.base, planned, seen + breakaway_data(rset, data), q, rig.sigma_u, rig.diagnose_window)
        if planned and not effort
        else None
    )
    tied = competing is not None and bool(competing[1])
    extra = []
    if not effort and not pool.closed and (et is not None or tied):  # (a closed-loop rig: its moves are the steps)
        extra = _ramp_candidates(rig.base, rig.rate, pool.vmax, rig.travel, q, len(rig.names))
        ctrl = next((d.rec for d in data.validation if d.rec.controller is not None), None)
        if ctrl is not None:
            extra += _move_candidates(
                rig.plant, rig.x, rig.base, ctrl, rig.rate, pool.vmax, rig.travel, q, None, informative=False
            )
    return et, extra


def _separating(rig: _Rig, competing, pool: list, budget_s: float, notes: list[str]):
    """Stage 4, for a diagnosis with ties: the experiment of ``pool`` that separates each pair of causes best, taken
    first while the budget allows (:mod:`.discriminate`); (chosen, rig time used, the pairs)."""
    chosen: list[ExperimentCandidate] = []
    used = 0.0
    if competing is None or not competing[1]:
        return chosen, used, ()
    # the pairs' pool: the steps and, on a voltage-driven rig, slow ramps through zero speed at places in the
    # travel (the static torque there, :mod:`.ramps`) and, with a closed-loop log's controller, closed-loop
    # moves and holds (:mod:`.moves`): no information for fit-load's parameters where it fits the steps
    seen = rig.data.fitted + rig.data.validation
    pool_data = [c.data for c in pool]
    found = tuple(pairs(rig.base, competing[0], competing[1], seen, pool_data, rig.q, rig.floor, rig.diagnose_window))
    for pr in found:
        if pr.separable and used + pool[pr.best].duration_s <= budget_s + 1e-9:
            chosen.append(replace(pool[pr.best], purpose=f"separates {pr.causes[0]} from {pr.causes[1]}"))
            used += pool[pr.best].duration_s
        elif pr.separable:
            notes.append(f"the step that separates {pr.causes[0]} from {pr.causes[1]} does not fit the budget")
    return chosen, used, found


def _plan(rig: _Rig, rset: RecordingSet, et, chosen, used: float, found, budget_s: float, notes):
    """Stage 6: the plan with the standard errors now and after the chosen experiments (an effort rig's refitted in
    fit-load's windows with them), the rig facts the plan carries."""
    x = rig.x
    cov_after = rig.now.cov(chosen)
    if rig.effort and chosen:
        cov_after = _rewindowed(rig.plant, x, rig.data, replace(rig.base, load=None), rig.q, rig.window, chosen, notes)
    facts = {
        k: v
        for k, v in (
            ("encoder_counts_per_rev", rset.rig.encoder_counts_per_rev),
            ("voltage_limit_V", rset.rig.voltage_limit_V),
            ("gear_ratio", rig.data.gear_ratio),
            ("motor_resistance_ohm", rset.rig.motor_resistance_ohm),
        )
        if v is not None
    }
    if rset.rig.linear:
        facts["axis"] = "linear"
    crit_now, crit_after = _worst(rig.cov_now, x), _worst(cov_after, x)
    eff = {}
    if et is not None:
        added = [c.effect_info for c in chosen]
        crit_now, crit_after = max(crit_now, et.worst()), max(crit_after, et.worst(added))
        eff = {
            "effect_names": tuple(et.names),
            "effect_values": et.x[et.rows],
            "effect_std_now": et.std(),
            "effect_std_after": et.std(added),
        }
    return NextPlan(
        names=rig.names,
        values=x,
        std_now=np.sqrt(np.diag(rig.cov_now)),
        std_after=np.sqrt(np.maximum(np.diag(cov_after), 0.0)),
        chosen=tuple(chosen),
        criterion_now=crit_now,
        criterion_after=crit_after,
        budget_s=float(budget_s),
        used_s=used,
        noise_rad=math.sqrt(rig.now.sigma_y2),
        noise_V=rig.sigma_u,
        rate_hz=rig.rate,
        travel_rad=rig.travel,
        rig=facts,
        pairs=found,
        floor_rad=rig.floor,
        notes=tuple(notes),
        effort=rig.effort,
        **eff,
    )
