"""next-experiment for a motor file: the speed-vs-voltage points, torque-arm weights and generator runs that most
lower the motor constants' worst relative standard error, b's above all.

fit-motor takes K from one line through every speed-vs-voltage point (w = K (V - sgn(V) V0), robust
regression) and kt from one line through every torque-arm weight (i = torque / kt + Tcf / kt); b =
kt (1/K - kg) / R is the small difference of two large terms, so its standard error is mostly K's and
kt's. Both are linear regressions, so X'WX adds exactly: a new point x adds x x'; the covariance fit-motor
will report is s^2 (X'WX)^-1 with s^2 the pooled residual level, predicted with each new reading's
variance from the line's own residuals (sd = c0 + c1 |y|: a reading error partly relative, as a
tachometer's, so a fast point is noisier; with a constant s^2 the prediction was 1.3-2x optimistic). The candidates are pairs
of speed points at +-V (V a half, 0.7, 0.9 and all of the drive's limit; 3 s of rig time each: spin up,
settle, read), one more weight on the set's arm at its heaviest (10 s) and one more generator run like the set's
most informative one (kg's line: the run's own filtered samples, its length plus 20 s). The choice is greedy per
second of rig time on the worst relative std of K, kt, kg and b, as for the load (:mod:`.search`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.recording import RecordingSet
from ..errors import NoAnswerError
from ..motor.fit import G, MotorFit, fit_generator, fit_motor
from .greedy import PlanBase, check_budget, greedy

SPEED_POINT_S = 3.0
ARM_WEIGHT_S = 10.0
GENERATOR_EXTRA_S = 20.0      # a generator run's rig time beyond its own length: terminals opened, logger set up
FRACTIONS = (0.5, 0.7, 0.9, 1.0)
MAX_STEPS = 40
MIN_GAIN = 0.01


@dataclass(frozen=True, eq=False)
class MotorCandidate:
    """Points to add: ``kind`` "speed-vs-voltage" (``values`` volts), "torque-arm" (``values`` kg) or "generator"
    (``values`` (duration s, peak speed rad/s) of one more hand-turned run)."""

    kind: str
    values: tuple[float, ...]
    seconds: float


@dataclass(frozen=True, eq=False)
class MotorPlan(PlanBase):
    """What :func:`motor_plan` proposes (:class:`~steerid.nextexp.greedy.PlanBase`, the K, kt, kg, b of the
    motor; ``chosen`` holds :class:`MotorCandidate`), and the arm length the weights hang on."""

    arm_length_m: float | None
    rig: dict
    notes: tuple[str, ...] = ()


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

    def cov(self, rows: list[tuple[np.ndarray, float]]) -> np.ndarray:
        """fit-motor's covariance after adding ``rows`` (x, predicted y): s^2 (X'WX)^-1, s^2 the pooled
        residual level with each new reading's expected variance."""
        xtwx, rss, sw = self.xtwx.copy(), self.rss, self.sw
        for x, y in rows:
            xtwx += np.outer(x, x)
            rss += self.variance(y)
            sw += 1.0
        return rss / max(sw - xtwx.shape[0], 1.0) * np.linalg.inv(xtwx)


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


def _stds(fit: MotorFit, cov_sv, cov_arm, cov_gen=None) -> np.ndarray:
    """std of K, kt, kg, b for the given covariances of the three lines (None: that line is not fitted; without
    a torque arm kt is kg, without a generator kg is kt, as fit-motor takes them)."""
    m, R = fit.motor, fit.motor.R
    K = float(fit.speed.result.x[0])
    s_K = math.sqrt(cov_sv[0, 0]) if cov_sv is not None else fit.std["K"]
    s_kg = math.sqrt(cov_gen[0, 0]) if cov_gen is not None else fit.std["kg"]
    s_kt = math.sqrt(cov_arm[0, 0]) * m.kt**2 if cov_arm is not None else s_kg       # (the arm's slope is 1/kt)
    if cov_gen is None and cov_arm is not None:
        s_kg = s_kt
    kt, kg = m.kt, m.kg
    s_b = math.sqrt(((1.0 / K - kg) / R * s_kt) ** 2 + (kt / (R * K * K) * s_K) ** 2 + (kt / R * s_kg) ** 2)
    return np.array([s_K, s_kt, s_kg, s_b])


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
        win = max(int(round(0.05 * (ws.size - 1) / max(dur, 1e-12))), 1)     # fit_generator's window
        X = np.column_stack([ws, np.ones_like(ws)])
        info = X.T @ X / (s2 * win)
        if best is None or info[0, 0] / dur > best.run_info[0, 0] / best.duration_s:
            best = _Generator(np.linalg.inv(res.cov), info, dur, float(np.max(np.abs(ws))))
    return best


