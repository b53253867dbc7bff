"""diagnosis.yaml: the keys scripts read (docs/cli.md) and the evidence behind the verdict."""

from __future__ import annotations

from .result import Candidate, Diagnosis
from ..core.recording import RecordingSet
from .residuals import Analysis
from ..core.freerun import summary_figures
from ..io.models import extension_doc, model_doc
from ..models.params import Extension
from ..core.adequacy import unit_of


def _candidate(c: Candidate) -> dict:
    out: dict = {"name": c.name, "status": c.status}
    if c.status == "fitted":
        out["score"] = {
            "heldout_rms": c.heldout_rms,
            "improvement_pct": c.improvement_pct,
            "delta_bic": c.delta_bic,
            "win_share": c.win_share,
            "rms_in_sample": c.rms,
            "explained_share": c.explained,
        }
        out["qualifies"] = c.qualifies
        if c.negligible:
            out["negligible"] = True  # the fitted parameters leave the effect off
        out["parameters"] = {k: float(v) for k, v in c.parameters.items()}
        out["std"] = {k: float(v) for k, v in c.std.items()}
        out["std_basis"] = c.std_basis
        if c.removes:
            out["removes"] = list(c.removes)
    return out


def _analysis(a: Analysis | None) -> dict | None:
    if a is None:
        return None
    return {
        "rms_position": a.rms,
        "rms_speed": a.speed_rms,
        "effective_samples": a.n_eff,
        "whiteness": {
            "white": a.white,
            "band_99pct": a.band,
            "share_of_lags_outside": float((abs(a.acf[1:]) > a.band).mean()),
        },
        "input_cross_correlation": {"correlated": a.input_correlated, "max_abs": float(abs(a.ccf).max())},
        "conditions": [
            {
                "name": c.name,
                "structured": c.structured,
                "eta2": c.eta2,
                "p": c.p,
                "bins": [
                    {"label": lb, "mean_speed_residual": m, "samples": n}
                    for lb, m, n in zip(c.labels, c.means, c.counts)
                ],
            }
            for c in a.conditions
        ],
        "structured": a.structured,
    }


def diagnosis_doc(d: Diagnosis, rset: RecordingSet) -> dict:
    """diagnosis.yaml's document: cause, effects, parameters, gain, verdict, candidates, the extended model."""
    first = d.rounds[0]
    diag: dict = {
        "cause": d.cause,
        "effects": list(d.effects),
        "parameters": {k: float(v) for k, v in d.parameters.items()},
        "gain": {
            "before": d.before,
            "after": d.after,
            "improvement_pct": d.improvement_pct,
            "unit": unit_of(d.signal, d.model.axis == "linear"),
            "measure": f"held-out {d.signal} RMS ({d.folds})",
        },
        "candidates": [_candidate(c) for c in first.candidates],
        "combinations": [_candidate(c) for c in d.pairs],
        "verdict": d.verdict(),
        "adequate": d.adequate,
        "explained": d.explained,
        **({k: v for k, v in d.adequacy.as_dict().items() if k != "adequate"} if d.adequacy is not None else {}),
        "dropped": [x.as_dict() for x in d.dropped],
        "ties": list(d.ties),
        "found": [
            extension_doc(Extension(n, {k: float(v) for k, v in p.items()}), d.model.axis == "linear")
            for n, p in d.found
        ],
        "noise_floor": d.sensor_noise,
        "floor": {"value": d.noise, "judged_against": d.floor_name[:-1]},
        "heldout_in_noise_floors": d.noise_ratio,
        "unexplained_structure": [{"condition": n, "eta2": e} for n, e in d.structure()],
        "heldout": [{"id": k, "before": b, "after": a} for k, b, a in d.heldout],
        "rounds": [
            {
                "base": r.base,
                "heldout_before": r.heldout_before,
                "winner": r.winner,
                "ties": list(r.ties),
                "candidates": [_candidate(c) for c in r.candidates],
            }
            for r in d.rounds
        ],
    }
    if d.repeat is not None and d.repeat.groups:
        diag["repeatability_floor"] = d.repeat.floor  # a float, as noise_floor (docs/cli.md)
        diag["repeatability"] = d.repeat.as_dict()
    win = next((c for c in first.candidates if c.name == d.cause), None)
    if win is not None and win.removes:
        diag["evidence"] = f"removes the residual structure in: {', '.join(win.removes)}"
    after = next((r.analysis_after for r in reversed(d.rounds) if r.analysis_after is not None), None)
    diag["residuals"] = {"before": _analysis(first.analysis_before), "after": _analysis(after)}
    after_by_id = {r.id: r for r in d.free_after}
    diag["free_run"] = {
        "before": summary_figures(list(d.free_before)),
        "after": summary_figures(list(d.free_after)),
        "experiments": [
            {
                "id": r.id,
                "kind": r.kind,
                "before": r.as_dict(),
                "after": after_by_id[r.id].as_dict() if r.id in after_by_id else None,
            }
            for r in d.free_before
        ],
    }
    doc = {"diagnosis": diag, "model": model_doc(d.model)}
    doc["notes"] = list(d.notes)
    doc["source"] = {"set": rset.name, "manifest": str(rset.manifest)}
    return doc
