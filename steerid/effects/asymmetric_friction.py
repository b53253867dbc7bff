"""asymmetric-friction: Coulomb friction Tc+ for w > 0 and Tc- for w < 0 (magnitudes, totals)."""

from ..models.layout import MODE_RIGID, X_MODE, X_TCM, X_TCN, X_TCP
from .base import Context, Effect


class AsymmetricFriction(Effect):
    """Coulomb friction per direction (``coulomb_pos``, ``coulomb_neg``), replacing the load's Tc."""

    name = "asymmetric-friction"
    params = ("coulomb_pos", "coulomb_neg")
    units = ("N_m", "N_m")
    linear_units = ("N", "N")
    description = "Coulomb friction differs by direction"
    replaces_tc = True
    priority = 20
    evidence = ("direction",)

    def bounds(self, ctx: Context):
        return {"coulomb_pos": (0.0, 5.0 * ctx.friction_scale), "coulomb_neg": (0.0, 5.0 * ctx.friction_scale)}

    def starts(self, ctx: Context):
        c = ctx.friction_scale
        return [{"coulomb_pos": c * (1 + d), "coulomb_neg": c * (1 - d)} for d in (-0.2, 0.0, 0.2)]

    def idim_columns(self, w, theta, ctx):
        return [("pos", (w > 0).astype(float)), ("neg", -(w < 0).astype(float))]

    def from_idim(self, c, ctx):
        return {"coulomb_pos": c["pos"], "coulomb_neg": c["neg"]}

    def apply(self, E, p, ctx):
        lo = 0.0 if E[X_MODE] != MODE_RIGID else -E[X_TCM]
        E[X_TCP] = max(float(p["coulomb_pos"]) - E[X_TCM], lo)
        E[X_TCN] = max(float(p["coulomb_neg"]) - E[X_TCM], lo)

    def negligible(self, p, ctx):
        return abs(p["coulomb_pos"] - p["coulomb_neg"]) < 0.01 * ctx.friction_scale


EFFECT = AsymmetricFriction()
