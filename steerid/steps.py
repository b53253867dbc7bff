"""Each pipeline step as one function: read, call the core, write the YAML (and figures).

The command line and ``steerid batch`` both run these, so a step does the same thing however
it is started. A step returns what it wrote and what it has to say; printing is the caller's.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable



@dataclass
class StepRun:
    """What one step wrote (``out``, ``figures``), its warnings and its summary lines."""

    out: Path
    figures: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    exit_code: int = 0          # 1: the output is written but says the data allow no answer
    error: str = ""             # why, when exit_code is not 0


def _claim(out: Path, report: Path | None, *inputs) -> None:
    """Refuse, before any computation, outputs that would overwrite an input or someone else's files."""
    from .io.outputs import claim_dir, claim_file, mark
    claim_file(out, inputs)
    if report is not None:
        mark(claim_dir(report, inputs, option="--report"))


def _written(r, out: Path, report: Path | None) -> StepRun:
    """Write a step's result where the command writes it: the YAML, then the figures."""
    r.to_yaml(out)
    run = StepRun(Path(out), warnings=list(r.warnings), lines=list(r.lines))
    if report is not None:
        run.figures = r.save(report)
    return run


def fit_motor_step(set_path: Path, out: Path, report: Path | None = None) -> StepRun:
    """``steerid fit-motor``: claim the outputs, fit, write motor.yaml (and figures)."""
    from . import api
    _claim(out, report, set_path)
    return _written(api.fit_motor(api.read_set(set_path)), out, report)


def fit_load_step(set_path: Path, motor: Path | None, out: Path, holdout: tuple[str, ...] = (),
                  report: Path | None = None) -> StepRun:
    """``steerid fit-load``: claim the outputs, fit, write model.yaml (and figures)."""
    from . import api
    motor = Path(motor) if motor is not None else None
    _claim(out, report, set_path, motor)
    return _written(api.fit_load(api.read_set(set_path), motor, holdout), out, report)


def diagnose_step(set_path: Path, model: Path, out: Path, holdout: tuple[str, ...] = (), max_effects: int = 2,
                  report: Path | None = None, progress: Callable[[str], None] | None = None,
                  scheduler: str | None = None) -> StepRun:
    """``steerid diagnose``: claim the outputs, diagnose, write diagnosis.yaml (and figures); exit 1 for unexplained."""
    from . import api
    _claim(out, report, set_path, model)
    rset = api.read_set(set_path)
    r = api.diagnose(rset, Path(model), holdout, max_effects, progress, scheduler)
    run = _written(r, out, report)
    if r.exit_code:
        run.exit_code = 1
        run.error = (f"{rset.manifest}: no known effect explains what the base model gets wrong "
                     f"(held-out error {r.value.noise_ratio:.0f} times the noise floor); see {out}")
    return run


def tune_pid_step(model: Path, out: Path, config: Path | None = None, baseline: Path | None = None,
                  report: Path | None = None) -> StepRun:
    """``steerid tune-pid``: claim the outputs, tune, write pid.yaml (and figures)."""
    from . import api
    _claim(out, report, model, config, baseline)
    return _written(api.tune_pid(Path(model), Path(baseline) if baseline is not None else None, config), out, report)


def calibrate_bench_step(set_path: Path, out: Path, pvc_threshold: float = 0.05,
                         report: Path | None = None) -> StepRun:
    """``steerid calibrate-bench``: claim the outputs, calibrate, write bench.yaml (and figures)."""
    from . import api
    _claim(out, report, set_path)
    return _written(api.calibrate_bench(api.read_set(set_path), pvc_threshold), out, report)


def compare_step(set_path: Path, model: Path, out: Path, report: Path | None = None) -> StepRun:
    """``steerid compare``: claim the outputs, run the free run, write compare.yaml (and figures)."""
    from . import api
    _claim(out, report, set_path, model)
    return _written(api.compare(Path(model), api.read_set(set_path)), out, report)


def next_experiment_step(set_path: Path, model: Path, out: Path, budget_s: float = 120.0,
                         report: Path | None = None) -> StepRun:
    """``steerid next-experiment``: claim the outputs, plan, write next-plan.yaml (and figures)."""
    from . import api
    _claim(out, report, set_path, model)
    return _written(api.next_experiment(api.read_set(set_path), Path(model), budget_s), out, report)


@dataclass(frozen=True)
class Step:
    """One pipeline step as the CLI, batch and their summaries see it."""

    name: str
    output: str                                   # the file it writes by default
    runner: Callable[..., StepRun]
    figures: tuple[tuple[str, str], ...]          # (output key prefix, the figure that shows it), "" for any
    columns: tuple[tuple[str, str, str], ...]     # the batch summary's columns: header, output key, format


STEPS: dict[str, Step] = {s.name: s for s in (
    Step("fit-motor", "motor.yaml", fit_motor_step,
         (("motor.K", "speed-vs-voltage.png"), ("motor.kg", "generator.png"), ("motor.kt", "torque-arm.png"),
          ("motor.Tcf", "breakaway.png"), ("motor.tau", "motor-step.png"), ("motor.Jm", "motor-step.png"),
          ("motor.b", "speed-vs-voltage.png"), ("", "speed-vs-voltage.png")),
         (("K", "motor.K", ".4g"), ("kt", "motor.kt", ".4g"), ("tau (s)", "motor.tau", ".4g"),
          ("Jm", "motor.Jm", ".4g"), ("Tcf", "motor.Tcf", ".4g"))),
    Step("fit-load", "model.yaml", fit_load_step, (("", "load-summary.png"),),
         (("J", "load.J", ".4g"), ("b", "load.b", ".4g"), ("Tc", "load.Tc", ".4g"),
          ("held-out fit %", "fit.holdout.median_fit_pct", ".2f"), ("free-run fit %", "fit.free_run.median_fit_pct", ".2f"))),
    Step("diagnose", "diagnosis.yaml", diagnose_step, (("", "diagnose-candidates.png"),),
         (("cause", "diagnosis.cause", "s"), ("improvement %", "diagnosis.gain.improvement_pct", ".1f"))),
    Step("tune-pid", "pid.yaml", tune_pid_step, (("margins", "tune-loop.png"), ("", "tune-scenario.png")),
         (("kp", "pid.kp", ".4g"), ("ki", "pid.ki", ".4g"), ("kd", "pid.kd", ".4g"),
          ("rise (s)", "metrics.rise_time_s", ".3g"), ("overshoot %", "metrics.overshoot_pct", ".3g"),
          ("phase margin (deg)", "margins.phase_margin_deg", ".3g"), ("Ms", "margins.peak_sensitivity", ".3g"),
          ("baseline rise (s)", "baseline.rise_time_s", ".3g"))),
    Step("calibrate-bench", "bench.yaml", calibrate_bench_step,
         (("delay", "bench-delay-compensation.png"), ("inertia", "bench-inertia-compensation.png"),
          ("ratio", "bench-ratio.png"), ("", "bench-optimum.png")),
         (("IC mass (kg)", "inertia_compensation.mass_kg", ".1f"), ("DC delay (ms)", "delay_compensation.delay_ms", ".2f"),
          ("method", "inertia_compensation.method", "s"))),
    Step("compare", "compare.yaml", compare_step, (("", "compare-"),),
         (("free-run fit %", "free_run.median_fit_pct", ".2f"),)),
    Step("next-experiment", "next-plan.yaml", next_experiment_step, (("", "next-experiment.png"),),
         (("worst rel. std after", "prediction.criterion_after", ".3g"),)),
)}
