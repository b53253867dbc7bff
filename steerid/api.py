"""The Python face of steerid: the pipeline's steps as functions, the same code the commands run.

Each step takes recording sets and models as objects or as paths and returns a :class:`Result`:
``.summary()`` (what the command prints), ``.to_dict()`` (the YAML document the command writes),
``.to_yaml(path)``, ``.plot()`` (the command's ``--report`` figures, open), ``.save(folder)`` (them, written)
and ``.model`` (the
model it hands on: a motor fit is directly usable as ``fit_load(..., motor=fit)``, a load fit or
a diagnosis as ``diagnose(..., fit)`` or ``tune_pid(fit)``). The hand-off goes through the YAML
document exactly as on disk, so a notebook and the command line give the same numbers.

Examples
--------
>>> import steerid
>>> rset = steerid.read_set("recordings/example")
>>> motor = steerid.fit_motor(rset)
>>> load = steerid.fit_load(rset, motor=motor)
>>> round(load.to_dict()["load"]["J"]["value"], 3)
0.05
"""

from __future__ import annotations

import functools
import math
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Mapping

from .core.recording import RecordingSet
from .errors import InputError, SteeridWarning
from .io.models import motor_std, read_model
from .io.recordings import read_set as _read
from .io.recordings import recording_set
from .result import Result
from .core.threads import one_blas_thread
from .models.params import Model
from .bench.command import SPEC as BENCH_STEP
from .compare.command import SPEC as COMPARE_STEP
from .diagnosis.command import SPEC as DIAGNOSE_STEP
from .nextexp.command import SPEC as NEXT_STEP

if TYPE_CHECKING:  # (the steps' own result classes, for the annotations only: they load on a step's first call)
    from .bench.calibrate import BenchResult
    from .compare.run import Comparison
    from .diagnosis.result import Diagnosis
    from .load.fit import LoadFit
    from .motor.fit import MotorFit
    from .nextexp.motor import MotorPlan
    from .nextexp.search import NextPlan
    from .tune.search import Tuning


def _warns(step):
    """The step on one BLAS thread (:func:`~steerid.core.threads.one_blas_thread`), its warnings also issued as
    :class:`~steerid.errors.SteeridWarning` (a notebook shows them; the command line prints them as its
    "steerid: warning:" lines instead)."""

    @functools.wraps(step)
    def run(*args, **kwargs):
        with one_blas_thread():
            res = step(*args, **kwargs)
        for w in res.warnings:
            warnings.warn(f"steerid {res.step}: {w}", SteeridWarning, stacklevel=2)
        return res

    return run


def read_set(path: str | Path) -> RecordingSet:
    """The recording set at ``path`` (its folder or manifest.yaml), checked under the format.

    Parameters
    ----------
    path : str or Path
        The set's folder, or its manifest.yaml.

    Returns
    -------
    RecordingSet
        Every experiment converted to SI, as the commands read it.

    Raises
    ------
    InputError
        Anything the format forbids, naming manifest, experiment, file and key or column.

    Examples
    --------
    >>> rset = read_set("recordings/example")
    >>> len(rset.recordings), sorted(rset.kinds())[:3]
    (35, ['breakaway', 'closed-loop', 'generator'])
    """
    rs = _read(path)
    for w in rs.warnings:
        warnings.warn(f"steerid read_set: {w}", SteeridWarning, stacklevel=2)
    return rs


def load_model(path: str | Path) -> Model:
    """The model in a model.yaml, motor.yaml or diagnosis.yaml (its extended model).

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    Model

    Examples
    --------
    >>> m = load_model("configs/example-model.yaml")
    >>> m.gear_ratio, round(m.motor.kt, 3), round(m.load.J, 3)
    (5.0, 0.06, 0.05)
    """
    return read_model(path)


def _set(rset) -> RecordingSet:
    if isinstance(rset, RecordingSet):
        return rset
    if isinstance(rset, (str, Path)):
        return _read(rset)
    raise InputError(f"rset: a RecordingSet or the path of one expected, not {type(rset).__name__}")


def _name(model) -> str:
    """How a model argument is named in the YAML's header line."""
    return str(model) if isinstance(model, (str, Path)) else "<model>"


def _model(model, what: str = "model") -> tuple[Model, dict | None]:
    """(model, motor std) from a Result, a Model or a path."""
    if isinstance(model, Result):
        doc = model.as_read()
        return model.model, motor_std(doc)
    if isinstance(model, Model):
        return model, None
    if isinstance(model, (str, Path)):
        return read_model(model, with_std=True)
    raise InputError(f"{what}: a Result, a Model or the path of a model file expected, not {type(model).__name__}")


