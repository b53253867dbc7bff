"""Binary sources: NI TDMS (npTDMS), ASAM MDF 3/4 (asammdf), Parquet (pyarrow)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from .channels import Channel, Source, as_vector, datetime_ns, need


MAX_VALUES = 250_000_000  # values one binary source may hold (2 GiB as float64), checked before reading


def read_tdms(path: Path) -> Source:
    """``group/channel``; the unit from ``unit_string``; a waveform channel's time from
    ``wf_start_offset`` + n ``wf_increment``, its absolute start from ``wf_start_time``."""
    nptdms = need("nptdms", path, "a TDMS file")
    try:
        f = nptdms.TdmsFile.read(path)
    except Exception as exc:  # npTDMS raises plain ValueError/KeyError on a bad file
        raise InputError(f"{path}: cannot read the TDMS file: {exc}") from None
    chans = {}
    for g in f.groups():
        for c in g.channels():
            name = f"{g.name}/{c.name}"
            props = c.properties
            v = as_vector(c[:], f"{path}: channel '{name}'")
            t, base, start = None, f"group {g.name} (no time base)", None
            if "wf_increment" in props:
                inc, off = float(props["wf_increment"]), float(props.get("wf_start_offset", 0.0))
                t = off + np.arange(len(v)) * inc
                base = f"waveform: increment {inc:g} s"
                if "wf_start_time" in props:
                    start = int(
                        datetime_ns([props["wf_start_time"]], f"{path}: channel '{name}': property 'wf_start_time'")[0]
                    )
            unit = props.get("unit_string")
            chans[name] = Channel(name, v, str(unit) if unit not in (None, "") else None, t, base, start)
    return Source(path, "tdms", chans)


def read_mdf(path: Path) -> Source:
    """The channel name (``name@group`` where a name repeats, always accepted); the unit and the
    timestamps of its group's master channel."""
    asammdf = need("asammdf", path, "an MDF file")
    try:
        mdf = asammdf.MDF(path)
    except Exception as exc:  # asammdf raises MdfException and plain errors alike
        raise InputError(f"{path}: cannot read the MDF file: {exc}") from None
    chans = {}
    try:
        start = _mdf_start(mdf, path)
        masters = {g: m for g, m in mdf.masters_db.items()}
        for name, entries in mdf.channels_db.items():
            for gi, ci in entries:
                if masters.get(gi) == ci:
                    continue  # the group's time channel
                sig = mdf.get(name, group=gi, index=ci)
                v = as_vector(sig.samples, f"{path}: channel '{name}@{gi}'")
                t = np.asarray(sig.timestamps, float)
                ch = Channel(f"{name}@{gi}", v, str(sig.unit) or None, t, f"group {gi}", start)
                chans[f"{name}@{gi}"] = ch
        names = {}
        for key in chans:
            names.setdefault(key.rsplit("@", 1)[0], []).append(key)
        for plain, keys in names.items():
            if len(keys) == 1:  # a unique name needs no @group
                ch = chans.pop(keys[0])
                chans[plain] = Channel(plain, ch.values, ch.unit, ch.time, ch.base, ch.start_ns)
    finally:
        mdf.close()
    return Source(path, "mdf", chans)


def _mdf_start(mdf, path: Path) -> int | None:
    """The measurement's start (the header's start time; every group's timestamps count from it)."""
    st = getattr(mdf.header, "start_time", None)
    if st is None:
        return None
    return int(datetime_ns([st], f"{path}: the header's start time")[0])


def read_parquet(path: Path) -> Source:
    """The column name (pandas' index under its name, ``index`` when unnamed); the unit from the field's
    metadata key ``unit``. A datetime column (or DatetimeIndex) is the time base of the other columns
    when it is the only one, its first value their absolute start; as a channel it reads as seconds
    from that start."""
    need("pyarrow", path, "a Parquet file")
    import pyarrow.parquet as pq
    import pyarrow.types as pat

    try:
        meta = pq.ParquetFile(path).metadata
        values = meta.num_rows * meta.num_columns
        if values > MAX_VALUES:
            raise InputError(
                f"{path}: {meta.num_rows:,} rows x {meta.num_columns} columns: steerid imports at most "
                f"{MAX_VALUES:,} values from one file ({MAX_VALUES * 8 / 2**30:.0f} GiB as float64); "
                f"write the log as several files or cut it with window_s after splitting"
            )
        table = pq.read_table(path)
    except InputError:
        raise
    except Exception as exc:  # pyarrow raises ArrowInvalid on a bad file
        raise InputError(f"{path}: cannot read the Parquet file: {exc}") from None
    names = _pandas_names(table.schema)
    stamps = [f.name for f in table.schema if pat.is_timestamp(f.type) or pat.is_date(f.type)]
    clock = None
    if len(stamps) == 1:
        ns = datetime_ns(table.column(stamps[0]).to_numpy(), f"{path}: column '{names.get(stamps[0], stamps[0])}'")
        clock = ((ns - ns[0]) / 1e9, int(ns[0]), f"column '{names.get(stamps[0], stamps[0])}'")
    chans = {}
    for field in table.schema:
        meta = field.metadata or {}
        unit = meta.get(b"unit") or meta.get(b"units")
        name = names.get(field.name, field.name)
        where = f"{path}: column '{name}'"
        if field.name in stamps:
            ns = datetime_ns(table.column(field.name).to_numpy(), where)
            rel = (ns - ns[0]) / 1e9
            chans[name] = Channel(name, rel, "s", rel, "datetimes (the rows' clock)", int(ns[0]))
            continue
        v = as_vector(table.column(field.name).to_numpy(), where)
        if clock is not None:
            chans[name] = Channel(name, v, unit.decode() if unit else None, clock[0], clock[2], clock[1])
        else:
            chans[name] = Channel(name, v, unit.decode() if unit else None, None, "rows")
    return Source(path, "parquet", chans)


def _pandas_names(schema) -> dict[str, str]:
    """pandas' stored index columns under the names a user knows: the index's own name, else ``index``."""
    meta = schema.pandas_metadata or {}
    out = {}
    for k, col in enumerate(meta.get("index_columns", [])):
        if isinstance(col, str):
            own = next((c.get("name") for c in meta.get("columns", []) if c.get("field_name") == col), None)
            if col.startswith("__index_level_"):
                out[col] = own if own is not None else ("index" if k == 0 else f"index_{k}")
    return out


def get_channel(src: Source, spec: str, where: str) -> Channel:
    """``src.channel`` that also accepts ``name@group`` for a name that is unique (MDF)."""
    if spec not in src.channels and "@" in spec and src.format == "mdf":
        plain, group = spec.rsplit("@", 1)
        ch = src.channels.get(plain)
        if ch is not None and ch.base == f"group {group}":
            return ch
    return src.channel(spec, where)
