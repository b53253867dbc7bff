"""current-limit: the drive cannot deliver more than a limit, i = clip((V - kg w)/R, +-limit)."""

from ..models.layout import X_TLIM
from .base import Context, Effect


class CurrentLimit(Effect):
    """The drive's current clamped at ``current_limit``."""

    name = "current-limit"
    cost_hint = 1.5
    params = ("current_limit",)
    units = ("A",)
    description = "the drive cannot deliver more than a current limit"
    applies = ("voltage",)
    evidence = ("input level", "time since a step")

    def _stall(self, ctx: Context) -> float:
        return ctx.u_max / ctx.R

    def bounds(self, ctx: Context):
        return {"current_limit": (0.02 * self._stall(ctx), 2.0 * self._stall(ctx))}

    def starts(self, ctx: Context):
        return [{"current_limit": f * self._stall(ctx)} for f in (0.3, 0.5, 0.7, 0.9)]

    def apply(self, E, p, ctx):
        E[X_TLIM] = min(E[X_TLIM], ctx.kt * float(p["current_limit"]))

    def negligible(self, p, ctx):
        return p["current_limit"] >= self._stall(ctx)


EFFECT = CurrentLimit()
