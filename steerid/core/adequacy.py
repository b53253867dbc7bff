"""The one adequacy rule fit-load, diagnose, compare and batch judge a model by (docs/model.md).

A model is **adequate** on a set when

1. its held-out error (where something was held out) is within UNEXPLAINED_NOISE floors: the larger of the
   sensor's floor and the replicates' repeatability (:mod:`.floors`, :mod:`.repeat`), both on the signal the
   verdict judges: speed where the steps' positions ramp over many revolutions, position otherwise; and
2. no experiment's free-run figure (MATLAB ``compare``: simulated from its start, never restarted) is below
   what the rig allows it: what its replicates reach against one another (their error, 100 - fit %, taken as a
   floor: UNEXPLAINED_NOISE of it, as for the held-out error), or, without replicates, the fit % its own floor
   leaves (FREE_RUN_FLOORS floors of its signal's spread; the floor: sensor, logged input, and the fitted and
   measured parameters' uncertainty through the run). Where noise alone decides
   where a free run goes (an unstable equilibrium, :func:`.floors.free_run_judges`), the experiment is judged
   on a k-step prediction instead (:func:`.freerun.kstep`), its horizon the longest of a ladder over which the
   input's noise leaves the figure to the model.

The rule is one function, :func:`assess`; its answer (:class:`Adequacy`) writes the keys scripts read
(``adequate``, ``remaining``, ``judged_on``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..models.params import Model
from .floors import DRAWS, NO_JUDGE_SHARE, SEED, RunFloor, free_run_judges, position_noise, run_floor
from .freerun import FreeRun, free_run, judged_signal, kstep
from .load_data import ExpData
from .plant import FreeParameters, simulate_model
from .shots import Packed
from .threads import each

UNEXPLAINED_NOISE = 3.0  # an error above this many floors is not noise
# an experiment's free run against its own floor: four of them (a whole log compounds its parameters' 1-sigma
# errors, and a set judges every one of its experiments: three left the example's own closed-loop log 0.0006
# points of fit % short with a right model)
FREE_RUN_FLOORS = 4.0
KSTEP_SHARE = NO_JUDGE_SHARE / 10  # a k-step horizon is kept where the input's noise moves it by less than this share
KSTEP_LADDER_S = (1.0, 0.5, 0.25, 0.1, 0.05)  # the horizons tried, longest first (and 20 samples at the end)


@dataclass(frozen=True)
class Reach:
    """One experiment's figure against what the rig allows it.

    Attributes
    ----------
    id : str
        The experiment.
    method : str
        ``free run`` or ``k-step``.
    signal : str
        ``position`` or ``speed``: the signal the figure is on.
    figure : float
        The model's fit % (NRMSE, MATLAB ``compare``).
    reach : float
        The fit % the rig allows: the lower of what the floor leaves and what its replicates reach.
    basis : str
        ``replicates`` or ``noise floor``: where ``reach`` comes from.
    horizon_s : float or None
        The k-step horizon.
    """

    id: str
    method: str
    signal: str
    figure: float
    reach: float
    basis: str
    horizon_s: float | None = None

    @property
    def ok(self) -> bool:
        """The figure reaches what the rig allows."""
        return bool(self.figure >= self.reach)

    def as_dict(self) -> dict:
        """The YAML mapping."""
        out = {
            "id": self.id,
            "method": self.method,
            "signal": self.signal,
            "fit_pct": self.figure,
            "reach_pct": self.reach,
            "reach_from": self.basis,
            "ok": self.ok,
        }
        if self.horizon_s is not None:
            out["horizon_s"] = self.horizon_s
        return out


@dataclass(frozen=True)
class Adequacy:
    """Whether a model is adequate on a set, and what is left (:func:`assess`).

    Attributes
    ----------
    adequate : bool
        Held-out error within the floor and every experiment at its reach.
    signal : str
        The signal the held-out error and the floor are on (``position`` or ``speed``).
    unit : str
        Its unit (``rad``, ``m``, ``rad/s``, ``m/s``).
    floor : float
        The floor judged against: the larger of the two below.
    floor_kind : str
        ``sensor noise`` or ``repeatability``.
    sensor_floor : float
        What the sensor and the logged input leave, on ``signal``.
    repeatability_floor : float
        What the replicates allow (0 without replicates).
    heldout : float or None
        The model's held-out error on ``signal`` (None where nothing was held out: compare).
    signal_range : float
        The signal's range over the experiments judged.
    reaches : tuple of Reach
        Every experiment's figure against its reach.
    """

    adequate: bool
    signal: str
    unit: str
    floor: float
    floor_kind: str
    sensor_floor: float
    repeatability_floor: float
    heldout: float | None
    signal_range: float
    reaches: tuple[Reach, ...]

    @property
    def failing(self) -> tuple[Reach, ...]:
        """The experiments whose figure is below their reach."""
        return tuple(r for r in self.reaches if not r.ok)

    @property
    def method(self) -> str:
        """``free run``, ``k-step`` or ``free run and k-step``: what judged the experiments."""
        kinds = {r.method for r in self.reaches}
        return " and ".join(k for k in ("free run", "k-step") if k in kinds) or "free run"

    @property
    def remaining(self) -> float:
        """The error left on ``signal``: the held-out error, or (nothing held out) the free runs' RMS."""
        return self.heldout if self.heldout is not None else math.nan

    @property
    def floors(self) -> float:
        """The error left in floors."""
        return self.remaining / self.floor if self.floor > 0 else math.inf

    @property
    def share(self) -> float:
        """The error left as a share of the signal's range."""
        return self.remaining / self.signal_range if self.signal_range > 0 else math.nan

    def as_dict(self) -> dict:
        """``adequate``, ``remaining`` and ``judged_on`` as the documents write them (docs/cli.md)."""
        horizons = sorted({r.horizon_s for r in self.reaches if r.horizon_s is not None})
        return {
            "adequate": self.adequate,
            "remaining": {
                "value": self.remaining,
                "unit": self.unit,
                "share_of_range": self.share,
                "floors": self.floors,
                "signal": self.signal,
                "measure": f"held-out {self.signal} RMS" if self.heldout is not None else "not held out",
            },
            "judged_on": {
                "signal": self.signal,
                "floor": self.floor_kind,
                "floor_value": self.floor,
                "sensor_floor": self.sensor_floor,
                "repeatability_floor": self.repeatability_floor,
                "method": self.method,
                **({"horizon_s": horizons} if horizons else {}),
                "rule": f"held-out error within {UNEXPLAINED_NOISE:g} floors and every experiment's "
                "free-run (or k-step) fit at least what its replicates reach, or what its floor "
                "leaves",
                "experiments": [r.as_dict() for r in self.reaches],
            },
        }

    def text(self) -> str:
        """The remainder in words: in the signal's units, as a share of its range and in floors."""
        if self.heldout is None:
            return ""
        return (
            f"{self.signal} {self.remaining:.3g} {self.unit} held out ({100 * self.share:.2g} % of its "
            f"range, {self.floors:.3g} {self.floor_kind} floors of {self.floor:.2g})"
        )

    def line(self) -> str:
        """One line: adequate or not, against which floor, on which signal, judged how."""
        held = (
            self.text()
            if self.heldout is not None
            else f"nothing held out ({self.floor_kind} floor {self.floor:.2g} {self.unit})"
        )
        return f"{'adequate' if self.adequate else 'not adequate'}: {held}; {self.runs_text()}"

    def runs_text(self) -> str:
        """Every experiment at its reach, or the ones below it."""
        return (
            f"every experiment's {self.method} at what the rig allows" if not self.failing else self.failing_text()[2:]
        )

    def failing_text(self, top: int = 3) -> str:
        """The experiments below their reach, the worst first."""
        bad = sorted(self.failing, key=lambda r: r.figure - r.reach)
        if not bad:
            return ""
        return (
            "; below what the rig allows: "
            + ", ".join(
                f"{r.id} {r.method} {r.signal} {r.figure:.1f} % (reach {r.reach:.1f} %, {r.basis})" for r in bad[:top]
            )
            + (f" and {len(bad) - top} more" if len(bad) > top else "")
        )


