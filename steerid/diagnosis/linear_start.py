"""A start for a structure from inverse dynamics: IDIM-LS with the effects' own regressors.

Where every effect of a structure is linear in its parameters (friction per direction, a load, a
spring, gravity: :meth:`steerid.effects.base.Effect.idim_columns`), one least-squares fit of the
driving torque on the filtered states gives the load terms and the effects' parameters together.
An output-error fit of a long log can sit in a basin far from the truth when the base structure is
wrong (on torque steps with friction per direction the base fit's inertia came out 8x too large,
and every candidate started from it); this start does not inherit the base fit's load terms.

The states come from a wider filter than fit-load's start uses (:data:`WINDOW_S`, at least the
15 samples): a second derivative of a quantised position is noisy, and noise in a regressor biases
its coefficient toward zero (on a 500 Hz pendulum log the 15-sample filter put J and the gravity
torque 13 % low); the torque goes through the same filter (parallel filtering).

Every term is on the motor shaft: driving torque - Jm a = (J - Jm) a + b w + Tc sgn w + effects, the
motor's own bm and Tcm inside the totals the friction effects report (docs/model.md).
"""

from __future__ import annotations

import math

import numpy as np

from .. import effects
from dataclasses import replace

from ..core.idim import WINDOW, moving_mask, states
from ..core.load_data import ExpData
from ..core.plant import LOAD, FreeParameters
from ..load.fit import MOVING_FRACTION, drive_torque


WINDOW_S = 0.05  # the states' filter window, seconds


def _wide(d: ExpData) -> ExpData:
    n = max(WINDOW, int(round(WINDOW_S / float(d.t[1] - d.t[0]))) | 1)
    return d if n == d.st.window else replace(d, st=states(d.t, d.y, n))


def widened(data: tuple[ExpData, ...]) -> tuple[ExpData, ...]:
    """``data`` with the states :func:`structure_start` uses (filter once, start many structures from them)."""
    return tuple(_wide(d) for d in data if len(d.t) > 4 * WINDOW)


def structure_start(plant: FreeParameters, data: tuple[ExpData, ...]) -> np.ndarray | None:
    """The parameters of ``plant`` (its names' order) by IDIM-LS, or None where an effect is not linear in its
    parameters, a parameter comes out unphysical, or the data do not determine them."""
    data = widened(data)  # (already widened data pass through unfiltered again)
    if not data:
        return None
    owners = [o for o, _ in plant.names if o != LOAD]
    effs = [effects.get(o) for o in dict.fromkeys(owners)]
    base = plant.base
    m, N, ctx = base.motor, base.gear_ratio or 1.0, plant.ctx
    Jm = m.Jm if m is not None else 0.0
    top = max(float(np.percentile(np.abs(d.st.speed), 99)) for d in data)
    rows, rhs, keys = [], [], None
    for d in data:
        w, a = d.st.speed, d.st.accel
        cols = [("J", a)]
        if not any(e.replaces_b for e in effs):
            cols.append(("b", w))
        if not any(e.replaces_tc for e in effs):
            cols.append(("Tc", np.sign(w)))
        for e in effs:
            extra = e.idim_columns(w, d.st.theta, ctx)
            if extra is None:
                return None
            cols += [(f"{e.name}.{k}", c) for k, c in extra]
        keys = [k for k, _ in cols]
        mask = moving_mask(d.st, MOVING_FRACTION * top)
        rows.append(np.column_stack([c for _, c in cols])[mask])
        rhs.append((drive_torque(plant, d) - Jm * a)[mask])
    X, y = np.concatenate(rows), np.concatenate(rhs)
    if X.shape[0] <= 2 * X.shape[1]:
        return None
    scale = np.linalg.norm(X, axis=0)
    if np.any(scale == 0):
        return None
    coef, _, rank, _ = np.linalg.lstsq(X / scale, y, rcond=None)
    if rank < X.shape[1]:
        return None
    c = dict(zip(keys, coef / scale))
    bm, Tcm = (m.b, m.Tcf) if m is not None else (0.0, 0.0)
    # the load terms as the model holds them: column side for a voltage rig, totals for an effort rig
    load = {"J": c["J"] * (N**2 if m is not None else 1.0)}
    if "b" in c:
        load["b"] = (c["b"] - bm) * (N**2 if m is not None else 1.0)
    if "Tc" in c:
        load["Tc"] = (c["Tc"] - Tcm) * (N if m is not None else 1.0)
    params = {}
    for e in effs:
        pre = f"{e.name}."
        params[e.name] = e.from_idim({k[len(pre) :]: v for k, v in c.items() if k.startswith(pre)}, ctx)
    x = []
    for owner, name in plant.names:
        v = load.get(name, math.nan) if owner == LOAD else params.get(owner, {}).get(name, math.nan)
        x.append(v)
    x = np.array(x, float)
    if not np.all(np.isfinite(x)) or load["J"] <= 0:
        return None
    return x
