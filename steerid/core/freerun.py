"""The free-run figure, as MATLAB's ``compare``: a model simulated on an experiment from its start.

Only the initial state is estimated (the position is the logged one; the speed is zero when the
axis starts at rest, else the value that best fits the first stretch); the simulation is never
restarted in windows, so an error in the model's dynamics shows as the drift it causes. The
figures: the fit % of the position and of the speed (100 (1 - |y - y_hat| / |y - mean(y)|), the
speed from the encoder), and, for every segment where the input is held long enough for the
measured speed to settle, the steady speed measured and predicted. A position that ramps over many
revolutions is judged on speed (its position fit % is near 100 for any model that roughly follows
the ramp).

Examples
--------
>>> import numpy as np
>>> fit_pct(np.array([0.0, 1.0, 2.0]), np.array([0.0, 1.0, 2.0]))
100.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from ..models.ext_kernel import simulate_ext_packed
from ..models.params import Model
from .load_data import ExpData, at_rest, per_experiment, step_command
from .plant import ext_params, simulate_model
from .shots import cut, pack
from .signal import fit_percent

RAMP_REVOLUTIONS = 10.0  # a rotary position that ends more than this from its start is judged on speed
SETTLED_SHARE = 1 / 3  # the measured speed is read over this last share of a held segment
SETTLED_DRIFT = 0.03  # ... and counts as settled when its two halves differ by less than this share
START_S = 0.5  # the stretch the initial speed is estimated on
MIN_SEGMENT = 20  # samples of a held segment


def fit_pct(y: np.ndarray, yhat: np.ndarray) -> float:
    """NRMSE fit % (MATLAB ``compare``); -inf-safe: a constant ``y`` gives 100 for an exact ``yhat``."""
    return float(fit_percent(np.asarray(y, float), np.asarray(yhat, float)))


@dataclass(frozen=True)
class SteadySpeed:
    """A held segment of the input and the speed it settles to, measured and predicted."""

    t_from: float
    t_to: float
    measured: float
    predicted: float


@dataclass(frozen=True, eq=False)
class FreeRun:
    """The free-run figure of one experiment.

    Attributes
    ----------
    id, kind : str
        The experiment.
    position_fit_pct, speed_fit_pct : float
        Fit % of the simulated position and speed against the measured ones.
    judged_on : str
        ``speed`` for a position that ramps over many revolutions, else ``position``.
    w0 : float
        The estimated initial speed (a k-step prediction: the measured one).
    steady_speeds : tuple of SteadySpeed
        Every held segment whose measured speed settled.
    t, y, theta, speed, speed_sim : ndarray
        The traces (time, measured and simulated position, measured and simulated speed).
    horizon_s : float or None
        None for the free run; for a k-step prediction (:func:`kstep`) the horizon: the simulation restarted
        from the measured state every ``horizon_s`` seconds.
    s0 : float
        With backlash, where in the slack the run starts (estimated, as the initial speed is; -1 to 1 half-gaps).
    """

    id: str
    kind: str
    position_fit_pct: float
    speed_fit_pct: float
    judged_on: str
    w0: float
    steady_speeds: tuple[SteadySpeed, ...]
    t: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    speed: np.ndarray
    speed_sim: np.ndarray
    horizon_s: float | None = None
    s0: float = 0.0

    @property
    def method(self) -> str:
        """``free run`` or ``k-step`` (MATLAB compare with a prediction horizon)."""
        return "free run" if self.horizon_s is None else "k-step"

    @property
    def figure(self) -> float:
        """The fit % the experiment is judged on."""
        return self.speed_fit_pct if self.judged_on == "speed" else self.position_fit_pct

    def as_dict(self) -> dict:
        """The YAML mapping (docs/cli.md: ``free_run``)."""
        out = {
            "position_fit_pct": self.position_fit_pct,
            "speed_fit_pct": self.speed_fit_pct,
            "judged_on": self.judged_on,
        }
        if self.horizon_s is not None:
            out["horizon_s"] = self.horizon_s
        else:
            out["initial_speed"] = self.w0
        return {
            **out,
            "steady_speeds": [
                {"t_from": s.t_from, "t_to": s.t_to, "measured": s.measured, "predicted": s.predicted}
                for s in self.steady_speeds
            ],
        }


def _initial_speed(model: Model, d: ExpData, effort: bool, quantum: float | None) -> float:
    """The start speed: 0 at rest, else the one that best fits the first START_S of the position."""
    w = d.st.speed
    dt = float(d.t[1] - d.t[0])
    k = int(min(len(d.t), max(MIN_SEGMENT, START_S / dt)))
    rest = at_rest(d, quantum)  # as the fit's shots judge it
    if abs(w[0]) <= rest:
        return 0.0
    t, u, y = d.t[:k], d.u[:k], d.y[:k]

    def sse(w0: float) -> float:
        th = simulate_model(model, effort, t, u, t, float(y[0]), float(w0), session_s=d.session_s)[0]
        return float(np.sum((th - y) ** 2))

    span = max(abs(w[0]), rest)
    res = minimize_scalar(
        sse, bounds=(w[0] - span, w[0] + span), method="bounded", options={"xatol": 1e-6 * span + 1e-12}
    )
    return float(res.x) if res.success and sse(res.x) <= sse(w[0]) else float(w[0])


def held_segments(d: ExpData) -> list[tuple[int, int]]:
    """Index ranges [a, b) where the input is held (a piecewise-constant command)."""
    cuts = d.u_cuts
    if cuts is None:
        cuts = step_command(d.u)[2]
    if cuts is None and np.ptp(d.u) > 0 and np.count_nonzero(np.diff(d.u)) < len(d.u) // MIN_SEGMENT:
        # a noiseless piecewise-constant input (an applied torque logged as set): cut where it changes
        cuts = np.concatenate([[0], np.flatnonzero(np.diff(d.u) != 0) + 1, [len(d.u)]])
    if cuts is None:
        return []
    return [(int(a), int(b)) for a, b in zip(cuts[:-1], cuts[1:]) if b - a >= MIN_SEGMENT]


def steady_speeds(d: ExpData, w_sim: np.ndarray, quantum: float | None) -> tuple[SteadySpeed, ...]:
    """The settled speeds of the held segments, measured (encoder) and predicted."""
    out = []
    dt = float(d.t[1] - d.t[0])
    floor = (quantum or 0.0) / dt
    for a, b in held_segments(d):
        n = max(int((b - a) * SETTLED_SHARE), 4)
        tail = slice(b - n, b)
        half = n // 2
        w = d.st.speed[tail]
        m1, m2 = float(np.mean(w[:half])), float(np.mean(w[half:]))
        mean = float(np.mean(w))
        if abs(m1 - m2) > SETTLED_DRIFT * abs(mean) + 2.0 * floor:
            continue  # still accelerating: not a steady state
        # the measured speed from the position over the tail: the encoder's own average
        measured = float((d.y[b - 1] - d.y[b - n]) / (d.t[b - 1] - d.t[b - n]))
        predicted = float(np.mean(w_sim[tail]))
        out.append(SteadySpeed(float(d.t[b - n]), float(d.t[b - 1]), measured, predicted))
    return tuple(out)


def free_run(model: Model, d: ExpData, effort: bool, quantum: float | None = None) -> FreeRun:
    """The free run of ``model`` on experiment ``d`` (module docstring).

    Parameters
    ----------
    model : Model
        The model (its extensions are simulated).
    d : ExpData
        The experiment on its uniform grid (:func:`steerid.core.load_data.select`).
    effort : bool
        The input is an applied effort (torque or force), not a voltage.
    quantum : float, optional
        One encoder count in the position's units (rad), for what counts as settled.
    """
    w0 = _initial_speed(model, d, effort, quantum)
    s0 = _initial_slack(model, d, effort, w0)
    theta, w = simulate_model(model, effort, d.t, d.u, d.t, float(d.y[0]), w0, s0, d.session_s)
    return _run(d, model, theta, w, w0, quantum, s0=s0)


SLACK_SHARE = 0.25  # the share of a log (at least START_S) its start in the slack is estimated on


def _initial_slack(model: Model, d: ExpData, effort: bool, w0: float) -> float:
    """With backlash, where in the slack the log starts (part of its initial state, as a shot's is in the fits:
    -1 to 1 half-gaps), the one that best fits the first SLACK_SHARE of the position; 0 without backlash."""
    if model.extension("backlash") is None:
        return 0.0
    dt = float(d.t[1] - d.t[0])
    k = int(min(len(d.t), max(MIN_SEGMENT, START_S / dt, SLACK_SHARE * len(d.t))))
    t, u, y = d.t[:k], d.u[:k], d.y[:k]

    def sse(s0: float) -> float:
        th = simulate_model(model, effort, t, u, t, float(y[0]), w0, s0, d.session_s)[0]
        return float(np.sum((th - y) ** 2))

    res = minimize_scalar(sse, bounds=(-1.0, 1.0), method="bounded", options={"xatol": 1e-3})
    return float(res.x) if res.success and sse(res.x) <= sse(0.0) else 0.0


def _run(
    d: ExpData,
    model: Model,
    theta: np.ndarray,
    w: np.ndarray,
    w0: float,
    quantum: float | None,
    horizon_s: float | None = None,
    s0: float = 0.0,
) -> FreeRun:
    return FreeRun(
        d.id,
        d.kind,
        fit_pct(d.y, theta),
        fit_pct(d.st.speed, w),
        judged_signal(d, model.axis == "linear"),
        w0,
        steady_speeds(d, w, quantum),
        d.t,
        d.y,
        theta,
        d.st.speed,
        w,
        horizon_s,
        s0,
    )


def judged_signal(d: ExpData, linear: bool) -> str:
    """``speed`` for a rotary position that ramps over more than RAMP_REVOLUTIONS (a torque or voltage step held:
    any model that roughly follows the ramp fits its position to 100 %), else ``position``."""
    return "speed" if not linear and abs(float(d.y[-1] - d.y[0])) > RAMP_REVOLUTIONS * 2.0 * math.pi else "position"


def kstep(model: Model, d: ExpData, effort: bool, quantum: float | None, horizon_s: float) -> FreeRun:
    """The k-step prediction of ``model`` on ``d`` (MATLAB ``compare`` with a prediction horizon): the simulation
    restarted every ``horizon_s`` seconds from the measured state (the logged position and the encoder's speed;
    a drive's lagged current, a wind-up or the place in the slack run on from the stretch before), where the
    free run is no judge (an unstable equilibrium: noise alone decides where a free run goes).

    Examples
    --------
    >>> from steerid.io.recordings import read_set
    >>> from steerid.io.models import read_model
    >>> from steerid.core.load_data import select
    >>> m = read_model("configs/example-model.yaml")
    >>> d = select(read_set("recordings/example"), m).fitted[0]
    >>> r = kstep(m, d, False, 2 * math.pi / 4096, 0.5)
    >>> r.method, r.horizon_s, r.position_fit_pct > 99
    ('k-step', 0.5, True)
    """
    dt = float(d.t[1] - d.t[0])
    shots = cut(d.id, d.t, d.y, d.u, d.st.speed, max(float(horizon_s), 3.0 * dt), at_rest(d, quantum), 1, d.session_s)
    p = pack(shots)
    E, delay = ext_params(model, effort)
    th, om = simulate_ext_packed(
        p.t_out, p.o_out, p.t_in, p.u_in, p.o_in, p.theta0, p.w0, E, delay, np.zeros(len(p.shots)), p.chain, p.session_s
    )
    theta, w = per_experiment(p, d, th, om)
    return _run(d, model, theta, w, float(p.w0[0]), quantum, float(horizon_s))


def warnings_of(runs) -> list[str]:
    """What a reviewer must hear of the free runs: an experiment below 80 % on the figure it is judged on,
    and one whose model settles more than 10 % off a steady speed the rig ran."""
    out = []
    for r in runs:
        if r.figure < 80:
            out.append(
                f"experiment '{r.id}': free-run {r.judged_on} fit only {r.figure:.1f} % (simulated from its "
                f"start, never restarted); run steerid diagnose"
            )
        off = [
            s for s in r.steady_speeds if abs(s.measured) > 0 and abs(s.predicted - s.measured) > 0.1 * abs(s.measured)
        ]
        if off:
            s = max(off, key=lambda s: abs(s.predicted - s.measured) / abs(s.measured))
            out.append(
                f"experiment '{r.id}': the model settles at {s.predicted:.4g} where the rig ran "
                f"{s.measured:.4g} ({s.t_from:.3g}-{s.t_to:.3g} s; {len(off)} of {len(r.steady_speeds)} "
                f"held segments off by more than 10 %)"
            )
    return out


def summary_figures(runs: list[FreeRun]) -> dict:
    """The medians over experiments (the figure each is judged on, and position and speed)."""
    if not runs:
        return {}
    return {
        "median_fit_pct": float(np.median([r.figure for r in runs])),
        "median_position_fit_pct": float(np.median([r.position_fit_pct for r in runs])),
        "median_speed_fit_pct": float(np.median([r.speed_fit_pct for r in runs])),
    }
