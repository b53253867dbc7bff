"""Backlash's exact step: a sample interval in one step while the contact neither closes nor opens."""

from __future__ import annotations

from numba import njit

from .bodies import body_step, drive_torque, stribeck_excess
from .kernel import C_BOTH, C_MOTOR, C_STEER
from .layout import (
    S_ENG,
    S_T,
    S_THL,
    S_THM,
    S_WL,
    S_WM,
    X_BL,
    X_BM,
    X_DBN,
    X_GAP,
    X_JL,
    X_JM,
    X_K,
    X_LOAD,
    X_TAUE,
    X_TCM,
    X_TCN,
    X_TCP,
    X_TSX,
    X_WS,
)


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def contact_opens(eng, F, Bd, wm, Fl_ext, E) -> bool:
    """Backlash, engaged in direction ``eng``: does the motor leave the contact (the contact torque that
    moving the pair together needs would pull)?"""
    Tcm = E[X_TCM]
    if wm == 0.0:
        return eng * F < -Tcm  # the motor breaks away backwards on its own
    tcp, tcn, tsx, ws, Bl = E[X_TCP], E[X_TCN], E[X_TSX], E[X_WS], E[X_BL]
    s = 1.0 if wm > 0.0 else -1.0
    frl = (tcp if s > 0.0 else tcn) + stribeck_excess(wm, tsx, ws)
    bl_s = Bl if s > 0.0 else Bl + E[X_DBN]
    alpha = (F + Fl_ext - s * (Tcm + frl) - (E[X_BM] + bl_s + Bd) * wm) / (E[X_JM] + E[X_JL])
    link = F - s * Tcm - (E[X_BM] + Bd) * wm - E[X_JM] * alpha
    return eng * link < 0.0


@njit(cache=True, nogil=True, error_model="numpy")
def slack_exact(st, u, h, E, cc) -> bool:
    """Backlash through all of ``h`` in one exact step (st advanced in place, True) when the contact
    neither closes nor opens within it; else st untouched and False (the sub-steps resolve the event).

    Without a spring, Stribeck friction or a lag the held forces do not depend on position or time,
    and each body's own motion is exact (:func:`_body`). Engaged, the pair moves as one body: while
    it keeps its direction and the drive its regime the contact torque is affine in the speed and
    the speed monotonic, so a contact that holds at both ends of the step held throughout. Apart, each
    body's speed is monotonic (or stops and turns once), so the bodies' relative motion within the
    step is at most h times the sum of their largest end speeds: no contact while that is less than
    the play left.
    """
    if E[X_K] != 0.0 or (E[X_WS] > 0.0 and E[X_TSX] > 0.0) or E[X_TAUE] > 0.0:
        return False  # position- or time-dependent forces: sub-steps
    thm, wm, thl, wl, eng = st[S_THM], st[S_WM], st[S_THL], st[S_WL], st[S_ENG]
    F, Bd = drive_torque(u, wm, st[S_T], E)
    Fl_ext = -E[X_LOAD]
    half = 0.5 * E[X_GAP]
    if eng != 0.0:
        if contact_opens(eng, F, Bd, wm, Fl_ext, E):
            return False
        thm1, wm1 = body_step(
            thm,
            wm,
            F + Fl_ext,
            E[X_BM] + E[X_BL] + Bd,
            E[X_JM] + E[X_JL],
            E[X_TCM] + E[X_TCP],
            E[X_TCM] + E[X_TCN],
            E[X_TSX],
            E[X_WS],
            h,
            E[X_DBN],
            cc,
            C_BOTH,
        )
        if wm * wm1 < 0.0 or (wm == 0.0 and wm1 != 0.0):
            return False  # turned or broke away
        F1, Bd1 = drive_torque(u, wm1, st[S_T], E)
        if F1 != F or Bd1 != Bd or contact_opens(eng, F, Bd, wm1, Fl_ext, E):
            return False
        st[S_THM], st[S_WM] = thm1, wm1
        st[S_THL], st[S_WL] = thm1 - eng * half, wm1
        return True
    thm1, wm1 = body_step(thm, wm, F, E[X_BM] + Bd, E[X_JM], E[X_TCM], E[X_TCM], 0.0, 0.0, h, 0.0, cc, C_MOTOR)
    F1, Bd1 = drive_torque(u, wm1, st[S_T], E)
    if F1 != F or Bd1 != Bd:
        return False
    thl1, wl1 = body_step(
        thl, wl, Fl_ext, E[X_BL], E[X_JL], E[X_TCP], E[X_TCN], E[X_TSX], E[X_WS], h, E[X_DBN], cc, C_STEER
    )
    reach = h * (max(abs(wm), abs(wm1)) + max(abs(wl), abs(wl1)))
    if half - abs(thm - thl) <= reach:
        return False
    st[S_THM], st[S_WM], st[S_THL], st[S_WL] = thm1, wm1, thl1, wl1
    return True
