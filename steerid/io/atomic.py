"""Outputs that are whole or absent: write beside the target under a staging name, then rename.

A staging name carries the writing process's id (``.NAME.steerid-PID-XXXX``), so that a later run
can tell the leftovers of a process that was killed (SIGKILL leaves no chance to clean up) from
the files of one still writing, and removes them (:func:`sweep`). A reader never sees a staged
file under the real name: ``os.replace`` and ``rename`` are atomic on one file system.
"""

from __future__ import annotations

import os
import re
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

TAG = "steerid-"
_STAGED = re.compile(r"^\..+\." + TAG + r"(\d+)-")


def prefix(name: str) -> str:
    """The staging prefix of a file or folder called ``name``, for this process."""
    return f".{name}.{TAG}{os.getpid()}-"


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    return True


def sweep(folder: str | Path) -> list[Path]:
    """Remove the staged files and folders in ``folder`` whose writer is no longer running."""
    folder = Path(folder)
    gone = []
    try:
        entries = list(folder.iterdir())
    except OSError:
        return gone
    for p in entries:
        m = _STAGED.match(p.name)
        if m and not _alive(int(m.group(1))):
            if p.is_dir() and not p.is_symlink():
                shutil.rmtree(p, ignore_errors=True)
            else:
                p.unlink(missing_ok=True)
            gone.append(p)
    return gone


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def staged_file(path: Path, suffix: str = ".tmp") -> Path:
    """A new empty staging file beside ``path`` (its folder made, killed writers' leftovers swept), with
    the permissions a plain ``open`` would give (mkstemp's are owner-only)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    sweep(path.parent)
    fd, tmp = tempfile.mkstemp(prefix=prefix(path.name), suffix=suffix, dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())
    return Path(tmp)


def staged_dir(path: Path) -> Path:
    """A new empty staging folder beside ``path`` (permissions as ``mkdir`` gives)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    sweep(path.parent)
    tmp = tempfile.mkdtemp(prefix=prefix(path.name), dir=path.parent)
    os.chmod(tmp, 0o777 & ~_umask())
    return Path(tmp)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` without ever leaving a half-written file."""
    path = Path(path)
    tmp = staged_file(path)
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def replace_dir(new: Path, out: Path) -> None:
    """Put folder ``new`` in the place of ``out`` (renames on one file system: never half of either).

    ``new`` gets steerid's marker; ``out`` is replaced only when it is empty or carries the marker
    (:func:`steerid.io.outputs.claim_dir` refuses anything else, and nothing of it is touched)."""
    from .outputs import claim_dir, mark

    claim_dir(out)
    mark(new)
    if out.exists():
        old = Path(tempfile.mkdtemp(prefix=prefix(out.name) + "old-", dir=out.parent))
        old.rmdir()
        out.rename(old)
        new.rename(out)
        shutil.rmtree(old, ignore_errors=True)
    else:
        new.rename(out)


@contextmanager
def exclusive(folder: Path, what: Path | None = None):
    """Hold steerid's write lock on ``folder`` (made if need be) for the ``with`` block.

    A second steerid process that wants the same lock while the first holds it gets an
    :class:`~steerid.errors.InputError` at once (it never waits, and never writes half a set
    over the first's). The lock is the kernel's (``flock``): a killed writer releases it.
    ``what`` names the output in the message (default ``folder``)."""
    from ..errors import InputError

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # no flock on this system: nothing to hold
        yield
        return
    fd = os.open(folder, os.O_RDONLY)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(
                f"{what or folder}: another steerid process is writing there now; wait for it to "
                f"finish, or write somewhere else"
            ) from None
        yield
    finally:
        os.close(fd)  # closing the descriptor releases the lock
