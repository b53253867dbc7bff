"""compare.yaml: the free-run figures per experiment (docs/cli.md)."""

from __future__ import annotations

from ..core.freerun import summary_figures
from ..core.recording import RecordingSet
from ..io.models import model_doc
from .run import Comparison


def compare_doc(c: Comparison, rset: RecordingSet) -> dict:
    """compare.yaml's document: per experiment the free-run figures, their medians, the model."""
    kstep = {r.id: r for r in c.ksteps}
    doc = {
        "method": "free run (MATLAB compare): the model simulated from each experiment's start, only the "
        "initial speed estimated, never restarted in windows; nothing refitted"
        + (f"; k-step: restarted from the measured state every {c.ksteps[0].horizon_s:g} s" if c.ksteps else ""),
        "experiments": [
            {
                "id": r.id,
                "kind": r.kind,
                "free_run": r.as_dict(),
                **({"kstep": kstep[r.id].as_dict()} if r.id in kstep else {}),
            }
            for r in c.runs
        ],
        "free_run": summary_figures(list(c.runs)),
        "model": model_doc(c.model),
        "warnings": list(c.warnings),
        "source": {"set": rset.name, "manifest": str(rset.manifest)},
    }
    if c.ksteps:
        doc["kstep"] = summary_figures(list(c.ksteps))
    if c.adequacy is not None:
        doc.update(c.adequacy.as_dict())
    return doc
