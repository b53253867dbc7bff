"""backlash: free play in the chain; inside the gap the motor turns alone and the steering stays."""

import math

from ..models.layout import MODE_BACKLASH, X_GAP, X_MODE, X_TCN, X_TCP
from .base import Context, Effect


class Backlash(Effect):
    """A gap of width ``backlash`` (motor-shaft angle) between motor and steering."""

    name = "backlash"
    cost_hint = 5.0
    params = ("backlash",)
    units = ("rad",)
    linear_units = ("m",)
    description = "free play between motor and steering (total gap width, motor-shaft angle)"
    needs_two_body = True
    shot_state = True  # a log starts wherever the previous motion left the slack
    step_s = 2.5e-4
    priority = 10
    evidence = ("direction reversal", "speed near zero")

    def _scale(self, ctx: Context) -> float:
        travel = max(ctx.pos_max - ctx.pos_min, 1e-9)
        if ctx.linear:
            return travel
        # play wider than a quarter turn of the steering is no play: a long ramp's travel is no scale for it
        return min(travel, 2.0 * math.pi * (ctx.gear_ratio or 1.0))

    def bounds(self, ctx: Context):
        return self.share_bounds(ctx, {"backlash": (0.0, 0.25 * self._scale(ctx))})

    def starts(self, ctx: Context):
        return self.share_starts(ctx, [{"backlash": f * self._scale(ctx)} for f in (0.001, 0.003, 0.01, 0.03)])

    def apply(self, E, p, ctx):
        self.split(E, p)
        E[X_MODE] = MODE_BACKLASH
        E[X_GAP] = float(p["backlash"])
        E[X_TCP] = max(E[X_TCP], 0.0)
        E[X_TCN] = max(E[X_TCN], 0.0)

    def negligible(self, p, ctx):
        return p["backlash"] < 1e-4 * self._scale(ctx)


EFFECT = Backlash()
