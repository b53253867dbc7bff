"""Two effects at once (friction and the chain; tests/test_two_effects_position.py the rest),
end to end from the files (fit-motor -> fit-load -> diagnose) on whole sets from the
independent reference plant (tests/reference_sets.py): both named, in the extended model, with their parameters
within the scorecard's 25 %, and no third effect named. Each pair acts where it physically acts (the drive's
effects in the bare-motor logs too).

A constant load with a centring spring is not among them: -k (theta - c) - L is a spring centred at c - L/k,
the same model, and diagnose rightly names the spring alone (its centre moved by L/k).
"""

import pytest

from pipeline import judge, run_pipeline, text

PAIRS = [
    ("asymmetric-friction", "asymmetric-viscous", 1),     # friction per direction in both its parts (EMPS's kind)
    ("stribeck", "asymmetric-viscous", 1),
    ("inductance", "asymmetric-friction", 1),
    ("backlash", "constant-load", 1),
]


@pytest.mark.slow
@pytest.mark.parametrize("effect,also,seed", PAIRS, ids=[f"{a}+{b}-{s}" for a, b, s in PAIRS])
def test_two_effects_are_both_named(tmp_path, effect, also, seed):
    res = run_pipeline(tmp_path, effect, seed, also=also)
    verdict = judge(res)
    assert all(ok for ok, _ in verdict.values()), text(res, verdict)
    d = res["diagnose"]["diagnosis"]
    named = set(d["effects"]) | {e["name"] for e in res["fit-load"]["extensions"]}
    assert len(named) >= 2, d["verdict"]
