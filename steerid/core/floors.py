"""What no model can remove: the floors a verdict is judged against, on the signal it judges.

Two sources, each simulated rather than assumed:

* the sensor: the encoder's count (a position floored to it, and the speed the zero-phase filter derives
  from those counts, smoothing included), or on a linear axis the position's own sample noise;
* the logged input: a simulation is driven by the input as logged, not as applied. Each restored step level
  is perturbed by its standard error, a raw log by its sample noise (:func:`input_noise`), in seeded draws.

:func:`shot_floor` gives the set's floor over a fit's shots (what the held-out error is compared with);
:func:`run_floor` one experiment's floor for its free run or k-step prediction (what its fit % is compared
with). Where the input's share of a free run is a large part of the signal's own spread, noise alone decides
where the free run goes (an unstable equilibrium): :func:`free_run_judges` says so, and the experiment is
judged on a k-step prediction instead (:func:`steerid.core.freerun.kstep`).

Examples
--------
>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> u = np.repeat([0.0, 1.0, -1.0], 400) + rng.normal(0, 0.01, 1200)
>>> round(input_noise(u), 3)
0.01
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .idim import states
from .load_data import CHAIN_WINDOWS, ExpData, make_shots
from .shots import Packed, pack
from .threads import each

SEED = 20261213
DRAWS = 4  # seeded input perturbations per experiment for its free-run floor
SHOT_DRAWS = 3  # ... over a fit's shots (the set's floor; more shots, fewer draws needed)
NO_JUDGE_SHARE = 0.3  # a free run whose input noise alone moves it by this share of the signal's spread is no judge
MAX_ORDER = 4  # input_noise: differences up to this order


def input_noise(u: np.ndarray) -> float:
    """The sample noise of a logged signal: the smallest robust estimate from its differences of order 1 to
    MAX_ORDER (each normalised by the noise gain sqrt(C(2k, k)); a smooth signal's own changes only add to
    an order's estimate, so the smallest is the nearest to the noise alone)."""
    best = math.inf
    x = np.asarray(u, float)
    for k in range(1, MAX_ORDER + 1):
        x = np.diff(x)
        if x.size < 8:
            break
        mad = 1.4826 * float(np.median(np.abs(x - np.median(x))))
        best = min(best, mad / math.sqrt(math.comb(2 * k, k)))
    return 0.0 if not math.isfinite(best) else best


def _sigma(d: ExpData) -> float:
    """The noise of ``d``'s logged input (a voltage's from its restoration, an effort's from its samples)."""
    return d.u_sigma if d.u_sigma > 0 or not d.effort else input_noise(d.u)


def perturbed(d: ExpData, rng: np.random.Generator, sigma: float | None = None) -> np.ndarray:
    """``d``'s input with one draw of its own uncertainty: each restored level by its standard error, a raw log
    by its sample noise."""
    s = _sigma(d) if sigma is None else sigma
    if s <= 0:
        return d.u
    return d.u + _draw(d, rng, s)


def _draw(d: ExpData, rng: np.random.Generator, s: float) -> np.ndarray:
    """One draw of an input error of ``s`` on ``d``: per restored level its standard error (s over the root of
    its length), else per sample (drawn whatever ``s``, so that the stream is the same whatever is noisy)."""
    if d.u_cuts is not None:
        e = np.empty_like(d.u)
        for a, b in zip(d.u_cuts[:-1], d.u_cuts[1:]):
            e[a:b] = rng.normal(0.0, s / math.sqrt(b - a))
        return e
    return rng.normal(0.0, s, d.u.shape)


def sensor(
    t: np.ndarray, theta: np.ndarray, w: np.ndarray, quantum: float | None, noise: float = 0.0
) -> tuple[float, float]:
    """(position, speed) RMS that the sensor alone leaves on a motion ``theta``, ``w``: the encoder's counts
    (floored, read at their centre) or a white noise ``noise``, and the filtered speed derived from them against
    the true speed."""
    if quantum:
        meas = np.floor(theta / quantum) * quantum + 0.5 * quantum
    else:
        meas = theta + np.random.default_rng(SEED).normal(0.0, noise, theta.shape)
    return _rms(meas - theta), _rms(states(t, meas).speed - w)


def position_noise(y: np.ndarray) -> float:
    """A position's white sample noise from its second differences (robust; a linear axis without a count)."""
    d2 = np.diff(y, 2)
    return 1.4826 * float(np.median(np.abs(d2 - np.median(d2)))) / math.sqrt(6.0) if d2.size else 0.0


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(x)))) if x.size else 0.0


