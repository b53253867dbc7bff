"""steerid: models and controller settings from recorded bench tests of a steering actuator.

The pipeline as Python functions (the same code the commands run; docs/api.md), loaded on first
use so that the command line starts fast:

>>> import steerid
>>> steerid.fit_motor.__module__, sorted(steerid.__all__)[:3]
('steerid.api', ['Result', '__version__', 'calibrate_bench'])
"""

from . import errors, jitcache  # noqa: F401  (steerid.errors.SteeridWarning, to filter, after `import steerid`)
from .version import __version__

jitcache.check()  # numba's caches of kernels whose sources changed are dropped (see jitcache)

__all__ = [
    "__version__",
    "Result",
    "read_set",
    "recording_set",
    "load_model",
    "fit_motor",
    "fit_load",
    "diagnose",
    "tune_pid",
    "calibrate_bench",
    "simulate",
    "compare",
    "to_control",
    "next_experiment",
    "import_set",
]


def __getattr__(name: str):
    if name in __all__:
        import importlib
        from . import api

        # the subpackage steerid.compare would bind its module to the name compare once imported (the compare
        # step imports it): import it first, then bind the functions, which nothing rebinds later
        importlib.import_module(".compare", __name__)
        g = globals()
        for n in __all__[1:]:
            g[n] = getattr(api, n)
        return g[name]
    raise AttributeError(f"module 'steerid' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
