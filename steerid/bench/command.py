"""``steerid calibrate-bench`` declared: the test bench's compensation settings from its sweeps."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepOption, StepSpec, kinds_of, set_argument
from ..version import __version__

SPEC = StepSpec(
    name="calibrate-bench",
    output="bench.yaml",
    help="The HIL bench's transfer functions, inertia and delay compensation, peak-value control.",
    needs="bench",
    kinds=kinds_of("bench"),
    answer_keys=("inertia_compensation.mass_kg", "delay_compensation.delay_ms"),
    figures=(
        ("delay", "bench-delay-compensation.png"),
        ("inertia", "bench-inertia-compensation.png"),
        ("ratio", "bench-ratio.png"),
        ("", "bench-optimum.png"),
    ),
    columns=(
        ("IC mass (kg)", "inertia_compensation.mass_kg", ".1f"),
        ("DC delay (ms)", "delay_compensation.delay_ms", ".2f"),
        ("method", "inertia_compensation.method", "s"),
    ),
    options=(
        StepOption(
            "pvc_threshold",
            "--pvc-threshold",
            "float",
            0.05,
            "Peak detector threshold of peak value control, as a fraction of a feedback sweep's amplitude.",
            low=0.001,
            high=0.9,
        ),
    ),
    reads=(set_argument(),),
    out_help="Where to write the calibration.",
    description=(
        "Calibrate a steering HiL test bench from its sweeps (Haas et al. 2023, docs/calibrate-bench.md).\n"
        "\n"
        "Ratio table from a ratio-sweep; G_FF and G_FB (the FFT bins of docs/calibrate-bench.md and H1 with\n"
        "coherence)\n"
        "with the stiffness deviation and phase delay of every sweep; the inertia-compensation mass\n"
        "and delay-compensation time between the grid points of sweeps run at several settings and,\n"
        "from one uncompensated sweep, by fitting a bench model (moving mass, force loop, delay);\n"
        "the frequency-dependent delay table; peak value control simulated on the fitted bench for\n"
        "every feedback sweep. Writes bench.yaml.\n"
        "\n"
        "Example:  steerid calibrate-bench recordings/bench-example -o bench.yaml --report figures/"
    ),
)


def calibrate_bench_result(rs, pvc_threshold: float = SPEC.default("pvc_threshold")) -> Result:
    """calibrate-bench on the set ``rs``: the :class:`~steerid.bench.calibrate.BenchResult`, bench.yaml's
    document, the figures."""
    from .calibrate import calibrate
    from .document import bench_doc, bench_lines

    bench_report = lazy("steerid.bench.figures", "bench_report")
    res = calibrate(rs, pvc_threshold=pvc_threshold)
    return SPEC.result(
        res,
        bench_doc(res),
        bench_lines(res),
        res.notes,
        f"steerid {__version__} calibrate-bench {rs.manifest}",
        lambda f: bench_report(res, f),
    )