@_warns
def fit_motor(rset) -> Result[MotorFit]:
    """The motor constants from the bare-motor experiments (``steerid fit-motor``).

    Parameters
    ----------
    rset : RecordingSet or path

    Returns
    -------
    Result
        ``value`` is a :class:`steerid.motor.fit.MotorFit`; the document is motor.yaml's.

    Examples
    --------
    >>> fit = fit_motor("recordings/example")
    >>> doc = fit.to_dict()["motor"]
    >>> round(doc["kt"]["value"], 4), doc["kt"]["unit"], round(doc["tau"]["value"], 4)
    (0.06, 'N_m_per_A', 0.03)
    >>> [e.name for e in fit.model.extensions]          # the drive's current limit, measured on the bare motor
    ['current-limit']
    """
    from .motor.command import fit_motor_result

    return fit_motor_result(_set(rset))


@_warns
def fit_load(rset, motor=None, holdout=()) -> Result[LoadFit]:
    """The steering-column load from the loaded experiments (``steerid fit-load``).

    Parameters
    ----------
    rset : RecordingSet or path
    motor : Result of :func:`fit_motor`, Model or path, optional
        Needed for voltage-driven experiments, not for effort logs.
    holdout : sequence of str
        Experiment ids to leave out of the fit and only predict.

    Returns
    -------
    Result
        The document is model.yaml's (load on the steering-column side, fit quality per experiment).

    Examples
    --------
    >>> fit = fit_load("recordings/example", motor="configs/example-model.yaml")
    >>> {k: round(v["value"], 3) for k, v in fit.to_dict()["load"].items() if isinstance(v, dict)}
    {'J': 0.05, 'b': 0.05, 'Tc': 0.4}
    """
    from .load.command import fit_load_result

    rs = _set(rset)
    m, std = _model(motor, "motor") if motor is not None else (None, None)
    return fit_load_result(rs, m, std, tuple(holdout), str(motor) if isinstance(motor, (str, Path)) else "")


@_warns
def diagnose(
    rset,
    model,
    holdout=(),
    max_effects: int = DIAGNOSE_STEP.default("max_effects"),
    progress: Callable[[str], None] | None = None,
    scheduler: str | None = None,
) -> Result[Diagnosis]:
    """What the model gets wrong, its cause, the extended model and the gain (``steerid diagnose``).

    Parameters
    ----------
    rset : RecordingSet or path
    model : Result of :func:`fit_load`, Model or path
    holdout : sequence of str
        Experiments to hold out (default: 4-fold leave-experiments-out).
    max_effects : int
        Effects found one after the other, 1 to 4.
    progress : callable, optional
        Called with a line of text at every stage.
    scheduler : str, optional
        A Dask distributed scheduler's address (``tcp://host:8786``): the candidate fits run on its workers
        (the ``dask`` extra; steerid installed on every worker). The answer is the one this machine gives.

    Returns
    -------
    Result
        The document is diagnosis.yaml's; ``exit_code`` is 1 when the answer is ``unexplained``.

    Examples
    --------
    >>> d = diagnose("recordings/example", "configs/example-model.yaml")
    >>> d.to_dict()["diagnosis"]["cause"], d.exit_code
    ('none', 0)
    """
    from .diagnosis.command import diagnose_result

    rs = _set(rset)
    m, std = _model(model)
    max_effects = DIAGNOSE_STEP.option("max_effects").check(max_effects, "max_effects")
    return diagnose_result(rs, m, tuple(holdout), max_effects, progress, scheduler, _name(model), std)


@_warns
def tune_pid(model, baseline=None, config: str | Path | Mapping | None = None) -> Result[Tuning]:
    """PID gains under the robustness constraints (``steerid tune-pid``).

    Parameters
    ----------
    model : Result, Model or path
        The plant to tune on (model.yaml or diagnosis.yaml).
    baseline : RecordingSet or path, optional
        A set with a closed-loop log: its moves, rate and profile are the scenario, its
        controller the one to beat.
    config : path or mapping, optional
        tune.yaml (docs/tune-pid.md).

    Returns
    -------
    Result
        The document is pid.yaml's.

    Raises
    ------
    NoAnswerError
        When no gains meet the constraints (the message names the binding one).

    Examples
    --------
    >>> pid = tune_pid("configs/example-model.yaml", baseline="recordings/example")
    >>> m = pid.to_dict()["margins"]
    >>> m["gain_margin_dB"] >= 6, m["phase_margin_deg"] >= 45 - 1e-6, m["peak_sensitivity"] <= 2
    (True, True, True)
    """
    from .tune.run import tune_result

    base = None if baseline is None else _set(baseline)
    return tune_result(_model(model)[0], model, base, config)


