"""The fine-step kernel's array layouts: the parameter array E (all on the motor shaft, SI) and the state.

Shared by the kernel (:mod:`.ext_kernel`), its exact steps (:mod:`.link`, :mod:`.slack`) and the
effects, which write their parameters into E by these names.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# parameter array layout (all on the motor shaft, SI)
(
    X_JM,
    X_BM,
    X_TCM,
    X_JL,
    X_BL,
    X_TCP,
    X_TCN,
    X_TSX,
    X_WS,
    X_LOAD,
    X_K,
    X_X0,
    X_A,
    X_C,
    X_TLIM,
    X_TAUE,
    X_MODE,
    X_KC,
    X_DC,
    X_GAP,
    X_H,
    X_DBN,
    X_HL,
    X_GRAV,
    X_GN,
    X_GZ,
    X_COG,
    X_CK,
    X_CPH,
    X_DRP,
    X_DRN,
    X_DRE,
    X_NBUMP,
    X_NKNOT,
) = range(34)
# a discovered term's tables (steerid.effects.discovered), after the scalars: MAX_BUMPS bumps of Coulomb friction
# (height, centre, width each) and a torque tabulated on MAX_KNOTS knots (their angles, then their torques)
MAX_BUMPS = 3
MAX_KNOTS = 12
X_BUMP = 34
X_KNOT = X_BUMP + 3 * MAX_BUMPS
X_KTQ = X_KNOT + MAX_KNOTS
# a discovered drift of the Coulomb friction with the time since the set's first experiment (N m/s); the session
# time a shot starts at and the one now (the kernel's, written in its private copy of E)
X_DRIFT = X_KTQ + MAX_KNOTS
X_TSESS = X_DRIFT + 1
X_TNOW = X_DRIFT + 2
N_X = X_DRIFT + 3  # X_DBN: extra viscous friction of the steering body while it moves backwards;
#                           X_HL: the compliant link's explicit sub-step, where its exact step does not apply;
#                           gravity on the steering: X_GRAV sin(X_GN theta - X_GZ) (X_GN = 1/N);
#                           cogging on the motor: X_COG sin(X_CK theta + X_CPH) (X_CK = 2 pi / period);
#                           a discovered drag X_DRP |w|^X_DRE forwards, X_DRN |w|^X_DRE backwards (opposing);
#                           X_NBUMP bumps and X_NKNOT knots in use (rigid layout only)

# E[X_MODE]: how the motor and the steering are joined
MODE_RIGID = 0.0  # one body
MODE_COMPLIANCE = 1.0  # a spring-damper between two bodies (compliance)
MODE_BACKLASH = 2.0  # a gap: the bodies move apart until the slack is taken up (backlash)

# state layout: the motor's angle and speed, the steering's (motor-shaft units), the drive's torque state (a current
# limit's or an inductance's), whether backlash's bodies are engaged; then the compliant link's cached exact step
# (the sub-step, drive damping and steering damping it is for, and ||A||; Phi, Gam and A, 16 numbers each)
S_THM, S_WM, S_THL, S_WL, S_T, S_ENG = 0, 1, 2, 3, 4, 5
S_KEY, S_PHI, S_GAM, S_A = 6, 10, 26, 42
N_S = 58
DT_SLACK = 0.5  # a sub-step within 0.5 / ||A|| of the cached one: the cached step plus a Taylor correction
#                       (a logger's clock jitters by 1e-8 s: a stiff link's ||A|| of 5e6/s made every step a new expm)


def ext_array(**values: float) -> np.ndarray:
    """A parameter array with ``values`` by name (J_m=..., see the X_* constants) and defaults."""
    names = [
        "JM",
        "BM",
        "TCM",
        "JL",
        "BL",
        "TCP",
        "TCN",
        "TSX",
        "WS",
        "LOAD",
        "K",
        "X0",
        "A",
        "C",
        "TLIM",
        "TAUE",
        "MODE",
        "KC",
        "DC",
        "GAP",
        "H",
        "DBN",
        "HL",
        "GRAV",
        "GN",
        "GZ",
        "COG",
        "CK",
        "CPH",
        "DRP",
        "DRN",
        "DRE",
        "NBUMP",
        "NKNOT",
    ]
    E = np.zeros(N_X)
    E[X_TLIM] = math.inf
    E[X_H] = 2e-4
    for k, v in values.items():
        E[names.index(k.upper())] = float(v)
    return E


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def cogging_torque(thm, E):
    """The cogging torque on the motor body at its angle ``thm`` (opposing, as the friction: subtract it from
    the driving torque)."""
    return E[X_COG] * math.sin(E[X_CK] * thm + E[X_CPH]) if E[X_COG] != 0.0 else 0.0


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def gravity_torque(thl, E):
    """Gravity's torque on the steering body at its angle ``thl`` (opposing: subtract it)."""
    return E[X_GRAV] * math.sin(E[X_GN] * thl - E[X_GZ]) if E[X_GRAV] != 0.0 else 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def angle_torques(thm, thl, E):
    """(cogging torque on the motor body, gravity torque on the steering body) at these angles (opposing,
    as the friction: subtract them from the driving torque)."""
    return cogging_torque(thm, E), gravity_torque(thl, E)


