"""``make demo``: every steerid command, in pipeline order, on the shipped example recordings.

Usage: python -m steerid.demo SET OUT
"""

from __future__ import annotations

import filecmp
import json
import subprocess
import sys
import time
from pathlib import Path

from .errors import SteeridError
from .io.outputs import claim_dir, mark
from .io.report import write_run_index
from .io.setdiff import set_differences
from .io.yamlio import dump, parse

EXAMPLE_MODEL = "configs/example-model.yaml"
EXAMPLE_PLAN = "configs/example-plan.yaml"
BENCH_SET = "recordings/bench-example"
BENCH_PLAN = "configs/bench-plan.yaml"
BATCH_CONFIG = "configs/batch.yaml"


def _outputs() -> dict[str, str]:
    """Each step's output file, from the one table of steps (steerid/steps.py) the CLI and batch use."""
    from .steps import STEPS

    return {name: step.output for name, step in STEPS.items()}


OUT = _outputs()


def _step(
    name: str, out: Path, written: dict, report: str | None = None, target: Path | None = None, **given
) -> tuple[int, float]:
    """Run step ``name`` as its declaration spells its command (:func:`steerid.steps.command_line`): its output
    ``target`` (default ``out/OUT[name]``), its figures in ``out/figures/report``, the files it reads from the
    steps the demo ran (``written``; a file ``given`` wins), and the rest of ``given``; ``written`` learns its
    output. A file it needs that no step wrote: not run (exit 1)."""
    from .steps import chained_inputs, command_line

    target = target if target is not None else out / OUT[name]
    figures = out / "figures" / report if report is not None else None
    try:
        args = command_line(name, target, figures, **{**chained_inputs(name, written), **given})
    except TypeError as exc:
        print(f"[{name}] not run: {exc}")
        return 1, 0.0
    rc, dt = _run(args)
    if rc == 0:
        written[name] = target
    return rc, dt


def _run(args: list[str]) -> tuple[int, float]:
    """Run one steerid command; its output is shown only when it fails."""
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "steerid", *args], capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        sys.stderr.write(p.stdout + p.stderr)
    return p.returncode, dt


def _same_tree(a: Path, b: Path) -> bool:
    cmp = filecmp.dircmp(a, b)
    if cmp.left_only or cmp.right_only or cmp.diff_files or cmp.funny_files:
        return False
    _, mismatch, errors = filecmp.cmpfiles(a, b, cmp.common_files, shallow=False)
    return not mismatch and not errors and all(_same_tree(a / d, b / d) for d in cmp.common_dirs)


def _versus(values: dict[str, str], numbers: dict[str, float], truth) -> str:
    """'k value (+x.x %)' for each key, the percentage against ``truth``'s attribute when known."""
    parts = []
    for k, text in values.items():
        ref = getattr(truth, k) if truth is not None else None
        parts.append(f"{k} {text}" + (f" ({(numbers[k] - ref) / ref * 100:+.2f} %)" if ref else ""))
    return ", ".join(parts) + ("  [vs generating model]" if truth is not None else "")


# the run's pages in pipeline order (motor -> load -> diagnosis -> next experiment -> tuning -> bench -> batch)
RUN_PAGES = [
    ("fit-motor and fit-load", "figures/index.html"),
    ("diagnose", "figures/diagnose/index.html"),
    ("diagnose without the current limit", "figures/diagnose-without-limit/index.html"),
    ("next-experiment", "figures/next/index.html"),
    ("tune-pid", "figures/tune/index.html"),
    ("calibrate-bench", "figures/bench/index.html"),
    ("batch", "batch/index.html"),
]


