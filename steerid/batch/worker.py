"""One recording set through the pipeline, in whichever process runs it (local pool or a Dask worker).

``run_set`` takes and returns plain dictionaries so that any executor can ship them. A step that
fails is recorded with its message and exit status; the steps that needed it are skipped.
"""

from __future__ import annotations

import time
import traceback
from pathlib import Path

from ..core.recording import KINDS
from ..errors import SteeridError

from ..steps import STEPS

OUTPUT = {name: s.output for name, s in STEPS.items()}


def _default(step: str, option: str):
    """The declared default of ``step``'s ``option`` (result.StepOption), where batch.yaml does not set it."""
    return STEPS[step].spec.default(option)


def _groups(kinds: set[str]) -> set[str]:
    return {KINDS[k].group for k in kinds if k in KINDS}


def _applies(step: str, groups: set[str]) -> bool:
    """Whether the set holds the group of kinds ``step`` reads (its declaration's ``needs``)."""
    return STEPS[step].spec.needs in groups


def _run_step(step: str, fn, record: list, out_dir: Path) -> bool:
    t0 = time.perf_counter()
    entry = {"step": step, "output": OUTPUT[step], "figures": [], "warnings": []}
    try:
        run = fn()
        entry.update(
            status="ok",
            summary=run.lines,
            warnings=run.warnings,
            figures=[Path(f).relative_to(out_dir).as_posix() for f in run.figures],
        )
        ok = True
        if run.exit_code:  # written, but no answer (fit-load's, or a diagnosis not adequate): batch's checks
            entry.update(status="no answer", error=run.error, exit_code=run.exit_code)  # decide whether it is
            ok = False  # the expected one
    except SteeridError as exc:
        entry.update(status="failed", error=str(exc), exit_code=exc.exit_code)
        ok = False
    except Exception as exc:  # a bug must not stop the other sets; keep what a report needs
        entry.update(
            status="failed",
            error=f"internal error ({type(exc).__name__}: {exc})",
            exit_code=3,
            traceback=traceback.format_exc(limit=5),
        )
        ok = False
    entry["seconds"] = round(time.perf_counter() - t0, 3)
    record.append(entry)
    return ok


def _skip(step: str, why: str, record: list, status: str = "skipped") -> None:
    """``skipped``: a step it needs failed or lacks input; ``not-applicable``: this rig has no use for it."""
    record.append({"step": step, "status": status, "reason": why, "output": OUTPUT[step], "figures": []})


def run_set(job: dict) -> dict:
    """Run the steps of one set. ``job``: name, folder, out, steps, options, report (bool)."""
    from .. import steps as S
    from ..io.recordings import read_set

    out_dir = Path(job["out"])
    out_dir.mkdir(parents=True, exist_ok=True)
    folder = Path(job["folder"])
    want = job["steps"]
    opts = job.get("options", {})
    res = {"name": job["name"], "folder": str(folder), "steps": []}
    t0 = time.perf_counter()
    try:
        rset = read_set(folder)
    except SteeridError as exc:
        res.update(status="broken", error=str(exc), exit_code=exc.exit_code, seconds=0.0)
        return res
    except Exception as exc:
        res.update(status="broken", error=f"internal error ({type(exc).__name__}: {exc})", exit_code=3, seconds=0.0)
        return res
    kinds = rset.kinds()
    groups = _groups(kinds)
    rec = res["steps"]

    def fig(step):
        return out_dir / "figures" / step if job.get("report", True) else None

    def out(step):
        return out_dir / OUTPUT[step]

    motor = None
    if "fit-motor" in want and _applies("fit-motor", groups):
        if _run_step("fit-motor", lambda: S.fit_motor_step(folder, out("fit-motor"), fig("fit-motor")), rec, out_dir):
            motor = out("fit-motor")
    loaded = _applies("fit-load", groups)
    model = None  # the model the next step builds on: fit-load's, then diagnose's
    if "fit-load" in want and loaded:
        effort_only = not kinds & {"open-loop-step", "loaded-breakaway", "closed-loop"}
        if motor is None and opts.get("fit-load", {}).get("motor"):
            motor = Path(opts["fit-load"]["motor"])
        if motor is None and not effort_only:
            why = (
                "fit-motor failed"
                if any(s["step"] == "fit-motor" for s in rec)
                else "no motor constants: no motor experiments and no options.fit-load.motor"
            )
            _skip("fit-load", why, rec)
        else:
            hold = tuple(opts.get("fit-load", {}).get("holdout", ()))
            if (
                _run_step(
                    "fit-load",
                    lambda: S.fit_load_step(folder, motor, out("fit-load"), hold, fig("fit-load")),
                    rec,
                    out_dir,
                )
                or rec[-1]["status"] == "no answer"
            ):
                model = out("fit-load")  # (no answer: diagnose is what names what the base model lacks)
            if "diagnose" in want:
                if model is None:
                    _skip("diagnose", "fit-load failed", rec)
                else:
                    d = opts.get("diagnose", {})
                    ok = _run_step(
                        "diagnose",
                        lambda: S.diagnose_step(
                            folder,
                            model,
                            out("diagnose"),
                            tuple(d.get("holdout", ())),
                            d.get("max_effects", _default("diagnose", "max_effects")),
                            fig("diagnose"),
                        ),
                        rec,
                        out_dir,
                    )
                    model = out("diagnose") if ok else None  # (later steps never build on a model not adequate)
    if "tune-pid" in want and _applies("tune-pid", groups):
        if model is not None and rec and rec[-1]["step"] == "fit-load" and rec[-1]["status"] == "no answer":
            model = None
        if model is None:
            _skip("tune-pid", "no model: an earlier step failed or was skipped", rec)
        elif rset.rig.linear or ("effort-log" in kinds and motor is None):
            _skip("tune-pid", "the PID tuning needs a voltage-driven rotary motor model", rec, "not-applicable")
        else:
            base = folder if "closed-loop" in kinds else None
            cfg = opts.get("tune-pid", {}).get("config")
            _run_step(
                "tune-pid",
                lambda: S.tune_pid_step(model, out("tune-pid"), Path(cfg) if cfg else None, base, fig("tune-pid")),
                rec,
                out_dir,
            )
    if "calibrate-bench" in want and _applies("calibrate-bench", groups):
        thr = opts.get("calibrate-bench", {}).get("pvc_threshold", _default("calibrate-bench", "pvc_threshold"))
        _run_step(
            "calibrate-bench",
            lambda: S.calibrate_bench_step(folder, out("calibrate-bench"), thr, fig("calibrate-bench")),
            rec,
            out_dir,
        )
    if not rec:
        res.update(
            status="broken",
            error=f"{rset.manifest}: no experiment kind any configured step uses "
            f"(kinds {', '.join(sorted(kinds))}; steps {', '.join(want)})",
            exit_code=1,
        )
    else:
        res["status"] = "failed" if any(s["status"] == "failed" for s in rec) else "ok"
    res["seconds"] = round(time.perf_counter() - t0, 3)
    return res
