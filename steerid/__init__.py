"""steerid: models and controller settings from recorded bench tests of a steering actuator.

The pipeline as Python functions (the same code the commands run; docs/api.md):

>>> import steerid
>>> sorted(steerid.__all__)[:4]
['Result', '__version__', 'calibrate_bench', 'diagnose']
"""

from .api import (Result, calibrate_bench, diagnose, fit_load, fit_motor, load_model, read_set, recording_set,
                  simulate, tune_pid)
from .version import __version__

__all__ = ["__version__", "Result", "read_set", "recording_set", "load_model", "fit_motor", "fit_load", "diagnose",
           "tune_pid", "calibrate_bench", "simulate"]
