"""Short reprs for the steps' value objects (MotorFit, LoadFit, Diagnosis, ...): a notebook or a traceback shows
each field in a few characters (an array by its shape, a long list by its length, a nested result by its type)
instead of every sample it holds."""

from __future__ import annotations

import dataclasses

import numpy as np

LIMIT = 2000  # characters of a value object's repr at most


def _brief(v) -> str:
    if isinstance(v, np.ndarray):
        return f"array(shape={v.shape})"
    if isinstance(v, float):
        return f"{v:.6g}"
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return f"{type(v).__name__}(...)"
    if isinstance(v, (list, tuple)) and (len(v) > 6 or any(not isinstance(x, (int, float, str)) for x in v)):
        return f"<{type(v).__name__} of {len(v)}>"
    if isinstance(v, dict) and len(v) > 6:
        return f"<dict of {len(v)}>"
    r = repr(v)
    return r if len(r) <= 120 else r[:117] + "..."


def short_repr(obj) -> str:
    """``Name(field=..., ...)`` of a dataclass instance, each field brief, at most LIMIT characters.

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class Fit:
    ...     x: np.ndarray
    ...     rms: float
    ...     __repr__ = short_repr
    >>> Fit(np.zeros(10000), 0.1234567891)
    Fit(x=array(shape=(10000,)), rms=0.123457)
    """
    parts = [f"{f.name}={_brief(getattr(obj, f.name))}" for f in dataclasses.fields(obj) if f.repr]
    text = f"{type(obj).__name__}({', '.join(parts)})"
    return text if len(text) <= LIMIT else text[: LIMIT - 4] + " ...)"
