"""asymmetric-viscous: viscous friction b+ for w > 0 and b- for w < 0 (totals on the motor shaft)."""

import numpy as np

from ..models.layout import MODE_RIGID, X_BL, X_BM, X_DBN, X_MODE
from .base import Context, Effect


class AsymmetricViscous(Effect):
    """Viscous friction per direction (``viscous_pos``, ``viscous_neg``), replacing the load's b."""

    name = "asymmetric-viscous"
    cost_hint = 1.5
    params = ("viscous_pos", "viscous_neg")
    units = ("N_m_s_per_rad", "N_m_s_per_rad")
    linear_units = ("N_s_per_m", "N_s_per_m")
    description = "viscous friction differs by direction (worn screws and gears)"
    replaces_b = True
    priority = 20
    evidence = ("direction", "input level")

    def bounds(self, ctx: Context):
        top = 5.0 * max(ctx.b, 1e-12)
        return {"viscous_pos": (0.0, top), "viscous_neg": (0.0, top)}

    def starts(self, ctx: Context):
        return [{"viscous_pos": ctx.b * (1 + d), "viscous_neg": ctx.b * (1 - d)} for d in (-0.2, 0.0, 0.2)]

    def idim_columns(self, w, theta, ctx):
        return [("pos", np.where(w > 0, w, 0.0)), ("neg", np.where(w < 0, w, 0.0))]

    def from_idim(self, c, ctx):
        return {"viscous_pos": c["pos"], "viscous_neg": c["neg"]}

    def apply(self, E, p, ctx):
        # the steering body carries the direction dependence (the motor's own b is measured bare)
        lo = 0.0 if E[X_MODE] != MODE_RIGID else -E[X_BM]
        pos = max(float(p["viscous_pos"]) - E[X_BM], lo)
        neg = max(float(p["viscous_neg"]) - E[X_BM], lo)
        E[X_BL] = pos
        E[X_DBN] = neg - pos

    def negligible(self, p, ctx):
        return abs(p["viscous_pos"] - p["viscous_neg"]) < 0.01 * ctx.b


EFFECT = AsymmetricViscous()
