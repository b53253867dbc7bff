"""cogging: a permanent-magnet motor's detent torque, periodic in the motor-shaft angle: extra torque
-cogging_torque sin(2 pi theta / cogging_period + cogging_phase)."""

import math

import numpy as np

from ..models.layout import X_CK, X_COG, X_CPH, X_H
from .base import TC_SCALE, Context, Effect

PERIODS = (2, 3, 4, 6, 8, 12, 18, 24, 36)  # detents per revolution tried as starts (slots and poles of PM motors)
STEPS_PER_PERIOD = 12  # the fine-step kernel resolves a detent at the top speed in this many steps
MIN_STEP_S = 1e-5
TC_SCALES = (1.0, 0.95)
PHASES = tuple(k * math.pi / 4 for k in range(-3, 5))  # the detents' phase starts, an eighth of a turn apart


class Cogging(Effect):
    """A detent torque ``cogging_torque`` sin(2 pi theta / ``cogging_period`` + ``cogging_phase``) on the motor."""

    name = "cogging"
    cost_hint = 4.0
    params = ("cogging_torque", "cogging_period", "cogging_phase")
    signed = ("cogging_phase",)
    units = ("N_m", "rad", "rad")
    linear_units = ("N", "m", "rad")
    description = "a permanent-magnet motor's detent torque, periodic in the motor angle"
    step_s = 2e-4
    evidence = ("position, periodic", "speed near zero")
    positional = True

    def usable(self, ctx: Context):
        if ctx.linear:
            return (
                "a linear axis logs metres: its detents' period is the motor's per revolution through the screw "
                "pitch, which the rig file does not give"
            )
        if not ctx.per_rev:
            return (
                "no periodic structure in the base model's residual (the speed residual by the angle modulo "
                "2 pi / n, n = 1-36 per revolution); tried at the period its ripple hints at when nothing else "
                "explains the data"
            )
        return super().usable(ctx)

    def bounds(self, ctx: Context):
        return {
            "cogging_torque": (0.0, 5.0 * max(ctx.friction_scale, 1e-12)),
            "cogging_period": (2.0 * math.pi / 200.0, 2.0 * math.pi),
            "cogging_phase": (-2.0 * math.pi, 2.0 * math.pi),
        }

    def held(self, ctx: Context):
        # the period is held at the start's for a first fit, then released: a detent count is whole, and a period
        # off by e drifts the detents by 2 pi e S / P over a travel S, so a fit free to move it from a start's
        # phase trades the detents at one end of the travel for the other's (scorecard seeds 4 and 5 ended 0.1 to
        # 0.3 % off and explained half of what the truth does)
        return ("cogging_period",)

    def starts(self, ctx: Context):
        # the period the base model's residual shows (diagnosis/residuals.py: its structure or its ripple's hint);
        # its neighbours on the grid as starts cost fits and win on a first-order gain in the wrong period (a
        # start's cost sees the detents' mean drag, which any period gives)
        periods = (ctx.per_rev,) if ctx.per_rev else PERIODS
        # (and the base's Coulomb friction a little lower: it absorbed the detents' mean drag, and with it left
        # in, the best phase start can lie a radian off, a basin of half the gain: scorecard seed 4)
        return [
            {
                "cogging_torque": 0.3 * ctx.friction_scale,
                "cogging_period": 2.0 * math.pi / n,
                "cogging_phase": ph,
                TC_SCALE: k,
            }
            for n in periods
            for ph in PHASES
            for k in TC_SCALES
        ]

    def refine_starts(self, ctx: Context, best):
        # the torque's scale and the phase between the first stage's quarter turns; the period stays (a detent
        # count per revolution is whole, and 3 % off it puts the detents half a period out some 15 periods away)
        ph = best["cogging_phase"]
        return [
            {**best, "cogging_phase": ph + d, "cogging_torque": best["cogging_torque"] * g}
            for d in (-0.125 * math.pi, 0.0, 0.125 * math.pi)
            for g in (0.5, 1.0, 2.0)
            if (d, g) != (0.0, 1.0)
        ]

    def idim_columns(self, w, theta, ctx):
        # with the detent count known, the torque is linear in C cos(phase) and C sin(phase)
        if not ctx.per_rev:
            return None
        q = ctx.per_rev * theta
        return [("sin", np.sin(q)), ("cos", np.cos(q))]

    def from_idim(self, c, ctx):
        # C sin(n theta + phase) = C cos(phase) sin(n theta) + C sin(phase) cos(n theta)
        return {
            "cogging_torque": math.hypot(c["sin"], c["cos"]),
            "cogging_period": 2.0 * math.pi / ctx.per_rev,
            "cogging_phase": math.atan2(c["cos"], c["sin"]),
        }

    def idim_variants(self, p, ctx):
        # the inverse dynamics see the detents through a filtered acceleration, which attenuates their ripple:
        # the phase is right (scorecard seed 4: 0.0005 rad for the truth's 0), the torque low (0.42 of it)
        return [{**p, "cogging_torque": p["cogging_torque"] * g} for g in (1.0, 2.0, 3.0)]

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
