"""The exact step of two bodies joined by a spring-damper (the compliance layout of the fine-step kernel).

While both bodies keep their direction through a sub-step, everything acting on them is linear
in the state (viscous friction, back-EMF, the link's spring and damper, a centering spring) or
held (Coulomb and Stribeck friction, drive torque, constant load), so the state z = [th_m, w_m,
th_l, w_l] obeys dz/dt = A z + f and advances exactly by

    z(h) = Phi z(0) + Gam f,    Phi = expm(A h),    Gam = integral_0^h expm(A s) ds.

A stiff or strongly damped link then costs nothing extra: the explicit treatment it replaces held
the link torque over a sub-step and needed sub-steps of 0.5 J/d (10 us at fitted dampings).

Phi and Gam come from scaling and squaring of their Taylor series (||A h|| / 2^s <= 1/4, 12 terms:
a truncation below 1e-16 relative), checked against scipy.linalg.expm in tests/test_kernel.py.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .bodies import stribeck_excess
from .layout import (
    DT_SLACK,
    S_A,
    S_GAM,
    S_KEY,
    S_THL,
    S_THM,
    S_WL,
    S_WM,
    S_PHI,
    X_BL,
    X_BM,
    X_DBN,
    X_DC,
    X_JL,
    X_JM,
    X_K,
    X_KC,
    X_LOAD,
    X_TCM,
    X_TCN,
    X_TCP,
    X_TSX,
    X_WS,
    X_X0,
)

TERMS = 12
TAYLOR_TOL = 1e-14  # a cached step's Taylor correction stops when its next term is this small, relative


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _mul(a, b, out):
    for i in range(4):
        for j in range(4):
            s = 0.0
            for k in range(4):
                s += a[i, k] * b[k, j]
            out[i, j] = s


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def row_norm(A):
    """||A||, the largest row sum of |A| of a 4 x 4 matrix."""
    norm = 0.0
    for i in range(4):
        r = 0.0
        for j in range(4):
            r += abs(A[i, j])
        norm = max(norm, r)
    return norm


@njit(cache=True, nogil=True, error_model="numpy")
def expm_pair(A, h, phi, gam):
    """Phi = expm(A h) and Gam = int_0^h expm(A s) ds of a 4 x 4 matrix ``A``, written into phi, gam."""
    norm = row_norm(A) * h
    s = 0
    while norm > 0.25 and s < 60:
        norm *= 0.5
        s += 1
    hs = h / 2.0**s
    M = A * hs
    term = np.eye(4)
    tmp = np.empty((4, 4))
    # Phi = sum M^k / k!,  Gam = hs sum M^k / (k + 1)!
    for i in range(4):
        for j in range(4):
            phi[i, j] = term[i, j]
            gam[i, j] = term[i, j]
    for k in range(1, TERMS + 1):
        _mul(term, M, tmp)
        for i in range(4):
            for j in range(4):
                term[i, j] = tmp[i, j] / k
                phi[i, j] += term[i, j]
                gam[i, j] += term[i, j] / (k + 1)
    gam *= hs
    # doubling: Phi(2h) = Phi(h)^2, Gam(2h) = Gam(h) + Phi(h) Gam(h)
    for _ in range(s):
        _mul(phi, gam, tmp)
        gam += tmp
        _mul(phi, phi, tmp)
        phi[:, :] = tmp


@njit(cache=True, nogil=True, error_model="numpy")
def link_matrix(Jm, Bm, Jl, Bl, kc, dc, k, A):
    """A of the two bodies: motor (Jm, viscous Bm), steering (Jl, Bl, centering stiffness k), the
    link's stiffness kc and damping dc between them."""
    A[:, :] = 0.0
    A[0, 1] = 1.0
    A[1, 0] = -kc / Jm
    A[1, 1] = -(Bm + dc) / Jm
    A[1, 2] = kc / Jm
    A[1, 3] = dc / Jm
    A[2, 3] = 1.0
    A[3, 0] = kc / Jl
    A[3, 1] = dc / Jl
    A[3, 2] = -(kc + k) / Jl
    A[3, 3] = -(Bl + dc) / Jl


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def taylor_rest(st, z0, z1, z2, z3, f1, f3, delta):
    """z advanced by a short ``delta`` (|A delta| <= DT_SLACK): the Taylor series of dz/dt = A z + f, summed
    until its next term is below TAYLOR_TOL of the state's scale (about 5 terms at |A delta| = 0.01, 14 at 0.5)."""
    A = S_A
    v0 = st[A] * z0 + st[A + 1] * z1 + st[A + 2] * z2 + st[A + 3] * z3
    v1 = st[A + 4] * z0 + st[A + 5] * z1 + st[A + 6] * z2 + st[A + 7] * z3 + f1
    v2 = st[A + 8] * z0 + st[A + 9] * z1 + st[A + 10] * z2 + st[A + 11] * z3
    v3 = st[A + 12] * z0 + st[A + 13] * z1 + st[A + 14] * z2 + st[A + 15] * z3 + f3
    x = abs(delta) * st[S_KEY + 3]  # |A delta|: the n-th term is at most x^n / n! of the first
    bound = 1.0
    c = delta
    for n in range(1, 40):
        z0, z1, z2, z3 = z0 + c * v0, z1 + c * v1, z2 + c * v2, z3 + c * v3
        bound *= x / (n + 1)
        if bound < TAYLOR_TOL:
            break
        c *= delta / (n + 1)
        w0 = st[A] * v0 + st[A + 1] * v1 + st[A + 2] * v2 + st[A + 3] * v3
        w1 = st[A + 4] * v0 + st[A + 5] * v1 + st[A + 6] * v2 + st[A + 7] * v3
        w2 = st[A + 8] * v0 + st[A + 9] * v1 + st[A + 10] * v2 + st[A + 11] * v3
        w3 = st[A + 12] * v0 + st[A + 13] * v1 + st[A + 14] * v2 + st[A + 15] * v3
        v0, v1, v2, v3 = w0, w1, w2, w3
    return z0, z1, z2, z3


