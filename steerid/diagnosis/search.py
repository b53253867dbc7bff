"""diagnose's search: the structures, the candidates, the rounds, the pairs (the flow: :mod:`.run`).

For each round (at most ``max_effects``):

1. the round's base model (the given model; after a first finding, the model with it) is
   refitted (load terms, and the found effects' parameters) on all experiments, and its
   residuals are analysed (:mod:`.residuals`);
2. every effect of the registry that applies to the rig is fitted together with the load
   terms, from the best of its data-driven starting values; the fits are ranked by BIC
   (with the effective number of independent samples);
3. the best candidates by BIC (whose parameters do not leave the effect off) and the base are refitted on folds
   of experiments and predict the experiments they did not see (leave-experiments-out), on the signal the
   verdict judges (:attr:`_Search.signal`: speed where the steps' positions ramp, position otherwise);
4. a candidate is the cause when its held-out error is at least MIN_IMPROVEMENT_PCT below
   the base's, the error it removes (sqrt(before^2 - after^2)) is at least MIN_REMOVED_NOISE
   floors, it improves a clear majority of the held-out units (experiments, or windows
   of a long log), and its BIC is lower: what noise and the extra parameters cannot explain.
   Candidates within TIE_PCT of the winner's held-out error are reported as explaining the
   data about equally.

Whether what was found makes the model adequate is the verdict's (:func:`steerid.diagnosis.run._verdict`, by
the one rule of :mod:`steerid.core.adequacy`).
"""

from __future__ import annotations

import copy
import functools
import math
import time
import weakref
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from .. import effects
from ..errors import NoAnswerError
from ..models.params import Extension, Model
from ..core.load_data import CHAIN_WINDOWS, SINGLE_SHOT, ExpData, make_shots, measured_speed, per_experiment
from ..load.levels import level_covariance, with_levels
from ..core.oe import OEFit, finite_residual, fit_oe, predict, residual_cap
from ..core.plant import LOAD, FreeParameters
from .linear_start import structure_start
from .residuals import PERIODIC, Analysis, Series, analyse
from .result import Candidate, Round
from ..core.shots import Packed, pack, parts
from ..core.threads import tasks

MIN_IMPROVEMENT_PCT = 10.0
MIN_REMOVED_NOISE = 2.0  # the error an extension removes, sqrt(before^2 - after^2), in noise floors
MIN_WIN_SHARE = 0.6
HOLD_REL = 1e-9  # a held parameter's range in its first fit, relative
MIN_EXPLAINED = 0.5  # a cause removes at least this share of the held-out squared error above noise
MIN_EXPLAINED_ALL = 0.8  # ... and with whatever is found after it, this share, unless it leaves only noise
TIE_PCT = 10.0
SAME_REL = 1e-6  # held-out errors this close are the same number (_by_heldout)
CV_TOP = 3
PAIR_TOP = 4  # pairs are formed from this many of the best single candidates by BIC
MAX_FOLDS = 4
FINE_DIFF_STEP = 1e-3  # relative Jacobian step for models on the fine-step path
CANDIDATE_FTOL = 1e-6  # a candidate's fit stops when its cost changes by less (its BIC then moves < 0.01)
# the held-out windows' free initial speeds are fitted to this relative tolerance: their cost to 1e-4 moves the
# held-out RMS by 5e-5 of itself (the rules compare it in tens of per cent), and the 1e-8 default took 60 to 100
# evaluations on EMPS's stick-slip windows for nothing more
CV_STATE_TOL = 1e-4
# a set of many experiments (120 effort logs): each candidate's starts are judged, and its first fit run, on every
# k-th experiment (at most SCREEN_EXPS of them), and that answer is polished on all the data: the same optimum from a
# start beside it, for a tenth of the simulations of the whole set
SCREEN_MIN_EXPS = 24
SCREEN_EXPS = 12
# solver evaluations of that polish (a start beside the optimum needs a few; a wrong candidate, whose screen answer
# does not carry to the other experiments, would take many more to converge: 10 rank it as 15 did on the 120 logs and
# on 12-log screens of gravity and backlash truths, in two thirds of the simulations; the winner is then converged)
POLISH_NFEV = 10
# a candidate's starts are judged on the shots in this many parts, a start given up once its SSE passes the best's
JUDGE_PARTS = 6
_PARTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # packed shots -> their parts (_Search.parts_of)
MAX_NFEV = 50  # solver evaluations per fit (each costs 1 + parameters simulations with its Jacobian)


# --- one model structure -----------------------------------------------------------------


