"""next-experiment for a motor file: the speed-vs-voltage points, no-load currents, torque-arm weights and generator
runs that most lower the motor constants' worst relative standard error, b's above all.

fit-motor takes K from one line through every speed-vs-voltage point (w = K (V - sgn(V) V0), robust
regression) and kt from one line through every torque-arm weight (i = torque / kt + Tcf / kt); b =
kt (1/K - kg) / R is the small difference of two large terms, so its standard error is mostly K's and
kt's. Both are linear regressions, so X'WX adds exactly: a new point x adds x x'; the covariance fit-motor
will report is s^2 (X'WX)^-1 with s^2 the pooled residual level, predicted with each new reading's
variance from the line's own residuals (sd = c0 + c1 |y|: a reading error partly relative, as a
tachometer's, so a fast point is noisier; with a constant s^2 the prediction was 1.3-2x optimistic). The candidates
are pairs of speed points at +-V (V a half, 0.7, 0.9 and all of the drive's limit; 3 s of rig time each: spin up,
settle, read), one more weight on the set's arm at its heaviest (10 s) and one more generator run like the set's
most informative one (kg's line: the run's own filtered samples, its length plus 20 s), and motor steps at a
quarter, a half, three quarters and all of the drive's limit, each held as long as the set's steps (tau and Jm:
fit-motor's tau is the mean over the steps with the standard error of their spread (at least of their own
stds), so the std after k more steps is the sum of squares expected about the mean of all of them, given the
values the set's steps gave and new values scattered by their own stds, each new step's from its Fisher
information in the closed-form step model as fit-motor fits it). The choice is greedy per second of rig time on the
worst relative std of K, kt, kg, b, tau and Jm, as for the load (:mod:`.search`). No-load currents measure b
directly (i = (b w + Tcf sgn(w)) / kt, fit-motor combining it with the speed line's by inverse variance): pairs at
+-V and, for a line not yet begun, four readings at two speeds (:class:`_NewCurrents`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.recording import RecordingSet
from ..errors import NoAnswerError
from ..motor.fit import G, TAU_REL_MAX, MotorFit, fit_generator, fit_motor
from ..motor.step_response import StepFit, on_counts
from .greedy import PlanBase, check_budget, greedy

SPEED_POINT_S = 3.0
ARM_WEIGHT_S = 10.0
GENERATOR_EXTRA_S = 20.0  # a generator run's rig time beyond its own length: terminals opened, logger set up
FRACTIONS = (0.5, 0.7, 0.9, 1.0)
STEP_FRACTIONS = (0.25, 0.5, 0.75, 1.0)
STEP_AT_S = 0.05  # the rest logged before a step (simulate's step_at_s)
STEP_SETUP_S = 3.0  # a motor step's rig time beyond its own log: the shaft stopped, the drive re-armed
MAX_STEPS = 40
MIN_GAIN = 0.01


@dataclass(frozen=True, eq=False)
class MotorCandidate:
    """Points to add: ``kind`` "speed-vs-voltage" or "no-load-current" (``values`` volts), "torque-arm" (``values``
    kg), "generator" (``values`` (duration s, peak speed rad/s) of one more hand-turned run) or "motor-step"
    (``values`` (volts,))."""

    kind: str
    values: tuple[float, ...]
    seconds: float


@dataclass(frozen=True, eq=False)
class MotorPlan(PlanBase):
    """What :func:`motor_plan` proposes (:class:`~steerid.nextexp.greedy.PlanBase`, the K, kt, kg, b, tau and Jm
    of the motor; ``chosen`` holds :class:`MotorCandidate`), the arm length the weights hang on and a new motor
    step's level and rate."""

    arm_length_m: float | None
    rig: dict
    notes: tuple[str, ...] = ()
    step_level_s: float | None = None  # a proposed motor step's level and logging rate (the set's steps')
    step_rate_hz: float | None = None


