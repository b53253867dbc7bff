"""Closed-loop simulation: the discrete PID of recordings-format.md around the simulation kernel."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..models.closed_loop import _trapezoid
from ..models.ext_kernel import _advance
from .recording import Controller, Profile


def trapezoid(distance: float, prof: Profile, t: float) -> float:
    """Travelled distance of a rest-to-rest trapezoidal move of ``distance`` after time ``t``."""
    return float(_trapezoid(float(distance), prof.max_speed, prof.max_accel, float(t)))


@dataclass(frozen=True)
class ClosedLoopResult:
    t: np.ndarray            # log times
    position: np.ndarray     # true shaft angle at the log times
    speed: np.ndarray
    voltage: np.ndarray      # controller effort (after clamp) in force at each log time
    setpoint: np.ndarray     # profiled setpoint at each log time


class _Setpoint:
    """Targets as commanded (piecewise constant) turned into the controller's setpoint."""

    def __init__(self, t_ref: np.ndarray, ref: np.ndarray, profile: Profile | None):
        self.t_ref, self.ref, self.profile = t_ref, ref, profile
        self.target = ref[0]
        self.start_pos = ref[0]
        self.start_t = t_ref[0]

    def __call__(self, t: float) -> float:
        k = max(int(np.searchsorted(self.t_ref, t, side="right")) - 1, 0)
        target = self.ref[k]
        if self.profile is None:
            return float(target)
        if target != self.target:         # a new target: start a move from where the profile is now
            self.start_pos = self._at(t)
            self.start_t = t
            self.target = target
        return self._at(t)

    def _at(self, t: float) -> float:
        return float(self.start_pos + trapezoid(self.target - self.start_pos, self.profile, t - self.start_t))


def simulate_closed_loop(E: np.ndarray, ctrl: Controller, t_log: np.ndarray, t_ref: np.ndarray,
                         ref: np.ndarray, v_limit: float, theta0: float = 0.0, quantum: float = 0.0,
                         delay: float = 0.0) -> ClosedLoopResult:
    """Run the PID of ``ctrl`` on the plant ``E`` (fine-step kernel parameters, any extended
    model: :func:`steerid.core.plant.ext_params`) and sample at ``t_log``.

    ``ref`` holds the targets as commanded at times ``t_ref``; the encoder reading is the
    shaft angle floored to ``quantum`` (0: exact); ``delay`` delays the applied voltage.
    """
    dt = 1.0 / ctrl.rate_hz
    t0, t_end = float(t_log[0]), float(t_log[-1])
    ticks = t0 + dt * np.arange(int(math.floor((t_end - t0) / dt)) + 1)
    setpoint = _Setpoint(np.asarray(t_ref, float), np.asarray(ref, float), ctrl.profile)
    # events: (time, order, payload); order: 0 apply voltage, 1 controller tick, 2 log
    events: list[tuple[float, int, int]] = [(float(t), 1, i) for i, t in enumerate(ticks)]
    events += [(float(t), 2, i) for i, t in enumerate(t_log)]
    # a tick and a log sample at the same instant (to rounding) are one instant: tick first
    events.sort(key=lambda e: (round(e[0], 9), e[1]))
    applied = 0.0
    pending: list[tuple[float, float]] = []
    st = np.zeros(6)
    st[0] = st[2] = theta0
    t_now = t0
    integ, e_prev, y_prev, u_hold = 0.0, None, None, 0.0
    n = len(t_log)
    pos, spd, volt, sp = (np.empty(n) for _ in range(4))
    i_ev = 0
    while i_ev < len(events) or pending:
        if pending and (i_ev >= len(events) or pending[0][0] <= events[i_ev][0]):
            t_next, kind, payload = pending[0][0], 0, -1
        else:
            t_next, kind, payload = events[i_ev]
            i_ev += 1
        if t_next > t_now:
            _advance(st, applied, t_next - t_now, E)
            t_now = t_next
        theta, w = st[0], st[1]
        if kind == 0:
            applied = pending.pop(0)[1]
            continue
        if kind == 2:
            pos[payload], spd[payload], volt[payload] = theta, w, u_hold
            sp[payload] = setpoint(t_now)
            continue
        y = math.floor(theta / quantum) * quantum if quantum > 0 else theta
        r = setpoint(t_now)
        e = r - y
        if e_prev is None:
            e_prev, y_prev = e, y
        d = (e - e_prev) / dt if ctrl.derivative == "error" else -(y - y_prev) / dt
        cand = integ + e * dt
        u = ctrl.kp * e + ctrl.ki * cand + ctrl.kd * d
        if abs(u) > v_limit:
            u = math.copysign(v_limit, u)
            if ctrl.anti_windup == "none":
                integ = cand
        else:
            integ = cand
        e_prev, y_prev, u_hold = e, y, u
        if delay > 0:
            if t_now + delay <= t_end:
                pending.append((t_now + delay, u))
        else:
            applied = u
    return ClosedLoopResult(np.asarray(t_log, float), pos, spd, volt, sp)