class _Structure:
    """Load terms plus the parameters of ``effect_names`` free over ``base``."""

    def __init__(
        self,
        base: Model,
        effort: bool,
        ctx: effects.Context,
        effect_names: tuple[str, ...],
        shaped: effects.Effect | None = None,
    ):
        # (``shaped``: the discovered extension of one library selection, its own parameters and bounds)
        effs = [shaped if shaped is not None and n == shaped.name else effects.get(n) for n in effect_names]
        if shaped is not None and base.extension(shaped.name) is None:  # (its held parameters live in the base)
            base = replace(base, extensions=base.extensions + (Extension(shaped.name, dict(shaped.p)),))
        names = [(LOAD, k) for k in effects.load_terms(effect_names)]
        for e in effs:
            names += [(e.name, p) for p in e.fitted_params(ctx)]
        self.effects = effs
        self.plant = FreeParameters(base, effort, names, ctx)
        # the parameters held for a first fit (Effect.held)
        by_name = {e.name: e for e in effs}
        self.held = [i for i, nm in enumerate(names) if nm[0] != LOAD and nm[1] in by_name[nm[0]].held(ctx)]
        j_lo = 0.0 if base.motor is not None else 1e-9 * max(ctx.J, 1e-12)
        lb = [j_lo] + [0.0] * (sum(o == LOAD for o, _ in names) - 1)
        ub = [np.inf] * len(lb)
        for e in effs:
            bd = e.bounds(ctx)
            lb += [bd[p][0] for p in e.fitted_params(ctx)]
            ub += [bd[p][1] for p in e.fitted_params(ctx)]
        self.lb, self.ub = np.array(lb), np.array(ub)
        # a model on the fine-step path changes in small jumps as an event moves across a sub-step
        self.diff_step = FINE_DIFF_STEP if any(math.isfinite(e.step_s) for e in effs) else None

    def fit(self, packed: Packed, x0: np.ndarray, max_nfev: int | None = MAX_NFEV):
        """The output-error fit from ``x0``; the parameters an effect holds (Effect.held) first at their value in
        ``x0``, then released from that fit's answer."""
        x0 = np.clip(x0, self.lb, np.where(np.isfinite(self.ub), self.ub, np.inf))
        held = self.held
        if held:
            lb, ub = self.lb.copy(), self.ub.copy()
            lb[held] = x0[held] * (1.0 - HOLD_REL)
            ub[held] = x0[held] * (1.0 + HOLD_REL)
            first = self._fit(packed, x0, max_nfev, lb, ub)
            x0 = np.clip(first.result.x, self.lb, self.ub)
            packed = replace(packed, w0=first.w0)
        return self._fit(packed, x0, max_nfev, self.lb, self.ub)

    def _fit(self, packed: Packed, x0: np.ndarray, max_nfev: int | None, lb: np.ndarray, ub: np.ndarray):
        return fit_oe(
            self.plant,
            packed,
            x0,
            lb,
            ub,
            self.plant.labels,
            max_nfev=max_nfev,
            ftol=CANDIDATE_FTOL if max_nfev is not None else None,
            diff_step=self.diff_step,
        )


def _sse(plant: FreeParameters, x, packed: Packed) -> float:
    """The squared error of the simulation at ``x`` over the shots of ``packed``, from their own initial speeds."""
    return _sse_below(plant, x, (packed,), packed.y, math.inf)


def _sse_below(plant: FreeParameters, x, pieces: tuple[Packed, ...], y: np.ndarray, bound: float) -> float:
    """:func:`_sse` of the shots cut into ``pieces`` (core.shots.parts; ``y`` the whole's positions, whose span caps
    a residual), given up where it passes ``bound``: a start worse than the best so far is simulated only until it
    is, and the same start wins."""
    total = 0.0
    cap = residual_cap(y)
    for p in pieces:
        th, _ = plant(x, p, p.w0)
        r = finite_residual((th - p.y)[p.fitted], y, cap)
        total += float(r @ r)
        if total > bound:  # (an equal one is judged in full: a tie is decided by the starts' order)
            break
    return total


def _unit_sse(packed: Packed, sim: np.ndarray, meas: np.ndarray, by_exp: bool) -> dict[str, float]:
    """SSE per held-out unit (an experiment, or one window of a long log) of the simulated ``sim`` against the
    measured ``meas`` (positions or speeds, packed)."""
    out: dict[str, float] = {}
    for i, s in enumerate(packed.shots):
        a, b = packed.o_out[i] + 1, packed.o_out[i + 1]
        r = finite_residual(sim[a:b] - meas[a:b], meas)
        key = s.exp if by_exp else f"{s.exp}#{s.start}"
        out[key] = out.get(key, 0.0) + float(r @ r)
    return out


@dataclass(frozen=True, eq=False)
class _CV:
    """Held-out errors of one structure, on the signal the verdict judges (:attr:`_Search.signal`)."""

    rms: float
    units: dict[str, float]  # SSE per unit
    per_exp: dict[str, float]  # RMS per experiment
    n: int


