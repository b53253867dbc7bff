"""What the rest of steerid sees of a recording set: frozen dataclasses, already in SI units."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

FORMAT = "steerid/1"


@dataclass(frozen=True)
class KindSpec:
    """Columns (quantities) and manifest keys of one experiment kind."""

    name: str
    columns: tuple[str, ...]
    keys: tuple[str, ...] = ()
    optional: tuple[str, ...] = ()
    rig: tuple[str, ...] = ()  # rig facts the kind needs
    group: str = "motor"  # motor | loaded | bench


KINDS: dict[str, KindSpec] = {
    k.name: k
    for k in (
        KindSpec("speed-vs-voltage", ("voltage", "speed")),
        KindSpec("generator", ("time", "position", "voltage")),
        KindSpec("torque-arm", ("mass", "current"), keys=("arm_length_m",)),
        KindSpec("breakaway", ("time", "current", "position")),
        KindSpec("motor-step", ("time", "voltage", "position")),
        KindSpec("no-load-current", ("speed", "current"), optional=("voltage",)),
        KindSpec("open-loop-step", ("time", "voltage", "position"), group="loaded"),
        KindSpec("loaded-breakaway", ("time", "voltage", "position"), rig=("motor_resistance_ohm",), group="loaded"),
        KindSpec(
            "closed-loop",
            ("time", "reference", "position", "voltage"),
            keys=("controller",),
            rig=("voltage_limit_V",),
            group="loaded",
        ),
        # torque or force: checked by the reader against the rig's axis
        KindSpec("effort-log", ("time", "position"), optional=("reference",), group="loaded"),
        KindSpec("ratio-sweep", ("time", "steering_angle", "rack_position"), group="bench"),
        KindSpec(
            "guidance-sweep",
            ("time", "steering_angle", "rack_position", "force_ref", "force_meas"),
            keys=("virtual_stiffness_N_per_mm", "compensation"),
            group="bench",
        ),
        KindSpec(
            "feedback-sweep",
            ("time", "force_ref", "force_meas"),
            keys=("amplitude_N", "offset_N"),
            optional=("torsion_torque",),
            group="bench",
        ),
    )
}


@dataclass(frozen=True)
class Rig:
    """Facts of the rig from the manifest's ``rig`` block (SI)."""

    gear_ratio: float | None = None
    encoder_counts_per_rev: float | None = None
    motor_resistance_ohm: float | None = None
    voltage_limit_V: float | None = None
    effort_limit: float | None = None  # the largest torque (N m) or force (N) the actuator can apply
    axis: str = "rotary"
    extra: Mapping[str, Any] = field(default_factory=dict)

    @property
    def linear(self) -> bool:
        """Whether the axis is linear (positions in m, forces in N)."""
        return self.axis == "linear"

    @property
    def position_quantum(self) -> float | None:
        """One encoder count in rad (None when the resolution is not known)."""
        if self.encoder_counts_per_rev is None:
            return None
        return 2.0 * np.pi / self.encoder_counts_per_rev


@dataclass(frozen=True)
class Profile:
    """Trapezoidal move profile a controller applies to each new target."""

    max_speed: float  # rad/s (m/s on a linear axis)
    max_accel: float  # rad/s^2


@dataclass(frozen=True)
class Controller:
    """The discrete PID of a closed-loop experiment (docs/recordings.md)."""

    kp: float
    ki: float
    kd: float
    rate_hz: float
    profile: Profile | None = None
    derivative: str = "error"  # error | measurement
    anti_windup: str = "conditional"  # conditional | none


@dataclass(frozen=True, eq=False)
class Recording:
    """One experiment: its columns by quantity, in SI units, and its manifest keys."""

    id: str
    kind: str
    file: Path
    data: Mapping[str, np.ndarray]
    keys: Mapping[str, Any] = field(default_factory=dict)
    controller: Controller | None = None
    columns: Mapping[str, str] = field(default_factory=dict)  # quantity -> original header

    def __getitem__(self, quantity: str) -> np.ndarray:
        return self.data[quantity]

    def has(self, quantity: str) -> bool:
        """Whether the experiment has the column of ``quantity``."""
        return quantity in self.data

    @property
    def t(self) -> np.ndarray:
        """The time column (s)."""
        return self.data["time"]

    def __len__(self) -> int:
        return len(next(iter(self.data.values())))

    def _span(self) -> str:
        t = self.data.get("time")
        if t is None or len(t) < 2:
            return f"{len(self)} samples"
        dt = float(np.median(np.diff(t)))
        return f"{len(t)} samples, {float(t[-1] - t[0]):.4g} s" + (f" at {1.0 / dt:.4g} Hz" if dt > 0 else "")

    def __repr__(self) -> str:
        return f"<Recording '{self.id}' ({self.kind}): {self._span()}; {', '.join(self.data)}>"