@dataclass(frozen=True)
class RunFloor:
    """One experiment's floor for the free run (or k-step prediction) of a model.

    Attributes
    ----------
    position, speed : float
        The error RMS no model can remove on each signal: sensor, input and parameters in quadrature.
    sensor_position, sensor_speed : float
        The sensor's share.
    input_position, input_speed : float
        The logged input's share: the RMS spread of the simulation over the input's perturbations.
    param_position, param_speed : float
        The fitted parameters' share: their covariance through the run's sensitivities (a model is only known to
        its standard errors; over a long free run they move it by more than the sensor does).
    """

    position: float
    speed: float
    sensor_position: float
    sensor_speed: float
    input_position: float
    input_speed: float
    param_position: float = 0.0
    param_speed: float = 0.0

    def of(self, signal: str) -> float:
        """The floor on ``signal`` (``position`` or ``speed``)."""
        return self.speed if signal == "speed" else self.position

    def input_of(self, signal: str) -> float:
        """The input's share on ``signal``."""
        return self.input_speed if signal == "speed" else self.input_position


def run_floor(
    d: ExpData,
    quantum: float | None,
    theta: np.ndarray,
    w: np.ndarray,
    simulate,
    shifted: tuple = (),
    cov: np.ndarray | None = None,
    draws: int = DRAWS,
) -> RunFloor:
    """The floor of experiment ``d`` for a model's run ``theta``, ``w`` (its free run or k-step prediction), where
    ``simulate(model, u, draw)`` runs it again (``model`` None: the same model) on the input ``u`` (``draw``: a draw
    of the input's noise). ``shifted``: (model, step) pairs, the model with one fitted parameter moved by ``step``,
    and ``cov`` those parameters' covariance (in the steps' units): the parameters' share."""
    sp, sw = sensor(d.t, theta, w, quantum, 0.0 if quantum else position_noise(d.y))
    rng = np.random.Generator(np.random.PCG64([SEED, _key(d.id)]))
    sigma = _sigma(d)
    dp, dw = [], []
    if sigma > 0:
        for _ in range(draws):
            th, om = simulate(None, perturbed(d, rng, sigma), True)
            dp.append(np.mean((th - theta) ** 2))
            dw.append(np.mean((om - w) ** 2))
    ip = math.sqrt(float(np.mean(dp))) if dp else 0.0
    iw = math.sqrt(float(np.mean(dw))) if dw else 0.0
    pp = pw = 0.0
    if shifted and cov is not None:
        cols = [simulate(m, d.u, False) for m, _ in shifted]
        h = np.array([s for _, s in shifted])
        Sp = np.column_stack([(c[0] - theta) for c in cols]) / h
        Sw = np.column_stack([(c[1] - w) for c in cols]) / h
        c = np.nan_to_num(np.asarray(cov, float))
        pp = math.sqrt(max(float(np.mean(np.einsum("ij,jk,ik->i", Sp, c, Sp))), 0.0))
        pw = math.sqrt(max(float(np.mean(np.einsum("ij,jk,ik->i", Sw, c, Sw))), 0.0))
    return RunFloor(math.sqrt(sp**2 + ip**2 + pp**2), math.sqrt(sw**2 + iw**2 + pw**2), sp, sw, ip, iw, pp, pw)


def _key(text: str) -> int:
    """A stable integer of an experiment's id (the seed of its draws: the same whatever else is in the set)."""
    return int.from_bytes(text.encode()[:16].ljust(16, b"\0"), "little") % (2**63)


