"""diagnose's report: the residual analysis before and after, the ranked candidates, the gain per
held-out experiment, and before/after overlays of the experiments that show the effect most."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np

from .result import Diagnosis
from .residuals import Analysis
from ..io.figures import new_figure, save, table


def _residuals(a: Analysis, title: str, folder: Path, name: str, scale: float, unit: str, note: str = "") -> Path:
    rows = 1 + -(-len(a.conditions) // 3)  # the correlations and the text, then three conditions a row
    fig, ax = new_figure(rows, 3, (13, 3.2 * rows))
    acf, ccf = ax[0, 0], ax[0, 1]
    acf.bar(a.lags[1:], a.acf[1:], color="C0")
    for s in (-1, 1):
        acf.axhline(s * a.band, color="C3", ls="--", lw=0.8)
    # (a residual of positions is never white at 200 Hz: a model can be adequate without it, see the verdict)
    acf.set_title(f"autocorrelation of the position residual ({'white' if a.white else 'not white'})", fontsize=9)
    acf.set_xlabel("lag (samples)")
    ccf.bar(a.ccf_lags, a.ccf, color="C1")
    for s in (-1, 1):
        ccf.axhline(s * a.band, color="C3", ls="--", lw=0.8, label="99 % band" if s > 0 else None)
    ccf.set_title(f"cross-correlation with the input ({'correlated' if a.input_correlated else 'none'})")
    ccf.set_xlabel("lag (samples)")
    ccf.legend()
    txt = ax[0, 2]
    txt.axis("off")
    lines = [
        f"position residual RMS {a.rms * scale:.3g} {unit}",
        f"speed residual RMS {a.speed_rms * scale:.3g} {unit}/s",
        f"effective independent samples {a.n_eff:.0f}",
        "",
        "structure (eta^2 >= 2 %, p < 1e-3):",
    ]
    lines += [
        f"  {c.name}: eta^2 {c.eta2 * 100:.1f} %, p {c.p:.1e}" + ("  <- structured" if c.structured else "")
        for c in a.conditions
    ]
    free = [ax[1 + k // 3, k % 3] for k in range(len(a.conditions), 3 * (rows - 1))]
    if note and not free:
        lines += [""] + textwrap.wrap(note, 56)
    txt.text(
        0,
        1,
        "\n".join(lines),
        va="top",
        fontsize=8 if not (note and not free) else 7,
        family="monospace",
        transform=txt.transAxes,
    )
    for k, c in enumerate(a.conditions):
        axk = ax[1 + k // 3, k % 3]
        means = np.array([m if m == m else 0.0 for m in c.means]) * scale
        axk.bar(range(len(c.labels)), means, color="C3" if c.structured else "C7")
        axk.axhline(0, color="k", lw=0.8)
        # (the periodic condition's bins by their phase: its period is in the title)
        labels = [lb.split(" phase ")[-1] if c.per_rev else lb for lb in c.labels]
        axk.set_xticks(
            range(len(c.labels)), [f"{textwrap.fill(lb, 10)}\n(n={n})" for lb, n in zip(labels, c.counts)], fontsize=7
        )
        what = f"{c.name} ({c.per_rev}/rev, phase)" if c.per_rev else c.name
        axk.set_title(f"by {what}: eta^2 {c.eta2 * 100:.1f} %" + (" (structured)" if c.structured else ""), fontsize=9)
        axk.set_ylabel(f"mean speed residual ({unit}/s)")
    for k in range(len(a.conditions), 3 * (rows - 1)):
        ax[1 + k // 3, k % 3].axis("off")
    if note and free:
        free[0].text(0.02, 0.95, "\n".join(textwrap.wrap(note, 52)), va="top", fontsize=8, transform=free[0].transAxes)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return save(fig, folder, name)


def _candidates(d: Diagnosis, folder: Path) -> Path:
    r = d.rounds[0]
    fitted = [c for c in r.candidates if c.status == "fitted"]
    fig, ax = new_figure(1, 2, (13, 5.0))
    b, t = ax[0, 0], ax[0, 1]
    names = [c.name for c in fitted]
    imp = [c.improvement_pct if c.improvement_pct is not None else np.nan for c in fitted]
    colors = ["C2" if c.qualifies else "C7" for c in fitted]
    b.barh(range(len(names))[::-1], np.nan_to_num(imp, nan=0.0), color=colors)
    b.set_yticks(range(len(names))[::-1], names)
    b.axvline(10.0, color="C3", ls="--", lw=0.8, label="10 % needed")
    if not np.any(np.isfinite(imp)):
        # (no candidate beat the base by BIC: none was cross-validated, an empty chart says nothing)
        b.set_xlim(-10.0, 100.0)
        small = [c.name for c in fitted if c.delta_bic == c.delta_bic and c.delta_bic < 0 and c.negligible]
        why = (
            "no candidate was cross-validated: those that beat the base model by BIC are negligible "
            f"({', '.join(small)}: their effect under 1 % of the friction)"
            if small
            else "no candidate was cross-validated: none beat the base model by BIC"
        )
        why = "\n".join(textwrap.wrap(why, 34))
        b.text(0.55, 0.5, why, ha="center", va="center", transform=b.transAxes, fontsize=8, color="C7")
    b.set_xlabel("held-out error improvement over the base model (%); grey: not better / not cross-validated")
    b.set_title(f"candidates, round 1 ({d.folds})")
    b.legend(loc="lower right")
    t.axis("off")
    rows = []
    for c in r.candidates:
        par = ", ".join(f"{k}={v:.3g}" for k, v in c.parameters.items()) if c.parameters else c.status
        if c.negligible:
            par = "negligible: " + par
        score = f"{c.improvement_pct:+.1f} %" if c.improvement_pct is not None else "-"
        bic = f"{c.delta_bic:+.0f}" if c.delta_bic == c.delta_bic else "-"
        rows.append([c.name, score, bic, textwrap.shorten(par, 60, placeholder=" ...")])
    table(t, rows, ["effect", "held-out", "dBIC", "parameters / status"], fontsize=7, cell_loc="left")
    t.set_title(textwrap.fill(d.verdict(), 90), fontsize=8)
    return save(fig, folder, "diagnose-candidates")


def _gain(d: Diagnosis, folder: Path, scale: float, unit: str) -> Path:
    fig, ax = new_figure(1, 1, (9, 4.5))
    a = ax[0, 0]
    ids = [k for k, _, _ in d.heldout]
    x = np.arange(len(ids))
    a.bar(x - 0.2, [b * scale for _, b, _ in d.heldout], 0.4, label="base model", color="C7")
    a.bar(x + 0.2, [v * scale for _, _, v in d.heldout], 0.4, label="extended model", color="C2")
    a.axhline(d.noise * scale, color="C3", ls="--", lw=0.8, label="noise floor")
    a.set_xticks(x, ids, rotation=90, fontsize=8)
    a.set_ylabel(f"held-out position RMS ({unit})")
    a.set_title(f"gain on experiments the fit did not see: {d.improvement_pct:.1f} % ({d.folds})")
    a.legend()
    return save(fig, folder, "diagnose-gain")


def _overlay(d: Diagnosis, tr, folder: Path, scale: float, unit: str) -> Path:
    fig, ax = new_figure(3, 1, (9, 7.5), heights=[3, 2, 1.6], sharex=True)
    p, v, r = ax[0, 0], ax[1, 0], ax[2, 0]
    p.plot(tr.t, tr.y * scale, color="C0", lw=1.2, label="measured")
    p.plot(tr.t, tr.before * scale, color="C7", lw=1.0, ls="--", label="base model")
    p.plot(tr.t, tr.after * scale, color="C2", lw=1.0, ls="-.", label="extended: " + " + ".join(n for n, _ in d.found))
    p.set_ylabel(f"position ({unit})")
    p.set_title(f"{tr.id}: before and after the extension")
    p.legend()
    v.plot(tr.t, tr.speed * scale, color="C0", lw=1.0, label="measured (Savitzky-Golay)")
    v.plot(tr.t, tr.speed_before * scale, color="C7", lw=0.9, ls="--", label="base")
    v.plot(tr.t, tr.speed_after * scale, color="C2", lw=0.9, ls="-.", label="extended")
    v.set_ylabel(f"speed ({unit}/s)")
    v.legend()
    r.plot(tr.t, (tr.before - tr.y) * scale, color="C7", lw=0.8, label="base - measured")
    r.plot(tr.t, (tr.after - tr.y) * scale, color="C2", lw=0.8, label="extended - measured")
    r.axhline(0, color="k", lw=0.6)
    r.set_ylabel(f"residual ({unit})")
    r.set_xlabel("time (s)")
    r.legend()
    return save(fig, folder, f"diagnose-overlay-{tr.id}")


def _why_no_cause(d: Diagnosis, a: Analysis, scale: float, unit: str) -> str:
    """Why a residual that is not white, or structured by a condition, names no cause (the verdict adequate)."""
    if d.cause != "none" or (a.white and not a.structured):
        return ""
    seen = (
        ", ".join(a.structured)
        if a.structured
        else "autocorrelation" + (", input correlation" if a.input_correlated else "")
    )
    return (
        f"Why no cause although the residual is not white ({seen}): the verdict is adequate. No candidate "
        f"fitted to this structure beats the base model on the experiments it did not see by more than noise "
        f"explains (held-out RMS {d.before * scale:.3g} {unit}, floor {d.noise * scale:.2g} {unit}). A position "
        "residual sampled this fast is correlated from sample to sample even when the model is right."
    )


def diagnose_report(d: Diagnosis, folder: str | Path, linear: bool = False, overlays: int = 3) -> list[Path]:
    """Draw diagnose's figures (residuals before and after, candidates, overlays) into ``folder``; their paths."""
    folder = Path(folder)
    scale, unit = (1e3, "mm") if linear else (1.0, "rad")
    before = d.rounds[0].analysis_before
    out = [
        _residuals(
            before,
            "residuals of the base model",
            folder,
            "diagnose-residuals-before",
            scale,
            unit,
            _why_no_cause(d, before, scale, unit),
        )
    ]
    after = next((r.analysis_after for r in reversed(d.rounds) if r.analysis_after is not None), None)
    if after is not None:
        out.append(
            _residuals(
                after,
                "residuals of the extended model: " + " + ".join(n for n, _ in d.found),
                folder,
                "diagnose-residuals-after",
                scale,
                unit,
            )
        )
    out.append(_candidates(d, folder))
    out.append(_gain(d, folder, scale, unit))
    gain = sorted(d.traces, key=lambda tr: -float(np.mean((tr.before - tr.y) ** 2) - np.mean((tr.after - tr.y) ** 2)))
    for tr in gain[:overlays]:
        out.append(_overlay(d, tr, folder, scale, unit))
    return out
