"""The whole pipeline on a whole reference set, from the files, as a user runs it.

``run_pipeline`` writes a set from tests/support/reference_sets.py, then runs batch's chain of the steps'
declarations on it (the commands' own step functions, each step's inputs from the steps before it): fit-motor ->
motor.yaml -> fit-load -> model.yaml -> diagnose -> diagnosis.yaml, and reads the YAML files back. ``judge``
applies the scorecard's criteria to the outcome: the cause named right (constant-load and asymmetric-friction count as
one answer), effect parameters within 25 %, the final model's J, b, Tc within 15/30/15 %, the
motor constants within 10 % (b: within 3 standard errors), no command failing.
"""

from __future__ import annotations

import fcntl
import math
import os
import pickle
import time
from pathlib import Path

import yaml

from steerid import steps
from steerid.batch.worker import run_set
from steerid.io.writeset import write_set
from support.reference_sets import whole_set

UNKNOWN = "drift"  # the effect outside the registry (tests/support/reference_effects.py): never a named cause
SAME = {"constant-load": "asymmetric-friction", "asymmetric-friction": "constant-load"}
_RUNS: dict = {}


def pipeline_once(tmp_factory, effect: str | None, seed: int, also: str | None = None) -> tuple[Path, dict]:
    """(folder, result) of run_pipeline, computed once per test session, whichever worker asks first (the tune
    tests reuse the pipeline tests' diagnoses): under pytest-xdist the run is kept in the session's shared
    temporary folder, under a lock, so a second worker waits for it and reads it instead of running it again."""
    key = (effect, seed, also)
    if key not in _RUNS:
        base = tmp_factory.getbasetemp()
        shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
        tmp = shared / "pipeline-runs" / f"{effect or 'clean'}-{seed}-{also or 'alone'}"
        tmp.mkdir(parents=True, exist_ok=True)
        with open(tmp.with_suffix(".lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            done = tmp / "result.pickle"
            if done.exists():
                res = pickle.loads(done.read_bytes())
            else:
                res = run_pipeline(tmp, effect, seed, also)
                done.write_bytes(pickle.dumps(res))
        _RUNS[key] = (tmp, res)
    return _RUNS[key]


def run_pipeline(tmp: Path, effect: str | None, seed: int, also: str | None = None, **plant_kw) -> dict:
    sim, plant = whole_set(effect, seed, also, **plant_kw)
    folder = tmp / sim.name
    write_set(sim, folder)
    out = {"plant": plant, "effect": effect, "seed": seed, "errors": [], "seconds": {}, "set": folder}
    # the chain batch runs, from the steps' declarations (each step's inputs from the steps before it)
    done = run_set(
        {
            "name": sim.name,
            "folder": str(folder),
            "out": str(tmp),
            "report": False,
            "steps": ["fit-motor", "fit-load", "diagnose"],
            "options": {},
        }
    )
    if done.get("status") == "broken":
        out["errors"].append(f"reading the set: exit {done.get('exit_code')}: {done.get('error')}")
        return out
    for rec in done["steps"]:
        name = rec["step"]
        if rec["status"] in ("failed", "skipped"):
            out["errors"].append(f"{name}: exit {rec.get('exit_code')}: {rec.get('error') or rec.get('reason')}")
            return out
        out["seconds"][name] = rec["seconds"]
        out[name] = yaml.safe_load((tmp / rec["output"]).read_text())
        if rec.get("exit_code"):
            out["exit"] = (name, rec["exit_code"], rec.get("error"))
    return out


def _pct(a: float, b: float) -> float:
    return 100.0 * (a - b) / b if b else math.inf


def judge(res: dict) -> dict:
    """The criteria, each as (passed, text)."""
    plant = res["plant"]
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
    want = set(plant["effects"]) - {UNKNOWN} or ({"unexplained"} if UNKNOWN in plant["effects"] else {"none"})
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
        # (a spring's centre against 20 rad of travel; a detent's phase, wrapped, against a detent: 2 pi)
        e = (
            100 * (got - v) / 20.0
            if k == "center"
            else 100 * math.remainder(got - v, 2 * math.pi) / (2 * math.pi)
            if k == "cogging_phase"
            else _pct(got, v)
        )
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
    verdict["gain"] = (
        True,
        f"held-out {g['before']:.3g} -> {g['after']:.3g} ({g['improvement_pct']:.1f} %), "
        f"{d['heldout_in_noise_floors']:.1f} noise floors left",
    )
    return verdict


def text(res: dict, verdict: dict) -> str:
    tag = f"{res['effect'] or 'clean'} seed {res['seed']}"
    secs = ", ".join(f"{k} {v:.1f} s" for k, v in res["seconds"].items())
    return (
        tag
        + ": "
        + "; ".join(f"{k} {'ok' if ok else 'FAIL'} ({msg})" for k, (ok, msg) in verdict.items())
        + f" [{secs}]"
    )


def run_effort_pipeline(tmp: Path, effect: str | None, seed: int, duration: float = 2.0) -> dict:
    """fit-load (no motor file) -> diagnose on a current-driven axis from tests/reference_sets.effort_set."""
    from support.reference_sets import effort_set

    sim, plant = effort_set(effect, seed, duration)
    folder = tmp / sim.name
    write_set(sim, folder)
    steps.fit_load_step(folder, None, tmp / "model.yaml")
    run = steps.diagnose_step(folder, tmp / "model.yaml", tmp / "diagnosis.yaml")
    return {
        "plant": plant,
        "fit-load": yaml.safe_load((tmp / "model.yaml").read_text()),
        "diagnose": yaml.safe_load(Path(run.out).read_text()),
        "exit": run.exit_code,
    }


def run_tune(tmp: Path, res: dict, config: Path | None = None) -> dict:
    """tune-pid on the pipeline's final model with the set's closed-loop log as the baseline."""
    model = tmp / ("diagnosis.yaml" if res.get("diagnose") and not res.get("exit") else "model.yaml")
    t0 = time.perf_counter()
    run = steps.tune_pid_step(model, tmp / "pid.yaml", config, res["set"])
    return {
        "pid": yaml.safe_load(Path(run.out).read_text()),
        "seconds": time.perf_counter() - t0,
        "warnings": run.warnings,
    }


def judge_tune(res: dict, tuned: dict) -> dict:
    """The tuning criteria, on the truth plant (the reference simulator), never on the fitted model: the
    tuned loop on the recorded moves is bounded, stops within the tolerance of every target where pid.yaml
    claims it does (otherwise within 5 % of the move), overshoots less than 20 %, beats
    the original on rise time or final error, keeps the voltage within the limit, and meets the margins on the truth's
    own linearisation
    (python-control, independent of steerid's)."""
    import numpy as np

    pid = tuned["pid"]
    tol = pid["metrics"]["steady_state_tolerance_rad"]
    runs = truth_runs(res, tuned)
    out = {}
    tu, og = runs["tuned"], runs["original"]
    out["bounded"] = (tu["bounded"], f"max |error| {tu['max_error']:.3g} rad")
    # where pid.yaml says every move ends within the tolerance, the truth must too (a tolerance's worth of
    # slack for the model's own error); where it says not, within 5 % of the move (the tuning criterion)
    claimed = pid["metrics"]["within_tolerance"]
    band = np.full_like(tu["sizes"], 2.0 * tol) if claimed else np.maximum(tol, 0.05 * tu["sizes"])
    reach = bool(np.all(tu["finals"] <= band + 1e-12))
    out["reaches"] = (
        reach,
        ("within the tolerance claimed: " if claimed else "within 5 %: ")
        + "final errors "
        + ", ".join(f"{e:.3g}" for e in tu["finals"])
        + " rad (original "
        + ", ".join(f"{e:.3g}" for e in og["finals"])
        + ")",
    )
    out["overshoot"] = (tu["overshoot"] < 20.0, f"{tu['overshoot']:.1f} % (original {og['overshoot']:.1f} %)")
    better = tu["rise"] < og["rise"] or tu["finals"].max() < og["finals"].max()
    out["beats original"] = (
        bool(better),
        f"rise {tu['rise']:.3g} vs {og['rise']:.3g} s, final error "
        f"{tu['finals'].max():.3g} vs {og['finals'].max():.3g} rad",
    )
    out["voltage"] = (tu["peak_u"] <= 24.0 + 1e-9, f"peak {tu['peak_u']:.3g} V")
    m = runs["margins"]
    c = pid["constraints"]
    ok = (
        m["stable"]
        and m["gm"] >= c["gain_margin_dB"] - 0.5
        and m["pm"] >= c["phase_margin_deg"] - 3
        and m["ms"] <= c["peak_sensitivity"] + 0.1
    )
    gm_model = pid["margins"]["gain_margin_dB"]  # null in YAML: an infinite gain margin
    out["truth margins"] = (
        ok,
        f"{m['gm']:.3g} dB, {m['pm']:.3g} deg, Ms {m['ms']:.3g} on the truth "
        f"(model: {math.inf if gm_model is None else gm_model:.3g} dB, "
        f"{pid['margins']['phase_margin_deg']:.3g} deg)",
    )
    return out


def truth_runs(res: dict, tuned: dict) -> dict:
    """The tuned and the original gains on the truth plant's loop over pid.yaml's scenario, and the
    tuned loop's margins on the truth's linearisation."""
    from support.reference_sets import CPR, ORIGINAL, run_loop

    plant, pid = res["plant"], tuned["pid"]
    sc = pid["scenario"]
    targets = [tuple(p) for p in sc["targets"]]
    gains = (pid["pid"]["kp"], pid["pid"]["ki"], pid["pid"]["kd"])
    runs = {}
    for name, g in (("tuned", gains), ("original", ORIGINAL)):
        t, _, y, u = run_loop(plant, g, targets, sc["duration_s"], 0.005, theta0=sc["start_rad"])
        runs[name] = _loop_figures(t, y, u, targets, sc["duration_s"], 2 * math.pi / CPR)
    runs["margins"] = truth_margins(plant, gains, 1.0 / pid["pid"]["rate_hz"])
    return runs


def _loop_figures(t, y, u, targets, duration, q) -> dict:
    import numpy as np

    yq = np.floor(y / q) * q
    finals, sizes, over, rise = [], [], 0.0, 0.0
    start = y[0]
    for i, (ts, target) in enumerate(targets):
        te = targets[i + 1][0] if i + 1 < len(targets) else duration
        m = (t >= ts) & (t < te - 1e-9)
        y0 = float(np.interp(ts, t, y)) if i else start
        step = target - y0
        finals.append(abs(target - float(yq[m][-1])))
        sizes.append(abs(step))
        if abs(step) > 2 * q:
            s = math.copysign(1.0, step)
            over = max(over, 100.0 * float(np.max((y[m] - target) * s)) / abs(step))
            z = (y[m] - y0) * s / abs(step)
            k10, k90 = np.flatnonzero(z >= 0.1), np.flatnonzero(z >= 0.9)
            rise = max(rise, float(t[m][k90[0]] - t[m][k10[0]]) if k90.size else math.inf)
    err = np.abs(np.interp(t, [a for a, _ in targets], [b for _, b in targets]) - y)
    return {
        "finals": np.array(finals),
        "sizes": np.array(sizes),
        "overshoot": over,
        "rise": rise,
        "peak_u": float(np.max(np.abs(u))),
        "bounded": bool(np.all(np.isfinite(y)) and err.max() < 10 * 60),
        "max_error": float(err.max()),
    }


def truth_margins(plant: dict, gains, T: float) -> dict:
    """Margins of the loop around the truth plant linearised in its sliding regime, by python-control:
    the plant's ODE as a state space, the dead time as a 9th-order Pade approximant, ZOH at T, the discrete
    PID as a transfer function; Ms from the frequency response."""
    import control
    import numpy as np

    p = plant["params"]
    kt, kg, R, L = p["kt"], p["kg"], p["R"], p.get("L", 0.0)
    Jm, Jl, bm = p["Jm"], p["Jl"], p["bm"]
    bl = min(p["bl"], p.get("bl_neg", p["bl"]))
    k = p.get("k", 0.0)
    if p.get("bodies", 0.0) == 1.0:  # compliance: th_m, w_m, th_l, w_l
        kc, dc = p["kc"], p["dc"]
        A = [
            [0, 1, 0, 0],
            [-kc / Jm, -(bm + dc) / Jm, kc / Jm, dc / Jm],
            [0, 0, 0, 1],
            [kc / Jl, dc / Jl, -(kc + k) / Jl, -(bl + dc) / Jl],
        ]
        Jd = Jm
    else:
        Jd = Jm + Jl
        A = [[0, 1], [-k / Jd, -(bm + bl) / Jd]]
    n = len(A)
    if L > 0:  # the current as a state: L di/dt = u - R i - kg w
        A = [row + [0.0] for row in A] + [[0.0] * (n + 1)]
        A[1][n] = kt / Jd
        A[n][1] = -kg / L
        A[n][n] = -R / L
        B = [[0.0]] * n + [[1.0 / L]]
    else:
        A[1][1] -= kt * kg / (R * Jd)
        B = [[0.0]] * n
        B[1] = [kt / (R * Jd)]
    C = [[1.0] + [0.0] * (len(A) - 1)]
    P = control.ss(np.array(A, float), np.array(B, float), np.array(C), 0.0)
    if plant["delay"] > 0:
        num, den = control.pade(plant["delay"], 9)
        P = P * control.ss(control.tf(num, den))
    Pd = control.c2d(P, T, "zoh")
    z = control.tf([1, 0], [1], T)
    kp, ki, kd = gains
    Cz = kp + ki * T * z / (z - 1) + kd * (z - 1) / (T * z)
    # the loop in state space and its margins from the frequency response: the polynomial (tf) form of a
    # 9th-order Pade loop is ill-conditioned, and its margins moved with the BLAS kernel (a gain margin of
    # 17.78 dB read as -13.4 dB under OPENBLAS_CORETYPE=Prescott)
    Lz = control.ss(Cz) * Pd
    gm, pm = control.stability_margins(Lz, method="frd")[:2]
    w = np.logspace(-3, np.log10(np.pi / T * 0.999), 20000)
    Lw = Lz(np.exp(1j * w * T))
    cl = control.feedback(Lz, 1)
    stable = bool(np.all(np.abs(control.poles(cl)) < 1.0))
    return {
        "gm": 20 * np.log10(gm) if np.isfinite(gm) else math.inf,
        "pm": float(pm),
        "ms": float(np.max(np.abs(1 / (1 + Lw)))),
        "stable": stable,
    }


def check_two_effects(tmp: Path, effect: str, also: str, seed: int) -> None:
    """Two effects at once, end to end from the files (fit-motor -> fit-load -> diagnose) on a whole set from the
    independent reference plant: both named (or carried from fit-motor), in the extended model, with their
    parameters within the scorecard's 25 %, and no third effect named (tests/test_two_effects*.py)."""
    res = run_pipeline(tmp, effect, seed, also=also)
    verdict = judge(res)
    assert all(ok for ok, _ in verdict.values()), text(res, verdict)
    d = res["diagnose"]["diagnosis"]
    named = set(d["effects"]) | {e["name"] for e in res["fit-load"]["extensions"]}
    assert len(named) >= 2, d["verdict"]
