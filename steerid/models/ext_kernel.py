"""Fine-step simulation of the extended model: every effect of docs/model.md.

The base model with the drive's current limit and dead time has an exact solution
(:mod:`.kernel`). The other effects (an electrical lag, Stribeck friction, a spring, a
second body behind a compliant or slack chain) do not, so this kernel steps in sub-steps of
at most ``E[X_H]`` seconds. Within a sub-step each body is advanced with its linear part
(viscous friction, back-EMF) solved exactly and the rest (Coulomb/Stribeck friction, spring,
link torque, drive torque) held, so the base model stays exact at any step and only the
effects carry an O(h) error. Stick-slip is Karnopp's: a body at rest stays at rest while the
torque on it stays within its static friction, and a body whose speed would cross zero
within a sub-step stops there.

Two layouts have exact steps of their own, so that a stiff link or a wide gap costs no more than
the rigid model: a compliant pair advances by its linear system's matrix exponential while neither
body stops or turns (:mod:`.link`), a pair with backlash by one body step per interval while the
contact neither closes nor opens (:mod:`.slack`); sub-steps resolve the events in between. The array
layouts are in :mod:`.layout`, one body's step and the drive's torque in :mod:`.bodies`.

Layout ``mode``: 0 one rigid body; 1 motor and steering joined by a spring-damper
(compliance); 2 motor and steering joined through a gap (backlash, inelastic contact). In
two-body modes the motor body has the motor's own inertia and friction and the steering
body the load's (reflected to the motor shaft); the encoder measures the motor body. At the
start of every shot the two bodies are aligned (a compliant chain unloaded, the slack
centred), unless the shot says where in the slack it starts (``s0``: the motor's lead over the
steering as a fraction of half the gap, -1 to 1).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .bodies import body_step, drive_torque
from .kernel import (
    C_BOTH,
    C_MOTOR,
    C_STEER,
    N_CACHE,
    N_P,
    P_A,
    P_B,
    P_BN,
    P_C,
    P_J,
    P_LOAD,
    P_TC,
    P_TCN,
    P_TLIM,
    advance,
)
from .layout import (
    S_ENG,
    S_T,
    S_THL,
    S_THM,
    S_WL,
    S_WM,
    MODE_BACKLASH,
    MODE_COMPLIANCE,
    MODE_RIGID,
    N_S,
    S_KEY,
    X_A,
    X_BL,
    X_BM,
    X_C,
    X_COG,
    X_DBN,
    X_DC,
    X_GAP,
    X_GRAV,
    X_H,
    X_HL,
    X_JL,
    X_JM,
    X_K,
    X_KC,
    X_LOAD,
    X_MODE,
    X_TAUE,
    X_TCM,
    X_TCN,
    X_TCP,
    X_TLIM,
    X_TNOW,
    X_TSESS,
    X_TSX,
    X_WS,
    X_X0,
    X_DRIFT,
    angle_dependent,
    at_session,
    cogging_torque,
    discovered_on,
    discovered_terms,
    gravity_torque,
)
from .link import link_exact
from .slack import contact_opens, slack_exact


@njit(cache=True, nogil=True, error_model="numpy")
def _rigid_exact(E) -> bool:
    """One rigid body without lag, Stribeck or spring: the exact kernel solves it at any step."""
    return (
        E[X_MODE] == MODE_RIGID
        and E[X_TAUE] == 0.0
        and (E[X_WS] == 0.0 or E[X_TSX] == 0.0)
        and not angle_dependent(E)
        and not discovered_on(E)
    )


@njit(cache=True, nogil=True, error_model="numpy")
def _exact_params(E):
    p = np.empty(N_P)
    p[P_J] = E[X_JM] + E[X_JL]
    p[P_B] = E[X_BM] + E[X_BL]
    p[P_TC] = E[X_TCM] + E[X_TCP]
    p[P_A], p[P_C], p[P_TLIM] = E[X_A], E[X_C], E[X_TLIM]
    p[P_TCN] = E[X_TCM] + E[X_TCN]
    p[P_LOAD] = E[X_LOAD]
    p[P_BN] = p[P_B] + E[X_DBN]
    return p


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _rigid_substep(th, w, F, Bd, grav, h, E, cc, bump=0.0):
    """One sub-step of the one rigid body: ``F`` the drive's torque less cogging (and less a discovered term's
    torque), ``grav`` gravity's torque (at the sub-step's midpoint angle), ``bump`` a discovered term's extra
    Coulomb friction; the constant load and the spring from the angle (the rigid branch of both
    :func:`_rigid_steps` and :func:`_advance_p`)."""
    Fl = F - E[X_LOAD] - E[X_K] * (th - E[X_X0]) - grav
    return body_step(
        th,
        w,
        Fl,
        E[X_BM] + E[X_BL] + Bd,
        E[X_JM] + E[X_JL],
        E[X_TCM] + E[X_TCP] + bump,
        E[X_TCM] + E[X_TCN] + bump,
        E[X_TSX],
        E[X_WS],
        h,
        E[X_DBN],
        cc,
        C_BOTH,
    )


@njit(cache=True, nogil=True, error_model="numpy")
def _rigid_substep_discovered(th, w, F, Bd, grav, h, E, cc):
    """:func:`_rigid_substep` with a discovered term's friction bumps and torque (its drag too) at the sub-step's
    start (a function of its own: the branch inside the common sub-step cost the models without one 30 %)."""
    bump, tq = discovered_terms(th, w, E)
    # (a friction drifting down never below none)
    bump = max(bump, -(E[X_TCM] + min(E[X_TCP], E[X_TCN])))
    return _rigid_substep(th, w, F - tq, Bd, grav, h, E, cc, bump)


@njit(cache=True, nogil=True, error_model="numpy")
def _rigid_steps(th, w, u, h_total, E, cc):
    """One rigid body without a lag, advanced by ``h_total`` in sub-steps (Stribeck, a spring, gravity,
    cogging), the state in locals."""
    n = int(math.ceil(h_total / E[X_H] - 1e-3))  # (0.1 % over: jittered logs keep a steady sub-step)
    if n < 1:
        n = 1
    h = h_total / n
    disc = discovered_on(E)
    for _ in range(n):
        F, Bd = drive_torque(u, w, 0.0, E)
        # gravity held at the sub-step's midpoint angle: O(h^2), not O(h) (a pendulum's free run); the detents and a
        # spring at its start (their fits' starts and the scorecards were found on that)
        grav = gravity_torque(th + 0.5 * h * w, E)
        if disc:
            th, w = _rigid_substep_discovered(th, w, F - cogging_torque(th, E), Bd, grav, h, E, cc)
        else:
            th, w = _rigid_substep(th, w, F - cogging_torque(th, E), Bd, grav, h, E, cc)
    return th, w


@njit(cache=True, nogil=True, inline="always", error_model="numpy")
def _one_body(th, w, u, h, E, p, rigid, cc):
    """One rigid body without a lag advanced by ``h``: exactly (``rigid``, :func:`_rigid_exact`) or in sub-steps."""
    if rigid:
        return advance(th, w, u, h, p, cc)
    return _rigid_steps(th, w, u, h, E, cc)


@njit(cache=True, nogil=True, error_model="numpy")
def _advance_p(st, u, h_total, E, p, rigid, cc):
    """Advance state st = [th_m, w_m, th_l, w_l, T, engaged] by h_total with input u; ``p`` the exact
    kernel's parameters (:func:`_exact_params`), ``rigid`` whether it applies (:func:`_rigid_exact`) and ``cc``
    its coefficient cache."""
    if rigid:
        th, w = advance(st[S_THM], st[S_WM], u, h_total, p, cc)
        st[S_THM], st[S_WM], st[S_THL], st[S_WL] = th, w, th, w
        return
    if E[X_MODE] == MODE_BACKLASH and not angle_dependent(E) and slack_exact(st, u, h_total, E, cc):
        return
    n = int(math.ceil(h_total / E[X_H] - 1e-3))  # (0.1 % over: jittered logs keep a steady sub-step)
    if n < 1:
        n = 1
    h = h_total / n
    mode = E[X_MODE]
    Jm, Bm, Tcm = E[X_JM], E[X_BM], E[X_TCM]
    Jl, Bl = E[X_JL], E[X_BL]
    tcp, tcn, tsx, ws = E[X_TCP], E[X_TCN], E[X_TSX], E[X_WS]
    load, k, x0 = E[X_LOAD], E[X_K], E[X_X0]
    taue = E[X_TAUE]
    dbn = E[X_DBN]
    angular = E[X_GRAV] != 0.0 or E[X_COG] != 0.0  # the compliant pair's exact step holds no angle torques
    disc = discovered_on(E)
    g = math.exp(-h / taue) if taue > 0.0 else 0.0  # the lag's decay over one sub-step (all are h long)
    thm, wm, thl, wl, T, eng = (
        st[S_THM],
        st[S_WM],
        st[S_THL],
        st[S_WL],
        st[S_T],
        st[S_ENG],
    )  # (in locals over the sub-steps)
    for _ in range(n):
        F, Bd = drive_torque(u, wm, T, E)
        # cogging acts on the motor, gravity on the steering (held at the sub-step's midpoint angle in the rigid
        # mode, as in _rigid_steps)
        grav = gravity_torque(thm + 0.5 * h * wm if mode == MODE_RIGID else thl, E)
        F -= cogging_torque(thm, E)
        if mode == MODE_RIGID:
            if disc:
                thm, wm = _rigid_substep_discovered(thm, wm, F, Bd, grav, h, E, cc)
            else:
                thm, wm = _rigid_substep(thm, wm, F, Bd, grav, h, E, cc)
            thl, wl = thm, wm
        elif mode == MODE_COMPLIANCE:
            st[S_THM], st[S_WM], st[S_THL], st[S_WL] = thm, wm, thl, wl  # the link's exact step advances the array
            if angular or not link_exact(st, F, Bd, h, E):
                # a body at rest or turning within the sub-step: explicit sub-steps (link torque held)
                nf = max(1, int(math.ceil(h / E[X_HL] - 1e-9))) if E[X_HL] > 0.0 else 1
                hf = h / nf
                for _f in range(nf):
                    link = E[X_KC] * (thm - thl) + E[X_DC] * (wm - wl)
                    thm1, wm1 = body_step(thm, wm, F - link, Bm + Bd, Jm, Tcm, Tcm, 0.0, 0.0, hf, 0.0, cc, C_MOTOR)
                    grav = gravity_torque(thl, E) if angular else 0.0
                    thl, wl = body_step(
                        thl, wl, link - load - k * (thl - x0) - grav, Bl, Jl, tcp, tcn, tsx, ws, hf, dbn, cc, C_STEER
                    )
                    thm, wm = thm1, wm1
            else:
                thm, wm, thl, wl = st[S_THM], st[S_WM], st[S_THL], st[S_WL]
        else:
            half = 0.5 * E[X_GAP]
            Fl_ext = -load - k * (thl - x0) - grav
            if eng != 0.0:
                # engaged: does the motor keep pushing the steering? (else it leaves the contact)
                J = Jm + Jl
                if contact_opens(eng, F, Bd, wm, Fl_ext, E):
                    eng = 0.0
                else:
                    thm, wm = body_step(
                        thm, wm, F + Fl_ext, Bm + Bl + Bd, J, Tcm + tcp, Tcm + tcn, tsx, ws, h, dbn, cc, C_BOTH
                    )
                    thl, wl = thm - eng * half, wm
            if eng == 0.0:
                d0 = thm - thl
                thm1, wm1 = body_step(thm, wm, F, Bm + Bd, Jm, Tcm, Tcm, 0.0, 0.0, h, 0.0, cc, C_MOTOR)
                thl1, wl1 = body_step(thl, wl, Fl_ext, Bl, Jl, tcp, tcn, tsx, ws, h, dbn, cc, C_STEER)
                d1 = thm1 - thl1
                if d1 >= half or d1 <= -half:
                    # contact within the sub-step: at the fraction f where the gap closed (linear in
                    # the relative motion), merge inelastically, and go on together for the rest
                    eng = 1.0 if d1 > 0.0 else -1.0
                    den = eng * (d1 - d0)
                    f = (half - eng * d0) / den if den > 0.0 else 1.0
                    f = min(max(f, 0.0), 1.0)
                    thm = thm + f * (thm1 - thm)
                    wc = (Jm * (wm + f * (wm1 - wm)) + Jl * (wl + f * (wl1 - wl))) / (Jm + Jl)
                    rest = (1.0 - f) * h
                    if rest > 0.0:
                        thm, wc = body_step(
                            thm, wc, F + Fl_ext, Bm + Bl + Bd, Jm + Jl, Tcm + tcp, Tcm + tcn, tsx, ws, rest, dbn, cc, -1
                        )
                    wm, wl = wc, wc
                    thl = thm - eng * half
                else:
                    thm, wm, thl, wl = thm1, wm1, thl1, wl1
        if taue > 0.0:
            target = E[X_A] * u - E[X_C] * wm
            T = T * g + target * (1.0 - g)
            Tlim = E[X_TLIM]
            if T > Tlim:
                T = Tlim
            elif T < -Tlim:
                T = -Tlim
    st[S_THM], st[S_WM], st[S_THL], st[S_WL], st[S_T], st[S_ENG] = thm, wm, thl, wl, T, eng


@njit(cache=True, nogil=True, error_model="numpy")
def start_state(seg_t, seg_u, t0, theta0, w0, E, s0=0.0):
    """The state [th_m, w_m, th_l, w_l, T, engaged] a shot starts in: both bodies at ``theta0`` moving at
    ``w0`` (with backlash, the motor ``s0`` half-gaps ahead of the steering), the drive in its steady state."""
    st = np.zeros(N_S)
    st[S_KEY + 3] = math.inf  # no exact link step cached yet
    st[S_THM], st[S_WM], st[S_THL], st[S_WL] = theta0, w0, theta0, w0
    if E[X_MODE] == MODE_BACKLASH:
        st[S_THL] = theta0 - s0 * 0.5 * E[X_GAP]
    if E[X_TAUE] > 0.0:
        j = 0
        while j + 1 < seg_t.shape[0] and seg_t[j + 1] <= t0:
            j += 1
        raw = E[X_A] * seg_u[j] - E[X_C] * w0
        st[S_T] = min(max(raw, -E[X_TLIM]), E[X_TLIM])
    return st


@njit(cache=True, nogil=True, error_model="numpy")
def run_from(seg_t, seg_u, t_out, st, E):
    """Motor-shaft position and speed at ``t_out`` from the state ``st`` at ``t_out[0]`` (advanced in place)."""
    n = t_out.shape[0]
    m = seg_t.shape[0]
    th = np.empty(n)
    om = np.empty(n)
    j = 0
    while j + 1 < m and seg_t[j + 1] <= t_out[0]:
        j += 1
    th[0], om[0] = st[S_THM], st[S_WM]
    t_now = t_out[0]
    p, rigid = _exact_params(E), _rigid_exact(E)
    drift = E[X_DRIFT] != 0.0  # (E is then the caller's private copy: the session time is written in it)
    cc = np.full(N_CACHE, np.nan)
    if rigid or (E[X_MODE] == MODE_RIGID and E[X_TAUE] == 0.0):
        # one body, its state in locals: the exact kernel alone, or sub-steps (Stribeck, a spring, gravity,
        # cogging); the general loop's state array, written at every input change, made these 1.7x slower
        x, w = st[S_THM], st[S_WM]
        for k in range(1, n):
            t_end = t_out[k]
            if drift:
                E[X_TNOW] = E[X_TSESS] + t_now
            while j + 1 < m and seg_t[j + 1] < t_end:
                tb = seg_t[j + 1]
                if tb > t_now:
                    x, w = _one_body(x, w, seg_u[j], tb - t_now, E, p, rigid, cc)
                    t_now = tb
                j += 1
            x, w = _one_body(x, w, seg_u[j], t_end - t_now, E, p, rigid, cc)
            t_now = t_end
            th[k], om[k] = x, w
        st[S_THM], st[S_WM], st[S_THL], st[S_WL] = x, w, x, w
        return th, om
    for k in range(1, n):
        t_end = t_out[k]
        if drift:
            E[X_TNOW] = E[X_TSESS] + t_now
        while j + 1 < m and seg_t[j + 1] < t_end:
            tb = seg_t[j + 1]
            if tb > t_now:
                _advance_p(st, seg_u[j], tb - t_now, E, p, rigid, cc)
                t_now = tb
            j += 1
        _advance_p(st, seg_u[j], t_end - t_now, E, p, rigid, cc)
        t_now = t_end
        th[k], om[k] = st[S_THM], st[S_WM]
    return th, om


@njit(cache=True, nogil=True, error_model="numpy")
def simulate_ext(seg_t, seg_u, t_out, theta0, w0, E, s0=0.0, t_session=0.0):
    """Motor-shaft position and speed at ``t_out``; input seg_u[j] from seg_t[j] (seg_u[0] before).

    ``s0``: with backlash, where in the gap the shot starts (motor ahead of the steering by
    s0 half-gaps); 0 centred. ``t_session``: the session time (s since the set's first experiment) at which
    ``t_out``'s time 0 lies (a drifting friction's clock)."""
    E = at_session(E, t_session)
    st = start_state(seg_t, seg_u, t_out[0], theta0, w0, E, s0)
    return run_from(seg_t, seg_u, t_out, st, E)


@njit(cache=True, nogil=True, error_model="numpy")
def simulate_ext_packed(t_out, o_out, t_in, u_in, o_in, theta0, w0, E, delay, s0, chain, t_session):
    """:func:`simulate_ext` over many shots in one call, their arrays packed end to end.

    Shot ``s`` has output times ``t_out[o_out[s]:o_out[s+1]]`` (the first is its start state
    ``theta0[s], w0[s]``, ``s0[s]`` in the slack) and input ``u_in[j]`` from ``t_in[j] + delay`` on, for ``j`` in
    ``o_in[s]:o_in[s+1]``. A shot with ``chain[s]`` 1 starts in the state the shot before it ended
    in (speeds, the drive's lagged torque, the wind-up or the place in the slack), moved to its
    logged position ``theta0[s]``; ``w0[s]`` and ``s0[s]`` are then ignored. With ``chain[s]`` 2
    the same, but both bodies' speeds shifted so that the motor starts at ``w0[s]``. ``t_session[s]``: the session
    time at which shot ``s``'s time 0 lies (:func:`simulate_ext`). Returns packed positions and speeds.
    """
    E = at_session(E, 0.0)  # (each shot's session time written below)
    th = np.empty(t_out.shape[0])
    om = np.empty(t_out.shape[0])
    st = np.zeros(N_S)
    for s in range(o_out.shape[0] - 1):
        a, b = o_out[s], o_out[s + 1]
        c, d = o_in[s], o_in[s + 1]
        seg_t = t_in[c:d] + delay
        if E[X_DRIFT] != 0.0:
            E[X_TSESS] = t_session[s]
        if chain[s] != 0 and s > 0:
            shift = theta0[s] - st[S_THM]  # the encoder says where the motor is; the rest runs on
            st[S_THM] += shift
            st[S_THL] += shift
            if chain[s] == 2:  # a new stretch: its speed is w0[s], the inner states run on
                dv = w0[s] - st[S_WM]
                st[S_WM] += dv
                st[S_WL] += dv
        else:
            st = start_state(seg_t, u_in[c:d], t_out[a], theta0[s], w0[s], E, s0[s])
        x, v = run_from(seg_t, u_in[c:d], t_out[a:b], st, E)
        th[a:b] = x
        om[a:b] = v
    return th, om