def motor_plan(rset: RecordingSet, budget_s: float) -> MotorPlan:
    """Propose speed-vs-voltage points, torque-arm weights and generator runs for ``rset``'s motor (fit-motor
    refitted)."""
    budget_s = check_budget(budget_s)
    fit = fit_motor(rset)
    if fit.speed is None:
        raise NoAnswerError(f"{rset.manifest}: no speed-vs-voltage experiment: K comes from the voltage steps, "
                            "whose information next-experiment does not predict yet; record a speed sweep")
    m = fit.motor
    K = float(fit.speed.result.x[0])
    values = np.array([K, m.kt, m.kg, m.b if m.b > 0 else fit.std["b"]])
    sv = _line(fit.speed)
    arm = _line(fit.arm) if fit.arm is not None else None
    V0 = float(fit.speed.result.x[1]) / K
    arms = rset.of_kind("torque-arm")
    arm_len = float(arms[0].keys["arm_length_m"]) if arms else None
    heaviest = float(max(np.max(r["mass"]) for r in arms)) if arms else None
    vmax = rset.rig.voltage_limit_V or float(np.max(np.abs(fit.speed.x)))
    cands = [MotorCandidate("speed-vs-voltage", (round(f * vmax, 2), -round(f * vmax, 2)), 2 * SPEED_POINT_S)
             for f in FRACTIONS]
    if arms:
        cands.append(MotorCandidate("torque-arm", (heaviest,), ARM_WEIGHT_S))
    gen = _generator(fit, rset)
    if gen is not None:               # one more run as the set's most informative one (its length, its speeds)
        cands.append(MotorCandidate("generator", (round(gen.duration_s, 3), round(gen.peak, 1)),
                                    gen.duration_s + GENERATOR_EXTRA_S))

    def infos(chosen):
        rows_sv, rows_arm, runs = [], [], 0
        for c in chosen:
            if c.kind == "speed-vs-voltage":
                rows_sv += [(np.array([v, -math.copysign(1.0, v)]), K * (v - math.copysign(V0, v)))
                            for v in c.values]
            elif c.kind == "generator":
                runs += 1
            else:
                rows_arm += [(np.array([mass * G * arm_len, 1.0]), float(fit.arm.result.x @ [mass * G * arm_len, 1.0]))
                             for mass in c.values]
        cov_gen = np.linalg.inv(gen.info + runs * gen.run_info) if gen is not None else None
        return sv.cov(rows_sv), (arm.cov(rows_arm) if arm is not None else None), cov_gen

    def worst(chosen):
        return float(np.max(_stds(fit, *infos(chosen)) / np.abs(values)))

    crit0 = worst([])
    chosen, used, crit = greedy(cands, worst, lambda c: c.seconds, budget_s, max_steps=MAX_STEPS, min_gain=MIN_GAIN)
    notes = []
    if fit.b_upper is not None:
        notes.append(f"b is not positive beyond its standard error now (below {fit.b_upper:.3g} N m s/rad): the "
                     "prediction is of its std at the value fitted")
    rig = {k: v for k, v in (("encoder_counts_per_rev", rset.rig.encoder_counts_per_rev),
                             ("voltage_limit_V", rset.rig.voltage_limit_V),
                             ("motor_resistance_ohm", rset.rig.motor_resistance_ohm)) if v is not None}
    return MotorPlan(("K", "kt", "kg", "b"), values, _stds(fit, *infos([])),
                     _stds(fit, *infos(chosen)), tuple(chosen), crit0, crit, float(budget_s), used, arm_len, rig,
                     tuple(notes))
