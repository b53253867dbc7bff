"""tune-pid as one call: the scenario from the baseline log and tune.yaml, the search, the replay of
the original controller, pid.yaml's document, the summary and the figures (a :class:`Result`)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Mapping

from ..core.recording import RecordingSet
from ..errors import InputError
from ..result import Result
from .command import SPEC
from ..lazy import lazy
from ..models.params import Model
from ..version import __version__
from .document import parse_tune_config, pid_doc, read_config
from .linear import LoopMargins
from .scenario import Metrics, Scenario, from_log, replay
from .search import Tuning, tune

tune_report = lazy("steerid.tune.figures", "tune_report")


def _seconds(v: float) -> str:
    return f"{v:.3g} s" if math.isfinite(v) else "not reached"


def _run_line(label: str, mt: Metrics, mg: LoopMargins) -> str:
    return (
        f"{label} rise {_seconds(mt.rise_time_s)}, overshoot {mt.overshoot_pct:.3g} %, settling "
        f"{_seconds(mt.settling_time_s)}, final error {mt.steady_state_error:.3g} rad, "
        f"peak {mt.peak_voltage_V:.3g} V "
        f"(demand {mt.peak_demand_V:.3g} V); margins {mg.gain_margin_dB:.3g} dB, {mg.phase_margin_deg:.3g} deg, "
        f"Ms {mg.peak_sensitivity:.3g}"
    )


def _lines(res: Tuning, sc: Scenario) -> list[str]:
    p = res.pid
    extra = ""
    if "setpoint_weight" in res.form.free or p.setpoint_weight != 1.0:
        extra += f", setpoint weight {p.setpoint_weight:.3g}"
    if p.friction_V > 0:
        extra += f", friction compensation {p.friction_V:.3g} V outside {res.form.deadband_rad:.3g} rad"
    lines = [
        f"pid: kp {p.kp:.4g} V/rad, ki {p.ki:.4g} V/(rad s), kd {p.kd:.4g} V s/rad{extra} at {sc.rate_hz:g} Hz "
        f"(derivative of the {res.form.derivative}; R = {res.R:.3g}; search from the {res.start})",
        _run_line("tuned:   ", res.metrics, res.margins)
        + f"; {'within' if res.within_tolerance else 'NOT within'} the tolerance {res.tolerance_rad:.3g} rad",
    ]
    d = res.design
    lines.append(
        f"SIMC:     kp {d.gains[0]:.4g}, ki {d.gains[1]:.4g}, kd {d.gains[2]:.4g}: "
        + _run_line("", res.design_metrics, d.margins).strip()
    )
    if res.baseline is not None:
        lines.append(_run_line("baseline:", res.baseline.metrics, res.baseline.margins))
    n = len(res.plants)
    lines.append(
        f"robustness: stable on {sum(q.stable for q in res.plants)}/{n} plants, meets the constraints "
        f"(margins, tolerance) on {sum(q.meets for q in res.plants)}/{n} (model, inertia and friction "
        f"+-{res.constraints.perturbation:.0%}, base model, one more sample of delay)"
    )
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
        sc, x0, cons = parse_tune_config(dict(config), "tune config", sc)
    else:
        sc, x0, cons = read_config(Path(config) if config is not None else None, sc)
    if x0 is None and ctrl is not None:
        x0 = (ctrl.kp, ctrl.ki, ctrl.kd)
    res = tune(m, sc, x0=x0, baseline=ctrl, constraints=cons)
    replay_run = replay(m, rec, sc.v_limit, sc.quantum or None) if rec is not None else None
    replay_doc = (
        {"experiment": replay_run.id, "fit_pct": replay_run.fit_pct, "rms_rad": replay_run.rms}
        if replay_run is not None
        else None
    )
    final_sc = dataclasses.replace(sc, R=res.R)
    name = model_arg if isinstance(model_arg, (str, Path)) else "<model>"
    return SPEC.result(
        res,
        pid_doc(res, final_sc, replay_doc),
        _lines(res, sc),
        res.notes,
        f"steerid {__version__} tune-pid --model {name}",
        lambda f: tune_report(res, replay_run, f),
    )
