"""``steerid import``: a recording set (steerid/1) from the files a bench wrote and an import map.

The rules of docs/recordings.md (docs/recordings.md): a channel's own time base is used unless
the map's ``time`` names one; channels of one experiment on different time bases are an error
naming both unless ``resample`` says onto which and how (nothing is interpolated silently); a
unit the source states must agree with the target column's after ``scale`` unless the map
gives ``scale``; ``window_s`` keeps a span of the record, re-based to 0. The CSVs are written
as ``steerid simulate`` writes them (:func:`steerid.io.writeset.write_set`), with provenance per
experiment, into a temporary folder that is read back through the set reader and only then put in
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
from .channels import Channel, Source, iso, normal_unit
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
        raise InputError(
            f"{where}: channel '{ch.name}' states unit '{ch.unit}', the target column '{target}' is in "
            f"'{unit}': give 'scale' (value = scale * raw + offset) or map another column"
        )


def _time_of(src: Source, e: ExperimentMap, ch: Channel, where: str) -> np.ndarray | None:
    if e.time is not None:
        tch = channel(src, e.time.channel, f"{where}: key 'time'")
        _check_unit(tch, "time_s", e.time.scale_given, f"{where}: key 'time'")
        if len(tch.values) != len(ch.values):
            raise InputError(
                f"{where}: the time channel '{tch.name}' has {len(tch.values)} samples, channel "
                f"'{ch.name}' {len(ch.values)}: they are not on one time base"
            )
        return e.time.scale * tch.values.astype(float) + e.time.offset
    return ch.time


def _resample(t_from: np.ndarray, v: np.ndarray, t_to: np.ndarray, method: str, name: str, where: str):
    if t_to[0] < t_from[0] - 1e-12 or t_to[-1] > t_from[-1] + 1e-12:
        raise InputError(
            f"{where}: channel '{name}' covers {t_from[0]:g}..{t_from[-1]:g} s, the time base it is "
            f"resampled onto {t_to[0]:g}..{t_to[-1]:g} s: cut both with window_s"
        )
    if method == "linear":
        return np.interp(t_to, t_from, v.astype(float))
    k = np.searchsorted(t_from, t_to + 1e-12, side="right") - 1  # the latest sample at or before
    return v[np.clip(k, 0, len(v) - 1)]


def _start(src: Source, e: ExperimentMap, ch: Channel, w: str) -> int | None:
    """The absolute start of ``ch``'s time base: the named time channel's when the map names one."""
    if e.time is not None:
        return channel(src, e.time.channel, f"{w}: key 'time'").start_ns
    return ch.start_ns


def _one_clock(src: Source, e: ExperimentMap, chans, times, w: str):
    """The channels' times on one clock: each shifted by its absolute start's offset from the earliest
    start, then all by the earliest sample (the experiment's time 0). A channel with a stated start beside
    one without cannot be placed: an error naming both, never a silent 0."""
    timed = [(ch, t, _start(src, e, ch, w)) for (_, ch), t in zip(chans, times) if t is not None]
    clock = {"start": None, "zero": 0.0, "shift": {}, "ref": None}
    if not timed:
        return times, clock
    stated = [x for x in timed if x[2] is not None]
    if stated and len(stated) != len(timed):
        a = stated[0][0]
        b = next(x[0] for x in timed if x[2] is None)
        raise InputError(
            f"{w}: channel '{a.name}' states its absolute start ({iso(stated[0][2])}), channel "
            f"'{b.name}' none: they cannot be placed on one clock; map channels with one kind of "
            f"time base, or name one with 'time: {{channel: ...}}'"
        )
    ref = min(x[2] for x in stated) if stated else None
    shift = {ch.name: ((s - ref) / 1e9 if ref is not None else 0.0) for ch, _, s in timed}
    zero = min(float(t[0]) + shift[ch.name] for ch, t, _ in timed if len(t))
    clock.update(
        start=(ref + round(zero * 1e9)) if ref is not None else None,
        zero=zero,
        ref=ref,
        shift={k: v - zero for k, v in shift.items()},
    )
    out = []
    for (_, ch), t in zip(chans, times):
        d = clock["shift"].get(ch.name, 0.0) if t is not None else 0.0
        out.append(t + d if (t is not None and d != 0.0) else t)
    return out, clock


def _shift_of(ch: Channel, clock: dict, w: str, key: str) -> float:
    """The shift onto the experiment's clock of a channel that is not itself mapped (resample.to)."""
    if clock["ref"] is None and ch.start_ns is None:
        return -clock["zero"]
    if clock["ref"] is None or ch.start_ns is None:
        raise InputError(
            f"{w}: key '{key}': channel '{ch.name}' and the mapped channels do not share a kind of "
            f"clock (one states an absolute start, the other none)"
        )
    return (ch.start_ns - clock["ref"]) / 1e9 - clock["zero"]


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
        raise InputError(
            f"{w}: channel '{ch.name}' has no time base of its own: name one with "
            f"'time: {{channel: ...}}' or map a time_s column"
        )
    times, clock = _one_clock(src, e, chans, times, w)
    values = [ch.values for _, ch in chans]
    base = None
    if not explicit_time and any(t is not None for t in times):
        if e.resample is not None:
            to, method = e.resample
            tch = channel(src, to, f"{w}: key 'resample.to'")
            base = _time_of(src, e, tch, w)
            if base is None:
                raise InputError(f"{w}: key 'resample.to': channel '{to}' has no time base to resample onto")
            d = clock["shift"][tch.name] if tch.name in clock["shift"] else _shift_of(tch, clock, w, "resample.to")
            base = base + d if d != 0.0 else base
            full = base
            if e.window is not None and not any(parse_column(s.target).unit == "ms" for s, _ in chans):
                keep = (base >= e.window[0] - 1e-12) & (base <= e.window[1] + 1e-12)  # resample the window only
                base = base[keep]
            values = [
                (v if len(base) == len(full) else v[keep])
                if (t is not None and len(t) == len(full) and np.array_equal(t, full))
                else _resample(t, v, base, method, ch.name, w)
                for (_, ch), t, v in zip(chans, times, values)
            ]
        else:
            base = times[0]
            for (_, ch), t in zip(chans[1:], times[1:]):
                if t is None or len(t) != len(base) or not np.array_equal(t, base):
                    raise InputError(
                        f"{w}: channels '{chans[0][1].name}' ({chans[0][1].base}) and '{ch.name}' "
                        f"({ch.base}) are on different time bases: add 'resample: {{to: CHANNEL, "
                        f"method: previous | linear}}' (nothing is interpolated silently)"
                    )
    n = {len(v) for v in values}
    if len(n) != 1:
        raise InputError(f"{w}: the mapped channels differ in length ({sorted(n)} samples)")
    cols: dict[str, np.ndarray] = {}
    if base is not None:
        cols["time_s"] = base
    for (spec, _), v in zip(chans, values):
        cols[spec.target] = spec.scale * v + spec.offset if (spec.scale != 1.0 or spec.offset != 0.0) else v
    if explicit_time:  # a mapped time column counts from its first sample (the file's start)
        tname = next(c for c in cols if parse_column(c).quantity == "time")
        clock["zero"] = float(np.min(cols[tname])) if len(cols[tname]) else 0.0
        if clock["zero"] != 0.0:
            cols[tname] = cols[tname] - clock["zero"]
    if e.window is not None:
        tname = next((c for c in cols if parse_column(c).quantity == "time"), None)
        if tname is None:
            raise InputError(f"{w}: key 'window_s': the experiment has no time to cut")
        t_all = cols[tname] * (1e-3 if parse_column(tname).unit == "ms" else 1.0)
        a, b = e.window
        if a < t_all[0] - 1e-9 or b > t_all[-1] + 1e-9:
            raise InputError(
                f"{w}: key 'window_s': [{a:g}, {b:g}] s is outside the record ({t_all[0]:g} to {t_all[-1]:g} s)"
            )
        keep = (t_all >= a - 1e-12) & (t_all <= b + 1e-12)
        cols = {c: v[keep] for c, v in cols.items()}
        for c in cols:
            col = parse_column(c)
            if col.quantity == "time":
                cols[c] = cols[c] - (a * 1e3 if col.unit == "ms" else a)
    prov = {
        "source": e.source_text,
        "sha256": _sha256(e.source),
        "format": src.format,
        "channels": {
            s.target: {"channel": s.channel, "scale": s.scale, "offset": s.offset, "unit": ch.unit} for s, ch in chans
        },
        "time": (
            {"channel": e.time.channel, "scale": e.time.scale, "offset": e.time.offset}
            if e.time
            else ("the channels' own" if base is not None else "mapped column" if explicit_time else "none")
        ),
        "clock": {
            "start": iso(clock["start"]),
            "zero_s": clock["zero"],
            "channels": {
                sp.target: {"start": iso(ch.start_ns), "offset_s": clock["shift"].get(ch.name, 0.0)} for sp, ch in chans
            },
        },
        "window_s": list(e.window) if e.window else None,
        "resample": {"to": e.resample[0], "method": e.resample[1]} if e.resample else None,
        "imported_by": f"steerid {__version__}",
    }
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


def _in_map_terms(msg: str, written: Path, map_path: Path) -> str:
    """A reader's message about the staged set, in the terms of what the user wrote: the map, its
    experiment and key or column, never the staging folder."""
    for spelled in (str(written / "manifest.yaml"), str(written.resolve() / "manifest.yaml")):
        msg = msg.replace(spelled, str(map_path))
    for spelled in (str(written.resolve()) + "/", str(written) + "/"):
        msg = msg.replace("file " + spelled, "the file it makes, ").replace(spelled, "")
    msg = msg.replace("key 'rig.", "key 'rig: ").replace(
        "missing required key of kind", "missing required key (under the experiment's 'keys') of kind"
    )
    return msg


def import_set(map_path: Path, out: Path) -> tuple[Path, SimSet]:
    """Read the map, build the set, write it to ``out`` (replaced whole, only when steerid wrote it or it
    is new or empty, and never a folder holding the map or a source) after reading it back."""
    from ..io.recordings import read_set
    from ..io.atomic import exclusive, replace_dir, staged_dir
    from ..io.outputs import claim_dir
    from ..io.writeset import write_set

    out = Path(out)
    imap = read_map(map_path)  # reads only; the output is judged with every input known
    claim_dir(out, [map_path, *(e.source for e in imap.experiments)], option="-o/--out")
    with exclusive(out.parent, out):  # from the first read to the rename: a second writer is refused
        sim = build(imap)
        stage = staged_dir(out)
        try:
            written = write_set(
                sim, stage / "set", header=f"imported by steerid {__version__} from {map_path.name}", lock=False
            )
            try:
                read_set(written)  # what we wrote must read back through the reader
            except InputError as exc:
                raise InputError(_in_map_terms(str(exc), written, map_path)) from None
            replace_dir(written, out)
        finally:
            shutil.rmtree(stage, ignore_errors=True)
    return out, sim
