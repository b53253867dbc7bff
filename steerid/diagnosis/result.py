"""What diagnose returns: its rounds, their candidates, the verdict in words, and the experiment that
would tell more (the search itself: :mod:`.search`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..core.adequacy import UNEXPLAINED_NOISE, Adequacy
from ..core.freerun import FreeRun, summary_figures
from ..models.params import Model
from ..models.reprs import short_repr
from ..core.repeat import Repeatability
from .residuals import PERIODIC, Analysis


class Found(NamedTuple):
    """An effect diagnose found: its name and fitted parameters (docs/model.md names)."""

    name: str
    parameters: dict


class HeldOut(NamedTuple):
    """One experiment's held-out position RMS, base model and extended model."""

    id: str
    before: float
    after: float


@dataclass(frozen=True)
class Candidate:
    """One effect (or pair) tried in a diagnose round.

    Attributes
    ----------
    name : str
        The effect (``a+b`` for a pair).
    status : str
        "fitted" or why it was not tried.
    parameters : dict
        The effect's parameters (docs/model.md names).
    std : dict
        Their standard errors.
    rms : float
        In-sample position RMS.
    delta_bic : float
        BIC minus the base's (negative: better).
    heldout_rms : float | None
        Held-out position RMS.
    improvement_pct : float | None
        Held-out error removed against the base (%).
    win_share : float | None
        Share of the held-out folds it wins.
    qualifies : bool
        Whether it meets the answer rule.
    removes : tuple[str, ...]
        Residual structures it removes.
    negligible : bool
        Its parameters leave the effect off: any gain is the load terms'.
    explained : float | None
        Share of the base's held-out squared error above noise it removes.
    std_basis : str
        What ``std`` counts: "errors in variables" (the white noise's share plus the restored levels', the
        rounded starts' and an effort log's input noise, as fit-load's; the cause, its ties, a found pair) or
        "white noise" (s^2 (J'J)^-1 alone, smaller: the other candidates).
    """

    name: str
    status: str  # "fitted" or why it was not tried
    parameters: dict  # the effect's parameters (docs/model.md names)
    std: dict
    rms: float = math.nan  # in-sample position RMS
    delta_bic: float = math.nan  # BIC minus the base's (negative: better)
    heldout_rms: float | None = None
    improvement_pct: float | None = None
    win_share: float | None = None
    qualifies: bool = False
    removes: tuple[str, ...] = ()  # residual structures it removes
    negligible: bool = False  # its parameters leave the effect off: any gain is the load terms'
    explained: float | None = None  # share of the base's held-out squared error above noise it removes
    std_basis: str = "white noise"


@dataclass(frozen=True, eq=False)
class Round:
    """One round of diagnose: the effects tried over the model so far.

    Attributes
    ----------
    base : str
        "base model" or the effects found so far.
    heldout_before : float
        The model's held-out position RMS before the round.
    candidates : tuple[Candidate, ...]
        Ranked: qualifying by held-out error, then by BIC.
    winner : str | None
        The effect the round names (None: none qualifies).
    ties : tuple[str, ...]
        Effects that explain the data about as well as the winner.
    analysis_before : Analysis
        The residual of the model before the round.
    analysis_after : Analysis | None
        The residual with the winner (None without one).
    """

    base: str  # "base model" or the effects found so far
    heldout_before: float
    candidates: tuple[Candidate, ...]  # ranked: qualifying by held-out error, then by BIC
    winner: str | None
    ties: tuple[str, ...]
    analysis_before: Analysis
    analysis_after: Analysis | None


@dataclass(frozen=True, eq=False)
class BeforeAfterTrace:
    """One experiment's measured and simulated signals before and after the extension.

    Attributes
    ----------
    id : str
        The experiment.
    t : np.ndarray
        Times (s).
    y : np.ndarray
        Measured position.
    before : np.ndarray
        Position simulated by the base model.
    after : np.ndarray
        Position simulated by the extended model.
    speed : np.ndarray
        Measured speed (filtered derivative).
    speed_before : np.ndarray
        Speed of the base model.
    speed_after : np.ndarray
        Speed of the extended model.
    """

    id: str
    t: np.ndarray
    y: np.ndarray
    before: np.ndarray
    after: np.ndarray
    speed: np.ndarray
    speed_before: np.ndarray
    speed_after: np.ndarray


