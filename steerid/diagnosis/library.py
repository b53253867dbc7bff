"""Beyond the registry: a term the data carry that no effect of the registry names (docs/model.md, ``discovered``).

Where neither one effect nor a pair brings the held-out error within the floor, the missing torque is looked for
in a library of candidate terms, as sparse regression does (PySINDy's sequentially thresholded least squares over
a library of functions), but on the grey-box model's own inverse dynamics and with the selection judged on held-out
data:

1. **Residual torque** (:func:`_rows`): the driving torque less J a, b w and Tc sgn w on the zero-phase filtered
   states of every moving sample (the IDIM start's states, :mod:`.linear_start`), the base's terms refitted with
   each candidate's columns.
2. **Library** (:func:`library`): drag |w|^p sgn w per direction (p 1.5, 2, 3), a Coulomb friction bump
   exp(-((theta - c)/width)^2) sgn w on a grid of centres and widths across the travel, a torque tabulated on knots
   across the travel (hat functions), a Coulomb friction drifting with the session time (t sgn w, t the time since
   the set's first experiment began).
3. **Selection** (:func:`selections`): forward, one term at a time (at most MAX_TERMS), each kept only where it lowers
   the held-out inverse-dynamics error (experiments as folds) by at least MIN_GAIN (a second term by
   MIN_GAIN_NEXT); a term's sign where physics
   gives one (a drag that pushes, a negative friction) is refused.
4. **Refinement**: the selected terms as a ``discovered`` extension (:mod:`steerid.effects.discovered`), refined
   by output error in the fine-step kernel like any candidate; :func:`structure` gives the fit its bounds.

scikit-learn's lasso path was considered and not used: the library is a handful of groups whose columns are not
comparable in scale (a power of speed beside a bump of the angle), and a group chosen by its held-out gain is what
the verdict rules need (a term kept only where held-out data want it), not a path of penalties.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..core.idim import moving_mask
from ..core.load_data import ExpData
from ..core.plant import FreeParameters
from ..effects.discovered import Discovered, bump_names, fitted, knot_names, param_unit
from ..load.fit import MOVING_FRACTION, drive_torque
from ..models.layout import MAX_KNOTS

POWERS = (1.5, 2.0, 3.0)  # the drag's powers tried
N_CENTRES = 24  # a bump's centres across the travel (at least; a narrow bump's a width apart)
WIDTHS = (1 / 64, 1 / 32, 1 / 16, 1 / 8, 1 / 4)  # a bump's widths, shares of the travel (a tight spot of 3 rad
#                                                    in 100 rad of travel is a 1/64 one)
N_KNOTS = (6, 9, 12)  # a tabulated torque's knots across the travel (each count a term of its own)
# the first term lowers the held-out inverse-dynamics error by at least MIN_GAIN, a second by MIN_GAIN_NEXT: the
# residual torque carries the differentiated encoder's noise, so a drag equal to the viscous torque at top speed
# lowers it by 5-7 % and a tight spot of 3 rad in 100 of travel by 0.7 %; the term is then judged by output error
# on held-out data against every registry candidate (diagnosis/run.py), the guard against a term of noise
MIN_GAIN = 0.005
MIN_GAIN_NEXT = 0.10
MAX_TERMS = 2
FOLDS = 4
assert max(N_KNOTS) <= MAX_KNOTS


@dataclass(frozen=True)
class Term:
    """One library term: its kind, its columns' maker and how its coefficients become parameters (a bump's
    centre and width beside, for the selection's rule that two bumps stand apart)."""

    kind: str
    label: str
    columns: Callable[[np.ndarray, np.ndarray, np.ndarray], list[np.ndarray]]  # of (w, theta, session time)
    params: Callable[[np.ndarray], dict[str, float] | None]
    center: float = math.nan
    width: float = math.nan
    power: float = math.nan  # a drag's


def _drag(p: float) -> Term:
    def cols(w, th, ts):
        a = np.abs(w) ** p
        return [np.where(w > 0, a, 0.0), np.where(w < 0, -a, 0.0)]

    def params(c):
        if c[0] < 0 or c[1] < 0:  # a drag that pushes is no drag
            return None
        return {"drag_pos": float(c[0]), "drag_neg": float(c[1]), "drag_power": p}

    return Term("speed-power", f"drag |w|^{p:g}", cols, params, power=p)


