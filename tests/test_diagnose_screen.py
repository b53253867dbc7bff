"""diagnose on a set of many experiments: the candidates' starts and first fits on a screen of every k-th
experiment, polished on all the data, give the answer the unscreened search gives."""

import math

import numpy as np
import pytest

from steerid.core.simexp import SimExperiment, SimSet
from steerid.diagnosis import search
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from steerid.load.fit import fit_load
from support.reference_effects import ref_params, ref_simulate


def _logs(folder, n, seed):
    """``n`` effort logs of 3 s at 1 kHz: torque steps both ways on a motor with friction per direction (0.03 and
    0.003 N m), from the independent reference simulator."""
    rng = np.random.default_rng(seed)
    p = ref_params(Jl=2e-3, bl=1.5e-3, Tcl_pos=0.03, Tcl_neg=0.003, effort=1.0)
    exps = []
    for k in range(n):
        t = np.arange(3000) / 1000.0
        levels = rng.uniform(0.04, 0.15, 3) * rng.choice([-1, 1], 3)
        breaks = np.arange(3) * 1.0
        th = ref_simulate(t, breaks, levels, p, 0.0, 2e-5, 0.0)
        tq = levels[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 5e-4, t.shape)
        exps.append(SimExperiment(f"ops-{k:02d}", "effort-log", f"logs/ops-{k:02d}.csv",
                                  {"time_s": t, "position_counts": np.floor(th * 4096 / (2 * math.pi)).astype(np.int64),
                                   "torque_N_m": tq}))
    write_set(SimSet(f"{n}-logs", {"gear_ratio": 1.0, "encoder_counts_per_rev": 4096}, tuple(exps)), folder)
    return folder


@pytest.mark.slow
def test_a_screened_search_names_what_the_full_search_names(tmp_path, monkeypatch):
    rset = read_set(_logs(tmp_path / "logs", search.SCREEN_MIN_EXPS, 3))
    model = fit_load(rset).model
    lines = []
    screened = search.diagnose(rset, model, max_effects=1, progress=lines.append)
    assert any("of the screen's experiments" in ln for ln in lines)          # (the screened path was taken)
    monkeypatch.setattr(search, "SCREEN_MIN_EXPS", 10**6)
    full = search.diagnose(rset, model, max_effects=1)
    # a constant load and friction per direction are the same torque here: either, the other tied
    named = {screened.cause, *screened.rounds[0].ties}
    assert screened.cause in ("asymmetric-friction", "constant-load") and named == {full.cause, *full.rounds[0].ties}
    for s_c, f_c in zip(sorted(screened.rounds[0].candidates, key=lambda c: c.name),
                        sorted(full.rounds[0].candidates, key=lambda c: c.name)):
        assert s_c.name == f_c.name and s_c.status == f_c.status
        if s_c.name in named:
            for k, v in f_c.parameters.items():
                assert abs(s_c.parameters[k] - v) <= 1e-3 * abs(v) + 3 * f_c.std[k], (s_c.name, k)
    assert abs(screened.after - full.after) <= 0.02 * full.after
