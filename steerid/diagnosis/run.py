"""``diagnose``: what the simulation gets wrong, the physical cause, the extended model, the gain, the verdict.

The stages, each a function of :mod:`.search` or of this module:

1. **the data and the floors** (:func:`_setup`): every loaded experiment as evidence, the signal the verdict
   judges (speed where the steps' positions ramp, position otherwise), the sensor's floor and the replicates'
   repeatability on it;
2. **inherited extensions** (:func:`steerid.diagnosis.inherited.drop_inherited`): what the input model carried,
   tried away and dropped where the data prefer;
3. **rounds** (:func:`steerid.diagnosis.search._round`): the registry's effects fitted over the model so far, the
   best held out, a cause named by the rules (at most ``max_effects``);
4. **when no single effect explains enough**: cogging at the period the speed ripple hints at, then pairs;
5. **the verdict** (:func:`_verdict`): the final model's free runs (or k-step predictions where the free run is no
   judge) and held-out error against the floors by the one adequacy rule (:mod:`steerid.core.adequacy`):
   adequate (``none`` or the cause), partly explained (the best partial explanation, what remains and where),
   or unexplained.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from .. import effects
from ..core.adequacy import Fitted, assess, held_motor_models, judged_runs, motor_sensitivity, runs_like, signal_of
from ..core.cluster import dask_executor
from ..core.floors import shot_floor
from ..core.freerun import judged_signal
from ..core.load_data import CHAIN_WINDOWS, ExpData, breakaway_data, per_experiment, select
from ..core.oe import OEFit, predict
from ..core.plant import LOAD, FreeParameters, context
from ..core.recording import RecordingSet
from ..core.repeat import groups, reaches, repeatability
from ..core.threads import tasks
from ..errors import InputError, NoAnswerError
from ..load.fit import NAMES, WINDOW_MAX_S, WINDOW_TAU, idim_fit
from ..effects.discovered import equation
from ..models.params import Extension, Model
from .inherited import drop_inherited
from .library import MIN_GAIN, Shaped, selections
from .linear_start import widened
from .result import UNEXPLAINED_NOISE, BeforeAfterTrace, Candidate, Diagnosis, Found, HeldOut, Round
from .search import (
    MAX_NFEV,
    MIN_EXPLAINED_ALL,
    MIN_IMPROVEMENT_PCT,
    MIN_REMOVED_NOISE,
    Restart,
    _bic,
    _explained,
    _late_cogging,
    _n_params,
    _own,
    _pairs,
    _quiet,
    _round,
    _Search,
    _sse,
    _Structure,
    _with_eiv,
)


def diagnose(
    rset: RecordingSet,
    model: Model,
    holdout: tuple[str, ...] = (),
    max_effects: int = 2,
    progress: Callable[[str], None] | None = None,
    scheduler: str | None = None,
    motor_std: dict | None = None,
) -> Diagnosis:
    """Diagnose ``model`` on the loaded experiments of ``rset`` (module docstring); with ``scheduler`` (a Dask
    scheduler's address) the candidate fits run on that cluster. ``motor_std``: the motor constants' standard
    errors (the motor file's), whose share the verdict's free-run floors include."""
    if scheduler:
        ex, close, where = dask_executor(scheduler)
        (progress or _quiet)(f"candidate fits on the {where}")
        try:
            return _diagnose(rset, model, holdout, max_effects, progress, ex, motor_std)
        finally:
            close()
    return _diagnose(rset, model, holdout, max_effects, progress, None, motor_std)


@dataclass
class _Stage:
    """What the search has so far: the effects named, the model with them, its held-out errors and its fit."""

    found: list
    model: Model
    cv: object
    fit: tuple  # (structure, OEFit)


def _setup(
    rset: RecordingSet,
    model: Model,
    holdout: tuple[str, ...],
    progress,
    remote,
    window: float | None = None,
    chain: int = CHAIN_WINDOWS,
):
    """(the search over ``rset``'s loaded experiments, the model on the rig's axis, the experiments a free run
    judges, the notes, the sensor floor and the repeatability on the judged signal); ``window``: the shooting
    windows' length where the model's time constant does not set it (a horizon over which noise alone does not
    decide a prediction: an unstable equilibrium), ``chain`` the windows over which their states run on."""
    if model.load is None:
        raise InputError("the model has no load block: run fit-load first (diagnose needs model.yaml)")
    loaded_data = select(rset, model if model.motor is not None else None)
    known = [d.id for d in loaded_data.fitted + loaded_data.validation] + [r.id for r in loaded_data.breakaways]
    for h in holdout:
        if h not in known:
            raise InputError(
                f"{rset.manifest}: --holdout {h!r}: not one of the loaded experiments ({', '.join(known)})"
            )
    if loaded_data.effort and model.motor is not None:
        model = replace(model, motor=None)  # an effort rig's load terms are the totals
    model = replace(model, gear_ratio=loaded_data.gear_ratio, axis=rset.rig.axis)
    # every experiment is evidence: the loaded break-away ramps show static friction that steps hide, the
    # closed-loop logs (their logged voltage, in windows) the small moves and reversals around a target
    data = loaded_data.fitted + loaded_data.validation + breakaway_data(rset, loaded_data)
    u_max = max(float(np.max(np.abs(d.u))) for d in data)
    w_max = max(float(np.max(np.abs(d.st.speed))) for d in data)
    ctx = context(
        model,
        loaded_data.effort,
        u_max=u_max,
        w_max=w_max,
        pos_min=min(float(d.y.min()) for d in data),
        pos_max=max(float(d.y.max()) for d in data),
        dt=float(data[0].t[1] - data[0].t[0]),
        session_s=max(d.session_s + float(d.t[-1]) for d in data),
    )
    q = rset.rig.position_quantum if not rset.rig.linear else None
    base_plant = FreeParameters(model, loaded_data.effort, [(LOAD, k) for k in NAMES], ctx)
    if window is None:
        window = min(WINDOW_TAU * base_plant.tau(base_plant.x_of(model)), WINDOW_MAX_S)
    # the break-away ramps are evidence for the fits, not experiments a free run judges
    judged = loaded_data.fitted + loaded_data.validation
    signal = signal_of(judged, rset.rig.linear)
    search = _Search(data, model, loaded_data.effort, ctx, window, q, holdout, progress, signal, chain)
    search.remote = remote
    search.idim_x = _idim_start(base_plant, loaded_data.fitted, model)
    search.idim_data = widened(data)  # the states every structure's inverse-dynamics start uses
    st0 = _Structure(model, loaded_data.effort, ctx, ())
    sensor = shot_floor(
        st0.plant,
        st0.plant.x_of(model),
        data,
        search.packed,
        window,
        q,
        effort_noise=True,
        chain=chain,
        speed=signal == "speed",
    ).of(signal)
    rep = repeatability(data, search.shots, signal, tau=base_plant.tau(base_plant.x_of(model)))
    # the rules judge against the larger of the sensor noise and the rig's repeatability
    search.noise = max(sensor, rep.floor)
    return search, model, judged, list(loaded_data.notes), sensor, rep


def _diagnose(
    rset: RecordingSet,
    model: Model,
    holdout: tuple[str, ...],
    max_effects: int,
    progress: Callable[[str], None] | None,
    remote,
    motor_std: dict | None = None,
) -> Diagnosis:
    progress = progress or _quiet
    given = model
    search, model, judged, notes, sensor, rep = _setup(rset, model, holdout, progress, remote)
    given = replace(given, gear_ratio=model.gear_ratio, axis=model.axis, motor=model.motor)
    setup_model = model
    model, dropped = drop_inherited(search, model)

    def check(cands, fits, base) -> None:
        """After the first round's candidate fits: a candidate with an unstable equilibrium (predictions over the
        windows' stretches decided by noise, where a wrong stable structure would win) sends the search back to
        windows no longer than its k-step horizon, each from its own fitted speed (a k-step prediction's restart)."""
        horizon = _unstable_horizon(search, cands, fits, base, judged)
        stretch = search.window * search.chain if search.window is not None else math.inf
        if horizon is not None and horizon[1] < 0.8 * stretch:
            name, h = horizon
            raise Restart(name, min(h, search.window) if search.window is not None else h, stretch)

    search.after_fits = check
    early: dict = {}  # the library search started beside the later rounds, by the first round's base fit

    def speculate(s: _Search, first_base, ratio: float, win) -> None:
        """Where the first round leaves the data well beyond the floor (the base, and its winner if any), the later
        rounds will most likely not be adequate and the search beyond the registry will be wanted: it needs only the
        first round's base, so it starts now, beside them, on a copy of the search as it stands (progress lines
        kept for when its answer is taken)."""
        floor = UNEXPLAINED_NOISE * s.noise
        if first_base[2].rms > floor and (win is None or win[1].rms > floor):
            lines: list[str] = []
            quiet = copy.copy(s)
            quiet.progress = lines.append
            carried = tuple(e.name for e in model.extensions)
            early[id(first_base[1])] = (tasks().submit(_library, quiet, first_base, ratio, carried), lines)

    try:
        out = _rounds(search, model, max_effects, notes, speculate)
    except Restart as why:
        name, h, stretch = why.args
        notes.append(
            f"{name} has an unstable equilibrium here (noise alone decides where its free run goes): the "
            f"search runs on windows of {h:g} s, each from its own speed (its k-step horizon), instead of "
            f"stretches of {stretch:.3g} s"
        )
        progress(notes[-1])
        search, model, judged, notes2, sensor, rep = _setup(rset, setup_model, holdout, progress, remote, h, 1)
        notes += [n for n in notes2 if n not in notes]
        model, dropped = drop_inherited(search, model)
        out = _rounds(search, model, max_effects, notes, speculate)
    stage, first_base, rounds, ratio = out
    noise = search.noise
    base_st, base_fit, base_cv = first_base
    carried = tuple(e.name for e in model.extensions)
    partial: list[_Stage] = []
    judged_as: dict = {}  # each stage's judgement by its fit (the verdict reuses the last one)

    def judge(st: _Stage) -> _Judged:
        key = id(st.fit[1])
        if key not in judged_as:
            judged_as[key] = _judge_stage(search, st, first_base, judged, rep, motor_std)
        return judged_as[key]

    def story(st: _Stage) -> _Stage:
        """Part of the story is not yet the cause: effects that remove only some of the error, or that leave the
        held-out error within the floor but the free runs below what the rig allows, are kept aside as a partial
        explanation while the search goes on (cogging at a hinted period, pairs)."""
        if not st.found:
            return st
        share = _explained(base_cv.rms, st.cv.rms, noise)
        names = " + ".join(n for n, _ in st.found)
        if share < MIN_EXPLAINED_ALL and st.cv.rms > UNEXPLAINED_NOISE * noise:
            notes.append(
                f"{names} would remove {100 * share:.0f} % of the held-out squared error above the floor and "
                f"leave {st.cv.rms / noise:.0f} floors (a cause explains at least "
                f"{100 * MIN_EXPLAINED_ALL:.0f} % or leaves only noise): kept as a partial explanation while "
                "the search goes on"
            )
        elif st.cv.rms <= UNEXPLAINED_NOISE * noise and not judge(st).adequacy.adequate:
            notes.append(
                f"{names}: held out within the floor, but the free runs are not at what the rig allows: kept "
                "as a partial explanation while the search goes on"
            )
        else:
            return st
        partial.append(st)
        return _Stage([], model, base_cv, (base_st, base_fit))

    stage = story(stage)
    # (the base as the answer: adequate, or the search goes on)
    base_fails = base_cv.rms > UNEXPLAINED_NOISE * noise or (not stage.found and not judge(stage).adequacy.adequate)
    if not stage.found and base_fails:
        # nothing explains it: the effect whose residual structure a log can hide is tried at its hinted period
        rounds[0], late = _late_cogging(search, rounds[0], first_base, ratio, carried)
        if late is not None:
            (st, f), cv = late
            m = st.plant.model(f.result.x)
            stage = story(_Stage([Found("cogging", dict(m.extension("cogging").parameters))], m, cv, (st, f)))
    pair_cands: tuple[Candidate, ...] = ()
    if not stage.found and max_effects >= 2 and base_fails:
        # no single effect explains it: two at once may (friction per direction in both its parts)
        first = rounds[0]
        pair_cands, pfit, pcv = _pairs(search, first, search.first_fits, first_base, ratio, carried)
        if pfit is not None:
            st, f = pfit
            pair_model = st.plant.model(f.result.x)
            single = {c.name: c for c in first.candidates}
            names = sorted(
                [e.name for e in st.effects if e.name not in carried],
                key=lambda e: (-(single[e].improvement_pct or -math.inf), single[e].delta_bic),
            )
            stage = story(
                _Stage([Found(e, dict(pair_model.extension(e).parameters)) for e in names], pair_model, pcv, (st, f))
            )
    if base_fails and not (stage.found and judge(stage).adequacy.adequate):
        # no registry effect, alone or paired, is adequate: a term beyond the registry, found in the data, may be
        started = early.pop(id(first_base[1]), None)
        stage = _beyond(search, stage, partial, first_base, rounds, pair_cands, ratio, carried, notes, story, started)
    for job, _ in early.values():  # (started and not wanted: cancelled where it has not begun)
        job.cancel()
    if partial and not (stage.found and judge(stage).adequacy.adequate):
        # (a later answer, adequate or not, replaces an earlier partial one only where it beats it by a cause's rules)
        stage = _best_partial(partial + ([stage] if stage.found else []), noise)
        if stage in partial:
            notes.append(f"{' + '.join(n for n, _ in stage.found)}: the best partial explanation found")
    return _verdict(
        search, rset, given, model, stage, first_base, rounds, pair_cands, judged, notes, rep, dropped, judge(stage)
    )


def _shaped(stage: _Stage):
    """The discovered extension's shape a stage's structure fitted (None without one)."""
    return next((e for e in stage.fit[0].effects if isinstance(e, Shaped)), None) if stage.fit else None


def _library(search: _Search, first_base, ratio: float, carried: tuple[str, ...]):
    """The library search over the base model (diagnosis/library.py): (its candidate, stage) or None, with the
    notes' line of what it found."""
    base_st, base_fit, base_cv = first_base
    if any(effects.get(n).needs_two_body for n in carried):
        return None, "no library term beside a two-body effect (a discovered term is simulated on a rigid chain)"
    sel, per_power = selections(base_st.plant, search.idim_data)
    if sel is None:
        return None, (
            "the library of terms beyond the registry: none lowers the held-out residual torque by "
            f"{100 * MIN_GAIN:g} %"
        )
    search.progress(
        f"a term beyond the registry: {', '.join(sel.labels)} (held-out residual torque "
        f"{sel.before:.3g} -> {sel.after:.3g}); refined by output error"
    )
    base_model = base_st.plant.model(base_fit.result.x)
    packed = replace(search.packed, w0=base_fit.w0)
    # (a drag's power is chosen by output error: each the library holds)
    sels = [s for s in per_power if s is not None and "drag_power" in s.parameters] or [sel]
    best = None
    for s in sels:
        # (of the starts, the one closer to the data: one simulation each, one output-error fit)
        shape = Shaped(s.parameters)
        starts = [
            (_Structure(m, search.effort, search.ctx, carried + ("discovered",), shape), m)
            for m in _term_starts(base_model, s)
        ]
        st, start = min(starts, key=lambda sm: _start_sse(sm[0], sm[1], packed))
        try:
            f = st.fit(packed, st.plant.x_of(start), MAX_NFEV)
        except NoAnswerError as exc:
            search.progress(f"  the library's term {', '.join(s.labels)} cannot be simulated: {exc}")
            continue
        if best is None or f.result.sse < best[1].result.sse:
            best = (st, f)
    if best is None:
        return None, f"the library's term {', '.join(sel.labels)} cannot be simulated"
    st, f = best
    cv = search.cv(st, f)
    n = int(search.packed.fitted.sum())
    bic_base = _bic(float(base_fit.result.sse), n, _n_params(base_st.plant, search.packed), ratio)
    m = st.plant.model(f.result.x)
    params = dict(m.extension("discovered").parameters)
    _, stds = _own(st, f, "discovered")
    cand = Candidate(
        "discovered",
        "fitted",
        params,
        stds,
        f.result.rms,
        _bic(float(f.result.sse), n, _n_params(st.plant, search.packed), ratio) - bic_base,
        heldout_rms=cv.rms,
        improvement_pct=100.0 * (base_cv.rms - cv.rms) / base_cv.rms,
        explained=_explained(base_cv.rms, cv.rms, search.noise),
    )
    return (cand, _Stage([Found("discovered", params)], m, cv, (st, f))), (
        f"a term beyond the registry ({equation(params, search.ctx.linear)}): held-out "
        f"{base_cv.rms:.3g} -> {cv.rms:.3g}"
    )


def _start_sse(st: _Structure, start, packed) -> float:
    """The squared error of a structure at ``start`` (a model), inf where it cannot be simulated."""
    try:
        return _sse(st.plant, np.clip(st.plant.x_of(start), st.lb, st.ub), packed)
    except (NoAnswerError, FloatingPointError, ValueError):
        return math.inf


def _term_starts(base_model, sel) -> list:
    """The base model with the selection's term, its load terms as the base fit left them and, where the library's
    refit beside the term moves them by more than 5 %, as it moved them too (a drifting friction's value at the
    session's start lies far from the base's mean)."""
    ext = base_model.extensions + (Extension("discovered", sel.parameters),)
    out = [replace(base_model, extensions=ext)]
    load = base_model.load
    if load is None:
        return out
    N = base_model.gear_ratio if base_model.motor is not None else 1.0
    dJ, db, dTc = sel.base_shift
    moved = replace(
        load, J=max(load.J + dJ * N * N, 0.0), b=max(load.b + db * N * N, 0.0), Tc=max(load.Tc + dTc * N, 0.0)
    )
    if any(abs(getattr(moved, k) - getattr(load, k)) > 0.05 * abs(getattr(load, k)) for k in ("J", "b", "Tc")):
        out.append(replace(base_model, load=moved, extensions=ext))
    return out


def _beyond(
    search: _Search,
    stage: _Stage,
    partial: list,
    first_base,
    rounds: list,
    pair_cands,
    ratio: float,
    carried: tuple[str, ...],
    notes: list,
    story,
    early=None,
) -> _Stage:
    """The library search's term as the stage, where it beats every registry candidate (single and paired) by BIC
    and the best registry explanation's held-out error by a cause's rules (MIN_IMPROVEMENT_PCT lower, and
    MIN_REMOVED_NOISE floors removed); it is listed among the first round's candidates either way. ``early``: the
    library search already started (its future and its progress lines), else it runs now."""
    if early is None:
        lib, line = _library(search, first_base, ratio, carried)
    else:
        job, lines = early
        lib, line = job.result()
        for text in lines:
            search.progress(text)
    notes.append(line)
    if lib is None:
        return stage
    cand, lstage = lib
    base_cv = first_base[2]
    registry = [c for c in tuple(rounds[0].candidates) + tuple(pair_cands) if c.status == "fitted"]
    rivals = partial + ([stage] if stage.found else [])
    best = min(rivals, key=lambda s: s.cv.rms) if rivals else None
    best_rms = best.cv.rms if best is not None else base_cv.rms
    removed = math.sqrt(max(best_rms**2 - cand.heldout_rms**2, 0.0))
    bic_ok = cand.delta_bic < min([c.delta_bic for c in registry] + [0.0])
    beats = (
        bic_ok
        and not effects.get("discovered").negligible(cand.parameters, search.ctx)
        and cand.heldout_rms <= best_rms * (1 - MIN_IMPROVEMENT_PCT / 100)
        and removed >= MIN_REMOVED_NOISE * search.noise
    )
    rounds[0] = replace(rounds[0], candidates=tuple(rounds[0].candidates) + (replace(cand, qualifies=beats),))
    rival = " + ".join(n for n, _ in best.found) if best is not None else "the base model"
    pct = 100.0 * (best_rms - cand.heldout_rms) / best_rms if best_rms > 0 else 0.0
    if not beats:
        notes.append(
            f"the discovered term does not beat {rival} (held-out {cand.heldout_rms:.3g} against "
            f"{best_rms:.3g}, dBIC {cand.delta_bic:.4g}{'' if bic_ok else ', not the best by BIC'}): not kept"
        )
        return stage
    notes.append(
        f"the discovered term beats {rival}: held-out {cand.heldout_rms:.3g} against {best_rms:.3g} "
        f"({pct:.0f} % lower), dBIC {cand.delta_bic:.4g}"
    )
    return story(lstage)


UNSTABLE_TOP = 4  # the candidates (best by BIC) whose free runs are checked for an unstable equilibrium
UNSTABLE_EXPS = 4  # ... on this many of the longest experiments
UNSTABLE_DRAWS = 2  # ... by this many draws of the input's noise (noise deciding is no small effect)


def _unstable_horizon(search: _Search, cands, fits: dict, base, judged: tuple[ExpData, ...]):
    """(the candidate, its k-step horizon) where the base, one of the best candidates by BIC or a candidate's
    inverse-dynamics answer cannot be judged by a free run on one of the longest experiments (noise alone decides
    where it goes: an unstable equilibrium), else None; the shortest such horizon. ``fits``: the candidates' fits
    by name, ``base``: the base's (structure, fit)."""
    from ..core.adequacy import unstable_horizon

    exps = sorted(judged, key=lambda d: -len(d.t))[:UNSTABLE_EXPS]
    # (an unstable equilibrium needs a torque that grows with the angle away from it: the effects whose torque
    # depends on where the axis is; the base, with none, is checked as the model it is)
    fitted = [c for c in cands if c.status == "fitted" and fits.get(c.name) is not None]
    ranked = sorted(
        [c for c in fitted if c.delta_bic < 0 and effects.get(c.name).positional], key=lambda c: c.delta_bic
    )[:UNSTABLE_TOP]
    models = [("the base model", base[0].plant.model(base[1].result.x))]
    models += [(c.name, fits[c.name][0].plant.model(fits[c.name][1].result.x)) for c in ranked]
    # and each candidate's inverse-dynamics answer where it has one: an output-error fit can land in a basin far from
    # it exactly where the simulation diverges, and then looks stable
    models += [
        (name, st.plant.model(x))
        for name, (st, x) in sorted(search.linear_starts.items())
        if effects.get(name).positional and any(c.name == name for c in fitted)
    ]
    best = None
    for name, m in models:
        h = unstable_horizon(m, exps, search.effort, search.quantum, draws=UNSTABLE_DRAWS)
        if h is not None and (best is None or h < best[1]):
            best = (name, h)
    return best


def _best_partial(partial: list[_Stage], noise: float) -> _Stage:
    """The first partial explanation, unless a later one (more effects, or effects found later) beats it by the
    rules a cause meets against the base: MIN_IMPROVEMENT_PCT lower held-out error and MIN_REMOVED_NOISE floors
    removed (more parameters buy a little error on any data)."""
    best = partial[0]
    for st in partial[1:]:
        removed = math.sqrt(max(best.cv.rms**2 - st.cv.rms**2, 0.0))
        if st.cv.rms <= best.cv.rms * (1 - MIN_IMPROVEMENT_PCT / 100) and removed >= MIN_REMOVED_NOISE * noise:
            best = st
    return best


def _rounds(search: _Search, model: Model, max_effects: int, notes: list, after_first=None):
    """The rounds of the search (at most ``max_effects``): (the stage reached, the first round's base (structure,
    fit, held-out errors), the rounds, the effective share of independent samples). ``after_first(search, first
    round's base, ratio, its winner's ((structure, fit), held-out errors) or None)`` is called after the first."""
    noise = search.noise
    rounds: list[Round] = []
    found: list[Found] = []
    stage = None
    first_base = None
    ratio = None
    # the drive effects the model carries (fit-motor's, from the bare motor) are refined on the loaded logs with
    # the load terms: measured with K, kg, R held, a limit off by 0.3 % biases minutes of limited acceleration
    carried = tuple(e.name for e in model.extensions)
    current = model
    for _ in range(max_effects):
        rnd, win, base_info, ratio = _round(search, current, carried + tuple(n for n, _ in found), ratio)
        rounds.append(rnd)
        if first_base is None:
            first_base = base_info
            stage = _Stage([], model, base_info[2], base_info[:2])
            if base_info[2].rms <= 1.5 * noise:
                notes.append(f"the base model's held-out error ({base_info[2].rms:.3g}) is at the floor ({noise:.3g})")
            if after_first is not None:
                after_first(search, first_base, ratio, win)
        if win is None:
            break
        (st, f), cv = win
        current = st.plant.model(f.result.x)
        found.append(Found(rnd.winner, dict(current.extension(rnd.winner).parameters)))
        stage = _Stage(list(found), current, cv, (st, f))
        if len(found) < max_effects and cv.rms < 0.9 * MIN_REMOVED_NOISE * noise:
            # no further effect can qualify: it would have to remove at least MIN_REMOVED_NOISE noise floors
            notes.append(
                f"no further round: the held-out error left ({cv.rms:.3g}) is below "
                f"{MIN_REMOVED_NOISE:g} floors ({noise:.3g}), less than any further cause must remove"
            )
            break
    return stage, first_base, rounds, ratio


def _pinned(st: _Structure, f: OEFit, scale: Model) -> tuple[str, ...]:
    """The final fit's load terms that ended at their bound (no answer for them); ``scale``: the model whose load
    says what a value near the bound is."""
    out = []
    ref = {(LOAD, k): getattr(scale.load, k) for k in NAMES} if scale.load is not None else {}
    for i, nm in enumerate(st.plant.names):
        x, lb, ub = float(f.result.x[i]), float(st.lb[i]), float(st.ub[i])
        if nm[0] == LOAD and x <= lb * (1 + 1e-6) + 1e-6 * abs(ref.get(nm, 0.0)):
            out.append(f"load {nm[1]} = {x:.3g} at its bound {lb:.3g}")
        elif nm[0] != LOAD and math.isfinite(ub) and ub > lb and x >= ub - 1e-6 * (ub - lb):
            out.append(f"{nm[0]} {nm[1]} = {x:.4g} at its upper bound {ub:.4g}")
    return tuple(out)


@dataclass(frozen=True)
class _Judged:
    """A stage's model judged by the one adequacy rule: its judging runs, the adequacy, the fit (with its
    errors-in-variables covariance) and the floor the held-out error was judged against."""

    runs: tuple
    adequacy: object
    st: _Structure
    fit: OEFit
    sensor: float


def _judge_stage(search: _Search, stage: _Stage, first_base, judged: tuple[ExpData, ...], rep, motor_std) -> _Judged:
    """The free runs (from each experiment's start, never restarted; a k-step prediction where noise alone decides
    where a free run goes) of ``stage``'s model with their floors, and its adequacy."""
    base_st, base_fit, _ = first_base
    st_f, f_f = stage.fit
    final = stage.model if stage.found else base_st.plant.model(base_fit.result.x)
    q = search.quantum
    linear = search.ctx.linear
    if not f_f.eiv:  # (the base's fit: its stds as a found effect's, errors in variables)
        st_f, f_f = _with_eiv(search, st_f, f_f)
    # (the motor constants held in the fit, each moved by its standard error with the fit following it)
    keys, S, var = motor_sensitivity(st_f.plant, search.packed, f_f.result.x, f_f.w0, motor_std or {})
    fitted_as = Fitted(
        st_f.plant.model, f_f.result.x, f_f.result.cov, held_motor_models(st_f.plant, f_f.result.x, keys, S, var)
    )
    runs, floors = judged_runs(final, judged, search.effort, q, fitted=fitted_as)
    reach = reaches(groups(judged), lambda d: judged_signal(d, linear))
    # the floor of the final model: what the sensor and the logged input leave through its own dynamics (near an
    # unstable equilibrium the input's noise moves a model with it far more than the base)
    own = shot_floor(
        st_f.plant,
        f_f.result.x,
        search.data,
        search.packed,
        search.window,
        q,
        effort_noise=True,
        chain=search.chain,
        speed=search.signal == "speed",
    )
    sensor = own.of(search.signal)
    return _Judged(
        runs, assess(runs, floors, search.signal, linear, sensor, rep.floor, stage.cv.rms, reach), st_f, f_f, sensor
    )


def _verdict(
    search: _Search,
    rset: RecordingSet,
    given: Model,
    model: Model,
    stage: _Stage,
    first_base,
    rounds,
    pair_cands,
    judged: tuple[ExpData, ...],
    notes: list,
    rep,
    dropped,
    j: _Judged,
) -> Diagnosis:
    """The final model judged by the one adequacy rule, and the Diagnosis."""
    base_st, base_fit, base_cv = first_base
    found, last_cv = stage.found, stage.cv
    st_f, f_f = stage.fit
    if not found:
        final = base_st.plant.model(base_fit.result.x)
        th_after, om_after = base_fit.theta, base_fit.speed
    else:
        final = stage.model
        st = _Structure(
            model,
            search.effort,
            search.ctx,
            tuple(e.name for e in model.extensions) + tuple(n for n, _ in found),
            _shaped(stage),
        )
        th_after, om_after = _simulated(search, st, final)
    traces = []
    for d in search.data:
        T0, W0 = per_experiment(search.packed, d, base_fit.theta, base_fit.speed)
        T1, W1 = per_experiment(search.packed, d, th_after, om_after)
        traces.append(BeforeAfterTrace(d.id, d.t, d.y, T0, T1, d.st.speed, W0, W1))
    per = tuple(HeldOut(k, base_cv.per_exp[k], last_cv.per_exp.get(k, math.nan)) for k in base_cv.per_exp)
    free_after, adequacy, st_f, f_f, sensor = j.runs, j.adequacy, j.st, j.fit, j.sensor
    free_before = runs_like(given, judged, search.effort, search.quantum, free_after)
    pinned = _pinned(st_f, f_f, model)
    if pinned:  # (said in the verdict and the notes: the data give that term no value of its own)
        notes.append(f"the final model has {', '.join(pinned)}: the data do not determine it (no answer for it)")
    if found:
        cause = found[0].name
    else:
        cause = "none" if adequacy.adequate else "unexplained"
    explained = "fully" if adequacy.adequate else "partly" if found else "no"
    return Diagnosis(
        cause,
        found[0].parameters if found else {},
        tuple(found),
        base_cv.rms,
        last_cv.rms,
        final,
        tuple(rounds),
        search.noise,
        per,
        tuple(traces),
        search.fold_text,
        tuple(notes),
        free_before,
        free_after,
        pair_cands,
        sensor,
        rep,
        adequacy,
        explained,
        tuple(dropped),
        pinned,
    )


def _idim_start(plant: FreeParameters, data: tuple[ExpData, ...], model: Model) -> dict:
    """The load terms' IDIM-LS start on these experiments (by structure name), where it is physical and differs
    from the model's; else empty."""
    try:
        x = idim_fit(plant, data).x
    except (NoAnswerError, ValueError, np.linalg.LinAlgError):
        return {}
    cur = plant.x_of(model)
    if np.any(x <= 0) or np.allclose(x, cur, rtol=0.05):
        return {}
    return {(LOAD, k): float(v) for k, v in zip(NAMES, x)}


def _simulated(search: _Search, st: _Structure, model: Model) -> tuple[np.ndarray, np.ndarray]:
    """The final model's simulation (positions, speeds) of the packed shots, from initial states (speeds of windows,
    starts in the slack) fitted as in a prediction."""
    x = st.plant.x_of(model)
    if not search.packed.n_free and not st.plant.slack:
        return st.plant(x, search.packed, search.packed.w0, None)
    return predict(st.plant, search.packed, x)[:2]