def _bump(c0: float, wd: float) -> Term:
    def cols(w, th, ts):
        return [np.exp(-(((th - c0) / wd) ** 2)) * np.sign(w)]

    def params(c):
        return {"height": float(c[0]), "center": c0, "width": wd}

    return Term("position-friction", f"bump at {c0:.3g} width {wd:.3g}", cols, params, float(c0), float(wd))


def _knots(knots: np.ndarray) -> Term:
    knots = np.asarray(knots, float)

    def cols(w, th, ts):
        out = []
        for i, k in enumerate(knots):
            e = np.zeros(len(knots))
            e[i] = 1.0
            out.append(np.interp(th, knots, e))
        return out

    def params(c):
        return {"knots": knots.tolist(), "torques": [float(v) for v in c]}

    return Term("position-torque", f"torque on {len(knots)} knots", cols, params)


def _drift() -> Term:
    def cols(w, th, ts):
        return [ts * np.sign(w)]

    def params(c):
        return {"drift_rate": float(c[0])}

    return Term("drift", "friction drifting with the session time", cols, params)


def library(theta: np.ndarray, powers: tuple[float, ...] = POWERS, session: np.ndarray | None = None) -> list[Term]:
    """The candidate terms over the travel the angles ``theta`` visit (motor shaft), the drag's ``powers``: bumps on
    a grid across it, a tabulated torque on N_KNOTS knots at the angles' quantiles (as dense as the data are), and
    a drift where the session times ``session`` span more than one experiment's."""
    lo, hi = float(np.min(theta)), float(np.max(theta))
    span = hi - lo
    terms = [_drag(p) for p in powers]
    if session is not None and np.ptp(session) > 0:
        terms.append(_drift())
    if span > 0:
        terms += [_bump(c, f * span) for f in WIDTHS for c in np.linspace(lo, hi, max(N_CENTRES, round(1 / f) + 1))]
        for n in N_KNOTS:
            knots = np.unique(np.quantile(theta, np.linspace(0.0, 1.0, n)))
            if len(knots) >= 3:
                terms.append(_knots(knots))
    return terms


def _rows(plant: FreeParameters, data: tuple[ExpData, ...]):
    """Per experiment: (base columns J a, b w, Tc sgn w; w; theta; driving torque less the motor's J a; session
    time), moving samples only."""
    m = plant.base.motor
    Jm = m.Jm if m is not None else 0.0
    top = max(float(np.percentile(np.abs(d.st.speed), 99)) for d in data)
    out = []
    for d in data:
        mask = moving_mask(d.st, MOVING_FRACTION * top)
        w, a, th = d.st.speed[mask], d.st.accel[mask], d.st.theta[mask]
        out.append(
            (
                np.column_stack([a, w, np.sign(w)]),
                w,
                th,
                (drive_torque(plant, d) - Jm * d.st.accel)[mask],
                d.session_s + d.t[mask],
            )
        )
    return out


