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

Every shot also starts from a logged position (an experiment's first sample, every shooting window's), which
the encoder rounded down to its count: the true start lies anywhere within the count, an error of variance
q^2 / 12 that moves the whole shot (g_s = 1 on the shot's samples for a model whose torques do not depend on the
position; the approximation for a spring, gravity or cogging), again a residual that is not white. On weak
effort logs in windows of 0.2-0.6 s the white-noise std was 8-30 times too small against the truth; the starts
are counted the same way as the levels.

An effort log's effort is the fit's input as logged, each sample with the drive's noise (sigma_e, from the
sample-to-sample differences): that noise, integrated by the axis over a window, is a residual correlated
over the window too. Its share is estimated by INPUT_DRAWS seeded draws of the noise, each simulated
(a difference at the noise's own size: Y = theta(u + e) - theta(u)), added as
(1/K) sum dz dz' with dz = (J'J)^-1 J' Y (K = 4 where that share is below 4 % of every parameter's white-noise
variance, a 2 % change of its std, else 16; a Monte Carlo estimate: that share's variance to about
1/sqrt(K / 2) of itself, 35 %, its std to 18 %).
With starts and effort noise counted the errors over the std on six weak effort rigs have an RMS of 0.7-1.3.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy import sparse

from ..core.load_data import ExpData, noise_of
from ..core.oe import OEFit
from ..core.plant import FreeParameters
from ..core.threads import tasks

H_VOLT = 0.01  # central differences of a level (a fine-step model is piecewise smooth)
INPUT_DRAWS = 16  # draws of an effort log's input noise (each one simulation of the set)
FIRST_DRAWS = 4  # ... drawn in batches of this many; after the first, none more where the share is below
NEGLIGIBLE = 0.04  # this fraction of the white-noise variance of every parameter (2 % of its std)


def start_indicator(packed) -> sparse.csr_matrix:
    """The fitted samples (rows) x shots matrix with 1 where a sample belongs to the shot: each shot's start
    position error moves those samples (:func:`level_covariance`)."""
    rows = np.flatnonzero(packed.fitted)
    shot = np.searchsorted(packed.o_out, rows, side="right") - 1
    return sparse.csr_matrix((np.ones(rows.size), (np.arange(rows.size), shot)), shape=(rows.size, len(packed.shots)))


def input_noise_draws(packed, sigmas: dict[str, float], respond, negligible) -> list:
    """``respond(e)`` for seeded draws e of the logged input's noise over ``packed``'s input samples (each shot's
    at its experiment's ``sigmas``, 0 for the others): batches of FIRST_DRAWS side by side (the kernels release
    the GIL), INPUT_DRAWS in all unless ``negligible(responses)`` is true after the first batch."""
    sig = np.concatenate([np.full(len(sh.t_in), sigmas.get(sh.exp, 0.0)) for sh in packed.shots])
    rng = np.random.default_rng(0)
    draws = [sig * rng.standard_normal(sig.size) for _ in range(INPUT_DRAWS)]
    out = list(tasks().map(respond, draws[:FIRST_DRAWS]))
    if not np.all(negligible(out)):
        for b in range(FIRST_DRAWS, INPUT_DRAWS, FIRST_DRAWS):
            out += list(tasks().map(respond, draws[b : b + FIRST_DRAWS]))
    return out


def level_covariance(
    plant: FreeParameters, data: tuple[ExpData, ...], oe: OEFit, quantum: float | None = None
) -> tuple[np.ndarray, float] | None:
    """(the covariance the restored levels' errors and the shots' rounded start positions add to the physical
    parameters, the RSS they are expected to leave) at the output-error answer ``oe``; None when neither applies
    (no restored level, no encoder quantum) or the fit kept no Jacobian."""
    full, packed = oe.full, oe.packed
    if full is None or full.jac is None or full.dof <= 0:
        return None
    restored = [d for d in data if d.u_cuts is not None and d.u_sigma > 0]
    noisy = {d.id: noise_of(d.u) for d in data if d.effort}
    noisy = {k: v for k, v in noisy.items() if v > 0}
    if not restored and not quantum and not noisy:
        return None
    s2 = full.sse / full.dof
    if not s2 > 0:
        return None
    J = full.jac
    C = full.cov / s2  # (J'J)^-1 of every unknown
    x, n = oe.result.x, len(oe.result.x)
    fit = packed.fitted
    cov = np.zeros((n, n))
    v_in = 0.0
    if quantum:  # every shot's start, rounded by the encoder (q^2/12 each)
        var = quantum * quantum / 12.0
        G = start_indicator(packed)
        JG = J.T @ G
        JG = JG.toarray() if sparse.issparse(JG) else np.asarray(JG)
        DZ = C @ JG
        cov += var * DZ[:n] @ DZ[:n].T
        gg = np.asarray(G.sum(axis=0)).ravel()
        v_in += var * float(np.sum(np.maximum(gg - np.sum(JG * DZ, axis=0), 0.0)))
    if noisy:  # an effort log's logged input noise, by seeded draws
        base = oe.theta[fit]  # (the fit's own simulation at x)

        def pull(e):
            g = plant(x, replace(packed, u_in=packed.u_in + e), oe.w0, oe.s0)[0][fit] - base
            if not np.all(np.isfinite(g)):
                return np.zeros(n), 0.0
            Jg = np.asarray(J.T @ g).ravel()
            dz = C @ Jg
            return dz[:n], max(float(g @ g - Jg @ dz), 0.0)

        white = np.diag(C)[:n] * s2
        got = input_noise_draws(
            packed, noisy, pull, lambda rs: np.sum([r[0] ** 2 for r in rs], axis=0) / len(rs) <= NEGLIGIBLE * white
        )
        cov += sum(np.outer(dz, dz) for dz, _ in got) / len(got)
        v_in += sum(v for _, v in got) / len(got)
    for d in restored:
        ks = [k for k, s in enumerate(packed.shots) if s.exp == d.id]
        tol = 1e-6 * float(d.t[1] - d.t[0])
        for a, b in zip(d.u_cuts[:-1], d.u_cuts[1:]):
            idx = (
                np.concatenate(
                    [
                        packed.o_in[k]
                        + np.flatnonzero(
                            (packed.shots[k].t_in >= d.t[a] - tol) & (packed.shots[k].t_in <= d.t[b - 1] + tol)
                        )
                        for k in ks
                    ]
                )
                if ks
                else np.zeros(0, int)
            )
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
            var = d.u_sigma**2 / max(int(b - a), 1)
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
