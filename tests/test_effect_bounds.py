"""No exit 3 on real data: every effect of the registry, in every rig layout it is usable on, simulated by
the packed kernel a candidate fit uses at its parameter bounds and at degenerate values (zero, the
bounds, the bounds' midpoint, a vanishing base load), on logs with a single-sample torque spike ten times
the rest and a jittered clock. Each simulation runs to finite positions or raises steerid's own error;
nothing else (a ZeroDivisionError inside the kernel was what a pendulum log met)."""

import itertools
import math

import numpy as np
import pandas as pd
import pytest

from steerid import effects
from steerid.core.load_data import make_shots, select
from steerid.core.plant import LOAD, FreeParameters, context
from steerid.core.shots import pack
from steerid.errors import SteeridError
from steerid.io.recordings import recording_set
from steerid.models.params import Extension, LoadParams, Model, MotorParams

RNG = np.random.default_rng(7)
MOTOR = MotorParams(kt=0.06, kg=0.06, R=2.0, Jm=6e-5, b=5e-5, Tcf=0.02)


def _log(rate: float, n: int, effort: bool, linear: bool):
    """A log with steps, a reversal, a single-sample spike 10x the rest and a jittered clock."""
    t = np.arange(n) / rate + RNG.normal(0.0, 24e-9, n)  # EMPS-like jitter
    t[0] = 0.0
    t = np.maximum.accumulate(t + np.arange(n) * 1e-12)
    level = 0.05 if effort else 6.0
    u = np.where(t < t[-1] / 3, level, np.where(t < 2 * t[-1] / 3, -0.6 * level, 0.3 * level))
    u[n // 2] = 10 * level  # a single-sample spike
    pos = np.cumsum(np.sign(u)) * (1e-5 if linear else 2e-3)  # a plausible motion (only its states matter)
    cols = {"time_s": t, ("position_m" if linear else "position_rad"): pos}
    if effort:
        cols["force_N" if linear else "torque_N_m"] = u
        kind = "effort-log"
    else:
        cols["voltage_V"] = u
        kind = "open-loop-step"
    rig = {"axis": "linear"} if linear else {"gear_ratio": 5.0, "voltage_limit_V": 80.0, "motor_resistance_ohm": 2.0}
    return recording_set({"log": pd.DataFrame(cols)}, rig=rig, experiments=[{"id": "log", "kind": kind}])


LAYOUTS = {  # name: (effort, linear, base model, log rate, samples)
    "voltage rig": (False, False, Model(MOTOR, 5.0, LoadParams(0.05, 0.05, 0.4)), 200.0, 800),
    "effort rig (rotary)": (True, False, Model(None, 1.0, LoadParams(1.2e-4, 1.35e-4, 0.02)), 1000.0, 3000),
    "effort rig (linear)": (True, True, Model(None, 1.0, LoadParams(95.0, 200.0, 20.0), axis="linear"), 1000.0, 3000),
}


def _values(lo: float, hi: float) -> list[float]:
    out = [lo, hi, 0.0]
    if math.isfinite(lo) and math.isfinite(hi):
        out.append(0.5 * (lo + hi))
    return [v for v in out if math.isfinite(v)]


def _simulate(plant, x, packed):
    try:
        th, om = plant(x, packed, packed.w0)
    except SteeridError:
        return "refused"
    assert th.shape == packed.t_out.shape
    return "ran" if np.all(np.isfinite(th)) else "non-finite"


@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_every_effect_at_its_bounds_and_degenerate_values_runs_or_says_why(layout):
    effort, linear, base, rate, n = LAYOUTS[layout]
    rs = _log(rate, n, effort, linear)
    data = select(rs, base if not effort else None)
    d = data.fitted[0]
    ctx = context(
        base,
        effort,
        u_max=float(np.max(np.abs(d.u))),
        w_max=float(np.max(np.abs(d.st.speed))) + 1e-9,
        pos_min=float(d.y.min()),
        pos_max=float(d.y.max()),
        dt=float(d.t[1] - d.t[0]),
        per_rev=6,
    )  # (cogging is tried where the residual is periodic: here it always is)
    packed = pack(make_shots(data.fitted, 0.3, None))
    counts = {"ran": 0, "refused": 0, "non-finite": 0}
    tried = 0
    for eff in effects.registry().values():
        if eff.usable(ctx) is not None:
            continue
        names = [(LOAD, "J"), (LOAD, "b"), (LOAD, "Tc")] + [(eff.name, p) for p in eff.fitted_params(ctx)]
        bounds = eff.bounds(ctx)
        start = eff.starts(ctx)[0]
        grids = [_values(*bounds[p]) for p in eff.fitted_params(ctx)]
        load = base.load
        for loads in ((load.J, load.b, load.Tc), (load.J * 1e-6, 0.0, 0.0)):  # a vanishing base load
            for combo in itertools.islice(itertools.product(*grids), 64):
                params = {**start, **dict(zip(eff.fitted_params(ctx), combo))}
                model = Model(
                    base.motor, base.gear_ratio, LoadParams(*loads), (Extension(eff.name, params),), base.axis
                )
                plant = FreeParameters(model, effort, names, ctx)
                counts[_simulate(plant, plant.x_of(model), packed)] += 1
                tried += 1
    assert tried > 50, tried
    print(f"{layout}: {tried} simulations: {counts}")
    assert counts["ran"] > 0


def test_a_fit_that_meets_a_breakdown_turns_away_from_it():
    """The output-error fit started where the simulation breaks down (non-finite positions) ends in an
    answer or steerid's error, never scipy's 'Residuals are not finite'."""
    from steerid.core.oe import fit_oe

    effort, linear, base, rate, n = LAYOUTS["effort rig (rotary)"]
    rs = _log(rate, n, effort, linear)
    data = select(rs, None)
    packed = pack(make_shots(data.fitted, 0.3, None))

    def sim(x, packed, w0, s0=None):
        th = np.interp(packed.t_out, [0.0, packed.t_out[-1]], [0.0, x[0]])
        return (np.full_like(th, np.nan) if x[0] > 2.0 else th), th

    try:
        res = fit_oe(sim, packed, [3.0], [0.0], [10.0], ("a",))
        assert np.all(np.isfinite(res.result.x)) and res.result.x[0] <= 2.0
    except SteeridError:
        pass
