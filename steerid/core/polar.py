"""Output-error fits of (magnitude, angle) parameter pairs on their Cartesian components.

A pendulum's torque G sin(q - z) is G cos z sin q - G sin z cos q: linear in (G cos z, G sin z), curved in (G, z).
Fitted as (G, z), a pendulum near its extreme that mimics a constant load over the travel a log sees follows a
curved valley (the magnitude and the angle trading for one another) in many small Gauss-Newton steps; fitted on the
Cartesian components the same optimum is a few straight steps away. :func:`fit_polar` runs
:func:`steerid.core.oe.fit_oe` on those components and gives its answer back in the parameters the model carries:
the estimates, their covariance (the delta method, exact for the linearized problem: J_p = J_c dc/dp), the
Jacobian and the bounds, so that leave-out refits (:meth:`~steerid.core.oe.OEFit.without`) and errors in variables
(:func:`steerid.load.levels.with_levels`) see the same problem as for any other fit.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Sequence

import numpy as np
from scipy import sparse

from .oe import OEFit, fit_oe
from .shots import Packed

TINY = 1e-300  # a magnitude of zero: its angle is undetermined (infinite variance)


class _OnComponents:
    """The simulator ``sim`` called with the parameters from their Cartesian components."""

    def __init__(self, sim, pairs: tuple[tuple[int, int], ...]):
        self.sim, self.pairs = sim, pairs
        self.slack = getattr(sim, "slack", False)

    def __call__(self, c, packed: Packed, w0, s0=None):
        return self.sim(from_components(c, self.pairs), packed, w0, s0)


def to_components(x: np.ndarray, pairs: tuple[tuple[int, int], ...]) -> np.ndarray:
    """``x`` with every pair (magnitude m at index i, angle a at index j) as (m cos a, m sin a).

    Examples
    --------
    >>> to_components(np.array([2.0, np.pi / 2]), ((0, 1),)).round(12)
    array([0., 2.])
    """
    c = np.array(x, float)
    for i, j in pairs:
        c[i], c[j] = x[i] * np.cos(x[j]), x[i] * np.sin(x[j])
    return c


def from_components(c: np.ndarray, pairs: tuple[tuple[int, int], ...]) -> np.ndarray:
    """The inverse of :func:`to_components` (the angle in (-pi, pi]).

    Examples
    --------
    >>> from_components(np.array([0.0, 2.0]), ((0, 1),)).round(12)
    array([2.        , 1.57079633])
    """
    x = np.array(c, float)
    for i, j in pairs:
        x[i], x[j] = np.hypot(c[i], c[j]), np.arctan2(c[j], c[i])
    return x


def _d_params(c: np.ndarray, pairs, n: int) -> np.ndarray:
    """dp/dc (n x n) at the components ``c`` (first entries of an unknown vector of ``n``)."""
    A = np.eye(n)
    for i, j in pairs:
        m2 = max(c[i] * c[i] + c[j] * c[j], TINY)
        m = np.sqrt(m2)
        A[i, i], A[i, j] = c[i] / m, c[j] / m
        A[j, i], A[j, j] = -c[j] / m2, c[i] / m2
    return A


def _d_components(x: np.ndarray, pairs, n: int) -> np.ndarray:
    """dc/dp (n x n) at the parameters ``x``."""
    D = np.eye(n)
    for i, j in pairs:
        D[i, i], D[i, j] = np.cos(x[j]), -x[i] * np.sin(x[j])
        D[j, i], D[j, j] = np.sin(x[j]), x[i] * np.cos(x[j])
    return D


def _back(res, pairs, n_phys: int, names: Sequence[str] | None = None):
    """A FitResult on the components (its first ``n_phys`` unknowns) in the parameters."""
    n = res.x.size
    c = res.x
    x = np.concatenate([from_components(c[:n_phys], pairs), c[n_phys:]])
    A = _d_params(c, pairs, n)
    cov = A @ res.cov @ A.T
    for i, j in pairs:  # (a vanishing magnitude: its angle is not determined)
        if np.hypot(c[i], c[j]) < TINY:
            cov[j, :] = cov[:, j] = 0.0
            cov[j, j] = np.inf
    jac = res.jac
    if jac is not None:
        D = _d_components(x, pairs, n)
        jac = jac @ sparse.csr_matrix(D) if sparse.issparse(jac) else np.asarray(jac) @ D
    std = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    return replace(res, x=x, std=std, cov=cov, jac=jac, names=tuple(names) if names is not None else res.names)


def fit_polar(
    sim,
    packed: Packed,
    x0: Sequence[float],
    lb: Sequence[float],
    ub: Sequence[float],
    names: Sequence[str],
    pairs: tuple[tuple[int, int], ...],
    **options,
) -> OEFit:
    """:func:`steerid.core.oe.fit_oe` with every (magnitude, angle) pair of ``pairs`` (indices into the parameters)
    fitted on its Cartesian components, the answer in the parameters.

    A magnitude's bounds must be (0, M): its components are bounded by (-M, M) each (a magnitude up to M sqrt 2 at
    the box's corners); an angle is unbounded (its bounds in ``lb``, ``ub`` are where the answer is reported, and
    they hold (-pi, pi]). ``options`` go to fit_oe. Without pairs it is fit_oe.

    Examples
    --------
    >>> from steerid.core.shots import Shot, pack
    >>> t = np.linspace(0.0, 1.0, 201)
    >>> truth = 0.3 * np.sin(2.0 * t - 0.4)
    >>> def sim(x, packed, w0, s0=None):
    ...     y = x[0] * np.sin(2.0 * packed.t_out - x[1])
    ...     return y, y
    >>> packed = pack([Shot("a", 0, t, truth, t, np.zeros_like(t), 0.0, False)])
    >>> f = fit_polar(sim, packed, [0.1, 2.0], [0.0, -7.0], [1.0, 7.0], ["G", "z"], ((0, 1),))
    >>> np.round(f.result.x, 6)
    array([0.3, 0.4])
    """
    if not pairs:
        return fit_oe(sim, packed, x0, lb, ub, names, **options)
    x0, lb, ub = (np.array(v, float) for v in (x0, lb, ub))
    lb_c, ub_c = lb.copy(), ub.copy()
    for i, j in pairs:
        if lb[i] != 0.0:
            raise ValueError(f"a magnitude fitted on its components is bounded below by 0 ({names[i]}: {lb[i]})")
        lb_c[i] = lb_c[j] = -ub[i]
        ub_c[i] = ub_c[j] = ub[i]
    c0 = np.clip(to_components(x0, pairs), lb_c, ub_c)
    labels = list(names)
    for i, j in pairs:
        labels[i], labels[j] = f"{names[i]} cos {names[j]}", f"{names[i]} sin {names[j]}"
    f = fit_oe(_OnComponents(sim, pairs), packed, c0, lb_c, ub_c, labels, **options)
    n_phys = x0.size
    full = _back(f.full, pairs, n_phys) if f.full is not None else None
    lo, hi = f.bounds
    lo, hi = lo.copy(), hi.copy()
    lo[:n_phys], hi[:n_phys] = lb, ub
    for i, j in pairs:
        lo[j], hi[j] = min(lb[j], -np.pi), max(ub[j], np.pi)
    return replace(f, result=_back(f.result, pairs, n_phys, names), full=full, bounds=(lo, hi))
