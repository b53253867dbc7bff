"""tune-pid's files: the optional tune.yaml config and pid.yaml (docs/cli.md keys)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..core.recording import Profile
from ..core.simexp import number_pairs
from ..errors import InputError
from ..io.recordings import load_yaml
from .linear import LoopMargins
from .scenario import Form, Metrics, Scenario
from .search import Constraints, Tuning

CONFIG_KEYS = {"scenario", "controller", "weights", "initial", "voltage_limit_V", "robustness", "constraints"}
CONSTRAINT_KEYS = (
    "gain_margin_dB",
    "phase_margin_deg",
    "peak_sensitivity",
    "max_overshoot_pct",
    "reach_pct",
    "tolerance_counts",
    "tolerance_rad",
    "tolerance_hard",
    "perturbation",
    "extra_delay_samples",
)
CONTROLLER_KEYS = (
    "rate_hz",
    "derivative_filter_s",
    "profile",
    "derivative",
    "anti_windup",
    "setpoint_weight",
    "friction_compensation_V",
    "deadband_rad",
)
CHOICES = {"derivative": ("error", "measurement"), "anti_windup": ("conditional", "none")}


# the largest value any tuning could ask for (a value above is a typo): durations s, rates Hz, volts, gains
LIMITS = {
    "duration_s": 3600.0,
    "rate_hz": 1e5,
    "voltage_limit_V": 1e5,
    "kp": 1e6,
    "ki": 1e6,
    "kd": 1e6,
    "extra_delay_samples": 100.0,
    "start_rad": 1e7,
    "derivative_filter_s": 10.0,
}
MAX_ABS = 1e9


def _num(block: dict, key: str, where: str, default: float | None = None, positive: bool = False) -> float:
    if not isinstance(block, dict):
        raise InputError(f"{where}: a mapping expected, not {block!r}")
    if key not in block:
        if default is None:
            raise InputError(f"{where}: key '{key}': missing required key")
        return default
    v = block[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (positive and v <= 0):
        raise InputError(f"{where}: key '{key}': must be a {'positive ' if positive else ''}number, not {v!r}")
    limit = LIMITS.get(key, MAX_ABS)
    if abs(v) > limit:
        raise InputError(f"{where}: key '{key}': {v!r} is beyond any tuning (at most {limit:g})")
    return float(v)


def _block(doc: dict, key: str, where: str) -> dict:
    """A sub-mapping of the config (absent or null: empty)."""
    v = doc.get(key)
    if v is None:
        return {}
    if not isinstance(v, dict):
        raise InputError(f"{where}: key '{key}': a mapping expected, not {v!r}")
    return v


def read_config(path: Path | None, sc: Scenario) -> tuple[Scenario, tuple[float, float, float] | None, Constraints]:
    """(scenario, initial gains or None, constraints) from tune.yaml over ``sc``'s defaults."""
    if path is None:
        return sc, None, Constraints()
    if not Path(path).is_file():
        raise InputError(f"{path}: config file does not exist")
    return parse_tune_config(load_yaml(Path(path), "tune config") or {}, str(path), sc)


