"""The loaded experiments fit-load uses, checked and put on a uniform grid.

Which experiments are fitted: the voltage-driven ``open-loop-step`` logs when there are any
(they need the motor's constants), else ``effort-log`` logs of a current-controlled drive,
else, as a last resort, the logged voltage of ``closed-loop`` experiments. Closed-loop
experiments that are not fitted are kept to validate the result by replaying their controller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, NoAnswerError
from ..models.params import Model
from .idim import States, states
from .recording import Recording, RecordingSet
from .shots import Packed, Shot, cut
from .signal import uniform

MIN_SAMPLES = 20
MAX_FIT_SAMPLES = 2_000_000  # loaded samples fit-load and diagnose take (12 x 10k: 4 s and 30 s)


def step_command(u: np.ndarray) -> tuple[np.ndarray, float, np.ndarray | None]:
    """The commanded steps behind a logged voltage, when the log is piecewise constant.

    An open-loop-step log is a piecewise-constant command measured with noise; simulated as
    logged, a white 0.02 V noise drives a random walk of the position of about 0.01 rad (20
    times the encoder's resolution). Samples between jumps larger than 10 noise sigmas (the
    sigma from the sample-to-sample differences) are replaced by their mean; a log that is not
    piecewise constant (what is left is not noise) is returned unchanged. Returns (command,
    noise sigma of the log, segment boundaries or None when unchanged).
    """
    if len(u) < 5:
        return u, 0.0, None
    sigma = noise_of(u)
    if sigma == 0.0:
        return u, 0.0, None
    cuts = np.concatenate([[0], np.flatnonzero(np.abs(np.diff(u)) > 10.0 * sigma) + 1, [len(u)]])
    out = np.empty_like(u)
    for a, b in zip(cuts[:-1], cuts[1:]):
        out[a:b] = u[a:b].mean()
    if float(np.std(u - out)) > 1.5 * sigma:
        return u, sigma, None
    return out, sigma, cuts


@dataclass(frozen=True, eq=False)
class ExpData:
    """One loaded experiment on a uniform grid, SI, position centred in its encoder count."""

    rec: Recording
    t: np.ndarray
    y: np.ndarray
    u: np.ndarray  # drive input: voltage (V) or effort (N m or N)
    effort: bool
    st: States
    resampled: bool
    u_sigma: float = 0.0  # noise of the logged voltage (0 for an applied effort)
    u_cuts: np.ndarray | None = None  # step boundaries when the log was restored to its command
    outliers: "Outliers | None" = None  # the logged input's spikes, repaired (input_outliers)
    session_s: float = 0.0  # the session time of t = 0 (s since the set's first experiment began)

    @property
    def id(self) -> str:
        """The experiment's id."""
        return self.rec.id

    @property
    def kind(self) -> str:
        """The experiment's kind."""
        return self.rec.kind


@dataclass(frozen=True, eq=False)
class LoadData:
    """A set's loaded experiments as fit-load and diagnose use them.

    Attributes
    ----------
    fitted : tuple[ExpData, ...]
        The experiments fitted (open-loop steps, effort logs).
    validation : tuple[ExpData, ...]
        Closed-loop experiments, replayed with their controller.
    breakaways : tuple[Recording, ...]
        Loaded break-away ramps (Tc's start and check).
    effort : bool
        Whether the logs carry the applied effort (no motor model).
    gear_ratio : float
        The rig's gear ratio.
    notes : tuple[str, ...]
        What the selection noticed.
    """

    fitted: tuple[ExpData, ...]
    validation: tuple[ExpData, ...]  # closed-loop experiments replayed with their controller
    breakaways: tuple[Recording, ...]
    effort: bool
    gear_ratio: float
    notes: tuple[str, ...]


