"""YAML output: physical figures, atomic writes (write a temporary file, then rename)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .atomic import atomic_write_text

__all__ = ["atomic_write_text", "dump", "figure", "parse", "write_yaml"]

# libyaml's parser and emitter where PyYAML was built with it (ten times the pure-Python speed; the same
# documents): reading manifests, models and diagnoses is most of a small command's YAML time
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def parse(text: str) -> Any:
    """The YAML document in ``text`` (safe types only); raises yaml.YAMLError on a syntax error."""
    return yaml.load(text, Loader=_LOADER)


def figure(value: float, unit: str, std: float | None = None, **extra: Any) -> dict:
    """A physical figure ``{value, unit[, std]}`` as docs/cli.md defines it."""
    out: dict[str, Any] = {"value": _plain(value), "unit": unit}
    if std is not None and math.isfinite(std):
        out["std"] = _plain(std)
    out.update({k: _plain(v) for k, v in extra.items()})
    return out


def _plain(v: Any) -> Any:
    """numpy scalars and arrays to plain Python, floats rounded to 6 significant digits."""
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return [_plain(x) for x in v.tolist()]
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, np.integer)):
        return int(v)
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if not math.isfinite(f):
            return None
        return float(f"{f:.6g}")
    return v


def dump(doc: Any) -> str:
    """``doc`` as YAML text (numpy values as plain numbers, keys in order)."""
    return yaml.dump(
        _plain(doc), Dumper=_DUMPER, sort_keys=False, default_flow_style=False, allow_unicode=True, width=100
    )


def write_yaml(path: str | Path, doc: Any, header: str | None = None) -> Path:
    """Write ``doc`` to ``path`` atomically, under ``header`` as comment lines; the path."""
    text = dump(doc)
    if header:
        text = "".join(f"# {line}\n" for line in header.splitlines()) + text
    return atomic_write_text(path, text)
