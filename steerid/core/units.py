"""Column names ``<quantity>_<unit>`` and their conversion to SI (docs/recordings.md)."""

from __future__ import annotations

import math
from dataclasses import dataclass

# quantity -> unit -> factor to SI (None: needs the rig's encoder resolution)
_ROTARY_POSITION = {"counts": None, "rad": 1.0, "deg": math.pi / 180.0, "rev": 2.0 * math.pi}
_LINEAR_POSITION = {"m": 1.0, "mm": 1e-3}

UNITS: dict[str, dict[str, float | None]] = {
    "time": {"s": 1.0, "ms": 1e-3},
    "voltage": {"V": 1.0},
    "current": {"A": 1.0},
    "position": {**_ROTARY_POSITION, **_LINEAR_POSITION},
    "reference": {**_ROTARY_POSITION, **_LINEAR_POSITION},
    "speed": {"rpm": 2.0 * math.pi / 60.0, "rad_per_s": 1.0},
    "mass": {"kg": 1.0},
    "torque": {"N_m": 1.0},
    "force": {"N": 1.0},
    "steering_angle": {"deg": math.pi / 180.0, "rad": 1.0},
    "rack_position": {"mm": 1e-3, "m": 1.0},
    "force_ref": {"N": 1.0, "kN": 1e3},
    "force_meas": {"N": 1.0, "kN": 1e3},
    "torsion_torque": {"N_m": 1.0},
}

# the SI unit each quantity is held in after reading, as figures and pages label it
_SI_LABEL = {
    "time": "s",
    "voltage": "V",
    "current": "A",
    "speed": "rad/s",
    "mass": "kg",
    "torque": "N m",
    "force": "N",
    "steering_angle": "rad",
    "rack_position": "m",
    "force_ref": "N",
    "force_meas": "N",
    "torsion_torque": "N m",
}


def si_label(quantity: str, linear: bool = False) -> str:
    """The SI unit ``quantity`` is held in once read, for an axis label: positions in rad, or m on a
    ``linear`` axis.

    Examples
    --------
    >>> si_label("position"), si_label("position", linear=True), si_label("speed")
    ('rad', 'm', 'rad/s')
    """
    if quantity in _AXIS_QUANTITIES:
        return "m" if linear else "rad"
    return _SI_LABEL.get(quantity, "SI")


# longest first so that ``force_ref_N`` is not read as quantity ``force``
_QUANTITIES = sorted(UNITS, key=len, reverse=True)
_AXIS_QUANTITIES = ("position", "reference")


@dataclass(frozen=True)
class Column:
    """A parsed column header."""

    name: str
    quantity: str
    unit: str


def parse_column(name: str) -> Column | None:
    """Split ``name`` into quantity and unit; None when no known quantity and unit match."""
    for q in _QUANTITIES:
        prefix = q + "_"
        if name.startswith(prefix) and name[len(prefix) :] in UNITS[q]:
            return Column(name, q, name[len(prefix) :])
    return None


def explain_bad_column(name: str) -> str:
    """Say why ``name`` is not a column this format knows."""
    for q in _QUANTITIES:
        prefix = q + "_"
        if name.startswith(prefix):
            accepted = ", ".join(UNITS[q])
            return f"unknown unit '{name[len(prefix) :]}' for quantity '{q}' (accepted: {accepted})"
    known = ", ".join(sorted(UNITS))
    return f"unknown quantity (a column is <quantity>_<unit>, quantities: {known})"


def si_factor(col: Column, axis: str, counts_per_rev: float | None) -> float:
    """Factor that converts ``col`` to SI on a rig with ``axis`` ('rotary'/'linear').

    Raises ValueError with the reason when the unit does not fit the rig.
    """
    if col.quantity in _AXIS_QUANTITIES:
        if axis == "linear" and col.unit not in _LINEAR_POSITION:
            raise ValueError(f"unit '{col.unit}' is an angle but the rig's axis is linear (use m or mm)")
        if axis == "rotary" and col.unit in _LINEAR_POSITION:
            raise ValueError(f"unit '{col.unit}' is a length but the rig's axis is rotary")
        if col.unit == "counts":
            if counts_per_rev is None:
                raise ValueError("unit 'counts' needs rig.encoder_counts_per_rev in the manifest")
            return 2.0 * math.pi / float(counts_per_rev)
    factor = UNITS[col.quantity][col.unit]
    assert factor is not None
    return factor
