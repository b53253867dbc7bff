"""numba's on-disk cache kept in step with the kernels' sources.

numba keys a cached kernel by its own file's time stamp and size only. A kernel that calls a
kernel of another file carries that callee's compiled code inside it, so after an edit of the
callee (a ``git pull`` on an editable install, a change in development) the caller's cache still
runs the old callee: silently old numbers. :func:`check` compares a stamp of every kernel source
file with the one the cache was written for and, when they differ, empties the caches of those
files (numba then compiles anew on first use; ``make install`` warms them).

It runs on ``import steerid`` and costs one ``stat`` per source file.

Examples
--------
>>> from steerid import jitcache
>>> all(p.exists() for p in jitcache.sources())
True
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parent
# every file that defines numba kernels (tests/test_repository.py checks that none is missing)
KERNEL_FILES = ("models/*.py", "core/plant.py", "core/pid.py", "bench/sim.py", "bench/peaks.py")
STAMP = ROOT / "__pycache__" / "numba-sources.stamp"


def sources() -> list[Path]:
    """The source files of steerid's numba kernels, sorted."""
    out: set[Path] = set()
    for pattern in KERNEL_FILES:
        out.update(ROOT.glob(pattern))
    return sorted(out)


def _stamp(files: list[Path]) -> str:
    lines = []
    for f in files:
        st = f.stat()
        lines.append(f"{f.relative_to(ROOT)} {st.st_mtime_ns} {st.st_size}")
    return "\n".join(lines) + "\n"


def check() -> bool:
    """Empty the kernels' caches when any kernel source changed since they were written; True if it did.

    Never raises: a read-only installation (no stamp can be written) keeps numba's own rule.
    """
    try:
        files = sources()
        now = _stamp(files)
        if STAMP.exists() and STAMP.read_text() == now:
            return False
        for folder in {f.parent / "__pycache__" for f in files}:
            for cached in list(folder.glob("*.nbi")) + list(folder.glob("*.nbc")):
                try:
                    cached.unlink()
                except OSError:
                    pass
        STAMP.parent.mkdir(exist_ok=True)
        tmp = STAMP.with_name(f"{STAMP.name}.{os.getpid()}")
        tmp.write_text(now)
        os.replace(tmp, STAMP)
        return True
    except OSError:
        return False
