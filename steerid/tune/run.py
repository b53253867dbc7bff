"""tune-pid as one call: the scenario from the baseline log and tune.yaml, the search, the replay of
the original controller, pid.yaml's document, the summary and the figures (a :class:`Result`)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Mapping

from ..core.recording import RecordingSet
from ..errors import InputError
from ..io.result import Result
from ..lazy import lazy
from ..models.params import Model
from ..version import __version__
from .document import parse_config, pid_doc, read_config
from .scenario import Scenario, from_log, replay
from .search import Tuning, tune

tune_report = lazy("steerid.tune.figures", "tune_report")


def _lines(res: Tuning, sc: Scenario) -> list[str]:
    kp, ki, kd = res.gains
    mt, mg = res.metrics, res.margins
    lines = [f"pid: kp {kp:.4g} V/rad, ki {ki:.4g} V/(rad s), kd {kd:.4g} V s/rad at {sc.rate_hz:g} Hz "
             f"(R = {res.R:.3g}; search from the {res.start})",
             f"tuned:    rise {mt.rise_time_s:.3g} s, overshoot {mt.overshoot_pct:.3g} %, settling "
             f"{mt.settling_time_s:.3g} s, final error {mt.steady_state_error:.3g} rad, peak {mt.peak_voltage_V:.3g} V; "
             f"margins {mg.gain_margin_dB:.3g} dB, {mg.phase_margin_deg:.3g} deg, Ms {mg.peak_sensitivity:.3g}"]
    dm, dg = res.design_metrics, res.design.margins
    lines.append(f"SIMC:     kp {res.design.gains[0]:.4g}, ki {res.design.gains[1]:.4g}, kd {res.design.gains[2]:.4g}: "
                 f"rise {dm.rise_time_s:.3g} s, overshoot {dm.overshoot_pct:.3g} %, final error "
                 f"{dm.steady_state_error:.3g} rad; margins {dg.gain_margin_dB:.3g} dB, {dg.phase_margin_deg:.3g} deg, "
                 f"Ms {dg.peak_sensitivity:.3g}")
    if res.baseline is not None:
        bm, bg = res.baseline[1], res.baseline[3]
        lines.append(f"baseline: rise {bm.rise_time_s:.3g} s, overshoot {bm.overshoot_pct:.3g} %, settling "
                     f"{bm.settling_time_s:.3g} s, final error {bm.steady_state_error:.3g} rad, peak "
                     f"{bm.peak_voltage_V:.3g} V; margins {bg.gain_margin_dB:.3g} dB, {bg.phase_margin_deg:.3g} deg, "
                     f"Ms {bg.peak_sensitivity:.3g}")
    lines.append(f"robustness: the loop holds on {sum(ok for *_, ok in res.cases)}/{len(res.cases)} plants "
                 f"(model, inertia and friction +-{res.constraints.perturbation:.0%}, base model, one more sample "
                 f"of delay)")
    return lines


def tune_result(m: Model, model_arg, bset: RecordingSet | None, config: str | Path | Mapping | None) -> Result:
    """Tune ``m``; ``bset`` holds the original controller's closed-loop log, ``config`` is tune.yaml
    (a path or its parsed mapping)."""
    sc = Scenario()
    ctrl = rec = None
    if bset is not None:
        recs = bset.of_kind("closed-loop")
        if not recs:
            raise InputError(f"{bset.manifest}: --baseline: no closed-loop experiment holds an original controller")
        rec = recs[0]
        ctrl = rec.controller
        q = bset.rig.position_quantum if not bset.rig.linear else None
        sc = from_log(rec, bset.rig.voltage_limit_V or sc.v_limit, q or 0.0)
    if isinstance(config, Mapping):
        sc, x0, cons = parse_config(dict(config), "tune config", sc)
    else:
        sc, x0, cons = read_config(Path(config) if config is not None else None, sc)
    if x0 is None and ctrl is not None:
        x0 = (ctrl.kp, ctrl.ki, ctrl.kd)
    res = tune(m, sc, x0=x0, baseline=ctrl, constraints=cons)
    replay_run = replay(m, rec, sc.v_limit, sc.quantum or None) if rec is not None else None
    replay_doc = {"experiment": replay_run.id, "fit_pct": replay_run.fit_pct, "rms_rad": replay_run.rms} if replay_run is not None else None
    final_sc = dataclasses.replace(sc, R=res.R)
    name = model_arg if isinstance(model_arg, (str, Path)) else "<model>"
    return Result("tune-pid", res, pid_doc(res, final_sc, replay_doc), tuple(_lines(res, sc)), tuple(res.notes),
                  f"steerid {__version__} tune-pid --model {name}", lambda f: tune_report(res, replay_run, f))
