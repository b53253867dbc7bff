"""The registry of effects (docs/model.md): one module per effect, found by discovery.

Adding an effect means adding one module to this package that defines ``EFFECT``, an
instance of :class:`steerid.effects.base.Effect`; tests/test_diagnose.py (test_registry_contract)
checks the interface for every member.
"""

from __future__ import annotations

import importlib
import pkgutil

from .base import INERTIA_SHARE, TC_SCALE, Context, Effect, scale_key

_REGISTRY: dict[str, Effect] = {}
_BEYOND: dict[str, Effect] = {}  # extensions that are not registry candidates (``discovered``)


def registry() -> dict[str, Effect]:
    """Every effect of the registry (the candidates diagnose tries) by name, in a stable order (the modules'
    names); a module whose effect is ``beyond_registry`` (a discovered term) is known to :func:`get` only."""
    if not _REGISTRY:
        for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
            if info.name == "base":
                continue
            mod = importlib.import_module(f"{__name__}.{info.name}")
            eff = getattr(mod, "EFFECT", None)
            if isinstance(eff, Effect):
                (_BEYOND if eff.beyond_registry else _REGISTRY)[eff.name] = eff
    return _REGISTRY


def known() -> dict[str, Effect]:
    """Every extension a model may carry: the registry's effects and a discovered term."""
    return {**registry(), **_BEYOND}


def get(name: str) -> Effect:
    """The effect or extension ``name`` (KeyError naming the known ones)."""
    reg = known()
    if name not in reg:
        raise KeyError(f"unknown effect {name!r}; known: {', '.join(reg)}")
    return reg[name]


def load_terms(names) -> tuple[str, ...]:
    """The load terms (J, b, Tc) left free beside the effects ``names``: b and Tc unless one of them takes that
    friction over (``replaces_b``, ``replaces_tc``).

    Examples
    --------
    >>> load_terms(["asymmetric-viscous"]), load_terms([])
    (('J', 'Tc'), ('J', 'b', 'Tc'))
    """
    effs = [get(n) for n in names]
    return tuple(
        k
        for k, taken in (("J", False), ("b", any(e.replaces_b for e in effs)), ("Tc", any(e.replaces_tc for e in effs)))
        if not taken
    )


__all__ = ["Context", "Effect", "INERTIA_SHARE", "TC_SCALE", "registry", "known", "get", "load_terms", "scale_key"]
