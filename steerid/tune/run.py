"""tune-pid as one call: the scenario from the baseline log and tune.yaml, the search, the replay of
the original controller, pid.yaml's document, the summary and the figures (a :class:`Result`)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Mapping

from ..core.recording import RecordingSet
from ..errors import InputError, NoAnswerError
from ..result import Result
from .command import SPEC
from ..lazy import lazy
from ..models.params import Model
from ..version import __version__
from .document import alternative_doc, parse_tune_config, pid_doc, read_config
from .linear import LoopMargins
from .scenario import Metrics, Scenario, from_log, metrics, replay, simulate, step_holds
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


# the best form a rig's controller can take beside its textbook PID (docs/recordings.md's controller block:
# ``derivative: measurement``; a friction compensation steerid tunes with the gains, docs/tune-pid.md)
ALTERNATIVE_FORM = {"derivative": "measurement", "friction_compensation_V": None}


def _alternative(m: Model, sc: Scenario, x0, cons, res: Tuning) -> tuple[Tuning | None, str]:
    """Where the rig's textbook form misses its tolerance on the recorded moves: the same search on the best form
    its controller can take (:data:`ALTERNATIVE_FORM`), and a line why none was found; (None, "") otherwise."""
    if res.within_tolerance or not sc.form.plain:
        return None, ""
    alt_sc = dataclasses.replace(sc, form=dataclasses.replace(sc.form, **ALTERNATIVE_FORM))
    try:
        return tune(m, alt_sc, x0=x0, constraints=cons), ""
    except NoAnswerError as exc:
        return None, f"the derivative of the measurement with a friction compensation: no answer ({exc})"


LONGER = 2.0  # the way forward's holds, relative to the recorded moves'


def _on_longer_holds(m: Model, tu: Tuning, sc: Scenario, cons) -> tuple[float, float, bool]:
    """``tu``'s form when every hold of ``sc`` lasts LONGER times as long: (the final error of its gains as they are,
    of its gains tuned again on those holds, and whether those meet the tolerance on every plant); rad."""
    longer = dataclasses.replace(
        sc, targets=tuple((LONGER * t, a) for t, a in sc.targets), duration=LONGER * sc.duration, form=tu.form
    )
    same = float(metrics(simulate(m, tu.pid, dataclasses.replace(longer, R=tu.R))).steady_state_error)
    try:
        again = tune(m, longer, x0=(tu.pid.kp, tu.pid.ki, tu.pid.kd), constraints=cons)
    except NoAnswerError:
        return same, math.nan, False
    return same, float(again.metrics.steady_state_error), again.within_tolerance


def _way_forward(res: Tuning, alt: Tuning | None, why_not: str, sc: Scenario, longer) -> list[str]:
    """The summary's lines where the rig's form misses its tolerance: by how much, why (friction against the
    integral in the holds, the derivative of the setpoint steps asking more than the drive gives) and the best
    form the rig's controller can take, with its figures."""
    if res.within_tolerance:
        return []
    mt, tol = res.metrics, res.tolerance_rad
    holds = step_holds(sc) or [sc.duration]
    span = f"{min(holds):.3g}" + (f"-{max(holds):.3g}" if max(holds) > min(holds) * 1.01 else "")
    lines = [
        f"short of the tolerance: final error {mt.steady_state_error:.3g} rad against {tol:.3g} rad "
        f"({mt.steady_state_error / tol:.3g} x): Coulomb friction holds the axis short while the integral builds "
        f"up, in holds of {span} s (the recorded moves')"
    ]
    if mt.peak_demand_V > sc.v_limit * (1 + 1e-9):
        kick = res.pid.kd * sc.largest_move() * sc.rate_hz
        src = (
            f"the derivative of each setpoint step (kd x step x rate = {kick:.3g} V)"
            if res.form.derivative == "error"
            else "the proportional and integral action"
        )
        lines.append(
            f"its demand {mt.peak_demand_V:.3g} V against the drive's {sc.v_limit:g} V: {src}, clamped by the drive"
        )
    if alt is None:
        if why_not:
            lines.append(why_not)
        return lines
    am = alt.metrics
    lines.append(
        f"best form the rig's controller can take: derivative of the measurement, friction compensation "
        f"{alt.pid.friction_V:.3g} V (kp {alt.pid.kp:.4g}, ki {alt.pid.ki:.4g}, kd {alt.pid.kd:.4g}): final error "
        f"{am.steady_state_error:.3g} rad ({'within' if alt.within_tolerance else 'NOT within'} {tol:.3g}), demand "
        f"{am.peak_demand_V:.3g} V"
        + (
            f" (no derivative kick: kp x step = {alt.pid.kp * sc.largest_move():.3g} V, clamped by the drive)"
            if am.peak_demand_V > sc.v_limit * (1 + 1e-9)
            else ""
        )
        + f", margins {alt.margins.gain_margin_dB:.3g} dB, {alt.margins.phase_margin_deg:.3g} "
        f"deg; meets the constraints on {sum(q.meets for q in alt.plants)}/{len(alt.plants)} plants "
        "(pid.yaml's alternative, tune-forms.png)"
    )
    if longer is not None:
        same, again, ok = longer
        lines.append(
            f"still {am.steady_state_error / tol:.3g} x the tolerance in these holds; on holds {LONGER:g} x as long "
            f"the best form's gains as they are leave {same:.3g} rad, tuned again on them {again:.3g} rad "
            + (
                f"(within {tol:.3g} on every plant): record the moves held longer and tune on them"
                if ok
                else f"(NOT within {tol:.3g} on every plant): loosen the tolerance (tune.yaml constraints) or "
                "lower the friction"
            )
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
    alt, why_not = _alternative(m, sc, x0, cons, res)
    longer = _on_longer_holds(m, alt, sc, cons) if alt is not None and not alt.within_tolerance else None
    replay_run = replay(m, rec, sc.v_limit, sc.quantum or None) if rec is not None else None
    replay_doc = (
        {"experiment": replay_run.id, "fit_pct": replay_run.fit_pct, "rms_rad": replay_run.rms}
        if replay_run is not None
        else None
    )
    final_sc = dataclasses.replace(sc, R=res.R)
    name = model_arg if isinstance(model_arg, (str, Path)) else "<model>"
    doc = pid_doc(res, final_sc, replay_doc)
    if alt is not None:
        doc["alternative"] = alternative_doc(alt, dataclasses.replace(sc, R=alt.R), LONGER, longer)
    return SPEC.result(
        res,
        doc,
        _lines(res, sc) + _way_forward(res, alt, why_not, sc, longer),
        res.notes,
        f"steerid {__version__} tune-pid --model {name}",
        lambda f: tune_report(res, replay_run, f, alt),
    )
