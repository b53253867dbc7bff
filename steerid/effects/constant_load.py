"""constant-load: a constant torque on the steering whatever it does (extra torque -load)."""

import numpy as np

from ..models.layout import X_LOAD
from .base import Context, Effect


class ConstantLoad(Effect):
    """A constant torque ``load`` on the steering."""

    name = "constant-load"
    params = ("load",)
    signed = ("load",)
    units = ("N_m",)
    linear_units = ("N",)
    description = "a constant torque acts on the steering (gravity, a preloaded cable, a force offset)"
    evidence = ("direction", "position in the range")

    def bounds(self, ctx: Context):
        return {"load": (-3.0 * ctx.friction_scale, 3.0 * ctx.friction_scale)}

    def starts(self, ctx: Context):
        return [{"load": f * ctx.friction_scale} for f in (-0.3, -0.1, 0.1, 0.3)]

    def idim_columns(self, w, theta, ctx):
        return [("load", np.ones_like(w))]

    def from_idim(self, c, ctx):
        return {"load": c["load"]}

    def apply(self, E, p, ctx):
        E[X_LOAD] += float(p["load"])

    def negligible(self, p, ctx):
        return abs(p["load"]) < 0.01 * ctx.friction_scale


EFFECT = ConstantLoad()
