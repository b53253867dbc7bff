"""Each pipeline step as one function: read, call its package's declared step, write the YAML (and figures).

The command line and ``steerid batch`` both run these, so a step does the same thing however
it is started. A step returns what it wrote and what it has to say; printing is the caller's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .bench.command import SPEC as BENCH_STEP
from .compare.command import SPEC as COMPARE_STEP
from .diagnosis.command import SPEC as DIAGNOSE_STEP
from .ingest.command import SPEC as IMPORT_STEP
from .load.command import SPEC as LOAD_STEP
from .motor.command import SPEC as MOTOR_STEP
from .nextexp.command import SPEC as NEXT_STEP
from .result import StepSpec
from .simulation.command import SPEC as SIMULATE_STEP
from .tune.command import SPEC as TUNE_STEP


@dataclass
class StepRun:
    """What one step wrote (``out``, ``figures``; ``out`` None: nothing, as ``import --list``), its warnings and its
    summary lines."""

    out: Path | None
    figures: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    listing: list[str] = field(default_factory=list)  # what the command was asked to print (import --list): -q too
    exit_code: int = 0  # 1: the output is written but says the data allow no answer
    error: str = ""  # why, when exit_code is not 0
    wrote: str = ""  # what the "wrote ..." line says, when more than ``out``


def _claim(out: Path, report: Path | None, *inputs, folder: bool = False) -> None:
    """Refuse, before any computation, outputs that would overwrite an input or someone else's files
    (``folder``: ``out`` is a set's folder, not a file)."""
    from .io.outputs import claim_dir, claim_file

    (claim_dir if folder else claim_file)(out, inputs)
    if report is not None:
        _claim_report(report, *inputs)


def _claim_report(report: Path, *inputs) -> None:
    """Claim and mark the ``--report`` folder against ``inputs``."""
    from .io.outputs import claim_dir, mark

    mark(claim_dir(report, inputs, option="--report"))


def _written(r, out: Path, report: Path | None, rset=None) -> StepRun:
    """Write a step's result where the command writes it: the YAML, then the figures; the reader's warnings on
    ``rset`` (unknown keys) before the step's own."""
    r.to_yaml(out)
    run = StepRun(
        Path(out), warnings=list(rset.warnings if rset is not None else ()) + list(r.warnings), lines=list(r.lines)
    )
    if report is not None:
        run.figures = r.save(report)
    return run


def _read(set_path: Path):
    """The set at ``set_path`` (its warnings go into the step's, not as Python warnings)."""
    from .io.recordings import read_set

    return read_set(set_path)


def fit_motor_step(set_path: Path, out: Path, report: Path | None = None) -> StepRun:
    """``steerid fit-motor``: claim the outputs, fit, write motor.yaml (and figures)."""
    from . import api

    _claim(out, report, set_path)
    rset = _read(set_path)
    return _written(api.fit_motor(rset), out, report, rset)


def fit_load_step(
    set_path: Path, motor: Path | None, out: Path, holdout: tuple[str, ...] = (), report: Path | None = None
) -> StepRun:
    """``steerid fit-load``: claim the outputs, fit, write model.yaml (and figures)."""
    from . import api

    motor = Path(motor) if motor is not None else None
    _claim(out, report, set_path, motor)
    rset = _read(set_path)
    r = api.fit_load(rset, motor, holdout)
    run = _written(r, out, report, rset)
    if r.exit_code:
        run.exit_code = 1
        run.error = (
            f"{rset.manifest}: the load fit is no answer: {'; '.join(r.value.no_answer)}; see {out} "
            "(steerid diagnose may name what the model lacks)"
        )
    return run


def diagnose_step(
    set_path: Path,
    model: Path,
    out: Path,
    holdout: tuple[str, ...] = (),
    max_effects: int = DIAGNOSE_STEP.default("max_effects"),
    report: Path | None = None,
    progress: Callable[[str], None] | None = None,
    scheduler: str | None = None,
) -> StepRun:
    """``steerid diagnose``: claim the outputs, diagnose, write diagnosis.yaml (and figures); exit 1 for unexplained."""
    from . import api

    _claim(out, report, set_path, model)
    rset = _read(set_path)
    r = api.diagnose(rset, Path(model), holdout, max_effects, progress, scheduler)
    run = _written(r, out, report, rset)
    if r.exit_code:
        d = r.value
        run.exit_code = 1
        what = (
            f"partly explained by {' + '.join(d.effects)} ({d.improvement_pct:.1f} % of the held-out error removed)"
            if d.explained == "partly"
            else "no known effect explains what the base model gets wrong"
        )
        left = d.adequacy.text() if d.adequacy is not None else ""
        run.error = f"{rset.manifest}: the model is not adequate: {what}; what remains: {left}; see {out}"
    return run


def tune_pid_step(
    model: Path, out: Path, config: Path | None = None, baseline: Path | None = None, report: Path | None = None
) -> StepRun:
    """``steerid tune-pid``: claim the outputs, tune, write pid.yaml (and figures)."""
    from . import api

    _claim(out, report, model, config, baseline)
    return _written(api.tune_pid(Path(model), Path(baseline) if baseline is not None else None, config), out, report)


def calibrate_bench_step(
    set_path: Path, out: Path, pvc_threshold: float = BENCH_STEP.default("pvc_threshold"), report: Path | None = None
) -> StepRun:
    """``steerid calibrate-bench``: claim the outputs, calibrate, write bench.yaml (and figures)."""
    from . import api

    _claim(out, report, set_path)
    rset = _read(set_path)
    return _written(api.calibrate_bench(rset, pvc_threshold), out, report, rset)


def compare_step(
    set_path: Path, model: Path, out: Path, report: Path | None = None, horizon_s: float | None = None
) -> StepRun:
    """``steerid compare``: claim the outputs, run the free run (and the k-step prediction), write compare.yaml
    (and figures)."""
    from . import api

    _claim(out, report, set_path, model)
    rset = _read(set_path)
    return _written(api.compare(rset, Path(model), horizon_s), out, report, rset)


def next_experiment_step(
    set_path: Path, model: Path, out: Path, budget_s: float = NEXT_STEP.default("budget_s"), report: Path | None = None
) -> StepRun:
    """``steerid next-experiment``: claim the outputs, plan, write next-plan.yaml (and figures)."""
    from . import api

    _claim(out, report, set_path, model)
    rset = _read(set_path)
    return _written(api.next_experiment(rset, Path(model), budget_s), out, report, rset)


def simulate_step(model: Path | None, plan: Path, out: Path, report: Path | None = None) -> StepRun:
    """``steerid simulate``: claim the outputs, simulate the plan, write the set (and figures); it reads back
    through the reader as any set on disk."""
    from .errors import SteeridError
    from .io.atomic import exclusive
    from .io.models import read_model
    from .io.recordings import load_yaml, read_set
    from .io.writeset import write_set
    from .simulation.command import simulate_plan_set
    from .version import __version__

    _claim(out, report, model, plan, folder=True)
    m = read_model(model) if model is not None else None
    doc = load_yaml(plan, "plan") if plan.is_file() else None
    if doc is None:
        raise SteeridError(f"{plan}: plan file does not exist or is empty")
    with exclusive(out.parent, out):  # a second writer of the same folder is refused while this one runs
        sim = simulate_plan_set(m, doc, str(plan))
        source = f"{model.name} and {plan.name}" if model is not None else plan.name
        write_set(
            sim, out, header=f"simulated by steerid {__version__} from {source}", inputs=[model, plan], lock=False
        )
    written = read_set(out)  # what was written must read back through the reader
    done = StepRun(Path(out), wrote=f"{_experiments(len(sim.experiments))} to {out}")
    if report is not None:
        from .io.report import write_report_page
        from .io.setfigures import signal_figures

        done.figures = signal_figures(written, report, "simulated")
        # (its design-review page, as every other command's: the set's experiments and their figures)
        write_report_page(
            report,
            "simulate",
            f"steerid simulate --plan {plan.name}" + (f" --model {model.name}" if model is not None else ""),
            [done.wrote] + [f"  {e.id} ({e.kind})" for e in written.recordings],
            [],
            done.figures,
        )
    return done


def import_step(target: Path, out: Path | None, report: Path | None = None, list_file: bool = False) -> StepRun:
    """``steerid import``: the set the map ``target`` describes, written into ``out`` (claimed by the import
    itself, the report's folder here against the same inputs), and with ``report`` its page: each experiment's
    channels as mapped, and its signals as read back. With ``list_file``: what the source file ``target`` holds,
    nothing written."""
    from .errors import InputError, SteeridError
    from .ingest.command import import_files
    from .ingest.mapping import read_map
    from .io.outputs import claim_dir
    from .io.recordings import read_set

    if list_file:
        from .ingest.listing import list_file as listing

        return StepRun(None, listing=list(listing(target)))
    if out is None:
        raise SteeridError("import: -o/--out SET_DIR is needed (or --list FILE to see what a file holds)")
    import_map = target

    if report is not None:
        inputs = (import_map, *(e.source for e in read_map(import_map).experiments))
        claim_dir(out, inputs, option="-o/--out")
        if Path(out).resolve() in (Path(report).resolve(), *Path(report).resolve().parents):
            raise InputError(
                f"--report {report}: is inside the set's folder -o {out}, which the import replaces "
                "whole; give a folder beside it"
            )
        _claim_report(report, *inputs)
    path, sim = import_files(import_map, out)
    folder = Path(path) if Path(path).is_dir() else Path(path).parent
    done = StepRun(folder, wrote=f"{_experiments(len(sim.experiments))} to {folder}")
    if report is not None:
        from .io.report import write_report_page
        from .io.setfigures import signal_figures

        done.figures = signal_figures(read_set(folder), report, "imported")
        write_report_page(
            report,
            "import",
            f"steerid import {Path(import_map).name}",
            [done.wrote] + [line for e in sim.experiments for line in _provenance_lines(e)],
            [],
            done.figures,
        )
    return done


def _provenance_lines(e) -> list[str]:
    """What one imported experiment was made of: its source file, and each column's channel and conversion."""
    prov = e.keys.get("provenance", {})
    lines = [f"  {e.id} ({e.kind}) from {prov.get('source', '?')} ({prov.get('format', '?')})"]
    t = prov.get("time")
    if isinstance(t, dict):
        lines.append(f"    time <- '{t['channel']}' x {t['scale']:g} + {t['offset']:g}")
    for target, c in prov.get("channels", {}).items():
        conv = "" if (c["scale"], c["offset"]) == (1.0, 0.0) else f" x {c['scale']:g} + {c['offset']:g}"
        unit = f" [{c['unit']}]" if c.get("unit") else ""
        lines.append(f"    {target} <- '{c['channel']}'{unit}{conv}")
    return lines


def _experiments(n: int) -> str:
    return f"{n} experiment{'' if n == 1 else 's'}"


@dataclass(frozen=True)
class Step:
    """One pipeline step as the CLI, batch, the demo and their summaries see it: its declaration
    (:class:`~steerid.result.StepSpec`, in its package) and the function that runs it as its command does."""

    spec: StepSpec
    runner: Callable[..., StepRun]
    # in a pipeline (batch): why this rig has no use for the step (None: it has), given the rig, its kinds and
    # whether a motor file is at hand; and what the step takes from the set beyond its declared inputs
    not_applicable: Callable[..., str | None] | None = None
    from_set: Callable[..., dict] | None = None

    @property
    def name(self) -> str:
        """The command's name."""
        return self.spec.name

    @property
    def output(self) -> str:
        """The file (or folder) it writes by default."""
        return self.spec.output

    @property
    def figures(self) -> tuple[tuple[str, str], ...]:
        """(output key prefix, the figure that shows it)."""
        return self.spec.figures

    @property
    def columns(self) -> tuple[tuple[str, str, str], ...]:
        """Its columns in batch's summary."""
        return self.spec.columns


def _tune_not_applicable(rset, kinds: set[str], have_motor: bool) -> str | None:
    """tune-pid tunes a voltage-driven rotary motor's loop: a linear axis, or effort logs without motor constants,
    have none."""
    if rset.rig.linear or ("effort-log" in kinds and not have_motor):
        return "the PID tuning needs a voltage-driven rotary motor model"
    return None


def _tune_baseline(folder: Path, kinds: set[str]) -> dict:
    """tune-pid's baseline in a pipeline: the set itself where it holds the original controller's closed-loop log."""
    return {"baseline": folder if "closed-loop" in kinds else None}


def _steps() -> dict[str, Step]:
    return {
        s.name: s
        for s in (
            Step(MOTOR_STEP, fit_motor_step),
            Step(LOAD_STEP, fit_load_step),
            Step(DIAGNOSE_STEP, diagnose_step),
            Step(TUNE_STEP, tune_pid_step, _tune_not_applicable, _tune_baseline),
            Step(BENCH_STEP, calibrate_bench_step),
            Step(COMPARE_STEP, compare_step),
            Step(NEXT_STEP, next_experiment_step),
            Step(SIMULATE_STEP, simulate_step),
            Step(IMPORT_STEP, import_step),
        )
    }


STEPS: dict[str, Step] = _steps()
"""Every step, in pipeline order: the one table the CLI, batch and the demo read."""


def command_line(name: str, out: Path, report: Path | None = None, quiet: bool = True, **given) -> list[str]:
    """The arguments of ``steerid`` that run step ``name`` as its declaration spells them: ``given`` by keyword
    (the set, the files it reads and its options, by their declared names; None or False: not given), then
    ``-o out``, ``--report`` and ``-q``.

    Examples
    --------
    >>> command_line("diagnose", Path("d.yaml"), set_path=Path("rec"), model=Path("m.yaml"), max_effects=1)
    ['diagnose', 'rec', '--model', 'm.yaml', '--max-effects', '1', '-o', 'd.yaml', '-q']
    """
    spec = STEPS[name].spec
    unknown = set(given) - {o.name for o in spec.reads + spec.options}
    if unknown:
        raise TypeError(f"{name} takes no {', '.join(sorted(unknown))}")
    args = [name]
    for o in sorted(spec.reads + spec.options, key=lambda o: bool(o.flag)):  # (the positional argument first)
        v = given.get(o.name)
        if v is None or v is False or (o.kind == "ids" and not v):
            if o.required:
                raise TypeError(f"{name} needs {o.name}")
        elif not o.flag:
            args.append(str(v))
        elif o.kind == "flag":
            args.append(o.flag)
        else:
            args += [o.flag, ",".join(v) if o.kind == "ids" else str(v)]
    return args + ["-o", str(out)] + (["--report", str(report)] if report is not None else []) + (["-q"] * quiet)


def chained_inputs(name: str, written: dict[str, Path]) -> dict[str, Path]:
    """The files step ``name`` reads from the steps before it (its declared inputs, :class:`~steerid.result.StepInput`):
    each from the first of the steps writing it that wrote it, by ``written`` (step -> its output)."""
    out = {}
    for inp in STEPS[name].spec.inputs:
        source = next((s for s in inp.steps if s in written), None)
        if source is not None:
            out[inp.name] = written[source]
    return out
