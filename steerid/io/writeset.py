"""Write a simulated recording set to disk: CSV files and manifest, swapped in whole."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd

from ..core.recording import FORMAT
from ..core.simexp import SimSet
from .atomic import exclusive, replace_dir, staged_dir
from .outputs import claim_dir
from .yamlio import dump


def _frame(columns: dict[str, np.ndarray]) -> pd.DataFrame:
    return pd.DataFrame({k: np.asarray(v) for k, v in columns.items()})


def write_set(sim: SimSet, out: str | Path, header: str = "", inputs=(), lock: bool = True) -> Path:
    """Write ``sim`` as a recording set in folder ``out``, replacing what was there only when steerid
    wrote it (io.outputs.claim_dir: ``inputs`` are the run's input files, which ``out`` must not hold).
    ``lock`` holds the folder's write lock (a second writer of the same folder gets an error)."""
    out = Path(out)
    claim_dir(out, inputs)
    out.parent.mkdir(parents=True, exist_ok=True)
    if lock:
        with exclusive(out.parent, out):
            return _write(sim, out, header)
    return _write(sim, out, header)


def _write(sim: SimSet, out: Path, header: str) -> Path:
    tmp = staged_dir(out)
    try:
        entries = []
        for e in sim.experiments:
            path = tmp / e.file
            path.parent.mkdir(parents=True, exist_ok=True)
            _frame(e.columns).to_csv(path, index=False, float_format="%.9g", lineterminator="\n")
            entries.append({"file": e.file, "kind": e.kind, "id": e.id, **e.keys})
        doc = {"format": FORMAT, "name": sim.name, "rig": sim.rig, "experiments": entries}
        text = "".join(f"# {line}\n" for line in header.splitlines()) + dump(doc)
        (tmp / "manifest.yaml").write_text(text, encoding="utf-8")
        replace_dir(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out