@dataclass(frozen=True, eq=False)
class _Line:
    """One of fit-motor's line fits as the prediction needs it: X'WX, the weighted RSS, sum w, and the
    readings' standard deviation as a function of the fitted value, sd(y) = c0 + c1 |y| (an absolute and a
    relative error, as a tachometer's or a current meter's; least squares of |r| sqrt(pi/2) on [1, |yhat|],
    at least 0)."""

    xtwx: np.ndarray
    rss: float
    sw: float
    c: tuple[float, float]

    def variance(self, yhat: float) -> float:
        sd = self.c[0] + self.c[1] * abs(yhat)
        return sd * sd if sd > 0 else self.rss / max(self.sw - 2.0, 1.0)

    def row_variance(self, x: np.ndarray, y: float) -> float:
        """A new reading's expected squared residual at regressors ``x`` and predicted value ``y``."""
        return self.variance(y)

    def cov(self, rows: list[tuple[np.ndarray, float]]) -> np.ndarray:
        """fit-motor's covariance after adding ``rows`` (x, predicted y): s^2 (X'WX)^-1, s^2 the pooled
        residual level with each new reading's expected variance (a line with no reading yet: their mean, the
        level its fit expects); infinite where the rows do not determine the line."""
        xtwx, rss, sw = self.xtwx.copy(), self.rss, self.sw
        for x, y in rows:
            xtwx += np.outer(x, x)
            rss += self.row_variance(x, y)
            sw += 1.0
        if np.linalg.matrix_rank(xtwx) < xtwx.shape[0]:
            return np.full(xtwx.shape, np.inf)
        s2 = rss / max(sw - xtwx.shape[0], 1.0) if self.sw > 0 else rss / max(sw, 1.0)
        return s2 * np.linalg.inv(xtwx)


def _line(lf) -> _Line:
    res = lf.result
    w = res.weights if res.weights is not None else np.ones(res.residuals.size)
    rss = float(np.sum(w * res.residuals**2))
    s2 = rss / max(np.sum(w) - res.x.size, 1.0)
    xtwx = s2 * np.linalg.inv(res.cov)
    yhat = lf.predict[lf.used]
    r2 = res.residuals**2
    if yhat.size == r2.size and yhat.size >= 4:
        # E|r| = sd sqrt(2/pi) for a normal reading error: |r| is a steadier regressand than r^2 on few points
        A = np.column_stack([np.ones_like(yhat), np.abs(yhat)])
        c = np.linalg.lstsq(A, np.abs(res.residuals) * math.sqrt(math.pi / 2.0), rcond=None)[0]
        c = (float(max(c[0], 0.0)), float(max(c[1], 0.0)))
    else:
        c = (math.sqrt(s2), 0.0)
    return _Line(xtwx, rss, float(np.sum(w)), c)


@dataclass(frozen=True, eq=False)
class _Steps:
    """fit-motor's tau as the prediction needs it: the value and fitted std of every step that determines it and
    the std fit-motor reports now; and what a new step is: its level's length (the median of those steps'), the
    logger's interval, the step model at the fitted constants and the position noise of the step fits (their
    pooled residual)."""

    taus: np.ndarray
    sigma: np.ndarray
    std_now: float
    level_s: float
    dt: float
    noise: float
    fit: StepFit  # (its model: the drive's limit or lag, K, kg, R)
    tau: float
    wss_per_V: float  # steady speed per volt above V0
    V0: float
    delay: float
    counts: bool  # the steps were fitted with their rest inside a count (a floored encoder)

    def sigma_at(self, V: float) -> float:
        """A new step's tau std at ``V``, held as the set's steps are: noise^2 (J'J)^-1 of the closed-form step
        as fit-motor fits it (tau, steady speed, delay and, on a floored encoder, the rest's place inside its
        count: a constant after the step), J by central differences on its samples."""
        t = np.arange(-0.5 * self.dt, self.level_s, self.dt)
        x = np.array([self.tau, max(self.wss_per_V * (abs(V) - self.V0), 1e-9), self.delay])
        cols = []
        for j in range(3):
            h = 1e-5 * max(abs(x[j]), self.dt)
            up, dn = x.copy(), x.copy()
            up[j] += h
            dn[j] -= h
            cols.append((self.fit.curve(t, V, *up)[0] - self.fit.curve(t, V, *dn)[0]) / (2 * h))
        if self.counts:
            cols.append((t >= 0).astype(float))
        A = np.column_stack(cols)
        try:
            return float(self.noise * math.sqrt(np.linalg.inv(A.T @ A)[0, 0]))
        except (np.linalg.LinAlgError, ValueError):
            return math.inf

    def std(self, new_sigma: list[float]) -> float:
        """tau's std as fit-motor will report it (the steps' sample spread over sqrt(N), at least their own stds'
        root sum of squares over N) after steps of the given own stds: the expected sum of squares about the
        mean of all N, given the values the set's steps gave and new values scattered by their stds about the
        true tau, itself known to the precision-weighted mean of those (with none: exactly the std now)."""
        if not new_sigma:
            return self.std_now
        o = self.taus
        w = 1.0 / np.maximum(self.sigma, 1e-300) ** 2
        mu = float(np.sum(w * o) / np.sum(w))
        s2 = np.asarray(new_sigma, float) ** 2
        n, k = o.size, s2.size
        N = n + k
        # (the new values scatter about the true tau, which is known to 1/sum(w) about mu: a shift they share)
        ss = float(
            np.sum(o**2)
            + k * mu * mu
            + np.sum(s2)
            - (np.sum(o) + k * mu) ** 2 / N
            - np.sum(s2) / N
            + k * n / N / np.sum(w)
        )
        own = math.sqrt(float(np.sum(self.sigma**2) + np.sum(s2))) / N  # (fit-motor's floor: the steps' stds)
        return max(math.sqrt(max(ss, 0.0) / (N - 1) / N), own)