class _Search:
    """One diagnose search's shared state: the loaded experiments as shots (packed, and the screen of a large set),
    the held-out units and their folds, the Context the effects scale with, the progress callback, and what the
    rounds learn (the first round's fits, the inverse-dynamics starts, each candidate's cost).

    Parameters
    ----------
    data : tuple of ExpData
        The loaded experiments the search fits.
    base : Model
        The base model (its structure; the rounds extend it).
    effort : bool
        An effort-driven rig (no motor model).
    ctx : effects.Context
        What the effects' bounds and starts scale with.
    window : float or None
        The shooting windows' length (None: whole experiments).
    quantum : float or None
        One encoder count (rad), where positions lie on whole counts.
    holdout : tuple of str
        Experiments the user holds out (else folds of experiments, or halves of a long log's windows).
    progress : callable
        Called with a line of text at every stage.
    signal : str
        The held-out errors' signal: ``position``, or ``speed`` where the positions ramp.
    chain : int
        Windows whose states run on before a window's speed is fitted again.
    """

    def __init__(
        self,
        data: tuple[ExpData, ...],
        base: Model,
        effort: bool,
        ctx: effects.Context,
        window: float | None,
        quantum: float | None,
        holdout: tuple[str, ...],
        progress: Callable[[str], None],
        signal: str = "position",
        chain: int = CHAIN_WINDOWS,
    ):
        self.data, self.effort, self.ctx, self.progress = data, effort, ctx, progress
        self.signal = signal
        self.chain = chain
        self.window = window
        self.idim_x: dict = {}  # the load terms' IDIM-LS start, where it differs from the model's
        self.first_fits: dict = {}  # the first round's candidate fits by name (pairs are made of them)
        self.linear_starts: dict = {}  # each candidate's inverse-dynamics start by name: (structure, x)
        self.after_fits = None  # called with the first round's candidates and fits (may raise Restart)
        self.cost: dict = {}  # each candidate's last fit, seconds (a later round starts the slowest first)
        self.remote = None  # an executor on a Dask cluster for the candidate fits (None: this machine)
        self.idim_data: tuple = data  # the experiments with the inverse-dynamics starts' states
        self.quantum = quantum
        self.shots = make_shots(data, window, quantum, chain)
        self.packed = pack(self.shots)
        self.screen, self.screen_idx = _screen(data, self.shots)
        self.folds, self.fold_text, self.by_exp, self.kept = _held_out_units(data, self.shots, holdout)

    @staticmethod
    def parts_of(packed: Packed) -> tuple[Packed, ...]:
        """``packed`` (:attr:`packed` or :attr:`screen`) cut into JUDGE_PARTS parts at fresh starts, once (kept
        beside it, not in the search: a search sent to a cluster's workers carries no second copy of its data)."""
        got = _PARTS.get(packed)
        if got is None:
            got = _PARTS[packed] = parts(packed, JUDGE_PARTS)
        return got

    def on_screen(self, w0: np.ndarray) -> Packed:
        """The screen's shots starting at ``w0`` (initial speeds of every shot of :attr:`packed`)."""
        return replace(self.screen, w0=w0[self.screen_idx])

    def _splits(self):
        if self.folds:
            for f in self.folds:
                train = [s for s in self.shots if s.exp not in f]
                test = [s for s in self.shots if s.exp in f]
                if train and test:
                    yield train, test
        else:
            kept = self.kept or ()
            own = [s for s in self.shots if s not in kept] if kept else list(self.shots)
            h = len(own) // 2
            yield [*kept, *own[h:]], own[:h]
            yield [*kept, *own[:h]], own[h:]

    def cv(self, st: _Structure, full: OEFit) -> _CV:
        """Held-out errors of structure ``st``: each fold refit by one Gauss-Newton step from the fit on
        all the data, ``full`` (:meth:`OEFit.without`; a real refit where that step crosses a bound)."""
        units: dict[str, float] = {}
        sq: dict[str, list[float]] = {}
        n = 0
        for train, test in self._splits():
            # (on a screened set, the one-step refit cut at the bounds where it crosses them: a real refit of three
            # quarters of 120 logs per fold cost 25 s for one candidate)
            x = full.without(test, clip=self.screen is not None)
            if x is None:
                x = st.fit(pack(train), full.result.x).result.x
            tp = pack(test)
            th, om = predict(st.plant, tp, x, tol=CV_STATE_TOL)[:2]
            sim, meas = (om, measured_speed(tp, self.data)) if self.signal == "speed" else (th, tp.y)
            units.update(_unit_sse(tp, sim, meas, self.by_exp))
            r = (sim - meas)[tp.fitted]
            n += r.size
            for i, s in enumerate(tp.shots):
                a, b = tp.o_out[i] + 1, tp.o_out[i + 1]
                sq.setdefault(s.exp, []).extend(((sim[a:b] - meas[a:b]) ** 2).tolist())
        total = sum(units.values())
        return _CV(math.sqrt(total / max(n, 1)), units, {k: math.sqrt(float(np.mean(v))) for k, v in sq.items()}, n)

    def series(self, th: np.ndarray, om: np.ndarray) -> list[Series]:
        """The residual analysis' series: every experiment but the closed-loop logs, whose input is made
        from the error itself (feedback confounds every input-conditioned bin and cross-correlation), unless the
        set has nothing else (a closed-loop rig: its logs are all the evidence there is)."""
        only_closed = all(d.kind == "closed-loop" for d in self.data)
        out = []
        for d in self.data:
            if d.kind == "closed-loop" and not only_closed:
                continue
            T, W = per_experiment(self.packed, d, th, om)
            out.append(Series(d.t, d.u, d.y, d.st.speed, T, W))
        return out


def _held_out_units(data: tuple[ExpData, ...], shots: list, holdout: tuple[str, ...]):
    """How the search holds data out: (the folds of experiment ids, how the document says it, whether a held-out
    unit is a whole experiment rather than a window, the shots always kept in the fit or None). Whole experiments
    where there are runs from rest to rest (a long log among them is one unit too), else the windows of the long
    logs, in halves."""
    by_exp = any(d.kind in SINGLE_SHOT for d in data)
    ids = [d.id for d in data]
    # one long log beside loaded break-away ramps only: held out whole, it would be predicted by a fit of the
    # ramps alone (rest to a break-away: no inertia, little viscous friction), so its windows are split as a
    # single long log's, the ramps always in the fit
    main = [d for d in data if d.kind != "loaded-breakaway"]
    kept = (
        tuple(s for s in shots if s.exp != main[0].id)
        if len(main) == 1 and main[0].kind not in SINGLE_SHOT and len(main) < len(data)
        else None
    )
    if holdout:
        folds, text = [tuple(h for h in holdout)], f"held out: {', '.join(holdout)}"
    elif kept is not None:
        folds, by_exp = [], False
        text = (
            f"one long log ({main[0].id}) beside break-away ramps: fit on half of its windows and "
            "the ramps, predict the other half"
        )
    elif len(ids) >= 2:
        k = min(len(ids), MAX_FOLDS)
        folds, text = [tuple(ids[i::k]) for i in range(k)], f"{k}-fold leave-experiments-out"
    else:
        folds, text = [], "one long log: fit on half of its windows, predict the other half"
    if not folds and len(shots) < 4:
        raise NoAnswerError(
            f"experiment '{ids[0]}': a single open-loop experiment cannot be held out; "
            "diagnose needs two or more loaded experiments"
        )
    return folds, text, by_exp, kept


