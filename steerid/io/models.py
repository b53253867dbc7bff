"""Model files (motor.yaml, model.yaml, diagnosis.yaml's ``model``) to and from :class:`Model`."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from .. import effects
from ..effects import discovered
from ..errors import InputError
from ..models.params import Extension, LoadParams, Model, MotorParams
from .recordings import load_yaml
from .yamlio import figure

MOTOR_UNITS = {
    "K": "rad_per_s_per_V",
    "kg": "V_s_per_rad",
    "kt": "N_m_per_A",
    "b": "N_m_s_per_rad",
    "Tcf": "N_m",
    "tau": "s",
    "Jm": "kg_m2",
    "R": "ohm",
}
ROTARY_LOAD_UNITS = {"J": "kg_m2", "b": "N_m_s_per_rad", "Tc": "N_m"}
LINEAR_LOAD_UNITS = {"J": "kg", "b": "N_s_per_m", "Tc": "N"}
_PRIMARY = ("kt", "kg", "R", "Jm", "b", "Tcf")


# the largest value of a constant in any rig (SI; a value above is a typo or a damaged file)
LIMITS = {
    "K": 1e5,
    "kg": 1e4,
    "kt": 1e4,
    "b": 1e4,
    "Tcf": 1e5,
    "tau": 1e4,
    "Jm": 1e3,
    "R": 1e4,
    "gear_ratio": 1e4,
    "J": 1e6,
    "Tc": 1e9,
}
SMALLEST = 1e-12  # a constant that must be positive (kt, kg, R, Jm, N) is not a measurement below this;
# friction and load terms may fit to any tiny value (a friction that is not there)


def _value(block: dict, key: str, unit: str, ctx: str, allow_zero: bool = True) -> float:
    if key not in block:
        raise InputError(f"{ctx}: key '{key}': missing required key")
    raw = block[key]
    if isinstance(raw, dict):
        if "value" not in raw:
            raise InputError(f"{ctx}: key '{key}.value': missing required key")
        if "unit" in raw and unit and raw["unit"] != unit:
            raise InputError(f"{ctx}: key '{key}.unit': expected {unit!r}, not {raw['unit']!r}")
        raw = raw["value"]
    if (
        isinstance(raw, bool)
        or not isinstance(raw, (int, float))
        or not math.isfinite(raw)
        or raw < 0
        or (raw == 0 and not allow_zero)
    ):
        raise InputError(
            f"{ctx}: key '{key}': must be a {'non-negative' if allow_zero else 'positive'} number, not {raw!r}"
        )
    limit = LIMITS.get(key, 1e9)
    if raw > limit or (not allow_zero and raw < SMALLEST):
        low = 0 if allow_zero else SMALLEST
        raise InputError(f"{ctx}: key '{key}': {raw!r} is outside any plausible rig ({low:g} to {limit:g})")
    return float(raw)


def model_document(doc: Any) -> Any:
    """The model part of a parsed file: a diagnosis.yaml's ``model`` block (the extended model), else the document
    itself (model.yaml, motor.yaml). The one place that knows a diagnosis nests its model.

    Examples
    --------
    >>> model_document({"diagnosis": {"cause": "none"}, "model": {"load": {}}})
    {'load': {}}
    >>> model_document({"load": {}})
    {'load': {}}
    """
    if isinstance(doc, dict) and "motor" not in doc and "load" not in doc and isinstance(doc.get("model"), dict):
        return doc["model"]
    return doc


def model_from_doc(doc: Any, path: Path) -> Model:
    """Build a Model from a parsed model file; a diagnosis file's ``model`` block is taken as well."""
    if not isinstance(doc, dict):
        raise InputError(f"{path}: a model file must be a YAML mapping")
    doc = model_document(doc)
    axis = doc.get("axis", "rotary")
    if axis not in ("rotary", "linear"):
        raise InputError(f"{path}: key 'axis': must be rotary or linear, not {axis!r}")
    motor = None
    if doc.get("motor") is not None:
        mb = doc["motor"]
        if not isinstance(mb, dict):
            raise InputError(f"{path}: key 'motor': must be a mapping")
        ctx = f"{path}: motor"
        vals = {k: _value(mb, k, MOTOR_UNITS[k], ctx, allow_zero=k in ("b", "Tcf")) for k in _PRIMARY}
        motor = MotorParams(**vals)
    gear = _value(doc, "gear_ratio", "", str(path), allow_zero=False) if "gear_ratio" in doc else 1.0
    load = None
    if doc.get("load") is not None:
        lb = doc["load"]
        if not isinstance(lb, dict):
            raise InputError(f"{path}: key 'load': must be a mapping with J, b, Tc")
        units = LINEAR_LOAD_UNITS if axis == "linear" else ROTARY_LOAD_UNITS
        load = LoadParams(**{k: _value(lb, k, u, f"{path}: load") for k, u in units.items()})
    exts = []
    raw_ext = doc.get("extensions") or []
    if not isinstance(raw_ext, list):
        raise InputError(f"{path}: key 'extensions': must be a list of {{name, parameters}}")
    for i, e in enumerate(raw_ext):
        if not isinstance(e, dict) or "name" not in e:
            raise InputError(f"{path}: key 'extensions[{i}].name': missing required key")
        params = e.get("parameters") or {}
        if not isinstance(params, dict):
            raise InputError(f"{path}: key 'extensions[{i}].parameters': must be a mapping")
        clean = {}
        for k, v in params.items():
            if isinstance(v, dict):
                v = v.get("value")
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise InputError(f"{path}: key 'extensions[{i}].parameters.{k}': must be a number, not {v!r}")
            clean[str(k)] = float(v)
        name = e["name"]
        eff = effects.known().get(name) if isinstance(name, str) else None
        if eff is None:
            raise InputError(
                f"{path}: key 'extensions[{i}].name': {name!r} is not an effect steerid knows "
                f"(known: {', '.join(effects.known())})"
            )
        if name == "discovered" and not clean and e.get("terms"):
            try:  # (the terms as a person writes them: the flat parameters are derived)
                clean = discovered.from_terms(e["terms"])
            except (KeyError, TypeError, ValueError) as exc:
                raise InputError(f"{path}: key 'extensions[{i}].terms': {exc}") from None
        why = eff.check(clean)
        if why:
            raise InputError(f"{path}: key 'extensions[{i}].parameters' ({name}): {why}")
        exts.append(Extension(name, clean))
    if motor is None and load is None:
        raise InputError(f"{path}: a model needs a 'motor' block, a 'load' block or both")
    return Model(motor=motor, gear_ratio=gear, load=load, extensions=tuple(exts), axis=axis)


