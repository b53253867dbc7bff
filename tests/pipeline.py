"""The whole pipeline on a whole reference set, from the files, as a user runs it.

``run_pipeline`` writes a set from tests/reference_sets.py, then runs the commands' own step
functions (the code the CLI and batch run): fit-motor -> motor.yaml -> fit-load -> model.yaml
-> diagnose -> diagnosis.yaml, and reads the YAML files back. ``judge`` applies issue 12's
criteria to the outcome: the cause named right (constant-load and asymmetric-friction count as
one answer), effect parameters within 25 %, the final model's J, b, Tc within 15/30/15 %, the
motor constants within 10 % (b: within 3 standard errors), no command failing.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import yaml

from steerid.errors import SteeridError
from steerid.io import steps
from steerid.io.writeset import write_set
from reference_sets import N, whole_set

SAME = {"constant-load": "asymmetric-friction", "asymmetric-friction": "constant-load"}


def run_pipeline(tmp: Path, effect: str | None, seed: int, also: str | None = None, **plant_kw) -> dict:
    sim, plant = whole_set(effect, seed, also, **plant_kw)
    folder = tmp / sim.name
    write_set(sim, folder)
    out = {"plant": plant, "effect": effect, "seed": seed, "errors": [], "seconds": {}}
    for name, fn in (("fit-motor", lambda: steps.fit_motor_step(folder, tmp / "motor.yaml")),
                     ("fit-load", lambda: steps.fit_load_step(folder, tmp / "motor.yaml", tmp / "model.yaml")),
                     ("diagnose", lambda: steps.diagnose_step(folder, tmp / "model.yaml", tmp / "diagnosis.yaml"))):
        t0 = time.perf_counter()
        try:
            run = fn()
        except SteeridError as exc:
            out["errors"].append(f"{name}: exit {exc.exit_code}: {exc}")
            return out
        out["seconds"][name] = time.perf_counter() - t0
        doc = yaml.safe_load(Path(run.out).read_text())
        out[name] = doc
        if run.exit_code:
            out["exit"] = (name, run.exit_code, run.error)
    return out


def _pct(a: float, b: float) -> float:
    return 100.0 * (a - b) / b if b else math.inf


def judge(res: dict) -> dict:
    """The criteria, each as (passed, text)."""
    plant, effect = res["plant"], res["effect"]
    verdict: dict = {}
    if res["errors"]:
        verdict["commands"] = (False, "; ".join(res["errors"]))
        return verdict
    verdict["commands"] = (True, "no command failed")
    m, mt = res["fit-motor"]["motor"], plant["motor"]
    bad = []
    for k in ("K", "kg", "kt", "Tcf", "tau", "Jm"):
        e = _pct(m[k]["value"], mt[k])
        if abs(e) > 10:
            bad.append(f"{k} {e:+.1f} %")
    b, bs = m["b"]["value"], m["b"].get("std", 0.0)
    if abs(b - mt["b"]) > max(3 * bs, 1e-12) and m["b"].get("upper_bound", -1) < mt["b"]:
        bad.append(f"b {b:.3g} vs {mt['b']:.3g} (std {bs:.2g})")
    verdict["motor"] = (not bad, ", ".join(bad) or "motor constants within 10 % (b within 3 std)")
    d = res["diagnose"]["diagnosis"]
    cause = d["cause"]
    want = set(plant["effects"]) - {"cogging"} or ({"unexplained"} if "cogging" in plant["effects"] else {"none"})
    found = [f["name"] for f in d["found"]] or [cause]
    # drive effects fit-motor found and carried in the model count as found
    carried = [e["name"] for e in res["fit-load"]["extensions"]]
    named = set(found) | set(carried)
    ok = all(w in named or SAME.get(w) in named or w == cause for w in want)
    extra = [f for f in named if f not in want and SAME.get(f) not in want and f not in ("none", "unexplained")]
    verdict["cause"] = (ok and not extra, f"named {found} (carried {carried}) for {sorted(want)}")
    final = res["diagnose"]["model"]
    ext = {e["name"]: e["parameters"] for e in final["extensions"]}
    perr, worst = [], 0.0
    for k, v in plant["truth"].items():
        got = next((p[k] for p in ext.values() if k in p), None)
        if got is None:
            continue
        e = _pct(got, v) if k != "center" else 100 * (got - v) / 20.0
        worst = max(worst, abs(e))
        if abs(e) > 25:
            perr.append(f"{k} {e:+.1f} %")
    verdict["parameters"] = (not perr, ", ".join(perr) or f"effect parameters within 25 % (worst {worst:.1f} %)")
    J_L, b_L, Tc_L = plant["load"]
    ld = final["load"]
    lerr = []
    for k, true, tol in (("J", J_L, 15), ("b", b_L, 30), ("Tc", Tc_L, 15)):
        if k == "b" and "asymmetric-viscous" in ext:
            continue
        if k == "Tc" and "asymmetric-friction" in ext:
            continue
        e = _pct(ld[k]["value"], true)
        if abs(e) > tol:
            lerr.append(f"{k} {e:+.1f} %")
    verdict["load"] = (not lerr, ", ".join(lerr) or "load J, b, Tc within 15/30/15 %")
    g = d["gain"]
    verdict["gain"] = (True, f"held-out {g['before']:.3g} -> {g['after']:.3g} ({g['improvement_pct']:.1f} %), "
                             f"{d['heldout_in_noise_floors']:.1f} noise floors left")
    return verdict


def text(res: dict, verdict: dict) -> str:
    tag = f"{res['effect'] or 'clean'} seed {res['seed']}"
    secs = ", ".join(f"{k} {v:.1f} s" for k, v in res["seconds"].items())
    return tag + ": " + "; ".join(f"{k} {'ok' if ok else 'FAIL'} ({msg})" for k, (ok, msg) in verdict.items()) + \
        f" [{secs}]"


def run_effort_pipeline(tmp: Path, effect: str | None, seed: int, duration: float = 2.0) -> dict:
    """fit-load (no motor file) -> diagnose on a current-driven axis from tests/reference_sets.effort_set."""
    from reference_sets import effort_set
    sim, plant = effort_set(effect, seed, duration)
    folder = tmp / sim.name
    write_set(sim, folder)
    steps.fit_load_step(folder, None, tmp / "model.yaml")
    run = steps.diagnose_step(folder, tmp / "model.yaml", tmp / "diagnosis.yaml")
    return {"plant": plant, "fit-load": yaml.safe_load((tmp / "model.yaml").read_text()),
            "diagnose": yaml.safe_load(Path(run.out).read_text()), "exit": run.exit_code}
