"""The inverse-dynamics start of a structure (diagnosis/linear_start.py) on data from the independent reference:
friction per direction in both parts on torque steps, a pendulum under gravity. A start, not a fit: within 10 %."""

import numpy as np
import pytest

from steerid.core.load_data import select
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.diagnosis.linear_start import structure_start
from steerid.io.recordings import read_set
from steerid.io.writeset import write_set
from steerid.models.params import Model

from support.real_like import pendulum_set, torque_step_set


def _plant(rset, names):
    data = select(rset, None)
    y = np.concatenate([d.y for d in data.fitted])
    base = Model(motor=None, axis="rotary")
    ctx = context(base, True, u_max=1.0, w_max=100.0, pos_min=float(y.min()), pos_max=float(y.max()))
    from steerid import effects

    pn = [(LOAD, "J")] + [
        (LOAD, k) for k in ("b", "Tc") if not any(getattr(effects.get(e), f"replaces_{k.lower()}") for e in names)
    ]
    for e in names:
        pn += [(e, p) for p in effects.get(e).params]
    return data.fitted, FreeParameters(base, True, pn, ctx)


def test_friction_per_direction_in_both_parts(tmp_path):
    sim, pl = torque_step_set(2, replicates=1, rate=500.0, duration=12.0)
    write_set(sim, tmp_path / sim.name)
    data, plant = _plant(read_set(tmp_path / sim.name), ["asymmetric-friction", "asymmetric-viscous"])
    x = dict(zip([n for _, n in plant.names], structure_start(plant, data)))
    assert x["J"] == pytest.approx(pl["J"], rel=0.1)
    assert x["coulomb_pos"] == pytest.approx(pl["tc_pos"], rel=0.1)
    assert x["viscous_pos"] == pytest.approx(pl["b_pos"], rel=0.1)
    assert x["viscous_neg"] == pytest.approx(pl["b_neg"], rel=0.1)
    assert x["coulomb_neg"] == pytest.approx(pl["tc_neg"], abs=0.1 * pl["tc_pos"])  # 3 mN m: within 10 % of Tc+


def test_a_pendulum_with_spiky_torque(tmp_path):
    sim, pl = pendulum_set(0)
    write_set(sim, tmp_path / sim.name)
    data, plant = _plant(read_set(tmp_path / sim.name), ["gravity"])
    x = dict(zip([n for _, n in plant.names], structure_start(plant, data)))
    assert x["J"] == pytest.approx(pl["J"], rel=0.1)
    assert x["gravity_torque"] == pytest.approx(pl["G"], rel=0.1)
    assert abs(x["zero_angle"] - pl["zero"]) < 0.1


def test_not_linear_in_its_parameters_gives_no_start(tmp_path):
    sim, _ = pendulum_set(0, rates=(300.0,), duration=4.0)
    write_set(sim, tmp_path / sim.name)
    data, plant = _plant(read_set(tmp_path / sim.name), ["dead-time"])
    assert structure_start(plant, data) is None