def _screen(data: tuple[ExpData, ...], shots: list) -> tuple[Packed | None, np.ndarray | None]:
    """(the shots of every k-th experiment, at most SCREEN_EXPS of them, packed; their indices in ``shots``) when
    the set has SCREEN_MIN_EXPS experiments or more, else (None, None): the candidates are fitted on all the data
    from the start."""
    ids = list(dict.fromkeys(d.id for d in data))
    if len(ids) < SCREEN_MIN_EXPS:
        return None, None
    keep = set(ids[:: math.ceil(len(ids) / SCREEN_EXPS)])
    idx = np.array([i for i, s in enumerate(shots) if s.exp in keep])
    return pack([shots[i] for i in idx]), idx


def _explained(before: float, after: float, noise: float) -> float:
    """Share of the held-out squared error above the noise floor that an extension removes."""
    excess = before**2 - noise**2
    return (before**2 - after**2) / excess if excess > 0 else 0.0


def _bic(sse: float, n: int, p: int, ratio: float) -> float:
    ne = max(n * ratio, p + 2.0)
    return ne * math.log(max(sse, 1e-300) / n) + p * math.log(ne)


class Restart(Exception):
    """The search must start again (raised from :attr:`_Search.after_fits`), with what it says in ``args``."""


def _quiet(msg: str) -> None:
    """No progress lines (a candidate fit on a cluster's worker)."""


def _fit_candidate(
    search: _Search,
    base_model: Model,
    found: tuple[str, ...],
    fitted_x: dict,
    base_w0: np.ndarray,
    n: int,
    ratio: float,
    bic_base: float,
    name: str,
):
    """Fit effect ``name`` on top of the base (from the best of its starts): its candidate entry and its fit."""
    t0 = time.perf_counter()
    ctx, packed = search.ctx, search.packed
    judge = packed if search.screen is None else search.screen  # where the starts are judged
    judged = search.parts_of(judge)  # (judge cut into parts: a worse start given up early)
    eff = effects.get(name)
    st = _Structure(base_model, search.effort, ctx, found + (name,))
    best, best_x, best_start, best_loads = math.inf, None, None, fitted_x
    linear = False  # the best start is the structure's inverse-dynamics one
    # an effect without a second stage of starts needs no best of the first stage's own: its inverse-dynamics
    # starts are judged first and the grid's are given up as soon as they are worse (the same start wins: a grid
    # start that equals one of them still does, as it did when judged first)
    idim_first = type(eff).refine_starts is effects.Effect.refine_starts
    for stage in range(2):
        if stage == 1 and best_start is None:
            search.progress(f"  {name}: no starting value at this logging rate")
            return Candidate(name, "not tried: no starting value at this logging rate", {}, {}), None
        grid = _grid_starts(st, eff, ctx, search, fitted_x, best_start, best_loads, stage)
        linear_xs = _linear_starts(st, eff, ctx, search, name) if stage == 0 else []
        for xs in (linear_xs, grid) if idim_first else (grid, linear_xs):
            for x, start, loads in xs:
                s = _sse_below(st.plant, x, judged, judge.y, best)
                if start is None:  # an inverse-dynamics start
                    if s < best:
                        best, best_x, linear = s, x, True
                elif s < best or (s == best and linear):
                    best, best_x, best_start, best_loads, linear = s, x, start, loads, False
                elif best_start is None:  # (a grid start judged after a better inverse-dynamics one)
                    best_start, best_loads = start, loads
    # the fit's window speeds start where the base fit left them (the effect changes them little); the
    # starts above are judged with the data's own (judged with the base's, compliance seed 3 of the
    # scorecard picked a start an octave off and converged there)
    if best_x is None:  # every start breaks the simulation down
        return Candidate(name, "not tried: the model cannot be simulated from any of its starts", {}, {}), None
    nfev = 0
    try:
        # (an inverse-dynamics start owes nothing to the base fit: its window speeds are the data's own)
        if search.screen is not None:  # the first fit on the screen's experiments, then all the data from it
            first = st.fit(judge if linear else search.on_screen(base_w0), best_x)
            best_x, nfev = np.clip(first.result.x, st.lb, st.ub), first.nfev
        f = st.fit(
            packed if linear else replace(packed, w0=base_w0),
            best_x,
            MAX_NFEV if search.screen is None else POLISH_NFEV,
        )
        st, f = _widened(st, f, eff, ctx, packed)
    except NoAnswerError as exc:  # the fit ended where the simulation breaks down: no candidate
        search.progress(f"  {name}: {exc}")
        return Candidate(name, f"failed: {exc}", {}, {}), None
    params, stds = _own(st, f, name)
    search.cost[name] = time.perf_counter() - t0
    search.progress(
        f"  {name}: fitted in {search.cost[name]:.1f} s ({f.nfev} simulations"
        + (f" of all the data, {nfev} of the screen's experiments)" if search.screen is not None else ")")
    )
    return (
        Candidate(
            name,
            "fitted",
            params,
            stds,
            f.result.rms,
            _bic(float(f.result.sse), n, _n_params(st.plant, packed), ratio) - bic_base,
            negligible=eff.negligible(params, ctx),
        ),
        (st, f),
    )


def _grid_starts(st: _Structure, eff, ctx, search: _Search, fitted_x, best_start, best_loads, stage: int) -> list:
    """The effect's starts of ``stage`` (0: :meth:`~steerid.effects.base.Effect.starts`, 1: its refinements of
    ``best_start``) as (x, start, load terms' values) triples within the bounds."""
    out = []
    for start in eff.starts(ctx) if stage == 0 else eff.refine_starts(ctx, best_start):
        # a start may also rescale the base's fitted load terms (effects.scale_key): a strong effect can
        # have pulled them far from where the effect leaves them (Stribeck: the base Tc sits near Ts); and the
        # load terms may start from the IDIM-LS start instead (a wrong structure's output-error fit can sit in a
        # basin far from it: an inertia 8x too large on long torque-step logs)
        for loads in ((fitted_x,) + ((search.idim_x,) if search.idim_x else ())) if stage == 0 else (best_loads,):
            x = [
                start[nm[1]]
                if nm[0] == eff.name
                else loads[nm] * start.get(effects.scale_key(nm[1]), 1.0)
                if nm[0] == LOAD
                else fitted_x[nm]
                for nm in st.plant.names
            ]
            out.append((np.clip(x, st.lb, st.ub), start, loads))
    return out


