"""gravity: a torque that depends on the angle as a pendulum's does (an unbalanced mass, a steering's jacking
torque from kingpin inclination): extra torque on the motor shaft -gravity_torque sin(theta / N - zero_angle)."""

import math

import numpy as np

from ..models.layout import X_GN, X_GRAV, X_GZ
from .base import Context, Effect


class Gravity(Effect):
    """A pendulum torque -``gravity_torque`` sin(theta / N - ``zero_angle``) on the steering."""

    name = "gravity"
    cost_hint = 12.0
    params = ("gravity_torque", "zero_angle")
    signed = ("zero_angle",)
    units = ("N_m", "rad")
    description = "a torque that varies with the steering angle as a pendulum's (an unbalanced mass, jacking torque)"
    applies = ("voltage", "effort")
    step_s = 1e-3
    evidence = ("position in the range", "position, periodic")
    positional = True

    def usable(self, ctx: Context):
        if ctx.linear:
            return "a linear axis has no angle for gravity to act on (a slope is a constant load)"
        return super().usable(ctx)

    def _scale(self, ctx: Context) -> float:
        return (
            max(ctx.torque_max, ctx.friction_scale, 1e-12)
            if math.isfinite(ctx.torque_max)
            else max(ctx.friction_scale, 1e-12)
        )

    def bounds(self, ctx: Context):
        return {"gravity_torque": (0.0, 2.0 * self._scale(ctx)), "zero_angle": (-2.0 * math.pi, 2.0 * math.pi)}

    def wider_bounds(self, ctx: Context):
        # a swing pumped up at resonance carries a gravity torque several times the largest the drive applied
        return {"gravity_torque": (0.0, 20.0 * self._scale(ctx))}

    def starts(self, ctx: Context):
        mags = sorted({0.5 * ctx.friction_scale, 0.3 * self._scale(ctx), 0.8 * self._scale(ctx)})
        return [
            {"gravity_torque": g, "zero_angle": z} for g in mags for z in (0.0, 0.5 * math.pi, math.pi, -0.5 * math.pi)
        ]

    def idim_columns(self, w, theta, ctx):
        q = theta / (ctx.gear_ratio or 1.0)
        return [("sin", np.sin(q)), ("cos", np.cos(q))]

    def from_idim(self, c, ctx):
        # G sin(q - z) = G cos z sin q - G sin z cos q
        return {"gravity_torque": math.hypot(c["sin"], c["cos"]), "zero_angle": math.atan2(-c["cos"], c["sin"])}

    def apply(self, E, p, ctx):
        E[X_GRAV] = float(p["gravity_torque"])
        E[X_GN] = 1.0 / (ctx.gear_ratio or 1.0)
        E[X_GZ] = float(p["zero_angle"])

    def negligible(self, p, ctx):
        # the torque it can make over the travel seen, against the friction
        span = (ctx.pos_max - ctx.pos_min) / (ctx.gear_ratio or 1.0) if math.isfinite(ctx.pos_max) else 2 * math.pi
        return p["gravity_torque"] * min(1.0, 0.5 * span) < 0.01 * max(ctx.friction_scale, 1e-12)


EFFECT = Gravity()
