"""The import map (format steerid-import/1, docs/recordings.md): parsed and checked at its boundary.

Every error names the map, the experiment and the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..core.recording import KINDS
from ..core.units import explain_bad_column, parse_column
from ..errors import InputError
from ..io.recordings import load_yaml

MAP_FORMAT = "steerid-import/1"
EXP_KEYS = {"id", "kind", "source", "window_s", "time", "columns", "keys", "resample", "file"}
METHODS = ("previous", "linear")


@dataclass(frozen=True)
class ColumnSpec:
    """One target column of an import map: channel, scale and offset.

    Attributes
    ----------
    target : str
        The column (quantity_unit).
    channel : str
        The source channel.
    scale : float
        value = scale * raw + offset.
    offset : float
        See scale.
    scale_given : bool
        Whether the map gave the scale (a unit that disagrees is then accepted).
    """

    target: str  # quantity_unit
    channel: str
    scale: float = 1.0
    offset: float = 0.0
    scale_given: bool = False


@dataclass(frozen=True)
class ExperimentMap:
    """One experiment of an import map.

    Attributes
    ----------
    id : str
        The experiment's id.
    kind : str
        Its kind.
    source : Path
        The source file, resolved.
    source_text : str
        The source as the map writes it.
    columns : tuple[ColumnSpec, ...]
        The columns to write.
    window : tuple[float, float] | None
        (start, end) s of the source, or None.
    time : ColumnSpec | None
        The channel that holds the time, or None.
    resample : tuple[str, str] | None
        (onto channel, method), or None.
    keys : dict[str, Any]
        The kind's keys, copied as written.
    file : str
        Where the CSV goes in the set.
    """

    id: str
    kind: str
    source: Path  # resolved
    source_text: str  # as the map writes it
    columns: tuple[ColumnSpec, ...]
    window: tuple[float, float] | None = None
    time: ColumnSpec | None = None
    resample: tuple[str, str] | None = None  # (onto channel, method)
    keys: dict[str, Any] = field(default_factory=dict)
    file: str = ""


@dataclass(frozen=True)
class ImportMap:
    """An import map (``steerid-import/1``) as parsed.

    Attributes
    ----------
    path : Path
        The map's file.
    name : str
        The set's name.
    rig : dict[str, Any]
        The rig block.
    experiments : tuple[ExperimentMap, ...]
        The experiments to write.
    """

    path: Path
    name: str
    rig: dict[str, Any]
    experiments: tuple[ExperimentMap, ...]


def _number(v, where: str, nonzero: bool = False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (nonzero and v == 0):
        raise InputError(f"{where}: {'a non-zero' if nonzero else 'a'} finite number expected, not {v!r}")
    return float(v)


def _channel_spec(target: str, spec, where: str) -> ColumnSpec:
    if isinstance(spec, str):
        return ColumnSpec(target, spec)
    if not isinstance(spec, dict) or not isinstance(spec.get("channel"), str) or not spec["channel"]:
        raise InputError(f"{where}: a mapping with a 'channel' name expected, not {spec!r}")
    bad = set(spec) - {"channel", "scale", "offset"}
    if bad:
        raise InputError(f"{where}: unknown key(s) {', '.join(sorted(map(str, bad)))} (known: channel, scale, offset)")
    return ColumnSpec(
        target,
        spec["channel"],
        _number(spec["scale"], f"{where}.scale", nonzero=True) if "scale" in spec else 1.0,
        _number(spec["offset"], f"{where}.offset") if "offset" in spec else 0.0,
        "scale" in spec,
    )


def _experiment(e, k: int, where: str, base: Path, seen: set) -> ExperimentMap:
    if not isinstance(e, dict):
        raise InputError(f"{where}: experiments[{k}]: a mapping expected, not {e!r}")
    eid = e.get("id")
    if not isinstance(eid, str) or not eid.strip() or "/" in eid or eid in (".", ".."):
        raise InputError(f"{where}: experiments[{k}]: key 'id': a name (no '/') expected, not {eid!r}")
    w = f"{where}: experiment '{eid}'"
    if eid in seen:
        raise InputError(f"{w}: key 'id': used twice")
    seen.add(eid)
    bad = set(e) - EXP_KEYS
    if bad:
        raise InputError(
            f"{w}: unknown key(s) {', '.join(sorted(map(str, bad)))} (known: {', '.join(sorted(EXP_KEYS))})"
        )
    kind = e.get("kind")
    if not isinstance(kind, str) or kind not in KINDS:
        raise InputError(f"{w}: key 'kind': {kind!r} is not a kind of docs/recordings.md ({', '.join(KINDS)})")
    src = e.get("source")
    if not isinstance(src, str) or not src.strip():
        raise InputError(f"{w}: key 'source': a file path (relative to the map) expected, not {src!r}")
    cols = e.get("columns")
    if not isinstance(cols, dict) or not cols:
        raise InputError(f"{w}: key 'columns': a mapping of target column (quantity_unit) to channel expected")
    specs = []
    for target, spec in cols.items():
        if not isinstance(target, str) or parse_column(target) is None:
            raise InputError(f"{w}: key 'columns.{target}': {explain_bad_column(str(target))}")
        specs.append(_channel_spec(target, spec, f"{w}: key 'columns.{target}'"))
    window = None
    if "window_s" in e:
        win = e["window_s"]
        if not isinstance(win, list) or len(win) != 2:
            raise InputError(f"{w}: key 'window_s': [start_s, end_s] expected, not {win!r}")
        a, b = (_number(x, f"{w}: key 'window_s'") for x in win)
        if not a < b:
            raise InputError(f"{w}: key 'window_s': the start {a:g} s must be before the end {b:g} s")
        window = (a, b)
    time = None
    if "time" in e:
        time = _channel_spec("time_s", e["time"], f"{w}: key 'time'")
    resample = None
    if "resample" in e:
        r = e["resample"]
        if not isinstance(r, dict) or not isinstance(r.get("to"), str) or r.get("method", "previous") not in METHODS:
            raise InputError(f"{w}: key 'resample': {{to: CHANNEL, method: previous | linear}} expected, not {r!r}")
        resample = (r["to"], r.get("method", "previous"))
    keys = e.get("keys") or {}
    if not isinstance(keys, dict):
        raise InputError(f"{w}: key 'keys': a mapping of the kind's keys expected, not {keys!r}")
    clash = set(keys) & {"file", "kind", "id", "provenance"}
    if clash:
        raise InputError(f"{w}: key 'keys': {', '.join(sorted(clash))} cannot be set there")
    group = KINDS[kind].group
    fname = e.get("file", f"{group}/{eid}.csv")
    if (
        not isinstance(fname, str)
        or not fname.endswith(".csv")
        or fname.startswith(("/", ".."))
        or ".." in Path(fname).parts
    ):
        raise InputError(f"{w}: key 'file': a relative path ending in .csv expected, not {fname!r}")
    return ExperimentMap(
        eid, kind, (base / src).resolve(), src, tuple(specs), window, time, resample, dict(keys), fname
    )


def read_map(path: Path) -> ImportMap:
    """Parse and check the import map at ``path``."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: import map does not exist" if not path.exists() else f"{path}: not a file")
    doc = load_yaml(path, "import map")
    where = str(path)
    if not isinstance(doc, dict):
        raise InputError(f"{where}: an import map must be a YAML mapping with keys format, name, rig, experiments")
    if doc.get("format") != MAP_FORMAT:
        raise InputError(f"{where}: key 'format': must be '{MAP_FORMAT}', not {doc.get('format')!r}")
    name = doc.get("name")
    if not isinstance(name, str) or not name.strip() or "\n" in name:
        raise InputError(f"{where}: key 'name': a one-line name expected, not {name!r}")
    rig = doc.get("rig") or {}
    if not isinstance(rig, dict):
        raise InputError(f"{where}: key 'rig': a mapping expected, not {rig!r}")
    exps = doc.get("experiments")
    if not isinstance(exps, list) or not exps:
        raise InputError(f"{where}: key 'experiments': a non-empty list expected")
    seen: set = set()
    out = tuple(_experiment(e, k, where, path.parent, seen) for k, e in enumerate(exps))
    files = [e.file for e in out]
    dup = {f for f in files if files.count(f) > 1}
    if dup:
        raise InputError(f"{where}: two experiments would write the same file {sorted(dup)[0]}")
    return ImportMap(path, name, dict(rig), out)
