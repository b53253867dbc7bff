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
    name: str
    rig: dict[str, Any]
    experiments: tuple[SimExperiment, ...]


def get_key(exp: dict, key: str, where: str, default: Any = None, kind: type = float) -> Any:
    if key not in exp:
        if default is None:
            raise InputError(f"{where}: key '{key}': missing required key")
        return default
    v = exp[key]
    try:
        if kind is list:
            if not isinstance(v, list) or not v:
                raise TypeError
            return [float(x) for x in v]
        if isinstance(v, bool):
            raise TypeError
        out = kind(v)
        if isinstance(out, float) and not math.isfinite(out):
            raise TypeError
        return out
    except (TypeError, ValueError):
        raise InputError(f"{where}: key '{key}': {'a non-empty list of numbers' if kind is list else 'a number'} "
                         f"expected, not {v!r}") from None