def _prepare(rec: Recording, rset: RecordingSet, effort: bool) -> ExpData:
    where = f"experiment '{rec.id}' ({rec.kind}, {rec.file.name})"
    col = ("force" if rset.rig.linear else "torque") if effort else "voltage"
    t, (y, u), resampled = uniform(rec.t, rec["position"], rec[col])
    if len(t) < MIN_SAMPLES:
        raise NoAnswerError(f"{where}: {len(t)} samples, at least {MIN_SAMPLES} needed")
    q = rset.rig.position_quantum
    span = float(np.ptp(y))
    # a log that never breaks away is evidence too (friction held the driven steering), unless nothing drove it
    if span <= _still(rset) and not np.ptp(u) > 0:
        raise NoAnswerError(
            f"{where}: no motion: column 'position' spans only {span:.3g} "
            f"{'m' if rset.rig.linear else 'rad'} and column '{col}' is constant; nothing to fit"
        )
    vmax = rset.rig.voltage_limit_V
    if not effort and vmax is not None and np.all(np.abs(u) >= 0.98 * vmax):
        raise NoAnswerError(
            f"{where}: column 'voltage' is at the rig's voltage limit ({vmax:g} V) in every "
            "sample: the drive was saturated throughout and the response carries no information"
        )
    if q is not None and not rset.rig.linear:
        y = y + 0.5 * q  # the encoder floors: the shaft lies on average half a count above
    limit = rset.rig.effort_limit if effort else rset.rig.voltage_limit_V
    # (a closed loop's voltage is its controller's output as computed: a one-sample derivative kick was applied)
    u, outliers = input_outliers(u, limit, singles=rec.kind != "closed-loop")
    u_sigma, cuts = 0.0, None
    if not effort:
        u, u_sigma, cuts = step_command(u) if rec.kind == "open-loop-step" else (u, noise_of(u), None)
    session_s = rset.session_times().get(rec.id, 0.0) - float(rec.t[0])
    return ExpData(rec, t, y, u, effort, states(t, y), resampled, u_sigma, cuts, outliers, session_s)


SPIKE_SIGMAS = 8.0  # a sample this many robust sigmas off the median of its neighbours ...
SPIKE_SHARE = 0.05  # ... and by more than this share of the signal's range is a spike
LIMIT_MARGIN = 0.02  # a sample more than this share (and four noise sigmas) beyond the rig's limit is beyond it
SPIKE_RUN = 3  # samples beyond the limit in runs at most this long are spikes (longer: io.recordings refuses)


@dataclass(frozen=True)
class Outliers:
    """The input outliers of one experiment, found and repaired (:func:`input_outliers`).

    Attributes
    ----------
    count : int
        Samples repaired.
    beyond_limit : int
        Of them, samples beyond the rig's stated limit (``rig.effort_limit`` or ``rig.voltage_limit_V``).
    largest : float
        The largest distance of a repaired sample from what replaced it.
    """

    count: int
    beyond_limit: int
    largest: float

    def as_dict(self) -> dict:
        """``fit.experiments[].input_outliers`` (docs/cli.md)."""
        return {
            "count": self.count,
            "beyond_limit": self.beyond_limit,
            "largest": self.largest,
            "repair": "replaced by the line between the nearest good samples",
        }


def input_outliers(
    u: np.ndarray, limit: float | None = None, singles: bool = True
) -> tuple[np.ndarray, Outliers | None]:
    """``u`` with its outliers repaired: samples beyond the rig's ``limit`` (by LIMIT_MARGIN) in runs of at most
    SPIKE_RUN, and single samples far off the median of the five around them (SPIKE_SIGMAS robust sigmas and
    SPIKE_SHARE of the signal's range: a torque estimated from a drive's current, one sample ten times the rest),
    each replaced by the line between the nearest good samples; (the repaired input, what was found, or None).
    A step keeps its edge (a running median follows a step exactly); two or more samples in a row within the
    limit are motion, not a spike. ``singles`` False: only the samples beyond the limit.

    Examples
    --------
    >>> u = np.zeros(50); u[20] = 10.0; u[30:] = 1.0; u[40:42] = 30.0
    >>> clean, found = input_outliers(u, limit=12.0)
    >>> found.count, found.beyond_limit, float(clean[20]), float(clean[35]), float(clean[41])
    (3, 2, 0.0, 1.0, 1.0)
    """
    if u.size < 5:
        return u, None
    bad = np.zeros(u.size, bool)
    if limit:
        # (beyond the limit by more than the margin and the log's own noise: a drive at its limit logs its noise too)
        over = np.abs(u) > max(limit * (1.0 + LIMIT_MARGIN), limit + 4.0 * noise_of(u))
        edges = np.diff(np.concatenate([[0], over.astype(np.int8), [0]]))
        for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            if b - a <= SPIKE_RUN:
                bad[a:b] = True
    n_beyond = int(bad.sum())
    if not singles:
        return (
            (u, None)
            if not n_beyond
            else (_bridge(u, bad), Outliers(n_beyond, n_beyond, float(np.max(np.abs(u[bad] - _bridge(u, bad)[bad])))))
        )
    from scipy.ndimage import median_filter

    base = _bridge(u, bad) if n_beyond else u
    med = median_filter(base, size=5, mode="nearest")
    r = base - med
    sigma = 1.4826 * float(np.median(np.abs(r - np.median(r))))
    lim = max(SPIKE_SIGMAS * sigma, SPIKE_SHARE * float(np.ptp(med)))
    far = np.abs(r) > lim if lim > 0 else np.zeros(u.size, bool)
    single = far & ~np.roll(far, 1) & ~np.roll(far, -1)
    bad |= single
    if not bad.any():
        return u, None
    out = _bridge(u, bad)
    return out, Outliers(int(bad.sum()), n_beyond, float(np.max(np.abs(u[bad] - out[bad]))))


