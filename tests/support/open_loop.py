"""An open-loop step and a loaded break-away ramp on a reference plant (tests/support/reference_sets.py's
draw_plant), from the independent reference simulator: the voltage logged with 20 mV of noise, the encoder floored.
Shared by the next-experiment tests."""

import math

import numpy as np

from steerid.core.simexp import SimExperiment
from .reference_effects import ref_params, ref_simulate
from .reference_sets import CPR

RATE = 200.0


def step(plant: dict, eid: str, seq, theta0: float, rng) -> SimExperiment:
    """One open-loop step on the reference plant: voltage with 20 mV of noise, the encoder floored."""
    starts = np.concatenate([[0.0], np.cumsum([d for _, d in seq])])
    t = np.arange(int(round(starts[-1] * RATE)) + 1) / RATE
    breaks = t[np.minimum(np.searchsorted(t, starts[:-1] - 1e-12), len(t) - 1)]
    vals = np.array([float(v) for v, _ in seq])
    th = ref_simulate(t, breaks, vals, ref_params(**plant["params"]), plant["delay"], plant["h"], theta0)
    logged = vals[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 0.02, t.shape)
    return SimExperiment(
        eid,
        "open-loop-step",
        f"loaded/{eid}.csv",
        {"time_s": t, "voltage_V": logged, "position_counts": np.floor(th * CPR / (2 * math.pi)).astype(np.int64)},
    )


def ramp(
    plant: dict, eid: str, rate_v: float, duration: float, theta0: float, rng, vmax: float = 24.0
) -> SimExperiment:
    """A loaded break-away ramp on the reference plant: from rest at ``theta0`` the voltage ``rate_v`` t (either
    sign, clamped at ``vmax``) for ``duration`` s, logged with 20 mV of noise, the encoder floored."""
    t = np.arange(int(round(duration * RATE)) + 1) / RATE
    v = np.clip(rate_v * t, -vmax, vmax)
    th = ref_simulate(t, t, v, ref_params(**plant["params"]), plant["delay"], plant["h"], theta0)
    return SimExperiment(
        eid,
        "loaded-breakaway",
        f"loaded/{eid}.csv",
        {
            "time_s": t,
            "voltage_V": v + rng.normal(0, 0.02, t.shape),
            "position_counts": np.floor(th * CPR / (2 * math.pi)).astype(np.int64),
        },
    )
