"""Closed-loop simulation: the discrete PID of docs/recordings.md around the simulation kernel."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..models.closed_loop import closed_loop, trapezoid_distance
from ..models.layout import at_session, kernel_array
from .recording import Controller, Profile


def trapezoid(distance: float, prof: Profile, t: float) -> float:
    """Travelled distance of a rest-to-rest trapezoidal move of ``distance`` after time ``t``."""
    return float(trapezoid_distance(float(distance), prof.max_speed, prof.max_accel, float(t)))


@dataclass(frozen=True)
class ClosedLoopResult:
    """A closed-loop log replayed (:func:`simulate_closed_loop`).

    Attributes
    ----------
    t : np.ndarray
        Log times (s).
    position : np.ndarray
        True shaft angle at the log times.
    speed : np.ndarray
        Shaft speed at the log times.
    voltage : np.ndarray
        The controller's output after the clamp (V, or the effort) at each log time.
    setpoint : np.ndarray
        The profiled setpoint at each log time.
    """

    t: np.ndarray  # log times
    position: np.ndarray  # true shaft angle at the log times
    speed: np.ndarray
    voltage: np.ndarray  # controller effort (after clamp) in force at each log time
    setpoint: np.ndarray  # profiled setpoint at each log time


def simulate_closed_loop(
    E: np.ndarray,
    ctrl: Controller,
    t_log: np.ndarray,
    t_ref: np.ndarray,
    ref: np.ndarray,
    v_limit: float,
    theta0: float = 0.0,
    quantum: float = 0.0,
    delay: float = 0.0,
    session_s: float = 0.0,
) -> ClosedLoopResult:
    """Run the PID of ``ctrl`` on the plant ``E`` (fine-step kernel parameters, any extended
    model: :func:`steerid.core.plant.ext_params`) and sample at ``t_log``.

    ``ref`` holds the targets as commanded at times ``t_ref``; the encoder reading is the
    shaft angle floored to ``quantum`` (0: exact); ``delay`` delays the applied voltage; ``session_s`` the session
    time of time 0 (a drifting friction's clock).
    """
    prof = ctrl.profile
    E = at_session(kernel_array(E), float(session_s))
    t_log = kernel_array(t_log)
    # (every argument of one type, arrays writeable and contiguous: one compiled signature, the one make install
    # caches; numba compiles a read-only array, as a recording's are, anew)
    pos, spd, volt, sp, *_ = closed_loop(
        kernel_array(E),
        float(delay),
        float(ctrl.kp),
        float(ctrl.ki),
        float(ctrl.kd),
        0.0,
        1 if ctrl.derivative == "measurement" else 0,
        1 if ctrl.anti_windup == "conditional" else 0,
        1.0,
        0.0,
        0.0,
        float(ctrl.rate_hz),
        t_log,
        kernel_array(t_ref),
        kernel_array(ref),
        float(v_limit),
        float(theta0),
        float(quantum),
        float(prof.max_speed) if prof else 0.0,
        float(prof.max_accel) if prof else 0.0,
    )
    return ClosedLoopResult(t_log, pos, spd, volt, sp)
