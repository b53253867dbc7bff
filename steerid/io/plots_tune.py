"""tune-pid's report: the scenario with the tuned and the original controller, the original
controller replayed on the model against its recorded log, and the perturbed plants."""

from __future__ import annotations

from pathlib import Path

from ..core.tune import Replay, Tuning
from .figures import new_figure, save


def tune_report(tu: Tuning, rp: Replay | None, folder: str | Path) -> list[Path]:
    folder = Path(folder)
    out = []
    fig, ax = new_figure(2, 1, (9, 6.5), heights=[3, 2], sharex=True)
    p, u = ax[0, 0], ax[1, 0]
    r = tu.response
    p.plot(r.t, r.sp, color="k", lw=0.8, ls=":", label="setpoint")
    p.plot(r.t, r.y, color="C2", lw=1.2, label=f"tuned kp {tu.gains[0]:.3g}, ki {tu.gains[1]:.3g}, kd {tu.gains[2]:.3g}")
    u.plot(r.t, r.u, color="C2", lw=1.0, label="tuned")
    if tu.baseline is not None:
        c, _, br = tu.baseline
        p.plot(br.t, br.y, color="C7", lw=1.0, ls="--", label=f"original kp {c.kp:.3g}, ki {c.ki:.3g}, kd {c.kd:.3g}")
        u.plot(br.t, br.u, color="C7", lw=0.9, ls="--", label="original")
    p.set_ylabel("motor-shaft position (rad)")
    p.set_title(f"scenario: rise {tu.metrics.rise_time_s:.3g} s, overshoot {tu.metrics.overshoot_pct:.3g} %, "
                f"peak {tu.metrics.peak_voltage_V:.3g} V")
    p.legend()
    u.set_ylabel("controller output (V)")
    u.set_xlabel("time (s)")
    u.legend()
    out.append(save(fig, folder, "tune-scenario"))
    if rp is not None:
        fig, ax = new_figure(2, 1, (9, 6), heights=[3, 1.5], sharex=True)
        a, e = ax[0, 0], ax[1, 0]
        a.plot(rp.t, rp.recorded, color="C0", lw=1.2, label="recorded")
        a.plot(rp.t, rp.model, color="C3", lw=1.0, ls="--", label="model with the original controller")
        a.set_title(f"{rp.id}: the model predicts the real loop with fit {rp.fit_pct:.2f} %")
        a.set_ylabel("position (rad)")
        a.legend()
        e.plot(rp.t, rp.model - rp.recorded, color="C2", lw=0.8)
        e.set_ylabel("model - recorded (rad)")
        e.set_xlabel("time (s)")
        e.set_title(f"RMS {rp.rms:.3g} rad")
        out.append(save(fig, folder, "tune-baseline-replay"))
    fig, ax = new_figure(1, 1, (9, 4))
    a = ax[0, 0]
    names = [n for n, _, _ in tu.robustness]
    a.barh(range(len(names)), [m.rise_time_s if m.rise_time_s < float("inf") else float("nan")
                               for _, m, _ in tu.robustness],
           color=["C2" if ok else "C3" for _, _, ok in tu.robustness])
    a.set_yticks(range(len(names)), names)
    a.axvline(tu.metrics.rise_time_s, color="k", ls="--", lw=0.8, label="nominal")
    a.set_xlabel("worst rise time (s); red: not stable; missing: a step that never reaches 90 %")
    a.set_title(f"tuned gains on perturbed plants; margins {tu.margins.get('gain_margin_dB', float('nan')):.3g} dB, "
                f"{tu.margins.get('phase_margin_deg', float('nan')):.3g} deg")
    a.legend()
    out.append(save(fig, folder, "tune-robustness"))
    return out
