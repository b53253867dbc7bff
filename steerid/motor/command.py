"""``steerid fit-motor`` declared: the motor constants from the bare-motor experiments."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepSpec, kinds_of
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
