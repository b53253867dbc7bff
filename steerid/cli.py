"""The command line: each command parses, reads, calls one core function and writes.

Library errors become a one-line message on stderr and the exit status of docs/cli.md
(0 done, 1 the data does not allow an answer, 2 bad usage or input); never a traceback.
"""

from __future__ import annotations

import functools
import inspect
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
from .result import StepOption, StepSpec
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
    """Print what a step wrote: figures, warnings, its summary lines; what it was asked to list, -q or not."""
    for line in run.listing:
        typer.echo(line)
    for p in run.figures:
        if not quiet:
            typer.echo(f"figure: {p}")
    for w in run.warnings:
        _warn(w)
    if not quiet:
        for line in run.lines:
            typer.echo(line)
        if run.out is not None:
            typer.echo(f"wrote {run.wrote or run.out}")
    if run.exit_code:
        _err(run.error)
        raise typer.Exit(run.exit_code)


def _id_list(text: Optional[str]) -> tuple[str, ...]:
    """Experiment ids from a comma-separated option value."""
    return tuple(h.strip() for h in text.split(",") if h.strip()) if text else ()


REPORT_HELP = "Folder for PNG figures (none are written without it)."
QUIET_HELP = "Print nothing but warnings and errors (and a listing asked for: import --list)."
_TYPES = {"int": int, "float": float, "path": Optional[Path], "ids": Optional[str], "str": Optional[str], "flag": bool}


def _option(o: StepOption):
    """The command line's parameter for the declared option or argument ``o`` (:class:`steerid.result.StepOption`:
    its flag, default, range and help, as batch.yaml and the API take it)."""
    if not o.flag:
        return typer.Argument(..., metavar=o.metavar, help=o.help)
    if o.required:
        return typer.Option(..., o.flag, help=o.help)
    if o.kind == "flag":
        return typer.Option(False, o.flag, help=o.help)
    if o.kind not in ("int", "float"):
        return typer.Option(None, o.flag, help=o.help)

    def check(value):
        try:
            return o.check(value, o.flag)
        except SteeridError as exc:
            raise typer.BadParameter(str(exc).split(": ", 1)[-1]) from None

    return typer.Option(o.default, o.flag, help=o.help, min=o.low, max=o.high, callback=check)


def _out_option(spec: StepSpec):
    """``-o/--out`` as the step declares it (:attr:`steerid.result.StepSpec.out_option`)."""
    first = {"default": Path(spec.output), "required": ..., "optional": None}[spec.out_option]
    return typer.Option(first, "-o", "--out", help=spec.out_help)


def _parameters(spec: StepSpec) -> list[inspect.Parameter]:
    """The command's parameters, in its help's order: what it reads, -o, its options, --report, -q."""

    def param(name, annotation, default):
        return inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation)

    reads = [param(o.name, Path if o.required else Optional[Path], _option(o)) for o in spec.reads]
    out = param("out", Optional[Path] if spec.out_option == "optional" else Path, _out_option(spec))
    opts = [param(o.name, _TYPES[o.kind], _option(o)) for o in spec.options]
    return (
        reads
        + [out]
        + opts
        + [
            param("report", Optional[Path], typer.Option(None, "--report", help=REPORT_HELP)),
            param("quiet", bool, typer.Option(False, "-q", "--quiet", help=QUIET_HELP)),
        ]
    )


def _step_command(spec: StepSpec) -> None:
    """Add the step's command to the app, built from its declaration: its parameters (:func:`_parameters`), its
    help (``description``) and the runner of :data:`steerid.steps.STEPS` (looked up when the command runs); a
    runner that reports progress gets it on stderr unless -q."""
    ids = {o.name for o in spec.options if o.kind == "ids"}

    def run(**kwargs) -> None:
        runner = STEPS[spec.name].runner
        quiet = kwargs.pop("quiet")
        for name in ids:
            kwargs[name] = _id_list(kwargs[name])
        if "progress" in inspect.signature(runner).parameters:
            kwargs["progress"] = None if quiet else (lambda msg: typer.echo(f"steerid: {spec.name}: {msg}", err=True))
        _echo_run(runner(**kwargs), quiet)

    run.__signature__ = inspect.Signature(_parameters(spec))
    run.__doc__ = spec.description
    run.__name__ = f"{spec.name.replace('-', '_')}_cmd"
    app.command(spec.name)(command(run))


for _step in STEPS.values():
    _step_command(_step.spec)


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