@dataclass(frozen=True, eq=False)
class Diagnosis:
    """What diagnose found (``steerid diagnose``).

    Attributes
    ----------
    cause : str
        An effect name (the best explanation found; partly explained where :attr:`explained` says so), "none"
        (adequate as it was) or "unexplained".
    parameters : dict
        The cause's parameters (docs/model.md names).
    found : tuple[Found, ...]
        Every effect found, in order (name, parameters).
    before : float
        Held-out position RMS of the base model.
    after : float
        Held-out position RMS of the extended model.
    model : Model
        The extended model.
    rounds : tuple[Round, ...]
        Every round, the first one's candidates included.
    noise : float
        The floor the verdict is judged against (the larger of sensor noise and repeatability).
    heldout : tuple[HeldOut, ...]
        Per experiment: (id, before, after) held-out RMS.
    traces : tuple[BeforeAfterTrace, ...]
        Measured and simulated signals per experiment.
    folds : str
        How the experiments were held out.
    notes : tuple[str, ...]
        What diagnose noticed.
    free_before : tuple[FreeRun, ...]
        The free run (MATLAB compare) of the base model.
    free_after : tuple[FreeRun, ...]
        The free run of the extended model.
    pairs : tuple[Candidate, ...]
        Effects fitted two at once, when no single one qualified.
    sensor_noise : float
        The position error sensor noise alone explains.
    repeat : Repeatability | None
        The replicate experiments' floor (None without replicates).
    adequacy : Adequacy | None
        The final model judged by the one adequacy rule (:mod:`steerid.core.adequacy`).
    explained : str
        ``fully`` (adequate), ``partly`` (what was found helps, the remainder is beyond the floor) or ``no``.
    dropped : tuple
        The inherited extensions the data reject (:class:`steerid.diagnosis.inherited.Dropped`).
    pinned : tuple[str, ...]
        The final model's load terms at their bounds (no answer for them).
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)
    cause: str  # an effect name, "none" (adequate) or "unexplained"
    parameters: dict
    found: tuple[Found, ...]  # every effect found, in order
    before: float  # held-out position RMS, base model
    after: float  # held-out position RMS, extended model
    model: Model
    rounds: tuple[Round, ...]
    noise: float  # the floor the verdict is judged against (the larger of the two below)
    heldout: tuple[HeldOut, ...]  # per experiment: id, before, after
    traces: tuple[BeforeAfterTrace, ...]
    folds: str
    notes: tuple[str, ...]
    free_before: tuple[FreeRun, ...] = ()  # the free run (MATLAB compare) of the base model
    free_after: tuple[FreeRun, ...] = ()  # ... and of the extended model
    pairs: tuple[Candidate, ...] = ()  # effects fitted two at once, when no single one qualified
    sensor_noise: float = math.nan  # the position error noise alone explains
    repeat: Repeatability | None = None  # the replicate experiments' floor
    adequacy: Adequacy | None = None
    explained: str = "no"
    dropped: tuple = ()
    pinned: tuple[str, ...] = ()

    @property
    def adequate(self) -> bool:
        """Whether the final model is adequate (diagnose exits 0 only then)."""
        return self.adequacy is not None and self.adequacy.adequate

    @property
    def effects(self) -> tuple[str, ...]:
        """Every effect named, in order (the cause first)."""
        return tuple(n for n, _ in self.found)

    @property
    def improvement_pct(self) -> float:
        """How much of the base model's held-out error the extended model removes (%)."""
        return 100.0 * (self.before - self.after) / self.before if self.before > 0 else 0.0

    @property
    def ties(self) -> tuple[str, ...]:
        """The effects the first round could not tell from the cause."""
        return self.rounds[0].ties if self.rounds else ()

    @property
    def noise_ratio(self) -> float:
        """Held-out error of the final model in noise floors."""
        return self.after / self.noise if self.noise > 0 else math.inf

    def structure(self) -> list[tuple[str, float]]:
        """(condition, eta^2) of the residual structure the final model leaves, largest first."""
        r = self.rounds[-1]  # its base holds every earlier finding; its winner, if any, the last one
        an = r.analysis_after if r.winner is not None else r.analysis_before
        return sorted(((c.name, c.eta2) for c in an.conditions if c.structured), key=lambda x: -x[1])

    def verdict(self) -> str:
        """The one-paragraph answer: the verdict, what remains and where, the free-run figure before and after."""
        return self._verdict() + self._dropped_text() + self._free_text()

    def _free_text(self) -> str:
        if not self.free_before:
            return ""
        how = {r.method for r in self.free_after}
        what = (
            "free run from each start (MATLAB compare)"
            if how == {"free run"}
            else "free run from each start, k-step prediction where the free run is no judge (MATLAB compare)"
        )
        b = summary_figures(list(self.free_before))["median_fit_pct"]
        a = summary_figures(list(self.free_after))["median_fit_pct"]
        return f"; {what} {b:.1f} %" + (f" -> {a:.1f} %" if self.found or self.dropped else "")

    def _dropped_text(self) -> str:
        return "".join(f"; dropped the inherited {d.name} ({d.why})" for d in self.dropped)

    @property
    def floor_name(self) -> str:
        """What the verdict is judged against: the larger of the sensor noise and the replicates' repeatability."""
        return (
            "repeatability floors"
            if self.repeat is not None and self.repeat.floor > self.sensor_noise
            else "noise floors"
        )

    @property
    def signal(self) -> str:
        """The signal the held-out errors and the floors are on (``position``, or ``speed`` where positions ramp)."""
        return self.adequacy.signal if self.adequacy is not None else "position"

    def _floor_text(self) -> str:
        if self.repeat is None or not self.repeat.groups:
            return ""
        n = sum(len(g) for g in self.repeat.groups)
        rel = self.repeat.floor / self.sensor_noise if self.sensor_noise > 0 else math.inf
        return (
            f"; {n} replicate runs in {len(self.repeat.groups)} groups repeat to {self.repeat.floor:.2g} in "
            f"{self.signal} ({rel:.0f}x the sensor noise {self.sensor_noise:.2g}): "
            + (
                "the verdict is judged against the rig's repeatability"
                if self.floor_name.startswith("repeat")
                else "within the sensor noise"
            )
        )

    def _left(self) -> str:
        """What remains: in the signal's units, its share of the range, in floors; the experiments below reach."""
        a = self.adequacy
        if a is None:
            return ""
        out = f"; what remains: {a.text()}" if a.heldout is not None else ""
        out += a.failing_text()
        return out + self._pinned_text()

    def _pinned_text(self) -> str:
        return "".join(f"; {p} (the data do not determine it: no answer for it)" for p in self.pinned)

    def _where(self) -> str:
        st = self.structure()
        return (
            "; the residual carries structure in " + ", ".join(f"{n} (eta2 {e:.2f})" for n, e in st)
            if st
            else "; no residual condition carries structure"
        )

    def _verdict(self) -> str:
        sig = f" {self.signal}" if self.signal != "position" else " position"
        if self.cause == "unexplained":
            r = self.rounds[0]
            tried = sorted(
                [c for c in list(r.candidates) + list(self.pairs) if c.improvement_pct is not None],
                key=lambda c: -c.improvement_pct,
            )[:3]
            best = (
                "; best partial explanations: "
                + ", ".join(
                    f"{c.name} (held-out error {-c.improvement_pct:+.1f} %, {100 * max(c.explained or 0.0, 0.0):.0f} % "
                    "of the error above the floor)"
                    for c in tried
                )
                if tried
                else ""
            )
            base = (
                f"the base model's held-out{sig} RMS {self.before:.3g} is {self.noise_ratio:.0f} "
                f"{self.floor_name} ({self.noise:.2g})"
                if self.noise_ratio > UNEXPLAINED_NOISE
                else f"the base model's held-out{sig} RMS {self.before:.3g} is within {UNEXPLAINED_NOISE:g} "
                f"{self.floor_name} ({self.noise:.2g}) but its free runs are not"
            )
            return (
                f"unexplained: {base} and no known effect, alone"
                f"{' or two together' if self.pairs else ''}, explains it"
                f"{self._where()}{best}{self._left()}{self._floor_text()}; to tell more, record "
                f"{next_experiment(self.structure(), self.repeat)}"
            )
        if self.cause == "none":
            r = self.rounds[0]
            tried = [c for c in r.candidates if c.improvement_pct is not None]
            best = max(tried, key=lambda c: c.improvement_pct) if tried else None
            extra = (
                f"; the best candidate, {best.name}, changes held-out error by {-best.improvement_pct:+.1f} %"
                if best is not None
                else ""
            )
            a = self.adequacy
            judge = (
                f"{a.text()}, {a.runs_text()}"
                if a is not None
                else f"held-out{sig} RMS {self.before:.3g}, {self.floor_name[:-1]} {self.noise:.2g}"
            )
            return (
                f"the model is adequate: no extension beats it on held-out data beyond what noise explains; "
                f"{judge}{extra}{self._pinned_text()}{self._floor_text()}"
            )
        together = len(self.found) > 1 and any(
            c.qualifies and c.name == " + ".join(sorted(self.effects)) or set(c.name.split(" + ")) == set(self.effects)
            for c in self.pairs
        )
        names = (" + ".join if together else " then ".join)(n for n, _ in self.found)
        if together:
            names += " (fitted together: neither alone explains the data)"
        tie = (
            f" ({', '.join(self.ties)} {'explains' if len(self.ties) == 1 else 'explain'} the data about equally; "
            "steerid next-experiment --model diagnosis.yaml proposes the step that tells them apart, or says "
            "none can)"
            if self.ties
            else ""
        )
        gain = f"held-out{sig} RMS {self.before:.3g} -> {self.after:.3g} ({self.improvement_pct:.1f} % better)"
        if self.explained == "fully":
            a = self.adequacy
            left = f"; adequate: {a.text()}, {a.runs_text()}" if a is not None else ""
            return f"cause: {names}{tie}; {gain}{left}{self._pinned_text()}{self._floor_text()}"
        return (
            f"partly explained by {names}{tie}: {gain}, but the model is not adequate{self._left()}"
            f"{self._where()}{self._floor_text()}"
        )


NEXT = {  # the residual condition that carries the structure -> what to record to tell the causes apart
    "direction": "steps of both signs at three or more levels each (friction per direction, a load)",
    "position in the range": "a slow sweep over the whole travel in both directions (a torque by angle: spring, "
    "gravity, a load that moves)",
    PERIODIC: "a slow constant-speed run over several motor revolutions (a torque periodic in the angle: cogging)",
    "speed near zero": "slow reversals and break-away ramps (friction at low speed)",
    "direction reversal": "reversals at several speeds (play, static friction)",
    "input level": "steps at more levels, up to the drive's limit (a limit, friction rising with speed)",
    "time since a step": "steps held longer than five time constants (the transient against the steady state)",
}


def next_experiment(structure: list[tuple[str, float]], repeat: Repeatability | None) -> str:
    """A sentence: the experiment that would tell more (steerid next-experiment makes it a plan)."""
    if structure:
        return NEXT.get(structure[0][0], NEXT["direction"])
    if repeat is None or not repeat.groups:
        return "three replicate runs of one input (the rig's own repeatability) and one long log (drift over time)"
    return "one long log at a constant input (drift over time: friction that changes as the rig warms up)"
