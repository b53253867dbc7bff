"""``steerid simulate`` declared: a recording set simulated from a model and a plan."""

from __future__ import annotations

from ..result import StepSpec, file_option

SPEC = StepSpec(
    name="simulate",
    output="simulated",
    help="A recording set (steerid/1) simulated from a model "
    "and a plan (the base model, its effects, the bench model).",
    batch=False,
    reads=(
        file_option(
            "model",
            "--model",
            "Model file (model.yaml schema; motor.yaml works too); not needed for a plan of bench kinds only.",
            required=False,
        ),
        file_option(
            "plan",
            "--plan",
            "Plan: experiments, voltages, durations, rates, noise, seed; a bench block for the bench kinds.",
        ),
    ),
    out_help="Folder to write the recording set into (replaced).",
    out_option="required",
    description=(
        "Write a recording set (format steerid/1) simulated from a model and a plan.\n"
        "\n"
        "The simulation is the exact stick-slip base model plus any of the twelve effects the model\n"
        "lists under extensions (docs/model.md); encoder counts are quantised and voltages and currents carry noise\n"
        "drawn\n"
        "from the plan's seed, so the same inputs give the same files. Bench kinds (ratio-, guidance- and\n"
        "feedback-sweep) run on the test-bench model of the plan's bench block (docs/calibrate-bench.md).\n"
        "\n"
        "Example:  steerid simulate --model configs/example-model.yaml --plan configs/example-plan.yaml --out sim"
    ),
)


def simulate_plan_set(model, plan: dict, plan_name: str):
    """The plan's experiments simulated on ``model`` (None for bench kinds only): a SimSet to write."""
    from .plan import simulate_plan

    return simulate_plan(model, plan, plan_name)