def _linear_starts(st: _Structure, eff, ctx, search: _Search, name: str) -> list:
    """The structure's own inverse-dynamics start and its variants (Effect.idim_variants), where every effect in it
    is linear in its parameters, as (x, None, None) triples; the start kept in ``search.linear_starts``."""
    x = structure_start(st.plant, search.idim_data)
    if x is None:
        return []
    # (kept: a structure's inverse-dynamics answer does not diverge where its simulation does)
    search.linear_starts[name] = (st, np.clip(x, st.lb, st.ub))
    own = [i for i, nm in enumerate(st.plant.names) if nm[0] == name]
    out = []
    for v in eff.idim_variants({st.plant.names[i][1]: float(x[i]) for i in own}, ctx):
        xv = np.array(x, float)
        xv[own] = [v[st.plant.names[i][1]] for i in own]
        out.append((np.clip(xv, st.lb, st.ub), None, None))
    return out


def _widened(st: _Structure, f: OEFit, eff, ctx: effects.Context, packed: Packed) -> tuple[_Structure, OEFit]:
    """The fit carried on to the effect's wider bounds where its answer ends at an upper bound that has one
    (:meth:`steerid.effects.base.Effect.wider_bounds`: gravity swung up at resonance); else as it is."""
    wide = eff.wider_bounds(ctx)
    at = [
        i
        for i, nm in enumerate(st.plant.names)
        if nm[0] == eff.name and nm[1] in wide and f.result.x[i] >= st.ub[i] * (1 - 1e-6)
    ]
    if not at:
        return st, f
    st = copy.copy(st)
    st.lb, st.ub = st.lb.copy(), st.ub.copy()
    for i in at:
        st.lb[i], st.ub[i] = wide[st.plant.names[i][1]]
    return st, st._fit(replace(packed, w0=f.w0), np.clip(f.result.x, st.lb, st.ub), MAX_NFEV, st.lb, st.ub)


def _cv_top(cands: list) -> list:
    """The candidates to cross-validate: the best by BIC (at most CV_TOP) that beat the base and leave the
    effect on. A refit of the base shifts every delta_bic alike, so the top after it is a prefix of this."""
    ranked = sorted([c for c in cands if c.status == "fitted"], key=lambda c: c.delta_bic)
    return [c for c in ranked if c.delta_bic < 0 and not c.negligible][:CV_TOP]


def _score(search: _Search, cands: list, base_cv: _CV, cvs: dict) -> None:
    """Each cross-validated candidate's entry in ``cands`` gets its held-out figures and whether it qualifies."""
    for c in _cv_top(cands):
        cv = cvs[c.name]
        keys = [u for u in base_cv.units if u in cv.units]
        wins = sum(cv.units[u] < base_cv.units[u] for u in keys) / max(len(keys), 1)
        imp = 100.0 * (base_cv.rms - cv.rms) / base_cv.rms if base_cv.rms > 0 else 0.0
        removed = math.sqrt(max(base_cv.rms**2 - cv.rms**2, 0.0))
        share = _explained(base_cv.rms, cv.rms, search.noise)
        ok = (
            imp >= MIN_IMPROVEMENT_PCT
            and wins >= MIN_WIN_SHARE
            and c.delta_bic < 0
            and removed >= MIN_REMOVED_NOISE * search.noise
            and share >= MIN_EXPLAINED
        )
        cands[cands.index(c)] = replace(
            c, heldout_rms=cv.rms, improvement_pct=imp, win_share=wins, qualifies=ok, explained=share
        )


