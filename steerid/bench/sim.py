"""Time-domain simulation of the steering test bench (the data of `steerid simulate` and the tests).

Everything runs on the bench controller's grid (125 us): the reference force is computed and
held there, delayed by the force loop's transport delay (fractional part by linear
interpolation), and passed through the force loop discretised exactly for a held input
(zero-order hold). The acceleration estimate's filter s K_D / (1 + s T_D) is the bilinear
(Tustin) discretisation a real-time controller uses. In a guidance sweep the rack follows the
steering angle through the gear in closed form; in a feedback sweep the rack is held by the
steering's spring-damper and peak value control, when on, runs online sample by sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.linalg import expm

from .model import BenchModel
from .peaks import P_PEAK, new_state, peak_step


@dataclass(frozen=True)
class Sweep:
    """A sine of linearly rising frequency: ``offset + amplitude sin(phase(t))``."""

    duration: float = 50.0  # s
    f0: float = 0.1  # Hz
    f1: float = 5.0  # Hz
    amplitude: float = 1.0
    offset: float = 0.0

    def phase(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
        """(phase, d phase/dt, d2 phase/dt2)."""
        rate = (self.f1 - self.f0) / self.duration
        ph = 2 * math.pi * (self.f0 * t + 0.5 * rate * t**2)
        return ph, 2 * math.pi * (self.f0 + rate * t), 2 * math.pi * rate

    def value(self, t: np.ndarray) -> np.ndarray:
        """The sweep's value at times ``t``."""
        return self.offset + self.amplitude * np.sin(self.phase(t)[0])


def grid(duration: float, rate_hz: float, period: float) -> tuple[np.ndarray, int]:
    """The controller grid and the logging step (a whole number of controller periods)."""
    step = rate_hz * period
    every = round(1.0 / step)
    if every < 1 or abs(every * step - 1.0) > 1e-9:
        raise ValueError(f"rate_hz {rate_hz:g} must divide the controller rate {1 / period:g} Hz")
    n = int(round(duration / period))
    return np.arange(n + 1) * period, every


def _delayed(u: np.ndarray, delay: float, period: float) -> np.ndarray:
    """u(t - delay) on the grid, the fractional part by linear interpolation, u[0] before the start."""
    d = delay / period
    n = int(math.floor(d))
    a = d - n
    pad = np.concatenate([np.full(n + 1, u[0]), u])
    k = np.arange(len(u)) + n + 1
    return (1 - a) * pad[k - n] + a * pad[k - n - 1]


def _zoh(num, den, period: float) -> tuple[np.ndarray, np.ndarray]:
    from scipy import signal  # a second of start-up: only simulate's guidance sweeps need it

    b, a, _ = signal.cont2discrete((num, den), period, method="zoh")
    return np.ravel(b), np.ravel(a)


def _filter_from_rest(b, a, u: np.ndarray) -> np.ndarray:
    """lfilter started in the steady state of a constant input u[0]."""
    from scipy import signal

    zi = signal.lfilter_zi(b, a) * u[0]
    return signal.lfilter(b, a, u, zi=zi)[0]


def loop_tf(m: BenchModel) -> tuple[list, list]:
    """(numerator, denominator) of the force loop's second-order transfer function in s."""
    wl = 2 * math.pi * m.loop_frequency
    return [wl**2], [1.0, 2 * m.loop_damping * wl, wl**2]


def accel_estimate(m: BenchModel, v: np.ndarray) -> np.ndarray:
    """a_est from the velocity estimate through s K_D / (1 + s T_D), Tustin at the controller period."""
    from scipy import signal

    b, a = signal.bilinear([m.K_D, 0.0], [m.T_D, 1.0], fs=1.0 / m.period)
    return _filter_from_rest(b, a, v)


