"""dead-time: the drive applies the logged input late, V_applied(t) = V_logged(t - delay)."""

from .base import Context, Effect


class DeadTime(Effect):
    """The input applied ``delay`` seconds late."""

    name = "dead-time"
    cost_hint = 2.0
    params = ("delay",)
    units = ("s",)
    description = "the drive applies the logged voltage (or effort) late"
    evidence = ("time since a step", "input cross-correlation")

    def bounds(self, ctx: Context):
        return {"delay": (0.0, 0.2)}

    def starts(self, ctx: Context):
        return [{"delay": d} for d in (0.5 * ctx.dt, ctx.dt, 2 * ctx.dt, 4 * ctx.dt, 8 * ctx.dt)]

    def apply(self, E, p, ctx):
        pass

    def delay(self, p):
        return float(p["delay"])

    def negligible(self, p, ctx):
        return p["delay"] < 0.1 * ctx.dt


EFFECT = DeadTime()
