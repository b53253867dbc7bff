"""Two recording sets compared as numbers, not bytes: what another CPU may change in a regenerated set.

A one-ulp difference in a simulation (another BLAS kernel, FMA or not in the JIT's code) can flip the
rounding of an encoder count, or the last printed digit of a float. :func:`set_differences` accepts
exactly that: the same files; manifests equal (as YAML); every CSV with the same header and rows, an
encoder column (``*_counts``) within one count on at most COUNT_ROWS of its rows, any other column
within SET_REL of its largest magnitude.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd
from .yamlio import parse

SET_REL = 1e-6  # of a column's largest magnitude
COUNT_ROWS = 0.01  # share of an encoder column's rows that may differ, by one count


def set_differences(a: str | Path, b: str | Path, documents: Callable | None = None) -> list[str]:
    """Where sets ``a`` and ``b`` differ beyond another CPU's rounding (empty: the same).

    ``documents(x, y, name)`` compares two parsed YAML files (default: equal as parsed)."""
    a, b = Path(a), Path(b)
    fa = {p.relative_to(a) for p in a.rglob("*") if p.is_file()}
    fb = {p.relative_to(b) for p in b.rglob("*") if p.is_file()}
    if fa != fb:
        return [f"files on one side only: {sorted(map(str, fa ^ fb))[:6]}"]
    out: list[str] = []
    for rel in sorted(fa):
        x, y = a / rel, b / rel
        if x.read_bytes() == y.read_bytes():
            continue
        if rel.suffix == ".yaml":
            dx, dy = parse(x.read_text()), parse(y.read_text())
            out += documents(dx, dy, str(rel)) if documents else ([] if dx == dy else [f"{rel}: documents differ"])
        elif rel.suffix == ".csv":
            out += _csv_differences(pd.read_csv(x), pd.read_csv(y), str(rel))
        else:
            out.append(f"{rel}: different bytes")
    return out


def _csv_differences(x: pd.DataFrame, y: pd.DataFrame, name: str) -> list[str]:
    if list(x.columns) != list(y.columns) or len(x) != len(y):
        return [f"{name}: columns or rows differ ({list(x.columns)} x {len(x)} vs {list(y.columns)} x {len(y)})"]
    out = []
    for c in x.columns:
        u, v = x[c].to_numpy(float), y[c].to_numpy(float)
        if c.endswith("_counts"):
            d = np.abs(u - v)
            if d.max() > 1.0 or np.count_nonzero(d) > max(1, COUNT_ROWS * len(d)):
                out.append(f"{name}: column {c}: {np.count_nonzero(d)} rows differ, by up to {d.max():g} counts")
        else:
            scale = max(float(np.max(np.abs(u))), 1e-300)
            d = float(np.max(np.abs(u - v)))
            if d > SET_REL * scale:
                out.append(f"{name}: column {c}: differs by {d:g} (scale {scale:g})")
    return out