def unit_of(signal: str, linear: bool) -> str:
    """The unit of ``signal`` on an axis."""
    base = "m" if linear else "rad"
    return f"{base}/s" if signal == "speed" else base


def set_signal(runs) -> str:
    """The signal a set is judged on: speed where most of its samples are in experiments judged on speed."""
    n_speed = sum(len(r.t) for r in runs if r.judged_on == "speed")
    return "speed" if n_speed > sum(len(r.t) for r in runs) / 2 else "position"


def signal_of(data: tuple[ExpData, ...], linear: bool) -> str:
    """The signal a set of experiments is judged on, from the data alone (:func:`set_signal`)."""
    n_speed = sum(len(d.t) for d in data if judged_signal(d, linear) == "speed")
    return "speed" if n_speed > sum(len(d.t) for d in data) / 2 else "position"


def runs_like(
    model: Model, data: tuple[ExpData, ...], effort: bool, quantum: float | None, like: tuple[FreeRun, ...]
) -> tuple[FreeRun, ...]:
    """``model``'s run on each experiment as ``like`` judged it: the free run, or the k-step prediction of the same
    horizon (a model before beside the model after)."""
    return tuple(
        free_run(model, d, effort, quantum) if r.horizon_s is None else kstep(model, d, effort, quantum, r.horizon_s)
        for d, r in zip(data, like)
    )


