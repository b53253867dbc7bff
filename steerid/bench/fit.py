"""Bench models fitted to measured transfer functions, and the compensation they predict.

One guidance sweep (any known compensation, usually none) determines the moving mass, the
force loop and its delay: G_FF = G_L exp(-j w tau) (k (1 + j w t_dc) + m_c w^2 D) - m w^2 is
fitted to the measured G_FF bins by bounded least squares on the complex residual relative to
k_virt, from several starts of the loop frequency. The fitted bench then predicts the
compensation that minimises the criteria (docs/calibrate-bench.md) on the same bins. A feedback sweep adds
the steering's stiffness and damping (G_FB), the rest held from the guidance fit when there is one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import minimize_scalar

from ..core.lsq import FitResult, fit
from .criteria import phase_error, stiffness_error
from .model import BenchModel, g_fb_model, g_ff_jacobian, g_ff_model
from .structures import SECOND_ORDER, start_values, starts_for

GUIDANCE_PARAMS = ("moving_mass", "loop_frequency", "loop_damping", "delay")
FEEDBACK_PARAMS = ("steering_stiffness", "steering_damping")


@dataclass(frozen=True, eq=False)
class BenchFit:
    """A fitted bench: the model, the fit (names are BenchModel fields) and the relative RMS misfit."""

    model: BenchModel
    result: FitResult
    misfit: float  # RMS |G_model - G| / scale over the bins


def _fit_params(base: BenchModel, names, f, G, model_fn, scale, weights, x0s, lb, ub, jac_fn=None) -> BenchFit:
    """The best of bounded least-squares fits from ``x0s``; ``jac_fn(m, f)``, where given, is the exact
    d model / d parameters (one complex column per name), else scipy differences the residual."""
    w = np.ones(len(f)) if weights is None else np.sqrt(np.clip(weights, 0.0, None))

    def resid(p):
        m = replace(base, **dict(zip(names, p)))
        d = (model_fn(m, f) - G) / scale * w
        return np.concatenate([d.real, d.imag])

    options = {}
    if jac_fn is not None:

        def jac(p):
            d = jac_fn(replace(base, **dict(zip(names, p))), f) / scale * w[:, None]
            return np.concatenate([d.real, d.imag])

        options["jac"] = jac

    best = None
    for x0 in x0s:
        r = fit(resid, x0, names, (lb, ub), max_nfev=400, **options)
        if best is None or r.sse < best.sse:
            best = r
    m = replace(base, **dict(zip(names, best.x)))
    mis = float(np.sqrt(np.mean(np.abs((model_fn(m, f) - G) / scale) ** 2)))
    return BenchFit(m, best, mis)


def fit_guidance(
    f: np.ndarray,
    G: np.ndarray,
    k_virt: float,
    mass_c: float = 0.0,
    t_dc: float = 0.0,
    base: BenchModel | None = None,
    starts=None,
) -> BenchFit:
    """Moving mass, force loop (frequency, damping) and delay from one guidance sweep's G_FF bins
    (``starts``: the starting points, by default four loop frequencies from a linear start)."""
    base = base or BenchModel()

    def model_fn(m, ff):
        return g_ff_model(m, ff, k_virt, mass_c, t_dc)

    if starts is None:  # the second-order structure's: mass from the omega^2 term, the phase's lag
        starts = starts_for(SECOND_ORDER, *start_values(f, G, k_virt, mass_c))
    lb = [0.0, 2.0, 0.05, 0.0]
    ub = [1e4, 2000.0, 5.0, 0.1]
    return _fit_params(
        base,
        GUIDANCE_PARAMS,
        f,
        G,
        model_fn,
        k_virt,
        None,
        starts,
        lb,
        ub,
        lambda m, ff: g_ff_jacobian(m, ff, k_virt, mass_c, t_dc),
    )


def fit_feedback(
    f: np.ndarray,
    G: np.ndarray,
    coherence: np.ndarray | None = None,
    base: BenchModel | None = None,
    fixed_guidance: bool = False,
) -> BenchFit:
    """The steering's stiffness and damping (and, unless ``fixed_guidance``, mass, loop and delay)
    from a feedback sweep's G_FB, weighted by the coherence."""
    base = base or BenchModel()
    names = FEEDBACK_PARAMS if fixed_guidance else FEEDBACK_PARAMS + GUIDANCE_PARAMS
    fr = f[int(np.argmax(np.abs(G)))]
    starts = []
    for zeta in (0.1, 0.3, 0.6):
        ks = base.moving_mass * (2 * math.pi * fr) ** 2
        cs = 2 * zeta * math.sqrt(ks * base.moving_mass)
        x = [ks, cs]
        if not fixed_guidance:
            x += [base.moving_mass, base.loop_frequency, base.loop_damping, base.delay]
        starts.append(x)
    lb = [1.0, 0.0] + ([] if fixed_guidance else [1.0, 2.0, 0.05, 0.0])
    ub = [1e9, 1e7] + ([] if fixed_guidance else [1e4, 2000.0, 5.0, 0.1])
    return _fit_params(base, names, f, G, g_fb_model, 1.0, coherence, starts, lb, ub)


def optimum_mass(m: BenchModel, f: np.ndarray, k_virt: float, t_dc: float = 0.0) -> float:
    """The inertia-compensation mass that minimises the stiffness error of the model on bins ``f``."""
    r = minimize_scalar(
        lambda mc: stiffness_error(g_ff_model(m, f, k_virt, mc, t_dc), k_virt),
        bounds=(0.0, 4.0 * m.moving_mass + 100.0),
        method="bounded",
        options={"xatol": 1e-3},
    )
    return float(r.x)


def optimum_delay(m: BenchModel, f: np.ndarray, k_virt: float, mass_c: float) -> float:
    """The delay-compensation time that minimises the phase error of the model with IC ``mass_c``."""
    r = minimize_scalar(
        lambda td: phase_error(g_ff_model(m, f, k_virt, mass_c, td)),
        bounds=(0.0, 0.1),
        method="bounded",
        options={"xatol": 1e-7},
    )
    return float(r.x)
