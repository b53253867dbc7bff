"""next-experiment's report: the predicted standard errors before and after, and the proposed inputs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..io.figures import new_figure, save
from .document import level_unit
from .search import NextPlan


def _bars(a, p) -> None:
    """Relative standard errors now and predicted after, per parameter."""
    k = np.arange(len(p.names))
    a.bar(k - 0.2, 100 * p.std_now / np.abs(p.values), 0.4, label="now", color="C7")
    a.bar(k + 0.2, 100 * p.std_after / np.abs(p.values), 0.4, label="after the plan (predicted)", color="C2")
    a.set_xticks(k, p.names)
    a.set_ylabel("standard error (% of the value)")
    a.set_title(f"predicted: worst {100 * p.criterion_now:.3g} % -> {100 * p.criterion_after:.3g} %")
    a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(0.0, -0.08), ncol=2, frameon=False)


def motor_plan_report(p, folder: str | Path) -> list[Path]:
    """A motor file's plan: the constants' relative standard errors now and predicted after."""
    fig, ax = new_figure(1, 1, (7, 4.5))
    _bars(ax[0, 0], p)
    return [save(fig, Path(folder), "next-experiment")]


def plan_report(p: NextPlan, folder: str | Path) -> list[Path]:
    """Draw the plan (std now and after, the chosen inputs) into ``folder``; their paths."""
    folder = Path(folder)
    fig, ax = new_figure(1, 2, (12, 4.5))
    a, b = ax[0, 0], ax[0, 1]
    _bars(a, p)
    t0 = 0.0
    for i, c in enumerate(p.chosen):
        if c.kind in ("loaded-breakaway", "closed-loop"):  # a slow ramp (from zero at its rate, clamped at its last
            # level), a closed-loop move (the controller's voltage on the model)
            b.plot(c.data.t + t0, c.data.u, color=f"C{i % 10}", lw=1.0)
            t0 += c.duration_s
            continue
        ts = np.concatenate([[0.0], np.cumsum([d for _, d in c.sequence])]) + t0
        vs = [v for v, _ in c.sequence]
        b.step(ts, vs + [vs[-1]], where="post", color=f"C{i % 10}", lw=1.0)
        t0 = ts[-1]
    b.set_xlabel("rig time (s), experiments end to end")
    unit = level_unit(p)
    b.set_ylabel(f"{'effort' if p.effort else 'voltage'} ({unit})")
    b.set_title(
        f"{len(p.chosen)} {'effort pulses' if p.effort else 'experiments'}, {p.used_s:.3g} s of {p.budget_s:g} s"
    )
    return [save(fig, folder, "next-experiment")]
