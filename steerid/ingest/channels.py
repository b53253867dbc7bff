"""What a source file holds, whatever its format: named channels with a unit and a time base.

Every reader (:mod:`.textsrc`, :mod:`.matsrc`, :mod:`.binsrc`) returns a :class:`Source`;
the import (:mod:`.build`) and the listing (:mod:`.listing`) see nothing else. A reader
whose library is not installed raises :class:`~steerid.errors.InputError` naming the extra
that provides it (:func:`need`).
"""

from __future__ import annotations

import difflib
import importlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError


@dataclass(frozen=True, eq=False)
class Channel:
    """One channel: values, the unit the source states (None: none stated), its own time base."""

    name: str
    values: np.ndarray
    unit: str | None = None
    time: np.ndarray | None = None  # seconds, where the source carries one for this channel
    base: str = "rows"  # the time-base group, as the listing shows it
    start_ns: int | None = None  # the absolute instant of time 0 (ns since 1970 UTC), where the
    # source states one (TDMS wf_start_time, MDF start, datetimes)


@dataclass(frozen=True, eq=False)
class Source:
    """A bench file's channels as ``steerid import`` reads them.

    Attributes
    ----------
    path : Path
        The file.
    format : str
        Its format (csv, lvm, mat, tdms, mdf, parquet).
    channels : dict[str, Channel]
        Channel name (as a map writes it) -> its samples, unit and time base.
    tree : tuple[str, ...]
        A MAT file's variable tree, for ``--list``.
    """

    path: Path
    format: str
    channels: dict[str, Channel]
    tree: tuple[str, ...] = field(default_factory=tuple)  # a MAT file's variable tree

    def channel(self, name: str, where: str) -> Channel:
        """The channel ``name``; an error naming file and channel (and the nearest names) if absent."""
        ch = self.channels.get(name)
        if ch is None:
            near = difflib.get_close_matches(name, list(self.channels), n=3, cutoff=0.5)
            hint = (
                f"; did you mean {', '.join(repr(n) for n in near)}?"
                if near
                else f"; it holds {', '.join(repr(n) for n in list(self.channels)[:8])}"
                + (" ..." if len(self.channels) > 8 else "")
            )
            raise InputError(
                f"{where}: channel '{name}' is not in {self.path}{hint} "
                f"(steerid import --list {self.path} shows every name)"
            )
        return ch


EXTRAS = {"nptdms": "tdms", "asammdf": "mdf", "h5py": "mat73", "pyarrow": "parquet"}


def need(module: str, path: Path, what: str):
    """Import ``module`` for reading ``path``, or say which extra installs it."""
    try:
        return importlib.import_module(module)
    except ImportError:
        extra = EXTRAS.get(module.split(".")[0], "import")
        raise InputError(
            f"{path}: reading {what} needs the Python package '{module.split('.')[0]}': "
            f"pip install 'steerid[{extra}]' (or steerid[import] for every reader)"
        ) from None


# stated unit (lower case, spaces removed) -> the unit token of docs/recordings.md
UNIT_ALIASES = {
    "s": "s",
    "sec": "s",
    "second": "s",
    "seconds": "s",
    "ms": "ms",
    "v": "V",
    "volt": "V",
    "volts": "V",
    "a": "A",
    "amp": "A",
    "amps": "A",
    "ampere": "A",
    "rad": "rad",
    "deg": "deg",
    "°": "deg",
    "degree": "deg",
    "degrees": "deg",
    "rev": "rev",
    "counts": "counts",
    "count": "counts",
    "cnt": "counts",
    "cnts": "counts",
    "inc": "counts",
    "increments": "counts",
    "ticks": "counts",
    "rpm": "rpm",
    "1/min": "rpm",
    "u/min": "rpm",
    "min^-1": "rpm",
    "min-1": "rpm",
    "r/min": "rpm",
    "upm": "rpm",
    "rad/s": "rad_per_s",
    "rad_per_s": "rad_per_s",
    "kg": "kg",
    "n": "N",
    "kn": "kN",
    "mm": "mm",
    "m": "m",
    "nm": "N_m",
    "n·m": "N_m",
    "n*m": "N_m",
    "n.m": "N_m",
    "n_m": "N_m",
    "newtonmeter": "N_m",
}


def normal_unit(stated: str | None) -> str | None:
    """The recordings-format unit token a stated unit means; None when none is stated, the text
    itself when it means none of them."""
    if stated is None:
        return None
    s = str(stated).strip().strip("[]()").strip()
    if not s:
        return None
    return UNIT_ALIASES.get(s.lower().replace(" ", ""), s)


def as_vector(values, where: str) -> np.ndarray:
    """A 1-D float array (an N x 1 or 1 x N matrix is a vector); an error naming ``where`` otherwise."""
    a = np.asarray(values)
    if a.dtype.kind not in "biuf":
        raise InputError(f"{where}: not numeric data (dtype {a.dtype})")
    a = np.squeeze(a)
    if a.ndim == 0:
        a = a.reshape(1)
    if a.ndim != 1:
        raise InputError(f"{where}: a vector expected, not an array of shape {np.shape(values)}")
    return a.astype(np.float64) if a.dtype.kind in "bf" and a.dtype != np.float64 else a


def iso(start_ns: int | None) -> str | None:
    """An absolute start as ISO 8601 text (UTC, to the nanosecond it carries), None for none."""
    if start_ns is None:
        return None
    return str(np.datetime64(int(start_ns), "ns")) + "Z"


def datetime_ns(values, where: str) -> np.ndarray:
    """Datetimes (numpy datetime64, pandas Timestamps, tz-aware or not: taken as UTC) as int64 ns since
    1970; an error naming ``where`` for a missing (NaT) one, which no clock can place."""
    a = np.asarray(values)
    if a.dtype.kind != "M":
        import pandas as pd

        a = pd.to_datetime(pd.Series(values), utc=True).dt.tz_convert(None).to_numpy()
    ns = a.astype("datetime64[ns]").astype(np.int64)
    bad = np.flatnonzero(ns == np.iinfo(np.int64).min)
    if bad.size:
        raise InputError(f"{where}: row {int(bad[0]) + 1} has no time (NaT): a clock cannot place it")
    return ns


def regular_rate(t: np.ndarray | None) -> float | None:
    """The sampling rate of a uniform time base (None: none, or not uniform)."""
    if t is None or len(t) < 2:
        return None
    d = np.diff(t)
    if np.all(d > 0) and (np.max(d) - np.min(d)) <= 1e-6 * np.mean(d):
        return float(1.0 / np.mean(d))
    return None
