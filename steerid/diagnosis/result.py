"""What diagnose returns: its rounds, their candidates, the verdict in words, and the experiment that
would tell more (the search itself: :mod:`.search`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..core.freerun import FreeRun, summary_figures
from ..models.params import Model
from .repeat import Repeatability
from .residuals import PERIODIC, Analysis

UNEXPLAINED_NOISE = 3.0      # base held-out error above this many noise floors is not noise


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
    status: str                      # "fitted" or why it was not tried
    parameters: dict                 # the effect's parameters (docs/model.md names)
    std: dict
    rms: float = math.nan            # in-sample position RMS
    delta_bic: float = math.nan      # BIC minus the base's (negative: better)
    heldout_rms: float | None = None
    improvement_pct: float | None = None
    win_share: float | None = None
    qualifies: bool = False
    removes: tuple[str, ...] = ()    # residual structures it removes
    negligible: bool = False         # its parameters leave the effect off: any gain is the load terms'
    explained: float | None = None   # share of the base's held-out squared error above noise it removes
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
    base: str                        # "base model" or the effects found so far
    heldout_before: float
    candidates: tuple[Candidate, ...]   # ranked: qualifying by held-out error, then by BIC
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
        An effect name, "none" (adequate) or "unexplained".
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
    """
    cause: str                       # an effect name, "none" (adequate) or "unexplained"
    parameters: dict
    found: tuple[Found, ...]         # every effect found, in order
    before: float                    # held-out position RMS, base model
    after: float                     # held-out position RMS, extended model
    model: Model
    rounds: tuple[Round, ...]
    noise: float                     # the floor the verdict is judged against (the larger of the two below)
    heldout: tuple[HeldOut, ...]     # per experiment: id, before, after
    traces: tuple[BeforeAfterTrace, ...]
    folds: str
    notes: tuple[str, ...]
    free_before: tuple[FreeRun, ...] = ()     # the free run (MATLAB compare) of the base model
    free_after: tuple[FreeRun, ...] = ()      # ... and of the extended model
    pairs: tuple[Candidate, ...] = ()         # effects fitted two at once, when no single one qualified
    sensor_noise: float = math.nan            # the position error noise alone explains
    repeat: Repeatability | None = None       # the replicate experiments' floor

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
        r = self.rounds[-1]         # its base holds every earlier finding; its winner, if any, the last one
        an = r.analysis_after if r.winner is not None else r.analysis_before
        return sorted(((c.name, c.eta2) for c in an.conditions if c.structured), key=lambda x: -x[1])

    def verdict(self) -> str:
        """The one-paragraph answer, with the free-run figure of the model before and after."""
        return self._verdict() + self._free_text()

    def _free_text(self) -> str:
        if not self.free_before:
            return ""
        b = summary_figures(list(self.free_before))["median_fit_pct"]
        a = summary_figures(list(self.free_after))["median_fit_pct"]
        return (f"; free run from each start (MATLAB compare) {b:.1f} %" +
                (f" -> {a:.1f} %" if self.found else ""))

    @property
    def floor_name(self) -> str:
        """What the verdict is judged against: the larger of the sensor noise and the replicates' repeatability."""
        return "repeatability floors" if self.repeat is not None and self.repeat.floor > self.sensor_noise \
            else "noise floors"

    def _floor_text(self) -> str:
        if self.repeat is None or not self.repeat.groups:
            return ""
        n = sum(len(g) for g in self.repeat.groups)
        rel = self.repeat.floor / self.sensor_noise if self.sensor_noise > 0 else math.inf
        return (f"; {n} replicate runs in {len(self.repeat.groups)} groups repeat to {self.repeat.floor:.2g} "
                f"({rel:.0f}x the sensor noise {self.sensor_noise:.2g}): " +
                ("the verdict is judged against the rig's repeatability" if self.floor_name.startswith("repeat")
                 else "within the sensor noise"))

    def _verdict(self) -> str:
        if self.cause == "unexplained":
            r = self.rounds[0]
            tried = sorted([c for c in list(r.candidates) + list(self.pairs) if c.improvement_pct is not None],
                           key=lambda c: -c.improvement_pct)[:3]
            best = "; best partial explanations: " + ", ".join(
                f"{c.name} (held-out error {-c.improvement_pct:+.1f} %, {100 * max(c.explained or 0.0, 0.0):.0f} % "
                "of the error above the floor)" for c in tried) if tried else ""
            st = self.structure()
            where = ("; the residual carries structure in " + ", ".join(f"{n} (eta2 {e:.2f})" for n, e in st)
                     if st else "; no residual condition carries structure")
            return (f"unexplained: the base model's held-out RMS {self.before:.3g} is {self.noise_ratio:.0f} "
                    f"{self.floor_name} ({self.noise:.2g}) and no known effect, alone"
                    f"{' or two together' if self.pairs else ''}, explains it"
                    f"{where}{best}{self._floor_text()}; to tell more, record {next_experiment(st, self.repeat)}")
        if self.cause == "none":
            r = self.rounds[0]
            tried = [c for c in r.candidates if c.improvement_pct is not None]
            best = max(tried, key=lambda c: c.improvement_pct) if tried else None
            extra = f"; the best candidate, {best.name}, changes held-out error by {-best.improvement_pct:+.1f} %" \
                if best is not None else ""
            return (f"the model is adequate: no extension beats it on held-out data beyond what noise explains "
                    f"(held-out RMS {self.before:.3g}, {self.floor_name[:-1]} {self.noise:.2g}{extra})"
                    f"{self._floor_text()}")
        together = any(c.qualifies for c in self.pairs)
        names = (" + ".join if together else " then ".join)(n for n, _ in self.found)
        if together:
            names += " (fitted together: neither alone explains the data)"
        tie = (f" ({', '.join(self.ties)} {'explains' if len(self.ties) == 1 else 'explain'} the data about equally; "
               "steerid next-experiment --model diagnosis.yaml proposes the step that tells them apart, or says "
               "none can)" if self.ties else "")
        left = (f"; left unexplained: {self.noise_ratio:.0f} {self.floor_name}"
                if self.noise_ratio > UNEXPLAINED_NOISE else "") + self._floor_text()
        return (f"cause: {names}{tie}; held-out RMS {self.before:.3g} -> {self.after:.3g} "
                f"({self.improvement_pct:.1f} % better){left}")


NEXT = {   # the residual condition that carries the structure -> what to record to tell the causes apart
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
