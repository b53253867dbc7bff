"""A Model (base + extensions) as something to simulate and to fit.

:func:`ext_params` turns a model into the fine-step kernel's parameter array by applying
each extension's effect (:mod:`steerid.effects`); :class:`FreeParameters` simulates packed shots and
maps a vector of free parameters (load terms and effect parameters) onto the model, which is
what fit-load and diagnose hand to the least-squares solver.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Sequence

import numpy as np

from .. import effects
from ..models.ext_kernel import simulate_ext, simulate_ext_packed
from ..models.layout import X_A, X_BL, X_BM, X_C, X_H, X_JL, X_JM, X_TCM, X_TCN, X_TCP, X_TLIM, ext_array, kernel_array
from ..models.params import Extension, LoadParams, Model
from .shots import Packed

LOAD = "load"
BASE_STEP_S = 1e-3  # sub-step when an effect needs the fine-step path (the rigid base is exact anyway)


def context(model: Model, effort: bool, **data: float) -> effects.Context:
    """The effect context of ``model`` (data scales from ``data``: u_max, w_max, pos_min, pos_max, dt)."""
    J, b, Tc = model.shaft() if (model.motor or model.load) else (0.0, 0.0, 0.0)
    m = model.motor
    return effects.Context(
        effort=effort,
        linear=model.axis == "linear",
        R=m.R if m else None,
        kt=m.kt if m else None,
        Jm=m.Jm if m else 0.0,
        Tcm=m.Tcf if m else 0.0,
        J=J,
        b=b,
        Tc=Tc,
        gear_ratio=float(model.gear_ratio or 1.0),
        **data,
    )


def ext_params(model: Model, effort: bool, ctx: effects.Context | None = None) -> tuple[np.ndarray, float]:
    """(parameter array, dead time) of the fine-step kernel for ``model``."""
    ctx = ctx or context(model, effort)
    m = model.motor
    E = ext_array()
    if m is None:
        J, b, Tc = model.shaft() if model.load is not None else (0.0, 0.0, 0.0)
        E[X_JL], E[X_BL], E[X_TCP], E[X_TCN] = J, b, Tc, Tc
    else:
        N = model.gear_ratio
        E[X_JM], E[X_BM], E[X_TCM] = m.Jm, m.b, m.Tcf
        if model.load is not None:
            E[X_JL], E[X_BL] = model.load.J / N**2, model.load.b / N**2
            E[X_TCP] = E[X_TCN] = model.load.Tc / N
    if effort or m is None:
        E[X_A], E[X_C] = 1.0, 0.0
    else:
        E[X_A], E[X_C] = m.kt / m.R, m.kt * m.kg / m.R
    E[X_TLIM] = math.inf
    E[X_H] = BASE_STEP_S
    delay = 0.0
    for ext in sorted(model.extensions, key=lambda e: effects.get(e.name).priority):
        eff = effects.get(ext.name)
        eff.apply(E, ext.parameters, ctx)
        E[X_H] = min(E[X_H], eff.step_s)
        delay += eff.delay(ext.parameters)
    return E, delay


def simulate_model(
    model: Model,
    effort: bool,
    seg_t: np.ndarray,
    seg_u: np.ndarray,
    t_out: np.ndarray,
    theta0: float = 0.0,
    w0: float = 0.0,
    s0: float = 0.0,
    session_s: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Motor-shaft position and speed of ``model`` at ``t_out``; input seg_u[j] from seg_t[j]; ``s0``: with
    backlash, where in the slack it starts (the motor's lead over the steering in half-gaps, -1 to 1);
    ``session_s``: the session time of time 0 (s since the set's first experiment: a drifting friction's clock)."""
    E, delay = ext_params(model, effort)
    # (writeable contiguous arrays and every argument given: the one signature make install compiles; a
    # recording's arrays are read-only, and numba compiles read-only arrays anew)
    return simulate_ext(
        np.asarray(seg_t, float) + delay,
        kernel_array(seg_u),
        kernel_array(t_out),
        float(theta0),
        float(w0),
        E,
        float(s0),
        float(session_s),
    )


class FreeParameters:
    """Free parameters ``names`` (pairs (owner, name); owner 'load' or an effect) over ``base``."""

    def __init__(self, base: Model, effort: bool, names: Sequence[tuple[str, str]], ctx: effects.Context):
        self.base, self.effort, self.names, self.ctx = base, effort, tuple(names), ctx
        owners = {o for o, _ in self.names if o != LOAD} | {e.name for e in base.extensions}
        # with backlash each shot's start in the slack is a state to fit, like a window's initial speed
        self.slack = any(effects.get(o).shot_state for o in owners)

    @property
    def labels(self) -> tuple[str, ...]:
        """The free parameters' names (``J``, ``b``, ``Tc`` or ``effect.parameter``)."""
        return tuple(n if o == LOAD else f"{o}.{n}" for o, n in self.names)

    def model(self, x) -> Model:
        """The base model with the free parameters set to ``x``."""
        load = dict(vars(self.base.load)) if self.base.load is not None else {"J": 0.0, "b": 0.0, "Tc": 0.0}
        ext = {e.name: dict(e.parameters) for e in self.base.extensions}
        for (owner, name), v in zip(self.names, x):
            if owner == LOAD:
                load[name] = float(v)
            else:
                ext.setdefault(owner, {})[name] = float(v)
        order = [e.name for e in self.base.extensions] + [
            o for o in ext if o not in {e.name for e in self.base.extensions}
        ]
        return replace(self.base, load=LoadParams(**load), extensions=tuple(Extension(n, ext[n]) for n in order))

    def x_of(self, model: Model) -> np.ndarray:
        """The free parameters' values in ``model``."""
        out = []
        for owner, name in self.names:
            if owner == LOAD:
                out.append(getattr(model.load, name))
            else:
                out.append(model.extension(owner).parameters[name])
        return np.array(out, float)

    def __call__(self, x, packed: Packed, w0: np.ndarray, s0: np.ndarray | None = None):
        E, delay = ext_params(self.model(x), self.effort, self.ctx)
        s0 = np.zeros(len(packed.shots)) if s0 is None else np.asarray(s0, float)
        return simulate_ext_packed(
            packed.t_out,
            packed.o_out,
            packed.t_in,
            packed.u_in,
            packed.o_in,
            packed.theta0,
            w0,
            E,
            delay,
            s0,
            packed.chain,
            packed.session_s,
        )

    def free_run(self, x, d) -> tuple[np.ndarray, np.ndarray]:
        """The model at ``x`` simulated on experiment ``d`` (an ExpData) from its start at its logged position,
        at rest or at its measured initial speed, never restarted: (position, speed)."""
        return simulate_model(
            self.model(x), self.effort, d.t, d.u, d.t, float(d.y[0]), float(d.st.speed[0]), session_s=d.session_s
        )

    def tau(self, x) -> float:
        """The mechanical time constant (s) of the model at ``x``: inertia over viscous plus back-EMF damping."""
        J, b, _ = self.model(x).shaft()
        m = self.base.motor
        c = 0.0 if (self.effort or m is None) else m.kt * m.kg / m.R
        return J / (b + c) if b + c > 0 else math.inf