def guidance(
    m: BenchModel,
    sweep: Sweep,
    k_virt: float,
    mass_c: float,
    t_dc: float,
    rate_hz: float,
    rng: np.random.Generator,
    noise: dict,
) -> dict[str, np.ndarray]:
    """A guidance sweep: steering angle sweep (rad) imposed, the actuator plays the spring k_virt (N/m)."""
    t, every = grid(sweep.duration, rate_hz, m.period)
    ph, dph, ddph = sweep.phase(t)
    A = sweep.amplitude
    delta = sweep.offset + A * np.sin(ph)
    ddelta = A * np.cos(ph) * dph
    dddelta = -A * np.sin(ph) * dph**2 + A * np.cos(ph) * ddph
    x = m.rack(delta)
    r1 = m.ratio_at(delta)
    xdd = m.ratio_slope(delta) * ddelta**2 + r1 * dddelta
    # what the bench's controller sees: measured angle and rack position, the robot's speed
    delta_meas = delta + rng.normal(0.0, noise["angle_rad"], t.shape)
    x_meas = x + rng.normal(0.0, noise["rack_m"], t.shape)
    v_est = m.ratio_at(delta_meas) * ddelta
    a_est = accel_estimate(m, v_est)
    f_ref = k_virt * (x_meas + t_dc * v_est) - mass_c * a_est
    b, a = _zoh(*loop_tf(m), m.period)
    f_mot = _filter_from_rest(b, a, _delayed(f_ref, m.delay, m.period))
    f_meas = f_mot + m.moving_mass * xdd + rng.normal(0.0, noise["force_N"], t.shape)
    sl = slice(0, None, every)
    return {
        "time": t[sl],
        "steering_angle": delta_meas[sl],
        "rack_position": x_meas[sl],
        "force_ref": f_ref[sl],
        "force_meas": f_meas[sl],
    }


def feedback_ss(m: BenchModel):
    """Discrete state space (ZOH) from the delayed reference to the measured force of a feedback sweep."""
    num_l, den_l = loop_tf(m)
    num = np.polymul(num_l, [m.steering_damping, m.steering_stiffness])
    den = np.polymul(den_l, [m.moving_mass, m.steering_damping, m.steering_stiffness])
    A, B, C, D = _tf2ss(num, den)
    n = len(A)
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n] = A, B
    E = expm(M * m.period)  # zero-order hold: [[Ad, Bd], [0, 1]] = expm([[A, B], [0, 0]] T)
    return np.ascontiguousarray(E[:n, :n]), np.ascontiguousarray(E[:n, n]), np.ascontiguousarray(C), D


def _tf2ss(num, den):
    """Controller canonical form of a proper num/den (scipy.signal.tf2ss's), with D a float."""
    num, den = np.atleast_1d(np.asarray(num, float)), np.atleast_1d(np.asarray(den, float))
    num, den = num / den[0], den / den[0]
    n = len(den) - 1
    num = np.concatenate([np.zeros(n + 1 - len(num)), num])
    A = np.zeros((n, n))
    A[0] = -den[1:]
    A[1:, :-1] = np.eye(n - 1)
    B = np.zeros(n)
    B[0] = 1.0
    return A, B, num[1:] - num[0] * den[1:], float(num[0])


