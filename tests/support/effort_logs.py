"""Effort logs of a motor with friction per direction (the second measured rig) from the independent reference
simulator: torque steps at operating points in both directions, logged at 1 kHz (the benchmarks' twelve and 120
logs, the screened-diagnose test's 24)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from steerid.core.simexp import SimExperiment, SimSet
from steerid.io.writeset import write_set
from .reference_effects import ref_params, ref_simulate


def effort_logs(folder: Path, n: int, seed: int, steps: int, step_s: float, truth: dict | None = None) -> Path:
    """``n`` logs of ``steps`` torque levels held ``step_s`` each (0.04-0.15 N m, random signs; 5e-4 N m of torque
    noise, a 4096-count encoder) written as a recording set at ``folder``; the first logs are the same whatever
    ``n``. ``truth`` overrides the reference plant's parameters (reference_effects.NAMES)."""
    rng = np.random.default_rng(seed)
    p = ref_params(**{"Jl": 2e-3, "bl": 1.5e-3, "Tcl_pos": 0.03, "Tcl_neg": 0.003, "effort": 1.0, **(truth or {})})
    exps = []
    for k in range(n):
        t = np.arange(int(round(steps * step_s * 1000))) / 1000.0
        levels = rng.uniform(0.04, 0.15, steps) * rng.choice([-1, 1], steps)
        breaks = np.arange(steps) * step_s
        th = ref_simulate(t, breaks, levels, p, 0.0, 2e-5, 0.0)
        tq = levels[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 5e-4, t.shape)
        exps.append(
            SimExperiment(
                f"ops-{k:02d}",
                "effort-log",
                f"logs/ops-{k:02d}.csv",
                {
                    "time_s": t,
                    "position_counts": np.floor(th * 4096 / (2 * math.pi)).astype(np.int64),
                    "torque_N_m": tq,
                },
            )
        )
    write_set(SimSet(f"{n}-effort-logs", {"gear_ratio": 1.0, "encoder_counts_per_rev": 4096}, tuple(exps)), folder)
    return folder
