"""``steerid import``: a recording set (steerid/1) from the files a bench wrote and an import map.

The rules of docs/recordings.md (docs/recordings.md): a channel's own time base is used unless
the map's ``time`` names one; channels of one experiment on different time bases are an error
naming both unless ``resample`` says onto which and how (nothing is interpolated silently); a
unit the source states must agree with the target column's after ``scale`` unless the map
gives ``scale``; ``window_s`` keeps a span of the record, re-based to 0. The CSVs are written
as ``steerid simulate`` writes them (:func:`steerid.io.writeset.write_set`), with provenance per
experiment, into a temporary folder that is read back under the contract and only then put in
place: a failed import leaves nothing behind.
"""

from __future__ import annotations

import hashlib
import shutil
from pathlib import Path

import numpy as np

from ..version import __version__
from ..core.recording import KINDS
from ..core.simexp import SimExperiment, SimSet
from ..core.units import parse_column
from ..errors import InputError
from .channels import Channel, Source, normal_unit
from .mapping import ExperimentMap, ImportMap, read_map
from .sources import channel, open_source


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _check_unit(ch: Channel, target: str, scale_given: bool, where: str) -> None:
    stated = normal_unit(ch.unit)
    if stated is None or scale_given:
        return
    unit = parse_column(target).unit
    if stated != unit:
        raise InputError(f"{where}: channel '{ch.name}' states unit '{ch.unit}', the target column '{target}' is in "
                         f"'{unit}': give 'scale' (value = scale * raw + offset) or map another column")


def _time_of(src: Source, e: ExperimentMap, ch: Channel, where: str) -> np.ndarray | None:
    if e.time is not None:
        tch = channel(src, e.time.channel, f"{where}: key 'time'")
        _check_unit(tch, "time_s", e.time.scale_given, f"{where}: key 'time'")
        if len(tch.values) != len(ch.values):
            raise InputError(f"{where}: the time channel '{tch.name}' has {len(tch.values)} samples, channel "
                             f"'{ch.name}' {len(ch.values)}: they are not on one time base")
        return e.time.scale * tch.values.astype(float) + e.time.offset
    return ch.time


def _resample(t_from: np.ndarray, v: np.ndarray, t_to: np.ndarray, method: str, name: str, where: str):
    if t_to[0] < t_from[0] - 1e-12 or t_to[-1] > t_from[-1] + 1e-12:
        raise InputError(f"{where}: channel '{name}' covers {t_from[0]:g}..{t_from[-1]:g} s, the time base it is "
                         f"resampled onto {t_to[0]:g}..{t_to[-1]:g} s: cut both with window_s")
    if method == "linear":
        return np.interp(t_to, t_from, v.astype(float))
    k = np.searchsorted(t_from, t_to + 1e-12, side="right") - 1      # the latest sample at or before
    return v[np.clip(k, 0, len(v) - 1)]