def _bridge(u: np.ndarray, bad: np.ndarray) -> np.ndarray:
    """``u`` with the samples ``bad`` replaced by the line between the nearest good ones."""
    idx = np.arange(u.size)
    good = ~bad
    out = u.copy()
    out[bad] = np.interp(idx[bad], idx[good], u[good])
    return out


SPEED_MARGIN = 3.0  # a voltage-driven shaft never runs faster than this times its no-load speed at the input


def _check_speeds(data: tuple[ExpData, ...], motor: Model, rset: RecordingSet) -> None:
    """A voltage-driven position whose speed is far beyond the motor's no-load speed at the largest voltage logged
    (V / kg): the position is in other units than its column says; an InputError naming the column and the
    likely unit (the ratio of degrees to radians, of counts to radians)."""
    m = motor.motor
    for d in data:
        v = float(np.max(np.abs(d.u)))
        if v <= 0 or m.kg <= 0:
            continue
        top = v / m.kg
        w = float(np.max(np.abs(d.st.speed)))
        if w <= SPEED_MARGIN * top:
            continue
        ratio = w / top
        q = rset.rig.encoder_counts_per_rev
        likely = (
            "degrees (180/pi = 57.3 times radians)"
            if 20 < ratio < 150
            else f"encoder counts ({q:g}/(2 pi) = {q / (2 * math.pi):.4g} times radians)"
            if q and 0.3 * q / (2 * math.pi) < ratio < 3 * q / (2 * math.pi)
            else "another unit"
        )
        col = d.rec.columns.get("position", "position")
        raise InputError(
            f"{rset.manifest}: experiment '{d.id}' ({d.rec.file.name}): column '{col}': the shaft would "
            f"run at {w:.4g} rad/s, {ratio:.3g} times the motor's no-load speed at {v:.3g} V "
            f"({top:.4g} rad/s from kg = {m.kg:.4g} V s/rad): the position is likely logged in {likely}"
        )


def _still(rset: RecordingSet) -> float:
    """Largest position span that is no motion (three encoder counts)."""
    q = rset.rig.position_quantum
    return 3 * (q if q is not None and not rset.rig.linear else 1e-9)


def noise_of(u: np.ndarray) -> float:
    """Noise sigma of a logged signal from its sample-to-sample differences (robust)."""
    d = np.diff(u)
    return 1.4826 * float(np.median(np.abs(d - np.median(d)))) / math.sqrt(2.0) if d.size else 0.0


