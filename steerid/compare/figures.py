"""compare's figures: measured and free-run position and speed per experiment."""

from __future__ import annotations

from pathlib import Path

from ..io.figures import new_figure, save
from .run import Comparison


def compare_report(c: Comparison, folder: str | Path, linear: bool = False) -> list[Path]:
    """Draw measured against free-run position and speed per experiment into ``folder``; their paths."""
    unit = "m" if linear else "rad"
    out = []
    for r in c.runs:
        fig, ax = new_figure(2, 1, size=(8.0, 5.5), sharex=True)
        ax[0, 0].plot(r.t, r.y, lw=1.0, label="measured")
        ax[0, 0].plot(r.t, r.theta, lw=1.0, ls="--", label=f"free run ({r.position_fit_pct:.1f} %)")
        ax[0, 0].set_ylabel(f"position ({unit})")
        ax[0, 0].legend(loc="best")
        ax[1, 0].plot(r.t, r.speed, lw=1.0, label="measured (encoder)")
        ax[1, 0].plot(r.t, r.speed_sim, lw=1.0, ls="--", label=f"free run ({r.speed_fit_pct:.1f} %)")
        for k, s in enumerate(r.steady_speeds):
            ax[1, 0].plot(
                [s.t_from, s.t_to],
                [s.predicted] * 2,
                color="C3",
                lw=2.0,
                label="model's steady speed (held input)" if k == 0 else None,
            )
            ax[1, 0].plot(
                [s.t_from, s.t_to],
                [s.measured] * 2,
                color="k",
                lw=1.0,
                ls=":",
                label="rig's steady speed" if k == 0 else None,
            )
        ax[1, 0].set_ylabel(f"speed ({unit}/s)")
        ax[1, 0].set_xlabel("time (s)")
        ax[1, 0].legend(loc="best")
        ax[0, 0].set_title(f"{r.id}: free run from the start, judged on {r.judged_on}")
        out.append(save(fig, folder, f"compare-{r.id}"))
    return out
