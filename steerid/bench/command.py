"""``steerid calibrate-bench`` declared: the test bench's compensation settings from its sweeps."""

from __future__ import annotations

from ..lazy import lazy
from ..result import Result, StepOption, StepSpec, kinds_of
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
