"""discovered: a term the registry lacks, found in the data by diagnose's library search (docs/model.md).

Not a registry candidate (diagnose never tries it as one of the twelve): :mod:`steerid.diagnosis.library` builds
it from what the residual torque carries, and every command that reads a model simulates it. Its terms, on the
motor shaft, theta the encoder's angle and w its speed:

- ``speed-power``: drag -coefficient |w|^power sgn(w), a coefficient per direction (``drag_pos``, ``drag_neg``,
  ``drag_power``);
- ``position-friction``: Coulomb friction that depends on where the axis is, Tc(theta) = Tc + sum of
  height exp(-((theta - center)/width)^2), breakaway too (``bump1_height``, ``bump1_center``, ``bump1_width``, ...);
- ``position-torque``: a torque tabulated on the angle, linear between knots and held beyond them (``knot1_rad``,
  ``knot1_torque``, ...);
- ``drift``: the Coulomb friction changing with the session time (s since the set's first experiment began,
  :meth:`steerid.core.recording.RecordingSet.session_times`), Tc(t) = Tc + ``drift_rate`` t, N m/s (a rig warming).

The parameters are one flat mapping of floats (as every extension's); :func:`terms` gives model.yaml's
``terms`` list and :func:`equation` the line a person reads.
"""

from __future__ import annotations

import math
import re
from typing import Mapping

from ..models.layout import (
    MAX_BUMPS,
    MAX_KNOTS,
    MODE_RIGID,
    X_BUMP,
    X_DRE,
    X_DRIFT,
    X_DRN,
    X_DRP,
    X_KNOT,
    X_KTQ,
    X_MODE,
    X_NBUMP,
    X_NKNOT,
)
from .base import Context, Effect

DRAG = ("drag_pos", "drag_neg", "drag_power")
BUMP = ("height", "center", "width")
_NAME = re.compile(
    r"^(?:drag_(?:pos|neg|power)|drift_rate|bump([1-9][0-9]*)_(?:height|center|width)|"
    r"knot([1-9][0-9]*)_(?:rad|torque))$"
)


def bump_names(i: int) -> tuple[str, str, str]:
    """The parameter names of bump ``i`` (from 1)."""
    return tuple(f"bump{i}_{k}" for k in BUMP)


def knot_names(i: int) -> tuple[str, str]:
    """The parameter names of knot ``i`` (from 1): its angle and its torque."""
    return f"knot{i}_rad", f"knot{i}_torque"


def _count(p: Mapping[str, float], prefix: str) -> int:
    n = 0
    while any(k.startswith(f"{prefix}{n + 1}_") for k in p):
        n += 1
    return n


def layout(p: Mapping[str, float]) -> tuple[bool, int, int]:
    """(has a drag, number of bumps, number of knots) of the parameters ``p``."""
    return any(k in p for k in DRAG), _count(p, "bump"), _count(p, "knot")


