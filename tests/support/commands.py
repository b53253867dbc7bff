"""The one way the tests run a steerid command: :func:`run` (in this process, or as a real process where
the working folder matters) and :func:`run_process` (``python -m steerid`` as a user runs it)."""

import subprocess
import sys


class Ran:
    """What a command run in-process gave: as subprocess.CompletedProcess (returncode, stdout, stderr)."""

    def __init__(self, result):
        self.returncode, self.stdout, self.stderr = result.exit_code, result.stdout, result.stderr


def cli(*args):
    """Run a steerid command in this process (Typer's CliRunner): the CLI's parsing, messages and exit
    status without a Python start-up per call. An exception that is not steerid's propagates."""
    from typer.testing import CliRunner
    from steerid.cli import app

    result = CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=False)
    return Ran(result)


def run(*args, cwd=None):
    """A steerid command: in this process (:func:`cli`), or as a real process where ``cwd`` matters."""
    if cwd is None:
        return cli(*args)
    return run_process(*args, cwd=cwd)


def run_process(*args, cwd=None):
    """``python -m steerid ...`` as a user runs it: the entry point, its exit statuses, a fresh interpreter."""
    return subprocess.run([sys.executable, "-m", "steerid", *map(str, args)], capture_output=True, text=True, cwd=cwd)
