"""The steering HiL test bench: its model and simulation, the criteria of Haas et al. 2023, calibration."""