def _steps(fit: MotorFit, q: float | None) -> _Steps | None:
    sf = fit.steps
    if sf is None or not fit.tau_steps:
        return None
    good = np.array([s.id in fit.tau_steps for s in sf.steps])
    kept = [s for s, g in zip(sf.steps, good) if g]
    counts = bool(q) and all(on_counts(s, q) for s in kept)
    npar = 4 if counts else 3
    nsamp = sum(len(s.t) for s in kept)
    # the position noise of the step fits (their residual, with the unknowns of each step taken out)
    noise = math.sqrt(float(np.sum(sf.rms[good] ** 2 * [len(s.t) for s in kept])) / max(nsamp - npar * len(kept), 1))
    Vs = np.array([abs(s.V) for s in kept])
    V0 = fit.V0 if fit.V0 is not None else 0.0
    k = float(np.median(sf.wss[good] / np.maximum(Vs - V0, 1e-9)))
    return _Steps(
        sf.tau[good],
        sf.tau_std[good],
        float(fit.std["tau"]),
        float(np.median([s.t_end for s in kept])),
        float(np.median([s.dt for s in sf.steps])),
        noise,
        sf,
        float(fit.motor.tau),
        k,
        V0,
        float(np.median(sf.delay[good])),
        counts,
    )


def _stds(
    fit: MotorFit,
    cov_sv,
    cov_arm,
    cov_gen=None,
    steps: _Steps | None = None,
    new_sigma: tuple = (),
    cov_nl=None,
    nl_slope: float = 0.0,
) -> np.ndarray:
    """std of K, kt, kg, b (and tau and Jm with ``steps``) for the given covariances of the three lines (None:
    that line is not fitted; without a torque arm kt is kg, without a generator kg is kt, as fit-motor takes
    them) and the own stds ``new_sigma`` of new motor steps; with the no-load currents' line (``cov_nl``, its
    slope b/kt ``nl_slope``) b combined with its direct value by inverse variance, as fit-motor combines them."""
    m, R = fit.motor, fit.motor.R
    K = float(fit.speed.result.x[0])
    s_K = math.sqrt(cov_sv[0, 0]) if cov_sv is not None else fit.std["K"]
    s_kg = math.sqrt(cov_gen[0, 0]) if cov_gen is not None else fit.std["kg"]
    s_kt = math.sqrt(cov_arm[0, 0]) * m.kt**2 if cov_arm is not None else s_kg  # (the arm's slope is 1/kt)
    if cov_gen is None and cov_arm is not None:
        s_kg = s_kt
    kt, kg = m.kt, m.kg
    s_b = math.sqrt(((1.0 / K - kg) / R * s_kt) ** 2 + (kt / (R * K * K) * s_K) ** 2 + (kt / R * s_kg) ** 2)
    if cov_nl is not None and math.isfinite(cov_nl[0, 0]):
        s_i = math.hypot(nl_slope * s_kt, kt * math.sqrt(cov_nl[0, 0]))
        s_b = 1.0 / math.sqrt(1.0 / s_b**2 + 1.0 / s_i**2) if s_i > 0 and s_b > 0 else min(s_b, s_i)
    if steps is None:
        return np.array([s_K, s_kt, s_kg, s_b])
    s_tau = steps.std(list(new_sigma))
    s_Jm = m.Jm * math.sqrt((s_tau / m.tau) ** 2 + (s_kt / kt) ** 2 + (s_K / K) ** 2)  # Jm = tau kt / (R K)
    return np.array([s_K, s_kt, s_kg, s_b, s_tau, s_Jm])


@dataclass(frozen=True, eq=False)
class _Generator:
    """fit-motor's generator line as the prediction needs it: its information now (the inverse of its covariance,
    effective samples counted as fit-motor counts them) and one run's: the set's most informative run per second
    (sum of its filtered [w, 1][w, 1]' over the line's residual variance and the samples per filter window)."""

    info: np.ndarray
    run_info: np.ndarray
    duration_s: float
    peak: float


