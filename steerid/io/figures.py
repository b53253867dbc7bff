"""Matplotlib set-up shared by every report: a headless backend, one style, atomic PNG writes."""

from __future__ import annotations

import contextlib
import os
import sys
from contextvars import ContextVar
from pathlib import Path

import matplotlib

# headless unless the user chose a backend: a notebook's kernel sets MPLBACKEND (its inline backend), and a
# session that has imported pyplot has one already
if not os.environ.get("MPLBACKEND") and "matplotlib.pyplot" not in sys.modules:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .atomic import staged_file  # noqa: E402
from .outputs import claim_dir, is_marked, mark  # noqa: E402

# while set (Result.plot), the figures a report draws are collected open, by name, instead of written
_COLLECTED: ContextVar[list | None] = ContextVar("steerid_figures", default=None)


@contextlib.contextmanager
def collecting():
    """Collect the figures drawn inside, as (name, Figure) pairs, open; nothing is written."""
    out: list = []
    token = _COLLECTED.set(out)
    try:
        yield out
    finally:
        _COLLECTED.reset(token)


STYLE = {
    "figure.dpi": 110,
    "savefig.dpi": 150,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "font.size": 9,
    "axes.titlesize": 10,
    "legend.fontsize": 8,
    "figure.autolayout": False,
}


def new_figure(rows: int = 2, cols: int = 1, size=(8.0, 6.0), heights=None, **kw):
    """A figure in steerid's style with a ``rows`` x ``cols`` grid of axes (always 2-D)."""
    plt.rcParams.update(STYLE)
    gs = {"height_ratios": heights} if heights else None
    return plt.subplots(rows, cols, figsize=size, gridspec_kw=gs, squeeze=False, **kw)


def table(
    ax, rows, head, fontsize: float = 8, loc: str = "upper center", cell_loc: str = "center", row_scale: float = 1.3
):
    """A table on ``ax`` whose columns are as wide as their widest text (matplotlib's default widths cut
    "asymmetric-viscous" and "inertia 80%, friction 120%")."""
    tab = ax.table(cellText=rows, colLabels=head, loc=loc, cellLoc=cell_loc)
    tab.auto_set_font_size(False)
    tab.set_fontsize(fontsize)
    tab.auto_set_column_width(list(range(len(head))))
    tab.scale(1.0, row_scale)
    return tab


def collecting_figures() -> bool:
    """True inside :func:`collecting` (a report draws, nothing is written)."""
    return _COLLECTED.get() is not None


def save(fig, folder: str | Path, name: str) -> Path:
    """Write ``fig`` to folder/name.png atomically and close it (inside :func:`collecting`: keep it open and
    write nothing)."""
    folder = Path(folder)
    collected = _COLLECTED.get()
    if collected is not None:
        fig.set_label(name)
        collected.append((name, fig))
        return folder / f"{name}.png"
    if not is_marked(folder):  # figures go only where steerid may write (io.outputs)
        mark(claim_dir(folder, option="--report"))
    path = folder / f"{name}.png"
    tmp = staged_file(path, ".png")
    try:
        fig.savefig(tmp, format="png", bbox_inches="tight")
        os.replace(tmp, path)
    finally:
        Path(tmp).unlink(missing_ok=True)
        plt.close(fig)
    return path
