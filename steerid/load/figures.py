"""fit-load's report: per experiment the model/physical overlay of position and speed with
residuals (as in the G-CART paper), and one summary figure (fit %, hold-out, parameters)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .fit import NAMES, LoadFit, FitTrace
from ..io.figures import new_figure, save, table

ROLE_LABEL = {"fit": "fitted", "held-out": "held out (not fitted)", "validation": "controller replayed (not fitted)"}


def _units(linear: bool) -> tuple[str, str, float]:
    return ("mm", "mm/s", 1e3) if linear else ("rad", "rad/s", 1.0)


def _overlay(tr: FitTrace, q, linear: bool, folder: Path) -> Path:
    pu, vu, s = _units(linear)
    fig, ax = new_figure(3, 1, (9, 7.5), heights=[3, 2.2, 1.5], sharex=True)
    a, v, r = ax[0, 0], ax[1, 0], ax[2, 0]
    a.plot(tr.t, tr.y * s, color="C0", lw=1.2, label="measured (encoder)")
    a.plot(tr.t, tr.theta * s, color="C3", lw=1.0, ls="--", label="model")
    if len(tr.starts) > 1:
        a.plot(
            tr.starts, np.interp(tr.starts, tr.t, tr.y) * s, "|", color="grey", ms=8, label="shot starts (logged state)"
        )
    a.set_ylabel(f"position ({pu})")
    ho = f", held-out fit {q.heldout_fit_pct:.2f} %" if q.heldout_fit_pct is not None else ""
    a.set_title(f"{tr.id} ({tr.kind}, {ROLE_LABEL.get(q.role, q.role)}): position fit {q.fit_pct:.2f} %{ho}")
    a.legend(loc="best")
    v.plot(tr.t, tr.speed_meas * s, color="C0", lw=1.0, label="measured (Savitzky-Golay derivative of the encoder)")
    v.plot(tr.t, tr.speed_sim * s, color="C3", lw=1.0, ls="--", label="model")
    v.set_ylabel(f"speed ({vu})")
    v.set_title(f"speed fit {q.speed_fit_pct:.1f} % (for judgement only; the fit uses position)")
    v.legend(loc="best")
    r.plot(tr.t, (tr.theta - tr.y) * s, color="C2", lw=0.8)
    r.axhline(0, color="k", lw=0.8)
    r.set_ylabel(f"model - measured\n({pu})")
    r.set_xlabel("time (s)")
    r.set_title(f"position residual, RMS {q.rms * s:.3g} {pu}")
    return save(fig, folder, f"load-{tr.id}")


def _summary(res: LoadFit, linear: bool, folder: Path) -> Path:
    fig, ax = new_figure(1, 2, (12, 5.2))
    b, t = ax[0, 0], ax[0, 1]
    qs = res.quality
    x = np.arange(len(qs))
    b.bar(
        x - 0.2,
        [q.fit_pct for q in qs],
        0.4,
        label="model as fitted",
        color=["C0" if q.role == "fit" else "C1" if q.role == "held-out" else "C4" for q in qs],
    )
    ho = [q.heldout_fit_pct if q.heldout_fit_pct is not None else np.nan for q in qs]
    b.bar(x + 0.2, ho, 0.4, color="C2", label="left out of the fit, predicted")
    b.set_xticks(x, [f"{q.id} ({q.role})" for q in qs], rotation=90, fontsize=7)
    lo = min([q.fit_pct for q in qs] + [h for h in ho if np.isfinite(h)])
    b.set_ylim(max(0.0, min(lo - 2.0, 95.0)), 100.2)
    b.set_ylabel("position fit % (NRMSE, as MATLAB compare)")
    b.set_title(f"fit per experiment; hold-out: {res.holdout}", fontsize=8, pad=26)
    b.legend(loc="lower center", bbox_to_anchor=(0.5, 1.01), ncol=2)  # (above the bars, not over them)
    u = ("kg", "N s/m", "N") if linear else ("kg m^2", "N m s/rad", "N m")
    rows = []
    for i, k in enumerate(NAMES):
        jk = f"{res.jackknife_std[i]:.3g}" if res.jackknife_std is not None else "-"
        rows.append(
            [
                k,
                f"{res.result.x[i]:.5g}",
                f"{res.result.std[i]:.2g}",
                f"{res.data.std[i]:.2g}",
                jk,
                f"{res.start.x[i]:.5g}",
                u[i],
            ]
        )
    t.axis("off")
    table(t, rows, ["", "fitted", "std", "std (data)", "std (jackknife)", "IDIM-LS start", "unit"], row_scale=1.5)
    c = res.data.corr
    lines = [f"correlations (data): J-b {c[0, 1]:+.3f}, J-Tc {c[0, 2]:+.3f}, b-Tc {c[1, 2]:+.3f}"]
    for br in res.breakaways:
        lines.append(
            f"break-away '{br.id}': Tc = {br.Tc:.4g} +- {br.std:.2g} {u[2]} at {br.voltage:.3g} V "
            f"(fitted {res.result.x[2]:.4g})"
        )
    if res.window_s:
        lines.append(f"multiple shooting, windows of {res.window_s:.3g} s from logged states")
    side = "totals seen by the effort" if res.effort else "steering-column side"
    lines.append(f"load terms: {side}")
    lines += [f"warning: {w}" for w in res.warnings[:4]]
    t.text(0.0, 0.45, "\n".join(lines), va="top", fontsize=8, wrap=True, transform=t.transAxes)
    t.set_title("fitted load")
    return save(fig, folder, "load-summary")


def load_report(res: LoadFit, folder: str | Path, linear: bool = False) -> list[Path]:
    """Draw fit-load's figures (an overlay per experiment, the summary) into ``folder``; their paths."""
    folder = Path(folder)
    by_id = {q.id: q for q in res.quality}
    out = [_overlay(tr, by_id[tr.id], linear, folder) for tr in res.traces]
    out.append(_summary(res, linear, folder))
    return out