@_warns
def calibrate_bench(rset, pvc_threshold: float = BENCH_STEP.default("pvc_threshold")) -> Result[BenchResult]:
    """The test bench's compensation settings from its sweeps (``steerid calibrate-bench``).

    Parameters
    ----------
    rset : RecordingSet or path
    pvc_threshold : float
        The peak detector's threshold for peak-value control, a fraction of the amplitude.

    Returns
    -------
    Result
        The document is bench.yaml's.

    Examples
    --------
    >>> b = calibrate_bench("recordings/bench-example").to_dict()
    >>> round(b["inertia_compensation"]["mass_kg"]), round(b["delay_compensation"]["delay_ms"], 1)
    (203, 7.3)
    """
    from .bench.command import calibrate_bench_result

    return calibrate_bench_result(_set(rset), BENCH_STEP.option("pvc_threshold").check(pvc_threshold, "pvc_threshold"))


def simulate(model, plan, u=None, theta0: float = 0.0, w0: float = 0.0):
    """Simulate ``model``: on a plan (a recording set, as ``steerid simulate``) or on arrays (python-control's
    ``forced_response`` habit: the signals as a DataFrame).

    Parameters
    ----------
    model : Result, Model, path or None
        None: a plan of bench kinds only.
    plan : mapping, path, or array of float
        A plan (docs/cli.md: name, seed, rig and experiments); or the times (s, increasing) at which to
        simulate, with ``u``.
    u : array of float, optional
        With times for ``plan``: the input at each time, held until the next one (zero-order hold, as a drive
        holds a sampled command): volts for a model with a motor, the applied torque (N m; N on a linear
        axis) for one without.
    theta0, w0 : float
        The motor shaft's position (rad; m on a linear axis) and speed at the first time.

    Returns
    -------
    RecordingSet or pandas.DataFrame
        The plan's set, read back through the same checks as a set on disk; or, for arrays, the columns
        ``time_s``, the input (``voltage_V``, ``torque_N_m`` or ``force_N``), ``position_rad`` and
        ``speed_rad_per_s`` of the motor shaft (``position_m``, ``speed_m_per_s`` on a linear axis) and
        ``steering_angle_rad`` (the position over the gear ratio), in the recordings' column names.

    Raises
    ------
    InputError
        Times that do not increase, or ``u`` of another length, naming the parameter.

    Examples
    --------
    >>> plan = {"name": "two-steps", "seed": 1,
    ...         "experiments": [{"kind": "motor-step", "id": "s", "voltages_V": [4, 8], "duration_s": 0.2}]}
    >>> rset = simulate("configs/example-model.yaml", plan)
    >>> [r.id for r in rset.recordings], rset.recordings[0].kind
    (['s-04p0V-1', 's-08p0V-1'], 'motor-step')
    >>> import numpy as np
    >>> t = np.arange(0, 2.0, 0.005)
    >>> df = simulate("configs/example-model.yaml", t, np.where(t < 1.0, 6.0, 0.0))
    >>> list(df.columns)
    ['time_s', 'voltage_V', 'position_rad', 'speed_rad_per_s', 'steering_angle_rad']
    """
    if u is not None or not isinstance(plan, (Mapping, str, Path)):
        return _simulate_arrays(model, plan, u, theta0, w0)
    from .simulation.command import simulate_plan_set
    from .io.recordings import load_yaml

    m = None if model is None else _model(model)[0]
    name = "plan"
    if isinstance(plan, (str, Path)):
        name = Path(plan).name
        plan = load_yaml(Path(plan), "plan")
    sim = simulate_plan_set(m, plan, name)
    frames = {e.id: __import__("pandas").DataFrame(e.columns) for e in sim.experiments}
    exps = [{"id": e.id, "kind": e.kind, **e.keys} for e in sim.experiments]
    return recording_set(frames, rig=sim.rig, experiments=exps, name=sim.name)


