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
    from ..tune.document import pid_doc, read_config
    from ..tune.scenario import Scenario, from_log, replay
    from ..tune.search import tune
    from .models import read_model
    from .recordings import read_set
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
        sc = from_log(rec, bset.rig.voltage_limit_V or sc.v_limit, q or 0.0)
    sc, x0, cons = read_config(config, sc)
    if x0 is None and ctrl is not None:
        x0 = (ctrl.kp, ctrl.ki, ctrl.kd)
    res = tune(m, sc, x0=x0, baseline=ctrl, constraints=cons)
    rp = replay(m, rec, sc.v_limit, sc.quantum or None) if rec is not None else None
    replay_doc = {"experiment": rp.id, "fit_pct": rp.fit_pct, "rms_rad": rp.rms} if rp is not None else None
    final_sc = dataclasses.replace(sc, R=res.R)
    write_yaml(out, pid_doc(res, final_sc, replay_doc), header=f"steerid {__version__} tune-pid --model {model}")
    kp, ki, kd = res.gains
    mt, mg = res.metrics, res.margins
    lines = [f"pid: kp {kp:.4g} V/rad, ki {ki:.4g} V/(rad s), kd {kd:.4g} V s/rad at {sc.rate_hz:g} Hz "
             f"(R = {res.R:.3g}; search from the {res.start})",
             f"tuned:    rise {mt.rise_time_s:.3g} s, overshoot {mt.overshoot_pct:.3g} %, settling "
             f"{mt.settling_time_s:.3g} s, final error {mt.steady_state_error:.3g} rad, peak {mt.peak_voltage_V:.3g} V; "
             f"margins {mg.gain_margin_dB:.3g} dB, {mg.phase_margin_deg:.3g} deg, Ms {mg.peak_sensitivity:.3g}"]
    dm, dg = res.design_metrics, res.design.margins
    lines.append(f"SIMC:     kp {res.design.gains[0]:.4g}, ki {res.design.gains[1]:.4g}, kd {res.design.gains[2]:.4g}: "
                 f"rise {dm.rise_time_s:.3g} s, overshoot {dm.overshoot_pct:.3g} %, final error "
                 f"{dm.steady_state_error:.3g} rad; margins {dg.gain_margin_dB:.3g} dB, {dg.phase_margin_deg:.3g} deg, "
                 f"Ms {dg.peak_sensitivity:.3g}")
    if res.baseline is not None:
        bm, bg = res.baseline[1], res.baseline[3]
        lines.append(f"baseline: rise {bm.rise_time_s:.3g} s, overshoot {bm.overshoot_pct:.3g} %, settling "
                     f"{bm.settling_time_s:.3g} s, final error {bm.steady_state_error:.3g} rad, peak "
                     f"{bm.peak_voltage_V:.3g} V; margins {bg.gain_margin_dB:.3g} dB, {bg.phase_margin_deg:.3g} deg, "
                     f"Ms {bg.peak_sensitivity:.3g}")
    lines.append(f"robustness: the loop holds on {sum(ok for *_, ok in res.cases)}/{len(res.cases)} plants "
                 f"(model, inertia and friction +-{cons.perturbation:.0%}, base model, one more sample of delay)")
    run = StepRun(Path(out), warnings=list(res.notes), lines=lines)
    if report is not None:
        from ..tune.figures import tune_report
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
