"""The scorecard of terms beyond the registry (docs/diagnose.md, "Beyond the registry"): whole sets of the
independent reference plant, end to end from the files (fit-motor -> fit-load -> diagnose, and with
``--downstream`` compare and tune-pid on the diagnosis), ten seeds of each kind, judged by the tolerances of
docs/diagnose.md. Too long for the test suite (about 25 min of one core for the
fifty sets); the suite runs one seed of each kind (tests/test_discovered.py).

    .venv/bin/python benchmarks/discovered_scorecard.py [KIND ...] [--seeds 0-9] [--out DIR] [--downstream]

Kinds: tight-spot, quadratic-drag, session-drift, position-torque, clean, disturbance (the unknown). Prints one
line a set and each kind's count; exits 1 when a kind misses its target (8 of 10 found, clean 10 of 10 none, the
disturbance never adequate).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]  # the tests' independent reference simulator

from steerid import steps  # noqa: E402
from steerid.io.writeset import write_set  # noqa: E402
from support.reference_sets import whole_set  # noqa: E402

KINDS = ("tight-spot", "quadratic-drag", "session-drift", "position-torque", "clean", "disturbance")


def judge(kind: str, truth: dict, d: dict) -> tuple[bool, str]:
    """(found, what was found) of one diagnosis against the plant's truth."""
    p, cause = d.get("parameters") or {}, d["cause"]
    if kind == "clean":
        return cause == "none" and d["adequate"], cause
    if kind == "disturbance":
        return not d["adequate"] and cause not in ("discovered", "none"), cause  # never a term for it
    if cause != "discovered":
        return False, cause
    if kind == "tight-spot":
        ok = (
            "bump1_center" in p
            and abs(p["bump1_center"] - truth["center"]) <= 0.2 * truth["width"]
            and abs(p["bump1_height"] / truth["height"] - 1) <= 0.25
        )
        return ok, f"bump {p.get('bump1_height', 0):.3g} N m at {p.get('bump1_center', 0):.3g} rad"
    if kind == "quadratic-drag":
        ok = p.get("drag_power") == 2.0 and all(
            abs(p[k] / truth["coefficient"] - 1) <= 0.25 for k in ("drag_pos", "drag_neg")
        )
        return ok, f"drag {p.get('drag_pos', 0):.3g} |w|^{p.get('drag_power', 0):g}"
    if kind == "session-drift":
        ok = "drift_rate" in p and abs(p["drift_rate"] / truth["drift_rate"] - 1) <= 0.25
        return ok, f"drift {p.get('drift_rate', 0):.3g} N m/s"
    n = sum(k.endswith("_rad") for k in p)  # position-torque: its two levels within 25 %
    if n < 2:
        return False, "no tabulated torque"
    lo, hi = p["knot1_torque"], p[f"knot{n}_torque"]
    ok = abs(lo / -truth["amplitude"] - 1) <= 0.25 and abs(hi / truth["amplitude"] - 1) <= 0.25
    return ok, f"{n} knots, levels {lo:.3g} / {hi:.3g} N m"


def run_one(kind: str, seed: int, folder: Path, downstream: bool = False) -> tuple[bool, str]:
    sim, plant = whole_set(None if kind == "clean" else kind, seed)
    shutil.rmtree(folder, ignore_errors=True)
    write_set(sim, folder / "set")
    steps.fit_motor_step(folder / "set", folder / "motor.yaml")
    steps.fit_load_step(folder / "set", folder / "motor.yaml", folder / "model.yaml")
    run = steps.diagnose_step(folder / "set", folder / "model.yaml", folder / "diagnosis.yaml")
    d = yaml.safe_load((folder / "diagnosis.yaml").read_text())["diagnosis"]
    ok, what = judge(kind, plant["truth"], d)
    floors = (d.get("remaining") or {}).get("floors")
    what = (
        f"{what}; {d['explained']} explained, exit {run.exit_code}, {floors:.3g} floors left"
        if floors is not None
        else what
    )
    if downstream:  # the diagnosis's model simulated and tuned on, as a user goes on
        cmp = steps.compare_step(folder / "set", folder / "diagnosis.yaml", folder / "compare.yaml")
        fits = [
            e["free_run"]["position_fit_pct"]
            for e in yaml.safe_load((folder / "compare.yaml").read_text())["experiments"]
        ]
        pid = steps.tune_pid_step(folder / "diagnosis.yaml", folder / "pid.yaml")
        m = yaml.safe_load((folder / "pid.yaml").read_text())["metrics"]
        ok = ok and cmp.exit_code in (0, 1) and pid.exit_code in (0, 1)  # (1: an answer short of adequate)
        what += (
            f"; compare exit {cmp.exit_code}, free runs {min(fits):.1f}-{max(fits):.1f} %; tune-pid exit "
            f"{pid.exit_code}, rise {m['rise_time_s']:.3g} s, overshoot {m['overshoot_pct']:.3g} %"
        )
    return ok, what


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("kinds", nargs="*", default=list(KINDS))
    ap.add_argument("--seeds", default="0-9")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--downstream", action="store_true", help="compare and tune-pid on each diagnosis too")
    a = ap.parse_args(argv)
    lo, _, hi = a.seeds.partition("-")
    seeds = range(int(lo), int(hi or lo) + 1)
    out = a.out or Path(tempfile.mkdtemp(prefix="steerid-scorecard-"))
    bad = []
    for kind in a.kinds:
        found = 0
        for seed in seeds:
            ok, what = run_one(kind, seed, out / f"{kind}-{seed}", a.downstream)
            found += ok
            print(f"{kind:16s} seed {seed}: {'found' if ok else 'MISSED'}  {what}", flush=True)
        need = len(seeds) if kind in ("clean", "disturbance") else 0.8 * len(seeds)
        print(f"{kind}: {found} of {len(seeds)} (target {need:g})", flush=True)
        if found < need:
            bad.append(kind)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
