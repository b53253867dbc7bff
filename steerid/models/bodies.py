"""One body's sub-step and the drive's torque: the pieces every layout of the fine-step kernel is made of."""

from __future__ import annotations

import math

from numba import njit

from .kernel import _coeffs, _phi, _psi, _time_to
from .layout import X_A, X_C, X_TAUE, X_TLIM


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def stribeck_excess(w, tsx, ws):
    """Stribeck's friction above the Coulomb level at speed ``w``: tsx exp(-(w/ws)^2) (0 without a Stribeck speed).
    Beyond 27 ws it is exactly 0 in floating point: returned without the exponential, whose underflow path in
    libm cost three times a whole sub-step."""
    if not ws > 0.0:
        return 0.0
    z = (w / ws) ** 2
    return tsx * math.exp(-z) if z < 746.0 else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def body_step(th, w, F, B, J, tcp, tcn, tsx, ws, h, dbn, cc, o):
    """One sub-step of a body: torque F held, linear damping B exact (B + dbn while moving
    backwards), Karnopp stick-slip; ``cc[o:o + 5]`` the body's coefficient cache (kernel._coeffs:
    a body's sub-steps mostly share one length and one damping; ``o`` -1: no cache, a one-off interval).

    A body that stops within the sub-step spends the rest of it stuck or moving off the
    other way, as the held torque decides (so a reversal costs no time).
    """
    left = h
    for it in range(3):
        if w == 0.0:
            if F > tcp + tsx:
                s = 1.0
            elif F < -(tcn + tsx):
                s = -1.0
            else:
                return th, 0.0
        else:
            s = 1.0 if w > 0.0 else -1.0
        tc = tcp if s > 0.0 else tcn
        Bj = (B if s > 0.0 else B + dbn) / J
        fr = tc + stribeck_excess(w, tsx, ws)
        A = (F - s * fr) / J
        if it == 0 and o >= 0:
            e, f, g = _coeffs(Bj, left, cc, o, 1)
        else:
            e, f, g = math.exp(-Bj * left), _phi(Bj, left), _psi(Bj, left)
        w1 = w * e + A * f
        if w1 * s > 0.0:
            return th + w * f + A * g, w1
        tz = _time_to(w, 0.0, A, Bj) if w != 0.0 else 0.0
        if tz > left:
            tz = left
        th += w * _phi(Bj, tz) + A * _psi(Bj, tz)
        w = 0.0
        left -= tz
        if left <= 0.0 or tz == 0.0:
            return th, 0.0
    return th, w


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def drive_torque(u, w, T, E):
    """(torque held over the sub-step, extra linear damping) of the drive."""
    a, c, Tlim = E[X_A], E[X_C], E[X_TLIM]
    if E[X_TAUE] > 0.0:
        return T, 0.0  # the lagged torque state carries the back-EMF
    raw = a * u - c * w
    if raw > Tlim:
        return Tlim, 0.0
    if raw < -Tlim:
        return -Tlim, 0.0
    return a * u, c
