"""Matplotlib set-up shared by every report: a headless backend, one style, atomic PNG writes."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .atomic import staged_file  # noqa: E402
from .outputs import claim_dir, is_marked, mark  # noqa: E402

STYLE = {"figure.dpi": 110, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9,
         "axes.titlesize": 10, "legend.fontsize": 8, "figure.autolayout": False}


def new_figure(rows: int = 2, cols: int = 1, size=(8.0, 6.0), heights=None, **kw):
    plt.rcParams.update(STYLE)
    gs = {"height_ratios": heights} if heights else None
    return plt.subplots(rows, cols, figsize=size, gridspec_kw=gs, squeeze=False, **kw)


def save(fig, folder: str | Path, name: str) -> Path:
    """Write ``fig`` to folder/name.png atomically and close it."""
    folder = Path(folder)
    if not is_marked(folder):          # figures go only where steerid may write (io.outputs)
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
