"""A step's result as the Python API returns it: the computation's object, the document its command
writes, its summary, its figures (:mod:`steerid.api`)."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from ..errors import InputError
from ..models.params import Model
from .models import model_from_doc
from .yamlio import dump, write_yaml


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

    def plot(self, folder: str | Path) -> list[Path]:
        """Write the command's ``--report`` figures into ``folder``; their paths."""
        if self.draw is None:
            raise InputError(f"{self.step}: draws no figures")
        return list(self.draw(Path(folder)))

    @property
    def model(self) -> Model:
        """The model this step hands on, read from its document as the next command reads the file."""
        doc = self.as_read()
        if self.step == "diagnose":
            doc = doc["model"]
        return model_from_doc(doc, Path(f"<{self.step} result>"))

    def as_read(self) -> dict:
        """The document as the next command reads it back from the YAML (numbers as written)."""
        import yaml
        return yaml.safe_load(dump(self.document))