@dataclass(frozen=True)
class Fitted:
    """A fitted model's free parameters and their covariance: the share of a run's floor that the parameters'
    uncertainty leaves (:func:`steerid.core.floors.run_floor`).

    Attributes
    ----------
    model_of : callable
        x -> the Model with the free parameters at ``x``.
    x : ndarray
        The fitted values.
    cov : ndarray
        Their covariance (from the data the model was fitted to).
    held : tuple of (Model, float)
        Models with one held constant (a motor constant fit-motor measured) moved by its standard error, and that
        error: independent of the fitted ones and of one another.
    """

    model_of: Callable[[np.ndarray], Model]
    x: np.ndarray
    cov: np.ndarray
    held: tuple[tuple[Model, float], ...] = ()

    def _free(self) -> list[int]:
        return [i for i, v in enumerate(np.diag(self.cov)) if math.isfinite(v) and v > 0]

    def shifted(self) -> tuple[tuple[Model, float], ...]:
        """(the model with one parameter moved by its standard error, that step), for every parameter with one."""
        out = []
        for k in self._free():
            x = np.array(self.x, float)
            sd = math.sqrt(float(self.cov[k, k]))
            x[k] += sd
            out.append((self.model_of(x), sd))
        return tuple(out) + tuple(self.held)

    def cov_of(self) -> np.ndarray:
        """The covariance of the parameters :meth:`shifted` moves, in its order."""
        k = self._free()
        c = np.zeros((len(k) + len(self.held),) * 2)
        c[: len(k), : len(k)] = np.asarray(self.cov, float)[np.ix_(k, k)]
        for i, (_, sd) in enumerate(self.held):
            c[len(k) + i, len(k) + i] = sd * sd
        return c


def motor_sensitivity(
    plant: FreeParameters, packed: Packed, x: np.ndarray, w0: np.ndarray, motor_std: dict
) -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """(the motor constants with a standard error in ``motor_std``, S = -J_x^+ J_motor: how the fit of ``plant``'s
    free parameters at ``x`` follows each of them, their variances): the covariance they add to the fitted ones is
    S diag(var) S'."""
    from dataclasses import replace

    m = plant.base.motor
    if m is None or not motor_std:
        return (), np.zeros((len(x), 0)), np.zeros(0)

    def resid(pl: FreeParameters, xx) -> np.ndarray:
        return pl(xx, packed, w0)[0][packed.fitted]

    r0 = resid(plant, x)
    hx = np.maximum(np.abs(x), 1e-12) * 1e-6
    eye = np.eye(len(x))
    Jx = np.column_stack([(resid(plant, x + hx[i] * eye[i]) - r0) / hx[i] for i in range(len(x))])
    keys, cols, var = [], [], []
    for k in ("kt", "kg", "Jm", "b", "Tcf"):
        sd = motor_std.get(k)
        if not sd or not math.isfinite(sd):
            continue
        h = max(abs(getattr(m, k)), 1e-12) * 1e-6
        m2 = replace(m, **{k: getattr(m, k) + h})
        # (the context follows the motor: a current limit's torque is kt times the limit)
        pl = FreeParameters(
            replace(plant.base, motor=m2),
            plant.effort,
            plant.names,
            replace(plant.ctx, kt=m2.kt, R=m2.R, Jm=m2.Jm, Tcm=m2.Tcf),
        )
        cols.append((resid(pl, x) - r0) / h)
        var.append(sd * sd)
        keys.append(k)
    if not cols:
        return (), np.zeros((len(x), 0)), np.zeros(0)
    S = -np.linalg.lstsq(Jx, np.column_stack(cols), rcond=None)[0]
    return tuple(keys), S, np.array(var)