@njit(cache=True, nogil=True, error_model="numpy")
def link_exact(st, F, Bd, h, E) -> bool:
    """The compliant link's exact sub-step: the state in st advanced in place and True when neither
    body stops, turns or breaks away within it; else the state untouched and False (st's cached
    matrices may be renewed either way).

    Both bodies moving, each in its direction: the pair's linear system. The steering at rest and
    held by its static friction to the end of the sub-step: the motor's system against a fixed end.
    Both at rest and held: nothing moves (the held torques are constant).
    """
    thm, wm, thl, wl = st[S_THM], st[S_WM], st[S_THL], st[S_WL]
    Tcm, kc, dc = E[X_TCM], E[X_KC], E[X_DC]
    tcp, tcn, tsx, ws, dbn = E[X_TCP], E[X_TCN], E[X_TSX], E[X_WS], E[X_DBN]
    load, k, x0 = E[X_LOAD], E[X_K], E[X_X0]
    m_dir = Tcm > 0.0  # the motor's torques depend on its direction
    l_dir = tcp > 0.0 or tcn > 0.0 or tsx > 0.0 or dbn > 0.0
    pinned = l_dir and wl == 0.0  # the steering at rest (Karnopp: held while it can be)
    if pinned:
        Fl = kc * (thm - thl) + dc * wm - load - k * (thl - x0)
        if Fl > tcp + tsx or Fl < -(tcn + tsx):
            return False  # it breaks away now: the explicit steps resolve it
        if wm == 0.0 and abs(F - kc * (thm - thl)) <= Tcm:
            return True  # both held: nothing moves
    if m_dir and wm == 0.0:
        return False
    sm = 1.0 if wm >= 0.0 else -1.0
    sl = 1.0 if wl >= 0.0 else -1.0
    Bls = -1.0 if pinned else E[X_BL] + (dbn if sl < 0.0 else 0.0)  # (the cache key; -1: the pinned system)
    # logged times jitter: a sub-step close to the cached one reuses it and corrects for the difference
    delta = h - st[S_KEY]
    if not (abs(delta) * st[S_KEY + 3] <= DT_SLACK and st[S_KEY + 1] == Bd and st[S_KEY + 2] == Bls):
        A = np.empty((4, 4))
        link_matrix(E[X_JM], E[X_BM] + Bd, E[X_JL], max(Bls, 0.0), kc, dc, k, A)
        if pinned:
            A[2, :] = 0.0
            A[3, :] = 0.0
        phi = np.empty((4, 4))
        gam = np.empty((4, 4))
        expm_pair(A, h, phi, gam)
        for i in range(4):
            for j in range(4):
                st[S_PHI + 4 * i + j] = phi[i, j]
                st[S_GAM + 4 * i + j] = gam[i, j]
                st[S_A + 4 * i + j] = A[i, j]
        st[S_KEY], st[S_KEY + 1], st[S_KEY + 2], st[S_KEY + 3] = h, Bd, Bls, max(row_norm(A), 1e-300)
        delta = 0.0
    frl = (tcp if sl > 0.0 else tcn) + stribeck_excess(wl, tsx, ws)
    # positions relative to the motor's (the link and the friction do not care where the pair is)
    r = thm
    z0, z1, z2, z3 = 0.0, wm, thl - r, wl
    f1 = (F - Tcm * sm) / E[X_JM]
    f3 = 0.0 if pinned else (-load + k * (x0 - r) - frl * sl) / E[X_JL]
    P, G = S_PHI, S_GAM
    n0 = st[P] * z0 + st[P + 1] * z1 + st[P + 2] * z2 + st[P + 3] * z3 + st[G + 1] * f1 + st[G + 3] * f3
    n1 = st[P + 4] * z0 + st[P + 5] * z1 + st[P + 6] * z2 + st[P + 7] * z3 + st[G + 5] * f1 + st[G + 7] * f3
    n2 = st[P + 8] * z0 + st[P + 9] * z1 + st[P + 10] * z2 + st[P + 11] * z3 + st[G + 9] * f1 + st[G + 11] * f3
    n3 = st[P + 12] * z0 + st[P + 13] * z1 + st[P + 14] * z2 + st[P + 15] * z3 + st[G + 13] * f1 + st[G + 15] * f3
    if delta != 0.0:
        n0, n1, n2, n3 = taylor_rest(st, n0, n1, n2, n3, f1, f3, delta)
    if m_dir and n1 * sm <= 0.0:
        return False
    if pinned:
        n3 = 0.0
        Fl = kc * (n0 - n2) + dc * n1 - load - k * (thl - x0)
        if Fl > tcp + tsx or Fl < -(tcn + tsx):
            return False  # it broke away within the sub-step
    elif l_dir and n3 * sl <= 0.0:
        return False
    st[S_THM], st[S_WM], st[S_THL], st[S_WL] = r + n0, n1, r + n2, n3
    return True
