"""steerid: models and controller settings from recorded bench tests of a steering actuator."""

__version__ = "0.1.0"
