"""Exact simulation of the base model with stick-slip and a torque (current) limit.

Between input changes the base model is piecewise linear in the speed w::

    J dw/dt = T(u, w) - b w - Tc sgn(w)        T = clip(a u - c w, -Tlim, +Tlim)

(voltage drive: a = kt/R, c = kt kg/R, Tlim = kt * current_limit; effort drive: a = 1,
c = 0, Tlim = inf). In each regime (moving up or down, torque limited or not) the speed
follows w(t) = w0 e^{-Bt} + A (1 - e^{-Bt})/B exactly, and the regime changes only when w
reaches zero or the torque reaches the limit, both at times solvable in closed form.
:func:`advance` steps through those events, so the solution is exact (to rounding) for any
piecewise-constant input, whatever the step size: stick-slip is exact (speed held at exactly
zero while |T| <= Tc), without chattering and without a fine time step.

Parameters are passed as a float64 array ``p = [J, b, Tc, a, c, Tlim, Tc_neg, load, b_neg]``
(see :data:`P_J` ...): Coulomb friction Tc and viscous friction b for w > 0, Tc_neg and b_neg
for w < 0 (friction per direction), and a constant torque ``load`` opposing positive motion
(all piecewise linear in w, so still exact).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

P_J, P_B, P_TC, P_A, P_C, P_TLIM, P_TCN, P_LOAD, P_BN = range(9)
N_P = 9
N_CACHE = 25  # coefficient caches (:func:`_coeffs`), one per simulation (threads must not share one): slots
#                         C_EXACT (two) advance's, C_BOTH, C_MOTOR and C_STEER the fine-step kernel's body steps (the
#                         pair moving as one, the motor body, the steering body)
C_EXACT, C_BOTH, C_MOTOR, C_STEER = 0, 10, 15, 20
_MAX_EVENTS = 64


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _phi(B, h):
    """(1 - exp(-B h)) / B, finite for B -> 0."""
    x = B * h
    if abs(x) < 1e-6:
        return h * (1.0 - x * 0.5 + x * x / 6.0)
    return -math.expm1(-x) / B


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _psi(B, h):
    """Integral of _phi(B, s) ds from 0 to h, finite for B -> 0."""
    x = B * h
    if abs(x) < 1e-4:
        return h * h * (0.5 - x / 6.0 + x * x / 24.0)
    return (x + math.expm1(-x)) / (B * B)


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _time_to(w0, wt, A, B):
    """Time for dw/dt = A - B w to go from w0 to wt (inf when it never gets there)."""
    den = B * w0 - A
    if den == 0.0:
        return math.inf
    q = (wt - w0) / den
    if q >= 0.0:
        return math.inf
    x = B * q
    if x <= -1.0:
        return math.inf
    if abs(x) < 1e-8:
        return -q * (1.0 - 0.5 * x)
    return -math.log1p(x) / B


@njit(cache=True, nogil=True, error_model="numpy")
def _regime(u, w, s, p):
    """Torque regime: 0 linear, +1 / -1 at the positive / negative limit."""
    J, a, c, Tlim = p[P_J], p[P_A], p[P_C], p[P_TLIM]
    Tc = p[P_TC] if s > 0.0 else p[P_TCN]
    b = p[P_B] if s > 0.0 else p[P_BN]
    if not Tlim < math.inf:
        return 0
    raw = a * u - c * w
    tol = 1e-12 * max(Tlim, 1.0)
    if raw > Tlim + tol:
        return 1
    if raw < -Tlim - tol:
        return -1
    d = (a * u - s * Tc - p[P_LOAD] - (b + c) * w) / J  # acceleration if unlimited
    if raw >= Tlim - tol and c * d < 0.0:  # at the upper boundary and heading into it
        return 1
    if raw <= -Tlim + tol and c * d > 0.0:
        return -1
    return 0


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _cached(B, h, cc, o):
    """(hit, exp(-B h), _phi(B, h), _psi(B, h)) from the cache slot ``cc[o:o + 5]`` = [h0, B, the three at h0]: a hit
    when it holds this B and h0 is h or within a hair of it (|B (h - h0)| < 1e-7: a logger's clock jitters, EMPS's
    by 30 ns in 1 ms), stepped from h0 by the exact identities exp(-B h) = e0 exp(-B dh),
    phi(h) = phi(h0) + e0 phi(dh) and psi(h) = psi(h0) + phi(h0) dh + e0 psi(dh) with the short interval's
    series (their error below 1e-21)."""
    if cc[o + 1] == B:
        h0 = cc[o]
        if h0 == h:
            return True, cc[o + 2], cc[o + 3], cc[o + 4]
        dh = h - h0
        x = B * dh
        if abs(x) < 1e-7 and abs(dh) < 1e-3 * h0:
            e0, f0 = cc[o + 2], cc[o + 3]
            return (
                True,
                e0 * (1.0 - x + 0.5 * x * x),
                f0 + e0 * dh * (1.0 - 0.5 * x + x * x / 6.0),
                cc[o + 4] + f0 * dh + e0 * dh * dh * (0.5 - x / 6.0),
            )
    return False, 0.0, 0.0, 0.0


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _coeffs(B, h, cc, o, ways):
    """(exp(-B h), _phi(B, h), _psi(B, h)): from the cache's ``ways`` slots from ``cc[o]`` (1 or 2, five floats
    each: :func:`_cached`) when one holds them, else computed and cached in the first slot (its old entry moved
    to the second). A log's samples mostly share one interval and one regime: the three transcendental
    functions are then computed once, not per sample (the rigid kernel 3-4x faster); a dead time splits
    every sample into two intervals that alternate, hence two slots."""
    hit, e, f, g = _cached(B, h, cc, o)
    if hit:
        return e, f, g
    if ways == 2:
        hit, e, f, g = _cached(B, h, cc, o + 5)
        if hit:
            return e, f, g
        for i in range(5):
            cc[o + 5 + i] = cc[o + i]
    e, f, g = math.exp(-B * h), _phi(B, h), _psi(B, h)
    cc[o], cc[o + 1], cc[o + 2], cc[o + 3], cc[o + 4] = h, B, e, f, g
    return e, f, g


@njit(cache=True, nogil=True, error_model="numpy")
def advance(theta, w, u, h, p, cc):
    """State (theta, w) after time ``h`` with constant input ``u``; exact. ``cc``: the simulation's coefficient
    cache (N_CACHE floats, NaN when new: :func:`_coeffs`).

    The speed is monotone within a regime, so it reaches zero (or a torque-limit boundary) within the
    interval exactly when its value at the interval's end lies on the other side: only then is the event's
    time (a logarithm) computed."""
    J, a, c, Tlim, load = p[P_J], p[P_A], p[P_C], p[P_TLIM], p[P_LOAD]
    remaining = h
    for _ in range(_MAX_EVENTS):
        if remaining <= 0.0:
            return theta, w
        if w == 0.0:
            T0 = a * u
            if T0 > Tlim:
                T0 = Tlim
            elif T0 < -Tlim:
                T0 = -Tlim
            T0 -= load
            if -p[P_TCN] <= T0 <= p[P_TC]:
                return theta, 0.0  # stuck for the rest of the interval
            s = 1.0 if T0 > 0.0 else -1.0
        else:
            s = 1.0 if w > 0.0 else -1.0
        Tc = p[P_TC] if s > 0.0 else p[P_TCN]
        b = p[P_B] if s > 0.0 else p[P_BN]
        reg = _regime(u, w, s, p)
        if reg == 0:
            A = (a * u - s * Tc - load) / J
            B = (b + c) / J
        else:
            A = (reg * Tlim - s * Tc - load) / J
            B = b / J
        e, f, g = _coeffs(B, remaining, cc, C_EXACT, 2)
        w_end = w * e + A * f  # the speed at the interval's end if no event comes first
        t_ev = remaining
        event = 0
        w_event = 0.0
        if w != 0.0 and not w_end * s > 0.0:
            tz = _time_to(w, 0.0, A, B)
            if tz < t_ev:
                t_ev, event, w_event = tz, 1, 0.0
        if c > 0.0 and Tlim < math.inf:
            if reg == 0:
                for sign in (1.0, -1.0):
                    wb = (a * u - sign * Tlim) / c
                    if (w - wb) * (w_end - wb) <= 0.0:
                        tb = _time_to(w, wb, A, B)
                        if tb < t_ev:
                            t_ev, event, w_event = tb, 2, wb
            else:
                wb = (a * u - reg * Tlim) / c
                if (w - wb) * (w_end - wb) <= 0.0:
                    tb = _time_to(w, wb, A, B)
                    if tb < t_ev:
                        t_ev, event, w_event = tb, 2, wb
        if event == 0:
            theta += w * f + A * g
            w = w_end
        else:
            theta += w * _phi(B, t_ev) + A * _psi(B, t_ev)
            w = w_event
        remaining -= t_ev
    # pathological event storm (never seen in tests): finish in the last regime
    if remaining > 0.0:
        s = 1.0 if w >= 0.0 else -1.0
        Tc = p[P_TC] if s > 0.0 else p[P_TCN]
        b = p[P_B] if s > 0.0 else p[P_BN]
        A = (a * u - s * Tc - load) / J
        B = (b + c) / J
        theta += w * _phi(B, remaining) + A * _psi(B, remaining)
        w = w * math.exp(-B * remaining) + A * _phi(B, remaining)
    return theta, w


@njit(cache=True, nogil=True, error_model="numpy")
def simulate_zoh(t, u, theta0, w0, p):
    """Positions and speeds at the sample times ``t`` with u[k] held on [t[k], t[k+1])."""
    n = t.shape[0]
    th = np.empty(n)
    om = np.empty(n)
    theta, w = theta0, w0
    th[0], om[0] = theta, w
    cc = np.full(N_CACHE, np.nan)
    for k in range(n - 1):
        theta, w = advance(theta, w, u[k], t[k + 1] - t[k], p, cc)
        th[k + 1], om[k + 1] = theta, w
    return th, om


def kernel_params(J, b, Tc, a, c, Tlim=math.inf, Tc_neg=None, load=0.0, b_neg=None) -> np.ndarray:
    """Pack shaft parameters for the kernel, checking them by name (Tc_neg and b_neg default to Tc, b)."""
    Tc_neg = Tc if Tc_neg is None else Tc_neg
    b_neg = b if b_neg is None else b_neg
    vals = {"J": J, "b": b, "Tc": Tc, "a": a, "c": c, "Tlim": Tlim, "Tc_neg": Tc_neg, "b_neg": b_neg}
    for name, v in vals.items():
        if not (v >= 0) or (name == "J" and not v > 0) or (name != "Tlim" and not math.isfinite(v)):
            raise ValueError(
                f"kernel parameter {name} must be {'positive' if name == 'J' else 'non-negative'} and finite, got {v!r}"
            )
    if not math.isfinite(load):
        raise ValueError(f"kernel parameter load must be finite, got {load!r}")
    return np.array([J, b, Tc, a, c, Tlim, Tc_neg, load, b_neg], dtype=np.float64)
