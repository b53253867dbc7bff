"""Each pipeline step as one function: read, call the core, write the YAML (and figures).

The command line and ``steerid batch`` both run these, so a step does the same thing however
it is started. A step returns what it wrote and what it has to say; printing is the caller's.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from .. import __version__
from ..errors import InputError


@dataclass
class StepRun:
    """What one step wrote (``out``, ``figures``), its warnings and its summary lines."""

    out: Path
    figures: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    exit_code: int = 0          # 1: the output is written but says the data allow no answer
    error: str = ""             # why, when exit_code is not 0


def fit_motor_step(set_path: Path, out: Path, report: Path | None = None) -> StepRun:
    from ..core.motor_fit import fit_motor
    from .motor_out import motor_yaml
    from .recordings import read_set
    from .yamlio import write_yaml

    rset = read_set(set_path)
    res = fit_motor(rset)
    write_yaml(out, motor_yaml(res, rset), header=f"steerid {__version__} fit-motor {rset.manifest}")
    run = StepRun(Path(out), warnings=list(res.warnings), lines=[res.summary()])
    if report is not None:
        from .plots_motor import motor_report
        run.figures = list(motor_report(res, rset, report))
    return run


def fit_load_step(set_path: Path, motor: Path | None, out: Path, holdout: tuple[str, ...] = (),
                  report: Path | None = None) -> StepRun:
    from ..core.load_fit import fit_load
    from .load_out import load_yaml_doc
    from .models import read_model
    from .recordings import read_set
    from .yamlio import write_yaml

    m, std = read_model(motor, with_std=True) if motor is not None else (None, None)
    rset = read_set(set_path)
    res = fit_load(rset, m, std, holdout=holdout)
    write_yaml(out, load_yaml_doc(res, rset, std),
               header=f"steerid {__version__} fit-load {rset.manifest}" + (f" --motor {motor}" if motor else ""))
    run = StepRun(Path(out), warnings=list(res.warnings), lines=[res.summary()])
    if report is not None:
        from .plots_load import load_report
        run.figures = list(load_report(res, report, rset.rig.linear))
    return run


def diagnose_step(set_path: Path, model: Path, out: Path, holdout: tuple[str, ...] = (), max_effects: int = 2,
                  report: Path | None = None, progress: Callable[[str], None] | None = None) -> StepRun:
    from ..core.diagnose import diagnose
    from .diag_out import diagnosis_doc
    from .models import read_model
    from .recordings import read_set
    from .yamlio import write_yaml

    m = read_model(model)
    rset = read_set(set_path)
    res = diagnose(rset, m, holdout=holdout, max_effects=max_effects, progress=progress)
    write_yaml(out, diagnosis_doc(res, rset), header=f"steerid {__version__} diagnose {rset.manifest} --model {model}")
    run = StepRun(Path(out), lines=[res.verdict()])
    if report is not None:
        from .plots_diag import diagnose_report
        run.figures = list(diagnose_report(res, report, rset.rig.linear))
    if res.cause == "unexplained":
        run.exit_code = 1
        run.error = (f"{rset.manifest}: no known effect explains what the base model gets wrong "
                     f"(held-out error {res.noise_ratio:.0f} times the noise floor); see {out}")
    return run


def tune_pid_step(model: Path, out: Path, config: Path | None = None, baseline: Path | None = None,
                  report: Path | None = None) -> StepRun:
    import math

    from ..core.tune import Scenario, replay, tune
    from .models import read_model
    from .recordings import read_set
    from .tune_io import pid_doc, read_config
    from .yamlio import write_yaml

    m = read_model(model)
    sc = Scenario()
    ctrl = rec = None
    if baseline is not None:
        bset = read_set(baseline)
        recs = bset.of_kind("closed-loop")
        if not recs:
            raise InputError(f"{bset.manifest}: --baseline: no closed-loop experiment holds an original controller")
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
    final_sc = sc if sc.R is not None else dataclasses.replace(sc, R=res.R)
    write_yaml(out, pid_doc(res, final_sc, replay_doc), header=f"steerid {__version__} tune-pid --model {model}")
    kp, ki, kd = res.gains
    mt = res.metrics
    lines = [f"pid: kp {kp:.4g} V/rad, ki {ki:.4g} V/(rad s), kd {kd:.4g} V s/rad at {sc.rate_hz:g} Hz "
             f"(R = {res.R:.3g})",
             f"tuned:    rise {mt.rise_time_s:.3g} s, overshoot {mt.overshoot_pct:.3g} %, settling "
             f"{mt.settling_time_s:.3g} s, peak {mt.peak_voltage_V:.3g} V"]
    if res.baseline is not None:
        bm = res.baseline[1]
        lines.append(f"baseline: rise {bm.rise_time_s:.3g} s, overshoot {bm.overshoot_pct:.3g} %, settling "
                     f"{bm.settling_time_s:.3g} s, peak {bm.peak_voltage_V:.3g} V")
    worst = max((r[1].rise_time_s for r in res.robustness), default=math.nan)
    lines.append(f"robustness: {sum(ok for _, _, ok in res.robustness)}/{len(res.robustness)} perturbed plants "
                 f"stable; worst rise {worst:.3g} s; margins {res.margins.get('gain_margin_dB', math.nan):.3g} dB, "
                 f"{res.margins.get('phase_margin_deg', math.nan):.3g} deg")
    run = StepRun(Path(out), warnings=list(res.notes), lines=lines)
    if report is not None:
        from .plots_tune import tune_report
        run.figures = list(tune_report(res, rp, report))
    return run


def calibrate_bench_step(set_path: Path, out: Path, pvc_threshold: float = 0.05,
                         report: Path | None = None) -> StepRun:
    from ..bench.calibrate import calibrate
    from .bench_out import bench_doc
    from .recordings import read_set
    from .yamlio import write_yaml

    rset = read_set(set_path)
    res = calibrate(rset, pvc_threshold=pvc_threshold)
    write_yaml(out, bench_doc(res), header=f"steerid {__version__} calibrate-bench {rset.manifest}")
    lines = []
    if res.mass:
        lines.append(f"inertia compensation: {res.mass[0]:.1f} kg ({res.mass[1]})")
    if res.delay:
        lines.append(f"delay compensation: {res.delay[0] * 1e3:.2f} ms ({res.delay[1]})")
    for fb in res.feedback:
        lines.append(f"{fb.id}: amplitude deviation {fb.deviation[0]:.1f} % measured; simulated "
                     f"{fb.deviation_without[0]:.1f} % without, {fb.deviation_with[0]:.1f} % with peak value control")
    run = StepRun(Path(out), warnings=list(res.notes), lines=lines)
    if report is not None:
        from .plots_bench import bench_report
        run.figures = list(bench_report(res, report))
    return run
