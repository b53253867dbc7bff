"""One simulated experiment and set, and the plan-key reader every generator uses."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import InputError


@dataclass(frozen=True)
class SimExperiment:
    """One simulated experiment: manifest entry and columns (header -> values as written)."""

    id: str
    kind: str
    file: str
    columns: dict[str, np.ndarray]
    keys: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class SimSet:
    """A simulated recording set, ready to be written.

    Attributes
    ----------
    name : str
        The set's name.
    rig : dict[str, Any]
        The manifest's rig block.
    experiments : tuple[SimExperiment, ...]
        The experiments with their columns and keys.
    """

    name: str
    rig: dict[str, Any]
    experiments: tuple[SimExperiment, ...]


MAX_PLAN_VALUE = 1e9  # no plan key (durations, rates, voltages, masses in SI) is larger in any rig
MAX_PLAN_COUNT = 10_000  # items of a list, trials of a step


def get_key(exp: dict, key: str, where: str, default: Any = None, kind: type = float) -> Any:
    """A plan key: a finite number (or a non-empty list of them, or an int) of at most
    ``MAX_PLAN_VALUE`` in magnitude; an error naming ``where`` and the key otherwise."""
    if key not in exp:
        if default is None:
            raise InputError(f"{where}: key '{key}': missing required key")
        return default
    v = exp[key]
    what = "a non-empty list of numbers" if kind is list else "a whole number" if kind is int else "a number"
    try:
        if kind is list:
            if not isinstance(v, list) or not v or len(v) > MAX_PLAN_COUNT or any(isinstance(x, bool) for x in v):
                raise TypeError
            out = [float(x) for x in v]
            if not all(math.isfinite(x) and abs(x) <= MAX_PLAN_VALUE for x in out):
                raise TypeError
            return out
        if isinstance(v, bool) or (kind is int and not isinstance(v, int)):
            raise TypeError
        out = kind(v)
        if not math.isfinite(out) or abs(out) > (MAX_PLAN_COUNT if kind is int else MAX_PLAN_VALUE):
            raise TypeError
        return out
    except (TypeError, ValueError, OverflowError):
        raise InputError(
            f"{where}: key '{key}': {what} expected (at most {MAX_PLAN_VALUE:g} in magnitude), not {v!r}"
        ) from None


def number_pairs(
    v: Any, at: str, pair: str, limit: float = MAX_PLAN_VALUE, max_items: int = MAX_PLAN_COUNT
) -> list[tuple[float, float]]:
    """A non-empty list (of at most ``max_items``) of ``[a, b]`` pairs of finite numbers of at most
    ``limit`` in magnitude, as floats; else an error ``{at}: a list of {pair} pairs expected``."""
    ok = (
        isinstance(v, list)
        and 0 < len(v) <= max_items
        and all(
            isinstance(p, list)
            and len(p) == 2
            and all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and abs(x) <= limit
                for x in p
            )
            for p in v
        )
    )
    if not ok:
        raise InputError(f"{at}: a list of {pair} pairs expected (finite, at most {limit:g}), not {v!r}")
    return [(float(a), float(b)) for a, b in v]
