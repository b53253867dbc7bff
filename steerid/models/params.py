"""Parameter dataclasses of the base model (docs/model.md) and their reflection to the motor shaft."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping


@dataclass(frozen=True)
class MotorParams:
    """Motor constants, SI: kt N m/A, kg V s/rad, R ohm, Jm kg m^2, b N m s/rad, Tcf N m."""

    kt: float
    kg: float
    R: float
    Jm: float
    b: float
    Tcf: float

    @property
    def K(self) -> float:
        """Steady speed per volt (rad/s per V): the slope of the speed-vs-voltage line."""
        return self.kt / (self.R * self.b + self.kt * self.kg)

    @property
    def tau(self) -> float:
        """Mechanical time constant of the unloaded motor (s)."""
        return self.Jm * self.R / (self.R * self.b + self.kt * self.kg)


@dataclass(frozen=True)
class LoadParams:
    """Load terms on the steering-column side (or the totals of an effort-driven axis)."""

    J: float
    b: float
    Tc: float


@dataclass(frozen=True)
class Extension:
    """One named effect of docs/model.md with its parameters (SI)."""

    name: str
    parameters: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Model:
    """A steering model: motor (None for an effort-driven rig), gear, load and extensions."""

    motor: MotorParams | None
    gear_ratio: float = 1.0
    load: LoadParams | None = None
    extensions: tuple[Extension, ...] = ()
    axis: str = "rotary"

    def extension(self, name: str) -> Extension | None:
        """The extension ``name``, or None."""
        for e in self.extensions:
            if e.name == name:
                return e
        return None

    def without_load(self) -> "Model":
        """The bare motor (same drive effects), as in the motor-only experiments."""
        return replace(self, load=None)

    def shaft(self) -> tuple[float, float, float]:
        """(J, b, Tc) seen by the motor shaft: J = Jm + J_load/N^2, b = bm + b_load/N^2, Tc = Tcm + Tc_load/N.

        Without a motor (an effort-driven rig) the load terms are already the totals the effort sees.
        """
        if self.motor is None:
            if self.load is None:
                raise ValueError("a model needs a motor, a load or both")
            return self.load.J, self.load.b, self.load.Tc
        N = self.gear_ratio
        J, b, Tc = self.motor.Jm, self.motor.b, self.motor.Tcf
        if self.load is not None:
            J += self.load.J / N**2
            b += self.load.b / N**2
            Tc += self.load.Tc / N
        return J, b, Tc
