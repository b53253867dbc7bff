"""What a pipeline step is and what it returns.

:class:`StepSpec` declares a step once, in its package (``steerid/<package>/command.py``): its name, the
file it writes, the kinds of experiment it reads, the steps whose output it builds on, the keys scripts
read from its document, the figure that shows each key and its columns in batch's summary. The command
line, the API, batch and the demo read that declaration (:data:`steerid.steps.STEPS`).

:class:`Result` is what a step computed, as the Python API returns it: the computation's object, the
document its command writes, its summary, its figures.
"""

from __future__ import annotations

import copy
import html
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Generic, TypeVar

from .errors import InputError, NoAnswerError
from .core.recording import KINDS
from .io.yamlio import dump, parse, write_yaml

if TYPE_CHECKING:
    from .models.params import Model


REPR_LINES = 8  # summary lines a result's repr shows
REPR_FIGURES = 40  # a notebook's table of figures shows at most these


def kinds_of(group: str) -> tuple[str, ...]:
    """The experiment kinds of ``group`` (``motor``, ``loaded``, ``bench``), in the format's order."""
    return tuple(k for k, spec in KINDS.items() if spec.group == group)


OPTION_KINDS = ("int", "float", "path", "ids", "str", "flag")


@dataclass(frozen=True)
class StepOption:
    """One option of a step, declared once in the step's :class:`StepSpec`: the API's keyword and batch.yaml's key
    (``name``), the command line's flag, its kind, default, range and help. The CLI builds its option from it,
    batch checks its config with :meth:`check`, the API checks its argument with it.

    Attributes
    ----------
    name : str
        The keyword (``max_effects``), and the key under batch.yaml's ``options.<step>``.
    flag : str
        The command line's option (``--max-effects``); "" for its positional argument (the set, named by
        ``metavar``).
    kind : str
        ``int``, ``float``, ``path`` (a file; batch resolves it against its config's folder), ``ids`` (experiment
        ids: a comma-separated list on the command line, a list or one id in batch.yaml), ``str`` or ``flag`` (a
        switch, False unless given).
    default : object
        Its value when not given (None: not given).
    help : str
        The command line's help text.
    low, high : float or None
        The inclusive range of a number (None: unbounded on that side).
    positive : bool
        A number that must be greater than zero.
    batch : bool
        Whether batch.yaml may set it.
    required : bool
        Whether the command needs it (``--model`` of diagnose).
    metavar : str or None
        How the command's usage line names a positional argument (``SET``).

    Examples
    --------
    >>> o = StepOption("max_effects", "--max-effects", "int", 2, "Effects to look for.", low=1, high=4)
    >>> o.check(3, "max_effects")
    3
    >>> o.check(5, "max_effects")
    Traceback (most recent call last):
    ...
    steerid.errors.InputError: max_effects: a whole number from 1 to 4, not 5
    """

    name: str
    flag: str
    kind: str
    default: Any
    help: str
    low: float | None = None
    high: float | None = None
    positive: bool = False
    batch: bool = True
    required: bool = False
    metavar: str | None = None

    def __post_init__(self):
        if self.kind not in OPTION_KINDS:
            raise ValueError(f"option {self.name}: kind {self.kind!r} is not one of {OPTION_KINDS}")

    def range_text(self) -> str:
        """The range as a message says it ("from 1 to 4", "greater than 0")."""
        if self.low is not None and self.high is not None:
            return f"from {self.low:g} to {self.high:g}"
        if self.positive:
            return "greater than 0"
        if self.low is not None:
            return f"at least {self.low:g}"
        return f"at most {self.high:g}" if self.high is not None else ""

    def check(self, value: Any, where: str) -> Any:
        """``value`` as the step takes it (an int, a float, a list of ids, a str), or InputError naming ``where``
        and what is accepted. None passes as "not given"."""
        if value is None:
            return None
        if self.kind == "flag":
            if not isinstance(value, bool):
                raise InputError(f"{where}: true or false expected, not {value!r}")
            return value
        if self.kind in ("int", "float"):
            whole = self.kind == "int"
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
            ok = ok and (not whole or float(value).is_integer())
            v = (int(value) if whole else float(value)) if ok else None
            if ok:
                ok = (self.low is None or v >= self.low) and (self.high is None or v <= self.high)
                ok = ok and (not self.positive or v > 0)
            if not ok:
                what = "a whole number" if whole else "a number"
                raise InputError(f"{where}: {what} {self.range_text()}, not {value!r}".replace("  ", " "))
            return v
        if self.kind == "ids":
            ids = [value] if isinstance(value, str) else value
            if not isinstance(ids, (list, tuple)) or not all(isinstance(x, str) and x for x in ids):
                raise InputError(f"{where}: an experiment id or a list of them expected, not {value!r}")
            return list(ids)
        if not isinstance(value, (str, Path)) or not str(value):
            raise InputError(f"{where}: a {'file name' if self.kind == 'path' else 'text'} expected, not {value!r}")
        return value