def _generator(fit: MotorFit, rset: RecordingSet) -> _Generator | None:
    if fit.generator is None:
        return None
    res = fit.generator.result
    w = res.weights if res.weights is not None else np.ones(res.residuals.size)
    s2 = float(np.sum(w * res.residuals**2) / max(np.sum(w) - 2.0, 1.0))
    best = None
    for rec in rset.of_kind("generator"):
        line, _ = fit_generator([rec])
        ws = line.x
        dur = float(rec.t[-1] - rec.t[0])
        win = max(int(round(0.05 * (ws.size - 1) / max(dur, 1e-12))), 1)  # fit_generator's window
        X = np.column_stack([ws, np.ones_like(ws)])
        info = X.T @ X / (s2 * win)
        if best is None or info[0, 0] / dur > best.run_info[0, 0] / best.duration_s:
            best = _Generator(np.linalg.inv(res.cov), info, dur, float(np.max(np.abs(ws))))
    return best


@dataclass(frozen=True, eq=False)
class _NewCurrents(_Line):
    """A no-load currents' line with no reading yet: a reading's residual is the ammeter's scatter (the torque
    arm's pooled residual variance ``s2_current``, the same meter) and the speed reading's (the speed line's
    reading error at that speed, ``speed``) through the slope b/kt."""

    s2_current: float = 0.0
    slope: float = 0.0
    speed: _Line | None = None

    def row_variance(self, x: np.ndarray, y: float) -> float:
        sd_w = math.sqrt(self.speed.variance(float(x[0]))) if self.speed is not None else 0.0
        return self.s2_current + (self.slope * sd_w) ** 2


def _no_load(fit: MotorFit, speed: _Line) -> tuple[_Line | None, float, float]:
    """The no-load currents' line as the prediction needs it, with its slope b/kt and intercept Tcf/kt: fit-motor's
    line where the set has one; else a line with no reading yet (:class:`_NewCurrents`), at the fitted b and Tcf;
    (None, 0, 0) without a torque arm either (no current reading's scatter known)."""
    if fit.no_load is not None:
        x = fit.no_load.result.x
        return _line(fit.no_load), float(x[0]), float(x[1])
    if fit.arm is None:
        return None, 0.0, 0.0
    m = fit.motor
    b = m.b if m.b > 0 else fit.std["b"]  # (at its bound: the line planned at b's std, as the criterion is)
    arm = _line(fit.arm)
    s2 = arm.rss / max(arm.sw - 2.0, 1.0)
    new = _NewCurrents(np.zeros((2, 2)), 0.0, 0.0, arm.c, s2_current=s2, slope=b / m.kt, speed=speed)
    return new, b / m.kt, m.Tcf / m.kt


