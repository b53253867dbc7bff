"""A fit's simulation at its answer (core.oe.fit_oe, predict) is the solver's last trial point where that point is
the answer: the same positions and speeds to the bit as a simulation run anew, and not run a second time."""

import numpy as np
import pandas as pd
import pytest

from steerid.core import threads
from steerid.core.load_data import make_shots, select
from steerid.core.oe import fit_oe, predict
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.core.shots import pack
from steerid.io.recordings import recording_set
from steerid.models.params import LoadParams, Model

RATE = 1000.0


def _plant_and_packed():
    rng = np.random.default_rng(8)
    frames, exps = {}, []
    for k in range(3):
        t = np.arange(1500) / RATE
        u = rng.uniform(-0.06, 0.06, 4)[np.minimum((t / t[-1] * 4).astype(int), 3)]
        pos = np.cumsum(np.cumsum(u)) * 1e-4 + rng.normal(0.0, 1e-4, t.size)
        frames[f"log{k}"] = pd.DataFrame({"time_s": t, "position_rad": pos, "torque_N_m": u})
        exps.append({"id": f"log{k}", "kind": "effort-log"})
    data = select(recording_set(frames, rig={}, experiments=exps), None).fitted
    packed = pack(make_shots(data, 0.3, None, 2))
    model = Model(None, 1.0, LoadParams(1.2e-4, 1.35e-4, 0.02), ())
    d = data[0]
    ctx = context(model, True, u_max=0.06, w_max=float(np.max(np.abs(d.st.speed))) + 1e-9, dt=1.0 / RATE)
    plant = FreeParameters(model, True, [(LOAD, "J"), (LOAD, "b"), (LOAD, "Tc")], ctx)
    return plant, packed, plant.x_of(model)


@pytest.mark.parametrize("n_threads", [1, 2])
def test_the_answers_simulation_is_the_solvers_own(monkeypatch, n_threads):
    monkeypatch.setattr(threads, "n_threads", lambda: n_threads)
    monkeypatch.setattr(threads, "_POOLS", {})
    plant, packed, x0 = _plant_and_packed()
    calls = []

    def sim(x, p, w0, s0=None):
        calls.append(1)
        return plant(x, p, w0, s0)

    f = fit_oe(sim, packed, x0 * 1.3, np.zeros(3), np.full(3, np.inf), ("J", "b", "Tc"))
    th, om = plant(f.result.x, packed, f.w0, f.s0)
    assert np.array_equal(f.theta, th) and np.array_equal(f.speed, om)
    if n_threads == 2:  # (the Jacobian's columns on the other threads: the last trial point is the answer)
        assert len(calls) == f.nfev
    calls.clear()
    th_p, om_p, w0_p, s0_p = predict(sim, packed, f.result.x)
    again = plant(f.result.x, packed, w0_p, s0_p)
    assert np.array_equal(th_p, again[0]) and np.array_equal(om_p, again[1])
