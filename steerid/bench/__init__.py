"""Steering test-bench calibration (issue 6, in progress): the criteria of bench-calibration.md."""
