"""One recording set through the pipeline, in whichever process runs it (local pool or a Dask worker).

``run_set`` takes and returns plain dictionaries so that any executor can ship them. A step that
fails is recorded with its message and exit status; the steps that needed it are skipped.
"""

from __future__ import annotations

import inspect
import time
import traceback
from pathlib import Path

from ..core.recording import KINDS
from ..errors import SteeridError

from ..steps import STEPS
from .config import BATCH_STEPS

OUTPUT = {name: s.output for name, s in STEPS.items()}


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


def _input(inp, produced: dict, opts: dict, kinds: set[str], out_dir: Path) -> tuple[Path | None, str | None]:
    """A declared input of a step (result.StepInput): (its file, None), or (None, why the step is skipped). The
    first of its source steps that ran on the set gives it (where that step answered, or gave no answer the input
    accepts); where none ran, the batch option of the same name; a set without the kinds that need it goes
    without."""
    ran = [s for s in inp.steps if s in produced]
    if ran:
        e = produced[ran[0]]
        if e["status"] == "ok" or (inp.no_answer and e["status"] == "no answer"):
            return out_dir / OUTPUT[ran[0]], None
    if opts.get(inp.name):
        return Path(opts[inp.name]), None
    if inp.needed_by and not kinds & set(inp.needed_by):
        return None, None
    if ran:
        status = produced[ran[0]]["status"]
        return None, f"no {inp.name}: {ran[0]} {status}"
    return None, f"no {inp.name}: no step writing it ({', '.join(inp.steps)}) ran and no option '{inp.name}'"


def _run_declared(name, folder, rset, kinds, all_opts, produced, rec, out_dir, report) -> None:
    """Run step ``name`` on the set as its declaration says: its inputs from the steps before it, its options from
    batch.yaml (or their declared defaults), its output and figures in the set's folder of results."""
    step, opts = STEPS[name], all_opts.get(name, {})
    kwargs = {}
    for inp in step.spec.inputs:
        path, why = _input(inp, produced, opts, kinds, out_dir)
        if why is not None:
            _skip(name, why, rec)
            produced[name] = rec[-1]
            return
        kwargs[inp.name] = path
    if step.not_applicable is not None:
        # (a motor file at hand: fit-motor's answer, or the one batch.yaml gives fit-load)
        have_motor = produced.get("fit-motor", {}).get("status") == "ok" or bool(
            all_opts.get("fit-load", {}).get("motor")
        )
        why = step.not_applicable(rset, kinds, have_motor)
        if why is not None:
            _skip(name, why, rec, "not-applicable")
            produced[name] = rec[-1]
            return
    inputs = {i.name for i in step.spec.inputs}
    for o in step.spec.options:
        if o.batch and o.name not in inputs:
            v = opts.get(o.name, o.default)
            kwargs[o.name] = tuple(v or ()) if o.kind == "ids" else Path(v) if o.kind == "path" and v else v
    if step.from_set is not None:
        kwargs.update(step.from_set(folder, kinds))
    params = inspect.signature(step.runner).parameters
    if "set_path" in params:
        kwargs["set_path"] = folder
    kwargs["out"] = out_dir / OUTPUT[name]
    kwargs["report"] = out_dir / "figures" / name if report else None
    _run_step(name, lambda: step.runner(**kwargs), rec, out_dir)
    produced[name] = rec[-1]


def run_set(job: dict) -> dict:
    """Run the steps of one set. ``job``: name, folder, out, steps, options, report (bool)."""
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

    produced: dict[str, dict] = {}  # each step run on this set by name: its record entry
    for name in BATCH_STEPS:
        if name in want and _applies(name, groups):
            _run_declared(name, folder, rset, kinds, opts, produced, rec, out_dir, job.get("report", True))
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
