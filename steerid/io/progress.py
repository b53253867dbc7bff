"""The batch progress display: a rich progress bar on a terminal, one line per set otherwise (CI logs)."""

from __future__ import annotations

import sys


class BatchProgress:
    """batch's progress on stderr: a bar on a terminal, a line per set otherwise, nothing when quiet."""

    def __init__(self, quiet: bool = False):
        self.quiet = quiet
        self.bar = None
        self.task = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
        return False

    def start(self, total: int, cached: int, engine: str) -> None:
        """Begin: ``total`` sets to run, ``cached`` unchanged, on ``engine``."""
        if self.quiet:
            return
        if sys.stderr.isatty():
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            self.bar = Progress(
                TextColumn("steerid batch"),
                BarColumn(),
                MofNCompleteColumn(),
                TimeElapsedColumn(),
                TextColumn("{task.description}"),
                console=Console(stderr=True),
            )
            self.bar.start()
            self.task = self.bar.add_task(engine, total=total, completed=cached)
        else:
            print(f"steerid: batch: {total} sets, {cached} unchanged; {engine}", file=sys.stderr, flush=True)

    def update(self, name: str, result: dict, done: int, total: int) -> None:
        """A set is done: its status and time."""
        if self.quiet:
            return
        status = result.get("status")
        text = f"{name}: {status} ({result.get('seconds', 0):.1f} s)"
        if self.bar is not None:
            self.bar.update(self.task, completed=done, description=text)
        else:
            print(f"steerid: batch: [{done}/{total}] {text}", file=sys.stderr, flush=True)
