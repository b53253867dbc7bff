"""A found effect's fit as diagnose's final fit makes it: the effect's parameters and the load terms free together,
the standard errors with the errors in variables (steerid/load/levels.py), as diagnose reports the effect it names.
The next-experiment tests measure a plan's std with it, before and after the new recordings."""

from __future__ import annotations

import numpy as np

from steerid import effects
from steerid.core.load_data import make_shots
from steerid.core.oe import fit_oe
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.core.shots import pack
from steerid.load.fit import WINDOW_MAX_S, WINDOW_TAU
from steerid.load.levels import level_covariance, with_levels


def found_effect_fit(model, cause: str, data, quantum, windowed: bool = False):
    """(the refitted model, std by 'effect.parameter', values by the same) of ``cause`` and the load terms on ``data``
    (ExpData); with ``windowed`` its long logs in diagnose's windows (WINDOW_TAU time constants of the model, at most
    WINDOW_MAX_S), else every experiment whole."""
    names = [(LOAD, k) for k in effects.load_terms([cause])] + [(cause, k) for k in model.extension(cause).parameters]
    plant = FreeParameters(model, False, names, context(model, False))
    x0 = plant.x_of(model)
    window = min(WINDOW_TAU * plant.tau(x0), WINDOW_MAX_S) if windowed else None
    signed = effects.get(cause).signed
    lb = [-np.inf if nm[0] == cause and nm[1] in signed else 0.0 for nm in names]
    oe = fit_oe(
        plant, pack(make_shots(data, window, quantum)), x0, lb, [np.inf] * len(names), plant.labels, max_nfev=200
    )
    res = with_levels(oe.result, level_covariance(plant, data, oe, quantum), quantum)
    keys = [f"{a}.{b}" for a, b in names]
    return plant.model(res.x), dict(zip(keys, res.std)), dict(zip(keys, res.x))
