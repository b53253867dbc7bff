"""Which refinement of the load fit to keep: the one best on the free run of experiments it did not see.

A fit can look excellent by its own measure and still be wrong: a windowed (multiple-shooting)
position fit of a long log that ramps over thousands of radians reaches 99.8 % with an inertia
eight times too large, because every window restarts from the logged position and fits its
own speed. So several answers are weighed on the figure a user trusts, MATLAB's ``compare``
(:func:`steerid.core.freerun.free_run`: simulated from each experiment's start, never
restarted), on experiments left out of each answer's fit:

- the output-error fit over windows (the default for long logs; for runs from rest to rest
  each experiment is one shot, so this is already a free-run fit),
- the output-error fit with every experiment simulated whole from its start (only for sets
  with windowed logs),
- the IDIM-LS start itself: a refinement that makes the free-run error worse than its start
  is not accepted.

Each answer is refitted without each fold of experiments (at most :data:`MAX_FOLDS` folds of
whole experiments; an output-error fit by one Gauss-Newton step from its full fit, a real refit
where that step crosses a bound; IDIM-LS exactly) and the fold's experiments are run free at the
refitted parameters. The first answer is kept unless a later one is better by more than
:data:`MARGIN_PCT` points on the median held-out free-run figure *and* settles closer to the
steady speeds the rig ran (the median relative error over every held segment; the steady speed
is b and Tc's, the part a long free run judges, where the transient is J's). Without held
segments the first answer stays: where the base model's structure is wrong (EMPS: viscous
friction that differs by direction), a free-run fit buys its figure with a distorted inertia
(196 kg for EMPS's 95), and the diagnosis, not a refit, is the remedy. With a single experiment
nothing can be held out and the free run of that experiment decides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np

from ..core.freerun import FreeRun, free_run
from ..core.threads import tasks
from ..errors import SteeridError
from ..core.load_data import ExpData
from ..models.params import Model

MAX_FOLDS = 4
MARGIN_PCT = 1.0


@dataclass(frozen=True)
class Answer:
    """One candidate answer of the load fit.

    ``refit(held)`` gives its parameters fitted without the experiments whose ids are in ``held``.
    """

    name: str
    x: np.ndarray
    refit: Callable[[frozenset], np.ndarray]


@dataclass(frozen=True)
class Scored:
    """An answer with its free-run figures (median over experiments of the figure each is judged on)."""

    name: str
    x: tuple[float, ...]
    heldout_free_run_pct: float
    free_run_pct: float
    steady_speed_error: float  # median relative error of the steady speeds (nan: no held segment)
    kept: bool = False
    runs: tuple = field(default=(), repr=False, compare=False)  # the free runs of the full answer, per experiment

    def as_dict(self, names: Sequence[str]) -> dict:
        """The refinement as model.yaml's ``fit.refinement`` lists it."""
        return {
            "name": self.name,
            "parameters": dict(zip(names, self.x)),
            "heldout_free_run_pct": self.heldout_free_run_pct,
            "free_run_pct": self.free_run_pct,
            "steady_speed_error_pct": 100.0 * self.steady_speed_error,
            "kept": self.kept,
        }


def _figure(model: Model, d: ExpData, effort: bool, quantum: float | None) -> tuple[float, list[float], FreeRun]:
    """(the free-run figure, the relative error of every steady speed, the free run) of ``model`` on ``d``."""
    r = free_run(model, d, effort, quantum)
    f = r.figure if math.isfinite(r.figure) else -1e9
    return f, [abs(s.predicted - s.measured) / abs(s.measured) for s in r.steady_speeds if s.measured != 0], r


def folds(ids: Sequence[str]) -> list[frozenset]:
    """Folds of whole experiments: every experiment once, at most MAX_FOLDS folds (none for one experiment)."""
    if len(ids) < 2:
        return []
    k = min(len(ids), MAX_FOLDS)
    return [frozenset(ids[i::k]) for i in range(k)]


def choose(
    answers: Sequence[Answer],
    model_of: Callable[[np.ndarray], Model],
    data: Sequence[ExpData],
    effort: bool,
    quantum: float | None,
) -> tuple[int, tuple[Scored, ...]]:
    """(index of the answer kept, every answer scored), by the rules of the module docstring."""
    ids = [d.id for d in data]
    fl = folds(ids)
    scored = []
    for a in answers:
        full = model_of(a.x)
        runs = list(tasks().map(lambda d: _figure(full, d, effort, quantum), data))  # (free runs side by side)
        inside = [f for f, _, _ in runs]
        steady = [e for _, errs, _ in runs for e in errs]
        if fl:
            held = []
            for f in fl:
                try:
                    m = model_of(np.asarray(a.refit(f), float))
                except (ValueError, np.linalg.LinAlgError, SteeridError):
                    held += [-1e9] * len(f)
                    continue
                held += [
                    r[0] for r in tasks().map(lambda d: _figure(m, d, effort, quantum), [d for d in data if d.id in f])
                ]
        else:
            held = inside
        scored.append(
            Scored(
                a.name,
                tuple(float(v) for v in a.x),
                float(np.median(held)),
                float(np.median(inside)),
                float(np.median(steady)) if steady else math.nan,
                runs=tuple(r for _, _, r in runs),
            )
        )
    best = 0
    for i in range(1, len(scored)):
        s, b = scored[i], scored[best]
        if (
            s.heldout_free_run_pct > b.heldout_free_run_pct + MARGIN_PCT
            and math.isfinite(s.steady_speed_error)
            and s.steady_speed_error < b.steady_speed_error
        ):
            best = i
    out = tuple(replace(s, kept=i == best) for i, s in enumerate(scored))
    return best, out
