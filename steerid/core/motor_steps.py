"""Voltage-step fits of the bare motor: first order with Coulomb friction, a small delay and a
drive current limit, in closed form (independent of the simulation kernel).

For a step of V > 0 from rest, with tau and the steady speed w_ss of that step and the
motor's K (speed per volt) and kg, the speed obeys (model-effects.md base model)::

    dw/dt = (w_ss - w) / tau                                    current below the limit
    dw/dt = (w_ss - K (V - R Ilim) - (1 - K kg) w) / tau        while (V - kg w)/R > Ilim

(the second line is J dw/dt = kt Ilim - b w - Tc rewritten with J = tau kt/(R K) and
Tc = kt V/R - w_ss kt/(R K)). Both are linear, so the position is a closed form in each phase.
The fit is on the *position* (encoder), never on a differentiated speed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import lil_matrix

from ..errors import NoAnswerError
from .lsq import FitResult, fit
from .recording import Recording


def _phi(B: float, h: np.ndarray) -> np.ndarray:
    x = B * h
    small = np.abs(x) < 1e-6
    with np.errstate(divide="ignore", invalid="ignore"):
        big = -np.expm1(-x) / B if B != 0 else h
    return np.where(small, h * (1 - x / 2 + x * x / 6), big)


def _psi(B: float, h: np.ndarray) -> np.ndarray:
    x = B * h
    small = np.abs(x) < 1e-4
    with np.errstate(divide="ignore", invalid="ignore"):
        big = (x + np.expm1(-x)) / (B * B) if B != 0 else h * h / 2
    return np.where(small, h * h * (0.5 - x / 6 + x * x / 24), big)


def step_position(t: np.ndarray, V: float, tau: float, wss: float, td: float, K: float, kg: float,
                  R: float, ilim: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """Position and speed after a step of ``V`` (either sign) applied at t = td, from rest at 0."""
    s = 1.0 if V >= 0 else -1.0
    V = abs(V)
    wss = abs(wss)
    h = np.maximum(np.asarray(t, float) - td, 0.0)
    theta = np.zeros_like(h)
    w = np.zeros_like(h)
    w_sw = (V - R * ilim) / kg if np.isfinite(ilim) else -1.0
    t1 = 0.0
    th1 = 0.0
    if w_sw > 0 and wss > 0:
        A1 = (wss - K * (V - R * ilim)) / tau
        B1 = (1.0 - K * kg) / tau
        if A1 <= 0:
            return theta, w                      # the limited torque cannot beat friction
        x = B1 * w_sw / A1
        t1 = np.inf if x >= 1 else (w_sw / A1 if abs(x) < 1e-9 else -np.log1p(-x) / B1)
        ph1 = h < t1
        hh = h[ph1]
        theta[ph1] = A1 * _psi(B1, hh)
        w[ph1] = A1 * _phi(B1, hh)
        if not np.isfinite(t1):
            return s * theta, s * w
        th1 = float(A1 * _psi(B1, np.array([t1]))[0])
        w0 = w_sw
    else:
        w0 = 0.0
    ph2 = h >= t1
    r = h[ph2] - t1
    e = np.exp(-r / tau)
    theta[ph2] = th1 + wss * r + (w0 - wss) * tau * (1 - e)
    w[ph2] = wss + (w0 - wss) * e
    w[h <= 0] = 0.0
    return s * theta, s * w


@dataclass(frozen=True, eq=False)
class StepData:
    """One voltage step cut out of a motor-step experiment."""

    id: str
    t: np.ndarray          # time since the logged step (s)
    theta: np.ndarray      # position relative to the rest position before the step (rad)
    V: float               # step voltage (mean of the logged level)
    dt: float
    t_end: float           # time from the step to the end of the level


@dataclass(frozen=True, eq=False)
class StepFit:
    """Result of fitting every step: per-step tau, steady speed, delay, and the shared limit."""

    steps: tuple[StepData, ...]
    tau: np.ndarray
    tau_std: np.ndarray
    wss: np.ndarray
    wss_std: np.ndarray
    delay: np.ndarray
    rms: np.ndarray               # position residual rms per step (rad)
    ilim: float                   # inf: none modelled
    ilim_std: float
    limited: np.ndarray           # bool per step: the limit acts at its start
    sse_free: float               # SSE without a limit
    sse_limited: float            # SSE with the fitted limit
    detected: bool
    F: float                      # F statistic of the limit
    result: FitResult


def cut_step(rec: Recording, quantum: float) -> StepData | None:
    """The step of a motor-step experiment, or None when the shaft did not move (below breakaway)."""
    t, V, th = rec.t, rec["voltage"], rec["position"]
    if len(t) < 10:
        raise NoAnswerError(f"experiment '{rec.id}' (motor-step): only {len(t)} samples, too few for a step fit")
    hi = np.abs(V) > 0.5 * np.max(np.abs(V))
    if not hi.any() or np.max(np.abs(V)) < 1e-6:
        raise NoAnswerError(f"experiment '{rec.id}' (motor-step): the voltage never steps away from 0")
    k = int(np.argmax(hi))
    if k < 2:
        raise NoAnswerError(f"experiment '{rec.id}' (motor-step): the step is at the first samples; "
                            "no rest level before it")
    lvl = float(np.median(V[hi]))
    same = np.abs(V[k:] - lvl) <= max(0.25 * abs(lvl), 5 * float(np.std(V[:k])) + 1e-9)
    end = k + (int(np.argmin(same)) if not same.all() else len(same))
    # the logged step is seen at sample k, so it happened in (t[k-1], t[k]]: time zero is the
    # middle of that interval and the fitted delay is unbiased to within +-dt/2
    ts = 0.5 * (t[k - 1] + t[k])
    rest = float(np.median(th[:k]))
    tt = t[k - 1:end] - ts
    rel = th[k - 1:end] - rest
    if np.max(np.abs(rel)) < 3 * quantum:
        return None
    return StepData(rec.id, tt, rel, float(np.mean(V[k:end])), float(np.median(np.diff(t))), float(tt[-1]))


def _initial(step: StepData) -> tuple[float, float]:
    """Data-driven start: steady speed from the last third, tau from the position lag."""
    n = len(step.t)
    tail = slice(2 * n // 3, n)
    a, c = np.polyfit(step.t[tail], step.theta[tail], 1)
    wss = float(a)
    # theta -> wss (t - td - tau) for t >> tau: the intercept gives td + tau
    lag = max(-c / wss, 2 * step.dt) if wss != 0 else 0.05
    return abs(wss), float(lag)


def fit_steps(steps: list[StepData], K: float, kg: float, R: float, model_limit: bool = True) -> StepFit:
    """Fit every step (tau, w_ss, delay each) without and with a shared drive current limit."""
    n = len(steps)
    lens = [len(s.t) for s in steps]
    offs = np.concatenate([[0], np.cumsum(lens)])

    def resid(x, ilim):
        out = np.empty(offs[-1])
        for i, s in enumerate(steps):
            tau, wss, td = x[3 * i:3 * i + 3]
            th, _ = step_position(s.t, s.V, tau, wss, td, K, kg, R, ilim)
            out[offs[i]:offs[i + 1]] = th - s.theta
        return out

    x0, lb, ub, names = [], [], [], []
    for s in steps:
        wss, lag = _initial(s)
        tau0 = max(min(lag, s.t_end / 3), 3 * s.dt)
        x0 += [tau0, wss, 0.0]
        lb += [0.5 * s.dt, 0.0, -0.5 * s.dt]
        ub += [10 * s.t_end, 10 * wss + 1.0, max(0.1 * s.t_end, 3 * s.dt)]
        names += [f"tau[{s.id}]", f"wss[{s.id}]", f"delay[{s.id}]"]
    sparsity = lil_matrix((offs[-1], 3 * n + 1), dtype=int)
    for i in range(n):
        sparsity[offs[i]:offs[i + 1], 3 * i:3 * i + 3] = 1
        sparsity[offs[i]:offs[i + 1], 3 * n] = 1
    # without a limit the steps are independent: one small fit each, then the joint covariance
    x_free = np.array(x0)
    for i, st in enumerate(steps):
        sl = slice(3 * i, 3 * i + 3)
        one = fit(lambda x, st=st: step_position(st.t, st.V, *x, K, kg, R)[0] - st.theta, x_free[sl],
                  bounds=(lb[sl], ub[sl]), method="trf")
        x_free[sl] = one.x
    free = fit(lambda x: resid(x, np.inf), x_free, names, (lb, ub), jac_sparsity=sparsity[:, :3 * n],
               method="trf", max_nfev=5)
    best = free
    ilim, ilim_std, F, detected = np.inf, np.nan, 0.0, False
    vmax = max(abs(s.V) for s in steps)
    if model_limit:
        # the step with the highest voltage shows a limit best: find its start value there
        top = int(np.argmax([abs(s.V) for s in steps]))
        st, sl = steps[top], slice(3 * top, 3 * top + 3)
        starts = []
        for frac in (0.2, 0.4, 0.6, 0.8):
            one = fit(lambda x: step_position(st.t, st.V, *x[:3], K, kg, R, x[3])[0] - st.theta,
                      list(x_free[sl]) + [frac * vmax / R], bounds=(lb[sl] + [1e-6], ub[sl] + [10 * vmax / R]),
                      method="trf")
            starts.append(one)
        i0 = float(min(starts, key=lambda r: r.sse).x[3])
        lim = fit(lambda x: resid(x[:-1], x[-1]), list(x_free) + [i0], names + ["current_limit"],
                  (lb + [1e-6], ub + [10 * vmax / R]), jac_sparsity=sparsity, method="trf")
        N = offs[-1]
        F = (free.sse - lim.sse) / max(lim.sse / max(N - len(lim.x), 1), 1e-300)
        acts = lim.x[-1] < vmax / R * 0.98
        # strong evidence and a real effect: F far above chance and >= 5 % less squared error
        detected = bool(acts and F > 30.0 and lim.sse < 0.95 * free.sse)
        if detected:
            best, ilim, ilim_std = lim, float(lim.x[-1]), float(lim.std[-1])
    x, sd = best.x, best.std
    tau, wss, td = x[0:3 * n:3], x[1:3 * n:3], x[2:3 * n:3]
    rms = np.array([np.sqrt(np.mean(best.residuals[offs[i]:offs[i + 1]] ** 2)) for i in range(n)])
    limited = np.array([np.isfinite(ilim) and abs(s.V) / R > ilim for s in steps])
    return StepFit(tuple(steps), tau, sd[0:3 * n:3], wss, sd[1:3 * n:3], td, rms, ilim, ilim_std, limited,
                   free.sse, best.sse if detected else free.sse, detected, float(F), best)