def held_motor_models(
    plant: FreeParameters, x: np.ndarray, keys, S: np.ndarray, var: np.ndarray
) -> tuple[tuple[Model, float], ...]:
    """Each motor constant moved by its standard error with the fitted parameters moved as the fit follows it (S):
    the free runs' share of the motor's uncertainty (:attr:`Fitted.held`)."""
    from dataclasses import replace

    out = []
    m = plant.base.motor
    for i, k in enumerate(keys):
        sd = math.sqrt(float(var[i]))
        out.append((replace(plant.model(x + S[:, i] * sd), motor=replace(m, **{k: getattr(m, k) + sd})), sd))
    return tuple(out)


def _judge(
    model: Model,
    d: ExpData,
    effort: bool,
    quantum: float | None,
    h: float | None,
    run: FreeRun | None,
    fitted: Fitted | None,
    shifted,
    draws: int = DRAWS,
) -> tuple[FreeRun, RunFloor]:
    """One experiment's run (the free run from its start, or the k-step prediction of horizon ``h``) and floor."""
    from dataclasses import replace

    if h is None:
        run = run if run is not None else free_run(model, d, effort, quantum)

        def simulate(m, u, draw):
            return simulate_model(m or model, effort, d.t, u, d.t, float(d.y[0]), run.w0, run.s0, d.session_s)
    else:
        run = kstep(model, d, effort, quantum, h)

        def simulate(m, u, draw):
            r = kstep(m or model, replace(d, u=u) if u is not d.u else d, effort, quantum, h)
            return r.theta, r.speed_sim

    cov = fitted.cov_of() if fitted is not None else None
    fl = run_floor(d, quantum, run.theta, run.speed_sim, simulate, shifted, cov, draws)
    return run, fl if h is None else _with_restarts(fl, model, d, effort, quantum, h)


def _with_restarts(fl: RunFloor, model: Model, d: ExpData, effort: bool, quantum: float | None, h: float) -> RunFloor:
    """``fl`` with a k-step prediction's restart share: in the model's own free run, the k-step restarted from what
    the sensor would read (the counts, the filtered speed: its bias at every transition) against the k-step
    restarted from the true state."""
    from dataclasses import replace
    from .idim import states

    free = free_run(model, d, effort, quantum)
    if quantum:
        meas = np.floor(free.theta / quantum) * quantum + 0.5 * quantum
    else:
        meas = free.theta + np.random.default_rng(SEED).normal(0.0, position_noise(d.y), free.theta.shape)
    true_st = replace(d.st, theta=free.theta, speed=free.speed_sim)
    ideal = kstep(model, replace(d, y=free.theta, st=true_st), effort, quantum, h)
    read = kstep(model, replace(d, y=meas, st=states(d.t, meas)), effort, quantum, h)
    rp = float(np.sqrt(np.mean((read.theta - ideal.theta) ** 2)))
    rw = float(np.sqrt(np.mean((read.speed_sim - ideal.speed_sim) ** 2)))
    return replace(fl, position=math.hypot(fl.position, rp), speed=math.hypot(fl.speed, rw))


def _horizon(model: Model, d: ExpData, effort: bool, quantum: float | None, signal: str, fitted, shifted):
    """The longest horizon of the ladder whose k-step prediction the input's noise moves by less than
    KSTEP_SHARE of the signal's spread; (its run, its floor)."""
    dt = float(d.t[1] - d.t[0])
    ladder = [h for h in KSTEP_LADDER_S if h < 0.25 * float(d.t[-1] - d.t[0])] + [20 * dt]
    spread = float(np.std(d.st.speed if signal == "speed" else d.y))
    best = None
    for h in ladder:
        best = _judge(model, d, effort, quantum, h, None, None, ())
        if best[1].input_of(signal) < KSTEP_SHARE * spread:
            break
    return _judge(model, d, effort, quantum, best[0].horizon_s, None, fitted, shifted) if fitted else best