def _simulate_arrays(model, t, u, theta0: float, w0: float):
    import numpy as np
    import pandas as pd
    from .core.plant import simulate_model

    if model is None:
        raise InputError("simulate: model: arrays need a model (a model.yaml, motor.yaml or diagnosis)")
    if u is None:
        raise InputError("simulate: u: give the input at each time of t (or a plan instead of times)")
    m, _ = _model(model)
    if m.load is None and m.motor is None:
        raise InputError("simulate: model: neither a motor nor a load to simulate")
    try:
        t = np.array(t, dtype=float).ravel()
        u = np.array(u, dtype=float).ravel()
    except (TypeError, ValueError) as exc:
        raise InputError(f"simulate: t and u must be arrays of numbers ({exc})") from None
    if t.size < 2 or not np.all(np.isfinite(t)) or np.any(np.diff(t) <= 0):
        raise InputError(f"simulate: t: at least two finite times, each after the one before ({t.size} given)")
    if u.size != t.size:
        raise InputError(f"simulate: u: one value per time of t ({u.size} values for {t.size} times)")
    if not np.all(np.isfinite(u)):
        raise InputError(f"simulate: u: not finite at t = {t[~np.isfinite(u)][0]:g} s")
    if not (math.isfinite(theta0) and math.isfinite(w0)):
        raise InputError("simulate: theta0 and w0 must be finite")
    effort = m.motor is None
    theta, w = simulate_model(m, effort, t, u, t, float(theta0), float(w0))
    linear = m.axis == "linear"
    inp = "force_N" if (effort and linear) else "torque_N_m" if effort else "voltage_V"
    pos, spd = ("position_m", "speed_m_per_s") if linear else ("position_rad", "speed_rad_per_s")
    cols = {"time_s": t, inp: u, pos: theta, spd: w}
    if not linear:
        cols["steering_angle_rad"] = theta / (m.gear_ratio or 1.0)
    return pd.DataFrame(cols)


def to_control(model, pade_order: int = 3):
    """The model's loaded plant, linearised as tune-pid does, as a python-control StateSpace (u -> motor angle).

    Parameters
    ----------
    model : Result, Model or path
    pade_order : int
        Order of the Pade approximant of the drive's dead time (python-control has no exact delay).

    Returns
    -------
    control.StateSpace
        Continuous time; input the voltage (or the effort), output the motor angle (rad; m on a linear axis).
        Coulomb friction and the current limit drop out (:func:`steerid.tune.linear.to_control`).

    Examples
    --------
    >>> P = to_control("configs/example-model.yaml")
    >>> P.nstates, P.ninputs, P.noutputs
    (2, 1, 1)
    """
    from .tune.linear import to_control as linearised

    return linearised(_model(model)[0], pade_order)


@_warns
def compare(rset, model, horizon_s: float | None = None) -> Result[Comparison]:
    """The model's free run on the set's loaded experiments, nothing refitted (``steerid compare``).

    Each experiment is simulated from its start with only the initial speed estimated and never
    restarted (MATLAB ``compare``): the position and speed fit % and the steady speed of every held
    segment, measured and predicted. With ``horizon_s`` also the k-step prediction (MATLAB ``compare``
    with a prediction horizon): restarted from the measured state every ``horizon_s`` seconds. The model
    is judged by the one adequacy rule (``adequate``, ``remaining``, ``judged_on``; docs/cli.md).

    Parameters
    ----------
    rset : RecordingSet or path
        The set whose loaded experiments it runs on (any set of the same rig, fitted or not).
    model : Result of :func:`fit_load` or :func:`diagnose`, Model or path
        The model to judge (model.yaml or diagnosis.yaml: its extended model).
    horizon_s : float, optional
        The k-step prediction's horizon (s).

    Returns
    -------
    Result
        The document is compare.yaml's (``experiments[].free_run``, ``experiments[].kstep``).

    Examples
    --------
    >>> c = compare("recordings/example", "configs/example-model.yaml", horizon_s=0.5)
    >>> e = c.to_dict()["experiments"][0]
    >>> e["free_run"]["position_fit_pct"] > 99, e["kstep"]["horizon_s"], c.to_dict()["adequate"]
    (True, 0.5, True)
    """
    from .compare.command import compare_result

    horizon_s = COMPARE_STEP.option("horizon_s").check(horizon_s, "horizon_s")
    rs = _set(rset)
    return compare_result(rs, _model(model)[0], _name(model), horizon_s, _load_std(model))


def _load_std(model) -> dict:
    """The load terms' standard errors a model file (or a step's document) gives."""
    from .io.models import load_std

    if isinstance(model, Result):
        doc = model.as_read()
        return load_std(doc)
    if isinstance(model, (str, Path)):
        from .io.recordings import load_yaml

        return load_std(load_yaml(Path(model), "model"))
    return {}