def set_argument(
    metavar: str = "SET", help: str = "Recording set: its folder or its manifest.yaml.", name: str = "set_path"
) -> StepOption:
    """A command's positional argument: the set it reads (the runner's keyword ``name``)."""
    return StepOption(name, "", "path", None, help, batch=False, required=True, metavar=metavar)


def file_option(name: str, flag: str, help: str, required: bool = True) -> StepOption:
    """A file a command is given (``--model``, ``--plan``): the runner's keyword ``name``; batch gives it from the
    step before (:class:`StepInput`), never from batch.yaml."""
    return StepOption(name, flag, "path", None, help, batch=False, required=required)


@dataclass(frozen=True)
class StepInput:
    """A file a step reads from an earlier step of a pipeline (batch), declared in its :class:`StepSpec`.

    Attributes
    ----------
    name : str
        The runner's keyword (``motor``, ``model``); a batch option of the same name gives it where no step
        writing it ran.
    steps : tuple of str
        The steps that write it, in order of preference: the first of them that ran on the set is the source.
    no_answer : bool
        Whether the source's output serves when the data gave no answer there (diagnose builds on fit-load's: it
        is what names what the base model lacks).
    needed_by : tuple of str
        The experiment kinds that need it (empty: the step always does); a set without them runs the step
        without it (fit-load on effort logs needs no motor file).
    """

    name: str
    steps: tuple[str, ...]
    no_answer: bool = False
    needed_by: tuple[str, ...] = ()