@njit(cache=True, nogil=True, error_model="numpy")
def angle_dependent(E) -> bool:
    """Does a torque depend on the angle (a spring, gravity, cogging, a discovered term of the angle)? Then no
    exact step over a long interval."""
    return E[X_K] != 0.0 or E[X_GRAV] != 0.0 or E[X_COG] != 0.0 or E[X_NBUMP] > 0.0 or E[X_NKNOT] > 0.0


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def discovered_on(E) -> bool:
    """Does the model carry a discovered term (steerid.effects.discovered)?"""
    return E[X_NBUMP] > 0.0 or E[X_NKNOT] > 0.0 or E[X_DRP] != 0.0 or E[X_DRN] != 0.0 or E[X_DRIFT] != 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def at_session(E, t_session):
    """``E`` for a shot whose time 0 lies at session time ``t_session``: a private copy with it written where the
    model's friction drifts (the kernels then write the time now into that copy), ``E`` itself otherwise."""
    if E[X_DRIFT] == 0.0:
        return E
    out = E.copy()
    out[X_TSESS] = t_session
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def discovered_terms(th, w, E):
    """(extra Coulomb friction, extra opposing torque) of the discovered terms at angle ``th`` and speed ``w``:
    the friction bumps sum height exp(-((th - centre)/width)^2); the tabulated torque linear between its knots
    (held beyond the first and the last) plus the drag, opposing the motion; a drift of the friction at the session
    time ``E[X_TNOW]``."""
    bump = E[X_DRIFT] * E[X_TNOW]
    for i in range(int(E[X_NBUMP])):
        h, c, wd = E[X_BUMP + 3 * i], E[X_BUMP + 3 * i + 1], E[X_BUMP + 3 * i + 2]
        z = (th - c) / wd
        if z * z < 700.0:
            bump += h * math.exp(-z * z)
    tq = 0.0
    nk = int(E[X_NKNOT])
    if nk > 0:
        if th <= E[X_KNOT]:
            tq = E[X_KTQ]
        elif th >= E[X_KNOT + nk - 1]:
            tq = E[X_KTQ + nk - 1]
        else:
            for i in range(nk - 1):
                a, b = E[X_KNOT + i], E[X_KNOT + i + 1]
                if th <= b:
                    f = (th - a) / (b - a) if b > a else 0.0
                    tq = E[X_KTQ + i] + f * (E[X_KTQ + i + 1] - E[X_KTQ + i])
                    break
    if w > 0.0:
        tq += E[X_DRP] * w ** E[X_DRE]
    elif w < 0.0:
        tq -= E[X_DRN] * (-w) ** E[X_DRE]
    return bump, tq


def kernel_array(a) -> np.ndarray:
    """``a`` as a writeable, contiguous float64 array, a copy only where it is not one: numba compiles a kernel
    anew for a read-only array (a recording's are), so the callers pass this one kind (make install caches it)."""
    return np.require(a, np.float64, ("C", "W"))
