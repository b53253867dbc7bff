"""calibrate-bench figures (like figs. 7, 14b and 15b of Haas et al., "Improvements on the Dynamical Behavior of a
HiL-Steering System Test Bench", Actuators 2023) and its tables 3, 5 and 6 as Markdown."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .calibrate import BenchResult, Guidance
from .model import g_fb_model, g_ff_model
from ..io.figures import collecting_figures, new_figure, save
from ..io.yamlio import atomic_write_text

PAPER = "Haas et al. 2023"  # the paper whose figures these follow (docs/calibrate-bench.md)


def _bode(ax_mag, ax_ph, gs: list[Guidance], label, title: str) -> None:
    for i, g in enumerate(gs):
        c = f"C{i % 10}"
        ax_mag.plot(g.bode.f, np.abs(g.bode.H) / g.k_virt, color=c, lw=1.0, label=label(g))
        ax_mag.plot(g.f, np.abs(g.G) / g.k_virt, color=c, lw=0, marker=".", ms=2)
        ax_ph.plot(g.bode.f, np.degrees(np.angle(g.bode.H)), color=c, lw=1.0)
        ax_ph.plot(g.f, np.degrees(np.angle(g.G)), color=c, lw=0, marker=".", ms=2)
    for a in (ax_mag, ax_ph):
        a.axvspan(0.5, 4.5, color="0.9", zorder=-1)
    ax_mag.axhline(1.0, color="k", lw=0.7)
    ax_ph.axhline(0.0, color="k", lw=0.7)
    ax_mag.set_ylabel("|G_FF| / k_virt")
    ax_ph.set_ylabel("arg G_FF (deg)")
    ax_ph.set_xlabel("frequency (Hz); lines H1 (bin-averaged), dots the FFT bins of the criteria (grey band)")
    ax_mag.set_title(title)
    # (outside the axes: inside, the legend covered a curve above 4.5 Hz)
    ax_mag.legend(ncol=1, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def _gff_figure(res: BenchResult, folder: Path) -> list[Path]:
    """G_FF uncompensated against the best recorded setting and the model's prediction (fig. 7 of the paper)."""
    gs = list(res.guidance)
    plain = [g for g in gs if g.mass_c == 0 and g.t_dc == 0]
    if not gs:
        return []
    # fig. 7 of the paper: uncompensated against the calibrated compensation
    fig, ax = new_figure(2, 1, (9, 6.5), sharex=True)
    best = sorted(gs, key=lambda g: g.stiffness_error + g.phase_error)[:1]
    sel = plain[:1] + [g for g in best if g not in plain[:1]]
    _bode(
        ax[0, 0],
        ax[1, 0],
        sel,
        lambda g: f"{g.id}: m_c {g.mass_c:g} kg, t_dc {g.t_dc * 1e3:g} ms",
        "G_FF, rack position to load-cell force: uncompensated and the best recorded setting",
    )
    if res.model is not None and res.model.usable:
        mo, g0 = res.model, res.model.fit.model
        f = np.linspace(0.1, 6.0, 300)
        k = gs[0].k_virt
        Gp = g_ff_model(g0, f, k, mo.mass, mo.delay)
        ax[0, 0].plot(
            f,
            np.abs(Gp) / k,
            color="k",
            ls="--",
            lw=1.0,
            label=f"model prediction, m_c {mo.mass:.1f} kg, t_dc {mo.delay * 1e3:.2f} ms",
        )
        ax[1, 0].plot(f, np.degrees(np.angle(Gp)), color="k", ls="--", lw=1.0)
        ax[0, 0].legend(ncol=1, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return [save(fig, folder, "bench-gff")]


def _grid_figure(res: BenchResult, folder: Path, grid, setting, label, title, name: str) -> list[Path]:
    """G_FF of the sweeps run at several values of one compensation ``setting`` (the ``grid``'s), in its order;
    ``title(grid)`` the figure's title."""
    if grid is None:
        return []
    group = sorted((g for g in res.guidance if g.id in grid.ids), key=setting)
    fig, ax = new_figure(2, 1, (9, 6.5), sharex=True)
    _bode(ax[0, 0], ax[1, 0], group, label, title(grid))
    return [save(fig, folder, name)]


def _mass_figure(res: BenchResult, folder: Path) -> list[Path]:
    """The inertia-compensation sweeps' G_FF (fig. 14b)."""
    return _grid_figure(
        res,
        folder,
        res.mass_grid,
        lambda g: g.mass_c,
        lambda g: f"m_c {g.mass_c:g} kg",
        lambda grid: f"inertia compensation ({PAPER}, fig. 14b): optimum {grid.value:.1f} kg between the grid points",
        "bench-inertia-compensation",
    )


def _delay_figure(res: BenchResult, folder: Path) -> list[Path]:
    """The delay-compensation sweeps' G_FF (fig. 15b)."""
    return _grid_figure(
        res,
        folder,
        res.delay_grid,
        lambda g: g.t_dc,
        lambda g: f"t_dc {g.t_dc * 1e3:g} ms",
        lambda grid: (
            f"delay compensation at m_c {grid.held:g} kg ({PAPER}, fig. 15b): optimum {grid.value * 1e3:.2f} ms"
        ),
        "bench-delay-compensation",
    )


def _optimum_figure(res: BenchResult, folder: Path) -> list[Path]:
    """The error over the grid of settings, the bench model's optimum, and the delay table."""
    if res.mass_grid is None and res.delay_grid is None and res.model is None:
        return []
    fig, ax = new_figure(1, 3, (13, 4))
    usable = res.model is not None and res.model.usable
    for a, grid, scale, unit, what, mval in (
        (
            ax[0, 0],
            res.mass_grid,
            1.0,
            "kg",
            ("stiffness error (-)", "sum over the bins of (|G_FF|/k_virt - 1)^2"),
            res.model.mass if usable else None,
        ),
        (
            ax[0, 1],
            res.delay_grid,
            1e-3,
            "ms",
            ("phase error (rad^2)", "sum over the bins of (arg G_FF)^2"),
            res.model.delay if usable else None,
        ),
    ):
        if grid is not None:
            s = np.array(grid.settings) / scale
            a.plot(s, grid.errors, "o-", color="C0", label="sweeps")
            a.axvline(
                grid.value / scale,
                color="C0",
                ls="--",
                lw=1,
                label=f"between grid points {grid.value / scale:.2f} {unit}",
            )
        if mval is not None:
            a.axvline(mval / scale, color="C3", ls=":", lw=1.5, label=f"bench model {mval / scale:.2f} {unit}")
        a.set_xlabel(f"{'inertia compensation mass' if unit == 'kg' else 'delay compensation time'} ({unit})")
        a.set_ylabel(what[0])
        a.set_title(what[1], fontsize=8)
        a.set_yscale("log")
        a.legend(fontsize=7, loc="upper right")  # (the sweeps fall from the left: the corner is free)
    a = ax[0, 2]
    if res.table is not None:
        rows, how = res.table
        a.plot([f for f, _ in rows], [d * 1e3 for _, d in rows], "o-", color="C0", label=f"DCvar ({how})")
    if res.model is not None and res.model.usable and res.table is not None and res.table[1] != "model":
        a.plot(
            [f for f, _ in res.model.table],
            [d * 1e3 for _, d in res.model.table],
            "s--",
            color="C3",
            label="DCvar (bench model)",
        )
    a.set_xlabel("frequency (Hz)")
    a.set_ylabel("delay compensation (ms)")
    a.legend()
    return [save(fig, folder, "bench-optimum")]


def _feedback_figures(res: BenchResult, folder: Path) -> list[Path]:
    """Each feedback sweep's G_FB against the fitted bench and peak value control simulated on it."""
    out = []
    for fb in res.feedback:
        fig, ax = new_figure(3, 1, (9, 8.5), heights=[2, 1.4, 2.4])
        fig.subplots_adjust(hspace=0.45)
        m, p, tt = ax[0, 0], ax[1, 0], ax[2, 0]
        m.plot(fb.bode.f, np.abs(fb.bode.H), color="C0", label="H1 measured")
        Gm = g_fb_model(fb.fit.model, fb.bode.f)
        m.plot(fb.bode.f, np.abs(Gm), color="C3", ls="--", label="fitted bench")
        m.plot(fb.bode.f, fb.bode.coherence, color="0.6", lw=0.8, label="coherence")
        m.set_ylabel("|G_FB|")
        m.set_title(f"{fb.id}: G_FB reference to measured force")
        m.legend()
        p.plot(fb.bode.f, np.degrees(np.angle(fb.bode.H)), color="C0")
        p.plot(fb.bode.f, np.degrees(np.angle(Gm)), color="C3", ls="--")
        p.set_ylabel("arg G_FB (deg)")
        p.set_xlabel("frequency (Hz)")
        tt.plot(fb.sim_t, fb.sim_without, color="C7", lw=0.6, label=f"without PVC: {fb.deviation_without[0]:.1f} %")
        tt.plot(fb.sim_t, fb.sim_with, color="C2", lw=0.6, label=f"with PVC: {fb.deviation_with[0]:.1f} %")
        for s in (+1, -1):
            tt.axhline(fb.offset + s * fb.amplitude, color="k", lw=0.7, ls="--")
        tt.set_xlabel("time (s)")
        tt.set_ylabel("simulated force (N)")
        tt.set_title(f"peak value control on the fitted bench (measured without: {fb.deviation[0]:.1f} %)")
        tt.legend(loc="upper left")
        out.append(save(fig, folder, f"bench-feedback-{fb.id.replace('/', '_')}"))
    return out


def _ratio_figure(res: BenchResult, folder: Path) -> list[Path]:
    """The ratio table: rack travel per steering-wheel radian over the steering angle."""
    if not res.ratio:
        return []
    fig, ax = new_figure(1, 1, (9, 3.5))
    a = ax[0, 0]
    a.plot([math.degrees(x) for x, _ in res.ratio], [r * 1e3 for _, r in res.ratio], "o-", ms=3)
    a.set_xlabel("steering angle (deg)")
    a.set_ylabel("ratio (mm/rad)")
    a.set_title(f"{res.ratio_id}: rack travel per steering-wheel radian (universal-joint error included)")
    return [save(fig, folder, "bench-ratio")]


def bench_report(res: BenchResult, folder: str | Path) -> list[Path]:
    """Draw calibrate-bench's figures into ``folder`` (each where the calibration has its data) and write its tables;
    their paths."""
    folder = Path(folder)
    out: list[Path] = []
    for draw in (_gff_figure, _mass_figure, _delay_figure, _optimum_figure, _feedback_figures, _ratio_figure):
        out += draw(res, folder)
    if not collecting_figures():  # (Result.plot: the figures only, nothing written)
        folder.mkdir(parents=True, exist_ok=True)
        out.append(atomic_write_text(folder / "bench-tables.md", tables_md(res)))
    return out


def tables_md(res: BenchResult) -> str:
    """The calibration's tables (guidance and feedback sweeps, the optimum) as Markdown."""
    lines = [
        "# calibrate-bench tables",
        "",
        "## Guidance sweeps (tables 5 and 6): stiffness deviation and phase delay over 0.5-4.5 Hz",
        "",
        "| experiment | m_c (kg) | t_dc (ms) | max dev (%) | mean dev (%) | max phase (deg) | mean phase (deg) "
        "| stiffness error | phase error |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for g in res.guidance:
        t = g.table
        lines.append(
            f"| {g.id} | {g.mass_c:g} | {g.t_dc * 1e3:g} | {t['stiffness_deviation_max_pct']:.1f} | "
            f"{t['stiffness_deviation_mean_pct']:.1f} | {t['phase_delay_max_deg']:.1f} | "
            f"{t['phase_delay_mean_deg']:.1f} | {g.stiffness_error:.4g} | {g.phase_error:.4g} |"
        )
    lines += ["", "## Compensation", "", "| | sweeps | bench model |", "|---|---|---|"]
    mg, dg, mo = res.mass_grid, res.delay_grid, res.model
    withheld = f"withheld ({mo.withheld})" if mo is not None and not mo.usable else None
    mo = mo if mo is not None and mo.usable else None
    lines.append(
        f"| inertia compensation mass (kg) | {f'{mg.value:.1f}' if mg else '-'} | "
        f"{f'{mo.mass:.1f} +- {mo.mass_std:.1f}' if mo else withheld or '-'} |"
    )
    lines.append(
        f"| delay compensation (ms) | {f'{dg.value * 1e3:.2f}' if dg else '-'} | "
        f"{f'{mo.delay * 1e3:.2f} +- {mo.delay_std * 1e3:.2f}' if mo else withheld or '-'} |"
    )
    if res.feedback:
        lines += [
            "",
            "## Feedback sweeps (table 3): amplitude deviation",
            "",
            "| experiment | measured (%) | simulated without PVC (%) | simulated with PVC (%) | max with PVC (%) |",
            "|---|---|---|---|---|",
        ]
        for fb in res.feedback:
            lines.append(
                f"| {fb.id} | {fb.deviation[0]:.1f} | {fb.deviation_without[0]:.1f} | "
                f"{fb.deviation_with[0]:.1f} | {fb.deviation_with[1]:.1f} |"
            )
    return "\n".join(lines) + "\n"
