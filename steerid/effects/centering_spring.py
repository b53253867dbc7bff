"""centering-spring: the steering pulls back toward a centre, extra torque -k (theta - theta0)."""

import numpy as np

from ..models.layout import X_K, X_X0
from .base import Context, Effect


class CenteringSpring(Effect):
    """A spring of ``stiffness`` pulling the steering toward ``center``."""

    name = "centering-spring"
    cost_hint = 2.0
    params = ("stiffness", "center")
    signed = ("center",)
    units = ("N_m_per_rad", "rad")
    linear_units = ("N_per_m", "m")
    description = "the steering pulls back toward a centre (tyre and geometry)"
    step_s = 1e-3
    evidence = ("position in the range",)
    positional = True

    def _half(self, ctx: Context) -> float:
        return max(0.5 * (ctx.pos_max - ctx.pos_min), 1e-9)

    def bounds(self, ctx: Context):
        span = ctx.pos_max - ctx.pos_min
        # a centre far outside the travel makes the spring a constant load in disguise (on a long ramp it fitted
        # the friction per direction with a centre 5,000 rad away): within a quarter of the travel beyond its ends
        return {
            "stiffness": (0.0, 20.0 * ctx.friction_scale / self._half(ctx)),
            "center": (ctx.pos_min - 0.25 * span, ctx.pos_max + 0.25 * span),
        }

    def starts(self, ctx: Context):
        mid = 0.5 * (ctx.pos_min + ctx.pos_max)
        lo, hi = self.bounds(ctx)["center"]
        return [
            {"stiffness": f * ctx.friction_scale / self._half(ctx), "center": c}
            for f in (0.2, 0.6)
            for c in (mid, min(max(0.0, lo), hi))
        ]

    def idim_columns(self, w, theta, ctx):
        return [("k", theta), ("offset", np.ones_like(w))]

    def from_idim(self, c, ctx):
        k = c["k"]
        return {"stiffness": k, "center": -c["offset"] / k if k != 0 else 0.5 * (ctx.pos_min + ctx.pos_max)}

    def apply(self, E, p, ctx):
        E[X_K] += float(p["stiffness"])
        E[X_X0] = float(p["center"])

    def negligible(self, p, ctx):
        return p["stiffness"] * self._half(ctx) < 0.01 * ctx.friction_scale


EFFECT = CenteringSpring()