def _simulate(set_dir: Path, out: Path) -> int:
    """The shipped set is exactly what its documented model and plan give; failures."""
    failures = 0
    if Path(EXAMPLE_MODEL).exists() and Path(EXAMPLE_PLAN).exists():
        rc, dt = _step("simulate", out, {}, target=out / "regenerated", model=EXAMPLE_MODEL, plan=EXAMPLE_PLAN)
        same = rc == 0 and _same_tree(set_dir, out / "regenerated")
        diff = set_differences(set_dir, out / "regenerated") if rc == 0 and not same else []
        failures += rc != 0
        print(
            f"[simulate]  {dt:5.1f} s  regenerated the example from {EXAMPLE_MODEL}: "
            + (
                "byte-identical to the shipped set"
                if same
                else "the shipped set within this CPU's rounding (one count, 1e-6)"
                if rc == 0 and not diff
                else "DIFFERS from the shipped set" + (f" ({diff[0]})" if diff else "")
            )
        )
    return failures


def _fit_motor(set_dir: Path, out: Path, truth, written: dict) -> int | None:
    """fit-motor with its figures, against the truth; failures, or None where the demo cannot go on."""
    failures = 0
    rc, dt = _step("fit-motor", out, written, "", set_path=set_dir)
    failures += rc != 0
    if rc == 0:
        doc = parse((out / OUT["fit-motor"]).read_text())
        m = {k: doc["motor"][k]["value"] for k in ("K", "kg", "kt", "b", "Tcf", "tau", "Jm")}
        print(
            f"[fit-motor] {dt:5.1f} s  "
            + _versus({k: f"{v:.4g}" for k, v in m.items()}, m, truth.motor if truth else None)
        )
        lim = doc.get("drive", {}).get("current_limit")
        if lim:
            print(f"            drive current limit found: {lim['value']:.3g} A")
        failed = [c["name"] for c in doc.get("checks", []) if not c["passed"]]
        print(
            f"            checks: {len(doc['checks']) - len(failed)}/{len(doc['checks'])} passed"
            + (f" (failed: {', '.join(failed)})" if failed else "")
        )
        print(f"            figures in {out / 'figures'}/")
    else:
        print(f"[fit-motor] FAILED (exit {rc})")
        return None
    return failures


def _fit_load(set_dir: Path, out: Path, truth, written: dict) -> int | None:
    """fit-load with the motor constants just found; failures, or None where the demo cannot go on."""
    failures = 0
    rc, dt = _step("fit-load", out, written, "", set_path=set_dir)
    failures += rc != 0
    if rc == 0:
        doc = parse((out / OUT["fit-load"]).read_text())
        load = doc["load"]
        vals = {k: load[k]["value"] for k in ("J", "b", "Tc")}
        print(
            f"[fit-load]  {dt:5.1f} s  column side: "
            + _versus(
                {k: f"{v:.4g} +- {load[k]['std']:.2g}" for k, v in vals.items()}, vals, truth.load if truth else None
            )
        )
        exps = doc["fit"]["experiments"]
        fitted = [e for e in exps if e["role"] == "fit"]
        print(
            f"            fit % (MATLAB compare) on {len(fitted)} fitted experiments: "
            f"{min(e['fit_pct'] for e in fitted):.2f} .. {max(e['fit_pct'] for e in fitted):.2f}; "
            f"held out ({doc['fit']['holdout']['method']}): "
            f"median {doc['fit']['holdout'].get('median_fit_pct', float('nan')):.2f}"
        )
        for e in exps:
            if e["role"] == "validation":
                print(f"            {e['id']}: controller replayed, fit {e['fit_pct']:.2f} %")
        for b in doc.get("breakaway", []):
            print(
                f"            loaded break-away {b['id']}: Tc {b['Tc']['value']:.4g} N m "
                f"(fitted {load['Tc']['value']:.4g})"
            )
    else:
        print(f"[fit-load]  FAILED (exit {rc})")
        return None
    return failures


def _diagnose(set_dir: Path, out: Path, written: dict) -> int:
    """diagnose the fitted model; failures."""
    failures = 0
    rc, dt = _step("diagnose", out, written, "diagnose", set_path=set_dir)
    failures += rc != 0
    if rc == 0:
        diag = parse((out / OUT["diagnose"]).read_text())["diagnosis"]
        print(f"[diagnose]  {dt:5.1f} s  {diag['verdict']}")
    return failures


