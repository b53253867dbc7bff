"""Two effects at once, one of them a torque by angle or a delay (tests/test_two_effects.py the
rest; the check is tests/support/pipeline.py check_two_effects).

A constant load with a centring spring is not among them: -k (theta - c) - L is a spring centred at c - L/k,
the same model, and diagnose rightly names the spring alone (its centre moved by L/k).
"""

import pytest

from support.pipeline import check_two_effects

PAIRS = [
    ("gravity", "asymmetric-viscous", 2),
    ("gravity", "constant-load", 4),  # named by the pair search: neither alone qualifies
    ("dead-time", "centering-spring", 1),
]


@pytest.mark.slow
@pytest.mark.parametrize("effect,also,seed", PAIRS, ids=[f"{a}+{b}-{s}" for a, b, s in PAIRS])
@pytest.mark.scorecard
def test_two_effects_are_both_named(tmp_path, effect, also, seed):
    check_two_effects(tmp_path, effect, also, seed)
