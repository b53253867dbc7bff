"""batch.yaml: which steps run, their options, and the checks that fail a set.

::

    steps: [fit-motor, fit-load, diagnose, tune-pid, calibrate-bench]   # default: all
    workers: 2                                  # default: the machine's cores
    options:
      fit-load: {motor: refs/motor.yaml}        # for sets without motor experiments
      diagnose: {max_effects: 1}
      tune-pid: {config: tune.yaml}
      calibrate-bench: {pvc_threshold: 0.05}
    checks:
      fit-motor:
        reference: refs/motor.yaml              # a file of the step's schema
        within_pct: {motor.K: 3, motor.kt: 3}   # |value / reference - 1| <= pct
      diagnose:
        allowed_causes: [none]                  # "finds no new effect"
        accept_no_answer: false                 # true: a diagnosis not adequate (exit 1) is the expected answer
      tune-pid:
        max: {metrics.rise_time_s: 0.5}
        min: {...}
    sets:                                       # overrides for sets whose name matches a glob
      "rig-b*": {checks: {...}, options: {...}, steps: [...]}

Paths are relative to the config file. Keys are dotted paths into the step's YAML output; a
physical figure ``{value, unit}`` is compared by its value.
"""

from __future__ import annotations

import copy
import fnmatch
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..steps import STEPS
from ..errors import InputError

BATCH_STEPS = tuple(name for name, step in STEPS.items() if step.spec.batch)  # in pipeline order
OPTIONS = {name: {o.name: o for o in STEPS[name].spec.options if o.batch} for name in BATCH_STEPS}
"""batch.yaml's ``options.<step>`` keys: each step's declared options that batch may set (result.StepOption)."""
CHECK_KEYS = {"reference", "within_pct", "min", "max", "allowed_causes", "accept_no_answer"}


@dataclass(frozen=True)
class SetConfig:
    """The configuration one set runs with (paths resolved)."""

    steps: tuple[str, ...] = BATCH_STEPS
    options: dict[str, dict[str, Any]] = field(default_factory=dict)
    checks: dict[str, dict[str, Any]] = field(default_factory=dict)


@dataclass(frozen=True)
class BatchConfig:
    """batch.yaml as parsed.

    Attributes
    ----------
    path : Path | None
        The file it was read from (None: the defaults).
    workers : int | None
        Sets run in parallel (None: the machine's cores).
    base : SetConfig
        The steps, options and checks every set gets.
    sets : tuple[tuple[str, dict], ...]
        (name pattern, overrides) in the file's order; :meth:`for_set` applies them.
    """

    path: Path | None = None
    workers: int | None = None
    base: SetConfig = field(default_factory=SetConfig)
    sets: tuple[tuple[str, dict], ...] = ()

    def for_set(self, name: str) -> SetConfig:
        """The steps, options and checks for the set ``name``: the base ones with every matching pattern's overrides, in
        order."""
        steps, options, checks = self.base.steps, copy.deepcopy(self.base.options), copy.deepcopy(self.base.checks)
        for pattern, over in self.sets:
            if fnmatch.fnmatch(name, pattern):
                steps = over.get("steps", steps)
                for k, v in over.get("options", {}).items():
                    options.setdefault(k, {}).update(v)
                checks.update(over.get("checks", {}))
        return SetConfig(tuple(steps), options, checks)


def _at(f: str, *path: str) -> str:
    """``file: key 'a.b.c'``, the way every batch.yaml error names where it is."""
    return f"{f}: key '{'.'.join(path)}'"


def _steps(v: Any, where: str) -> tuple[str, ...]:
    if not isinstance(v, list) or not all(isinstance(s, str) for s in v):
        raise InputError(f"{where}: a list of step names expected ({', '.join(BATCH_STEPS)})")
    bad = [s for s in v if s not in BATCH_STEPS]
    if bad:
        raise InputError(f"{where}: unknown step '{bad[0]}' (steps: {', '.join(BATCH_STEPS)})")
    return tuple(v)


def _options(v: Any, f: str, path: tuple, root: Path) -> dict:
    if not isinstance(v, dict):
        raise InputError(f"{_at(f, *path)}: a mapping of step -> options expected")
    out = {}
    for step, opts in v.items():
        if step not in BATCH_STEPS:
            raise InputError(f"{_at(f, *path, step)}: unknown step (steps: {', '.join(BATCH_STEPS)})")
        if not isinstance(opts, dict):
            raise InputError(f"{_at(f, *path, step)}: a mapping expected")
        for k in opts:
            if k not in OPTIONS[step]:
                known = ", ".join(sorted(OPTIONS[step])) or "none"
                raise InputError(f"{_at(f, *path, step, k)}: not an option of {step} (options: {known})")
        o = {}
        for k, value in opts.items():
            opt = OPTIONS[step][k]
            if value is None:
                raise InputError(f"{_at(f, *path, step, k)}: a value expected (leave the key out for its default)")
            o[k] = opt.check(value, _at(f, *path, step, k))
            if opt.kind == "path":
                p = (root / str(value)).resolve()
                if not p.is_file():
                    raise InputError(f"{_at(f, *path, step, k)}: file {p} does not exist")
                o[k] = str(p)
        out[step] = o
    return out