def _folds(rows) -> list[np.ndarray]:
    """Which fold each sample is held out in: by experiment where there are several, else four stretches of time."""
    if len(rows) >= 2:
        k = min(FOLDS, len(rows))
        return [np.full(len(r[3]), i % k) for i, r in enumerate(rows)]
    n = len(rows[0][3])
    return [np.minimum((np.arange(n) * FOLDS) // max(n, 1), FOLDS - 1)]


class _Grams:
    """Each fold's normal equations of every column of the library beside the base's (columns scaled to unit norm):
    a held-out error of any subset of columns is then a few small solves, not a pass over the samples."""

    def __init__(self, A: np.ndarray, y: np.ndarray, fold: np.ndarray):
        # (the folds' rows gathered once, each fold's Gram then a symmetric product of one contiguous slice with
        # itself; the columns scaled after: a product of the scaled columns is the product scaled)
        order = np.argsort(fold, kind="stable")
        A, y, fold = A[order], y[order], fold[order]
        self.keys, starts = np.unique(fold, return_index=True)
        ends = np.append(starts[1:], len(fold))
        G = {k: A[a:b].T @ A[a:b] for k, a, b in zip(self.keys, starts, ends)}
        sc = np.sqrt(sum(np.diag(g) for g in G.values()))
        sc[sc == 0] = 1.0
        self.n = {k: int(b - a) for k, a, b in zip(self.keys, starts, ends)}
        self.G = {k: g / np.outer(sc, sc) for k, g in G.items()}
        self.h = {k: (A[a:b].T @ y[a:b]) / sc for k, a, b in zip(self.keys, starts, ends)}
        self.s = {k: float(y[a:b] @ y[a:b]) for k, a, b in zip(self.keys, starts, ends)}
        self.Gt, self.ht, self.nt = sum(self.G.values()), sum(self.h.values()), sum(self.n.values())

    def heldout(self, idx) -> float:
        """The held-out RMS of least squares on the columns ``idx`` over the folds."""
        idx = np.asarray(idx)
        sse, n = 0.0, 0
        for k in self.keys:
            if self.n[k] == 0 or self.nt - self.n[k] <= 2 * len(idx):
                continue
            Gk, hk = self.G[k][np.ix_(idx, idx)], self.h[k][idx]
            Gtr, htr = self.Gt[np.ix_(idx, idx)] - Gk, self.ht[idx] - hk
            beta = np.linalg.lstsq(Gtr, htr, rcond=None)[0]
            sse += max(self.s[k] - 2.0 * float(beta @ hk) + float(beta @ Gk @ beta), 0.0)
            n += self.n[k]
        return math.sqrt(sse / n) if n else math.inf


@dataclass(frozen=True)
class Selection:
    """The library search's answer: the discovered parameters (flat, :mod:`steerid.effects.discovered`), the
    terms' labels in the order chosen, the held-out inverse-dynamics RMS before and after, and how the base's
    inertia, viscous and Coulomb friction (motor shaft) move when refitted beside the terms (a drift's friction
    is the base's at the session's start, not its mean)."""

    parameters: dict
    labels: tuple[str, ...]
    before: float
    after: float
    base_shift: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class _Library:
    """The library over one set's moving samples: the base columns, the residual torque, each term's columns and
    their places among the Grams' columns."""

    base: np.ndarray
    y: np.ndarray
    terms: list
    cols: dict
    where: dict
    grams: _Grams


def _build(plant: FreeParameters, data: tuple[ExpData, ...], powers: tuple[float, ...]) -> _Library | None:
    """The library of ``data``'s residual torque with drags of ``powers``; None with too few moving samples."""
    if not data:
        return None
    rows = _rows(plant, data)
    if sum(len(r[3]) for r in rows) < 50:
        return None
    fold = np.concatenate(_folds(rows))
    base = np.concatenate([r[0] for r in rows])
    y = np.concatenate([r[3] for r in rows])
    w = np.concatenate([r[1] for r in rows])
    th = np.concatenate([r[2] for r in rows])
    ts = np.concatenate([r[4] for r in rows])
    terms = library(th, powers, ts if len(rows) > 1 else None)
    cols = {t.label: np.column_stack(t.columns(w, th, ts)) for t in terms}
    at, where = base.shape[1], {}
    for t in terms:
        where[t.label] = list(range(at, at + cols[t.label].shape[1]))
        at += cols[t.label].shape[1]
    grams = _Grams(np.column_stack([base] + [cols[t.label] for t in terms]), y, fold)
    return _Library(base, y, terms, cols, where, grams)


def selections(
    plant: FreeParameters, data: tuple[ExpData, ...], powers: tuple[float, ...] = POWERS
) -> tuple[Selection | None, list[Selection | None]]:
    """The library terms the residual torque of ``data`` carries (see the module's docstring), or None; and, where
    they hold a drag, the selection for each drag power p of ``powers`` alone (the library without the other
    powers' drags; else an empty list), all from one library."""
    lib = _build(plant, data, powers)
    if lib is None:
        return None, []
    sel = _forward(lib, lib.terms)
    if sel is None or "drag_power" not in sel.parameters:
        return sel, []
    return sel, [_forward(lib, [t for t in lib.terms if t.kind != "speed-power" or t.power == p]) for p in powers]


def _forward(lib: _Library, terms: list) -> Selection | None:
    """The forward selection over ``terms`` of the library ``lib`` (module docstring, 3.) and the chosen terms'
    coefficients as parameters."""
    grams, where = lib.grams, lib.where
    chosen: list[Term] = []
    idx = list(range(lib.base.shape[1]))
    before = now = grams.heldout(idx)
    for _ in range(MAX_TERMS):
        best, best_t = now, None
        for t in terms:
            if t in chosen or any(c.kind == t.kind and t.kind != "position-friction" for c in chosen):
                continue
            if (
                sum(c.kind == "position-friction" for c in chosen)
                and t.kind == "position-friction"
                and any(abs(c.center - t.center) < 2 * c.width for c in chosen if c.kind == t.kind)
            ):
                continue
            e = grams.heldout(idx + where[t.label])
            if e < best:
                best, best_t = e, t
        if best_t is None or best > now * (1 - (MIN_GAIN_NEXT if chosen else MIN_GAIN)):
            break
        chosen.append(best_t)
        idx += where[best_t.label]
        now = best
    if not chosen:
        return None
    return _selection(lib, chosen, before, now)


def _selection(lib: _Library, chosen: list, before: float, now: float) -> Selection | None:
    """The chosen terms refitted by least squares beside the base's columns, as the discovered parameters (None
    where a term's coefficients break its physics)."""
    X = np.column_stack([lib.base] + [lib.cols[c.label] for c in chosen])
    beta = _lstsq(X, lib.y)
    beta0 = _lstsq(lib.base, lib.y)
    p: dict[str, float] = {}
    at = 3
    nb = 0
    for t in chosen:
        k = lib.cols[t.label].shape[1]
        got = t.params(beta[at : at + k])
        at += k
        if got is None:
            return None
        if t.kind in ("speed-power", "drift"):
            p.update(got)
        elif t.kind == "position-friction":
            nb += 1
            for nm, key in zip(bump_names(nb), ("height", "center", "width")):
                p[nm] = got[key]
        else:
            for i, (a, v) in enumerate(zip(got["knots"], got["torques"]), 1):
                p[knot_names(i)[0]], p[knot_names(i)[1]] = float(a), float(v)
    return Selection(p, tuple(t.label for t in chosen), before, now, tuple(float(v) for v in beta[:3] - beta0[:3]))


def _lstsq(X: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Least squares on columns scaled to unit norm."""
    sc = np.linalg.norm(X, axis=0)
    sc[sc == 0] = 1.0
    return np.linalg.lstsq(X / sc, y, rcond=None)[0] / sc


class Shaped(Discovered):
    """The discovered extension of one selection, as a structure fits it: its parameters, their bounds (a knot's
    angle and a drag's power held where the library put them)."""

    def __init__(self, p: dict):
        self.p = dict(p)
        # (a drag's power stays the library's: it and the coefficient trade off along one valley; a knot's angle too)
        self.params = fitted(p)
        self.units = tuple(param_unit(k) for k in self.params)

    def bounds(self, ctx):
        scale = max(ctx.friction_scale, ctx.torque_max if math.isfinite(ctx.torque_max) else 0.0, 1e-12)
        lo, hi = (ctx.pos_min, ctx.pos_max) if math.isfinite(ctx.pos_min) else (-math.inf, math.inf)
        span = hi - lo if math.isfinite(hi - lo) and hi > lo else 1.0
        w = ctx.w_max if math.isfinite(ctx.w_max) and ctx.w_max > 0 else 1.0
        out = {}
        for k in self.params:
            if k in ("drag_pos", "drag_neg"):
                out[k] = (0.0, 10.0 * scale / w ** self.p["drag_power"])
            elif k == "drag_power":
                out[k] = (1.0, 4.0)
            elif k == "drift_rate":
                t_end = ctx.session_s if math.isfinite(ctx.session_s) and ctx.session_s > 0 else 1.0
                out[k] = (-ctx.Tc / t_end, 5.0 * scale / t_end)
            elif k.endswith("_height"):
                out[k] = (-ctx.Tc, 5.0 * scale)
            elif k.endswith("_center"):
                out[k] = (lo - 0.25 * span, hi + 0.25 * span)
            elif k.endswith("_width"):
                out[k] = (span / 100, 2.0 * span)
            else:
                out[k] = (-5.0 * scale, 5.0 * scale)
        for k, (a, b) in out.items():  # (a start outside its bounds widens them: the start is the data's)
            v = self.p[k]
            out[k] = (min(a, v), max(b, v))
        return out

    def fitted_params(self, ctx):
        return self.params

    def held(self, ctx):
        return ()