def _without_limit(set_dir: Path, out: Path) -> int:
    """The G-CART story: the same set with a motor file that does not know the drive's limit; failures."""
    failures = 0
    plain = parse((out / OUT["fit-motor"]).read_text())
    if plain.get("extensions"):
        plain["extensions"] = []
        (out / "motor-without-limit.yaml").write_text(dump(plain))
        mine: dict[str, Path] = {"fit-motor": out / "motor-without-limit.yaml"}
        rc1, dt1 = _step("fit-load", out, mine, target=out / "model-without-limit.yaml", set_path=set_dir)
        rc2, dt2 = _step(
            "diagnose",
            out,
            mine,
            "diagnose-without-limit",
            target=out / "diagnosis-without-limit.yaml",
            set_path=set_dir,
        )
        failures += (rc1 != 0) + (rc2 != 0)
        if rc1 == 0 and rc2 == 0:
            doc = parse((out / "diagnosis-without-limit.yaml").read_text())["diagnosis"]
            par = ", ".join(f"{k} = {v:.4g}" for k, v in doc["parameters"].items())
            print(f"[diagnose]  {dt2:5.1f} s  the same set with a motor file that does not know the drive's limit:")
            print(f"            {doc['verdict']}")
            print(f"            {doc['cause']}: {par}  (figures in {out / 'figures' / 'diagnose-without-limit'}/)")
    return failures


def _kick(doc: dict) -> str:
    """What a demand beyond the drive comes from, as pid.yaml's form says ("" within the drive)."""
    sat = doc.get("saturation", {})
    if not sat.get("saturates") or sat.get("peak_demand_V", 0.0) <= sat.get("voltage_limit_V", float("inf")):
        return ""
    src = "the derivative of each setpoint step" if doc["pid"]["derivative"] == "error" else "kp x each setpoint step"
    return f": {src}, clamped at the drive's {sat['voltage_limit_V']:g} V"


def _tune(set_dir: Path, out: Path, written: dict) -> int:
    """tune-pid on the diagnosed model, against the original controller of the closed-loop log; failures."""
    failures = 0
    rc, dt = _step("tune-pid", out, written, "tune", baseline=set_dir)
    failures += rc != 0
    if rc == 0:
        doc = parse((out / OUT["tune-pid"]).read_text())
        p, m, b = doc["pid"], doc["metrics"], doc.get("baseline", {})
        print(
            f"[tune-pid]  {dt:5.1f} s  kp {p['kp']:.3g}, ki {p['ki']:.3g}, kd {p['kd']:.3g} at {p['rate_hz']:g} Hz "
            f"(R = {doc['weights']['R']:.3g}) on the recorded moves"
        )
        mg, bm = doc["margins"], b.get("margins", {})
        print(
            f"            margins {mg['gain_margin_dB']:.3g} dB, {mg['phase_margin_deg']:.3g} deg, Ms "
            f"{mg['peak_sensitivity']:.3g} (original {bm.get('gain_margin_dB', float('nan')):.3g} dB, "
            f"{bm.get('phase_margin_deg', float('nan')):.3g} deg, Ms {bm.get('peak_sensitivity', float('nan')):.3g})"
        )
        print(
            f"            overshoot {m['overshoot_pct']:.3g} % "
            f"(original {b.get('overshoot_pct', float('nan')):.3g} %), "
            f"final error {m['steady_state_error_rad']:.3g} rad (original "
            f"{b.get('steady_state_error_rad', float('nan')):.3g} rad; "
            f"{'within' if m['within_tolerance'] else 'NOT within'} the {m['steady_state_tolerance_rad']:.2g} rad "
            f"tolerance), peak {m['peak_voltage_V']:.3g} V (demand {m['peak_demand_V']:.3g} V{_kick(doc)})"
        )
        rob = doc["robustness"]
        print(
            f"            stable on {sum(r['stable'] for r in rob)}/{len(rob)} plants, meets the constraints on "
            f"{sum(r['meets_constraints'] for r in rob)}/{len(rob)}; the model replays the original "
            f"loop with fit {b.get('model_vs_recorded', {}).get('fit_pct', float('nan')):.2f} %"
        )
        alt = doc.get("alternative")
        if alt is not None:  # the way forward where the rig's form misses its tolerance (tune-pid's summary says why)
            ap, am = alt["pid"], alt["metrics"]
            print(
                f"            best form the rig's controller can take: derivative of the {ap['derivative']}, friction "
                f"compensation {ap['friction_compensation_V']:.3g} V: final error {am['steady_state_error_rad']:.3g} "
                f"rad ({'within' if am['within_tolerance'] else 'NOT within'}), demand {am['peak_demand_V']:.3g} V, "
                f"meets the constraints on {alt['plants_meeting_constraints']} (figures/tune/tune-forms.png)"
            )
            lo = alt.get("on_longer_holds")
            if lo is not None:
                verdict = (
                    "within the tolerance on every plant" if lo["tuned_again_within_tolerance"] else "still NOT within"
                )
                print(
                    f"            on holds {lo['hold_factor']:g} x as long, tuned again: final error "
                    f"{lo['tuned_again_error_rad']:.3g} rad ({verdict})"
                )
    else:
        print(f"[tune-pid]  FAILED (exit {rc})")
    return failures


