"""simulate's report: one PNG per experiment kind with every simulated signal against time."""

from __future__ import annotations

from pathlib import Path

from ..core.recording import RecordingSet
from ..io.figures import new_figure, save

_LABELS = {"time": "s", "voltage": "V", "current": "A", "position": "rad", "reference": "rad",
           "speed": "rad/s", "mass": "kg", "torque": "N m", "force": "N"}


def sim_report(rset: RecordingSet, folder: str | Path) -> list[Path]:
    """Draw each kind's simulated signals into ``folder``; their paths."""
    out = []
    for kind in sorted(rset.kinds()):
        recs = rset.of_kind(kind)
        first = recs[0]
        x_q = "time" if first.has("time") else next(iter(first.data))
        ys = [q for q in first.data if q != x_q]
        fig, ax = new_figure(len(ys), 1, (8, 2.2 * len(ys) + 0.6), sharex=True)
        for i, q in enumerate(ys):
            a = ax[i, 0]
            for j, r in enumerate(recs[:12]):
                a.plot(r[x_q], r[q], ".-" if x_q != "time" else "-", lw=0.8, ms=3,
                       label=r.id if i == 0 and len(recs) > 1 else None)
            a.set_ylabel(f"{q} ({_LABELS.get(q, 'SI')})")
        ax[0, 0].set_title(f"simulated {kind}: {len(recs)} experiment(s)" + (" (first 12 shown)" if len(recs) > 12 else ""))
        if len(recs) > 1:
            ax[0, 0].legend(ncol=4, fontsize=6)
        ax[-1, 0].set_xlabel(f"{x_q} ({_LABELS.get(x_q, 'SI')})")
        out.append(save(fig, folder, kind))
    return out
