"""The command line: each command parses, reads, calls one core function and writes.

Library errors become a one-line message on stderr and the exit status of cli-contract.md
(0 done, 1 the data does not allow an answer, 2 bad usage or input); never a traceback.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Callable, Optional

import typer

from . import __version__
from .errors import SteeridError

app = typer.Typer(
    name="steerid",
    help=("Models and controller settings from recorded bench tests of a steering actuator.\n\n"
          "Example:  steerid fit-motor recordings/example -o motor.yaml --report figures/"),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
)


def _err(msg: str) -> None:
    typer.echo(f"steerid: error: {msg}", err=True)


def _warn(msg: str) -> None:
    typer.echo(f"steerid: warning: {msg}", err=True)


def command(fn: Callable) -> Callable:
    """Turn library errors into their message and exit status."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except SteeridError as exc:
            _err(str(exc))
            raise typer.Exit(exc.exit_code) from None
        except KeyboardInterrupt:
            _err("interrupted")
            raise typer.Exit(130) from None

    return wrapper


def _version(value: bool) -> None:
    if value:
        typer.echo(f"steerid {__version__}")
        raise typer.Exit()


@app.callback()
def _main(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                       help="Print the version and exit.")) -> None:
    pass


SET_HELP = "Recording set: its folder or its manifest.yaml."


def _id_list(text: Optional[str]) -> tuple[str, ...]:
    """Experiment ids from a comma-separated option value."""
    return tuple(h.strip() for h in text.split(",") if h.strip()) if text else ()
REPORT_HELP = "Folder for PNG figures (none are written without it)."