def main(argv: list[str]) -> int:
    """``make demo``: every command on the set in ``argv[0]``, outputs in ``argv[1]``; the exit status."""
    if len(argv) != 2:
        print(__doc__)
        return 2
    set_dir, out = Path(argv[0]), Path(argv[1])
    try:
        mark(claim_dir(out, [set_dir, EXAMPLE_MODEL, EXAMPLE_PLAN], option="the demo's output folder"))
    except SteeridError as exc:
        print(f"steerid demo: error: {exc}", file=sys.stderr)
        return 2
    failures = 0
    print(f"steerid demo on {set_dir} -> {out}/")
    truth = None
    if Path(EXAMPLE_MODEL).exists():
        from .io.models import read_model

        truth = read_model(EXAMPLE_MODEL)

    failures += _simulate(set_dir, out)
    written: dict[str, Path] = {}  # step -> what it wrote (the next steps' inputs, as their declarations say)
    for stage in (_fit_motor, _fit_load):
        more = stage(set_dir, out, truth, written)
        if more is None:
            return 1
        failures += more
    failures += _diagnose(set_dir, out, written) + _without_limit(set_dir, out) + _tune(set_dir, out, written)
    failures += _next(set_dir, out, written)
    failures += _bench(out)
    failures += _batch(out)
    index = write_run_index(out, RUN_PAGES)
    print(f"[index]     the run's design review, every step's page linked: {index}")
    return 1 if failures else 0


def _batch(out: Path) -> int:
    """The whole pipeline over every shipped recording set, as a CI job would run it."""
    if not Path(BATCH_CONFIG).exists():
        return 0
    rc, dt = _run(["batch", "recordings", "--config", BATCH_CONFIG, "-o", str(out / "batch"), "--force", "-q"])
    try:
        doc = json.loads((out / "batch" / "summary.json").read_text())
    except (OSError, ValueError):
        print(f"[batch]     FAILED (exit {rc}, no summary)")
        return 1
    c = doc["counts"]
    print(
        f"[batch]     {dt:5.1f} s  every set below recordings/ against {BATCH_CONFIG}: {c['pass']} passed, "
        f"{c['fail']} failed, {c['broken']} broken ({doc['engine']})"
    )
    for s in doc["sets"]:
        steps = ", ".join(f"{st['step']} {st['status']}" for st in s["result"].get("steps", []))
        ok = sum(x["passed"] for x in s["checks"])
        print(f"            {s['name']}: {s['status']} ({steps}; checks {ok}/{len(s['checks'])})")
    print(
        f"            summaries: {out / 'batch' / 'summary.md'}, summary.json, junit.xml, index.html (the design "
        "review over the sets)"
    )
    return 0 if rc == 0 else 1