def motor_std(doc: Any) -> dict[str, float]:
    """Standard errors the file gives for the motor constants (``motor.<key>.std``)."""
    doc = model_document(doc)
    mb = doc.get("motor") if isinstance(doc, dict) else None
    out = {}
    for k, v in (mb or {}).items():
        if isinstance(v, dict) and isinstance(v.get("std"), (int, float)) and math.isfinite(v["std"]):
            out[str(k)] = float(v["std"])
    return out


def load_std(doc: Any) -> dict[str, float]:
    """Standard errors the file gives for the load terms (``load.<key>.std``)."""
    doc = model_document(doc)
    lb = doc.get("load") if isinstance(doc, dict) else None
    return {
        str(k): float(v["std"])
        for k, v in (lb or {}).items()
        if isinstance(v, dict) and isinstance(v.get("std"), (int, float)) and math.isfinite(v["std"])
    }


def read_model(path: str | Path, with_std: bool = False):
    """The model in ``path``; with ``with_std`` also the motor constants' standard errors (a dict)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: model file does not exist")
    doc = load_yaml(path, "model file")
    model = model_from_doc(doc, path)
    return (model, motor_std(doc)) if with_std else model


def motor_doc(m: MotorParams, std: dict | None = None) -> dict:
    """The ``motor`` block: every constant as a figure with unit (and std where known)."""
    std = std or {}
    vals = {"K": m.K, "kg": m.kg, "kt": m.kt, "b": m.b, "Tcf": m.Tcf, "tau": m.tau, "Jm": m.Jm, "R": m.R}
    return {k: figure(v, MOTOR_UNITS[k], std.get(k)) for k, v in vals.items()}


def model_doc(model: Model, motor_std: dict | None = None, load_std: dict | None = None) -> dict:
    """model.yaml's schema (docs/cli.md)."""
    doc: dict[str, Any] = {}
    if model.motor is not None:
        doc["motor"] = motor_doc(model.motor, motor_std)
    doc["gear_ratio"] = model.gear_ratio
    if model.axis != "rotary":
        doc["axis"] = model.axis
    if model.load is not None:
        units = LINEAR_LOAD_UNITS if model.axis == "linear" else ROTARY_LOAD_UNITS
        load_std = load_std or {}
        doc["load"] = {k: figure(getattr(model.load, k), u, load_std.get(k)) for k, u in units.items()}
    doc["extensions"] = [extension_doc(e, model.axis == "linear", _shaft_tc(model)) for e in model.extensions]
    return doc


def _shaft_tc(model: Model) -> float:
    """The model's Coulomb friction on the motor shaft (a drift's value at the start), NaN without a load."""
    try:
        return float(model.shaft()[2])
    except (AttributeError, TypeError):
        return math.nan


def extension_doc(e: Extension, linear: bool = False, friction: float = math.nan) -> dict:
    """One extension as model.yaml holds it: ``{name, parameters}``, a discovered term with its ``terms`` and its
    ``equation`` beside (docs/model.md); ``friction`` the model's Coulomb friction on the motor shaft (a drift's
    value at the start)."""
    doc: dict[str, Any] = {"name": e.name, "parameters": dict(e.parameters)}
    if e.name == "discovered":
        doc["terms"] = discovered.terms(e.parameters, friction)
        doc["equation"] = discovered.equation(e.parameters, linear)
    return doc
