"""fit-motor's report: one PNG per experiment kind with data, fit and residuals."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .fit import MotorFit, current_line, speed_line
from ..core.recording import RecordingSet
from ..core.signal import sg_derivative, uniform
from ..io.figures import new_figure, save


def _line(res_fit, title, xlabel, ylabel, folder, name, xs=1.0, ys=1.0, label="fit", curve=None):
    fig, ax = new_figure(2, 1, (8, 6), heights=[3, 1.3], sharex=True)
    a, r = ax[0, 0], ax[1, 0]
    x, y, used = res_fit.x * xs, res_fit.y * ys, res_fit.used
    step = max(1, len(x) // 4000)
    a.plot(x[used][::step], y[used][::step], ".", ms=3, label="measured")
    if (~used).any():
        a.plot(x[~used], y[~used], "x", color="grey", label="not used (shaft at rest)")
    if curve is None:
        order = np.argsort(x)
        curve = (x[order], res_fit.predict[order] * ys)
    a.plot(*curve, "-", color="C3", lw=1.5, label=label)
    a.set_ylabel(ylabel)
    a.set_title(title)
    a.legend()
    resid = y - res_fit.predict * ys
    r.plot(x[used][::step], resid[used][::step], ".", ms=3, color="C0")
    r.axhline(0, color="k", lw=0.8)
    r.set_xlabel(xlabel)
    r.set_ylabel(f"residual\n{ylabel.split('(')[-1].rstrip(')') if '(' in ylabel else ''}")
    return save(fig, folder, name)


def motor_report(res: MotorFit, rset: RecordingSet, folder: str | Path) -> list[Path]:
    """Write the figures; returns their paths."""
    out = []
    m = res.motor
    if res.speed is not None:
        K, sK = m.K, res.std["K"]
        V = np.linspace(min(res.speed.x.min(), 0.0), max(res.speed.x.max(), 0.0), 801)
        w = speed_line(V, K, res.V0)
        out.append(
            _line(
                res.speed,
                f"speed vs voltage '{res.speed.id}': K = {K:.4g} +- {sK:.2g} rad/s per V, V0 = {res.V0:.3g} V",
                "voltage (V)",
                "steady speed (rad/s)",
                folder,
                "speed-vs-voltage",
                label="fit: w = K (V - sgn(V) V0), at rest for |V| < V0",
                curve=(V, w),
            )
        )
    if res.generator is not None:
        g = res.generator.result
        out.append(
            _line(
                res.generator,
                f"generator '{res.generator.id}': kg = {g.x[0]:.5g} +- {g.std[0]:.2g} V s/rad",
                "encoder speed, Savitzky-Golay (rad/s)",
                "generated voltage (V)",
                folder,
                "generator",
            )
        )
    if res.arm is not None:
        out.append(
            _line(
                res.arm,
                f"torque arm '{res.arm.id}': kt = {m.kt:.5g} +- {res.std['kt']:.2g} N m/A, "
                f"intercept friction {res.Tcf_arm:.3g} N m",
                "load torque m g l (N m)",
                "current (A)",
                folder,
                "torque-arm",
            )
        )
    if res.no_load is not None:
        x = res.no_load.result.x
        b_i, _, tcf_i, _ = current_line(m.kt, res.std["kt"], res.no_load)
        ws = np.linspace(min(res.no_load.x.min(), 0.0), max(res.no_load.x.max(), 0.0), 801)
        out.append(
            _line(
                res.no_load,
                f"no-load currents '{res.no_load.id}': b = {b_i:.4g} N m s/rad, Tcf = {tcf_i:.3g} N m "
                f"(b with the speed line: {m.b:.4g} +- {res.std['b']:.2g})",
                "steady speed (rad/s)",
                "current (A)",
                folder,
                "no-load-current",
                label="fit: i = (b w + Tcf sgn(w)) / kt",
                curve=(ws, np.where(ws != 0.0, x[0] * ws + x[1] * np.sign(ws), np.nan)),
            )
        )
    if res.breakaways:
        out.append(_breakaway(res, folder))
    if res.steps is not None:
        out.append(_steps(res, folder))
    return out


def _breakaway(res: MotorFit, folder) -> Path:
    fig, ax = new_figure(2, 1, (8, 6), heights=[3, 1.3])
    a, r = ax[0, 0], ax[1, 0]
    for j, b in enumerate(res.breakaways):
        w = b.window
        tw = b.t[w] - b.t_break
        c = f"C{j % 10}"
        a.plot(tw, b.theta[w] - b.model[0], ".", ms=3, color=c, label=f"'{b.id}': {b.i_break:.4g} A")
        a.plot(tw, b.model - b.model[0], "-", color=c, lw=1)
        r.plot(tw, b.theta[w] - b.model, ".", ms=2, color=c)
    a.axvline(0, color="k", lw=0.8, ls="--")
    a.set_ylabel("shaft angle (rad)")
    a.set_title(f"break-away: cubic onset fit, Tcf = kt i_break = {res.motor.Tcf:.4g} +- {res.std['Tcf']:.2g} N m")
    a.legend(title="break-away current")
    r.axhline(0, color="k", lw=0.8)
    r.set_xlabel("time from fitted onset (s)")
    r.set_ylabel("residual (rad)")
    return save(fig, folder, "breakaway")


def _steps(res: MotorFit, folder) -> Path:
    step_fits = res.steps
    m = res.motor
    fig, ax = new_figure(3, 1, (8, 9), heights=[3, 1.3, 1.8])
    a, r, tt = ax[0, 0], ax[1, 0], ax[2, 0]
    ilim = step_fits.ilim
    # one colour a step voltage (its colour bar), the measured speed solid and its fit dashed in the same colour;
    # the residuals of at most six steps (the extremes and between), not twenty overlaid
    import matplotlib as mpl
    from matplotlib.lines import Line2D

    volts = np.array([s.V for s in step_fits.steps])
    lo, hi = (float(np.min(volts)), float(np.max(volts))) if len(volts) else (0.0, 1.0)
    both = lo < 0 < hi  # (steps both ways: a diverging map about 0 V; one way: a sequential one)
    vmax = max(abs(lo), abs(hi), 1e-9)
    norm = mpl.colors.Normalize(-vmax, vmax) if both else mpl.colors.Normalize(lo, hi if hi > lo else lo + 1)
    cmap = mpl.colormaps["coolwarm" if both else "viridis"]
    order = np.argsort(volts)
    shown = set(order[np.unique(np.linspace(0, len(order) - 1, min(6, len(order))).round().astype(int))].tolist())
    for i, s in enumerate(step_fits.steps):
        c = cmap(norm(s.V))
        tu, (th,), _ = uniform(s.t, s.theta)
        w_meas = sg_derivative(tu, th, window_s=max(0.01, 5 * s.dt))
        th_fit, w_fit = step_fits.position(i)
        a.plot(tu, w_meas, "-", color=c, lw=1.2)
        a.plot(s.t, w_fit, "--", color="k", lw=0.7)
        if i in shown:
            r.plot(s.t, s.theta - th_fit, "-", color=c, lw=0.8, label=f"{s.V:.3g} V")
    fig.colorbar(mpl.cm.ScalarMappable(norm=norm, cmap=cmap), ax=a, label="step voltage (V)", pad=0.01)
    a.legend(
        [Line2D([], [], color="grey", lw=1.2), Line2D([], [], color="k", ls="--", lw=0.7)],
        ["measured (S-G speed), colour: step voltage", "fitted"],
        fontsize=7,
        loc="lower right",
    )
    r.legend(
        fontsize=7,
        title=f"{len(shown)} of {len(volts)}\nsteps",
        title_fontsize=7,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        borderaxespad=0.0,
    )
    a.set_ylabel("speed (rad/s)")
    lim = (
        f"current limit {ilim:.3g} A modelled"
        if np.isfinite(ilim)
        else f"electrical lag L/R {step_fits.taue * 1e3:.3g} ms modelled"
        if step_fits.lag_detected
        else "no drive effect seen"
    )
    a.set_title(f"voltage steps: measured (solid, S-G speed) and fitted (dashed); {lim}")
    r.axhline(0, color="k", lw=0.8)
    r.set_xlabel("time from step (s)")
    r.set_ylabel("position residual (rad)")
    Vs = np.array([abs(s.V) for s in step_fits.steps])
    tt.errorbar(Vs, step_fits.tau * 1e3, yerr=step_fits.tau_std * 1e3, fmt="o", ms=4, label="per step")
    mark = step_fits.limited
    if mark.any():
        tt.plot(Vs[mark], step_fits.tau[mark] * 1e3, "s", mfc="none", ms=8, color="C3", label="current-limited start")
    tt.axhline(m.tau * 1e3, color="k", lw=1, label=f"mean {m.tau * 1e3:.4g} ms")
    tt.axhspan(
        (m.tau - res.tau_spread) * 1e3,
        (m.tau + res.tau_spread) * 1e3,
        color="grey",
        alpha=0.2,
        label=f"spread +- {res.tau_spread * 1e3:.2g} ms",
    )
    tt.set_xlabel("step voltage (V)")
    tt.set_ylabel("tau (ms)")
    tt.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, folder, "motor-step")