def _diagnosis_doc(model) -> dict | None:
    """The diagnosis block of a diagnose Result or diagnosis.yaml (None for a model without one)."""
    doc = None
    if isinstance(model, Result) and model.step == "diagnose":
        doc = model.as_read()
    elif isinstance(model, (str, Path)):
        from .io.recordings import load_yaml

        raw = load_yaml(Path(model), "model")
        doc = raw if isinstance(raw, dict) and "diagnosis" in raw else None
    return doc["diagnosis"] if doc is not None and isinstance(doc.get("diagnosis"), dict) else None


def _found(model) -> tuple[str, ...]:
    """The effects a diagnosis found (``diagnosis.effects``; none for a model without a diagnosis)."""
    d = _diagnosis_doc(model)
    got = d.get("effects", []) if d is not None else []
    return tuple(e for e in got if isinstance(e, str)) if isinstance(got, list) else ()


def _competing(model) -> tuple[str, dict] | None:
    """A diagnosis's cause and its ties with their fitted parameters (None for a model without a diagnosis)."""
    d = _diagnosis_doc(model)
    if d is None:
        return None
    cands = {c["name"]: c.get("parameters", {}) for c in d.get("candidates", []) if c.get("status") == "fitted"}
    ties = {t: cands[t] for t in d.get("ties", []) if t in cands and cands[t]}
    cause = d.get("cause")
    return (cause, ties) if ties and cause in cands else None


@_warns
def next_experiment(rset, model, budget_s: float = NEXT_STEP.default("budget_s")) -> Result[NextPlan | MotorPlan]:
    """The experiments to record next and the standard errors they are predicted to bring
    (``steerid next-experiment``).

    Parameters
    ----------
    rset : RecordingSet or path
        The set the model was fitted to.
    model : Result of :func:`fit_load` or :func:`diagnose`, Model or path
        Its load's J, b and Tc are what the plan is for, and a diagnosis's found effects' parameters (with the
        std diagnose reports); the effects a model.yaml carries are held at their values.
    budget_s : float
        Rig time for the new experiments (s).

    Returns
    -------
    Result
        The document is next-plan.yaml's: a plan :func:`simulate` runs (``experiments``) with its
        ``prediction`` (per parameter ``std_now``, ``std_after``).

    Examples
    --------
    >>> p = next_experiment("recordings/example", "configs/example-model.yaml", budget_s=20)
    >>> p.to_dict()["used_s"] <= 20 and p.to_dict()["experiments"][0]["kind"]
    'open-loop-step'
    """
    from .nextexp.command import next_experiment_result

    budget_s = NEXT_STEP.option("budget_s").check(budget_s, "budget_s")
    rs = _set(rset)
    m, _ = _model(model)
    motor_only = m.load is None and m.motor is not None
    return next_experiment_result(
        rs, m, budget_s, None if motor_only else _competing(model), _name(model), () if motor_only else _found(model)
    )


def import_set(import_map, out) -> RecordingSet:
    """A recording set from the files a bench wrote, as an import map says (``steerid import MAP -o OUT``).

    Parameters
    ----------
    import_map : path
        The import map (docs/recordings.md: the source files, their channels, units, start times).
    out : path
        The folder to write the set into: new, empty or one steerid wrote (never someone else's).

    Returns
    -------
    RecordingSet
        The set as written, read back through the same checks as any set on disk.

    Raises
    ------
    InputError
        A map or source that does not say what the set needs, naming the file, the experiment and the key.

    Examples
    --------
    >>> import tempfile, yaml
    >>> folder = Path(tempfile.mkdtemp())
    >>> _ = (folder / "run3.csv").write_text("t,volts,counts\\n0,0,0\\n0.005,6,0\\n0.01,6,12\\n0.015,6,40\\n")
    >>> imap = {"format": "steerid-import/1", "name": "bench run 3",
    ...         "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24},
    ...         "experiments": [{"id": "step-6V", "kind": "motor-step", "source": "run3.csv",
    ...                          "columns": {"time_s": {"channel": "t"}, "voltage_V": {"channel": "volts"},
    ...                                      "position_counts": {"channel": "counts"}}}]}
    >>> _ = (folder / "map.yaml").write_text(yaml.safe_dump(imap))
    >>> rset = import_set(folder / "map.yaml", folder / "set")
    >>> rset.by_id("step-6V")["position"].round(4).tolist()          # rad on the motor shaft
    [0.0, 0.0, 0.0184, 0.0614]
    """
    from .ingest.command import import_files

    path, _ = import_files(Path(import_map), Path(out))
    return _read(path)


__all__ = [
    "Result",
    "read_set",
    "recording_set",
    "load_model",
    "fit_motor",
    "fit_load",
    "diagnose",
    "tune_pid",
    "calibrate_bench",
    "simulate",
    "compare",
    "next_experiment",
    "import_set",
]
