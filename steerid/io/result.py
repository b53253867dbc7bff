"""A step's result as the Python API returns it: the computation's object, the document its command
writes, its summary, its figures (:mod:`steerid.api`)."""

from __future__ import annotations

import copy
import html
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from ..errors import InputError, NoAnswerError
from ..models.params import Model
from .models import model_from_doc
from .yamlio import dump, parse, write_yaml


ANSWER_KEYS = {
    "fit-motor": tuple(f"motor.{k}" for k in ("K", "kg", "kt", "b", "Tcf", "tau", "Jm", "R")),
    "fit-load": ("load.J", "load.b", "load.Tc"),
    "tune-pid": ("pid.kp", "pid.ki", "pid.kd"),
    "calibrate-bench": ("inertia_compensation.mass_kg", "delay_compensation.delay_ms"),
}
REPR_LINES = 8          # summary lines a result's repr shows


@dataclass(frozen=True, eq=False)
class Result:
    """What one step computed: the computation's own object (``value``), the document its command
    writes, its summary lines and warnings, and how to draw its figures."""

    step: str
    value: Any
    document: dict
    lines: tuple[str, ...]
    warnings: tuple[str, ...] = ()
    header: str = ""
    draw: Callable[[Path], list] | None = None
    exit_code: int = 0                      # 1: written, but the data allow no answer (diagnose: unexplained)

    def __post_init__(self):
        # the keys scripts read (docs/cli.md) are never written as null for a number that is not finite
        for path in ANSWER_KEYS.get(self.step, ()):
            node = self.document
            for k in path.split("."):
                node = node.get(k) if isinstance(node, dict) else None
            if isinstance(node, dict) and "value" in node:
                node = node["value"]
            if node is not None and not (isinstance(node, (int, float)) and math.isfinite(node)):
                raise NoAnswerError(f"{self.step}: {path} came out as {node!r}, not a finite number: the data "
                                    "do not determine it")

    def summary(self) -> str:
        """The lines the command prints."""
        return "\n".join(self.lines)

    def to_dict(self) -> dict:
        """The YAML document the command writes (a copy)."""
        return copy.deepcopy(self.document)

    def to_yaml(self, path: str | Path) -> Path:
        """Write the document to ``path`` (atomically, as the command does)."""
        write_yaml(Path(path), self.document, header=self.header)
        return Path(path)

    def plot(self, folder: str | Path | None = None) -> list:
        """The command's ``--report`` figures as open matplotlib Figures (a notebook shows them inline; each
        figure's label is its file's name). Nothing is written: :meth:`save` writes them.

        ``plot(folder)``, the old spelling of ``save(folder)``, still writes them (with a DeprecationWarning).
        """
        if folder is not None:
            warnings.warn("Result.plot(folder) writes the figures: call Result.save(folder); plot() returns them",
                          DeprecationWarning, stacklevel=2)
            return self.save(folder)
        if self.draw is None:
            raise InputError(f"{self.step}: draws no figures")
        from .figures import collecting
        with collecting() as figs:
            self.draw(Path(f"<{self.step} figures>"))
        return [fig for _, fig in figs]

    def save(self, folder: str | Path) -> list[Path]:
        """Write the command's ``--report`` figures into ``folder`` (a new folder, or one steerid wrote), with the
        design-review page (``index.html``, :mod:`steerid.io.report`); the figures' paths."""
        if self.draw is None:
            raise InputError(f"{self.step}: draws no figures")
        paths = list(self.draw(Path(folder)))
        from .report import write_report_page
        write_report_page(folder, self.step, self.header, self.lines, self.warnings, paths)
        return paths

    def __repr__(self) -> str:
        head = f"<steerid {self.step} result" + (f", exit {self.exit_code}" if self.exit_code else "") + ">"
        lines = [ln for part in self.lines for ln in str(part).splitlines()]
        body = lines[:REPR_LINES] + ([f"... ({len(lines) - REPR_LINES} more lines: .summary())"]
                                     if len(lines) > REPR_LINES else [])
        warn = [f"warning: {w}" for w in self.warnings[:2]]
        if len(self.warnings) > 2:
            warn.append(f"... {len(self.warnings) - 2} more warnings: .warnings")
        return "\n".join([head] + [f"  {ln}" for ln in body + warn])

    def _repr_html_(self) -> str:
        """The summary and warnings as a notebook shows a result."""
        rows = "".join(f"<tr><td style='text-align:left'>{html.escape(ln)}</td></tr>"
                       for part in self.lines for ln in str(part).splitlines())
        warn = "".join(f"<li>{html.escape(w)}</li>" for w in self.warnings)
        return (f"<div><b>steerid {html.escape(self.step)}</b>"
                + (f" (exit {self.exit_code})" if self.exit_code else "")
                + f"<table>{rows}</table>" + (f"<p>Warnings:</p><ul>{warn}</ul>" if warn else "") + "</div>")

    @property
    def model(self) -> Model:
        """The model this step hands on, read from its document as the next command reads the file."""
        doc = self.as_read()
        if self.step == "diagnose":
            doc = doc["model"]
        return model_from_doc(doc, Path(f"<{self.step} result>"))

    def as_read(self) -> dict:
        """The document as the next command reads it back from the YAML (numbers as written)."""
        return parse(dump(self.document))