def started_at_s(value: Any) -> float:
    """An experiment's ``started_at`` (ISO 8601, as YAML reads it or as text) in seconds since 1970 (UTC; a time
    without a zone is taken as UTC); ValueError saying what is wrong.

    Examples
    --------
    >>> started_at_s("2026-03-10T09:14:05Z") - started_at_s("2026-03-10T09:14:00+00:00")
    5.0
    """
    import datetime as dt

    if isinstance(value, dt.datetime):
        stamp = value
    elif isinstance(value, dt.date):
        stamp = dt.datetime(value.year, value.month, value.day)
    elif isinstance(value, str):
        try:
            stamp = dt.datetime.fromisoformat(value.strip().replace("Z", "+00:00"))
        except ValueError:
            raise ValueError(f"{value!r} is not an ISO 8601 time (such as 2026-03-10T09:14:05Z)") from None
    else:
        raise ValueError(f"{value!r} is not an ISO 8601 time (such as 2026-03-10T09:14:05Z)")
    if stamp.tzinfo is None:
        stamp = stamp.replace(tzinfo=dt.timezone.utc)
    return stamp.timestamp()


@dataclass(frozen=True, eq=False)
class RecordingSet:
    """A manifest and its experiments."""

    name: str
    manifest: Path
    rig: Rig
    recordings: tuple[Recording, ...]
    warnings: tuple[str, ...] = ()  # what the reader noticed (unknown keys, with the nearest known one)

    def __repr__(self) -> str:
        kinds = sorted(self.kinds())
        counts = ", ".join(f"{k} {len(self.of_kind(k))}" for k in kinds)
        return f"<RecordingSet '{self.name}': {len(self.recordings)} experiments ({counts}); {self.manifest}>"

    def _repr_html_(self) -> str:
        """The experiments as a table (a notebook's view of a set)."""
        import html

        rows = "".join(
            f"<tr><td>{html.escape(r.id)}</td><td>{html.escape(r.kind)}</td><td>{html.escape(r._span())}"
            f"</td><td>{html.escape(', '.join(r.data))}</td></tr>"
            for r in self.recordings
        )
        return (
            f"<div><b>{html.escape(self.name)}</b>: {len(self.recordings)} experiments "
            f"({html.escape(str(self.manifest))})<table><tr><th>id</th><th>kind</th><th>samples</th>"
            f"<th>quantities (SI)</th></tr>{rows}</table></div>"
        )

    def session_times(self) -> dict[str, float]:
        """Each experiment's session time (s since the set's first experiment began) by id: from ``started_at``
        where every experiment has one; else manifest order is recording order and each experiment begins where
        the one before it ended (its time column's span), as recordings-format says a drift is read.

        Examples
        --------
        >>> from steerid.io.recordings import read_set
        >>> times = read_set("recordings/example").session_times()
        >>> min(times.values())
        0.0
        """
        stamps = [r.keys.get("started_at") for r in self.recordings]
        if self.recordings and all(s is not None for s in stamps):
            secs = [started_at_s(s) for s in stamps]
            return {r.id: s - min(secs) for r, s in zip(self.recordings, secs)}
        out, now = {}, 0.0
        for r in self.recordings:
            out[r.id] = now
            t = r.data.get("time")
            if t is not None and len(t) > 1:
                now += float(t[-1] - t[0])
        return out

    def of_kind(self, *kinds: str) -> list[Recording]:
        """The experiments of any of ``kinds``, in manifest order."""
        return [r for r in self.recordings if r.kind in kinds]

    def kinds(self) -> set[str]:
        """The kinds the set holds."""
        return {r.kind for r in self.recordings}

    def by_id(self, rid: str) -> Recording:
        """The experiment ``rid`` (KeyError if there is none)."""
        for r in self.recordings:
            if r.id == rid:
                return r
        raise KeyError(rid)
