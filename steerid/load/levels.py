"""What the restored step levels' errors add to the load's standard errors (errors in variables).

An open-loop-step log is a piecewise-constant command measured with noise; the fit simulates the
command restored to its held levels (:func:`steerid.core.load_data.step_command`: each level the mean of
its n logged samples), so each level is known to sigma_u / sqrt(n) only, sigma_u the logged voltage's noise.
A level's error moves the simulated position by g_l = dtheta/du_l times it, from the level's start to
the end of the experiment: a residual that is not white (a few numbers per experiment, not one per
sample) and that a fit which takes the levels as exact reads as information it does not have. On a short
set the parameters' error from the levels is 10-100 times the white-noise standard error.

The fit's linearised answer moves by dz_l = -(J'J)^-1 J' g_l per unit of level error (J the output-error
problem's Jacobian of every unknown, nuisance initial speeds included), so the levels add
sum_l (sigma_u^2 / n_l) dz_l dz_l' to the covariance; the white part is s_y^2 (J'J)^-1 with s_y^2 the
residual variance the levels do not explain, E[RSS] = s_y^2 dof + sum_l (sigma_u^2 / n_l) |(I - H) g_l|^2
(at least the encoder's rounding q^2 / 12).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..core.load_data import ExpData
from ..core.oe import OEFit
from ..core.plant import FreeParameters

H_VOLT = 0.01          # central differences of a level (a fine-step model is piecewise smooth)


def level_covariance(plant: FreeParameters, data: tuple[ExpData, ...], oe: OEFit) -> tuple[np.ndarray, float] | None:
    """(the covariance the restored levels' errors add to the physical parameters, the RSS they are expected
    to leave) at the output-error answer ``oe``; None when no experiment was restored to its levels or the
    fit kept no Jacobian."""
    full, packed = oe.full, oe.packed
    if full is None or full.jac is None or full.dof <= 0:
        return None
    restored = [d for d in data if d.u_cuts is not None and d.u_sigma > 0]
    if not restored:
        return None
    s2 = full.sse / full.dof
    if not s2 > 0:
        return None
    J = full.jac
    C = full.cov / s2                              # (J'J)^-1 of every unknown
    x, n = oe.result.x, len(oe.result.x)
    fit = packed.fitted
    cov = np.zeros((n, n))
    v_in = 0.0
    for d in restored:
        ks = [k for k, s in enumerate(packed.shots) if s.exp == d.id]
        tol = 1e-6 * float(d.t[1] - d.t[0])
        for a, b in zip(d.u_cuts[:-1], d.u_cuts[1:]):
            idx = np.concatenate([packed.o_in[k] + np.flatnonzero((packed.shots[k].t_in >= d.t[a] - tol)
                                                                   & (packed.shots[k].t_in <= d.t[b - 1] + tol))
                                  for k in ks]) if ks else np.zeros(0, int)
            if idx.size == 0:
                continue
            sims = []
            for sgn in (1.0, -1.0):
                u_in = packed.u_in.copy()
                u_in[idx] += sgn * H_VOLT
                sims.append(plant(x, replace(packed, u_in=u_in), oe.w0, oe.s0)[0][fit])
            g = (sims[0] - sims[1]) / (2 * H_VOLT)
            if not np.all(np.isfinite(g)):
                continue
            Jg = np.asarray(J.T @ g).ravel()
            dz = C @ Jg
            var = d.u_sigma ** 2 / max(int(b - a), 1)
            cov += var * np.outer(dz[:n], dz[:n])
            v_in += var * max(float(g @ g - Jg @ dz), 0.0)
    return cov, v_in


def with_levels(res, eiv: tuple[np.ndarray, float] | None, quantum: float | None):
    """``res`` (the fit's FitResult of the physical parameters) with the levels' covariance added and the white
    part's variance reduced to what the levels leave unexplained."""
    if eiv is None:
        return res
    cov_l, v_in = eiv
    dof = max(res.dof, 1)
    s2 = res.sse / dof
    floor = quantum * quantum / 12.0 if quantum else 0.0
    sy2 = max((res.sse - v_in) / dof, floor, 1e-300)
    cov = res.cov * (sy2 / s2) + cov_l
    return replace(res, cov=cov, std=np.sqrt(np.clip(np.diag(cov), 0.0, None)))