def unstable_horizon(
    model: Model, data: tuple[ExpData, ...], effort: bool, quantum: float | None, draws: int = DRAWS
) -> float | None:
    """The k-step horizon of ``model`` where its free run is no judge on an experiment of ``data`` (noise alone
    decides where it goes: an unstable equilibrium); the shortest of them. None where the free run judges all.
    ``draws``: of the input's noise, for the free run's floor."""

    def one(d: ExpData) -> float | None:
        run, fl = _judge(model, d, effort, quantum, None, None, None, (), draws)
        if free_run_judges(fl, d, run.judged_on):
            return None
        return _horizon(model, d, effort, quantum, run.judged_on, None, ())[0].horizon_s

    hs = [h for h in each(one, data) if h is not None]
    return min(hs) if hs else None


def judged_runs(
    model: Model,
    data: tuple[ExpData, ...],
    effort: bool,
    quantum: float | None,
    horizon_s: float | None = None,
    runs: tuple[FreeRun, ...] | None = None,
    like: tuple[FreeRun, ...] | None = None,
    fitted: Fitted | None = None,
) -> tuple[tuple[FreeRun, ...], tuple[RunFloor, ...]]:
    """Each experiment's judging run of ``model`` and its floor: the free run (``runs`` where they are computed
    already), or a k-step prediction where ``horizon_s`` asks for one or the free run is no judge; ``like``: judge
    each experiment as these runs were (the same method and horizon: a model before beside the model after);
    ``fitted``: the model's free parameters and covariance, whose share the floors include."""
    shifted = fitted.shifted() if fitted is not None else ()

    def one(i: int):
        d = data[i]
        h = horizon_s if like is None else like[i].horizon_s
        run, fl = _judge(
            model, d, effort, quantum, h, runs[i] if runs is not None and h is None else None, fitted, shifted
        )
        if like is None and horizon_s is None and not free_run_judges(fl, d, run.judged_on):
            run, fl = _horizon(model, d, effort, quantum, run.judged_on, fitted, shifted)
        return run, fl

    judged = each(one, range(len(data)))  # (each experiment's draws seeded by its id: the same in any order)
    return tuple(r for r, _ in judged), tuple(f for _, f in judged)


def assess(
    runs: tuple[FreeRun, ...],
    floors: tuple[RunFloor, ...],
    signal: str,
    linear: bool,
    sensor_floor: float,
    repeatability_floor: float = 0.0,
    heldout: float | None = None,
    replicate_reach: dict[str, float] | None = None,
) -> Adequacy:
    """The adequacy of a model from its judging runs and their floors (:func:`judged_runs`), the set's floors on
    ``signal`` and its held-out error there (None: nothing held out); ``replicate_reach``: per experiment the fit %
    its replicates reach (:func:`steerid.core.repeat.reaches`)."""
    reaches = []
    for r, fl in zip(runs, floors):
        y = r.speed if r.judged_on == "speed" else r.y
        spread = float(np.sqrt(np.mean((y - np.mean(y)) ** 2)))
        noise = 100.0 * (1.0 - FREE_RUN_FLOORS * fl.of(r.judged_on) / spread) if spread > 0 else -math.inf
        rep = (replicate_reach or {}).get(r.id)
        if rep is not None:  # what the replicates leave of the signal, as a floor: UNEXPLAINED_NOISE of it
            rep = 100.0 - UNEXPLAINED_NOISE * (100.0 - rep)
        reach, basis = (rep, "replicates") if rep is not None and rep < noise else (noise, "noise floor")
        reaches.append(Reach(r.id, r.method, r.judged_on, float(r.figure), float(reach), basis, r.horizon_s))
    floor = max(sensor_floor, repeatability_floor)
    kind = "repeatability" if repeatability_floor > sensor_floor else "sensor noise"
    sig = np.concatenate([r.speed if signal == "speed" else r.y for r in runs]) if runs else np.zeros(1)
    within = heldout is None or heldout <= UNEXPLAINED_NOISE * floor
    return Adequacy(
        bool(within and all(x.ok for x in reaches)),
        signal,
        unit_of(signal, linear),
        floor,
        kind,
        sensor_floor,
        repeatability_floor,
        heldout,
        float(np.ptp(sig)),
        tuple(reaches),
    )
