"""The batch front door: discover, skip what did not change, run the rest in parallel, check.

Sets run on a ``concurrent.futures`` executor: in this process (one worker), a local process pool
(several), or a Dask cluster given its scheduler address (``Client(address).get_executor()``),
the same ``run_set`` either way. For a cluster, DIR and OUT must be paths every worker sees.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import shutil
import warnings
from concurrent.futures import Executor, Future, ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Callable

from ..version import __version__
from ..core.cluster import dask_executor
from ..errors import InputError, NoAnswerError
from ..io.atomic import atomic_write_text, exclusive, replace_dir, staged_dir
from ..io.outputs import claim_dir, mark
from .checks import evaluate
from .config import BatchConfig
from .discover import code_fingerprint, content_hash, find_sets
from .worker import run_set

STATE = "batch-state.json"


class _Inline(Executor):
    """Runs each job when it is submitted (one worker: no pool, no pickling)."""

    def submit(self, fn, /, *args, **kwargs):
        f: Future = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # pragma: no cover - run_set catches what it can
            f.set_exception(exc)
        return f


def make_executor(workers: int, scheduler: str | None) -> tuple[Executor, Callable[[], None], str]:
    """(executor, close, description)."""
    if scheduler:
        return dask_executor(scheduler)
    if workers <= 1:
        return _Inline(), lambda: None, "1 worker (this process)"
    # spawn: a fresh interpreter per worker, never a fork of a process that runs a progress thread
    # (each with its share of the cores for its own threads: core/threads.py)
    share = str(max(1, (os.cpu_count() or 1) // workers))
    pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_threads_each,
        initargs=(share,),
    )
    return pool, pool.shutdown, f"{workers} local worker processes"


def _threads_each(share: str) -> None:
    """A worker process's steerid threads: its share of the cores, unless the user set STEERID_THREADS; and no
    warnings on its stderr (each set's warnings are in its summary, as on the command line)."""
    os.environ.setdefault("STEERID_THREADS", share)
    warnings.filterwarnings("ignore")


def run_batch(
    root: Path,
    out: Path,
    config: BatchConfig,
    workers: int | None = None,
    scheduler: str | None = None,
    force: bool = False,
    report: bool = True,
    progress: Callable[[str, dict, int, int], None] | None = None,
    started: Callable[[int, int, str], None] | None = None,
) -> dict:
    """Run every set below ``root``; returns the summary (also what summary.json holds)."""
    given = Path(out)
    root, out = Path(root).resolve(), Path(out).resolve()
    if not root.is_dir():
        raise InputError(f"{root}: not a folder")
    claim_dir(given, [root, config.path], option="-o/--out")
    mark(out)
    with exclusive(out, given):
        return _run(root, out, config, workers, scheduler, force, report, progress, started)


def _run(root: Path, out: Path, config: BatchConfig, workers, scheduler, force, report, progress, started) -> dict:
    sets = find_sets(root, skip=(out,))
    if not sets:
        raise NoAnswerError(f"{root}: no recording set (no manifest.yaml) below this folder")
    names = [s.name for s in sets]
    workers = workers or config.workers or os.cpu_count() or 1
    jobs, results, cached = {}, {}, set()
    for s in sets:
        cfg = config.for_set(s.name)
        settings = {"steps": list(cfg.steps), "options": cfg.options, "report": report}
        h = content_hash(s, settings)
        state = out / s.name / STATE
        prev = _read_state(state)
        if not force and prev is not None and prev.get("hash") == h:
            results[s.name] = prev["result"]
            cached.add(s.name)
            continue
        # the set runs in a staging folder beside its result folder, swapped in when it has finished: a run
        # killed half-way leaves the last finished result (or nothing) and a staging folder the next run sweeps
        stage = staged_dir(out / s.name)
        jobs[s.name] = (
            {
                "name": s.name,
                "folder": str(s.folder),
                "out": str(stage),
                "steps": list(cfg.steps),
                "options": cfg.options,
                "report": report,
            },
            h,
        )
    done = len(cached)
    engine = "nothing to run (every set unchanged)"
    if jobs:
        ex, close, engine = make_executor(min(workers, len(jobs)) if not scheduler else workers, scheduler)
        if started:
            started(len(sets), done, engine)

        def finish(name: str, h: str, f: Future) -> None:
            nonlocal done
            try:
                r = f.result()
            except Exception as exc:  # a worker died or the cluster lost it
                r = {
                    "name": name,
                    "status": "broken",
                    "steps": [],
                    "seconds": 0.0,
                    "exit_code": 3,
                    "error": f"the worker running this set failed ({type(exc).__name__}: {exc})",
                }
            results[name] = r
            stage = Path(jobs[name][0]["out"])
            stage.mkdir(parents=True, exist_ok=True)
            atomic_write_text(
                stage / STATE,
                json.dumps({"hash": h, "steerid": code_fingerprint(), "result": r}, indent=1, sort_keys=True),
            )
            _rebase_headers(stage, out / name)
            replace_dir(stage, out / name)
            done += 1
            if progress:
                progress(name, r, done, len(sets))

        try:
            if isinstance(ex, _Inline):  # one set after the other, each one committed when it is done
                for name, (job, h) in jobs.items():
                    finish(name, h, ex.submit(run_set, job))
            else:
                futs = {ex.submit(run_set, job): (name, h) for name, (job, h) in jobs.items()}
                for f in as_completed(futs):
                    finish(*futs[f], f)
        finally:
            close()
            for job, _ in jobs.values():  # sets that never finished (an exception stopped the run)
                shutil.rmtree(job["out"], ignore_errors=True)
    elif started:
        started(len(sets), done, engine)
    summary_sets = []
    for s in sets:
        r = results[s.name]
        cfg = config.for_set(s.name)
        checks = evaluate(r, cfg.checks, out / s.name) if r.get("status") != "broken" else []
        if r.get("status") == "broken":
            status = "broken"
        elif r.get("status") == "failed" or not all(c["passed"] for c in checks):
            status = "fail"
        else:
            status = "pass"
        summary_sets.append(
            {
                "name": s.name,
                "folder": str(s.folder),
                "status": status,
                "cached": s.name in cached,
                "result": r,
                "checks": checks,
            }
        )
    counts = {k: sum(x["status"] == k for x in summary_sets) for k in ("pass", "fail", "broken")}
    return {
        "steerid": __version__,
        "root": str(root),
        "out": str(out),
        "engine": engine,
        "config": str(config.path) if config.path else None,
        "sets": summary_sets,
        "counts": counts,
        "cached": len(cached),
        "order": names,
    }


def _rebase_headers(stage: Path, final: Path) -> None:
    """The comment lines atop the set's YAML files name their inputs: name them where they will be."""
    for f in stage.glob("*.yaml"):
        text = f.read_text(encoding="utf-8")
        lines = text.splitlines(keepends=True)
        n = next((i for i, line in enumerate(lines) if not line.startswith("#")), len(lines))
        head = "".join(lines[:n])
        if str(stage) in head:
            atomic_write_text(f, head.replace(str(stage), str(final)) + "".join(lines[n:]))


def _read_state(path: Path) -> dict | None:
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and "result" in doc and "hash" in doc else None
