"""Two causes the diagnosis could not tell apart: the experiment that makes their predictions differ most.

The diagnosis names a cause and, among its ties, the effects that explained the held-out data about as
well. For each tie, the rival model (the diagnosis's model with the cause replaced by the rival, its
parameters and the load's J, b, Tc refitted to the set by the same output-error fit) and the diagnosed
model are simulated on every candidate (:mod:`.search`: open-loop steps or effort pulses, and on a voltage-driven
rig slow ramps through zero speed, :mod:`.ramps`); their difference, RMS over the
experiment's samples, in units of the residual the diagnosed model leaves on the set, is the
separation a recording of that step would show. ``separation_now`` is the same on the set's own
experiments (both models were fitted there, so it is small). Where no candidate reaches one noise
floor the pair is ``separable: false``: no experiment of this kind tells the two apart, and the
reason is said (for pairs known to be the same torque in a rigid model, why).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..core.load_data import ExpData, make_shots
from ..core.oe import fit_oe
from ..core.plant import LOAD, FreeParameters, context
from ..core.shots import pack
from .fisher import eiv_cov, jacobians, set_terms
from .. import effects
from ..models.params import Extension, LoadParams, Model

SEPARABLE = 1.0  # noise floors: below this no recording of the candidate tells the pair apart
FIT_NFEV = 200
NOUN = {
    "open-loop-step": "open-loop step",
    "effort-log": "effort pulse",
    "loaded-breakaway": "slow ramp through zero speed",
    "closed-loop": "closed-loop move",
}
SAME_TORQUE = {
    frozenset(
        ("constant-load", "asymmetric-friction")
    ): "a constant load L and friction per direction Tc +- L are the same torque in a rigid model, moving "
    "and at rest (while L stays below the friction), so no input separates them"
}


@dataclass(frozen=True, eq=False)
class Pair:
    """A cause and a tie, with what the best candidate would show.

    Attributes
    ----------
    causes : tuple of str
        (the diagnosed cause, its rival).
    separation_now, separation_after : float
        RMS difference of the two models' positions over the set's experiments, and over the best
        candidate, in noise floors.
    separable : bool
    best : int or None
        Index of the candidate chosen (in the list :func:`pairs` was given): the one whose separation_range
        starts highest; None where not separable.
    reason : str
    rival_parameters : dict
        The rival's refitted parameters (its effect's and the load's).
    separation_range : tuple of float
        Where the separation a recording shows is expected (two standard deviations): the diagnosed model's
        own parameters, fitted to a set that could not tell the pair apart, are uncertain, and their error on
        the new step moves the measured separation (:func:`_spread`).
    """

    causes: tuple[str, str]
    separation_now: float
    separation_after: float
    separable: bool
    best: int | None
    reason: str
    rival_parameters: dict
    separation_range: tuple[float, float] = (0.0, 0.0)


def _rival(
    model: Model,
    cause: str,
    rival: str,
    params: dict,
    data: tuple[ExpData, ...],
    quantum: float | None,
    window: float | None = None,
) -> Model:
    """The diagnosed model with ``cause`` replaced by ``rival``, its effect and the load refitted."""
    ext = tuple(e for e in model.extensions if e.name != cause) + (Extension(rival, dict(params)),)
    eff = effects.get(rival)
    load = dict(vars(model.load))
    if eff.replaces_tc:  # its parameters take over the load's Coulomb friction
        load["Tc"] = 0.0
    if eff.replaces_b:
        load["b"] = 0.0
    base = replace(model, extensions=ext, load=LoadParams(**load))
    free_load = effects.load_terms([rival])
    names = [(LOAD, k) for k in free_load] + [(rival, k) for k in params]
    plant = FreeParameters(base, False, names, context(base, False))
    x0 = plant.x_of(base)
    lb = [0.0] * len(free_load) + [-np.inf if k in eff.signed else 0.0 for k in params]
    ub = [np.inf] * len(names)
    oe = fit_oe(plant, pack(make_shots(data, window, quantum)), x0, lb, ub, plant.labels, max_nfev=FIT_NFEV)
    return plant.model(oe.result.x)


def _cause_plant(model: Model, cause: str) -> FreeParameters:
    """The diagnosed model's load terms (those its cause leaves) and its cause's parameters, free."""
    known = cause in effects.registry()
    ext = model.extension(cause) if known else None
    names = [(LOAD, k) for k in effects.load_terms([cause] if known else [])] + (
        [(cause, k) for k in ext.parameters] if ext is not None else []
    )
    return FreeParameters(model, False, names, context(model, False))


def _covariance(
    plant: FreeParameters, data: tuple[ExpData, ...], quantum: float | None, floor: float, window: float | None = None
) -> np.ndarray:
    """The covariance of the diagnosed model's free parameters on the set, as fit-load counts it: white noise at
    ``floor`` plus the restored levels and the rounded starts as errors in variables (:func:`~.fisher.eiv_cov`)."""
    st = set_terms(plant, plant.x_of(plant.base), data, quantum, window)
    return eiv_cov(st.jtj, st.pulls, floor * floor)


def _spread(
    plant: FreeParameters,
    cov: np.ndarray,
    c: ExpData,
    diff: np.ndarray,
    quantum: float | None,
    floor: float,
    window: float | None = None,
) -> float:
    """The standard deviation of the measured separation's square (noise floors^2) on the candidate ``c``.

    A recording y = m* + noise, m* the truth; the diagnosed model c = m* + J d (d its parameters' error, covariance
    ``cov``), the rival r. The measured square, mean((y - r)^2) - mean((y - c)^2), is mean((c - r)^2) (the
    prediction) plus 2 mean((c - r) (m* - c)), whose standard deviation is 2 sqrt(diff' J cov J' diff) / n, over
    floor^2."""
    x = plant.x_of(plant.base)
    _, Jx, _ = jacobians(plant, x, (c,), quantum, window)
    v = Jx.T @ diff
    return 2.0 * float(np.sqrt(max(v @ cov @ v, 0.0))) / (diff.size * floor * floor)


def _positions(
    model: Model, data: tuple[ExpData, ...], quantum: float | None, window: float | None = None
) -> np.ndarray:
    packed = pack(make_shots(data, window, quantum))
    plant = FreeParameters(model, False, [(LOAD, "J")], context(model, False))
    return plant(plant.x_of(model), packed, packed.w0)[0][packed.fitted]


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(a * a))) if a.size else 0.0


def pairs(
    model: Model,
    cause: str,
    ties: dict[str, dict],
    data: tuple[ExpData, ...],
    candidates: list[ExpData],
    quantum: float | None,
    floor: float,
    window: float | None = None,
) -> list[Pair]:
    """A :class:`Pair` for each tie (name -> its fitted effect parameters) of ``cause``; the closed-loop logs and
    moves in diagnose's shooting windows of ``window`` s (None: every shot whole)."""
    out = []
    for rival, params in ties.items():
        other = _rival(model, cause, rival, params, data, quantum, window)
        now = _rms(_positions(model, data, quantum, window) - _positions(other, data, quantum, window)) / floor
        diffs = [
            _positions(model, (c,), quantum, window) - _positions(other, (c,), quantum, window) for c in candidates
        ]
        seps = [_rms(d) / floor for d in diffs]
        k, best, rng = None, 0.0, (0.0, 0.0)
        if seps:
            # each candidate's range (the diagnosed model's own error on it, :func:`_spread`); the step chosen is
            # the one whose range's lower end is highest (the separation a recording shows for sure), the largest
            # predicted where no lower end clears zero
            cp = _cause_plant(model, cause)
            cov = _covariance(cp, data, quantum, floor, window)
            rngs = []
            for c, d, sep in zip(candidates, diffs, seps):
                sd = _spread(cp, cov, c, d, quantum, floor, window) if sep > 0 else 0.0
                rngs.append((float(np.sqrt(max(sep * sep - 2 * sd, 0.0))), float(np.sqrt(sep * sep + 2 * sd))))
            # among the candidates predicted to separate the pair (all, where none is)
            pool = [i for i, sep in enumerate(seps) if sep >= SEPARABLE] or list(range(len(seps)))
            k = max(pool, key=lambda i: (rngs[i][0], seps[i]))
            best, rng = seps[k], rngs[k]
        ok = best >= SEPARABLE

        if ok:
            reason = (
                f"the best candidate ({NOUN.get(candidates[k].kind, candidates[k].kind)}) makes the two differ "
                f"by {best:.3g} noise floors"
            )
            if rng[0] < SEPARABLE:
                reason += (
                    f" (a recording is expected to show {rng[0]:.2g}-{rng[1]:.3g}: the set determines the "
                    f"diagnosed model's own parameters poorly, and their error on the new experiment may hide "
                    f"the difference)"
                )
        else:
            kinds = " or ".join(dict.fromkeys(NOUN.get(c.kind, c.kind) for c in candidates)) or "experiment"
            reason = (
                f"no {kinds} within the drive's limit and the set's travel makes them differ by one "
                f"noise floor (at most {best:.2g})"
            )
            known = SAME_TORQUE.get(frozenset((cause, rival)))
            if known:
                reason += f": {known}"
        free = effects.load_terms([rival])
        rp = {
            **{k: float(v) for k, v in vars(other.load).items() if k in free},
            **{k: float(v) for k, v in other.extension(rival).parameters.items()},
        }
        out.append(Pair((cause, rival), now, best, ok, k if ok else None, reason, rp, rng))
    return out
