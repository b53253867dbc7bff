"""tune-pid's report: the recorded moves with the tuned, original and reference controllers, the
loop's Bode and Nyquist plots with the margin and Ms constraints, the perturbed plants, and the
original controller replayed on the model against its recorded log."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np

from ..io.figures import new_figure, save, table
from .linear import pid_response
from .scenario import Replay
from .search import Tuning


def _loops(tu: Tuning):
    """(label, colour, style, L(jw), w) of the tuned, reference and original loops."""
    p = tu.plant
    out = [
        (
            f"tuned kp {tu.gains[0]:.3g}, ki {tu.gains[1]:.3g}, kd {tu.gains[2]:.3g}",
            "C2",
            "-",
            pid_response(tu.gains, p.T, p.w) * p.P,
            p.w,
        ),
        (
            f"SIMC kp {tu.design.gains[0]:.3g}, ki {tu.design.gains[1]:.3g}, kd {tu.design.gains[2]:.3g}",
            "C1",
            "-.",
            pid_response(tu.design.gains, p.T, p.w) * p.P,
            p.w,
        ),
    ]
    if tu.baseline is not None:
        c, b = tu.baseline.controller, tu.baseline.plant
        out.append(
            (
                f"original kp {c.kp:.3g}, ki {c.ki:.3g}, kd {c.kd:.3g}",
                "C7",
                "--",
                pid_response((c.kp, c.ki, c.kd), b.T, b.w) * b.P,
                b.w,
            )
        )
    return out


def _scenario(tu: Tuning, folder: Path) -> Path:
    fig, ax = new_figure(2, 1, (10, 7), heights=[3, 2], sharex=True)
    p, u = ax[0, 0], ax[1, 0]
    r = tu.response
    p.plot(r.t, r.sp, color="k", lw=0.8, ls=":", label="setpoint")
    rows = [
        (r, "C2", "-", f"tuned kp {tu.gains[0]:.3g}, ki {tu.gains[1]:.3g}, kd {tu.gains[2]:.3g}"),
        (tu.design_response, "C1", "-.", "SIMC reference design"),
    ]
    if tu.baseline is not None:
        c, br = tu.baseline.controller, tu.baseline.response
        rows.append((br, "C7", "--", f"original kp {c.kp:.3g}, ki {c.ki:.3g}, kd {c.kd:.3g}"))
    for resp, col, ls, lab in rows:
        p.plot(resp.t, resp.y, color=col, lw=1.1, ls=ls, label=lab)
        u.plot(resp.t, resp.u, color=col, lw=0.9, ls=ls)
    m = tu.metrics
    p.set_ylabel("motor-shaft position (rad)")
    p.set_title(
        f"on the model: rise {m.rise_time_s:.3g} s, overshoot {m.overshoot_pct:.3g} %, final error "
        f"{m.steady_state_error:.3g} rad ({'within' if tu.within_tolerance else 'NOT within'} "
        f"{tu.tolerance_rad:.3g}), peak {m.peak_voltage_V:.3g} V"
    )
    p.legend(fontsize=8)
    u.set_ylabel("controller output (V)")
    u.set_xlabel("time (s)")
    return save(fig, folder, "tune-scenario")


def _loop(tu: Tuning, folder: Path) -> Path:
    fig, ax = new_figure(2, 2, (12, 7), sharex="col")
    mag, ph, nyq = ax[0, 0], ax[1, 0], ax[0, 1]
    ax[1, 1].remove()
    c = tu.constraints
    for lab, col, ls, L, w in _loops(tu):
        mag.semilogx(w, 20 * np.log10(np.abs(L)), color=col, ls=ls, lw=1.1, label=lab)
        ph.semilogx(w, np.degrees(np.unwrap(np.angle(L))), color=col, ls=ls, lw=1.1)
        nyq.plot(L.real, L.imag, color=col, ls=ls, lw=1.1)
    mag.axhline(0, color="k", lw=0.6)
    mag.axhline(-c.gain_margin_dB, color="C3", lw=0.7, ls=":", label=f"-{c.gain_margin_dB:g} dB (gain margin)")
    ph.axhline(-180, color="k", lw=0.6)
    ph.axhline(
        -180 + c.phase_margin_deg, color="C3", lw=0.7, ls=":", label=f"-180 + {c.phase_margin_deg:g} deg (phase margin)"
    )
    mg = tu.margins
    if math.isfinite(mg.crossover_rad_per_s):
        for a in (mag, ph):
            a.axvline(mg.crossover_rad_per_s, color="C2", lw=0.6, ls=":")
    mag.set_ylim(max(mag.get_ylim()[0], -60), min(mag.get_ylim()[1], 80))
    mag.set_ylabel("|L| (dB)")
    mag.set_title(
        f"loop gain, linearised: tuned {mg.gain_margin_dB:.3g} dB, {mg.phase_margin_deg:.3g} deg, "
        f"Ms {mg.peak_sensitivity:.3g}"
    )
    mag.legend(fontsize=7)
    ph.set_ylabel("phase (deg)")
    ph.set_xlabel("frequency (rad/s), up to the controller's Nyquist frequency")
    ph.legend(fontsize=7)
    th = np.linspace(0, 2 * np.pi, 400)
    rad = 1.0 / c.peak_sensitivity
    nyq.plot(
        -1 + rad * np.cos(th),
        rad * np.sin(th),
        color="C3",
        lw=0.8,
        ls=":",
        label=f"Ms = {c.peak_sensitivity:g}: L must stay outside",
    )
    nyq.plot(np.cos(th), np.sin(th), color="k", lw=0.5, alpha=0.5)
    nyq.plot([-1], [0], "k+", ms=10)
    nyq.set_xlim(-3, 1.5)
    nyq.set_ylim(-2.5, 2.0)
    nyq.set_aspect("equal")
    nyq.set_title("Nyquist")
    # (the shared column hid its tick labels: the Nyquist plane's own axes, labelled)
    nyq.tick_params(labelbottom=True, labelleft=True)
    nyq.set_xlabel("Re L(jw)")
    nyq.set_ylabel("Im L(jw)")
    # (below the plane: inside, it covered the curves that come in from the third quadrant)
    nyq.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.18), borderaxespad=0.0)
    return save(fig, folder, "tune-loop")


def _robustness(tu: Tuning, folder: Path) -> Path:
    notes = [textwrap.fill(n, 150) for n in tu.notes]
    n_lines = sum(n.count("\n") + 1 for n in notes)
    table_h = 1.2 + 0.42 * (len(tu.plants) + 1)
    notes_h = 0.3 + 0.2 * n_lines if notes else 0.0
    fig, ax = new_figure(2 if notes else 1, 1, (13, table_h + notes_h), heights=[table_h, notes_h] if notes else None)
    a = ax[0, 0]
    a.axis("off")
    if notes:  # the warnings the terminal printed, in the report too
        w = ax[1, 0]
        w.axis("off")
        w.text(
            0.0,
            1.0,
            "\n".join("warning: " + n for n in notes),
            va="top",
            ha="left",
            fontsize=7.5,
            transform=w.transAxes,
            color="#8a3b00",
        )
    head = [
        "plant",
        "stable",
        "meets",
        "gain margin dB",
        "phase margin deg",
        "Ms",
        "rise s",
        "overshoot %",
        "final error rad",
    ]
    cells = [
        [
            q.name,
            "yes" if q.stable else "NO",
            "yes" if q.meets else "no",
            f"{q.margins.gain_margin_dB:.3g}",
            f"{q.margins.phase_margin_deg:.3g}",
            f"{q.margins.peak_sensitivity:.3g}",
            f"{q.metrics.rise_time_s:.3g}" if math.isfinite(q.metrics.rise_time_s) else "-",
            f"{q.metrics.overshoot_pct:.3g}",
            f"{q.metrics.steady_state_error:.3g}",
        ]
        for q in tu.plants
    ]
    t = table(a, cells, head, loc="center")
    for i, q in enumerate(tu.plants):
        t[i + 1, 1].set_facecolor("#d8f0d8" if q.stable else "#f4c7c3")
        t[i + 1, 2].set_facecolor("#d8f0d8" if q.meets else "#fbe3b0")
    a.set_title(
        "tuned gains on the model and the perturbed plants (margins linearised; the rest on the "
        f"nonlinear loop; meets: margins and the {tu.tolerance_rad:.3g} rad tolerance)"
    )
    return save(fig, folder, "tune-robustness")


def _replay(replay_run: Replay, folder: Path) -> Path:
    fig, ax = new_figure(2, 1, (9, 6), heights=[3, 1.5], sharex=True)
    a, e = ax[0, 0], ax[1, 0]
    a.plot(replay_run.t, replay_run.recorded, color="C0", lw=1.2, label="recorded")
    a.plot(replay_run.t, replay_run.model, color="C3", lw=1.0, ls="--", label="model with the original controller")
    a.set_title(f"{replay_run.id}: the model predicts the real loop with fit {replay_run.fit_pct:.2f} %")
    a.set_ylabel("position (rad)")
    a.legend()
    e.plot(replay_run.t, replay_run.model - replay_run.recorded, color="C2", lw=0.8)
    e.set_ylabel("model - recorded (rad)")
    e.set_xlabel("time (s)")
    e.set_title(f"RMS {replay_run.rms:.3g} rad")
    return save(fig, folder, "tune-baseline-replay")


def _forms(tu: Tuning, alt: Tuning, folder: Path) -> Path:
    """The rig's textbook form and the best form its controller can take, on the same moves: positions with the
    tolerance band about each target, and the controller outputs (demand clamped by the drive)."""
    fig, ax = new_figure(2, 1, (10, 7), heights=[3, 2], sharex=True)
    p, u = ax[0, 0], ax[1, 0]
    r = tu.response
    p.plot(r.t, r.sp, color="k", lw=0.8, ls=":", label="setpoint")
    tol = tu.tolerance_rad
    p.fill_between(r.t, r.sp - tol, r.sp + tol, color="k", alpha=0.12, lw=0, label=f"tolerance +-{tol:.3g} rad")
    for t_, col, lab in (
        (tu, "C2", f"rig's form (derivative of the error): final error {tu.metrics.steady_state_error:.3g} rad"),
        (
            alt,
            "C0",
            f"derivative of the measurement, friction compensation {alt.pid.friction_V:.3g} V: final error "
            f"{alt.metrics.steady_state_error:.3g} rad",
        ),
    ):
        p.plot(t_.response.t, t_.response.y, color=col, lw=1.1, label=lab)
        u.plot(t_.response.t, t_.response.u, color=col, lw=0.9)
    p.set_ylabel("motor-shaft position (rad)")
    p.set_title("the rig's textbook PID against the best form its controller can take (tuned alike)")
    u.set_ylabel("controller output (V)")
    u.set_xlabel("time (s)")
    # (below the axes: inside, it covered the moves)
    u.legend(*p.get_legend_handles_labels(), fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.25), ncol=2)
    return save(fig, folder, "tune-forms")


def tune_report(tu: Tuning, replay_run: Replay | None, folder: str | Path, alt: Tuning | None = None) -> list[Path]:
    """Draw tune-pid's figures (scenario, loop, robustness, the replay and, where the rig's form misses its
    tolerance, the best form beside it) into ``folder``; their paths."""
    folder = Path(folder)
    out = [_scenario(tu, folder), _loop(tu, folder), _robustness(tu, folder)]
    if replay_run is not None:
        out.append(_replay(replay_run, folder))
    if alt is not None:
        out.append(_forms(tu, alt, folder))
    return out