def _next(set_dir: Path, out: Path, written: dict) -> int:
    """next-experiment on the fitted load (not the diagnosis its declaration prefers: the example's plan for the
    base model's J, b, Tc): the open-loop steps to record next and the std they would bring."""
    rc, dt = _step(
        "next-experiment", out, written, "next", set_path=set_dir, model=written.get("fit-load"), budget_s=60
    )
    if rc != 0:
        print(f"[next-experiment]  FAILED (exit {rc})")
        return 1
    doc = parse((out / OUT["next-experiment"]).read_text())
    pred = doc["prediction"]["parameters"]
    print(
        f"[next-exp]  {dt:5.1f} s  {len(doc['experiments'])} open-loop steps, {doc['used_s']:.3g} of "
        f"{doc['budget_s']:g} s: "
        + ", ".join(f"{k} std {v['std_now']:.3g} -> {v['std_after']:.3g}" for k, v in pred.items())
    )
    return 0


def _bench(out: Path) -> int:
    """The test-bench half: regenerate the bench example, then calibrate-bench on it."""
    bench_set = Path(BENCH_SET)
    if not bench_set.exists():
        return 0
    failures = 0
    if Path(BENCH_PLAN).exists():
        rc, dt = _step("simulate", out, {}, target=out / "bench-regenerated", plan=BENCH_PLAN)
        same = rc == 0 and _same_tree(bench_set, out / "bench-regenerated")
        failures += rc != 0
        print(
            f"[simulate]  {dt:5.1f} s  regenerated the bench example from {BENCH_PLAN}: "
            f"{'byte-identical to the shipped set' if same else 'DIFFERS from the shipped set'}"
        )
    rc, dt = _step("calibrate-bench", out, {}, "bench", set_path=bench_set)
    failures += rc != 0
    if rc != 0:
        print(f"[calibrate-bench] FAILED (exit {rc})")
        return failures
    doc = parse((out / OUT["calibrate-bench"]).read_text())
    ic, dc = doc["inertia_compensation"], doc["delay_compensation"]
    im, dm = ic["from_model"], dc["from_model"]
    print(
        f"[calibrate-bench] {dt:5.1f} s  on {bench_set}: inertia compensation {ic['mass_kg']:.1f} kg "
        f"(between the sweeps' grid points; bench model from one uncompensated sweep "
        f"{im['mass_kg']:.1f} +- {im['std_kg']:.1f} kg)"
    )
    print(
        f"            delay compensation {dc['delay_ms']:.2f} ms "
        f"(model {dm['delay_ms']:.2f} +- {dm['std_ms']:.2f} ms); "
        f"DCvar {dc['table'][0]['delay_ms']:.2f} ms at 0.5 Hz .. {dc['table'][-1]['delay_ms']:.2f} ms at 4.5 Hz"
    )
    print(
        f"            IC cuts the stiffness error by {im['reduction_pct']:.1f} %, IC + DC the phase error by "
        f"{dm['reduction_pct']:.1f} % (bench model)"
    )
    for fb in doc["feedback_sweeps"]:
        print(
            f"            {fb['id']}: amplitude deviation {fb['measured']['mean_pct']:.1f} % measured, "
            f"{fb['simulated_with_pvc']['mean_pct']:.1f} % (max {fb['simulated_with_pvc']['max_pct']:.1f} %) "
            f"with peak value control on the fitted bench"
        )
    print(f"            tables in {out / 'figures' / 'bench' / 'bench-tables.md'}")
    return failures


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
