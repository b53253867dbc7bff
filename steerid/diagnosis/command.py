"""``steerid diagnose`` declared: what the model gets wrong, its cause, the extended model and the gain."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepInput, StepOption, StepSpec, file_option, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="diagnose",
    output="diagnosis.yaml",
    help="What the model gets wrong, its physical cause and the gain.",
    needs="loaded",
    kinds=kinds_of("loaded"),
    follows=("fit-load",),
    inputs=(StepInput("model", ("fit-load",), no_answer=True),),
    figures=(("", "diagnose-candidates.png"),),
    columns=(
        ("cause", "diagnosis.cause", "s"),
        ("improvement %", "diagnosis.gain.improvement_pct", ".1f"),
        ("adequate", "diagnosis.adequate", "s"),
        ("explained", "diagnosis.explained", "s"),
        ("floors left", "diagnosis.remaining.floors", ".3g"),
    ),
    options=(
        StepOption(
            "holdout",
            "--holdout",
            "ids",
            (),
            "Comma-separated experiment ids to hold out (default: folds of experiments).",
        ),
        StepOption(
            "max_effects", "--max-effects", "int", 2, "Effects to look for, one after the other.", low=1, high=4
        ),
        StepOption(
            "scheduler",
            "--scheduler",
            "str",
            None,
            "Address of a Dask distributed scheduler (tcp://host:8786): the candidate fits run on its workers "
            "(pip install 'steerid[dask]'; steerid on every worker).",
            batch=False,
        ),
    ),
    reads=(
        set_argument(),
        file_option("model", "--model", "model.yaml from fit-load (or a diagnosis.yaml)."),
    ),
    out_help="Where to write the diagnosis.",
    description=(
        "Show what the model gets wrong on SET, name the physical cause, extend the model, measure the gain.\n"
        "\n"
        "Simulates every loaded experiment, analyses the residuals (whiteness, correlation with\n"
        "the input, structure by input level, direction, reversals, low speed, position, time\n"
        "since a step), fits every effect of the registry with the load terms, and compares them\n"
        "on experiments the fit did not see and by BIC. Writes diagnosis.yaml with the cause (or\n"
        "'none' when the model is adequate), its parameters, the held-out error before and after,\n"
        "every candidate's score and the extended model.\n"
        "\n"
        "Example:  steerid diagnose recordings/example --model model.yaml -o diagnosis.yaml --report figures/"
    ),
)


def diagnose_result(
    rs,
    model,
    holdout: tuple[str, ...] = (),
    max_effects: int = SPEC.default("max_effects"),
    progress=None,
    scheduler=None,
    model_name: str = "<model>",
    motor_std: dict | None = None,
) -> Result:
    """diagnose the model ``model`` on the set ``rs``: the :class:`~steerid.diagnosis.result.Diagnosis`,
    diagnosis.yaml's document, the figures; exit code 1 unless the final model is adequate."""
    from .document import diagnosis_doc
    from .run import diagnose

    diagnose_report = lazy("steerid.diagnosis.figures", "diagnose_report")
    res = diagnose(
        rs,
        model,
        holdout=tuple(holdout),
        max_effects=int(max_effects),
        progress=progress,
        scheduler=scheduler,
        motor_std=motor_std,
    )
    return SPEC.result(
        res,
        diagnosis_doc(res, rs),
        (res.verdict(),),
        (),
        f"steerid {__version__} diagnose {rs.manifest} --model {model_name}",
        lambda f: diagnose_report(res, f, rs.rig.linear),
        0 if res.adequate else 1,
    )
