"""``steerid compare`` declared: a model's free run on a set (MATLAB ``compare``), nothing refitted."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepInput, StepOption, StepSpec, kinds_of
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
