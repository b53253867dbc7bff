"""Find the recording sets below a folder and the content hash that says whether a set changed."""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..version import __version__
from ..errors import InputError
from ..io.recordings import inside_set
from ..io.yamlio import parse


@dataclass(frozen=True)
class FoundSet:
    """A recording set batch found below its root.

    Attributes
    ----------
    name : str
        Its path relative to the root, '/'-separated ('.' becomes the root's name).
    folder : Path
        Its folder.
    manifest : Path
        Its manifest.yaml.
    """

    name: str  # path relative to the root, '/'-separated ('.' becomes the root's name)
    folder: Path
    manifest: Path


def find_sets(root: Path, skip: tuple[Path, ...] = ()) -> list[FoundSet]:
    """Every folder below ``root`` that holds a manifest.yaml (hidden folders and ``skip`` excluded),
    in sorted order."""
    root = root.resolve()
    skip = tuple(p.resolve() for p in skip)
    out = []
    for m in sorted(root.rglob("manifest.yaml")):
        rel = m.parent.relative_to(root)
        if any(part.startswith(".") for part in rel.parts):
            continue
        if any(m.parent == s or s in m.parent.parents for s in skip):
            continue
        name = rel.as_posix() if rel.parts else root.name
        out.append(FoundSet(name, m.parent, m))
    return out


def _files(manifest: Path) -> list[Path]:
    """The data files a manifest names (as far as it can be read)."""
    try:
        doc = parse(manifest.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return []
    exps = doc.get("experiments") if isinstance(doc, dict) else None
    files = []
    for e in exps if isinstance(exps, list) else []:
        if isinstance(e, dict) and isinstance(e.get("file"), str):
            try:  # only files inside the set (read_set refuses the others, naming them)
                files.append(inside_set(manifest, e["file"], str(manifest)))
            except InputError:
                continue
    return sorted(set(files))


@functools.lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """steerid's version and a hash of its source files (a development install changes code
    without changing the version number)."""
    h = hashlib.sha256(f"steerid {__version__}\n".encode())
    pkg = Path(__file__).resolve().parents[1]
    for f in sorted(pkg.rglob("*.py")):
        h.update(f.relative_to(pkg).as_posix().encode())
        h.update(f.read_bytes())
    return f"{__version__}+{h.hexdigest()[:12]}"


def content_hash(s: FoundSet, settings: dict) -> str:
    """sha256 of steerid's version (and source), the step settings (and the files they name), the
    manifest and every data file it names."""
    h = hashlib.sha256()
    h.update(f"steerid {code_fingerprint()}\n".encode())
    h.update(json.dumps(settings, sort_keys=True, default=str).encode())
    named = [
        Path(v)
        for opts in settings.get("options", {}).values()
        for k, v in opts.items()
        if isinstance(v, str) and k in ("motor", "config")
    ]
    for p in [s.manifest, *_files(s.manifest), *named]:
        h.update(f"\n{p.name}\n".encode())
        try:
            h.update(p.read_bytes())
        except OSError:
            h.update(b"<missing>")
    return h.hexdigest()
