"""Where steerid may write: output folders that are never someone else's, files that are not inputs.

A folder steerid writes (a recording set of ``simulate`` or ``import``, batch's results, a
``--report`` folder) carries a marker file, :data:`MARKER`. steerid replaces or writes into a
folder only when it is new, empty or carries that marker; a folder holding anything else, a
folder that holds an input of the same run, the current folder and its parents, and the home
folder are refused with :class:`~steerid.errors.InputError` (exit 2) naming it, before anything is
computed, and nothing in them is touched (docs/cli.md, "Output folders").

A single output file (``-o motor.yaml``) is refused when it is an input of the same run, a
folder, or an existing file that steerid did not write (its first line is not steerid's header).

Examples
--------
>>> from pathlib import Path
>>> import tempfile
>>> d = Path(tempfile.mkdtemp())
>>> (d / "notes.txt").write_text("mine")
4
>>> try:
...     claim_dir(d, option="-o/--out")
... except Exception as exc:
...     print(type(exc).__name__)
InputError
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Iterable

from ..errors import InputError

MARKER = ".steerid"
MARKER_TEXT = (
    "This folder was written by steerid. steerid may replace it or write into it;\n"
    "remove this file to keep steerid from touching the folder again.\n"
)
_STAGING = ".steerid-"  # staging names of io.atomic: leftovers of steerid's own writers


def _resolved(p: str | Path) -> Path:
    return Path(os.path.abspath(Path(p).expanduser())).resolve()


def is_marked(folder: str | Path) -> bool:
    """True when ``folder`` carries steerid's marker (steerid wrote it)."""
    return (Path(folder) / MARKER).is_file()


def mark(folder: str | Path) -> Path:
    """Put steerid's marker in ``folder`` (made if need be); returns the folder."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    m = folder / MARKER
    if not m.is_file():
        m.write_text(MARKER_TEXT, encoding="utf-8")
    return folder


def _foreign(folder: Path) -> list[str]:
    """The entries of ``folder`` that steerid did not write (none when it is marked): not its staging
    leftovers, not a file with steerid's header (``-o results/motor.yaml --report results``)."""
    if is_marked(folder):
        return []
    return sorted(
        p.name for p in folder.iterdir() if _STAGING not in p.name and not (p.is_file() and _written_by_steerid(p))
    )


def claim_dir(path: str | Path, inputs: Iterable[str | Path | None] = (), option: str = "--out") -> Path:
    """Check that steerid may replace or write into folder ``path``; raise InputError naming it if not.

    Parameters
    ----------
    path : str or Path
        The output folder the user gave.
    inputs : iterable of paths
        The inputs of the same run (files or folders; ``None`` entries are skipped): a folder
        that is one of them or holds one is refused.
    option : str
        The option the folder was given with, for the message.

    Returns
    -------
    Path
        ``path`` as given.
    """
    given = Path(path)
    p = _resolved(given)
    head = f"{option} {given}"
    if p.exists() and not p.is_dir():
        raise InputError(f"{head}: is a file, not a folder; give a folder for the output")
    cwd = _resolved(Path.cwd())
    if p == cwd or p in cwd.parents:
        raise InputError(
            f"{head}: is the current folder or one of its parents; steerid never replaces or writes "
            f"into those; give a new folder, e.g. {option} out"
        )
    home = _resolved(Path.home())
    if p == home or p in home.parents:
        raise InputError(f"{head}: is the home folder or one of its parents; give a new folder below it")
    for i in inputs:
        if i is None:
            continue
        ip = _resolved(i)
        if ip == p or p in ip.parents:
            raise InputError(
                f"{head}: holds an input of this run ({i}); steerid never writes where its inputs "
                f"are; give a new folder"
            )
    if p.is_dir():
        foreign = _foreign(p)
        if foreign:
            shown = ", ".join(foreign[:4]) + (f" and {len(foreign) - 4} more" if len(foreign) > 4 else "")
            raise InputError(
                f"{head}: the folder holds files steerid did not write ({shown}); steerid replaces "
                f"or writes into a folder only when it is empty or steerid wrote it (marker "
                f"{MARKER}); give a new folder, or empty this one yourself"
            )
    return given


def claim_file(path: str | Path, inputs: Iterable[str | Path | None] = (), option: str = "-o/--out") -> Path:
    """Check that steerid may write file ``path``: not an input of the run, not a folder, not a
    file steerid did not write. Raises InputError naming it."""
    given = Path(path)
    p = _resolved(given)
    head = f"{option} {given}"
    if p.is_dir():
        raise InputError(f"{head}: is a folder; give a file name for the output (e.g. {given / 'out.yaml'})")
    for i in inputs:
        if i is not None and _resolved(i) == p:
            raise InputError(
                f"{head}: is an input of this run; steerid never overwrites its inputs; give another file name"
            )
    if p.is_file() and p.stat().st_size > 0 and not _written_by_steerid(p):
        raise InputError(
            f"{head}: the file exists and steerid did not write it (its first line is not "
            f"steerid's header); give another file name, or remove it yourself"
        )
    return given


def _written_by_steerid(p: Path) -> bool:
    try:
        with open(p, "rb") as f:
            first = f.readline(200)
    except OSError:
        return False
    return (
        first.startswith(b"# steerid ")
        or first.startswith(b"# simulated by steerid")
        or first.startswith(b"# imported by steerid")
    )
