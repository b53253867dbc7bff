"""``steerid fit-load`` declared: the steering column's load from the loaded experiments."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepInput, StepOption, StepSpec, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="fit-load",
    output="model.yaml",
    help="The loaded model (inertia, viscous and Coulomb friction) from loaded logs.",
    needs="loaded",
    kinds=kinds_of("loaded"),
    follows=("fit-motor",),
    inputs=(StepInput("motor", ("fit-motor",), needed_by=("open-loop-step", "loaded-breakaway", "closed-loop")),),
    answer_keys=("load.J", "load.b", "load.Tc"),
    figures=(("", "load-summary.png"),),
    columns=(
        ("J", "load.J", ".4g"),
        ("b", "load.b", ".4g"),
        ("Tc", "load.Tc", ".4g"),
        ("held-out fit %", "fit.holdout.median_fit_pct", ".2f"),
        ("free-run fit %", "fit.free_run.median_fit_pct", ".2f"),
        ("adequate", "fit.adequacy.adequate", "s"),
    ),
    options=(
        StepOption(
            "motor",
            "--motor",
            "path",
            None,
            "motor.yaml from fit-motor (needed for voltage-driven experiments, not for effort-log).",
        ),
        StepOption(
            "holdout",
            "--holdout",
            "ids",
            (),
            "Comma-separated experiment ids to leave out of the fit and only predict.",
        ),
    ),
    reads=(set_argument(),),
    out_help="Where to write the model.",
    description=(
        "Fit the steering-column load J, b, Tc to the loaded experiments of SET.\n"
        "\n"
        "Voltage-driven open-loop-step experiments are simulated with the motor constants of\n"
        "--motor held fixed; effort-log experiments of a current-controlled drive need no motor\n"
        "file. The simulated position is fitted to the encoder by bounded least squares from an\n"
        "inverse-dynamics (IDIM-LS) start; long closed-loop logs are cut into windows that each\n"
        "start from the logged state (multiple shooting). Writes model.yaml with standard errors,\n"
        "correlations, fit % per experiment (as MATLAB compare) and the hold-out errors.\n"
        "\n"
        "Example:  steerid fit-load recordings/example --motor motor.yaml -o model.yaml --report figures/"
    ),
)


def fit_load_result(
    rs, motor=None, motor_std: dict | None = None, holdout: tuple[str, ...] = (), motor_name: str = ""
) -> Result:
    """fit-load on the set ``rs`` with the motor model ``motor`` (None for effort logs): the
    :class:`~steerid.load.fit.LoadFit`, model.yaml's document, the figures."""
    from .document import load_yaml_doc
    from .fit import fit_load

    load_report = lazy("steerid.load.figures", "load_report")
    res = fit_load(rs, motor, motor_std, holdout=tuple(holdout))
    head = f"steerid {__version__} fit-load {rs.manifest}" + (f" --motor {motor_name}" if motor_name else "")
    return SPEC.result(
        res,
        load_yaml_doc(res, rs, motor_std),
        (res.summary(),),
        res.warnings,
        head,
        lambda f: load_report(res, f, rs.rig.linear),
        1 if res.no_answer else 0,
    )
