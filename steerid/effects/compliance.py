"""compliance: motor and steering joined by a spring-damper instead of a rigid chain."""

import math

from ..models.layout import MODE_COMPLIANCE, X_DC, X_HL, X_JL, X_JM, X_KC, X_MODE, X_TCN, X_TCP
from .base import Context, Effect


H_MIN = 1e-5  # the smallest explicit sub-step a stiff or strongly damped link gets
H_TURN = 1e-4  # the largest: a stop or reversal is resolved to this


class Compliance(Effect):
    """Motor and steering joined by a spring-damper (``stiffness``, ``damping``)."""

    name = "compliance"
    cost_hint = 4.0
    params = ("stiffness", "damping")
    units = ("N_m_per_rad", "N_m_s_per_rad")
    linear_units = ("N_per_m", "N_s_per_m")
    description = "motor and steering joined by a spring-damper (chain and column compliance)"
    needs_two_body = True
    step_s = 1e-3  # the link is stepped exactly: the sub-step only holds friction and drive torque
    priority = 10
    evidence = ("time since a step", "direction reversal")

    def _jred(self, ctx: Context) -> float:
        if ctx.split_fitted:  # effort rig, split fitted: scale by a nominal 30 / 70 split
            return 0.3 * 0.7 * ctx.J
        return ctx.Jm * ctx.J_load / ctx.J

    def _k(self, ctx: Context, f_hz: float) -> float:
        return (2 * math.pi * f_hz) ** 2 * self._jred(ctx)

    def bounds(self, ctx: Context):
        k_hi = self._k(ctx, 0.4 / ctx.dt)  # resonance up to 0.4 x the logging rate
        if ctx.split_fitted:
            k_hi *= 4.0  # the split is fitted: the reduced inertia may be larger
        return self.share_bounds(
            ctx, {"stiffness": (self._k(ctx, 0.5), k_hi), "damping": (0.0, 4.0 * math.sqrt(k_hi * self._jred(ctx)))}
        )

    def _start(self, ctx: Context, f_hz: float) -> dict:
        k = self._k(ctx, f_hz)
        return {"stiffness": k, "damping": 2 * 0.2 * math.sqrt(k * self._jred(ctx))}

    def starts(self, ctx: Context):
        # an octave grid from 5 Hz to 0.4 x the logging rate, then (refine_starts) the half octaves next
        # to the best: the misfit of a resonance has a minimum near every frequency the data half-fit, and
        # from the 40 Hz start a 25 Hz resonance converged to 41 Hz (scorecard compliance seed 3)
        out = []
        f = 5.0
        while f < 0.4 / ctx.dt:
            out.append(self._start(ctx, f))
            f *= 2.0
        return self.share_starts(ctx, out)

    def refine_starts(self, ctx: Context, best):
        f = math.sqrt(best["stiffness"] / self._jred(ctx)) / (2 * math.pi)
        extra = {k: v for k, v in best.items() if k not in ("stiffness", "damping")}  # its share, scales
        return [
            {**self._start(ctx, g), **extra}
            for g in (f / math.sqrt(2.0), f * math.sqrt(2.0))
            if 5.0 / math.sqrt(2.0) < g < 0.4 / ctx.dt
        ]

    def apply(self, E, p, ctx):
        self.split(E, p)
        E[X_MODE] = MODE_COMPLIANCE
        E[X_KC] = kc = float(p["stiffness"])
        E[X_DC] = dc = float(p["damping"])
        # the kernel steps the link exactly while both bodies move; around stops and reversals it holds
        # the link torque over sub-steps of E[X_HL]: keep those well inside the explicit stability limits
        jm, jl = E[X_JM], E[X_JL]
        E[X_HL] = H_TURN
        if jm > 0 and jl > 0 and kc > 0:
            h = 0.3 * math.sqrt(jm * jl / (jm + jl) / kc)
            if dc > 0:
                h = min(h, 0.5 * min(jm, jl) / dc)
            E[X_HL] = min(max(h, H_MIN), H_TURN)
        E[X_TCP] = max(E[X_TCP], 0.0)
        E[X_TCN] = max(E[X_TCN], 0.0)

    def negligible(self, p, ctx):
        return p["stiffness"] >= 0.99 * self.bounds(ctx)["stiffness"][1]


EFFECT = Compliance()
