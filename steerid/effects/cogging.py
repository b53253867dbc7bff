"""cogging: a permanent-magnet motor's detent torque, periodic in the motor-shaft angle: extra torque
-cogging_torque sin(2 pi theta / cogging_period + cogging_phase)."""

import math

from ..models.layout import X_CK, X_COG, X_CPH, X_H
from .base import Context, Effect

PERIODS = (2, 3, 4, 6, 8, 12, 18, 24, 36)   # detents per revolution tried as starts (slots and poles of PM motors)
STEPS_PER_PERIOD = 12                      # the fine-step kernel resolves a detent at the top speed in this many steps
MIN_STEP_S = 1e-5


class Cogging(Effect):
    name = "cogging"
    params = ("cogging_torque", "cogging_period", "cogging_phase")
    signed = ("cogging_phase",)
    units = ("N_m", "rad", "rad")
    linear_units = ("N", "m", "rad")
    description = "a permanent-magnet motor's detent torque, periodic in the motor angle"
    step_s = 2e-4
    evidence = ("position, periodic", "speed near zero")

    def usable(self, ctx: Context):
        if ctx.linear:
            return ("a linear axis logs metres: its detents' period is the motor's per revolution through the screw "
                    "pitch, which the rig file does not give")
        if not ctx.per_rev:
            return ("no periodic structure in the base model's residual (the speed residual by the angle modulo "
                    "2 pi / n, n = 1-36 per revolution)")
        return super().usable(ctx)

    def bounds(self, ctx: Context):
        return {"cogging_torque": (0.0, 5.0 * max(ctx.friction_scale, 1e-12)),
                "cogging_period": (2.0 * math.pi / 200.0, 2.0 * math.pi),
                "cogging_phase": (-2.0 * math.pi, 2.0 * math.pi)}

    def starts(self, ctx: Context):
        # the period the base model's residual shows (diagnosis/residuals.py), and its neighbours on the grid
        i = PERIODS.index(ctx.per_rev) if ctx.per_rev in PERIODS else None
        periods = PERIODS if i is None else PERIODS[max(i - 1, 0):i + 2]
        return [{"cogging_torque": 0.3 * ctx.friction_scale, "cogging_period": 2.0 * math.pi / n,
                 "cogging_phase": ph}
                for n in periods for ph in (0.0, 0.5 * math.pi, math.pi, -0.5 * math.pi)]

    def refine_starts(self, ctx: Context, best):
        # the best period's neighbourhood, and the torque's scale
        P = best["cogging_period"]
        return [{**best, "cogging_period": P * f, "cogging_torque": best["cogging_torque"] * g}
                for f in (0.97, 1.0, 1.03) for g in (0.5, 1.0, 2.0) if (f, g) != (1.0, 1.0)]

    def apply(self, E, p, ctx):
        period = max(float(p["cogging_period"]), 1e-9)
        E[X_COG] = float(p["cogging_torque"])
        E[X_CK] = 2.0 * math.pi / period
        E[X_CPH] = float(p["cogging_phase"])
        if math.isfinite(ctx.w_max) and ctx.w_max > 0:
            E[X_H] = min(E[X_H], max(period / (STEPS_PER_PERIOD * ctx.w_max), MIN_STEP_S))

    def negligible(self, p, ctx):
        return p["cogging_torque"] < 0.02 * max(ctx.friction_scale, 1e-12)


EFFECT = Cogging()