def _experiment(src: Source, e: ExperimentMap, where: str) -> SimExperiment:
    w = f"{where}: experiment '{e.id}'"
    chans = [(spec, channel(src, spec.channel, f"{w}: key 'columns.{spec.target}'")) for spec in e.columns]
    for spec, ch in chans:
        _check_unit(ch, spec.target, spec.scale_given, f"{w}: key 'columns.{spec.target}'")
    needs_time = "time" in KINDS[e.kind].columns
    explicit_time = any(parse_column(s.target).quantity == "time" for s, _ in chans)
    times = [_time_of(src, e, ch, w) if needs_time else None for _, ch in chans]
    if needs_time and not explicit_time and any(t is None for t in times):
        ch = chans[[t is None for t in times].index(True)][1]
        raise InputError(f"{w}: channel '{ch.name}' has no time base of its own: name one with "
                         f"'time: {{channel: ...}}' or map a time_s column")
    values = [ch.values for _, ch in chans]
    base = None
    if not explicit_time and any(t is not None for t in times):
        if e.resample is not None:
            to, method = e.resample
            tch = channel(src, to, f"{w}: key 'resample.to'")
            base = _time_of(src, e, tch, w)
            if base is None:
                raise InputError(f"{w}: key 'resample.to': channel '{to}' has no time base to resample onto")
            values = [v if (t is not None and len(t) == len(base) and np.array_equal(t, base)) else
                      _resample(t, v, base, method, ch.name, w) for (_, ch), t, v in zip(chans, times, values)]
        else:
            base = times[0]
            for (_, ch), t in zip(chans[1:], times[1:]):
                if t is None or len(t) != len(base) or not np.array_equal(t, base):
                    raise InputError(f"{w}: channels '{chans[0][1].name}' ({chans[0][1].base}) and '{ch.name}' "
                                     f"({ch.base}) are on different time bases: add 'resample: {{to: CHANNEL, "
                                     f"method: previous | linear}}' (nothing is interpolated silently)")
    n = {len(v) for v in values}
    if len(n) != 1:
        raise InputError(f"{w}: the mapped channels differ in length ({sorted(n)} samples)")
    cols: dict[str, np.ndarray] = {}
    if base is not None:
        cols["time_s"] = base
    for (spec, _), v in zip(chans, values):
        cols[spec.target] = spec.scale * v + spec.offset if (spec.scale != 1.0 or spec.offset != 0.0) else v
    if e.window is not None:
        tname = next((c for c in cols if parse_column(c).quantity == "time"), None)
        if tname is None:
            raise InputError(f"{w}: key 'window_s': the experiment has no time to cut")
        t_all = cols[tname] * (1e-3 if parse_column(tname).unit == "ms" else 1.0)
        a, b = e.window
        if a < t_all[0] - 1e-9 or b > t_all[-1] + 1e-9:
            raise InputError(f"{w}: key 'window_s': [{a:g}, {b:g}] s is outside the record ({t_all[0]:g} to "
                             f"{t_all[-1]:g} s)")
        keep = (t_all >= a - 1e-12) & (t_all <= b + 1e-12)
        cols = {c: v[keep] for c, v in cols.items()}
        for c in cols:
            col = parse_column(c)
            if col.quantity == "time":
                cols[c] = cols[c] - (a * 1e3 if col.unit == "ms" else a)
    prov = {"source": e.source_text, "sha256": _sha256(e.source), "format": src.format,
            "channels": {s.target: {"channel": s.channel, "scale": s.scale, "offset": s.offset,
                                    "unit": ch.unit} for s, ch in chans},
            "time": ({"channel": e.time.channel, "scale": e.time.scale, "offset": e.time.offset} if e.time else
                     ("the channels' own" if base is not None else "mapped column" if explicit_time else "none")),
            "window_s": list(e.window) if e.window else None,
            "resample": {"to": e.resample[0], "method": e.resample[1]} if e.resample else None,
            "imported_by": f"steerid {__version__}"}
    return SimExperiment(e.id, e.kind, e.file, cols, {**e.keys, "provenance": prov})


def build(imap: ImportMap) -> SimSet:
    """The recording set ``imap`` describes, in memory."""
    sources: dict[Path, Source] = {}
    exps = []
    for e in imap.experiments:
        w = f"{imap.path}: experiment '{e.id}'"
        if e.source not in sources:
            sources[e.source] = open_source(e.source, f"{w}: key 'source'")
        exps.append(_experiment(sources[e.source], e, str(imap.path)))
    return SimSet(imap.name, imap.rig, tuple(exps))


def import_set(map_path: Path, out: Path) -> tuple[Path, SimSet]:
    """Read the map, build the set, write it to ``out`` (replaced whole) after reading it back."""
    from ..io.recordings import read_set
    from ..io.atomic import replace_dir, staged_dir
    from ..io.writeset import write_set
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: -o/--out must be a folder for the recording set, not a file")
    imap = read_map(map_path)
    sim = build(imap)
    out.parent.mkdir(parents=True, exist_ok=True)
    stage = staged_dir(out)
    try:
        written = write_set(sim, stage / "set", header=f"imported by steerid {__version__} from {map_path.name}")
        read_set(written)                # what we wrote must read back under the contract
        replace_dir(written, out)
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    return out, sim
