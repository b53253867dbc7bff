"""Slow ramps through zero speed (``loaded-breakaway``) as next-experiment's candidates for separating causes.

A ramp from rest at a chosen place in the steering range, the voltage raised at a constant rate until the
steering breaks away and a little beyond, measures the static torque there: friction plus whatever the load
does at that position (a spring's pull, gravity's, a constant load's) in that direction. Two causes that an
open-loop step hardly tells apart over a short travel (a constant load and a spring whose centre lies far away;
gravity and a spring) differ in that torque from one end of the travel to the other, and a ramp at that end
shows it as a shifted break-away. diagnose fits the loaded break-away ramps with the other experiments
(docs/diagnose.md), so the separation a ramp is predicted to show is the one diagnose will see.

fit-load takes a ramp for Tc's start and its break-away check only, not into its output-error fit, so a ramp
adds nothing to the load parameters' predicted standard errors (its information there is zero): the ramps are
candidates for the pairs of causes only (:mod:`.discriminate`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.idim import states
from ..core.load_data import ExpData
from ..core.plant import simulate_model
from ..core.recording import Recording
from ..models.params import Model

PLACES = (0.0, 0.5, 1.0)  # where in the travel (inside its margins) a ramp starts
BREAK_S = (1.0, 2.0, 4.0)  # the rate: the model's sliding friction reached after this long
OVER = 1.3  # the ramp runs to this many times the model's break-away time ...
AFTER_S = 0.3  # ... and this much longer (simulate's default length of a loaded-breakaway)
RAMP_REST_S = 0.1  # a ramp whose axis moves this early did not start at rest there
MIN_COUNTS = 20  # the move that marks the break-away, in encoder counts


def ramp_data(model: Model, ramp: float, start: float, rate: float, vmax: float, duration: float, eid: str) -> ExpData:
    """A loaded break-away ramp as the fit would see it: the model's noise-free response from rest at ``start``
    (motor-shaft rad) to the voltage ``ramp`` t (V/s, either sign; clamped at the drive's limit ``vmax``), logged
    at ``rate`` for ``duration`` s."""
    t = np.arange(int(round(duration * rate)) + 1) / rate
    v = np.clip(ramp * t, -vmax, vmax)
    th, _ = simulate_model(model, False, t, v, t, start)
    rec = Recording(eid, "loaded-breakaway", Path(f"{eid}.csv"), {"time": t, "position": th, "voltage": v})
    return ExpData(rec, t, th, v, False, states(t, th), False, 0.0, None)


def ramps(
    model: Model, rate: float, vmax: float, travel: tuple[float, float], margin: float, quantum: float | None
) -> list[tuple[float, float, float, ExpData]]:
    """The ramps the rig can run on ``model``: (rate V/s, start rad, duration s, the model's response) for each
    place of PLACES in ``travel`` (``margin`` of it from its ends), both ways, at the rates of BREAK_S; kept where
    the model starts at rest there, breaks away before the drive's limit and stays inside the travel the set
    covered."""
    m = model.motor
    if m is None:
        return []
    _, _, tc = model.shaft()
    v_slide = tc * m.R / m.kt  # the model's sliding friction, in volts at the motor
    if not v_slide > 0:
        return []
    lo, hi = travel
    a, b = lo + margin * (hi - lo), hi - margin * (hi - lo)
    moved = MIN_COUNTS * quantum if quantum else 1e-3 * (hi - lo)
    out = []
    for place in PLACES:
        start = a + place * (b - a)
        for sign in (1.0, -1.0):
            for secs in BREAK_S:
                r = float(f"{sign * v_slide / secs:.3g}")
                t_max = min(vmax / abs(r), 3.0 * secs)
                probe = ramp_data(model, r, start, rate, vmax, t_max, "probe")
                off = np.abs(probe.y - start) >= moved
                if not np.all(np.isfinite(probe.y)) or not off.any():
                    continue
                t_break = float(probe.t[int(np.argmax(off))])
                if t_break < RAMP_REST_S:
                    continue
                dur = round(min(OVER * t_break + AFTER_S, vmax / abs(r)), 2)
                d = ramp_data(model, r, start, rate, vmax, dur, f"ramp-{r:g}Vps-at-{start:.3g}rad")
                if np.all(np.isfinite(d.y)) and lo <= d.y.min() and d.y.max() <= hi:
                    out.append((r, start, dur, d))
    return out
