"""``steerid next-experiment`` declared: which experiments to record next, with the gain predicted."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepInput, StepOption, StepSpec, file_option, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="next-experiment",
    output="next-plan.yaml",
    help="The experiments to record next within a time budget, with the standard errors they bring.",
    needs="loaded",
    kinds=kinds_of("loaded") + kinds_of("motor"),
    follows=("diagnose", "fit-load", "fit-motor"),
    inputs=(StepInput("model", ("diagnose", "fit-load")),),
    figures=(("", "next-experiment.png"),),
    columns=(("worst rel. std after", "prediction.criterion_after", ".3g"),),
    options=(
        StepOption(
            "budget_s", "--budget-s", "float", 120.0, "Rig time for the new experiments, seconds.", positive=True
        ),
    ),
    batch=False,
    reads=(
        set_argument(),
        file_option(
            "model",
            "--model",
            "The fitted model: model.yaml (fit-load) or diagnosis.yaml (its effects held at their values).",
        ),
    ),
    out_help="Where to write the plan (simulate's plan format, with its predictions).",
    description=(
        "Propose the experiments to record next, with the standard errors they are predicted to bring.\n"
        "\n"
        "From the model's sensitivities (the information of the output-error fit fit-load solves, with\n"
        "the residual the model leaves on the set), open-loop steps within the drive's limit and the\n"
        "travel the set covered are chosen greedily to lower the worst relative standard error of the\n"
        "load's J, b and Tc within the budget. The plan runs as it is in `steerid simulate` or on the rig.\n"
        "\n"
        "Example:  steerid next-experiment recordings/example --model model.yaml --budget-s 60 -o next-plan.yaml"
    ),
)


def next_experiment_result(
    rs, model, budget_s: float = SPEC.default("budget_s"), competing=None, model_name: str = "<model>", planned=()
) -> Result:
    """The plan for ``model`` (a motor file: the motor constants'; else the load's) on ``rs`` within
    ``budget_s``; ``competing`` is a diagnosis's cause and ties (model discrimination), ``planned`` the effects
    it found (their parameters planned with the load's)."""
    head = f"steerid {__version__} next-experiment {rs.manifest} --model {model_name} --budget-s {budget_s:g}"
    if model.load is None and model.motor is not None:
        from .document import motor_plan_doc, motor_plan_lines
        from .motor import motor_plan

        motor_report = lazy("steerid.nextexp.figures", "motor_plan_report")
        mp = motor_plan(rs, budget_s)
        return SPEC.result(
            mp, motor_plan_doc(mp, rs.name), motor_plan_lines(mp), mp.notes, head, lambda f: motor_report(mp, f)
        )
    from .document import plan_doc, plan_lines
    from .search import next_experiment

    plan_report = lazy("steerid.nextexp.figures", "plan_report")
    res = next_experiment(rs, model, budget_s, competing, tuple(planned))
    return SPEC.result(res, plan_doc(res, rs.name), plan_lines(res), res.notes, head, lambda f: plan_report(res, f))
