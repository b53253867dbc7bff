"""steerid batch over a generated fleet: healthy rigs, one drifted, one broken, one whose fit fails.

The summary, the JUnit file and the exit status must say exactly that; the same run on a local
Dask cluster (loopback) must give the same results; a rerun must skip what did not change.
"""

import json
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from dataclasses import replace

import pytest

import yaml

from steerid.simulation.plan import simulate_plan
from steerid.io.models import read_model
from steerid.io.writeset import write_set
from support import BENCH_EXAMPLE, CONFIGS, EXAMPLE, subset
from support.commands import run_process as run

pytestmark = pytest.mark.slow  # the fleet takes 20 s to run; make check leaves batch to make test

MOTOR_EXPS = [
    {"kind": "speed-vs-voltage", "id": "sv", "voltages_V": [2, 4, 6, 8, 10, 12]},
    {"kind": "generator", "id": "gen", "duration_s": 4},
    {"kind": "torque-arm", "id": "arm", "masses_kg": [0.1, 0.2, 0.3, 0.4]},
    {"kind": "breakaway", "id": "brk"},
    {"kind": "motor-step", "id": "step", "voltages_V": [4, 8], "duration_s": 0.3},
]
BENCH_EXPS = [
    {"kind": "ratio-sweep", "id": "ratio", "lock_deg": 500, "duration_s": 30, "rate_hz": 50},
    *[
        {
            "kind": "guidance-sweep",
            "id": f"ic-{mc}",
            "virtual_stiffness_N_per_mm": 400,
            "duration_s": 20,
            "rate_hz": 200,
            "compensation": {"inertia_mass_kg": mc, "delay_ms": 0},
        }
        for mc in (0, 170, 200, 230)
    ],
]


def motor_set(path, seed, kt_scale=1.0, exps=MOTOR_EXPS):
    m = read_model(CONFIGS / "example-model.yaml").without_load()
    m = replace(m, motor=replace(m.motor, kt=m.motor.kt * kt_scale, kg=m.motor.kg * kt_scale))
    plan = {
        "name": path.name,
        "seed": seed,
        "rig": {"encoder_counts_per_rev": 4096, "voltage_limit_V": 24},
        "experiments": exps,
    }
    return write_set(simulate_plan(m, plan), path)


@pytest.fixture(scope="module")
def fleet(tmp_path_factory):
    root = tmp_path_factory.mktemp("fleet")
    recs = root / "recordings"
    for i, name in enumerate(("line-1/rig-a", "line-1/rig-b", "line-2/rig-c")):
        motor_set(recs / name, seed=10 + i)
    motor_set(recs / "line-2/rig-drifted", seed=20, kt_scale=1.15)  # a worn motor: kt and kg +15 %
    bad_fit = [dict(e, voltages_V=[3, 6]) if e["kind"] == "speed-vs-voltage" else e for e in MOTOR_EXPS]
    motor_set(recs / "line-2/rig-short", seed=21, exps=bad_fit)  # fit-motor cannot answer
    shutil.copytree(EXAMPLE, recs / "vehicle/example")  # the whole motor pipeline
    bench = {"name": "bench", "seed": 3, "bench": {"moving_mass_kg": 200.0}, "experiments": BENCH_EXPS}
    write_set(simulate_plan(None, bench), recs / "hil/bench-1")
    broken = recs / "line-3/rig-broken"
    broken.mkdir(parents=True)
    (broken / "manifest.yaml").write_text(
        "format: steerid/1\nname: broken\nexperiments:\n  - {file: nowhere.csv, kind: speed-vs-voltage, id: sv}\n"
    )
    # the reference: what a healthy rig of this line gave at commissioning
    ref = root / "refs"
    p = run("fit-motor", recs / "line-1/rig-a", "-o", ref / "motor.yaml")
    assert p.returncode == 0, p.stderr
    cfg = root / "batch.yaml"
    cfg.write_text(
        yaml.safe_dump(
            {
                "options": {"diagnose": {"max_effects": 1}},
                "checks": {
                    "fit-motor": {
                        "reference": "refs/motor.yaml",
                        "within_pct": {"motor.K": 5, "motor.kt": 5, "motor.tau": 15},
                    },
                    "diagnose": {"allowed_causes": ["none"]},
                    "tune-pid": {"max": {"metrics.rise_time_s": 1.5, "metrics.overshoot_pct": 20}},
                    "calibrate-bench": {
                        "min": {"inertia_compensation.mass_kg": 180},
                        "max": {"inertia_compensation.mass_kg": 220},
                    },
                },
                "sets": {"vehicle/*": {"checks": {"fit-motor": {"max": {"motor.tau": 0.04}}}}},
            }
        )
    )
    out = root / "out"
    p = run("batch", recs, "--config", cfg, "-o", out, "--workers", "2")
    return {"root": root, "recs": recs, "cfg": cfg, "out": out, "proc": p}


