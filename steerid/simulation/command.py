"""``steerid simulate`` declared: a recording set simulated from a model and a plan."""

from __future__ import annotations

from ..result import StepSpec

SPEC = StepSpec(
    name="simulate",
    output="simulated",
    help="A recording set (steerid/1) simulated from a model "
    "and a plan (the base model, its effects, the bench model).",
    batch=False,
)


def simulate_plan_set(model, plan: dict, plan_name: str):
    """The plan's experiments simulated on ``model`` (None for bench kinds only): a SimSet to write."""
    from .plan import simulate_plan

    return simulate_plan(model, plan, plan_name)
