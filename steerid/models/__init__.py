"""Model parameter dataclasses and the simulation kernels."""
