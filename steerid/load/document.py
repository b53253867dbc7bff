"""model.yaml from fit-load: the keys scripts read (docs/cli.md) and the evidence behind them."""

from __future__ import annotations

import numpy as np

from .fit import NAMES, LoadFit
from ..core.recording import RecordingSet
from ..io.models import LINEAR_LOAD_UNITS, ROTARY_LOAD_UNITS, model_doc
from ..io.yamlio import figure
from ..core.freerun import summary_figures


def load_yaml_doc(res: LoadFit, rset: RecordingSet, motor_std: dict | None = None) -> dict:
    """model.yaml's document from a load fit: the model with every std, fit quality per experiment, free runs."""
    model = res.model
    units = LINEAR_LOAD_UNITS if model.axis == "linear" else ROTARY_LOAD_UNITS
    doc = model_doc(model, motor_std, dict(zip(NAMES, res.result.std)))
    for i, k in enumerate(NAMES):
        doc["load"][k]["std_data"] = float(res.data.std[i])
        if res.jackknife_std is not None:
            doc["load"][k]["std_jackknife"] = float(res.jackknife_std[i])
    doc["load"]["side"] = "totals seen by the effort" if res.effort else "steering column"
    if model.motor is not None:
        J, b, Tc = model.shaft()
        shaft_units = ROTARY_LOAD_UNITS if model.axis != "linear" else LINEAR_LOAD_UNITS
        doc["shaft"] = {
            "J": figure(J, shaft_units["J"]),
            "b": figure(b, shaft_units["b"]),
            "Tc": figure(Tc, shaft_units["Tc"]),
        }
    corr = res.result.corr
    runs = {r.id: r for r in res.free_runs}
    fit: dict = {
        "method": (
            "output error: simulated position against the encoder, bounded least squares, "
            + ("multiple shooting" if res.window_s else "each experiment simulated whole from its logged start")
        ),
        "start": {k: figure(res.start.x[i], units[k], res.start.std[i]) for i, k in enumerate(NAMES)},
        "start_method": "IDIM-LS (inverse dynamics, zero-phase filtered states)",
        "tc_start_from": res.tc_start,
        "correlations": {f"{NAMES[i]}-{NAMES[j]}": float(corr[i, j]) for i in range(3) for j in range(i + 1, 3)},
        "experiments": [_quality(q, runs.get(q.id)) for q in res.quality],
        "holdout": {"method": res.holdout},
    }
    if res.window_s is not None:
        fit["window_s"] = res.window_s
    fit["figures"] = (
        "free_run: simulated from each experiment's start, only the initial speed estimated, "
        "never restarted (MATLAB compare); fit_pct: the fit's own "
        + ("windowed (multiple shooting) " if res.window_s else "")
        + "position fit"
    )
    fit["free_run"] = summary_figures(list(res.free_runs))
    if res.adequacy is not None:
        fit["adequacy"] = res.adequacy.as_dict()
    if res.no_answer:
        fit["no_answer"] = list(res.no_answer)
    if res.refinement:
        fit["refinement"] = {
            "rule": "the answer best on the free run of held-out experiments that also settles closer to the "
            "rig's steady speeds; the first unless another beats it on both",
            "kept": next(a.name for a in res.refinement if a.kept),
            "answers": [a.as_dict(NAMES) for a in res.refinement],
        }
    held = [q.heldout_fit_pct for q in res.quality if q.heldout_fit_pct is not None]
    held += [q.fit_pct for q in res.quality if q.role == "held-out"]
    if held:
        fit["holdout"]["median_fit_pct"] = float(np.median(held))
    doc["fit"] = fit
    if res.breakaways:
        doc["breakaway"] = [
            {
                "id": b.id,
                "Tc": figure(b.Tc, units["Tc"], b.std),
                "voltage_V": b.voltage,
                "fitted_Tc": figure(res.result.x[2], units["Tc"], res.result.std[2]),
            }
            for b in res.breakaways
        ]
    doc["warnings"] = list(res.warnings)
    doc["notes"] = list(res.notes)
    doc["source"] = {"set": rset.name, "manifest": str(rset.manifest)}
    return doc


def _quality(q, run=None) -> dict:
    out = {
        "id": q.id,
        "kind": q.kind,
        "role": q.role,
        "samples": q.n,
        "fit_pct": q.fit_pct,
        "rms_position": q.rms,
        "speed_fit_pct": q.speed_fit_pct,
    }
    if run is not None:
        out["free_run"] = run.as_dict()
    if q.heldout_fit_pct is not None:
        out["heldout_fit_pct"] = q.heldout_fit_pct
        out["heldout_rms_position"] = q.heldout_rms
    out["input_outliers"] = q.outliers.as_dict() if q.outliers is not None else {"count": 0}
    return out
