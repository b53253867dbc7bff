"""Inherited extensions as hypotheses: what the input model carried, tried away.

A model reaches diagnose with extensions it inherited: the drive effects fit-motor measured on the bare motor
(a current limit, an electrical lag, a dead time) or what an earlier diagnosis named. Each is a hypothesis the
loaded logs can reject: a drive's limit the rig does not have biases the load by per cents and still fits the
windows well. So before the search each inherited extension is refitted with the load terms, and the model
without it is fitted too; the extension is **dropped** when

- its refitted parameters leave it off (:meth:`steerid.effects.base.Effect.negligible`: a limit above every
  current the logs ask for, a delay or an inductance of nothing), or
- the model without it predicts the held-out data at least as well (within DROP_SAME) and has the lower BIC
  (the data give its parameters nothing to explain).

A real effect the logs excite makes the held-out error without it clearly worse and stays. The search then
starts from the model without what was dropped; diagnosis.yaml lists each dropped extension with why.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from .. import effects
from ..errors import NoAnswerError
from ..models.params import Model
from .residuals import analyse
from .search import _bic, _n_params, _Search, _Structure

DROP_SAME = 0.01  # held-out errors within this share are the same prediction


@dataclass(frozen=True)
class Dropped:
    """An inherited extension the data reject.

    Attributes
    ----------
    name : str
        The effect.
    given : dict
        Its parameters as the input model carried them.
    refitted : dict
        Its parameters refitted with the load terms on the loaded logs.
    why : str
        The rule that dropped it.
    heldout_with, heldout_without : float
        The held-out error with and without it (on the signal the verdict judges).
    delta_bic : float
        BIC without it minus BIC with it (negative: the data prefer the model without).
    """

    name: str
    given: dict
    refitted: dict
    why: str
    heldout_with: float
    heldout_without: float
    delta_bic: float

    def as_dict(self) -> dict:
        """diagnosis.yaml's ``dropped`` entry."""
        return {
            "name": self.name,
            "parameters": {k: float(v) for k, v in self.given.items()},
            "refitted": {k: float(v) for k, v in self.refitted.items()},
            "why": self.why,
            "heldout_with": self.heldout_with,
            "heldout_without": self.heldout_without,
            "delta_bic": self.delta_bic,
        }


def _fit(search: _Search, model: Model, names: tuple[str, ...]):
    """(structure, its fit on all the data, its held-out errors, its BIC terms) of ``model`` with ``names`` refined."""
    st = _Structure(model, search.effort, search.ctx, names)
    f = st.fit(search.packed, st.plant.x_of(model), max_nfev=None)
    return st, f, search.cv(st, f)


def drop_inherited(search: _Search, model: Model) -> tuple[Model, tuple[Dropped, ...]]:
    """``model`` without the inherited extensions the loaded logs reject (module docstring), and the dropped
    ones."""
    if not model.extensions:
        return model, ()
    n = int(search.packed.fitted.sum())
    dropped: list[Dropped] = []
    current = model
    names = tuple(e.name for e in model.extensions)
    try:
        st_w, f_w, cv_w = _fit(search, current, names)
    except NoAnswerError:
        return model, ()
    ratio = min(max(analyse(search.series(f_w.theta, f_w.speed)).eff_ratio, 1e-4), 1.0)
    for ext in model.extensions:
        if ext.name not in names:
            continue
        search.progress(f"the inherited {ext.name}: refitted, and the model fitted without it")
        refitted = dict(st_w.plant.model(f_w.result.x).extension(ext.name).parameters)
        rest = tuple(x for x in names if x != ext.name)
        without = replace(current, extensions=tuple(e for e in current.extensions if e.name != ext.name))
        try:
            st_o, f_o, cv_o = _fit(search, without, rest)
        except NoAnswerError:
            continue
        bic_w = _bic(float(f_w.result.sse), n, _n_params(st_w.plant, search.packed), ratio)
        bic_o = _bic(float(f_o.result.sse), n, _n_params(st_o.plant, search.packed), ratio)
        if effects.get(ext.name).negligible(refitted, search.ctx):
            why = "its refitted parameters leave it off: the loaded logs never show it"
        elif cv_o.rms <= cv_w.rms * (1 + DROP_SAME) and bic_o < bic_w:
            why = (
                "the model without it predicts the held-out data as well or better and has the lower BIC: the "
                "loaded logs give it nothing to explain"
            )
        else:
            continue
        dropped.append(Dropped(ext.name, dict(ext.parameters), refitted, why, cv_w.rms, cv_o.rms, bic_o - bic_w))
        search.progress(f"  dropped {ext.name}: {why}")
        current, names, st_w, f_w, cv_w = without, rest, st_o, f_o, cv_o
    return current, tuple(dropped)