def parse_tune_config(
    doc: Any, where: str, sc: Scenario
) -> tuple[Scenario, tuple[float, float, float] | None, Constraints]:
    """:func:`read_config` of a parsed document (``where`` names it in errors)."""
    path = where
    if not isinstance(doc, dict):
        raise InputError(f"{path}: a tune config must be a YAML mapping")
    unknown = set(doc) - CONFIG_KEYS
    if unknown:
        raise InputError(
            f"{path}: unknown key(s) {', '.join(sorted(unknown))}; known: {', '.join(sorted(CONFIG_KEYS))}"
        )
    s = _block(doc, "scenario", where)
    if "targets" in s:
        targets = tuple(
            number_pairs(
                s["targets"], f"{where}: key 'scenario.targets'", "[time_s, position_rad]", limit=1e7, max_items=1000
            )
        )
        if any(b[0] <= a[0] for a, b in zip(targets, targets[1:])):
            raise InputError(f"{where}: key 'scenario.targets': times must increase")
        sc = replace(
            sc, targets=targets, duration=max(a for a, _ in targets) + 3.0, start=targets[0][1], source="config"
        )
    c = _block(doc, "controller", where)
    bad = set(c) - set(CONTROLLER_KEYS)
    if bad:
        raise InputError(
            f"{where}: controller: unknown key(s) {', '.join(sorted(bad))}; known: {', '.join(CONTROLLER_KEYS)}"
        )
    sc = replace(sc, form=_form(c, f"{where}: controller", sc.form))
    prof = c.get("profile")
    profile = sc.profile
    if prof is not None:
        profile = Profile(
            _num(prof, "max_speed_rad_per_s", f"{where}: controller.profile", positive=True),
            _num(prof, "max_accel_rad_per_s2", f"{where}: controller.profile", positive=True),
        )
    w = _block(doc, "weights", where)
    R = w.get("R", "auto")
    if R != "auto":
        R = _num(w, "R", f"{where}: weights", positive=True)
    sc = replace(
        sc,
        duration=_num(s, "duration_s", f"{where}: scenario", sc.duration, True),
        start=_num(s, "start_rad", f"{where}: scenario", sc.start),
        rate_hz=_num(c, "rate_hz", f"{where}: controller", sc.rate_hz, True),
        d_filter=_num(c, "derivative_filter_s", f"{where}: controller", sc.d_filter),
        profile=profile,
        Q=_num(w, "Q", f"{where}: weights", 1.0, True),
        R=None if R == "auto" else R,
        v_limit=_num(doc, "voltage_limit_V", where, sc.v_limit, True),
    )
    if sc.duration > LIMITS["duration_s"]:
        raise InputError(
            f"{where}: key 'scenario': {sc.duration:g} s of scenario is beyond any tuning (at most "
            f"{LIMITS['duration_s']:g} s)"
        )
    if sc.duration <= sc.targets[-1][0]:
        raise InputError(
            f"{where}: key 'scenario.duration_s': {sc.duration:g} s ends before the last target "
            f"({sc.targets[-1][0]:g} s)"
        )
    init = doc.get("initial")
    x0 = None
    if init is not None:
        x0 = tuple(_num(init, k, f"{where}: initial") for k in ("kp", "ki", "kd"))
    cons = Constraints()
    rob = _block(doc, "robustness", where)
    cons = replace(cons, perturbation=_num(rob, "perturbation", f"{where}: robustness", cons.perturbation, True))
    cblock = _block(doc, "constraints", where)
    bad = set(cblock) - set(CONSTRAINT_KEYS)
    if bad:
        raise InputError(
            f"{where}: constraints: unknown key(s) {', '.join(sorted(bad))}; known: {', '.join(CONSTRAINT_KEYS)}"
        )
    hard = cblock.get("tolerance_hard", False)
    if not isinstance(hard, bool):
        raise InputError(f"{where}: constraints: key 'tolerance_hard': true or false, not {hard!r}")
    cons = replace(
        cons,
        tolerance_hard=hard,
        **{
            k: _num(
                cblock,
                k,
                f"{where}: constraints",
                getattr(cons, k),
                positive=k not in ("extra_delay_samples", "gain_margin_dB", "phase_margin_deg", "reach_pct"),
            )
            for k in cblock
            if k != "tolerance_hard"
        },
    )
    if cons.perturbation >= 1:
        raise InputError(f"{where}: key 'robustness.perturbation': {cons.perturbation:g} must be below 1 (a fraction)")
    return sc, x0, cons


def _form(c: dict, where: str, form: Form) -> Form:
    """The controller form of tune.yaml's controller block over ``form`` (the baseline's, else the textbook PID)."""
    kw = {}
    for k, options in CHOICES.items():
        if k in c:
            if c[k] not in options:
                raise InputError(f"{where}: key '{k}': one of {', '.join(options)}, not {c[k]!r}")
            kw[k] = c[k]
    for k, hi in (("setpoint_weight", 1.0), ("friction_compensation_V", None)):
        if k not in c:
            continue
        v = c[k]
        if v == "auto":
            kw[k] = None
        elif v is False and k == "friction_compensation_V":
            kw[k] = 0.0
        else:
            x = _num(c, k, where)
            if x < 0 or (hi is not None and x > hi):
                raise InputError(
                    f"{where}: key '{k}': {x:g} is outside [0, {hi if hi is not None else 'inf'}] (or 'auto': tuned)"
                )
            kw[k] = x
    if "deadband_rad" in c:
        kw["deadband_rad"] = _num(c, "deadband_rad", where)
        if kw["deadband_rad"] < 0:
            raise InputError(f"{where}: key 'deadband_rad': must not be negative, not {kw['deadband_rad']:g}")
    return replace(form, **kw)