def _round(search: _Search, base: Model, found: tuple[str, ...], ratio_hint: float | None):
    """One round: base refit, candidates, CV, decision. Returns (Round, winner fit info, base info)."""
    ctx = search.ctx
    packed = search.packed
    n = int(packed.fitted.sum())
    base_st = _Structure(base, search.effort, ctx, found)
    search.progress(f"fitting {'the base model' if not found else 'base + ' + ' + '.join(found)}")
    x_base0 = base_st.plant.x_of(base)
    # the base gets every evaluation it needs: a candidate must not win by a better-converged load alone
    base_fit = base_st.fit(packed, x_base0, max_nfev=None)
    base_an = analyse(search.series(base_fit.theta, base_fit.speed))
    periodic = base_an.condition(PERIODIC)
    # a periodic structure in the residual gives the period a candidate starts from (cogging)
    search.ctx = ctx = replace(ctx, per_rev=periodic.per_rev if periodic.structured else 0)
    # effective share of independent samples, from the first round's base residuals
    ratio = min(max(base_an.eff_ratio, 1e-4), 1.0) if ratio_hint is None else ratio_hint
    p_base = _n_params(base_st.plant, packed)
    sse_base = float(base_fit.result.sse)
    bic_base = _bic(sse_base, n, p_base, ratio)
    base_model = base_st.plant.model(base_fit.result.x)
    fitted_x = dict(zip(base_st.plant.names, base_fit.result.x))  # load terms and earlier findings

    cands: list[Candidate] = []
    todo = []
    for name, eff in effects.registry().items():
        if name in found or base.extension(name) is not None:
            continue
        why = eff.usable(ctx)
        if why is not None:
            cands.append(Candidate(name, f"not tried: {why}", {}, {}))
        else:
            todo.append(name)
    search.progress(f"fitting {len(todo)} candidates: {', '.join(todo)}")
    todo.sort(key=lambda name: not effects.get(name).needs_two_body)  # the slowest first: two threads finish together
    fits = {}
    if search.remote is None:
        score = functools.partial(_fit_candidate, search, base_model, found, fitted_x, base_fit.w0, n, ratio, bic_base)
        # the slowest first (the last round's times; before any is known, the effects' own hints), so that the two
        # threads finish together; the candidates are listed in the order above whatever order they ran in
        order = sorted(todo, key=lambda nm: -search.cost.get(nm, effects.get(nm).cost_hint))
        got = dict(zip(order, tasks().map(score, order)))
        done = [got[nm] for nm in todo]
    else:
        # the search as the workers get it: no progress lines, no cluster of its own (the results come back in order)
        far = copy.copy(search)
        far.progress, far.remote, far.after_fits = _quiet, None, None
        score = functools.partial(_fit_candidate, far, base_model, found, fitted_x, base_fit.w0, n, ratio, bic_base)
        done = search.remote.map(score, todo)
    for cand, fit in done:
        if search.remote is not None:
            search.progress(f"  {cand.name}: {cand.status} (on the cluster)")
        cands.append(cand)
        fits[cand.name] = fit
    if search.after_fits is not None and not search.first_fits:
        search.after_fits(cands, fits, (base_st, base_fit))  # (may stop the search: Restart)
    # multi-start for the base: the load terms the best candidates ended at may be a better basin for the
    # base model too (a candidate must not win by having found a better load alone). The held-out
    # predictions of the base and the best candidates run beside those restarts; the base's is redone
    # in the rare case that a restart improves it
    best_c = sorted([c for c in cands if c.status == "fitted"], key=lambda c: c.rms)[:3]
    starts = [np.array([search.idim_x.get(nm, fitted_x[nm]) for nm in base_st.plant.names])] if search.idim_x else []
    for c in best_c:
        st_c, f_c = fits[c.name]
        x_c = dict(zip(st_c.plant.names, f_c.result.x))
        starts.append(np.array([x_c.get(nm, fitted_x[nm]) for nm in base_st.plant.names]))
    top = _cv_top(cands)
    search.progress("held-out predictions of the base model" + "".join(f", {c.name}" for c in top))
    pool = tasks()
    if search.screen is None:
        restarts = [pool.submit(base_st.fit, replace(packed, w0=base_fit.w0), x0) for x0 in starts]
    else:
        restarts = [pool.submit(_screened_restart, search, base_st, base_fit, starts)] if starts else []
    cv_jobs = {c.name: pool.submit(search.cv, *fits[c.name]) for c in top}
    base_job = pool.submit(search.cv, base_st, base_fit)
    refit = False
    for job in restarts:
        alt = job.result()
        if alt.result.sse < base_fit.result.sse * (1 - 1e-6):
            base_fit, refit = alt, True
    if refit and search.screen is None:  # (the restarts stop as a candidate's fit does: the better one converged)
        base_fit = base_st.fit(replace(packed, w0=base_fit.w0), base_fit.result.x, None)
    if refit:
        base_an = analyse(search.series(base_fit.theta, base_fit.speed))
        new_bic = _bic(float(base_fit.result.sse), n, p_base, ratio)
        cands = [replace(c, delta_bic=c.delta_bic + bic_base - new_bic) if c.status == "fitted" else c for c in cands]
        bic_base = new_bic
    base_cv = base_job.result() if not refit else search.cv(base_st, base_fit)
    cvs = {name: job.result() for name, job in cv_jobs.items()}
    _score(search, cands, base_cv, cvs)
    qual = _by_heldout([c for c in cands if c.qualifies])
    winner = qual[0] if qual else None
    ties = tuple(c.name for c in qual[1:] if c.heldout_rms <= winner.heldout_rms * (1 + TIE_PCT / 100))
    after_an = None
    if winner is not None:
        at = cands.index(winner)
        fits[winner.name] = st, f = _with_eiv(search, *_converged(search, *fits[winner.name]))
        after_an = analyse(search.series(f.theta, f.speed))
        cands[at] = winner = replace(_refreshed(winner, st, f), removes=_removes(base_an, after_an))
    for name in ties:  # (what next-experiment weighs against the cause: their stds counted as the cause's)
        k = next(i for i, c in enumerate(cands) if c.name == name)
        fits[name] = st_t, f_t = _with_eiv(search, *fits[name])
        cands[k] = _refreshed(cands[k], st_t, f_t)
    _rank(cands, {c.name: i for i, c in enumerate(qual)})
    label = "base model" if not found else "base + " + " + ".join(found)
    rnd = Round(label, base_cv.rms, tuple(cands), winner.name if winner else None, ties, base_an, after_an)
    win_info = (fits[winner.name], cvs[winner.name]) if winner else None
    if not search.first_fits:
        search.first_fits = fits
    return rnd, win_info, (base_st, base_fit, base_cv), ratio


def _converged(search: _Search, st: _Structure, f: OEFit) -> tuple[_Structure, OEFit]:
    """The winner's fit carried to convergence on all the data where its polish stopped at POLISH_NFEV (a screened
    search): the candidates are ranked from a few evaluations beside the screen's answer, the answer reported is
    the optimum."""
    if search.screen is None or f.result.status != 0:
        return st, f
    return st, st._fit(replace(search.packed, w0=f.w0), np.clip(f.result.x, st.lb, st.ub), MAX_NFEV, st.lb, st.ub)


def _with_eiv(search: _Search, st: _Structure, f: OEFit) -> tuple[_Structure, OEFit]:
    """A found effect's fit with its standard errors as fit-load's (docs/fit-load.md): the white noise's
    s^2 (J'J)^-1, its s^2 reduced to what the errors in variables leave, plus their covariance (the restored step
    levels, the shots' rounded starts, an effort log's input noise). The white part alone was 5 to 40 times smaller
    than the found effect's error against the truth on short sets of restored steps
    (tests/test_next_experiment_effects.py)."""
    eiv = level_covariance(st.plant, search.data, f, search.quantum)
    return st, replace(f, result=with_levels(f.result, eiv, search.quantum), eiv=eiv is not None)