@dataclass(frozen=True)
class StepSpec:
    """One pipeline step, declared once in its package.

    Attributes
    ----------
    name : str
        The command's name (``fit-motor``).
    output : str
        The file (or folder) it writes by default.
    help : str
        What it does, in a line (the command's help).
    needs : str or None
        The group of experiment kinds it reads (``motor``, ``loaded``, ``bench``; docs/recordings.md), None for
        a step that reads no set (``import``) or any (``compare``).
    kinds : tuple of str
        The kinds of experiment it reads.
    follows : tuple of str
        The steps whose output it can build on, in order of preference.
    answer_keys : tuple of str
        The document's keys scripts read: never written as null for a number that is not finite.
    figures : tuple of (str, str)
        (output key prefix, the figure that shows it); prefix "" for any key.
    columns : tuple of (str, str, str)
        Its columns in batch's summary: header, output key, format.
    batch : bool
        Whether ``steerid batch`` runs it on every set whose kinds it needs.
    options : tuple of StepOption
        Its options beyond the set, the model and the output (the CLI's, batch.yaml's and the API's).
    inputs : tuple of StepInput
        The files it reads from earlier steps (batch chains the steps by them).
    reads : tuple of StepOption
        What its command reads besides the options: the set (the positional argument) and the files it is given
        (``--model``, ``--plan``); the runner's keywords of the same names (:data:`steerid.steps.STEPS`).
    out_help : str
        The help of its ``-o/--out``.
    out_option : str
        How ``-o/--out`` is given: ``default`` (``output`` unless given), ``required`` (a folder it replaces) or
        ``optional`` (None unless given: the runner says when it needs one).
    description : str
        Its command's help (``steerid <name> --help``): a first line, what it reads and writes, an example.
    """

    name: str
    output: str
    help: str
    needs: str | None = None
    kinds: tuple[str, ...] = ()
    follows: tuple[str, ...] = ()
    answer_keys: tuple[str, ...] = ()
    figures: tuple[tuple[str, str], ...] = ()
    columns: tuple[tuple[str, str, str], ...] = ()
    batch: bool = True
    options: tuple[StepOption, ...] = ()
    inputs: tuple[StepInput, ...] = ()
    reads: tuple[StepOption, ...] = ()
    out_help: str = "Where to write its document."
    out_option: str = "default"
    description: str = ""

    def option(self, name: str) -> StepOption:
        """The declared option ``name`` (KeyError naming the step's options if it has none by that name)."""
        for o in self.options:
            if o.name == name:
                return o
        raise KeyError(f"{self.name} has no option {name!r} (options: {', '.join(o.name for o in self.options)})")

    def default(self, name: str) -> Any:
        """The declared default of option ``name``."""
        return self.option(name).default

    def result(
        self,
        value: Any,
        document: dict,
        lines,
        warnings=(),
        header: str = "",
        draw: Callable[[Path], list] | None = None,
        exit_code: int = 0,
    ) -> "Result":
        """This step's :class:`Result` (its answer keys checked)."""
        return Result(
            self.name, value, document, tuple(lines), tuple(warnings), header, draw, exit_code, self.answer_keys
        )


T = TypeVar("T")  # the step's own result class (MotorFit, LoadFit, Diagnosis, Tuning, ...)


