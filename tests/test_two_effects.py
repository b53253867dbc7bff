"""Two effects at once: friction and the chain (tests/test_two_effects_position.py the rest;
the check is tests/support/pipeline.py check_two_effects).

A constant load with a centring spring is not among them: -k (theta - c) - L is a spring centred at c - L/k,
the same model, and diagnose rightly names the spring alone (its centre moved by L/k).
"""

import pytest

from support.pipeline import check_two_effects

PAIRS = [
    ("asymmetric-friction", "asymmetric-viscous", 1),  # friction per direction in both its parts (EMPS's kind)
    ("stribeck", "asymmetric-viscous", 1),
    ("inductance", "asymmetric-friction", 1),
    ("backlash", "constant-load", 1),
]


@pytest.mark.slow
@pytest.mark.parametrize("effect,also,seed", PAIRS, ids=[f"{a}+{b}-{s}" for a, b, s in PAIRS])
@pytest.mark.scorecard
def test_two_effects_are_both_named(tmp_path, effect, also, seed):
    check_two_effects(tmp_path, effect, also, seed)
