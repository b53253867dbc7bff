"""What both plans share: their common fields and the greedy choice (the candidate that most lowers the
criterion per second of rig time)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Sequence, TypeVar

import numpy as np

from ..errors import InputError

C = TypeVar("C")


@dataclass(frozen=True, eq=False)
class PlanBase:
    """What every plan holds: the parameters, their values, the std now and predicted after, the candidates
    chosen (in order), the criterion before and after, the budget and the rig time used."""

    names: tuple[str, ...]
    values: np.ndarray
    std_now: np.ndarray
    std_after: np.ndarray
    chosen: tuple
    criterion_now: float
    criterion_after: float
    budget_s: float
    used_s: float


def check_budget(budget_s) -> float:
    """``budget_s`` as seconds of rig time, or InputError naming it."""
    if (
        isinstance(budget_s, bool)
        or not isinstance(budget_s, (int, float))
        or not (budget_s > 0)
        or not math.isfinite(budget_s)
    ):
        raise InputError(f"budget_s: a positive number of seconds, not {budget_s!r}")
    return float(budget_s)


def greedy(
    cands: Sequence[C],
    criterion: Callable[[list], float],
    seconds: Callable[[C], float],
    budget_s: float,
    chosen: Sequence[C] = (),
    used: float = 0.0,
    max_steps: int = 12,
    min_gain: float = 0.01,
    tiebreak: Callable[[list], float] | None = None,
    pairs: bool = False,
) -> tuple[list[C], float, float]:
    """Add candidates to ``chosen`` one at a time, each the one whose criterion drop per second is largest,
    while the budget allows and a step lowers the criterion by at least ``min_gain`` of it; a candidate may
    be taken again (replicates). Between candidates whose drop per second is the same (to 1e-9 of the
    criterion: each lowers another parameter below the worst, which is then the same for all), the one with
    the lowest ``tiebreak`` of the plan. With ``pairs``, where no single candidate gains enough, the best pair
    (by drop per second) is taken if it does: two parameters nearly tied for the worst need two different
    experiments before the worst falls. Returns (chosen, seconds used, criterion after).

    Examples
    --------
    >>> greedy([1.0, 2.0], lambda ch: 10.0 / (1 + sum(ch)), lambda c: c, 3.0)
    ([1.0, 1.0, 1.0], 3.0, 2.5)
    """
    chosen = list(chosen)
    crit = criterion(chosen)
    singles = [(c,) for c in cands]
    doubles = [(c1, c2) for i, c1 in enumerate(cands) for c2 in cands[i:]] if pairs else []
    for _ in range(max_steps):
        best = _best(singles, criterion, seconds, budget_s - used, chosen, crit, tiebreak)
        if (best is None or crit - best[2] < min_gain * crit) and doubles:
            best = _best(doubles, criterion, seconds, budget_s - used, chosen, crit, tiebreak)
        if best is None or crit - best[2] < min_gain * crit:
            break
        _, add, crit = best
        chosen += add
        used += sum(seconds(c) for c in add)
    return chosen, used, crit


def _best(options, criterion, seconds, left: float, chosen: list, crit: float, tiebreak=None):
    """(drop per second, the option, criterion after) of the option (a tuple of candidates) that lowers
    ``criterion`` most per second within ``left`` seconds (equal drops, to 1e-9 of the criterion: the lower
    ``tiebreak``), or None."""
    best = None
    tie = 1e-9 * crit if tiebreak is not None else 0.0
    for opt in options:
        sec = sum(seconds(c) for c in opt)
        if sec > left + 1e-9:
            continue
        new = criterion(chosen + list(opt))
        gain = (crit - new) / sec
        if best is None or gain > best[0] + tie:
            best = (gain, opt, new)
        elif (
            tiebreak is not None
            and gain >= best[0] - tie
            and tiebreak(chosen + list(opt)) < tiebreak(chosen + list(best[1]))
        ):
            best = (gain, opt, new)
    return best
