"""stribeck: breakaway friction above sliding, Tf = sgn(w) (Tc + (Ts - Tc) exp(-(w/ws)^2))."""

from ..models.layout import X_TCM, X_TCN, X_TCP, X_TSX, X_WS
from .base import TC_SCALE, Context, Effect


class Stribeck(Effect):
    """Break-away friction ``static_friction`` fading to Coulomb with ``stribeck_speed``."""

    name = "stribeck"
    cost_hint = 6.0
    params = ("static_friction", "stribeck_speed")
    units = ("N_m", "rad_per_s")
    linear_units = ("N", "m_per_s")
    description = "static (breakaway) friction above the sliding Coulomb friction, fading with speed"
    step_s = 5e-4
    priority = 90
    evidence = ("speed near zero", "time since a step", "direction reversal")

    def bounds(self, ctx: Context):
        return {
            "static_friction": (0.0, 5.0 * ctx.friction_scale),
            "stribeck_speed": (1e-3 * ctx.w_max, 0.5 * ctx.w_max),
        }

    def starts(self, ctx: Context):
        near = [
            {"static_friction": r * ctx.friction_scale, "stribeck_speed": f * ctx.w_max}
            for r in (1.2, 1.6)
            for f in (0.005, 0.02, 0.08)
        ]
        # a strong break-away pulls the base model's Tc up toward Ts: start sliding friction well below it
        strong = [
            {"static_friction": ctx.friction_scale, "stribeck_speed": f * ctx.w_max, TC_SCALE: k}
            for k in (0.45, 0.7)
            for f in (0.005, 0.02)
        ]
        return near + strong

    def apply(self, E, p, ctx):
        tc = E[X_TCM] + 0.5 * (E[X_TCP] + E[X_TCN])
        E[X_TSX] = max(float(p["static_friction"]) - tc, 0.0)
        E[X_WS] = float(p["stribeck_speed"])

    def negligible(self, p, ctx):
        return p["static_friction"] < 1.01 * ctx.Tc


EFFECT = Stribeck()