def _metrics(m: Metrics, quantum: float = 0.0, tol: float | None = None) -> dict:
    d = {
        "rise_time_s": m.rise_time_s,
        "overshoot_pct": m.overshoot_pct,
        "settling_time_s": m.settling_time_s,
        "peak_voltage_V": m.peak_voltage_V,
        "peak_demand_V": m.peak_demand_V,
        "steady_state_error_rad": m.steady_state_error,
        "index": m.index,
        "saturated_s": m.saturated_s,
    }
    if quantum > 0:
        d["steady_state_error_counts"] = m.steady_state_error / quantum
    if tol is not None:
        d["within_tolerance"] = bool(m.steady_state_error <= tol)
    return d


def _margins(m: LoopMargins) -> dict:
    return m.to_dict()


def alternative_doc(alt: Tuning, sc: Scenario, factor: float = 2.0, longer: tuple | None = None) -> dict:
    """pid.yaml's ``alternative``: the best form the rig's controller can take where its textbook PID misses the
    tolerance (tune-pid's summary says why): its gains and form, metrics, margins and the plants it meets; and where
    it misses too, ``longer``: the same form on holds ``factor`` times as long (its gains as they are, tuned again)."""
    p = alt.pid
    out = {
        "why": "the rig's textbook PID misses its steady-state tolerance on the recorded moves",
        "pid": {
            "kp": p.kp,
            "ki": p.ki,
            "kd": p.kd,
            "rate_hz": sc.rate_hz,
            "derivative": alt.form.derivative,
            "anti_windup": alt.form.anti_windup,
            "setpoint_weight": p.setpoint_weight,
            "friction_compensation_V": p.friction_V,
            "deadband_rad": alt.form.deadband_rad if p.friction_V > 0 else 0.0,
        },
        "metrics": {
            **_metrics(alt.metrics, sc.quantum, alt.tolerance_rad),
            "within_tolerance": alt.within_tolerance,
            "steady_state_tolerance_rad": alt.tolerance_rad,
        },
        "margins": _margins(alt.margins),
        "plants_meeting_constraints": f"{sum(q.meets for q in alt.plants)}/{len(alt.plants)}",
    }
    if longer is not None:
        out["on_longer_holds"] = {
            "hold_factor": factor,
            "same_gains_error_rad": longer[0],
            "tuned_again_error_rad": longer[1],
            "tuned_again_within_tolerance": bool(longer[2]),
        }
    return out