@dataclass(frozen=True, eq=False)
class Result(Generic[T]):
    """What one step computed: ``Result[LoadFit]`` is fit-load's, its ``value`` a :class:`~steerid.load.fit.LoadFit`.

    Attributes
    ----------
    step : str
        The step's name.
    value : object
        The computation's own object (a documented dataclass: MotorFit, LoadFit, Diagnosis, Tuning, ...).
    document : dict
        The YAML document its command writes (:meth:`to_dict` returns a copy).
    lines : tuple of str
        The summary the command prints (:meth:`summary`).
    warnings : tuple of str
        What the command prints as warnings (also issued as SteeridWarning by the API).
    header : str
        The comment line above the YAML (the command that wrote it).
    draw : callable or None
        Draws the ``--report`` figures into a folder (:meth:`plot`, :meth:`save`).
    exit_code : int
        1 when the document is written but the data allow no answer (diagnose: ``unexplained``).
    answer_keys : tuple of str
        The document's keys scripts read, checked finite on construction.
    """

    step: str
    value: T
    document: dict
    lines: tuple[str, ...]
    warnings: tuple[str, ...] = ()
    header: str = ""
    draw: Callable[[Path], list] | None = None
    exit_code: int = 0  # 1: written, but the data allow no answer (diagnose: unexplained)
    answer_keys: tuple[str, ...] = field(default=(), repr=False)  # the step's (StepSpec.answer_keys)

    def __post_init__(self):
        # the keys scripts read (docs/cli.md) are never written as null for a number that is not finite
        for path in self.answer_keys:
            node = self.document
            for k in path.split("."):
                node = node.get(k) if isinstance(node, dict) else None
            if isinstance(node, dict) and "value" in node:
                node = node["value"]
            if node is not None and not (isinstance(node, (int, float)) and math.isfinite(node)):
                raise NoAnswerError(
                    f"{self.step}: {path} came out as {node!r}, not a finite number: the data do not determine it"
                )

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
            warnings.warn(
                "Result.plot(folder) writes the figures: call Result.save(folder); plot() returns them",
                DeprecationWarning,
                stacklevel=2,
            )
            return self.save(folder)
        if self.draw is None:
            raise InputError(f"{self.step}: draws no figures")
        from .io.figures import collecting

        with collecting() as figs:
            self.draw(Path(f"<{self.step} figures>"))
        return [fig for _, fig in figs]

    def save(self, folder: str | Path) -> list[Path]:
        """Write the command's ``--report`` figures into ``folder`` (a new folder, or one steerid wrote), with the
        design-review page (``index.html``, :mod:`steerid.io.report`); the figures' paths."""
        if self.draw is None:
            raise InputError(f"{self.step}: draws no figures")
        paths = list(self.draw(Path(folder)))
        from .io.report import write_report_page

        write_report_page(folder, self.step, self.header, self.lines, self.warnings, paths)
        return paths

    def __repr__(self) -> str:
        head = f"<steerid {self.step} result" + (f", exit {self.exit_code}" if self.exit_code else "") + ">"
        lines = [ln for part in self.lines for ln in str(part).splitlines()]
        body = lines[:REPR_LINES] + (
            [f"... ({len(lines) - REPR_LINES} more lines: .summary())"] if len(lines) > REPR_LINES else []
        )
        warn = [f"warning: {w}" for w in self.warnings[:2]]
        if len(self.warnings) > 2:
            warn.append(f"... {len(self.warnings) - 2} more warnings: .warnings")
        return "\n".join([head] + [f"  {ln}" for ln in body + warn])

    def figures(self) -> list[tuple[str, float, float | None, str]]:
        """The document's physical figures ``(key, value, std or None, unit)``, every ``{value, unit}`` mapping
        outside the per-experiment lists, by its dotted key (``load.J``, ``pid.kp``), in document order."""
        out: list[tuple[str, float, float | None, str]] = []

        def walk(node, path):
            if isinstance(node, dict):
                if "value" in node and "unit" in node and isinstance(node["value"], (int, float)):
                    std = node.get("std")
                    out.append(
                        (
                            path,
                            float(node["value"]),
                            float(std) if isinstance(std, (int, float)) else None,
                            str(node["unit"]),
                        )
                    )
                    return
                for k, v in node.items():
                    walk(v, f"{path}.{k}" if path else str(k))

        walk(self.document, "")
        return out

    def _repr_html_(self) -> str:
        """A notebook's view of a result: its figures as a value / std / unit table, the summary as printed (its
        alignment kept) and the warnings."""
        figs = self.figures()[:REPR_FIGURES]
        rows = "".join(
            f"<tr><td style='text-align:left'>{html.escape(k)}</td><td>{v:.6g}</td>"
            f"<td>{'' if s is None else f'{s:.3g}'}</td><td style='text-align:left'>{html.escape(u)}</td>"
            "</tr>"
            for k, v, s, u in figs
        )
        table = (
            "<table><tr><th>figure</th><th>value</th><th>std</th><th>unit</th></tr>" + rows + "</table>" if figs else ""
        )
        text = html.escape("\n".join(ln for part in self.lines for ln in str(part).splitlines()))
        warn = "".join(f"<li>{html.escape(w)}</li>" for w in self.warnings)
        return (
            f"<div><b>steerid {html.escape(self.step)}</b>"
            + (f" (exit {self.exit_code})" if self.exit_code else "")
            + table
            + f"<pre>{text}</pre>"
            + (f"<p>Warnings:</p><ul>{warn}</ul>" if warn else "")
            + "</div>"
        )

    @property
    def model(self) -> Model:
        """The model this step hands on, read from its document as the next command reads the file."""
        from .io.models import model_from_doc

        return model_from_doc(self.as_read(), Path(f"<{self.step} result>"))

    def as_read(self) -> dict:
        """The document as the next command reads it back from the YAML (numbers as written)."""
        return parse(dump(self.document))
