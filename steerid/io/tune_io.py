"""tune-pid's files: the optional tune.yaml config and pid.yaml (cli-contract.md keys)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..core.recording import Profile
from ..core.tune import DEFAULT_TARGETS, Metrics, Scenario, Tuning
from ..errors import InputError
from .recordings import load_yaml

CONFIG_KEYS = {"scenario", "controller", "weights", "initial", "voltage_limit_V", "robustness"}


def _num(block: dict, key: str, where: str, default: float | None = None, positive: bool = False) -> float:
    if key not in block:
        if default is None:
            raise InputError(f"{where}: key '{key}': missing required key")
        return default
    v = block[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or (positive and v <= 0):
        raise InputError(f"{where}: key '{key}': must be a {'positive ' if positive else ''}number, not {v!r}")
    return float(v)


def read_config(path: Path | None, sc: Scenario) -> tuple[Scenario, tuple[float, float, float] | None, float]:
    """(scenario, initial gains or None, robustness perturbation) from tune.yaml over ``sc``'s defaults."""
    if path is None:
        return sc, None, 0.2
    if not Path(path).is_file():
        raise InputError(f"{path}: config file does not exist")
    doc: Any = load_yaml(Path(path), "tune config") or {}
    if not isinstance(doc, dict):
        raise InputError(f"{path}: a tune config must be a YAML mapping")
    unknown = set(doc) - CONFIG_KEYS
    if unknown:
        raise InputError(f"{path}: unknown key(s) {', '.join(sorted(unknown))}; known: {', '.join(sorted(CONFIG_KEYS))}")
    where = str(path)
    s = doc.get("scenario") or {}
    targets = s.get("targets", [list(p) for p in DEFAULT_TARGETS])
    if not isinstance(targets, list) or not targets or not all(
            isinstance(p, list) and len(p) == 2 and all(isinstance(x, (int, float)) for x in p) for p in targets):
        raise InputError(f"{where}: key 'scenario.targets': a list of [time_s, position_rad] pairs expected")
    c = doc.get("controller") or {}
    prof = c.get("profile")
    profile = sc.profile
    if prof is not None:
        profile = Profile(_num(prof, "max_speed_rad_per_s", f"{where}: controller.profile", positive=True),
                          _num(prof, "max_accel_rad_per_s2", f"{where}: controller.profile", positive=True))
    w = doc.get("weights") or {}
    R = w.get("R", "auto")
    if R != "auto":
        R = _num(w, "R", f"{where}: weights", positive=True)
    sc = replace(sc, targets=tuple((float(a), float(b)) for a, b in targets),
                 duration=_num(s, "duration_s", f"{where}: scenario", max(a for a, _ in targets) + 3.0, True),
                 start=_num(s, "start_rad", f"{where}: scenario", float(targets[0][1])),
                 rate_hz=_num(c, "rate_hz", f"{where}: controller", sc.rate_hz, True),
                 d_filter=_num(c, "derivative_filter_s", f"{where}: controller", sc.d_filter),
                 profile=profile, Q=_num(w, "Q", f"{where}: weights", 1.0, True),
                 R=None if R == "auto" else R,
                 v_limit=_num(doc, "voltage_limit_V", where, sc.v_limit, True))
    init = doc.get("initial")
    x0 = None
    if init is not None:
        x0 = tuple(_num(init, k, f"{where}: initial") for k in ("kp", "ki", "kd"))
    rob = doc.get("robustness") or {}
    return sc, x0, _num(rob, "perturbation", f"{where}: robustness", 0.2, True)


def _metrics(m: Metrics) -> dict:
    return {"rise_time_s": m.rise_time_s, "overshoot_pct": m.overshoot_pct, "settling_time_s": m.settling_time_s,
            "peak_voltage_V": m.peak_voltage_V, "steady_state_error_rad": m.steady_state_error, "index": m.index}


def pid_doc(tu: Tuning, sc: Scenario, replay: dict | None = None) -> dict:
    kp, ki, kd = tu.gains
    doc: dict = {"pid": {"kp": kp, "ki": ki, "kd": kd, "rate_hz": sc.rate_hz, "derivative_filter_s": sc.d_filter,
                         "anti_windup": "conditional", "derivative": "error"}}
    if sc.profile is not None:
        doc["pid"]["profile"] = {"max_speed_rad_per_s": sc.profile.max_speed,
                                 "max_accel_rad_per_s2": sc.profile.max_accel}
    doc["metrics"] = _metrics(tu.metrics)
    doc["metrics"]["definition"] = ("MATLAB stepinfo per step of the scenario (rise 10-90 %, settling to 2 % of the "
                                    "peak error, overshoot in % of the step), worst step reported")
    doc["metrics"]["steps"] = [{"rise_time_s": s.rise_time, "overshoot_pct": s.overshoot_pct,
                                "settling_time_s": s.settling_time, "steady_state_error_rad": s.steady_state_error}
                               for s in tu.response.steps]
    doc["weights"] = {"Q": sc.Q, "R": tu.R, "R_search": "auto" if sc.R is None else "given",
                      "R_tried": [{"R": r, "peak_demand_V": p} for r, p in tu.r_search]}
    doc["scenario"] = {"targets": [list(p) for p in sc.targets], "duration_s": sc.duration, "start_rad": sc.start,
                       "voltage_limit_V": sc.v_limit}
    doc["optimiser"] = {"method": "Nelder-Mead, fminsearch defaults (5 % simplex, TolX = TolFun = 1e-4, "
                                  "200 n iterations and evaluations)",
                        "evaluations": tu.nfev, "iterations": tu.nit, "message": tu.message}
    if tu.baseline is not None:
        ctrl, bm, _ = tu.baseline
        b = _metrics(bm)
        b.update({"kp": ctrl.kp, "ki": ctrl.ki, "kd": ctrl.kd, "rate_hz": ctrl.rate_hz})
        imp = {}
        for k in ("rise_time_s", "overshoot_pct", "settling_time_s", "index"):
            old, new = getattr(bm, k), getattr(tu.metrics, k)
            if math.isfinite(old) and math.isfinite(new) and old != 0:
                imp[k] = 100.0 * (old - new) / old
        b["improvement_pct"] = imp
        if replay:
            b["model_vs_recorded"] = replay
        doc["baseline"] = b
    doc["robustness"] = [{"plant": name, "stable": ok, **_metrics(m)} for name, m, ok in tu.robustness]
    doc["margins"] = tu.margins
    doc["notes"] = list(tu.notes)
    return doc
