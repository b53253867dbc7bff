"""`make reference`: rewrite tests/reference_outputs from the shipped sets and record the environment.

The stored outputs are what the commands wrote on one machine; the tests compare against them per key
with tolerances (tests/support/tolerance.py), so a machine whose rounding differs passes. Rewrite them only
for a deliberate change of an answer, and say why in the commit. ENVIRONMENT.md records the machine,
the libraries and the BLAS kernel they were written with.

    python tests/regenerate_reference.py [OUT_DIR]      (default: tests/reference_outputs)
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REF = "tests/reference_outputs"


# (set, step, output under OUT): each step reads what the steps before it on the same set wrote, as its
# declaration's inputs say (steerid.steps.chained_inputs), and writes OUT/<set>-<output>
CHAINS = [
    ("example", ("fit-motor", "fit-load", "diagnose", "tune-pid")),
    ("bench-example", ("calibrate-bench",)),
    ("emps", ("fit-load", "diagnose")),
]
STORED = {"fit-motor": "motor.yaml", "fit-load": "model.yaml", "diagnose": "diagnosis.yaml", "tune-pid": "pid.yaml"}


def commands(out: str) -> list[list[str]]:
    """The command lines, built from the steps' declarations (steerid.steps.command_line)."""
    from steerid.steps import chained_inputs, command_line

    lines = []
    for name, chain in CHAINS:
        written: dict[str, Path] = {}
        for step in chain:
            target = Path(out) / f"{name}-{STORED.get(step, 'bench.yaml')}"
            given = {"set_path": f"recordings/{name}"} if step != "tune-pid" else {"baseline": f"recordings/{name}"}
            lines.append(command_line(step, target, quiet=False, **chained_inputs(step, written), **given))
            written[step] = target
    return lines


def environment() -> str:
    import numpy
    import scipy
    import numba

    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    blas = []
    try:
        from threadpoolctl import threadpool_info

        blas = [
            f"{i.get('internal_api')} {i.get('version')} ({i.get('architecture')}, {i.get('num_threads')} threads)"
            for i in threadpool_info()
            if i.get("user_api") == "blas"
        ]
    except ImportError:
        pass
    env = {k: os.environ[k] for k in ("OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "NUMBA_CPU_NAME") if k in os.environ}
    lines = [
        "# The environment tests/reference_outputs were written in",
        "",
        f"- CPU: {cpu} ({platform.machine()}, {os.cpu_count()} cores)",
        f"- Python {platform.python_version()}, numpy {numpy.__version__}, scipy {scipy.__version__}, "
        f"numba {numba.__version__}",
        f"- BLAS: {'; '.join(blas) or 'unknown'}",
        f"- environment: {env or 'no BLAS or numba variables set'}",
        "",
    ]
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    out = argv[0] if argv else REF
    (ROOT / out).mkdir(parents=True, exist_ok=True)
    for args in commands(out):
        print("steerid " + " ".join(args), flush=True)
        p = subprocess.run([sys.executable, "-m", "steerid", *args, "-q"], cwd=ROOT)
        if p.returncode not in (0, 1):
            return p.returncode
    (ROOT / out / "ENVIRONMENT.md").write_text(environment(), encoding="utf-8")
    print(f"wrote {out}/ and {out}/ENVIRONMENT.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
