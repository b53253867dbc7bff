"""A recording set's signals drawn kind by kind: the figures of the commands that write a set (simulate, import)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.recording import RecordingSet
from ..core.units import si_label
from .figures import new_figure, plt, save

SHOWN = 12  # experiments drawn in one kind's figure at most (spread over the kind's list)


def _shown(recs: list) -> list:
    """At most SHOWN of ``recs``, spread evenly over the list (a sweep's first and last both drawn)."""
    if len(recs) <= SHOWN:
        return recs
    return [recs[i] for i in np.unique(np.linspace(0, len(recs) - 1, SHOWN).round().astype(int))]


def signal_figures(rset: RecordingSet, folder: str | Path, verb: str) -> list[Path]:
    """One PNG per experiment kind of ``rset`` in ``folder``: every column against time (or against the
    kind's first column where it has no time), each experiment a line named by its id, in SI units; the
    title says what was done to them (``verb``: "simulated", "imported"). Their paths.

    Examples
    --------
    >>> import tempfile
    >>> from steerid.io.recordings import read_set
    >>> paths = signal_figures(read_set("recordings/example"), tempfile.mkdtemp(), "recorded")
    >>> len(paths), paths[0].name
    (8, 'breakaway.png')
    """
    linear = rset.rig.linear
    out = []
    for kind in sorted(rset.kinds()):
        recs = rset.of_kind(kind)
        first = recs[0]
        x_q = "time" if first.has("time") else next(iter(first.data))
        ys = [q for q in first.data if q != x_q]
        shown = _shown(recs)
        colours = (
            plt.cm.tab20(np.linspace(0.0, 1.0, 20))[:: max(1, 20 // len(shown))]
            if len(shown) > 10
            else [None] * len(shown)
        )
        fig, ax = new_figure(len(ys), 1, (8, 2.2 * len(ys) + 0.6), sharex=True)
        for i, q in enumerate(ys):
            a = ax[i, 0]
            for r, c in zip(shown, colours):
                a.plot(
                    r[x_q],
                    r[q],
                    ".-" if x_q != "time" else "-",
                    lw=0.8,
                    ms=3,
                    color=c,
                    label=r.id if i == 0 and len(recs) > 1 else None,
                )
            a.set_ylabel(f"{q} ({si_label(q, linear)})")
        more = f" ({len(shown)} shown, spread over them)" if len(shown) < len(recs) else ""
        ax[0, 0].set_title(f"{verb} {kind}: {len(recs)} experiment{'' if len(recs) == 1 else 's'}{more}")
        if len(recs) > 1:
            # beside the axes, never over a trace
            ax[0, 0].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
        ax[-1, 0].set_xlabel(f"{x_q} ({si_label(x_q, linear)})")
        out.append(save(fig, folder, kind))
    return out