def select(rset: RecordingSet, motor: Model | None) -> LoadData:
    """The experiments to fit and to validate with, or a clear error when there are none."""
    ol = rset.of_kind("open-loop-step")
    eff = rset.of_kind("effort-log")
    cl = rset.of_kind("closed-loop")
    notes = []
    if ol or (cl and not eff):
        effort, fit_recs, val_recs = False, (ol or cl), (cl if ol else [])
        if not ol:
            notes.append(
                "no open-loop-step experiments: fitting the logged voltage of the closed-loop experiments "
                "(multiple shooting)"
            )
        if eff:
            notes.append(f"{len(eff)} effort-log experiment(s) not used: the voltage-driven experiments are fitted")
        if motor is None or motor.motor is None:
            ids = ", ".join(r.id for r in fit_recs)
            raise InputError(
                f"{rset.manifest}: experiments {ids} are voltage driven: fit-load needs the motor "
                "constants (--motor motor.yaml from fit-motor)"
            )
        N = rset.rig.gear_ratio
        if N is None:
            raise InputError(f"{rset.manifest}: key 'rig.gear_ratio': needed to reflect the load to the motor shaft")
        R = rset.rig.motor_resistance_ohm
        if R is not None and not math.isclose(R, motor.motor.R, rel_tol=0.02):
            notes.append(
                f"rig.motor_resistance_ohm = {R:g} ohm but the motor file has R = {motor.motor.R:g} ohm; "
                "using the motor file"
            )
    elif eff:
        effort, fit_recs, val_recs = True, eff, []
        N = rset.rig.gear_ratio or 1.0
        if cl:
            notes.append(f"{len(cl)} closed-loop experiment(s) not used: the effort-log experiments are fitted")
    else:
        raise NoAnswerError(
            f"{rset.manifest}: no loaded experiments to fit (kinds open-loop-step, effort-log, closed-loop)"
        )
    total = sum(len(r.t) for r in fit_recs)
    if total > MAX_FIT_SAMPLES:
        big = max(fit_recs, key=lambda r: len(r.t))
        raise InputError(
            f"{rset.manifest}: the loaded experiments hold {total:,} samples ({big.id}: {len(big.t):,}); "
            f"fit-load and diagnose fit at most {MAX_FIT_SAMPLES:,} (fit-load takes about half a minute "
            "per million, diagnose minutes): cut the logs to the stretches that excite the steering, "
            "or log at a lower rate"
        )
    fitted = tuple(_prepare(r, rset, effort) for r in fit_recs)
    if not effort:
        _check_speeds(fitted, motor, rset)
    still = [d.id for d in fitted if float(np.ptp(d.y)) <= _still(rset)]
    if len(still) == len(fitted):
        raise NoAnswerError(
            f"{rset.manifest}: no motion in any loaded experiment ({', '.join(still)}): the steering "
            "never broke away; nothing to fit"
        )
    if still:
        notes.append(
            f"experiments {', '.join(still)}: the steering never broke away (friction held it); "
            "fitted as evidence of the friction"
        )
    validation = tuple(_prepare(r, rset, False) for r in val_recs)
    for d in fitted + validation:
        o = d.outliers
        if o is not None:
            col = ("force" if rset.rig.linear else "torque") if d.effort else "voltage"
            lim = f", {o.beyond_limit} beyond the rig's limit" if o.beyond_limit else ""
            notes.append(
                f"{d.id}: {o.count} input outlier(s) in the {col} (isolated spikes{lim}; up to {o.largest:.3g} "
                "off) replaced by the line between the nearest good samples: the fits use the repaired "
                "input"
            )
    for d in fitted + validation:
        if d.resampled:
            notes.append(f"{d.id}: time not uniform; resampled to {1 / (d.t[1] - d.t[0]):.4g} Hz")
    brk = tuple(rset.of_kind("loaded-breakaway")) if not effort else ()
    return LoadData(fitted, validation, brk, effort, float(N), tuple(notes))


SINGLE_SHOT = ("open-loop-step", "loaded-breakaway")  # from rest back to rest: simulated whole
# windows whose speeds run on from one to the next: 4 windows of 0.4 tau = 1.6 tau, long enough for a step to
# show its steady speed (80 % of the way), short enough that a misfit does not build up over the whole log
CHAIN_WINDOWS = 4


def breakaway_data(rset: RecordingSet, loaded_data: LoadData) -> tuple[ExpData, ...]:
    """The loaded break-away ramps as data to simulate (diagnose's evidence of static friction)."""
    return tuple(_prepare(r, rset, False) for r in loaded_data.breakaways)


def make_shots(
    data: tuple[ExpData, ...], window: float | None, quantum: float | None, chain: int = CHAIN_WINDOWS
) -> list[Shot]:
    """Shots of the experiments: one per open-loop experiment, windows of ``window`` s for long logs whose states
    run on over stretches of ``chain`` windows."""
    shots: list[Shot] = []
    for d in data:
        dt = float(d.t[1] - d.t[0])
        rest = at_rest(d, quantum)
        win = None if d.kind in SINGLE_SHOT else window
        if win is not None:
            win = max(win, 20 * dt)
        shots += cut(d.id, d.t, d.y, d.u, d.st.speed, win, rest, chain, d.session_s)
    return shots


def at_rest(d: ExpData, quantum: float | None) -> float:
    """The speed below which a shot of ``d`` starts at rest (two counts in 50 ms; without a count, a thousandth of
    the top speed)."""
    return (2.0 * quantum / 0.05) if quantum else 1e-3 * float(np.max(np.abs(d.st.speed)))


def measured_speed(packed: Packed, data) -> np.ndarray:
    """The encoder's (filtered) speed at ``packed``'s samples, packed as its positions are."""
    by_id = {d.id: d for d in data}
    return np.concatenate([by_id[s.exp].st.speed[s.start : s.start + len(s.t)] for s in packed.shots])


def per_experiment(packed: Packed, d: ExpData, th: np.ndarray, om: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One experiment's simulated samples in its own index (fitted samples; start = logged)."""
    T, W = d.y.copy(), d.st.speed.copy()
    for i, s in enumerate(packed.shots):
        if s.exp != d.id:
            continue
        a, b = packed.o_out[i], packed.o_out[i + 1]
        T[s.start + 1 : s.start + (b - a)] = th[a + 1 : b]
        W[s.start + 1 : s.start + (b - a)] = om[a + 1 : b]
        if s.start == 0:
            T[0], W[0] = th[a], om[a]
    return T, W