def motor_plan(rset: RecordingSet, budget_s: float) -> MotorPlan:
    """Propose speed-vs-voltage points, no-load currents, torque-arm weights, generator runs and motor steps for
    ``rset``'s motor (fit-motor refitted)."""
    budget_s = check_budget(budget_s)
    fit = fit_motor(rset)
    if fit.speed is None:
        raise NoAnswerError(
            f"{rset.manifest}: no speed-vs-voltage experiment: K comes from the voltage steps, "
            "whose information next-experiment does not predict yet; record a speed sweep"
        )
    m = fit.motor
    K = float(fit.speed.result.x[0])
    steps = _steps(fit, rset.rig.position_quantum or 0.0)
    names = ("K", "kt", "kg", "b") + (("tau", "Jm") if steps is not None else ())
    values = np.array([K, m.kt, m.kg, m.b if m.b > 0 else fit.std["b"]] + ([m.tau, m.Jm] if steps else []))
    sv = _line(fit.speed)
    arm = _line(fit.arm) if fit.arm is not None else None
    V0 = float(fit.speed.result.x[1]) / K
    arms = rset.of_kind("torque-arm")
    arm_len = float(arms[0].keys["arm_length_m"]) if arms else None
    heaviest = float(max(np.max(r["mass"]) for r in arms)) if arms else None
    vmax = rset.rig.voltage_limit_V or float(np.max(np.abs(fit.speed.x)))
    cands = [
        MotorCandidate("speed-vs-voltage", (round(f * vmax, 2), -round(f * vmax, 2)), 2 * SPEED_POINT_S)
        for f in FRACTIONS
    ]
    if arms:
        cands.append(MotorCandidate("torque-arm", (heaviest,), ARM_WEIGHT_S))
    gen = _generator(fit, rset)
    if gen is not None:  # one more run as the set's most informative one (its length, its speeds)
        cands.append(
            MotorCandidate(
                "generator", (round(gen.duration_s, 3), round(gen.peak, 1)), gen.duration_s + GENERATOR_EXTRA_S
            )
        )

    nl, nl_slope, nl_icpt = _no_load(fit, sv)
    if nl is not None:  # no-load currents at +-V (and, for a line not yet begun, four points: two speeds)
        if fit.no_load is None:
            top, half = round(vmax, 2), round(0.5 * vmax, 2)
            cands.append(MotorCandidate("no-load-current", (top, -top, half, -half), 4 * SPEED_POINT_S))
        cands += [
            MotorCandidate("no-load-current", (round(f * vmax, 2), -round(f * vmax, 2)), 2 * SPEED_POINT_S)
            for f in FRACTIONS
        ]

    sigma_at = {}
    if steps is not None:  # more steps like the set's, at a quarter to all of the drive's limit
        for f in STEP_FRACTIONS:
            V = round(f * vmax, 2)
            sig = steps.sigma_at(V)
            if math.isfinite(sig) and sig / steps.tau <= TAU_REL_MAX:
                sigma_at[V] = sig
                cands.append(MotorCandidate("motor-step", (V,), round(steps.level_s + STEP_AT_S, 3) + STEP_SETUP_S))

    def infos(chosen):
        rows_sv, rows_arm, rows_nl, runs, new_sigma = [], [], [], 0, []
        for c in chosen:
            if c.kind == "no-load-current":
                for v in c.values:
                    w = K * (v - math.copysign(V0, v))
                    rows_nl.append((np.array([w, math.copysign(1.0, w)]), nl_slope * w + math.copysign(nl_icpt, w)))
            elif c.kind == "motor-step":
                new_sigma.append(sigma_at[c.values[0]])
            elif c.kind == "speed-vs-voltage":
                rows_sv += [(np.array([v, -math.copysign(1.0, v)]), K * (v - math.copysign(V0, v))) for v in c.values]
            elif c.kind == "generator":
                runs += 1
            else:
                rows_arm += [
                    (np.array([mass * G * arm_len, 1.0]), float(fit.arm.result.x @ [mass * G * arm_len, 1.0]))
                    for mass in c.values
                ]
        cov_gen = np.linalg.inv(gen.info + runs * gen.run_info) if gen is not None else None
        cov_nl = nl.cov(rows_nl) if nl is not None and (rows_nl or fit.no_load is not None) else None
        return (
            sv.cov(rows_sv),
            (arm.cov(rows_arm) if arm is not None else None),
            cov_gen,
            steps,
            tuple(new_sigma),
            cov_nl,
            nl_slope,
        )

    def rel(chosen):
        return _stds(fit, *infos(chosen)) / np.abs(values)

    def worst(chosen):
        return float(np.max(rel(chosen)))

    def total(chosen):  # (between plans with the same worst: the lower sum of relative variances)
        return float(np.sum(rel(chosen) ** 2))

    crit0 = worst([])

    chosen, used, crit = greedy(
        cands, worst, lambda c: c.seconds, budget_s, max_steps=MAX_STEPS, min_gain=MIN_GAIN, tiebreak=total, pairs=True
    )
    notes = []
    if fit.b_upper is not None:
        notes.append(
            f"b is not positive beyond its standard error now (below {fit.b_upper:.3g} N m s/rad): the "
            "prediction is of its std at the value fitted"
        )
    if nl is None:
        notes.append(
            "no-load currents (b measured directly) are not proposed: the set holds neither a no-load-current nor "
            "a torque-arm experiment, so the current readings' noise is not known"
        )
    rig = {
        k: v
        for k, v in (
            ("encoder_counts_per_rev", rset.rig.encoder_counts_per_rev),
            ("voltage_limit_V", rset.rig.voltage_limit_V),
            ("motor_resistance_ohm", rset.rig.motor_resistance_ohm),
        )
        if v is not None
    }
    return MotorPlan(
        names=names,
        values=values,
        std_now=_stds(fit, *infos([])),
        std_after=_stds(fit, *infos(chosen)),
        chosen=tuple(chosen),
        criterion_now=crit0,
        criterion_after=crit,
        budget_s=float(budget_s),
        used_s=used,
        arm_length_m=arm_len,
        rig=rig,
        notes=tuple(notes),
        step_level_s=round(steps.level_s, 3) if steps else None,
        step_rate_hz=round(1.0 / steps.dt, 3) if steps else None,
    )
