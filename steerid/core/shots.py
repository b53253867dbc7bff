"""Shots: stretches of a log, each simulated from its own logged starting state.

A single shot covers a whole open-loop experiment (it starts at rest and the friction brings
it back to rest, so a pure simulation stays well posed). A long log of a free axis under
closed-loop control is cut into windows (multiple shooting): each window starts at its logged
position, so a position error (the integral of any model error) cannot build up over the whole
record. The speed is continuous: a window starts with the speed at which the previous one
ended (the speed dynamics are stable, J/b), and only the first window of a stretch has its
initial speed as a fitted unknown. A fitted initial speed per window would let a friction
offset or a constant load hide in the speeds: the model could climb in every window and start
each one low again, throwing away what the steady speeds say. The shots of a fit are packed end
to end so that one call of the kernel (:func:`steerid.models.ext_kernel.simulate_ext_packed`)
runs them all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LEAD_S = 0.25  # input kept before a window's start, for a model with a dead time


@dataclass(frozen=True, eq=False)
class Shot:
    """One stretch of one experiment, simulated from (``y[0]``, ``w0``)."""

    exp: str  # experiment id
    start: int  # index of t[0] in the experiment's (uniform) samples
    t: np.ndarray  # output times; t[0] is the start state
    y: np.ndarray  # measured position at t (centred in the encoder count)
    t_in: np.ndarray  # input breakpoints, from up to LEAD_S before t[0]
    u_in: np.ndarray  # input held from t_in[j]
    w0: float  # initial speed: fixed, or the start value when free
    free: bool  # the initial speed is unknown (not at rest): fitted, or the previous window's end
    link: bool = True  # it may continue the previous window's speed (False: a chained stretch starts)
    session_s: float = 0.0  # the session time of its experiment's time 0 (s since the set's first experiment)


@dataclass(frozen=True, eq=False)
class Packed:
    """Shots packed end to end for the kernel."""

    shots: tuple[Shot, ...]
    t_out: np.ndarray
    o_out: np.ndarray
    t_in: np.ndarray
    u_in: np.ndarray
    o_in: np.ndarray
    theta0: np.ndarray
    w0: np.ndarray
    free: np.ndarray  # shot indices whose w0 is fitted
    y: np.ndarray  # measured positions, packed like t_out
    fitted: np.ndarray  # mask of the packed samples that enter a residual (not start states)
    chain: np.ndarray  # per shot: 1 it continues the previous packed shot's state; 2 the same with its own
    # (fitted) speed; 0 it starts afresh
    session_s: np.ndarray  # per shot: the session time of its experiment's time 0 (Shot.session_s)

    @property
    def n_free(self) -> int:
        """How many shots have a fitted initial speed."""
        return int(self.free.size)

    def w0_with(self, w_free: np.ndarray) -> np.ndarray:
        """The initial speeds with the fitted ones set to ``w_free``."""
        w = self.w0.copy()
        w[self.free] = w_free
        return w

    def rows_of(self, exp: str) -> np.ndarray:
        """Packed sample indices of experiment ``exp``."""
        idx = [np.arange(self.o_out[i], self.o_out[i + 1]) for i, s in enumerate(self.shots) if s.exp == exp]
        return np.concatenate(idx) if idx else np.zeros(0, int)


def pack(shots: list[Shot] | tuple[Shot, ...]) -> Packed:
    """Shots concatenated for the packed kernel: offsets, inputs, fitted-sample mask."""
    shots = tuple(shots)
    if not shots:
        raise ValueError("no shots to pack")
    o_out = np.concatenate([[0], np.cumsum([len(s.t) for s in shots])]).astype(np.int64)
    o_in = np.concatenate([[0], np.cumsum([len(s.t_in) for s in shots])]).astype(np.int64)
    fitted = np.ones(int(o_out[-1]), bool)
    fitted[o_out[:-1]] = False
    # a window continues the previous packed shot when that is the window before it in the same log: all of
    # its state (1), or all but the speed, which a new stretch fits (2)
    chain = np.array(
        [0 if not (i > 0 and s.free and follows(shots[i - 1], s)) else 1 if s.link else 2 for i, s in enumerate(shots)],
        np.int64,
    )
    return Packed(
        shots,
        np.concatenate([s.t for s in shots]),
        o_out,
        np.concatenate([s.t_in for s in shots]),
        np.concatenate([s.u_in for s in shots]),
        o_in,
        np.array([s.y[0] for s in shots]),
        np.array([s.w0 for s in shots], float),
        np.array([i for i, s in enumerate(shots) if s.free and chain[i] != 1], np.int64),
        np.concatenate([s.y for s in shots]),
        fitted,
        chain,
        np.array([s.session_s for s in shots], float),
    )


def parts(packed: Packed, k: int) -> tuple[Packed, ...]:
    """``packed`` cut into at most ``k`` parts of about equal samples, each at a shot that starts afresh (chain 0),
    so that every part simulates as its shots do within the whole (the same arrays, sliced).

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 11)
    >>> shots = [Shot(e, 0, t, t, t, t, 0.0, False) for e in "abcd"]
    >>> [len(p.shots) for p in parts(pack(shots), 2)]
    [2, 2]
    """
    fresh = np.flatnonzero(packed.chain == 0)
    if k <= 1 or fresh.size <= 1:
        return (packed,)
    # the fresh shots nearest each k-th of the samples
    at = packed.o_out[fresh]
    goals = packed.o_out[-1] * np.arange(1, k) / k
    cuts = sorted({int(fresh[np.argmin(np.abs(at - g))]) for g in goals} - {0})
    bounds = [0, *cuts, len(packed.shots)]
    return tuple(_slice(packed, a, b) for a, b in zip(bounds[:-1], bounds[1:]))


def _slice(packed: Packed, a: int, b: int) -> Packed:
    """Shots ``a`` to ``b`` (exclusive) of ``packed``, its arrays sliced and its offsets taken from their start."""
    oa, ob = int(packed.o_out[a]), int(packed.o_out[b])
    ia, ib = int(packed.o_in[a]), int(packed.o_in[b])
    free = packed.free[(packed.free >= a) & (packed.free < b)] - a
    return Packed(
        packed.shots[a:b],
        packed.t_out[oa:ob],
        packed.o_out[a : b + 1] - oa,
        packed.t_in[ia:ib],
        packed.u_in[ia:ib],
        packed.o_in[a : b + 1] - ia,
        packed.theta0[a:b],
        packed.w0[a:b],
        free,
        packed.y[oa:ob],
        packed.fitted[oa:ob],
        packed.chain[a:b],
        packed.session_s[a:b],
    )


def follows(a: Shot, b: Shot) -> bool:
    """``b`` is the window right after ``a`` in the same log (its first sample is a's last)."""
    return a.exp == b.exp and a.start + len(a.t) - 1 == b.start


def cut(
    exp: str,
    t: np.ndarray,
    y: np.ndarray,
    u: np.ndarray,
    speed: np.ndarray,
    window: float | None,
    at_rest: float,
    per_stretch: int | None = None,
    session_s: float = 0.0,
) -> list[Shot]:
    """Shots of one experiment on a uniform grid.

    ``window`` None: one shot; otherwise windows of about ``window`` seconds, whose states run on
    from one window to the next over stretches of ``per_stretch`` windows (then a window's initial
    speed is fitted again; None: the whole log is one stretch). ``speed`` is a smoothed speed estimate (start values);
    a shot starting with ``|speed| <= at_rest`` and no count change over its first samples starts at
    rest with its speed fixed at zero. ``session_s``: the session time of the experiment's time 0.
    """
    n = len(t)
    dt = float(t[1] - t[0])
    step = n if window is None else max(int(round(window / dt)), 10)
    lead = int(round(LEAD_S / dt))
    shots = []
    per_chain = n if per_stretch is None else max(int(per_stretch), 1)
    for k, s in enumerate(range(0, n - 1, step)):
        e = min(s + step + 1, n)
        if e - s < 3:
            break
        if n - e < max(step // 3, 2):  # fold a short tail into the last window
            e = n
        probe = y[s : min(s + max(5, int(round(0.05 / dt))), e)]
        rest = abs(speed[s]) <= at_rest and np.ptp(probe) == 0.0
        a = max(s - lead, 0)
        shots.append(
            Shot(
                exp,
                s,
                t[s:e],
                y[s:e],
                t[a:e],
                u[a:e],
                0.0 if rest else float(speed[s]),
                not rest,
                k % per_chain != 0,
                float(session_s),
            )
        )
        if e == n:
            break
    return shots