def _number_map(v: Any, where: str) -> dict[str, float]:
    if not isinstance(v, dict) or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v.values()):
        raise InputError(f"{where}: a mapping of output key -> number expected")
    return {str(k): float(x) for k, x in v.items()}


def _checks(v: Any, f: str, path: tuple, root: Path) -> dict:
    if not isinstance(v, dict):
        raise InputError(f"{_at(f, *path)}: a mapping of step -> checks expected")
    out = {}
    for step, c in v.items():
        w = (*path, step)
        if step not in BATCH_STEPS:
            raise InputError(f"{_at(f, *w)}: unknown step (steps: {', '.join(BATCH_STEPS)})")
        if not isinstance(c, dict):
            raise InputError(f"{_at(f, *w)}: a mapping expected")
        bad = sorted(set(c) - CHECK_KEYS)
        if bad:
            raise InputError(f"{_at(f, *w, bad[0])}: not a check (checks: {', '.join(sorted(CHECK_KEYS))})")
        cc: dict[str, Any] = {}
        if "within_pct" in c:
            if "reference" not in c:
                raise InputError(f"{_at(f, *w, 'within_pct')}: needs a 'reference' file")
            cc["within_pct"] = _number_map(c["within_pct"], _at(f, *w, "within_pct"))
        if "reference" in c:
            p = (root / str(c["reference"])).resolve()
            if not p.is_file():
                raise InputError(f"{_at(f, *w, 'reference')}: file {p} does not exist")
            cc["reference"] = str(p)
        for k in ("min", "max"):
            if k in c:
                cc[k] = _number_map(c[k], _at(f, *w, k))
        if "allowed_causes" in c:
            a = c["allowed_causes"]
            if not isinstance(a, list) or not all(isinstance(x, str) for x in a):
                raise InputError(f"{_at(f, *w, 'allowed_causes')}: a list of effect names (or none) expected")
            if step != "diagnose":
                raise InputError(f"{_at(f, *w, 'allowed_causes')}: a check of diagnose only")
            cc["allowed_causes"] = list(a)
        if "accept_no_answer" in c:
            if not isinstance(c["accept_no_answer"], bool):
                raise InputError(f"{_at(f, *w, 'accept_no_answer')}: true or false expected")
            cc["accept_no_answer"] = c["accept_no_answer"]
        out[step] = cc
    return out


TOP = {"steps", "workers", "options", "checks", "sets"}


def _block(doc: dict, f: str, path: tuple, root: Path) -> dict:
    out: dict = {}
    if "steps" in doc:
        out["steps"] = _steps(doc["steps"], _at(f, *path, "steps"))
    if "options" in doc:
        out["options"] = _options(doc["options"], f, (*path, "options"), root)
    if "checks" in doc:
        out["checks"] = _checks(doc["checks"], f, (*path, "checks"), root)
    return out


def parse_batch_config(doc: Any, path: Path | None) -> BatchConfig:
    """Validate a batch.yaml document; every error names the file and the key."""
    where = str(path) if path else "batch config"
    if doc is None:
        return BatchConfig(path)
    if not isinstance(doc, dict):
        raise InputError(f"{where}: a mapping expected")
    bad = sorted(set(doc) - TOP)
    if bad:
        raise InputError(f"{where}: key '{bad[0]}': unknown (keys: {', '.join(sorted(TOP))})")
    root = path.parent if path else Path.cwd()
    b = _block(doc, where, (), root)
    base = SetConfig(b.get("steps", BATCH_STEPS), b.get("options", {}), b.get("checks", {}))
    workers = doc.get("workers")
    if workers is not None and (not isinstance(workers, int) or isinstance(workers, bool) or workers < 1):
        raise InputError(f"{where}: key 'workers': a positive whole number expected, not {workers!r}")
    sets = []
    raw = doc.get("sets") or {}
    if not isinstance(raw, dict):
        raise InputError(f"{where}: key 'sets': a mapping of name glob -> overrides expected")
    for pattern, over in raw.items():
        if not isinstance(over, dict):
            raise InputError(f"{_at(where, 'sets', str(pattern))}: a mapping expected")
        bad = sorted(set(over) - {"steps", "options", "checks"})
        if bad:
            raise InputError(f"{_at(where, 'sets', str(pattern), bad[0])}: unknown (keys: checks, options, steps)")
        sets.append((str(pattern), _block(over, where, ("sets", str(pattern)), root)))
    return BatchConfig(path, workers, base, tuple(sets))