class Discovered(Effect):
    """Terms found in the data (a drag, friction bumps, a tabulated torque); see the module's docstring."""

    name = "discovered"
    params = ()
    units = ()
    description = "a term the registry lacks, found in the residual torque (a drag, a tight spot, a tabulated torque)"
    applies = ("voltage", "effort")
    step_s = 1e-3
    signed = ()
    positional = True
    priority = 90  # after every registry effect (it needs the one rigid layout they leave)
    beyond_registry = True

    def check(self, p: Mapping[str, float]) -> str | None:
        if not p:
            return "no terms (a discovered extension holds drag_*, drift_rate, bump*_* or knot*_* parameters)"
        for k, v in p.items():
            if not _NAME.match(k):
                return (
                    f"parameter {k}: not a term of a discovered extension (drag_pos, drift_rate, bump1_height, "
                    "knot1_rad, ...)"
                )
            if not math.isfinite(v) or abs(v) > 1e9:
                return f"parameter {k}: {v!r} is not a finite number of at most 1e9"
        drag, nb, nk = layout(p)
        if drag:
            missing = [k for k in DRAG if k not in p]
            if missing:
                return f"a drag needs {', '.join(DRAG)} (missing {', '.join(missing)})"
            if p["drag_pos"] < 0 or p["drag_neg"] < 0 or not 0.2 <= p["drag_power"] <= 5.0:
                return "a drag's coefficients cannot be negative and its power is between 0.2 and 5"
        if nb > MAX_BUMPS or nk > MAX_KNOTS:
            return f"at most {MAX_BUMPS} bumps and {MAX_KNOTS} knots (has {nb} and {nk})"
        for i in range(1, nb + 1):
            missing = [k for k in bump_names(i) if k not in p]
            if missing:
                return f"bump {i} needs {', '.join(missing)}"
            if not p[f"bump{i}_width"] > 0:
                return f"parameter bump{i}_width: {p[f'bump{i}_width']!r} must be positive"
        knots = []
        for i in range(1, nk + 1):
            missing = [k for k in knot_names(i) if k not in p]
            if missing:
                return f"knot {i} needs {', '.join(missing)}"
            knots.append(p[f"knot{i}_rad"])
        if any(b <= a for a, b in zip(knots, knots[1:])):
            return "the knots' angles must increase"
        return None

    def usable(self, ctx: Context) -> str | None:
        return None

    def bounds(self, ctx: Context):
        return {}

    def starts(self, ctx: Context):
        return []

    def apply(self, E, p, ctx):
        if E[X_MODE] != MODE_RIGID:
            raise ValueError("a discovered term is simulated on a rigid chain only (not beside compliance or backlash)")
        drag, nb, nk = layout(p)
        if drag:
            E[X_DRP], E[X_DRN], E[X_DRE] = float(p["drag_pos"]), float(p["drag_neg"]), float(p["drag_power"])
        E[X_DRIFT] = float(p.get("drift_rate", 0.0))
        E[X_NBUMP] = nb
        for i in range(nb):
            for j, nm in enumerate(bump_names(i + 1)):
                E[X_BUMP + 3 * i + j] = float(p[nm])
        E[X_NKNOT] = nk
        for i in range(nk):
            a, t = knot_names(i + 1)
            E[X_KNOT + i], E[X_KTQ + i] = float(p[a]), float(p[t])

    def negligible(self, p, ctx):
        drag, nb, nk = layout(p)
        scale = max(ctx.friction_scale, 1e-12)
        w = ctx.w_max if math.isfinite(ctx.w_max) else 1.0
        size = max([p["drag_pos"] * w ** p["drag_power"], p["drag_neg"] * w ** p["drag_power"]] if drag else [0.0])
        span = ctx.session_s if math.isfinite(ctx.session_s) else 0.0
        size = max(
            [size, abs(p.get("drift_rate", 0.0)) * span]
            + [abs(p[f"bump{i}_height"]) for i in range(1, nb + 1)]
            + [abs(p[f"knot{i}_torque"]) for i in range(1, nk + 1)]
        )
        return size < 0.01 * scale


EFFECT = Discovered()


def param_unit(name: str) -> str:
    """The unit of a discovered parameter (rotary axis, motor shaft; recordings-format's spelling)."""
    if name.endswith(("_height", "_torque")):
        return "N_m"
    if name.endswith(("_center", "_width", "_rad")):
        return "rad"
    if name == "drift_rate":
        return "N_m_per_s"
    if name.startswith("drag_") and name != "drag_power":
        return "N_m_per_(rad_per_s)^power"
    return ""


def fitted(p: Mapping[str, float]) -> tuple[str, ...]:
    """The parameters of ``p`` a fit frees: all but a drag's power and the knots' angles (the library's choices)."""
    return tuple(k for k in p if k != "drag_power" and not (k.startswith("knot") and k.endswith("_rad")))