@njit(cache=True, nogil=True, error_model="numpy")
def _feedback_loop(h, offset, Ad, Bd, Cd, Dd, x0, n_del, frac, noise, threshold, pvc):
    """The feedback sweep sample by sample; with ``pvc`` the harmonic part ``h`` of the target is
    scaled by lambda, latched at each half-wave's start and updated when a measured peak is
    confirmed: lambda <- lambda HP_ref / HP_meas (low points likewise)."""
    N = len(h)
    ref = np.empty(N)
    meas = np.empty(N)
    x = x0.copy()
    lam_hi = 1.0
    lam_lo = 1.0
    cur_hi = 1.0
    cur_lo = 1.0
    st_ref = new_state(h[0])
    st_meas = new_state(0.0)
    last_hi = np.nan
    last_lo = np.nan
    for k in range(N):
        if k > 0:
            if h[k - 1] < 0.0 <= h[k]:
                cur_hi = lam_hi
            elif h[k - 1] >= 0.0 > h[k]:
                cur_lo = lam_lo
        lam = cur_hi if h[k] >= 0.0 else cur_lo
        ref[k] = offset + lam * h[k]
        i1 = max(k - n_del, 0)
        i2 = max(k - n_del - 1, 0)
        u = (1.0 - frac) * ref[i1] + frac * ref[i2] - offset
        y = np.dot(Cd, x) + Dd * u
        x = np.dot(Ad, x) + Bd * u
        meas[k] = offset + y + noise[k]
        ev = peak_step(st_ref, k, h[k], threshold)
        if ev > 0:
            last_hi = st_ref[P_PEAK]
        elif ev < 0:
            last_lo = st_ref[P_PEAK]
        ev = peak_step(st_meas, k, meas[k] - offset, threshold)
        if pvc:
            if ev > 0 and not math.isnan(last_hi) and st_meas[P_PEAK] > 0.0 and last_hi > 0.0:
                lam_hi = lam_hi * last_hi / st_meas[P_PEAK]
            elif ev < 0 and not math.isnan(last_lo) and st_meas[P_PEAK] < 0.0 and last_lo < 0.0:
                lam_lo = lam_lo * last_lo / st_meas[P_PEAK]
    return ref, meas


def feedback_run(
    m: BenchModel, h: np.ndarray, offset: float, noise: np.ndarray, pvc: bool, threshold: float
) -> tuple[np.ndarray, np.ndarray]:
    """(reference, measured force) on the controller grid for the harmonic target ``h`` (N) about
    ``offset``, with or without peak value control."""
    Ad, Bd, Cd, Dd = feedback_ss(m)
    d = m.delay / m.period
    n_del = int(math.floor(d))
    return _feedback_loop(
        np.ascontiguousarray(h, dtype=float),
        float(offset),
        Ad,
        Bd,
        Cd,
        Dd,
        np.zeros(len(Bd)),
        n_del,
        d - n_del,
        np.ascontiguousarray(noise, dtype=float),
        float(threshold),
        bool(pvc),
    )


def feedback(
    m: BenchModel,
    sweep: Sweep,
    rate_hz: float,
    rng: np.random.Generator,
    noise: dict,
    pvc: bool = False,
    threshold: float | None = None,
) -> dict[str, np.ndarray]:
    """A feedback sweep: the force ``sweep`` (N) fed into the rack, with or without peak value control."""
    t, every = grid(sweep.duration, rate_hz, m.period)
    h = sweep.value(t) - sweep.offset
    thr = 0.05 * sweep.amplitude if threshold is None else float(threshold)
    ref, meas = feedback_run(m, h, sweep.offset, rng.normal(0.0, noise["force_N"], t.shape), pvc, thr)
    sl = slice(0, None, every)
    return {"time": t[sl], "force_ref": ref[sl], "force_meas": meas[sl]}


def ratio_sweep(
    m: BenchModel, lock: float, duration: float, rate_hz: float, rng: np.random.Generator, noise: dict
) -> dict[str, np.ndarray]:
    """The steering wheel driven slowly from -lock to +lock (rad), rack position logged."""
    t = np.arange(int(round(duration * rate_hz)) + 1) / rate_hz
    delta = -lock * np.cos(math.pi * t / duration)
    return {
        "time": t,
        "steering_angle": delta + rng.normal(0.0, noise["angle_rad"], t.shape),
        "rack_position": m.rack(delta) + rng.normal(0.0, noise["rack_m"], t.shape),
    }


def warm() -> None:
    """Compile the bench's numba loops once (the install's warm-up)."""
    m = BenchModel()
    Ad, Bd, Cd, Dd = feedback_ss(m)
    h = np.sin(np.linspace(0, 10, 50))
    _feedback_loop(h, 0.0, Ad, Bd, Cd, Dd, np.zeros(len(Bd)), 2, 0.5, np.zeros(50), 0.1, True)


if __name__ == "__main__":
    warm()
