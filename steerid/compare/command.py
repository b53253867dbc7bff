"""``steerid compare`` declared: a model's free run on a set (MATLAB ``compare``), nothing refitted."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepInput, StepOption, StepSpec, file_option, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="compare",
    output="compare.yaml",
    help="A model's free run on a set's loaded experiments, nothing refitted.",
    needs="loaded",
    kinds=kinds_of("loaded"),
    follows=("diagnose", "fit-load"),
    inputs=(StepInput("model", ("diagnose", "fit-load")),),
    figures=(("", "compare-"),),
    columns=(("free-run fit %", "free_run.median_fit_pct", ".2f"),),
    options=(
        StepOption(
            "horizon_s",
            "--horizon-s",
            "float",
            None,
            "Also the k-step prediction: the model restarted from the measured state every H seconds (MATLAB compare "
            "with a prediction horizon).",
            positive=True,
        ),
    ),
    batch=False,
    reads=(
        set_argument(),
        file_option(
            "model", "--model", "The model to judge: model.yaml (fit-load) or diagnosis.yaml (its extended model)."
        ),
    ),
    out_help="Where to write compare.yaml (the free-run figures per experiment).",
    description=(
        "Run a model on a set's loaded experiments, nothing refitted, as MATLAB's compare does.\n"
        "\n"
        "Each experiment is simulated from its start with only the initial speed estimated and\n"
        "never restarted in windows: the position and speed fit % (a position that ramps over\n"
        "many revolutions is judged on speed) and, for every segment where the input is held long\n"
        "enough to settle, the steady speed the rig ran and the one the model predicts. With\n"
        "--horizon-s also the k-step prediction. The model is judged adequate or not by the one\n"
        "rule fit-load and diagnose use (docs/cli.md).\n"
        "\n"
        "Example:  steerid compare recordings/example --model model.yaml -o compare.yaml --report figures/"
    ),
)


def compare_result(
    rs, model, model_name: str = "<model>", horizon_s: float | None = None, load_std: dict | None = None
) -> Result:
    """The free run of ``model`` on ``rs`` (and its k-step prediction with ``horizon_s``): the
    :class:`~steerid.compare.run.Comparison`, compare.yaml's document, the figures."""
    from .document import compare_doc
    from .run import compare_model

    compare_report = lazy("steerid.compare.figures", "compare_report")
    res = compare_model(rs, model, horizon_s, load_std)
    how = f" --horizon-s {horizon_s:g}" if horizon_s is not None else ""
    return SPEC.result(
        res,
        compare_doc(res, rs),
        (res.summary(),),
        res.warnings,
        f"steerid {__version__} compare {rs.manifest} --model {model_name}{how}",
        lambda f: compare_report(res, f, rs.rig.linear),
    )
