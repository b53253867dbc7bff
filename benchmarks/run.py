"""make bench: performance figures, measured in one run on this machine (never in tests)."""

from __future__ import annotations

import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]  # the tests' independent reference simulator

from steerid.models.kernel import kernel_params, simulate_zoh  # noqa: E402

KT = KG = 0.06
R = 2.0
J, B, TC = 2.06e-3, 2.2e-3, 0.1
ILIM = 5.0


def solve_ivp_model(t, u):
    """A straightforward solve_ivp implementation of the same model (smoothed sign, clip)."""
    eps = 1e-3

    def rhs(tt, y):
        k = min(int(np.searchsorted(t, tt, side="right")) - 1, len(u) - 1)
        T = min(max(KT / R * (u[k] - KG * y[1]), -KT * ILIM), KT * ILIM)
        return [y[1], (T - B * y[1] - TC * math.tanh(y[1] / eps)) / J]

    sol = solve_ivp(
        rhs, (t[0], t[-1]), [0.0, 0.0], t_eval=t, method="LSODA", rtol=1e-6, atol=1e-9, max_step=t[1] - t[0]
    )
    return sol.y[0]


def bench_kernel():
    rng = np.random.default_rng(0)
    t = np.arange(0, 20.0, 0.005)
    u = np.repeat(rng.uniform(-20, 20, 40), len(t) // 40 + 1)[: len(t)]
    p = kernel_params(J, B, TC, KT / R, KT * KG / R, KT * ILIM)
    simulate_zoh(t[:10], u[:10], 0.0, 0.0, p)  # compile outside the timing
    reps = 50
    t0 = time.perf_counter()
    for _ in range(reps):
        simulate_zoh(t, u, 0.0, 0.0, p)
    k_rate = reps * len(t) / (time.perf_counter() - t0)
    ts = t[: len(t) // 4]
    t0 = time.perf_counter()
    solve_ivp_model(ts, u[: len(ts)])
    s_rate = len(ts) / (time.perf_counter() - t0)
    print(f"kernel:     {k_rate:12.4g} samples/s   (exact stick-slip, current limit, 200 Hz)")
    print(f"solve_ivp:  {s_rate:12.4g} samples/s   (LSODA, tanh friction, same model)")
    print(f"ratio:      {k_rate / s_rate:12.4g} x   target >= 100 x: {'met' if k_rate >= 100 * s_rate else 'MISSED'}")


# runs steerid's command line in this process and, however it ends, writes the process's peak resident memory
_PEAK = (
    "import sys, pathlib, atexit\n"
    "def peak():\n"
    "    for ln in pathlib.Path('/proc/self/status').read_text().splitlines():\n"
    "        if ln.startswith('VmHWM'): sys.stderr.write(f'PEAK_KB {ln.split()[1]}\\n')\n"
    "atexit.register(peak)\n"
    "sys.argv = ['steerid'] + sys.argv[1:]\n"
    "from steerid.cli import main\n"
    "main()\n"
)


def bench_command(name, args, target=None, memory_gb=None, timeout=None):
    """One command's wall time (start-up included) against ``target`` seconds; with ``memory_gb``, its peak
    resident memory too (VmHWM) against that many GB."""
    t0 = time.perf_counter()
    cmd = [sys.executable, "-c", _PEAK] if memory_gb is not None else [sys.executable, "-m", "steerid"]
    try:
        p = subprocess.run([*cmd, *args], capture_output=True, text=True, cwd=ROOT, timeout=timeout)
        status = "ok" if p.returncode == 0 else f"exit {p.returncode}"
        err = p.stderr
    except subprocess.TimeoutExpired:
        status, err = f"stopped after {timeout:g} s", ""
    dt = time.perf_counter() - t0
    goal = "" if target is None else f"  target < {target:g} s: {'met' if dt < target else 'MISSED'}"
    if memory_gb is not None:
        kb = [int(ln.split()[1]) for ln in err.splitlines() if ln.startswith("PEAK_KB")]
        gb = kb[-1] / 2**20 if kb else math.nan
        goal += f"; peak memory {gb:.2f} GB, target < {memory_gb:g} GB: {'met' if gb < memory_gb else 'MISSED'}"
    print(f"{name:28s} {dt:6.2f} s wall, start-up included ({status}){goal}", flush=True)


def main():
    print(f"steerid benchmarks on {sys.platform}, python {sys.version.split()[0]}")
    bench_kernel()
    out = ROOT / "bench-out"  # (its own folder: make demo claims demo-out and refuses what it did not write)
    bench_command(
        "fit-motor on the example", ["fit-motor", "recordings/example", "-o", str(out / "motor.yaml"), "-q"], target=3.0
    )
    bench_command(
        "fit-motor example + report",
        ["fit-motor", "recordings/example", "-o", str(out / "motor.yaml"), "--report", str(out / "fig"), "-q"],
    )
    bench_command(
        "fit-load on the example",
        ["fit-load", "recordings/example", "--motor", str(out / "motor.yaml"), "-o", str(out / "model.yaml"), "-q"],
        target=3.0,
    )
    bench_command(
        "fit-load example + report",
        [
            "fit-load",
            "recordings/example",
            "--motor",
            str(out / "motor.yaml"),
            "-o",
            str(out / "model.yaml"),
            "--report",
            str(out / "fig"),
            "-q",
        ],
    )
    bench_command(
        "fit-load on EMPS (real)",
        ["fit-load", "recordings/emps", "--holdout", "validation-pulses", "-o", str(out / "emps-model.yaml"), "-q"],
    )
    bench_command(
        "diagnose on the example",
        ["diagnose", "recordings/example", "--model", str(out / "model.yaml"), "-o", str(out / "diagnosis.yaml"), "-q"],
        target=60.0,
    )
    bench_command(
        "diagnose on EMPS (real)",
        [
            "diagnose",
            "recordings/emps",
            "--model",
            str(out / "emps-model.yaml"),
            "-o",
            str(out / "emps-diagnosis.yaml"),
            "-q",
        ],
        target=15.0,
    )
    logs = effort_logs(out / "effort-logs", 12)
    bench_command(
        "fit-load, 12 effort logs x 10k",
        ["fit-load", str(logs), "-o", str(out / "effort-model.yaml"), "-q"],
        target=3.0,
        memory_gb=4.0,
    )
    bench_command(
        "diagnose, 12 effort logs x 10k",
        [
            "diagnose",
            str(logs),
            "--model",
            str(out / "effort-model.yaml"),
            "-o",
            str(out / "effort-diagnosis.yaml"),
            "-q",
        ],
        target=12.0,
        memory_gb=4.0,
    )
    # ten times the data (1.2 million samples): time and peak memory should grow no worse than linearly
    big = effort_logs(out / "effort-logs-120", 120)
    bench_command(
        "fit-load, 120 effort logs",
        ["fit-load", str(big), "-o", str(out / "effort-120-model.yaml"), "-q"],
        target=30.0,
        memory_gb=4.0,
        timeout=900,
    )
    bench_command(
        "diagnose, 120 effort logs",
        [
            "diagnose",
            str(big),
            "--model",
            str(out / "effort-120-model.yaml"),
            "-o",
            str(out / "effort-120-diagnosis.yaml"),
            "-q",
        ],
        target=120.0,
        memory_gb=4.0,
        timeout=900,
    )
    bench_command(
        "tune-pid on the example",
        [
            "tune-pid",
            "--model",
            str(out / "model.yaml"),
            "--baseline",
            "recordings/example",
            "-o",
            str(out / "pid.yaml"),
            "-q",
        ],
        target=2.0,
    )
    bench_command(
        "next-experiment on the example",
        [
            "next-experiment",
            "recordings/example",
            "--model",
            str(out / "model.yaml"),
            "-o",
            str(out / "next-plan.yaml"),
            "-q",
        ],
        target=30.0,
    )
    bench_command(
        "simulate the example",
        [
            "simulate",
            "--model",
            "configs/example-model.yaml",
            "--plan",
            "configs/example-plan.yaml",
            "--out",
            str(out / "example"),
            "-q",
        ],
    )
    bench_command(
        "calibrate-bench on the example",
        ["calibrate-bench", "recordings/bench-example", "-o", str(out / "bench.yaml"), "-q"],
    )
    ten = ten_sweeps(out / "ten-sweeps")
    bench_command(
        "calibrate-bench, 10 x 50 s 1 kHz",
        ["calibrate-bench", str(ten), "-o", str(out / "ten.yaml"), "-q"],
        target=30.0,
    )
    bench_command(
        "  the same + report",
        ["calibrate-bench", str(ten), "-o", str(out / "ten.yaml"), "--report", str(out / "ten-fig"), "-q"],
    )
    fleet = twelve_sets(out / "fleet")
    for w in (1, 2):
        bench_command(
            f"batch, 12 example sets, {w} worker{'s' if w > 1 else ''}",
            ["batch", str(fleet), "-o", str(out / f"fleet-out-{w}"), "--workers", str(w), "--force", "-q"],
        )
    bench_command("batch rerun, nothing changed", ["batch", str(fleet), "-o", str(out / "fleet-out-2"), "-q"])
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import big_inputs  # a 10-million-row experiment, CSV and Parquet: time and peak memory

    for line in big_inputs.main():
        print(line, flush=True)


def effort_logs(folder: Path, n: int) -> Path:
    """``n`` effort logs of 10,000 samples (1 kHz, 10 s): torque steps at operating points in both
    directions on a motor with friction per direction (the second measured rig), from the independent
    reference simulator of the tests. The first twelve are the same whatever ``n``."""
    from support.effort_logs import effort_logs as logs

    return logs(folder, n, seed=12, steps=5, step_s=2.0)


def twelve_sets(folder: Path) -> Path:
    """Twelve copies of the example set (each one runs fit-motor, fit-load, diagnose, tune-pid)."""
    import shutil

    for i in range(12):
        dst = folder / f"rig-{i + 1:02d}"
        if not dst.exists():
            shutil.copytree(ROOT / "recordings" / "example", dst)
    return folder


def ten_sweeps(folder: Path) -> Path:
    """Ten 50 s guidance and feedback sweeps logged at 1 kHz (the performance case)."""
    import yaml

    sweep = {"duration_s": 50.0, "rate_hz": 1000.0, "virtual_stiffness_N_per_mm": 400}
    exps = [
        {"kind": "guidance-sweep", "id": f"ic-{mc}", "compensation": {"inertia_mass_kg": mc, "delay_ms": 0}, **sweep}
        for mc in (0, 160, 185, 210, 235)
    ]
    exps += [
        {"kind": "guidance-sweep", "id": f"dc-{td}", "compensation": {"inertia_mass_kg": 210, "delay_ms": td}, **sweep}
        for td in (5.0, 6.5, 8.0, 9.5)
    ]
    exps += [
        {
            "kind": "feedback-sweep",
            "id": "feedback",
            "amplitude_N": 500,
            "offset_N": 100,
            "duration_s": 50.0,
            "rate_hz": 1000.0,
        }
    ]
    plan = yaml.safe_load((ROOT / "configs" / "bench-plan.yaml").read_text())
    plan["experiments"] = exps
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "plan.yaml").write_text(yaml.safe_dump(plan))
    subprocess.run(
        [
            sys.executable,
            "-m",
            "steerid",
            "simulate",
            "--plan",
            str(folder / "plan.yaml"),
            "--out",
            str(folder / "set"),
            "-q",
        ],
        check=True,
        cwd=ROOT,
    )
    return folder / "set"


if __name__ == "__main__":
    main()
