"""Closed-loop moves as next-experiment's candidates on a rig whose loaded experiments are closed-loop logs.

Where a set holds no open-loop steps and no effort logs, fit-load fits the closed-loop logs' logged voltage in
shooting windows (docs/fit-load.md), and the rig is one whose position loop the operator keeps closed (an
autonomous car's steering column). The candidates there are what that rig runs: moves of the position reference
with the set's own controller (its gains, rate, profile), out and back both ways about the middle of the travel
the set covered: a rest, +A held for h seconds, back, -A for h, back, for A from a tenth of the room to all of it
and h of 0.5, 1, 2 and 4 s (the longest holds the ends of the travel, where a spring or gravity pulls most,
while the integral action settles). Each is simulated in closed loop on the model (the PID, its encoder, the
drive's limit: :func:`steerid.core.pid.simulate_closed_loop`, what ``simulate`` runs for the plan entry), and the
fit sees its logged voltage as the input, in the same windows as the set's logs.

An open-loop step is not proposed on such a rig: with one in the set, fit-load would fit the open-loop steps and
keep the closed-loop logs for validation only, so the information now would not add to it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..core.idim import states
from ..core.load_data import ExpData, noise_of
from ..core.pid import simulate_closed_loop
from ..core.plant import ext_params
from ..core.recording import Controller, Recording
from ..models.params import Model

AMPLITUDES = (0.1, 0.25, 0.5, 1.0)  # of half the room the travel leaves inside its margins
HOLDS_S = (0.5, 1.0, 2.0, 4.0)  # 4 s: a hold long enough for the integral action to settle on a static torque
LEAD_S = 0.2  # at rest on the start before the first move
MIN_COUNTS = 20


def targets_of(start: float, amplitude: float, hold: float) -> tuple[tuple[float, float], ...]:
    """The reference of a move out and back both ways: [time_s, position_rad] pairs, as simulate's plan takes them.

    Examples
    --------
    >>> targets_of(0.0, 2.0, 1.0)
    ((0.0, 0.0), (0.2, 2.0), (1.2, 0.0), (2.2, -2.0), (3.2, 0.0))
    """
    return (
        (0.0, start),
        (LEAD_S, start + amplitude),
        (LEAD_S + hold, start),
        (LEAD_S + 2 * hold, start - amplitude),
        (LEAD_S + 3 * hold, start),
    )


def move_data(
    model: Model, ctrl: Controller, targets, duration: float, rate: float, vmax: float, quantum: float | None, eid: str
) -> ExpData:
    """A closed-loop move as fit-load would see it: the model's noise-free position in closed loop with ``ctrl``
    (encoder rounding ``quantum`` in the loop, the drive's limit ``vmax``) and the controller's voltage, logged at
    ``rate`` for ``duration`` s."""
    t = np.arange(int(round(duration * rate)) + 1) / rate
    tt = np.array([a for a, _ in targets], float)
    rr = np.array([b for _, b in targets], float)
    E, delay = ext_params(model, False)
    res = simulate_closed_loop(E, ctrl, t, tt, rr, vmax, theta0=float(rr[0]), quantum=quantum or 0.0, delay=delay)
    th, u = np.asarray(res.position, float), np.asarray(res.voltage, float)
    ref = rr[np.maximum(np.searchsorted(tt, t, side="right") - 1, 0)]
    rec = Recording(
        eid,
        "closed-loop",
        Path(f"{eid}.csv"),
        {"time": t, "position": th, "voltage": u, "reference": ref},
        controller=ctrl,
    )
    return ExpData(rec, t, th, u, False, states(t, th), False, noise_of(u), None)


def moves(
    model: Model,
    ctrl: Controller,
    rate: float,
    vmax: float,
    travel: tuple[float, float],
    margin: float,
    quantum: float | None,
) -> list[tuple[float, float, float, tuple, ExpData]]:
    """The closed-loop moves the rig can run: (amplitude rad, hold s, start rad, targets, the model's response) for
    each amplitude of AMPLITUDES and hold of HOLDS_S about the middle of ``travel`` (``margin`` of it from its ends),
    kept where the model's response is finite, moves the axis MIN_COUNTS and stays inside the travel."""
    lo, hi = travel
    half = 0.5 * (hi - lo) * (1 - 2 * margin)
    mid = 0.5 * (lo + hi)
    out = []
    for frac in AMPLITUDES:
        amp = float(f"{frac * half:.3g}")
        for hold in HOLDS_S:
            tg = targets_of(round(mid, 4), amp, hold)
            dur = LEAD_S + 4 * hold
            d = move_data(model, ctrl, tg, dur, rate, vmax, quantum, f"move-{amp:g}rad-{hold:g}s")
            span = float(np.ptp(d.y))
            if not (np.all(np.isfinite(d.y)) and np.all(np.isfinite(d.u))) or lo > d.y.min() or d.y.max() > hi:
                continue
            if quantum and span < MIN_COUNTS * quantum:
                continue
            out.append((amp, hold, tg[0][1], tg, d))
    return out
