"""``steerid import --list FILE``: what a source holds, with the names a map must write."""

from __future__ import annotations

from pathlib import Path

from .channels import Source, iso, regular_rate
from .sources import open_source


def _time_text(t) -> tuple[str, str, str]:
    if t is None:
        return "", "", ""
    rate = regular_rate(t)
    return (f"{rate:.6g} Hz" if rate else "irregular"), f"{t[0]:.6g}", f"{t[-1]:.6g}"


def listing(src: Source) -> list[str]:
    """Lines of the listing: per channel its name, unit, samples, rate and time-base group, first and
    last time; a MAT file's variable tree first."""
    out = [f"{src.path}: {src.format}, {len(src.channels)} channels"]
    if src.tree:
        out.append("variables:")
        out += ["  " + ln for ln in src.tree]
    rows = [
        ("channel (as the map writes it)", "unit", "samples", "rate", "time base", "start (UTC)", "first s", "last s")
    ]
    for ch in src.channels.values():
        rate, t0, t1 = _time_text(ch.time)
        base = ch.base if ch.time is not None else f"{ch.base}: no time of its own (name one with 'time')"
        rows.append(
            (
                ch.name,
                ch.unit or "-",
                str(len(ch.values)),
                rate or "-",
                base,
                iso(ch.start_ns) or "-",
                t0 or "-",
                t1 or "-",
            )
        )
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for r in rows:
        out.append("  ".join(c.ljust(wd) for c, wd in zip(r, widths)).rstrip())
    return out


def list_file(path: Path) -> list[str]:
    """The channels ``steerid import --list`` shows for a bench file, one line each."""
    return listing(open_source(Path(path)))