@pytest.mark.scorecard
def test_batch_says_exactly_which_sets_fail(fleet):
    p, out = fleet["proc"], fleet["out"]
    assert p.returncode == 1, p.stdout + p.stderr
    assert "Traceback" not in p.stderr
    s = json.loads((out / "summary.json").read_text())
    status = {x["name"]: x["status"] for x in s["sets"]}
    assert status == {
        "hil/bench-1": "pass",
        "line-1/rig-a": "pass",
        "line-1/rig-b": "pass",
        "line-2/rig-c": "pass",
        "line-2/rig-drifted": "fail",
        "line-2/rig-short": "fail",
        "line-3/rig-broken": "broken",
        "vehicle/example": "pass",
    }
    sets = {x["name"]: x for x in s["sets"]}
    # the drifted rig: K (about 1/kg), kt and tau (1/(kt kg)) out of tolerance, each named with its figure
    failed = {c["key"]: c for c in sets["line-2/rig-drifted"]["checks"] if not c["passed"]}
    assert set(failed) == {"motor.K", "motor.kt", "motor.tau"}
    assert failed["motor.K"]["value"] == pytest.approx(failed["motor.K"]["limit"]["reference"] / 1.15, rel=0.02)
    assert failed["motor.kt"]["figure"] == "figures/fit-motor/torque-arm.png"
    assert (out / "line-2/rig-drifted" / failed["motor.kt"]["figure"]).is_file()
    assert "rig-drifted: fit-motor: check failed: motor.kt" in p.stderr and "torque-arm.png" in p.stderr
    # the rig whose fit cannot answer: fit-motor failed with its reason; the others still ran
    st = sets["line-2/rig-short"]["result"]["steps"][0]
    assert st["status"] == "failed" and st["exit_code"] == 1 and "at least 3" in st["error"]
    assert (
        "file" in sets["line-3/rig-broken"]["result"]["error"]
        and "nowhere.csv" in sets["line-3/rig-broken"]["result"]["error"]
    )
    # the example went through the whole motor pipeline and its checks
    steps = [x["step"] for x in sets["vehicle/example"]["result"]["steps"]]
    assert steps == ["fit-motor", "fit-load", "diagnose", "tune-pid"]
    assert all(c["passed"] for c in sets["vehicle/example"]["checks"])
    pages = [c for c in sets["vehicle/example"]["checks"] if c["name"].endswith(" page")]
    assert {c["step"] for c in pages} == set(steps)  # every step's page: its figures all there
    assert {c["key"] for c in sets["vehicle/example"]["checks"] if c not in pages} == {
        "motor.tau",
        "diagnosis.cause",
        "metrics.rise_time_s",
        "metrics.overshoot_pct",
    }
    for f in ("motor.yaml", "model.yaml", "diagnosis.yaml", "pid.yaml", "figures/tune-pid/tune-scenario.png"):
        assert (out / "vehicle/example" / f).is_file(), f
    assert (out / "hil/bench-1/bench.yaml").is_file()


def test_junit_and_markdown_summaries(fleet):
    out = fleet["out"]
    root = ET.parse(out / "junit.xml").getroot()
    suite = root.find("testsuite")
    assert suite.get("tests") == "8" and suite.get("failures") == "2" and suite.get("errors") == "1"
    cases = {c.get("name"): c for c in suite.findall("testcase")}
    assert set(cases) == {
        "hil/bench-1",
        "line-1/rig-a",
        "line-1/rig-b",
        "line-2/rig-c",
        "line-2/rig-drifted",
        "line-2/rig-short",
        "line-3/rig-broken",
        "vehicle/example",
    }
    assert cases["line-2/rig-drifted"].find("failure") is not None
    assert "motor.kt" in cases["line-2/rig-drifted"].find("failure").text
    assert cases["line-3/rig-broken"].find("error") is not None
    assert cases["line-1/rig-a"].find("failure") is None and cases["line-1/rig-a"].find("error") is None
    md = (out / "summary.md").read_text()
    assert md.startswith("# steerid batch: 5 passed, 2 failed, 1 broken")
    assert "| [line-2/rig-drifted](line-2/rig-drifted/) | **FAIL**" in md
    assert "**BROKEN**" in md and "## fit-motor" in md and "## calibrate-bench" in md and "## tune-pid" in md
    assert "(line-2/rig-drifted/figures/fit-motor/torque-arm.png)" in md