def free_run_judges(floor: RunFloor, d: ExpData, signal: str) -> bool:
    """Whether a free run can judge ``d``: its input's noise alone moves it by less than NO_JUDGE_SHARE of the
    signal's spread (else noise decides where it goes: an unstable equilibrium)."""
    spread = float(np.std(d.st.speed if signal == "speed" else d.y))
    return floor.input_of(signal) < NO_JUDGE_SHARE * spread if spread > 0 else True


@dataclass(frozen=True)
class ShotFloor:
    """The set's floor over a fit's shots (what a held-out error is compared with).

    Attributes
    ----------
    position, speed : float
        Sensor and input shares in quadrature, on each signal.
    sensor_position, sensor_speed : float
        The sensor's share alone.
    """

    position: float
    speed: float
    sensor_position: float
    sensor_speed: float

    def of(self, signal: str) -> float:
        """The floor on ``signal`` (``position`` or ``speed``)."""
        return self.speed if signal == "speed" else self.position


def shot_floor(
    sim,
    x: np.ndarray,
    data: tuple[ExpData, ...],
    packed: Packed,
    window: float | None,
    quantum: float | None,
    effort_noise: bool = False,
    chain: int = CHAIN_WINDOWS,
    speed: bool = True,
) -> ShotFloor:
    """The floor over ``packed`` (the shots of ``data`` cut with ``window``) of the structure ``sim`` at ``x``:
    the encoder's (or the position noise's) share, and what the logged input's own uncertainty does to a
    simulation (SHOT_DRAWS seeded perturbations of the input as measured). ``effort_noise``: an effort log's
    sample noise counts too (else only a voltage's). With ``chain`` 1 (every window from its own speed) each
    perturbed prediction's speeds are fitted, as a held-out prediction's are. ``speed`` False: the speed's sensor
    share is not computed (nan; a set judged on position)."""
    if chain == 1:  # every window's speed fitted, as a held-out prediction fits it (a k-step's restart)
        from .oe import predict

        th0, om0 = predict(sim, packed, x, tol=1e-4)[:2]
    else:
        th0, om0 = sim(x, packed, packed.w0)
    q = quantum / math.sqrt(12.0) if quantum else 0.0
    d2 = np.concatenate([np.diff(d.y, 2) for d in data])
    pos = max(q, 1.4826 * float(np.median(np.abs(d2 - np.median(d2)))) / math.sqrt(6.0))

    def speed_sq(d: ExpData) -> float:
        # (the sensor's share on speed from each experiment's free run: a smooth motion of the model, one filter pass
        # per experiment rather than per window)
        th, om = sim.free_run(x, d)
        return sensor(d.t, th, om, quantum, 0.0 if quantum else pos)[1] ** 2 * len(d.t)

    spd = each(speed_sq, data) if speed else []
    n = sum(len(d.t) for d in data)
    speed = (math.sqrt(sum(spd) / n) if spd else 0.0) if speed else math.nan
    sigmas = {d.id: d.u_sigma if d.u_sigma > 0 or not (effort_noise and d.effort) else _sigma(d) for d in data}
    if not any(v > 0 for v in sigmas.values()):
        return ShotFloor(pos, speed, pos, speed)
    rng = np.random.Generator(np.random.PCG64(SEED))
    packs = []
    for _ in range(SHOT_DRAWS):
        pert = []
        for d in data:  # (every experiment draws, a noiseless one zeros: the same stream whatever is noisy)
            pert.append(replace(d, u=d.u + _draw(d, rng, sigmas[d.id])))
        packs.append(pack(make_shots(tuple(pert), window, quantum, chain)))

    def run(pk: Packed):
        if chain == 1:
            return predict(sim, replace(pk, w0=packed.w0), x, tol=1e-4)[:2]
        return sim(x, pk, packed.w0)

    sq_p, sq_w = [], []
    for th, om in each(run, packs):  # (the draws made in turn above, simulated side by side)
        sq_p.append(float(np.mean(((th - th0)[packed.fitted]) ** 2)))
        sq_w.append(float(np.mean(((om - om0)[packed.fitted]) ** 2)))
    return ShotFloor(math.sqrt(pos**2 + float(np.mean(sq_p))), math.sqrt(speed**2 + float(np.mean(sq_w))), pos, speed)