def _basis(f: OEFit) -> str:
    """What a fit's standard errors count (:attr:`Candidate.std_basis`)."""
    return "errors in variables" if f.eiv else "white noise"


def _own(st: _Structure, f: OEFit, name: str) -> tuple[dict, dict]:
    """Effect ``name``'s parameters and their stds in fit ``f`` of structure ``st``."""
    k = [i for i, nm in enumerate(st.plant.names) if nm[0] == name]
    return (
        {st.plant.names[i][1]: float(f.result.x[i]) for i in k},
        {st.plant.names[i][1]: float(f.result.std[i]) for i in k},
    )


def _refreshed(c: Candidate, st: _Structure, f: OEFit) -> Candidate:
    """Candidate ``c``'s parameters, stds (and what they count) and in-sample RMS from its fit ``f``."""
    params, stds = _own(st, f, c.name)
    return replace(c, parameters=params, std=stds, rms=f.result.rms, std_basis=_basis(f))


def _by_heldout(qual: list) -> list:
    """Qualifying candidates by held-out error; those equal to the best within SAME_REL (a constant load and
    friction per direction in a rigid model: the same torque, the same numbers to six digits) in the order of
    the fewest parameters of their own, then by name, so that rounding does not choose between them."""
    if not qual:
        return []
    best = min(c.heldout_rms for c in qual)
    return sorted(
        qual, key=lambda c: (max(c.heldout_rms, best * (1 + SAME_REL)), len(effects.get(c.name).params), c.name)
    )


def _screened_restart(search: _Search, st: _Structure, base_fit: OEFit, starts: list) -> OEFit:
    """The base refitted from each of ``starts`` on the screen's experiments, and the one best on all the data
    polished there (a multi-start on a tenth of the data, one fit on all of it)."""
    w_all = replace(search.packed, w0=base_fit.w0)
    xs = [st.fit(search.on_screen(base_fit.w0), x0, None).result.x for x0 in starts]
    best = min(xs, key=lambda x: _sse(st.plant, x, w_all))
    return st.fit(w_all, best, POLISH_NFEV)


def _removes(before: Analysis, after: Analysis) -> tuple[str, ...]:
    """The residual conditions structured before whose eta^2 the extension at least halves."""
    return tuple(
        cn.name for cn in before.conditions if cn.structured and after.condition(cn.name).eta2 <= 0.5 * cn.eta2
    )


def _rank(cands: list, order: dict | None = None) -> None:
    """Sort a round's entries in place: qualifying (in ``order``, by name), then fitted, then the rest; each by
    held-out error, then BIC."""
    order = order or {}
    cands.sort(
        key=lambda c: (
            0 if c.qualifies else 1 if c.status == "fitted" else 2,
            order.get(c.name, 0),
            c.heldout_rms if c.heldout_rms is not None else math.inf,
            c.delta_bic if math.isfinite(c.delta_bic) else math.inf,
        )
    )


def _late_cogging(search: _Search, first: Round, base_info, ratio: float, carried: tuple[str, ...]):
    """Cogging, when the first round left it untried for want of a periodic structure and nothing else explains
    the data: fitted from the period the speed ripple hints at (residuals._detent_hint; at 200 Hz the detents'
    ripple stays below significance though the fit finds them) and judged by the first round's rules against
    its base. Returns (the round with the cogging entry, ((structure, fit), CV) when it qualifies, else None)."""
    entry = next((c for c in first.candidates if c.name == "cogging"), None)
    if entry is None or entry.status == "fitted" or not first.analysis_before.hint[0]:
        return first, None
    base_st, base_fit, base_cv = base_info
    late = copy.copy(search)
    late.ctx = replace(search.ctx, per_rev=first.analysis_before.hint[0])
    if effects.get("cogging").usable(late.ctx) is not None:
        return first, None
    packed = search.packed
    n = int(packed.fitted.sum())
    search.progress(
        f"nothing explains the data: cogging at {late.ctx.per_rev} detents a revolution (the speed "
        f"ripple's hint, p {first.analysis_before.hint[1]:.2g})"
    )
    bic_base = _bic(float(base_fit.result.sse), n, _n_params(base_st.plant, packed), ratio)
    cand, fit = _fit_candidate(
        late,
        base_st.plant.model(base_fit.result.x),
        carried,
        dict(zip(base_st.plant.names, base_fit.result.x)),
        base_fit.w0,
        n,
        ratio,
        bic_base,
        "cogging",
    )
    cv = None
    if fit is not None:
        search.first_fits = {**search.first_fits, "cogging": fit}
        if _cv_top([cand]):
            cv = search.cv(*fit)
            scored = [cand]
            _score(late, scored, base_cv, {"cogging": cv})
            cand = scored[0]
    cands = [c for c in first.candidates if c.name != "cogging"] + [cand]
    _rank(cands)
    if not cand.qualifies:
        return replace(first, candidates=tuple(cands)), None
    st, f = fit = _with_eiv(search, *fit)
    after = analyse(search.series(f.theta, f.speed))
    cands[cands.index(cand)] = replace(_refreshed(cand, st, f), removes=_removes(first.analysis_before, after))
    return replace(first, candidates=tuple(cands), winner="cogging", ties=(), analysis_after=after), (fit, cv)