@app.command("fit-motor")
@command
def fit_motor_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    out: Path = typer.Option(Path("motor.yaml"), "-o", "--out", help="Where to write the motor constants."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Derive the motor constants K, kg, kt, b, Tcf, tau, Jm (and R) from bare-motor experiments.

    Reads speed-vs-voltage, generator, torque-arm, breakaway and motor-step experiments;
    writes motor.yaml with each constant's value, unit and standard error, plus the
    consistency checks. A drive current limit seen in the voltage steps is detected and
    modelled.

    Example:  steerid fit-motor recordings/example -o motor.yaml --report figures/
    """
    from .core.motor_fit import fit_motor
    from .io.motor_out import motor_yaml
    from .io.recordings import read_set
    from .io.yamlio import write_yaml

    rset = read_set(set_path)
    res = fit_motor(rset)
    write_yaml(out, motor_yaml(res, rset), header=f"steerid {__version__} fit-motor {rset.manifest}")
    for w in res.warnings:
        _warn(w)
    if report is not None:
        from .io.plots_motor import motor_report
        for p in motor_report(res, rset, report):
            if not quiet:
                typer.echo(f"figure: {p}")
    if not quiet:
        typer.echo(res.summary())
        typer.echo(f"wrote {out}")


@app.command("fit-load")
@command
def fit_load_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    motor: Optional[Path] = typer.Option(None, "--motor", help="motor.yaml from fit-motor (needed for "
                                         "voltage-driven experiments, not for effort-log)."),
    out: Path = typer.Option(Path("model.yaml"), "-o", "--out", help="Where to write the model."),
    holdout: Optional[str] = typer.Option(None, "--holdout", help="Comma-separated experiment ids to leave "
                                          "out of the fit and only predict."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Fit the steering-column load J, b, Tc to the loaded experiments of SET.

    Voltage-driven open-loop-step experiments are simulated with the motor constants of
    --motor held fixed; effort-log experiments of a current-controlled drive need no motor
    file. The simulated position is fitted to the encoder by bounded least squares from an
    inverse-dynamics (IDIM-LS) start; long closed-loop logs are cut into windows that each
    start from the logged state (multiple shooting). Writes model.yaml with standard errors,
    correlations, fit % per experiment (as MATLAB compare) and the hold-out errors.

    Example:  steerid fit-load recordings/example --motor motor.yaml -o model.yaml --report figures/
    """
    from .core.load_fit import fit_load
    from .io.load_out import load_yaml_doc
    from .io.models import read_model
    from .io.recordings import read_set
    from .io.yamlio import write_yaml

    m, std = read_model(motor, with_std=True) if motor is not None else (None, None)
    rset = read_set(set_path)
    ids = _id_list(holdout)
    res = fit_load(rset, m, std, holdout=ids)
    write_yaml(out, load_yaml_doc(res, rset, std),
               header=f"steerid {__version__} fit-load {rset.manifest}" + (f" --motor {motor}" if motor else ""))
    for w in res.warnings:
        _warn(w)
    if report is not None:
        from .io.plots_load import load_report
        for p in load_report(res, report, rset.rig.linear):
            if not quiet:
                typer.echo(f"figure: {p}")
    if not quiet:
        typer.echo(res.summary())
        typer.echo(f"wrote {out}")


@app.command("diagnose")
@command
def diagnose_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    model: Path = typer.Option(..., "--model", help="model.yaml from fit-load (or a diagnosis.yaml)."),
    out: Path = typer.Option(Path("diagnosis.yaml"), "-o", "--out", help="Where to write the diagnosis."),
    holdout: Optional[str] = typer.Option(None, "--holdout", help="Comma-separated experiment ids to hold out "
                                          "(default: folds of experiments)."),
    max_effects: int = typer.Option(2, "--max-effects", min=1, max=4, help="Effects to look for, one after "
                                    "the other."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Show what the model gets wrong on SET, name the physical cause, extend the model, measure the gain.

    Simulates every loaded experiment, analyses the residuals (whiteness, correlation with
    the input, structure by input level, direction, reversals, low speed, position, time
    since a step), fits every effect of the registry with the load terms, and compares them
    on experiments the fit did not see and by BIC. Writes diagnosis.yaml with the cause (or
    'none' when the model is adequate), its parameters, the held-out error before and after,
    every candidate's score and the extended model.

    Example:  steerid diagnose recordings/example --model model.yaml -o diagnosis.yaml --report figures/
    """
    from .core.diagnose import diagnose
    from .io.diag_out import diagnosis_doc
    from .io.models import read_model
    from .io.recordings import read_set
    from .io.yamlio import write_yaml

    m = read_model(model)
    rset = read_set(set_path)
    ids = _id_list(holdout)
    progress = None if quiet else (lambda msg: typer.echo(f"steerid: diagnose: {msg}", err=True))
    res = diagnose(rset, m, holdout=ids, max_effects=max_effects, progress=progress)
    write_yaml(out, diagnosis_doc(res, rset), header=f"steerid {__version__} diagnose {rset.manifest} --model {model}")
    if report is not None:
        from .io.plots_diag import diagnose_report
        for p in diagnose_report(res, report, rset.rig.linear):
            if not quiet:
                typer.echo(f"figure: {p}")
    if not quiet:
        typer.echo(res.verdict())
        typer.echo(f"wrote {out}")


@app.command("tune-pid")
@command
def tune_pid_cmd(
    model: Path = typer.Option(..., "--model", help="model.yaml from fit-load, or diagnosis.yaml (extended model)."),
    config: Optional[Path] = typer.Option(None, "--config", help="tune.yaml: scenario, controller rate and "
                                          "profile, weights Q and R (or auto), initial gains, voltage limit."),
    baseline: Optional[Path] = typer.Option(None, "--baseline", help="Recording set whose closed-loop "
                                            "experiment holds the original controller."),
    out: Path = typer.Option(Path("pid.yaml"), "-o", "--out", help="Where to write the gains and metrics."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Tune the position loop's PID gains on the model by Nelder-Mead (fminsearch's rules).

    Minimises J = sum (Q e^2 + R u^2) dt over a step scenario in both directions, the
    voltage clamped at the limit; with R: auto (the default) the effort weight is the
    smallest for which the tuned loop never asks for more than the limit. Reports stepinfo
    metrics, the original controller's beside them (--baseline), the worst case on plants
    with inertia and friction +-20 %, and the linearised gain and phase margins.

    Example:  steerid tune-pid --model diagnosis.yaml --baseline recordings/example -o pid.yaml --report figures/
    """
    import math as _math

    from .core.tune import Scenario, replay, tune
    from .io.models import read_model
    from .io.recordings import read_set
    from .io.tune_io import pid_doc, read_config
    from .io.yamlio import write_yaml

    m = read_model(model)
    sc = Scenario()
    ctrl = None
    rec = None
    if baseline is not None:
        bset = read_set(baseline)
        recs = bset.of_kind("closed-loop")
        if not recs:
            raise SteeridError(f"{bset.manifest}: --baseline: no closed-loop experiment holds an original controller")
        rec = recs[0]
        ctrl = rec.controller
        q = bset.rig.position_quantum if not bset.rig.linear else None
        sc = Scenario(rate_hz=ctrl.rate_hz, v_limit=bset.rig.voltage_limit_V or sc.v_limit, quantum=q or 0.0,
                      profile=ctrl.profile)
    sc, x0, perturb = read_config(config, sc)
    if x0 is None:
        x0 = (ctrl.kp, ctrl.ki, ctrl.kd) if ctrl is not None else (1.0, 0.1, 0.05)
    res = tune(m, sc, x0=x0, baseline=ctrl, perturb=perturb)
    rp = replay(m, rec, sc.v_limit, sc.quantum or None) if rec is not None else None
    replay_doc = {"experiment": rp.id, "fit_pct": rp.fit_pct, "rms_rad": rp.rms} if rp is not None else None
    final_sc = sc if sc.R is not None else __import__("dataclasses").replace(sc, R=res.R)
    write_yaml(out, pid_doc(res, final_sc, replay_doc), header=f"steerid {__version__} tune-pid --model {model}")
    for n in res.notes:
        _warn(n)
    if report is not None:
        from .io.plots_tune import tune_report
        for p in tune_report(res, rp, report):
            if not quiet:
                typer.echo(f"figure: {p}")
    if not quiet:
        kp, ki, kd = res.gains
        mt = res.metrics
        typer.echo(f"pid: kp {kp:.4g} V/rad, ki {ki:.4g} V/(rad s), kd {kd:.4g} V s/rad at {sc.rate_hz:g} Hz "
                   f"(R = {res.R:.3g})")
        typer.echo(f"tuned:    rise {mt.rise_time_s:.3g} s, overshoot {mt.overshoot_pct:.3g} %, settling "
                   f"{mt.settling_time_s:.3g} s, peak {mt.peak_voltage_V:.3g} V")
        if res.baseline is not None:
            bm = res.baseline[1]
            typer.echo(f"baseline: rise {bm.rise_time_s:.3g} s, overshoot {bm.overshoot_pct:.3g} %, settling "
                       f"{bm.settling_time_s:.3g} s, peak {bm.peak_voltage_V:.3g} V")
        worst = max((r[1].rise_time_s for r in res.robustness), default=_math.nan)
        typer.echo(f"robustness: {sum(ok for _, _, ok in res.robustness)}/{len(res.robustness)} perturbed plants "
                   f"stable; worst rise {worst:.3g} s; margins {res.margins.get('gain_margin_dB', _math.nan):.3g} dB, "
                   f"{res.margins.get('phase_margin_deg', _math.nan):.3g} deg")
        typer.echo(f"wrote {out}")


@app.command("calibrate-bench")
@command
def calibrate_bench_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    out: Path = typer.Option(Path("bench.yaml"), "-o", "--out", help="Where to write the calibration."),
    pvc_threshold: float = typer.Option(0.05, "--pvc-threshold", min=0.001, max=0.9,
                                        help="Peak detector threshold of peak value control, as a fraction of "
                                        "a feedback sweep's amplitude."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Calibrate a steering HiL test bench from its sweeps (Haas et al. 2023, docs/calibrate-bench.md).

    Ratio table from a ratio-sweep; G_FF and G_FB (contract FFT bins and H1 with coherence)
    with the stiffness deviation and phase delay of every sweep; the inertia-compensation mass
    and delay-compensation time between the grid points of sweeps run at several settings and,
    from one uncompensated sweep, by fitting a bench model (moving mass, force loop, delay);
    the frequency-dependent delay table; peak value control simulated on the fitted bench for
    every feedback sweep. Writes bench.yaml.

    Example:  steerid calibrate-bench recordings/bench-example -o bench.yaml --report figures/
    """
    from .bench.calibrate import calibrate
    from .io.bench_out import bench_doc
    from .io.recordings import read_set
    from .io.yamlio import write_yaml

    rset = read_set(set_path)
    res = calibrate(rset, pvc_threshold=pvc_threshold)
    write_yaml(out, bench_doc(res), header=f"steerid {__version__} calibrate-bench {rset.manifest}")
    if report is not None:
        from .io.plots_bench import bench_report
        for p in bench_report(res, report):
            if not quiet:
                typer.echo(f"figure: {p}")
    for n in res.notes:
        _warn(n)
    if not quiet:
        if res.mass:
            typer.echo(f"inertia compensation: {res.mass[0]:.1f} kg ({res.mass[1]})")
        if res.delay:
            typer.echo(f"delay compensation: {res.delay[0] * 1e3:.2f} ms ({res.delay[1]})")
        for fb in res.feedback:
            typer.echo(f"{fb.id}: amplitude deviation {fb.deviation[0]:.1f} % measured; simulated "
                       f"{fb.deviation_without[0]:.1f} % without, {fb.deviation_with[0]:.1f} % with peak value control")
        typer.echo(f"wrote {out}")


@app.command("simulate")
@command
def simulate_cmd(
    model: Optional[Path] = typer.Option(None, "--model", help="Model file (model.yaml schema; motor.yaml works "
                                         "too); not needed for a plan of bench kinds only."),
    plan: Path = typer.Option(..., "--plan", help="Plan: experiments, voltages, durations, rates, noise, seed; "
                              "a bench block for the bench kinds."),
    out: Path = typer.Option(..., "-o", "--out", help="Folder to write the recording set into (replaced)."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but errors."),
) -> None:
    """Write a recording set (format steerid/1) simulated from a model and a plan.

    The simulation is the exact stick-slip base model plus any of the nine effects the model
    lists under extensions (docs/model.md); encoder counts are quantised and voltages and currents carry noise drawn
    from the plan's seed, so the same inputs give the same files. Bench kinds (ratio-, guidance- and
    feedback-sweep) run on the test-bench model of the plan's bench block (docs/calibrate-bench.md).

    Example:  steerid simulate --model configs/example-model.yaml --plan configs/example-plan.yaml --out recordings/example
    """
    from .core.simulate import simulate_plan
    from .io.models import read_model
    from .io.recordings import load_yaml, read_set
    from .io.writeset import write_set

    m = read_model(model) if model is not None else None
    doc = load_yaml(plan, "plan") if plan.is_file() else None
    if doc is None:
        raise SteeridError(f"{plan}: plan file does not exist or is empty")
    sim = simulate_plan(m, doc, str(plan))
    source = f"{model.name} and {plan.name}" if model is not None else plan.name
    write_set(sim, out, header=f"simulated by steerid {__version__} from {source}")
    written = read_set(out)           # what we wrote must read back under the contract
    if report is not None:
        from .io.plots_sim import sim_report
        sim_report(written, report)
    if not quiet:
        typer.echo(f"wrote {len(sim.experiments)} experiments to {out}")


def main() -> None:
    try:
        app()
    except SystemExit:
        raise
    except Exception as exc:  # pragma: no cover - the last line of defence
        _err(f"internal error ({type(exc).__name__}: {exc}); please report it")
        sys.exit(3)
