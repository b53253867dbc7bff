"""Which reader opens a file: by its suffix (docs/recordings.md's table)."""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from .channels import Channel, Source


def _readers():
    from .binsrc import read_mdf, read_parquet, read_tdms
    from .matsrc import read_mat
    from .textsrc import read_csv, read_lvm

    return {
        ".csv": read_csv,
        ".txt": read_csv,
        ".lvm": read_lvm,
        ".mat": read_mat,
        ".tdms": read_tdms,
        ".mdf": read_mdf,
        ".mf4": read_mdf,
        ".dat": read_mdf,
        ".parquet": read_parquet,
        ".pq": read_parquet,
    }


SUFFIXES = (".csv", ".txt", ".lvm", ".mat", ".tdms", ".mdf", ".mf4", ".dat", ".parquet", ".pq")


def open_source(path: Path, where: str = "") -> Source:
    """Read ``path`` with the reader its suffix names."""
    pre = f"{where}: " if where else ""
    if not path.exists():
        raise InputError(f"{pre}source file {path} does not exist")
    if not path.is_file():
        raise InputError(f"{pre}source {path} is not a file")
    reader = _readers().get(path.suffix.lower())
    if reader is None:
        raise InputError(f"{pre}{path}: no reader for '{path.suffix}' files (known: {', '.join(SUFFIXES)})")
    try:
        return reader(path)
    except OSError as exc:
        raise InputError(f"{pre}{path}: cannot read: {exc}") from None


def channel(src: Source, name: str, where: str) -> Channel:
    """The channel ``name`` of ``src`` (an error naming ``where`` if there is none)."""
    from .binsrc import get_channel

    return get_channel(src, name, where)