def _results(out, recs=None):
    """What a run decided, without timings, paths (of the results, and of the recordings ``recs``) and the engine."""
    s = json.loads((out / "summary.json").read_text())
    res = {}
    for x in s["sets"]:
        steps = [
            (st["step"], st["status"], st.get("error", "").replace(str(out), "OUT").replace(str(recs or out), "RECS"))
            for st in x["result"]["steps"]
        ]
        checks = [(c["name"], c["passed"], c.get("value")) for c in x["checks"]]
        yamls = {}
        for f in sorted((out / x["name"]).glob("*.yaml")):
            text = "\n".join(ln for ln in f.read_text().splitlines() if not ln.startswith("#"))
            yamls[f.name] = text.replace(str(recs), "RECS") if recs is not None else text
        res[x["name"]] = (x["status"], steps, checks, yamls)
    return res


@pytest.mark.scorecard
def test_rerun_skips_unchanged_sets_and_reruns_a_changed_one(fleet, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(fleet["out"], out)
    p = run("batch", fleet["recs"], "--config", fleet["cfg"], "-o", out, "--workers", "2")
    assert p.returncode == 1
    s = json.loads((out / "summary.json").read_text())
    assert s["cached"] == 8 and all(x["cached"] for x in s["sets"])
    assert _results(out) == _results(fleet["out"])
    # a changed recording reruns that set only
    man = fleet["recs"] / "line-1/rig-b/manifest.yaml"
    original = man.read_text()
    try:
        man.write_text(original + "\n# re-recorded\n")
        p = run("batch", fleet["recs"], "--config", fleet["cfg"], "-o", out, "--workers", "2")
        s = json.loads((out / "summary.json").read_text())
        assert [x["name"] for x in s["sets"] if not x["cached"]] == ["line-1/rig-b"]
    finally:
        man.write_text(original)


@pytest.mark.scorecard
def test_the_same_run_on_a_local_dask_cluster_gives_the_same_results(fleet, tmp_path):
    """The fleet but its whole-pipeline set (vehicle/example: a minute of the suite, and no step the motor sets
    and the bench do not also send to the cluster) on a local Dask cluster: the same decisions and files."""
    distributed = pytest.importorskip("distributed")
    recs = tmp_path / "recordings"
    shutil.copytree(fleet["recs"], recs, ignore=lambda d, names: ["vehicle"] if Path(d) == fleet["recs"] else [])
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        out = tmp_path / "out-dask"
        p = run("batch", recs, "--config", fleet["cfg"], "-o", out, "--scheduler", cluster.scheduler_address)
    assert p.returncode == 1, p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["engine"].startswith("Dask scheduler tcp://127.0.0.1")
    local = {k: v for k, v in _results(fleet["out"], fleet["recs"]).items() if not k.startswith("vehicle/")}
    assert len(local) == 7 and _results(out, recs) == local


def test_bad_config_names_the_key(tmp_path, fleet):
    cfg = tmp_path / "batch.yaml"
    cfg.write_text("checks:\n  fit-motor:\n    within: {motor.K: 3}\n")
    p = run("batch", fleet["recs"], "--config", cfg, "-o", tmp_path / "o")
    assert p.returncode == 2 and "key 'checks.fit-motor.within'" in p.stderr and "not a check" in p.stderr
    cfg.write_text("steps: [fit-motor, tune]\n")
    p = run("batch", fleet["recs"], "--config", cfg, "-o", tmp_path / "o")
    assert p.returncode == 2 and "unknown step 'tune'" in p.stderr
    p = run("batch", tmp_path / "empty-nowhere", "-o", tmp_path / "o")
    assert p.returncode == 2


# --- killed runs lose nothing ---------------------------------------------------------


def _kill_when(args, ready, timeout=120.0):
    """Start ``steerid ARGS``, SIGKILL it (and its workers) as soon as ``ready()`` holds; True if it was killed
    before finishing."""
    import os
    import signal
    import time

    p = subprocess.Popen(
        [sys.executable, "-m", "steerid", *map(str, args)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    t0 = time.monotonic()
    while p.poll() is None and time.monotonic() - t0 < timeout:
        if ready():
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            return True
        time.sleep(0.01)
    p.wait()
    return False


def _no_partial_file(folder):
    """Every file under ``folder`` under its real name is whole: YAML and JSON parse, PNGs end in IEND;
    staged leftovers (hidden, named after their dead writer) are listed, not judged."""
    staged = []
    for f in folder.rglob("*"):
        if f.name == ".steerid" and not any(".steerid-" in part for part in f.relative_to(folder).parts):
            continue  # steerid's marker of a folder it wrote
        if any(part.startswith(".") for part in f.relative_to(folder).parts):
            staged.append(f)
            continue
        if f.suffix == ".yaml":
            assert isinstance(yaml.safe_load(f.read_text()), dict), f
        elif f.suffix == ".json":
            json.loads(f.read_text())
        elif f.suffix == ".png":
            assert f.read_bytes()[-8:-4] == b"IEND", f"{f}: a truncated PNG"
    return staged


@pytest.mark.scorecard
def test_batch_killed_mid_run_resumes_and_leaves_no_partial_file(tmp_path):
    recs = tmp_path / "recs"
    for i in range(3):
        motor_set(recs / f"rig-{i}", seed=30 + i)
    out = tmp_path / "out"
    first = out / "rig-0" / "batch-state.json"
    # one worker: the sets run one after the other; kill while the second one is under way
    killed = _kill_when(("batch", recs, "-o", out, "--workers", "1"), first.exists)
    assert killed, "the batch finished before it could be killed"
    staged = _no_partial_file(out)
    assert not (out / "rig-1").exists() and not (out / "rig-2").exists()  # nothing half-done in a result's place
    assert staged and all(".steerid-" in str(s) for s in staged)
    p = run("batch", recs, "-o", out, "--workers", "1")
    assert p.returncode == 0, p.stdout + p.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert {s["name"]: s["cached"] for s in summary["sets"]} == {"rig-0": True, "rig-1": False, "rig-2": False}
    assert all(s["status"] == "pass" for s in summary["sets"])
    assert _no_partial_file(out) == []  # the killed run's staging swept by the rerun
    for i in range(3):
        assert (out / f"rig-{i}" / "motor.yaml").exists()


# each command on a small set of its kinds (what is written, and how, is the same as on the whole example)
LOADED = ("ol-04V", "ol-12V", "ol-20V", "loaded-breakaway", "closed-loop")
SWEEPS = ("ratio", "uncompensated", "ic-210", "feedback")
KILLED = {
    "fit-motor": lambda d: ("fit-motor", d / "set", "-o", d / "out" / "motor.yaml", "--report", d / "out" / "fig"),
    "fit-load": lambda d: (
        "fit-load",
        d / "set",
        "--motor",
        CONFIGS / "example-model.yaml",
        "-o",
        d / "out" / "model.yaml",
        "--report",
        d / "out" / "fig",
    ),
    "diagnose": lambda d: (
        "diagnose",
        d / "set",
        "--model",
        CONFIGS / "example-model.yaml",
        "-o",
        d / "out" / "diagnosis.yaml",
        "--report",
        d / "out" / "fig",
    ),
    "tune-pid": lambda d: (
        "tune-pid",
        "--model",
        CONFIGS / "example-model.yaml",
        "--baseline",
        d / "set",
        "-o",
        d / "out" / "pid.yaml",
        "--report",
        d / "out" / "fig",
    ),
    "calibrate-bench": lambda d: (
        "calibrate-bench",
        d / "set",
        "-o",
        d / "out" / "bench.yaml",
        "--report",
        d / "out" / "fig",
    ),
    "simulate": lambda d: (
        "simulate",
        "--model",
        CONFIGS / "example-model.yaml",
        "--plan",
        CONFIGS / "example-plan.yaml",
        "--out",
        d / "out" / "set",
    ),
}


@pytest.mark.parametrize("command", sorted(KILLED))
@pytest.mark.scorecard
def test_a_command_killed_while_writing_leaves_whole_files_only(tmp_path, command):
    """SIGKILL as soon as the command's first output (a figure, or the staged set) appears: every file under
    a real name is whole; the rerun succeeds and sweeps what the killed process left."""
    if command == "fit-motor":
        motor_set(tmp_path / "set", seed=40)
    elif command == "calibrate-bench":
        subset(BENCH_EXAMPLE, tmp_path / "set", SWEEPS)
    elif command != "simulate":
        subset(EXAMPLE, tmp_path / "set", LOADED)
    out = tmp_path / "out"
    args = KILLED[command](tmp_path)

    def writing():
        fig = out / "fig"
        if fig.exists() and any(p.suffix == ".png" for p in fig.iterdir()):
            return True
        return command == "simulate" and out.exists() and any(p.name.startswith(".set.") for p in out.iterdir())

    assert _kill_when(args, writing), f"{command} finished before it could be killed"
    staged = _no_partial_file(tmp_path)
    if command == "simulate":
        assert not (out / "set").exists() and staged  # only a staged folder, never half a set
    p = run(*args)
    assert p.returncode == 0, p.stderr
    assert _no_partial_file(tmp_path) == []  # the killed writer's staging swept


@pytest.mark.scorecard
def test_the_batch_index_links_every_set_to_its_step_pages(fleet):
    """index.html over the sets: every set with its status, each step linked to the design-review page its
    --report folder holds, the failed checks by name; every link resolves to a page whose figures exist."""
    import re

    out = fleet["out"]
    page = (out / "index.html").read_text()
    for name, status in (("line-2/rig-drifted", "fail"), ("line-3/rig-broken", "broken"), ("vehicle/example", "pass")):
        assert re.search(rf'<tr class="{status}"><td>{re.escape(name)}</td>', page), name
    assert "fit-motor: motor.kt" in page.replace("<br>", " ") or "motor.kt" in page
    links = re.findall(r'href="([^"]+/index\.html)"', page)
    assert "vehicle/example/figures/tune-pid/index.html" in links and len(links) >= 8
    for link in links:
        step_page = (out / link).read_text()
        for src in re.findall(r'<img src="([^"]+)"', step_page):
            assert (out / link).parent.joinpath(src).is_file(), (link, src)
    import shutil
    import subprocess

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium:  # (the real browser where it is installed, as .ci/run installs it: every step page loads)
        for link in links:
            dom = subprocess.run(
                [
                    chromium,
                    "--headless",
                    "--no-sandbox",
                    "--disable-gpu",
                    "--virtual-time-budget=8000",
                    "--dump-dom",
                    (out / link).as_uri(),
                ],
                capture_output=True,
                text=True,
                timeout=120,
            ).stdout
            m = re.search(r'data-figures-loaded="(\d+)" data-figures="(\d+)"', dom)
            assert m and m.group(1) == m.group(2), (link, dom[:200])


def test_a_step_skipped_after_an_accepted_no_answer_passes_and_after_an_unaccepted_one_fails(tmp_path):
    """EMPS in configs/batch.yaml: fit-load and diagnose answer "no answer" (accepted: a real rig the model is
    known not to explain), so tune-pid has no model and is skipped; the global tune-pid checks must not fail the
    set for that (make demo's batch did). The same skip after a no answer nobody accepted fails it."""
    from steerid.batch.checks import evaluate

    (tmp_path / "model.yaml").write_text("load: {}\n")
    (tmp_path / "diagnosis.yaml").write_text("diagnosis: {}\n")
    result = {
        "steps": [
            {"step": "fit-load", "status": "no answer", "error": "free runs below 0 %", "figures": []},
            {"step": "diagnose", "status": "no answer", "error": "partly explained", "figures": []},
            {"step": "tune-pid", "status": "skipped", "reason": "no model"},
        ]
    }
    checks = {
        "fit-load": {"accept_no_answer": True},
        "diagnose": {"accept_no_answer": True},
        "tune-pid": {"min": {"margins.phase_margin_deg": 45}},
    }
    got = {c["name"]: c["passed"] for c in evaluate(result, checks, tmp_path)}
    assert got == {"fit-load answer": True, "diagnose answer": True, "tune-pid ran": True}
    checks["diagnose"] = {}
    got = {c["name"]: c["passed"] for c in evaluate(result, checks, tmp_path)}
    assert got["diagnose answer"] is False and got["tune-pid ran"] is False


def test_a_set_whose_page_misses_a_figure_fails(tmp_path):
    """A step page a browser would show with a broken image (an <img> whose file is not there) fails the set,
    naming the page and the figure."""
    from steerid.batch.checks import evaluate

    (tmp_path / "model.yaml").write_text("load: {}\n")
    page = tmp_path / "figures" / "fit-load" / "index.html"
    page.parent.mkdir(parents=True)
    page.write_text('<img src="load-fit.png"><img src="load-free-run.png">')
    (page.parent / "load-fit.png").write_bytes(b"\x89PNG")
    result = {"steps": [{"step": "fit-load", "status": "no answer", "error": "free runs below 0 %", "figures": []}]}
    got = {c["name"]: c for c in evaluate(result, {"fit-load": {"accept_no_answer": True}}, tmp_path)}
    assert got["fit-load answer"]["passed"] and not got["fit-load page"]["passed"]
    assert "figures/fit-load/index.html" in got["fit-load page"]["message"]
    assert "load-free-run.png" in got["fit-load page"]["message"]
    (page.parent / "load-free-run.png").write_bytes(b"\x89PNG")
    assert all(c["passed"] for c in evaluate(result, {"fit-load": {"accept_no_answer": True}}, tmp_path))
