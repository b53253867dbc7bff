"""What every effect provides: its parameters, bounds, data-driven starts and simulation change."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from ..models.layout import X_JL, X_JM


def scale_key(term: str) -> str:
    """Key of a start that multiplies the base model's fitted load term ``term`` (J, b, Tc) by its value."""
    return f"load.{term} scale"


TC_SCALE = scale_key("Tc")  # a key of a start: multiply the base model's fitted Tc by it
INERTIA_SHARE = "inertia_share"  # the driven (encoder) body's share of the total inertia, when it is fitted
SHARE_STARTS = (0.15, 0.4)


@dataclass(frozen=True)
class Context:
    """Facts an effect needs about the rig, the base model and the data (motor-shaft SI)."""

    effort: bool  # effort-driven rig (no voltage, no back-EMF)
    linear: bool  # linear axis: m, N instead of rad, N m
    R: float | None  # motor resistance (voltage rigs)
    kt: float | None
    Jm: float  # motor-side body (0 for an effort rig without motor)
    Tcm: float
    J: float  # totals on the motor shaft
    b: float
    Tc: float
    u_max: float = math.nan  # largest |input| in the data (V, or N m / N)
    w_max: float = math.nan  # largest |speed| in the data
    pos_min: float = math.nan
    pos_max: float = math.nan
    dt: float = math.nan  # logging step
    gear_ratio: float = 1.0  # N: the steering turns theta / N for the motor's theta
    per_rev: int = 0  # the period per revolution that structures the base's residual most (0: unknown)
    session_s: float = math.nan  # the session's length the data span (s from the first experiment's start)

    @property
    def friction_scale(self) -> float:
        """The Coulomb friction the effects' bounds and starts scale with: the model's, unless the base fit left it
        at next to nothing (below 2 % of the largest driving torque: at its bound 0, where every scale would
        vanish with it), then a fifth of that torque (on the torque-step motor Tc came out 1.7e-12 with the
        friction per direction at 0.037 and 0.003 N m: 63 % and 5 % of the largest torque)."""
        tm = self.torque_max
        if not math.isfinite(tm) or self.Tc >= 0.02 * tm:
            return self.Tc
        return 0.2 * tm

    @property
    def torque_max(self) -> float:
        """The largest driving torque the data show (N m or N): the effort, or kt/R times the voltage."""
        if self.effort or self.R is None:
            return self.u_max
        return self.u_max * (self.kt or 0.0) / self.R

    @property
    def two_body(self) -> bool:
        """Can a second body be split off? (needs the motor's own inertia)"""
        return self.Jm > 0 and self.J > self.Jm

    @property
    def split_fitted(self) -> bool:
        """An effort-driven rig without motor constants (so no known two-body split): a two-body effect fits
        the split of the inertia."""
        return self.effort and self.Jm == 0 and self.J > 0

    @property
    def J_load(self) -> float:
        """The steering side's share of the inertia (kg m^2, motor shaft)."""
        return self.J - self.Jm

    @property
    def angle(self) -> str:
        """The unit of a position on this axis (``rad`` or ``m``)."""
        return "m" if self.linear else "rad"


MAX_PARAMETER = 1e9  # no effect parameter of a rig is larger in SI


