"""The parameters of the effects a diagnosis found, as next-experiment plans them.

diagnose reports a found effect's parameters with the standard errors of its output-error fit (the effect's
parameters and the load terms free together, on the open-loop steps and the loaded break-away ramps, and the
closed-loop logs' windows) as fit-load reports the load's: the white noise's s_y^2 (J'J)^-1 plus the errors in
variables (the restored step levels, the shots' rounded starts; :func:`steerid.load.levels.with_levels`). The
prediction is S^-1 (s_y^2 S + L L') S^-1 from the model's sensitivities (:mod:`.fisher`'s central differences, the
free initial speeds taken out by the Schur complement), S and the pulls L adding over experiments: a recording
where the effect's torque changes most with its parameters (a spring's or gravity's at the ends of the travel,
Stribeck's at the break-away) lowers their std most. The set's closed-loop logs count as diagnose fits them: their
logged voltage in diagnose's shooting windows (``window``), and so do closed-loop moves among the candidates.

A parameter that may be negative (a centre, a zero angle, a constant load's direction) has no relative standard
error: its std is predicted and reported, but the criterion (the worst relative std) counts only the others.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import effects
from ..effects import discovered
from ..core.load_data import ExpData
from ..core.plant import LOAD, FreeParameters, context
from ..models.params import Model
from .fisher import eiv_cov, jacobians, level_terms, schur, set_terms, start_terms


@dataclass(frozen=True)
class Info:
    """What one experiment (or the set) tells: its joint J'J (free initial speeds taken out), its residuals and its
    free initial speeds, and its errors in variables (restored levels, rounded starts): their pulls on the
    parameters (columns sqrt(var) b) and the residual they leave beyond the free initial speeds' share."""

    jtj: np.ndarray
    n: int
    p: int
    pulls: np.ndarray
    left: float


@dataclass(frozen=True, eq=False)
class EffectTerms:
    """The joint information of the load terms and the found effects' parameters on the set.

    Attributes
    ----------
    plant : FreeParameters
        The load terms and the effects' parameters free (in that order).
    x : ndarray
        Their values in the model.
    now : Info
        The set's (its ``p``: every unknown, the parameters and the free initial speeds).
    sigma_y2 : float
        The white encoder-side noise: what the set's residual leaves beyond its errors in variables' share, at
        least the encoder's rounding q^2/12.
    sigma_u : float
        The logged voltage's noise (each restored level known to sigma_u / sqrt(samples)).
    rows : list of int
        The effects' parameters among the plant's names.
    judged : list of int
        Those counted in the criterion (not signed).
    window : float or None
        diagnose's shooting windows of a closed-loop log (s; None: the set has none, every shot whole).
    """

    plant: FreeParameters
    x: np.ndarray
    now: Info
    sigma_y2: float
    sigma_u: float
    rows: list
    judged: list
    window: float | None = None

    @property
    def names(self) -> list[str]:
        """The effects' parameters as ``effect.parameter``."""
        return [f"{self.plant.names[i][0]}.{self.plant.names[i][1]}" for i in self.rows]

    def std(self, extra: list[Info] = ()) -> np.ndarray:
        """The effects' parameters' predicted stds with the experiments ``extra`` added, as diagnose reports a
        found effect's (fit-load's errors in variables, :func:`steerid.load.levels.with_levels`): S^-1 (s_y^2 S +
        L L') S^-1, S the information and L the errors in variables' pulls, both adding over experiments, s_y^2
        the white noise the set's residual leaves beyond them."""
        parts = [self.now, *extra]
        cov = eiv_cov(sum(e.jtj for e in parts), np.hstack([e.pulls for e in parts]), self.sigma_y2)
        return np.sqrt(np.maximum(np.diag(cov)[self.rows], 0.0))

    def worst(self, extra: list[Info] = ()) -> float:
        """The worst relative std of the judged parameters (0 where none is judged)."""
        if not self.judged:
            return 0.0
        sd = self.std(extra)
        k = [self.rows.index(i) for i in self.judged]
        return float(np.max(sd[k] / np.maximum(np.abs(self.x[self.judged]), 1e-300)))

    def of(self, d: ExpData, quantum: float | None) -> Info:
        """One candidate's :class:`Info` (as the set's: whole shots, a closed-loop log's windows, the free initial
        speeds taken out)."""
        _, Jx, Jz = jacobians(self.plant, self.x, (d,), quantum, self.window)
        terms = [
            level_terms(self.plant, self.x, d, quantum, self.sigma_u, Jx, Jz),
            start_terms(d, quantum, self.window, Jx, Jz),
        ]
        return Info(
            schur(Jx.T @ Jx, Jx.T @ Jz, Jz.T @ Jz),
            Jx.shape[0],
            Jz.shape[1],
            np.hstack([L for L, _ in terms]),
            sum(v for _, v in terms),
        )


def effect_terms(
    model: Model,
    planned: tuple[str, ...],
    data: tuple[ExpData, ...],
    quantum: float | None,
    sigma_u: float,
    window: float | None = None,
) -> EffectTerms | None:
    """The :class:`EffectTerms` of the effects ``planned`` (found by a diagnosis, carried by ``model``) on ``data``
    (the set's open-loop steps and loaded break-away ramps, or its closed-loop logs in diagnose's windows of
    ``window`` s); None where the model carries none of them or the set does not determine them."""
    exts = [model.extension(n) for n in planned if n in effects.known() and model.extension(n) is not None]
    if not exts or model.motor is None:
        return None
    names = [(LOAD, k) for k in effects.load_terms([e.name for e in model.extensions])]
    n_load = len(names)
    for e in exts:  # (a discovered term's library choices, its drag's power and knots' angles, stay put)
        names += [(e.name, p) for p in (discovered.fitted(e.parameters) if e.name == "discovered" else e.parameters)]
    plant = FreeParameters(model, False, names, context(model, False))
    x = plant.x_of(model)
    st = set_terms(plant, x, data, quantum, window)
    if st.n <= st.p or np.linalg.matrix_rank(st.jtj) < len(names):
        return None
    pulls, left = st.pulls, st.left
    taken = float(np.sum(pulls * (_inv(st.jtj) @ pulls)))
    # the white noise: what the set's residual leaves beyond its errors in variables' share, at least the encoder's
    # rounding (as fit-load's and diagnose's with_levels)
    sigma_y2 = max(
        (st.rss - max(left - taken, 0.0)) / (st.n - st.p), (quantum * quantum / 12.0) if quantum else 0.0, 1e-300
    )
    rows = list(range(n_load, len(names)))
    judged = [i for i in rows if names[i][1] not in effects.get(names[i][0]).signed and x[i] != 0]
    return EffectTerms(plant, x, Info(st.jtj, st.n, st.p, pulls, left), sigma_y2, sigma_u, rows, judged, window)


def _inv(S: np.ndarray) -> np.ndarray:
    try:
        return np.linalg.inv(S)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(S)
