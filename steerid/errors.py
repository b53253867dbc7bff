"""Library errors and the exit status each one maps to (docs/cli.md: 1 no answer, 2 bad input)."""

from __future__ import annotations


class SteeridError(Exception):
    """Base class of every error steerid reports to a user instead of a traceback."""

    exit_code = 2


class InputError(SteeridError):
    """Bad usage or bad input: the message names the file, the experiment and the key or column."""

    exit_code = 2


class NoAnswerError(SteeridError):
    """The data or model does not allow an answer; the message says which experiment and why."""

    exit_code = 1


class SteeridWarning(UserWarning):
    """A warning of steerid's about the data or the answer (the library's numerical notes are not)."""


def where(manifest=None, experiment=None, file=None, column=None, row=None, key=None) -> str:
    """Format the location part of an error message: ``manifest.yaml: experiment 'x': file ...``."""
    parts = []
    if manifest is not None:
        parts.append(str(manifest))
    if experiment is not None:
        parts.append(f"experiment '{experiment}'")
    if file is not None:
        parts.append(f"file {file}")
    if key is not None:
        parts.append(f"key '{key}'")
    if column is not None:
        parts.append(f"column '{column}'")
    if row is not None:
        parts.append(f"row {row}")
    return ": ".join(parts)