def pid_doc(tu: Tuning, sc: Scenario, replay: dict | None = None) -> dict:
    """pid.yaml's document: the gains and their form, margins, metrics, constraints, robustness, baseline."""
    p, f = tu.pid, tu.form
    c = tu.constraints
    tol = tu.tolerance_rad
    doc: dict = {
        "pid": {
            "kp": p.kp,
            "ki": p.ki,
            "kd": p.kd,
            "rate_hz": sc.rate_hz,
            "derivative_filter_s": sc.d_filter,
            "anti_windup": f.anti_windup,
            "derivative": f.derivative,
            "setpoint_weight": p.setpoint_weight,
            "friction_compensation_V": p.friction_V,
            "deadband_rad": f.deadband_rad if p.friction_V > 0 else 0.0,
            "form": "textbook PID (docs/recordings.md)"
            if f.plain and p.friction_V == 0
            else "u = kp (b r - y) + ki sum(e dt) + kd d + uf sign(e) outside the deadband (docs/tune-pid.md)",
        }
    }
    if sc.profile is not None:
        doc["pid"]["profile"] = {
            "max_speed_rad_per_s": sc.profile.max_speed,
            "max_accel_rad_per_s2": sc.profile.max_accel,
        }
    doc["metrics"] = _metrics(tu.metrics, sc.quantum, tol)
    doc["metrics"]["within_tolerance"] = tu.within_tolerance  # on the model and on every perturbed plant
    doc["metrics"]["steady_state_tolerance_rad"] = tol
    doc["saturation"] = {
        "voltage_limit_V": sc.v_limit,
        "peak_demand_V": tu.metrics.peak_demand_V,
        "saturated_s": tu.metrics.saturated_s,
        "saturates": bool(tu.metrics.saturated_s > 0),
        "note": "the drive clamps the demand; every metric is the clamped loop's, as simulated",
    }
    doc["metrics"]["definition"] = (
        "MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the "
        "peak error, overshoot in % of the move), worst move reported; steady-state "
        "error: the largest the encoder reads over the last 0.25 s of each hold, "
        "worst move; within_tolerance: on the model and every perturbed plant"
    )
    doc["metrics"]["steps"] = [
        {
            "rise_time_s": s.rise_time,
            "overshoot_pct": s.overshoot_pct,
            "settling_time_s": s.settling_time,
            "steady_state_error_rad": s.steady_state_error,
        }
        for s in tu.response.steps
    ]
    doc["margins"] = {
        **_margins(tu.margins),
        "definition": "the loop linearised about the sliding regime: discrete PID, held output, exact "
        "dead time; MATLAB margin conventions, Ms = max |1/(1+L)|",
    }
    doc["constraints"] = {
        "gain_margin_dB": c.gain_margin_dB,
        "phase_margin_deg": c.phase_margin_deg,
        "peak_sensitivity": c.peak_sensitivity,
        "max_overshoot_pct": c.max_overshoot_pct,
        "reach_pct": c.reach_pct,
        "tolerance_rad": tol,
        "tolerance_hard": c.tolerance_hard,
        "perturbation": c.perturbation,
        "extra_delay_samples": c.extra_delay_samples,
        "met": True,
        "tolerance_met": tu.within_tolerance,
    }
    d = tu.design
    doc["reference_design"] = {
        "rule": d.rule,
        "tau_c_s": d.tau_c,
        "theta_s": d.theta,
        "meets_margins": d.meets,
        "kp": d.gains[0],
        "ki": d.gains[1],
        "kd": d.gains[2],
        "margins": _margins(d.margins),
        "metrics": _metrics(tu.design_metrics, sc.quantum, tol),
    }
    doc["weights"] = {"Q": sc.Q, "R": tu.R, "R_rule": tu.R_rule}
    doc["scenario"] = {
        "source": sc.source,
        "targets": [list(p) for p in sc.targets],
        "duration_s": sc.duration,
        "start_rad": sc.start,
        "voltage_limit_V": sc.v_limit,
    }
    doc["optimiser"] = {
        "method": "Nelder-Mead, fminsearch defaults (5 % simplex, TolX = TolFun = 1e-4, "
        "200 n iterations and evaluations), constraints as a penalty above any index",
        "start": tu.start,
        "evaluations": tu.nfev,
        "iterations": tu.nit,
        "message": tu.message,
    }
    if tu.baseline is not None:
        ctrl, bm, bmarg = tu.baseline.controller, tu.baseline.metrics, tu.baseline.margins
        b = _metrics(bm, sc.quantum, tol)
        b.update({"kp": ctrl.kp, "ki": ctrl.ki, "kd": ctrl.kd, "rate_hz": ctrl.rate_hz})
        b["margins"] = _margins(bmarg)
        imp = {}
        for k in ("rise_time_s", "overshoot_pct", "settling_time_s", "steady_state_error", "index"):
            old, new = getattr(bm, k), getattr(tu.metrics, k)
            if math.isfinite(old) and math.isfinite(new) and old != 0:
                imp[k if k != "steady_state_error" else "steady_state_error_rad"] = 100.0 * (old - new) / old
        b["improvement_pct"] = imp
        if replay:
            b["model_vs_recorded"] = replay
        doc["baseline"] = b
    doc["robustness"] = [
        {
            "plant": q.name,
            "stable": q.stable,
            "margins_met": q.margins_met,
            "meets_constraints": q.meets,
            "margins": _margins(q.margins),
            **_metrics(q.metrics, sc.quantum, tol),
        }
        for q in tu.plants
    ]
    doc["notes"] = list(tu.notes)
    return doc
