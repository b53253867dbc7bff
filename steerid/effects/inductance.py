"""inductance: the electrical lag is not negligible, L di/dt = V - R i - kg w."""

from ..models.layout import X_TAUE
from .base import Context, Effect


class Inductance(Effect):
    """The motor current lagging the voltage with L/R (``inductance``)."""

    name = "inductance"
    cost_hint = 2.0
    params = ("inductance",)
    units = ("H",)
    description = "the motor current lags the voltage with L/R"
    applies = ("voltage",)
    step_s = 5e-4
    evidence = ("time since a step", "input cross-correlation")

    def bounds(self, ctx: Context):
        return {"inductance": (0.0, 0.1 * ctx.R)}  # L/R up to 100 ms

    def starts(self, ctx: Context):
        return [{"inductance": tau * ctx.R} for tau in (0.002, 0.005, 0.01, 0.02)]

    def apply(self, E, p, ctx):
        E[X_TAUE] = float(p["inductance"]) / ctx.R

    def negligible(self, p, ctx):
        return p["inductance"] / ctx.R < 0.1 * ctx.dt


EFFECT = Inductance()
