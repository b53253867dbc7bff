"""A function imported where it is first called: the figures modules load matplotlib (a second of
start-up), which a command without ``--report`` never needs."""

from __future__ import annotations

from importlib import import_module
from typing import Callable


def lazy(module: str, name: str) -> Callable:
    """``module.name``, imported on its first call.

    >>> f = lazy("math", "hypot")
    >>> f(3.0, 4.0)
    5.0
    """

    def call(*args, **kwargs):
        return getattr(import_module(module), name)(*args, **kwargs)

    call.__name__ = call.__qualname__ = name
    return call
