"""Binary sources: NI TDMS (npTDMS), ASAM MDF 3/4 (asammdf), Parquet (pyarrow)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from .channels import Channel, Source, as_vector, need


def read_tdms(path: Path) -> Source:
    """``group/channel``; the unit from ``unit_string``; a waveform channel's time from
    ``wf_start_offset`` + n ``wf_increment``."""
    nptdms = need("nptdms", path, "a TDMS file")
    try:
        f = nptdms.TdmsFile.read(path)
    except Exception as exc:                      # npTDMS raises plain ValueError/KeyError on a bad file
        raise InputError(f"{path}: cannot read the TDMS file: {exc}") from None
    chans = {}
    for g in f.groups():
        for c in g.channels():
            name = f"{g.name}/{c.name}"
            props = c.properties
            v = as_vector(c[:], f"{path}: channel '{name}'")
            t, base = None, f"group {g.name} (no time base)"
            if "wf_increment" in props:
                inc, off = float(props["wf_increment"]), float(props.get("wf_start_offset", 0.0))
                t = off + np.arange(len(v)) * inc
                base = f"waveform: start {off:g} s, increment {inc:g} s"
            unit = props.get("unit_string")
            chans[name] = Channel(name, v, str(unit) if unit not in (None, "") else None, t, base)
    return Source(path, "tdms", chans)


def read_mdf(path: Path) -> Source:
    """The channel name (``name@group`` where a name repeats, always accepted); the unit and the
    timestamps of its group's master channel."""
    asammdf = need("asammdf", path, "an MDF file")
    try:
        mdf = asammdf.MDF(path)
    except Exception as exc:                      # asammdf raises MdfException and plain errors alike
        raise InputError(f"{path}: cannot read the MDF file: {exc}") from None
    chans = {}
    try:
        masters = {g: m for g, m in mdf.masters_db.items()}
        for name, entries in mdf.channels_db.items():
            for gi, ci in entries:
                if masters.get(gi) == ci:
                    continue                       # the group's time channel
                sig = mdf.get(name, group=gi, index=ci)
                v = as_vector(sig.samples, f"{path}: channel '{name}@{gi}'")
                t = np.asarray(sig.timestamps, float)
                ch = Channel(f"{name}@{gi}", v, str(sig.unit) or None, t, f"group {gi}")
                chans[f"{name}@{gi}"] = ch
        names = {}
        for key in chans:
            names.setdefault(key.rsplit("@", 1)[0], []).append(key)
        for plain, keys in names.items():
            if len(keys) == 1:                     # a unique name needs no @group
                ch = chans.pop(keys[0])
                chans[plain] = Channel(plain, ch.values, ch.unit, ch.time, ch.base)
    finally:
        mdf.close()
    return Source(path, "mdf", chans)


def read_parquet(path: Path) -> Source:
    """The column name; the unit from the field's metadata key ``unit``."""
    need("pyarrow", path, "a Parquet file")
    import pyarrow.parquet as pq
    try:
        table = pq.read_table(path)
    except Exception as exc:                      # pyarrow raises ArrowInvalid on a bad file
        raise InputError(f"{path}: cannot read the Parquet file: {exc}") from None
    chans = {}
    for field in table.schema:
        meta = field.metadata or {}
        unit = meta.get(b"unit") or meta.get(b"units")
        v = as_vector(table.column(field.name).to_numpy(), f"{path}: column '{field.name}'")
        chans[field.name] = Channel(field.name, v, unit.decode() if unit else None, None, "rows")
    return Source(path, "parquet", chans)


def get_channel(src: Source, spec: str, where: str) -> Channel:
    """``src.channel`` that also accepts ``name@group`` for a name that is unique (MDF)."""
    if spec not in src.channels and "@" in spec and src.format == "mdf":
        plain, group = spec.rsplit("@", 1)
        ch = src.channels.get(plain)
        if ch is not None and ch.base == f"group {group}":
            return ch
    return src.channel(spec, where)