def compatible(a: str, b: str) -> bool:
    """Can effects ``a`` and ``b`` act in one model? (one two-body layout at most; each base friction term
    taken over by one effect at most)"""
    ea, eb = effects.get(a), effects.get(b)
    return not (
        (ea.needs_two_body and eb.needs_two_body)
        or (ea.replaces_tc and eb.replaces_tc)
        or (ea.replaces_b and eb.replaces_b)
    )


def _pairs(search: _Search, rnd: Round, fits: dict, base_info, ratio: float, found: tuple[str, ...]):
    """When no single effect qualifies: the best PAIR_TOP candidates by BIC fitted jointly, pair by pair, from
    the two single fits' parameters, and judged by the single effects' rules against the same base. Returns
    (the pairs' entries, the winner's (structure, fit), its CV) or (entries, None, None)."""
    base_st, base_fit, base_cv = base_info
    usable = sorted([c for c in rnd.candidates if c.status == "fitted" and fits.get(c.name)], key=lambda c: c.delta_bic)
    ranked = [c for c in usable if not c.negligible][:PAIR_TOP]
    pairs = [(a.name, b.name) for i, a in enumerate(ranked) for b in ranked[i + 1 :] if compatible(a.name, b.name)]
    packed = search.packed
    n = int(packed.fitted.sum())
    # and every other pair whose inverse-dynamics start alone already beats the best single fit: two effects that
    # each look useless alone (friction per direction in its viscous part, beside its Coulomb part) can be the answer
    best_single = min((c.rms for c in usable), default=math.inf) ** 2 * n
    screened: dict = {}  # pair -> (its inverse-dynamics start's SSE, that start), where it beats the best single fit
    for i, a in enumerate(usable):
        for b in usable[i + 1 :]:
            pair = (a.name, b.name)
            if pair in pairs or (b.name, a.name) in pairs or not compatible(*pair):
                continue
            st = _Structure(base_st.plant.base, search.effort, search.ctx, found + pair)
            lin = structure_start(st.plant, search.idim_data)
            if lin is None:
                continue
            x0 = np.clip(lin, st.lb, st.ub)
            # (given up where it passes the best single fit: only a start below it is kept)
            sse = _sse_below(st.plant, x0, search.parts_of(packed), packed.y, best_single)
            if sse < best_single:
                screened[pair] = (sse, x0)
                pairs.append(pair)
    if not pairs:
        return (), None, None
    bic_base = _bic(float(base_fit.result.sse), n, _n_params(base_st.plant, packed), ratio)
    search.progress(
        f"no single effect explains the data: fitting {len(pairs)} pairs: " + ", ".join(" + ".join(p) for p in pairs)
    )

    def fit_pair(pair):
        st = _Structure(base_st.plant.base, search.effort, search.ctx, found + pair)
        single = [dict(zip(fits[o][0].plant.names, fits[o][1].result.x)) for o in pair]
        starts = [np.array([{**single[1 - k], **single[k]}[nm] for nm in st.plant.names]) for k in range(2)]
        # (the load terms of either single fit, each effect from its own; and the pair's inverse-dynamics start,
        # judged already where the pair was screened)
        tried = [(_sse(st.plant, x0, packed), x0) for x0 in (np.clip(x, st.lb, st.ub) for x in starts)]
        if pair in screened:
            tried.append(screened[pair])
        else:
            lin = structure_start(st.plant, search.idim_data)
            if lin is not None:
                x0 = np.clip(lin, st.lb, st.ub)
                tried.append((_sse(st.plant, x0, packed), x0))
        best = min(tried, key=lambda t: t[0])
        try:
            f = st.fit(replace(packed, w0=base_fit.w0), best[1])
        except NoAnswerError as exc:
            return Candidate(" + ".join(pair), f"failed: {exc}", {}, {}), None
        params = {f"{nm[0]}.{nm[1]}": float(v) for nm, v in zip(st.plant.names, f.result.x) if nm[0] in pair}
        stds = {f"{nm[0]}.{nm[1]}": float(v) for nm, v in zip(st.plant.names, f.result.std) if nm[0] in pair}
        neg = any(
            effects.get(e).negligible({nm[1]: v for nm, v in zip(st.plant.names, f.result.x) if nm[0] == e}, search.ctx)
            for e in pair
        )
        cand = Candidate(
            " + ".join(pair),
            "fitted",
            params,
            stds,
            f.result.rms,
            _bic(float(f.result.sse), n, _n_params(st.plant, packed), ratio) - bic_base,
            negligible=neg,
        )
        return cand, (st, f)

    out = list(tasks().map(fit_pair, pairs))
    cands = [c for c, _ in out]
    pfits = {c.name: fit for c, fit in out}
    top = _cv_top(cands)
    cvs = dict(zip([c.name for c in top], tasks().map(lambda c: search.cv(*pfits[c.name]), top)))
    _score(search, cands, base_cv, cvs)
    qual = sorted([c for c in cands if c.qualifies], key=lambda c: c.heldout_rms)
    cands.sort(
        key=lambda c: (
            not c.qualifies,
            c.heldout_rms if c.heldout_rms is not None else math.inf,
            c.delta_bic if math.isfinite(c.delta_bic) else math.inf,
        )
    )
    if not qual:
        return tuple(cands), None, None
    w = qual[0]
    st, f = pfits[w.name] = _with_eiv(search, *pfits[w.name])
    cands[cands.index(w)] = replace(
        w,
        std={
            f"{nm[0]}.{nm[1]}": float(v) for nm, v in zip(st.plant.names, f.result.std) if nm[0] in w.name.split(" + ")
        },
        std_basis=_basis(f),
    )
    return tuple(cands), pfits[w.name], cvs[w.name]


def _n_params(plant: FreeParameters, packed: Packed) -> int:
    """Fitted numbers of a structure for BIC: its parameters, and each shot's start in the slack."""
    return len(plant.names) + (int(np.sum(packed.chain == 0)) if plant.slack else 0)
