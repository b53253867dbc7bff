"""A candidate's starts judged on the shots in parts (core.shots.parts, diagnosis.search._sse_below): every part
simulates exactly as its shots do within the whole, the parts' SSE is the whole's, and a start is given up only
once its SSE passes the bound (so the same start wins as with the whole SSE)."""

import numpy as np
import pandas as pd
import pytest

from steerid.core.load_data import make_shots, select
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.core.shots import parts, pack
from steerid.diagnosis.search import _sse, _sse_below
from steerid.io.recordings import recording_set
from steerid.models.params import Extension, LoadParams, Model

RATE = 1000.0


def _set(n_exp=5, n=2500, seed=4):
    """Effort logs of torque steps of several levels and signs."""
    rng = np.random.default_rng(seed)
    frames, exps = {}, []
    for k in range(n_exp):
        t = np.arange(n) / RATE
        levels = rng.uniform(-0.06, 0.06, 5)
        u = levels[np.minimum((t / t[-1] * 5).astype(int), 4)]
        pos = np.cumsum(np.cumsum(u)) * 1e-4 + rng.normal(0.0, 1e-4, n)
        frames[f"log{k}"] = pd.DataFrame({"time_s": t, "position_rad": pos, "torque_N_m": u})
        exps.append({"id": f"log{k}", "kind": "effort-log"})
    return recording_set(frames, rig={}, experiments=exps)


@pytest.fixture(scope="module")
def judged():
    rs = _set()
    data = select(rs, None).fitted
    packed = pack(make_shots(data, 0.3, None, 3))  # windows chained three at a time, then a fresh speed
    base = Model(None, 1.0, LoadParams(1.2e-4, 1.35e-4, 0.02), (Extension("dead-time", {"delay": 0.004}),))
    d = data[0]
    ctx = context(
        base,
        True,
        u_max=0.06,
        w_max=float(np.max(np.abs(d.st.speed))) + 1e-9,
        pos_min=float(d.y.min()),
        pos_max=float(d.y.max()),
        dt=1.0 / RATE,
    )
    names = [(LOAD, "J"), (LOAD, "b"), (LOAD, "Tc"), ("gravity", "gravity_torque"), ("gravity", "zero_angle")]
    model = Model(
        None,
        1.0,
        LoadParams(1.2e-4, 1.35e-4, 0.02),
        (Extension("dead-time", {"delay": 0.004}), Extension("gravity", {"gravity_torque": 0.01, "zero_angle": 0.3})),
    )
    plant = FreeParameters(model, True, names, ctx)
    return packed, plant, plant.x_of(model)


def test_every_part_simulates_as_within_the_whole(judged):
    packed, plant, x = judged
    ps = parts(packed, 4)
    assert 2 <= len(ps) <= 4
    assert sum(len(p.shots) for p in ps) == len(packed.shots)
    assert all(p.chain[0] == 0 for p in ps)  # (each part starts afresh)
    assert (packed.chain == 1).any()  # (the set has windows that continue the one before)
    th, om = plant(x, packed, packed.w0)
    th_p = np.concatenate([plant(x, p, p.w0)[0] for p in ps])
    om_p = np.concatenate([plant(x, p, p.w0)[1] for p in ps])
    np.testing.assert_array_equal(th_p, th)
    np.testing.assert_array_equal(om_p, om)
    np.testing.assert_array_equal(np.concatenate([p.y for p in ps]), packed.y)
    assert sum(p.n_free for p in ps) == packed.n_free


def test_the_parts_sse_is_the_wholes_and_a_worse_start_is_given_up(judged):
    packed, plant, x = judged
    ps = parts(packed, 4)
    whole = _sse(plant, x, packed)
    assert _sse_below(plant, x, ps, packed.y, np.inf) == pytest.approx(whole, rel=1e-12)
    assert _sse_below(plant, x, ps, packed.y, whole) == pytest.approx(whole, rel=1e-12)  # (a tie: in full)
    calls = []

    def counted(*a, **k):
        calls.append(1)
        return plant(*a, **k)

    counted.names = plant.names
    below = _sse_below(counted, x, ps, packed.y, 1e-3 * whole)
    assert below > 1e-3 * whole and len(calls) < len(ps)


def test_one_part_or_one_fresh_shot_is_the_whole(judged):
    packed, _, _ = judged
    assert parts(packed, 1) == (packed,)
    single = pack(packed.shots[:1])
    assert parts(single, 4) == (single,)
