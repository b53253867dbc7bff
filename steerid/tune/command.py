"""``steerid tune-pid`` declared: PID gains under the robustness constraints (the search: :mod:`.run`)."""

from __future__ import annotations

from ..result import StepInput, StepOption, StepSpec, file_option, kinds_of

SPEC = StepSpec(
    name="tune-pid",
    output="pid.yaml",
    help="PID gains by Nelder-Mead on J = sum(Q e^2 + R u^2) under the voltage limit and robustness constraints.",
    needs="loaded",
    kinds=("closed-loop",) + kinds_of("loaded"),
    follows=("diagnose", "fit-load"),
    inputs=(StepInput("model", ("diagnose", "fit-load")),),
    answer_keys=("pid.kp", "pid.ki", "pid.kd"),
    figures=(("margins", "tune-loop.png"), ("", "tune-scenario.png")),
    columns=(
        ("kp", "pid.kp", ".4g"),
        ("ki", "pid.ki", ".4g"),
        ("kd", "pid.kd", ".4g"),
        ("rise (s)", "metrics.rise_time_s", ".3g"),
        ("overshoot %", "metrics.overshoot_pct", ".3g"),
        ("phase margin (deg)", "margins.phase_margin_deg", ".3g"),
        ("Ms", "margins.peak_sensitivity", ".3g"),
        ("baseline rise (s)", "baseline.rise_time_s", ".3g"),
    ),
    options=(
        StepOption(
            "config",
            "--config",
            "path",
            None,
            "tune.yaml: scenario, controller rate and profile, weights Q and R (or auto), initial gains, "
            "voltage limit.",
        ),
        StepOption(
            "baseline",
            "--baseline",
            "path",
            None,
            "Recording set whose closed-loop experiment holds the original controller.",
            batch=False,
        ),
    ),
    reads=(file_option("model", "--model", "model.yaml from fit-load, or diagnosis.yaml (extended model)."),),
    out_help="Where to write the gains and metrics.",
    description=(
        "Tune the position loop's PID gains on the model by Nelder-Mead (fminsearch's rules).\n"
        "\n"
        "Minimises J = sum (Q e^2 + R u^2) dt over a step scenario in both directions, the\n"
        "voltage clamped at the limit; with R: auto (the default) the effort weight is the\n"
        "smallest for which the tuned loop never asks for more than the limit. Reports stepinfo\n"
        "metrics, the original controller's beside them (--baseline), the worst case on plants\n"
        "with inertia and friction +-20 %, and the linearised gain and phase margins.\n"
        "\n"
        "Example:  steerid tune-pid --model diagnosis.yaml --baseline recordings/example -o pid.yaml --report figures/"
    ),
)
