"""tune-pid: PID gains for the position loop under robustness constraints.

- :mod:`.scenario`: the moves (the recorded loop's own with ``--baseline``) and a run of them;
- :mod:`.linear`: the loop linearised as the rig runs it: margins, Ms, stability;
- :mod:`.design`: the SIMC reference design;
- :mod:`.search`: the constrained Nelder-Mead search, the front door :func:`.search.tune`;
- :mod:`.document` and :mod:`.figures`: tune.yaml, pid.yaml and the report.
"""