def terms(p: Mapping[str, float], friction_at_start: float = math.nan) -> list[dict]:
    """model.yaml's ``terms`` list of a discovered extension's parameters ``p``; ``friction_at_start`` the model's
    Coulomb friction on the motor shaft (a drift's ``value_at_start``)."""
    drag, nb, nk = layout(p)
    out: list[dict] = []
    if nb:
        out.append(
            {
                "kind": "position-friction",
                "bumps": [{k: float(p[f"bump{i}_{k}"]) for k in BUMP} for i in range(1, nb + 1)],
            }
        )
    if nk:
        out.append(
            {
                "kind": "position-torque",
                "knots_rad": [float(p[f"knot{i}_rad"]) for i in range(1, nk + 1)],
                "torque_N_m": [float(p[f"knot{i}_torque"]) for i in range(1, nk + 1)],
            }
        )
    if "drift_rate" in p:
        term = {"kind": "drift", "parameter": "Tc", "rate_per_s": float(p["drift_rate"])}
        if math.isfinite(friction_at_start):
            term["value_at_start"] = float(friction_at_start)
        out.append(term)
    if drag:
        term = {"kind": "speed-power", "coefficient": float(p["drag_pos"]), "power": float(p["drag_power"])}
        if p["drag_neg"] != p["drag_pos"]:
            term["coefficient_neg"] = float(p["drag_neg"])
        out.append(term)
    return out


def from_terms(items) -> dict[str, float]:
    """The flat parameters of a model.yaml ``terms`` list (what :func:`terms` writes); ValueError naming what is
    wrong."""
    p: dict[str, float] = {}
    for t in items or []:
        kind = t.get("kind") if isinstance(t, dict) else None
        if kind == "position-friction":
            for i, b in enumerate(t.get("bumps") or [], 1):
                for k in BUMP:
                    p[f"bump{i}_{k}"] = float(b[k])
        elif kind == "position-torque":
            knots, tq = list(t.get("knots_rad") or []), list(t.get("torque_N_m") or [])
            if len(knots) != len(tq):
                raise ValueError("a position-torque term needs as many torque_N_m as knots_rad")
            for i, (a, v) in enumerate(zip(knots, tq), 1):
                p[f"knot{i}_rad"], p[f"knot{i}_torque"] = float(a), float(v)
        elif kind == "drift":
            if t.get("parameter", "Tc") != "Tc":
                raise ValueError(f"a drift of {t.get('parameter')!r}: only the Coulomb friction's (Tc) is simulated")
            p["drift_rate"] = float(t["rate_per_s"])
        elif kind == "speed-power":
            p["drag_pos"] = float(t["coefficient"])
            p["drag_neg"] = float(t.get("coefficient_neg", t["coefficient"]))
            p["drag_power"] = float(t["power"])
        else:
            raise ValueError(f"unknown term kind {kind!r} (position-friction, position-torque, speed-power, drift)")
    return p


def equation(p: Mapping[str, float], linear: bool = False) -> str:
    """The discovered terms as a person reads them, with units (motor shaft)."""
    ang, tq, spd = ("m", "N", "m/s") if linear else ("rad", "N m", "rad/s")
    th, w = ("x", "v") if linear else ("theta", "w")
    drag, nb, nk = layout(p)
    parts = []
    for i in range(1, nb + 1):
        parts.append(
            f"extra friction {p[f'bump{i}_height']:.3g} {tq} * exp(-(({th} - {p[f'bump{i}_center']:.4g} "
            f"{ang}) / {p[f'bump{i}_width']:.3g} {ang})^2)"
        )
    if nk:
        pts = ", ".join(f"{p[f'knot{i}_rad']:.3g}: {p[f'knot{i}_torque']:.3g}" for i in range(1, nk + 1))
        parts.append(f"torque -T({th}), T tabulated on {nk} knots ({ang}: {tq}) {{{pts}}}")
    if "drift_rate" in p:
        parts.append(
            f"friction drifting {p['drift_rate']:.3g} {tq}/s * t (t the time since the set's first experiment began)"
        )
    if drag:
        c, cn, e = p["drag_pos"], p["drag_neg"], p["drag_power"]
        coef = f"{c:.3g}" if c == cn else f"({c:.3g} forwards, {cn:.3g} backwards)"
        parts.append(f"drag -{coef} {tq} * |{w} / 1 {spd}|^{e:.3g} sgn({w})")
    return "; ".join(parts)
