"""``steerid fit-motor`` declared: the motor constants from the bare-motor experiments."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepSpec, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="fit-motor",
    output="motor.yaml",
    help="The motor constants K, kg, kt, b, Tcf, tau, Jm from bare-motor tests.",
    needs="motor",
    kinds=kinds_of("motor"),
    answer_keys=tuple(f"motor.{k}" for k in ("K", "kg", "kt", "b", "Tcf", "tau", "Jm", "R")),
    figures=(
        ("motor.K", "speed-vs-voltage.png"),
        ("motor.kg", "generator.png"),
        ("motor.kt", "torque-arm.png"),
        ("motor.Tcf", "breakaway.png"),
        ("motor.tau", "motor-step.png"),
        ("motor.Jm", "motor-step.png"),
        ("motor.b", "speed-vs-voltage.png"),
        ("", "speed-vs-voltage.png"),
    ),
    columns=(
        ("K", "motor.K", ".4g"),
        ("kt", "motor.kt", ".4g"),
        ("tau (s)", "motor.tau", ".4g"),
        ("Jm", "motor.Jm", ".4g"),
        ("Tcf", "motor.Tcf", ".4g"),
    ),
    reads=(set_argument(),),
    out_help="Where to write the motor constants.",
    description=(
        "Derive the motor constants K, kg, kt, b, Tcf, tau, Jm (and R) from bare-motor experiments.\n"
        "\n"
        "Reads speed-vs-voltage, generator, torque-arm, breakaway, motor-step and no-load-current\n"
        "experiments (the last measures b directly);\n"
        "writes motor.yaml with each constant's value, unit and standard error, plus the\n"
        "consistency checks. A drive current limit seen in the voltage steps is detected and\n"
        "modelled.\n"
        "\n"
        "Example:  steerid fit-motor recordings/example -o motor.yaml --report figures/"
    ),
)


def fit_motor_result(rs) -> Result:
    """fit-motor on the set ``rs``: :class:`~steerid.motor.fit.MotorFit`, motor.yaml's document, the figures."""
    from .document import motor_yaml
    from .fit import fit_motor

    motor_report = lazy("steerid.motor.figures", "motor_report")
    res = fit_motor(rs)
    return SPEC.result(
        res,
        motor_yaml(res, rs),
        (res.summary(),),
        res.warnings,
        f"steerid {__version__} fit-motor {rs.manifest}",
        lambda f: motor_report(res, rs, f),
    )
