"""The command line: each command parses, reads, calls one core function and writes.

Library errors become a one-line message on stderr and the exit status of docs/cli.md
(0 done, 1 the data does not allow an answer, 2 bad usage or input); never a traceback.
"""

from __future__ import annotations

import functools
import os
import sys

# The commands' linear algebra is on small matrices, where one BLAS thread is faster than several (the SVD
# of a 7040 x 61 Jacobian: 28 ms on one thread, 48 ms on two) and leaves the other cores to batch's
# workers. Set before numpy loads; a user's own setting of these variables wins.
from .core.threads import BLAS_VARS  # (no numpy behind it)

for _var in BLAS_VARS:
    os.environ.setdefault(_var, "1")
from pathlib import Path
from typing import Callable, Optional

import typer

from .version import __version__
from .errors import SteeridError
from .steps import STEPS

app = typer.Typer(
    name="steerid",
    help=(
        "Models and controller settings from recorded bench tests of a steering actuator.\n\n"
        "Exit status: 0 done, 1 the data do not allow an answer, 2 bad usage or input, 3 a defect of "
        "steerid (add --debug anywhere for its traceback).\n\n"
        "Example:  steerid fit-motor recordings/example -o motor.yaml --report figures/"
    ),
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
def _main(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    # a command prints its warnings as "steerid: warning:" lines: the API's SteeridWarning would say them twice
    import warnings
    from .errors import SteeridWarning

    warnings.filterwarnings("ignore", category=SteeridWarning)


SET_HELP = "Recording set: its folder or its manifest.yaml."


def _echo_run(run, quiet: bool) -> None:
    """Print what a step wrote: figures, warnings, its summary lines."""
    for p in run.figures:
        if not quiet:
            typer.echo(f"figure: {p}")
    for w in run.warnings:
        _warn(w)
    if not quiet:
        for line in run.lines:
            typer.echo(line)
        typer.echo(f"wrote {run.wrote or run.out}")
    if run.exit_code:
        _err(run.error)
        raise typer.Exit(run.exit_code)


def _id_list(text: Optional[str]) -> tuple[str, ...]:
    """Experiment ids from a comma-separated option value."""
    return tuple(h.strip() for h in text.split(",") if h.strip()) if text else ()


REPORT_HELP = "Folder for PNG figures (none are written without it)."


def _option(step: str, name: str):
    """The command line's option for ``step``'s declared option ``name`` (:class:`steerid.result.StepOption`: its
    flag, default, range and help, as batch.yaml and the API take it)."""
    o = STEPS[step].spec.option(name)
    if o.kind not in ("int", "float"):
        return typer.Option(None, o.flag, help=o.help)

    def check(value):
        try:
            return o.check(value, o.flag)
        except SteeridError as exc:
            raise typer.BadParameter(str(exc).split(": ", 1)[-1]) from None

    return typer.Option(o.default, o.flag, help=o.help, min=o.low, max=o.high, callback=check)


@app.command("fit-motor")
@command
def fit_motor_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    out: Path = typer.Option(
        Path(STEPS["fit-motor"].output), "-o", "--out", help="Where to write the motor constants."
    ),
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
    from .steps import fit_motor_step

    _echo_run(fit_motor_step(set_path, out, report), quiet)


@app.command("fit-load")
@command
def fit_load_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    motor: Optional[Path] = _option("fit-load", "motor"),
    out: Path = typer.Option(Path(STEPS["fit-load"].output), "-o", "--out", help="Where to write the model."),
    holdout: Optional[str] = _option("fit-load", "holdout"),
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
    from .steps import fit_load_step

    _echo_run(fit_load_step(set_path, motor, out, _id_list(holdout), report), quiet)


@app.command("diagnose")
@command
def diagnose_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    model: Path = typer.Option(..., "--model", help="model.yaml from fit-load (or a diagnosis.yaml)."),
    out: Path = typer.Option(Path(STEPS["diagnose"].output), "-o", "--out", help="Where to write the diagnosis."),
    holdout: Optional[str] = _option("diagnose", "holdout"),
    max_effects: int = _option("diagnose", "max_effects"),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    scheduler: Optional[str] = _option("diagnose", "scheduler"),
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
    from .steps import diagnose_step

    progress = None if quiet else (lambda msg: typer.echo(f"steerid: diagnose: {msg}", err=True))
    _echo_run(diagnose_step(set_path, model, out, _id_list(holdout), max_effects, report, progress, scheduler), quiet)


@app.command("tune-pid")
@command
def tune_pid_cmd(
    model: Path = typer.Option(..., "--model", help="model.yaml from fit-load, or diagnosis.yaml (extended model)."),
    config: Optional[Path] = _option("tune-pid", "config"),
    baseline: Optional[Path] = _option("tune-pid", "baseline"),
    out: Path = typer.Option(
        Path(STEPS["tune-pid"].output), "-o", "--out", help="Where to write the gains and metrics."
    ),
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
    from .steps import tune_pid_step

    _echo_run(tune_pid_step(model, out, config, baseline, report), quiet)


@app.command("calibrate-bench")
@command
def calibrate_bench_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    out: Path = typer.Option(
        Path(STEPS["calibrate-bench"].output), "-o", "--out", help="Where to write the calibration."
    ),
    pvc_threshold: float = _option("calibrate-bench", "pvc_threshold"),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Calibrate a steering HiL test bench from its sweeps (Haas et al. 2023, docs/calibrate-bench.md).

    Ratio table from a ratio-sweep; G_FF and G_FB (the FFT bins of docs/calibrate-bench.md and H1 with coherence)
    with the stiffness deviation and phase delay of every sweep; the inertia-compensation mass
    and delay-compensation time between the grid points of sweeps run at several settings and,
    from one uncompensated sweep, by fitting a bench model (moving mass, force loop, delay);
    the frequency-dependent delay table; peak value control simulated on the fitted bench for
    every feedback sweep. Writes bench.yaml.

    Example:  steerid calibrate-bench recordings/bench-example -o bench.yaml --report figures/
    """
    from .steps import calibrate_bench_step

    _echo_run(calibrate_bench_step(set_path, out, pvc_threshold, report), quiet)


@app.command("compare")
@command
def compare_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    model: Path = typer.Option(
        ..., "--model", help="The model to judge: model.yaml (fit-load) or diagnosis.yaml (its extended model)."
    ),
    out: Path = typer.Option(
        Path(STEPS["compare"].output),
        "-o",
        "--out",
        help="Where to write compare.yaml (the free-run figures per experiment).",
    ),
    horizon_s: Optional[float] = _option("compare", "horizon_s"),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Run a model on a set's loaded experiments, nothing refitted, as MATLAB's compare does.

    Each experiment is simulated from its start with only the initial speed estimated and
    never restarted in windows: the position and speed fit % (a position that ramps over
    many revolutions is judged on speed) and, for every segment where the input is held long
    enough to settle, the steady speed the rig ran and the one the model predicts. With
    --horizon-s also the k-step prediction. The model is judged adequate or not by the one
    rule fit-load and diagnose use (docs/cli.md).

    Example:  steerid compare recordings/example --model model.yaml -o compare.yaml --report figures/
    """
    from .steps import compare_step

    _echo_run(compare_step(set_path, model, out, report, horizon_s), quiet)


@app.command("next-experiment")
@command
def next_experiment_cmd(
    set_path: Path = typer.Argument(..., metavar="SET", help=SET_HELP),
    model: Path = typer.Option(
        ...,
        "--model",
        help="The fitted model: model.yaml (fit-load) or diagnosis.yaml (its effects held at their values).",
    ),
    budget_s: float = _option("next-experiment", "budget_s"),
    out: Path = typer.Option(
        Path(STEPS["next-experiment"].output),
        "-o",
        "--out",
        help="Where to write the plan (simulate's plan format, with its predictions).",
    ),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but warnings and errors."),
) -> None:
    """Propose the experiments to record next, with the standard errors they are predicted to bring.

    From the model's sensitivities (the information of the output-error fit fit-load solves, with
    the residual the model leaves on the set), open-loop steps within the drive's limit and the
    travel the set covered are chosen greedily to lower the worst relative standard error of the
    load's J, b and Tc within the budget. The plan runs as it is in `steerid simulate` or on the rig.

    Example:  steerid next-experiment recordings/example --model model.yaml --budget-s 60 -o next-plan.yaml
    """
    from .steps import next_experiment_step

    _echo_run(next_experiment_step(set_path, model, out, budget_s, report), quiet)


@app.command("batch")
@command
def batch_cmd(
    root: Path = typer.Argument(
        ..., metavar="DIR", help="Folder whose recording sets (every manifest.yaml below it) are run."
    ),
    config: Optional[Path] = typer.Option(
        None,
        "--config",
        help="batch.yaml: steps, their options, checks against tolerances and reference files, per-set overrides.",
    ),
    out: Path = typer.Option(
        Path("batch-out"),
        "-o",
        "--out",
        help="Folder of results: one sub-folder per set, summary.md, summary.json, junit.xml.",
    ),
    workers: Optional[int] = typer.Option(
        None,
        "--workers",
        "-j",
        min=1,
        help="Sets run in parallel on this machine (default: its cores, or the config's workers).",
    ),
    scheduler: Optional[str] = typer.Option(
        None,
        "--scheduler",
        help="Address of a Dask distributed scheduler (e.g. tcp://10.0.0.5:8786) to run the sets on its workers.",
    ),
    force: bool = typer.Option(
        False, "--force", help="Rerun every set, even those whose inputs and steerid version did not change."
    ),
    no_figures: bool = typer.Option(False, "--no-figures", help="Write no PNG figures (batch writes them by default)."),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but problems and errors."),
) -> None:
    """Run the whole pipeline over every recording set below DIR, check tolerances, summarise.

    Each set gets the steps its experiment kinds allow (fit-motor, fit-load, diagnose,
    tune-pid, calibrate-bench) with outputs and figures in OUT/<set>/; the checks of
    --config (values within a percentage of a reference file, bounds, diagnose naming no new
    effect) decide pass or fail. Writes OUT/summary.md, summary.json and junit.xml (one test
    case per set). A broken set is reported and the others still run; a set whose inputs and
    steerid version did not change is not rerun. Exit status 1 when any set failed or is
    broken, naming set, step and figure.

    Example:  steerid batch recordings --config batch.yaml -o batch-out --workers 2
    """
    from .batch.config import parse_batch_config
    from .batch.engine import run_batch
    from .batch.summary import problems, write_summaries
    from .io.recordings import load_yaml
    from .io.progress import BatchProgress

    if config is not None and not config.is_file():
        raise SteeridError(f"{config}: batch config file does not exist")
    cfg = parse_batch_config(load_yaml(config, "batch config") if config else None, config)
    with BatchProgress(quiet) as prog:
        summary = run_batch(
            root,
            out,
            cfg,
            workers=workers,
            scheduler=scheduler,
            force=force,
            report=not no_figures,
            progress=prog.update,
            started=prog.start,
        )
    paths = write_summaries(summary, out)
    for p in problems(summary):
        _err(p)
    c = summary["counts"]
    if not quiet:
        typer.echo(
            f"{c['pass']} passed, {c['fail']} failed, {c['broken']} broken "
            f"({summary['cached']} unchanged, not rerun); {summary['engine']}"
        )
        for p in paths:
            typer.echo(f"wrote {p}")
    if c["fail"] or c["broken"]:
        raise typer.Exit(1)


@app.command("simulate")
@command
def simulate_cmd(
    model: Optional[Path] = typer.Option(
        None,
        "--model",
        help="Model file (model.yaml schema; motor.yaml works too); not needed for a plan of bench kinds only.",
    ),
    plan: Path = typer.Option(
        ...,
        "--plan",
        help="Plan: experiments, voltages, durations, rates, noise, seed; a bench block for the bench kinds.",
    ),
    out: Path = typer.Option(..., "-o", "--out", help="Folder to write the recording set into (replaced)."),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but errors."),
) -> None:
    """Write a recording set (format steerid/1) simulated from a model and a plan.

    The simulation is the exact stick-slip base model plus any of the twelve effects the model
    lists under extensions (docs/model.md); encoder counts are quantised and voltages and currents carry noise drawn
    from the plan's seed, so the same inputs give the same files. Bench kinds (ratio-, guidance- and
    feedback-sweep) run on the test-bench model of the plan's bench block (docs/calibrate-bench.md).

    Example:  steerid simulate --model configs/example-model.yaml --plan configs/example-plan.yaml --out sim
    """
    from .steps import simulate_step

    _echo_run(simulate_step(model, plan, out, report), quiet)


@app.command("import")
@command
def import_cmd(
    target: Path = typer.Argument(
        ..., metavar="MAP_OR_FILE", help="The import map (MAP.yaml), or with --list a source file."
    ),
    out: Optional[Path] = typer.Option(
        None, "-o", "--out", help="Folder to write the recording set into (replaced whole)."
    ),
    list_: bool = typer.Option(
        False,
        "--list",
        help="Print what the source file holds (channels as a map names "
        "them, unit, samples, rate, time base, first and last time) and exit.",
    ),
    report: Optional[Path] = typer.Option(None, "--report", help=REPORT_HELP),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="Print nothing but errors."),
) -> None:
    """Turn the files a bench wrote (CSV dialects, LVM, MAT v5/v7.3, TDMS, MDF 3/4, Parquet) into a
    recording set, as an import map says (docs/recordings.md).

    Examples:  steerid import --list raw/run3.tdms
               steerid import map.yaml -o recordings/gcart-2026-03-10 --report figures/import
    """
    if list_:
        from .ingest.listing import list_file

        for line in list_file(target):
            typer.echo(line)
        return
    if out is None:
        raise SteeridError("import: -o/--out SET_DIR is needed (or --list FILE to see what a file holds)")
    from .steps import import_step

    _echo_run(import_step(target, out, report), quiet)


def main() -> None:
    """The console entry point: exit 3 on a defect of steerid (docs/cli.md), with the traceback
    only under ``--debug`` (accepted anywhere on the command line)."""
    import gc

    # a command allocates few reference cycles and many objects (imports, numba's typing): the collector's
    # youngest generation at 50,000 objects instead of 700 (0.12 -> 0.05 s a fit-load of twelve logs)
    gc.set_threshold(50_000, 20, 20)
    args = sys.argv[1:]
    debug = "--debug" in args
    if debug:
        sys.argv = [sys.argv[0]] + [a for a in args if a != "--debug"]
    else:
        # numpy's overflow/invalid-value notes from trial points of a fit, LAPACK's and pandas' parser notes
        # say nothing to a user: steerid checks its inputs and results itself (--debug shows them)
        # (and every other library warning: numpy's RankWarning, scipy's OptimizeWarning, pandas' notes);
        # steerid's own warnings (SteeridWarning, which the Python API issues) are printed as the commands'
        # "steerid: warning:" lines
        import warnings

        warnings.filterwarnings("ignore")
    try:
        app()
    except SystemExit:
        raise
    except Exception as exc:  # the last line of defence
        if debug:
            import traceback

            traceback.print_exc()
        cmd = " ".join(a for a in sys.argv[1:])
        _err(
            f"internal error in 'steerid {cmd}' ({type(exc).__name__}: {exc}); please report it"
            f"{'' if debug else ' (rerun with --debug for the traceback)'}"
        )
        sys.exit(3)
    finally:
        # what the run leaves alive (numba's typing registries, the data) is freed with the process: kept out of
        # the interpreter's last garbage collection, which otherwise walks it for 0.15-0.2 s at exit
        gc.freeze()