class Effect:
    """One named extension of the base model.

    Subclasses set ``name``, ``params`` (the docs/model.md names), ``units`` (rotary
    units; linear ones in ``linear_units``), ``description`` and ``applies`` (``"voltage"``,
    ``"effort"`` or both), and implement :meth:`bounds`, :meth:`starts` and :meth:`apply`.
    """

    name: str = ""
    params: tuple[str, ...] = ()
    units: tuple[str, ...] = ()
    linear_units: tuple[str, ...] = ()
    description: str = ""
    applies: tuple[str, ...] = ("voltage", "effort")
    needs_two_body: bool = False
    replaces_tc: bool = False  # its parameters take over the base Coulomb friction
    replaces_b: bool = False  # its parameters take over the base viscous friction
    shot_state: bool = False  # each shot's start in the effect's state (the slack) is fitted
    priority: int = 50  # order of application (two-body layouts first, Stribeck last)
    step_s: float = math.inf  # largest sub-step the fine-step kernel may take with it
    evidence: tuple[str, ...] = ()  # residual structures (residuals.CONDITIONS) it explains
    signed: tuple[str, ...] = ()  # parameters that may be negative (a load's direction, a centre)
    positional: bool = False  # its torque depends on where in the steering range the axis is
    beyond_registry: bool = False  # not a registry candidate: a term diagnose's library search builds (discovered)
    cost_hint: float = 1.0  # a candidate fit's time relative to a constant load's (the search starts the
    #                                 slowest first, so that two threads finish together)

    def check(self, p: Mapping[str, float]) -> str | None:
        """None when ``p`` can be this effect's parameters (from a file), else what is wrong: every
        parameter present, finite, of at most 1e9 in SI, non-negative unless signed, a share in (0, 1)."""
        missing = [k for k in self.params if k not in p]
        if missing:
            return f"missing parameter(s) {', '.join(missing)} (has {', '.join(p) or 'none'})"
        for k, v in p.items():
            if not math.isfinite(v) or abs(v) > MAX_PARAMETER:
                return f"parameter {k}: {v!r} is not a finite number of at most {MAX_PARAMETER:g}"
            if k in self.params and k not in self.signed and v < 0:
                return f"parameter {k}: {v!r} cannot be negative"
        share = p.get(INERTIA_SHARE)
        if share is not None and not 0.0 < share < 1.0:
            return f"parameter {INERTIA_SHARE}: {share!r} must be a share between 0 and 1"
        return None

    def usable(self, ctx: Context) -> str | None:
        """None when the effect can be tried on this rig, else the reason it cannot."""
        drive = "effort" if ctx.effort else "voltage"
        if drive not in self.applies:
            return f"does not apply to a {drive}-driven rig"
        if self.needs_two_body and not ctx.two_body and not ctx.split_fitted:
            return "needs the motor's own inertia (a motor file) to split off the steering"
        return None

    def fitted_params(self, ctx: Context) -> tuple[str, ...]:
        """The parameters fitted on this rig: the documented ones (docs/model.md), and for a two-body effect on an
        effort rig
        without motor constants the driven body's share of the inertia (:data:`INERTIA_SHARE`)."""
        if self.needs_two_body and ctx.split_fitted:
            return self.params + (INERTIA_SHARE,)
        return self.params

    @staticmethod
    def share_bounds(ctx: Context, bounds: dict) -> dict:
        """``bounds`` with the inertia share's, where it is fitted."""
        return {**bounds, INERTIA_SHARE: (0.05, 0.9)} if ctx.split_fitted else bounds

    @staticmethod
    def share_starts(ctx: Context, starts: list[dict]) -> list[dict]:
        """``starts`` crossed with the inertia shares, where the share is fitted."""
        if not ctx.split_fitted:
            return starts
        # a rigid fit of a compliant axis sees mostly the driven body: its J comes out low, its b high
        rigid_bias = ({}, {scale_key("J"): 1.7, scale_key("b"): 0.6})
        return [{**s, INERTIA_SHARE: f, **r} for s in starts for f in SHARE_STARTS for r in rigid_bias]

    @staticmethod
    def split(E: np.ndarray, p: Mapping[str, float]) -> None:
        """Move the fitted share of the inertia to the driven body (an effort rig without motor constants)."""
        if INERTIA_SHARE in p:
            total = E[X_JM] + E[X_JL]
            share = float(p[INERTIA_SHARE])
            E[X_JM], E[X_JL] = share * total, (1.0 - share) * total

    def unit_of(self, ctx: Context) -> tuple[str, ...]:
        """The units of the effect's parameters on this axis."""
        return self.linear_units if ctx.linear and self.linear_units else self.units

    def bounds(self, ctx: Context) -> Mapping[str, tuple[float, float]]:
        """Each parameter's (lower, upper) bound for a fit on this rig."""
        raise NotImplementedError

    def wider_bounds(self, ctx: Context) -> Mapping[str, tuple[float, float]]:
        """Bounds a fit is carried on to where its first answer ends at an upper bound of :meth:`bounds` (a
        physically possible value beyond the usual range; none by default)."""
        return {}

    def starts(self, ctx: Context) -> list[dict[str, float]]:
        """Candidate starting values from the data's scales; the fitter keeps the best. A start may
        hold :data:`TC_SCALE` to start the load's Coulomb friction at that share of the base fit's."""
        raise NotImplementedError

    def refine_starts(self, ctx: Context, best: Mapping[str, float]) -> list[dict[str, float]]:
        """A second stage of starts, tried after ``best``, the best of :meth:`starts` (none by default)."""
        return []

    def held(self, ctx: Context) -> tuple[str, ...]:
        """Parameters held at their start's value in a first fit and released in a second (none by default): a
        parameter whose start is physically exact and whose free fit from a rough start of the others wanders."""
        return ()

    def idim_columns(self, w: np.ndarray, theta: np.ndarray, ctx: Context) -> list[tuple[str, np.ndarray]] | None:
        """Regressors of the effect's torque where it is linear in its parameters: (key, column) pairs whose
        coefficients, fitted with the base's in inverse-dynamics least squares (driving torque = J a + friction +
        sum of coefficient x column, every term on the motor shaft), give its parameters through
        :meth:`from_idim`. None (the default): the effect is not linear in its parameters (a delay, a gap)."""
        return None

    def from_idim(self, c: Mapping[str, float], ctx: Context) -> dict[str, float]:
        """The effect's parameters from its columns' coefficients ``c`` (by key)."""
        raise NotImplementedError

    def idim_variants(self, p: Mapping[str, float], ctx: Context) -> list[dict[str, float]]:
        """Starts made of the inverse-dynamics parameters ``p`` (just ``p`` by default): where that estimate is
        known to be biased, its corrections as further starts."""
        return [dict(p)]

    def apply(self, E: np.ndarray, p: Mapping[str, float], ctx: Context) -> None:
        """Change the fine-step kernel's parameter array ``E`` (steerid.models.ext_kernel)."""
        raise NotImplementedError

    def delay(self, p: Mapping[str, float]) -> float:
        """Dead time this effect adds to the input (s)."""
        return 0.0

    def negligible(self, p: Mapping[str, float], ctx: Context) -> bool:
        """True when the fitted parameters leave the effect switched off (a fit that improves on the
        base with such parameters owes its gain to the load terms, not to the effect)."""
        return False
