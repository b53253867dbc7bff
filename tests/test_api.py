"""The Python API: docs/api.md executed block by block, its documents equal to the commands'
stored outputs (tests/reference_outputs, written by `make demo` before the layout changed), the
doctests, recording_set against read_set, and an import structure without cycles or upward imports."""

import ast
import doctest
import importlib
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

import steerid
from steerid.io.yamlio import dump
from support import EXAMPLE, ROOT
from support.tolerance import differences, tuning_differences

REF = Path(__file__).parent / "reference_outputs"


def same(a, b, path=""):
    """Differences between two YAML documents beyond what another CPU explains (tests/support/tolerance.py)."""
    return differences(a, b, path)


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    """docs/api.md's blocks, run in order from the repository's root (figures to a temporary folder)."""
    text = (ROOT / "docs" / "api.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 4
    out = tmp_path_factory.mktemp("api")
    ns: dict = {}
    import os

    here = os.getcwd()
    os.chdir(ROOT)
    try:
        for b in blocks:
            exec(compile(b.replace('"api-figures', f'"{out}/api-figures'), "docs/api.md", "exec"), ns)
    finally:
        os.chdir(here)
    return ns, out


def _ref(name):
    return yaml.safe_load((REF / name).read_text())


@pytest.mark.slow
def test_the_walk_gives_what_the_commands_wrote(walk):
    ns, out = walk
    for var, ref in (
        ("motor", "example-motor.yaml"),
        ("load", "example-model.yaml"),
        ("diagnosis", "example-diagnosis.yaml"),
        ("bench", "bench-example-bench.yaml"),
    ):
        diff = same(yaml.safe_load(dump(ns[var].to_dict())), _ref(ref))  # per key, with tolerances
        assert not diff, f"{var}: " + "; ".join(diff[:10])
    doc_J = ns["load"].to_dict()["load"]["J"]  # the typed value is the document's figure
    assert ns["J"] == pytest.approx(doc_J["value"], rel=1e-5) and ns["J_std"] == pytest.approx(doc_J["std"], rel=1e-5)
    pid = yaml.safe_load(dump(ns["pid"].to_dict()))
    assert tuning_differences(pid, _ref("example-pid.yaml")) == []
    assert {p.name for p in ns["paths"]} >= {"tune-scenario.png", "tune-loop.png"}
    assert [f.get_label() for f in ns["figures"]] == [p.stem for p in ns["paths"]]  # plot() is what save() writes
    assert yaml.safe_load((out / "api-figures" / "pid.yaml").read_text()) == pid  # what the API wrote
    assert ns["diagnosis"].exit_code == 0 and "adequate" in ns["diagnosis"].summary()


@pytest.mark.slow
def test_a_result_hands_on_the_model_the_file_would(walk, tmp_path):
    ns, _ = walk
    from steerid.io.models import read_model

    path = ns["load"].to_yaml(tmp_path / "model.yaml")
    assert read_model(path) == ns["load"].model
    assert ns["motor"].model.motor == read_model(ns["motor"].to_yaml(tmp_path / "motor.yaml")).motor


@pytest.mark.slow
def test_recording_set_from_frames_fits_as_read_set():
    """The example's motor experiments as DataFrames: the same fit as from the files."""
    man = yaml.safe_load((EXAMPLE / "manifest.yaml").read_text())
    motor_kinds = {"speed-vs-voltage", "generator", "torque-arm", "breakaway", "motor-step"}
    exps = [e for e in man["experiments"] if e["kind"] in motor_kinds][:12]
    frames = {e["id"]: pd.read_csv(EXAMPLE / e["file"]) for e in exps}
    meta = [{k: v for k, v in e.items() if k != "file"} for e in exps]
    a = steerid.fit_motor(steerid.recording_set(frames, rig=man["rig"], experiments=meta, name=man["name"]))
    files = {**man, "experiments": exps}
    import tempfile

    with tempfile.TemporaryDirectory() as td:
        (Path(td) / "manifest.yaml").write_text(yaml.safe_dump(files))
        for e in exps:
            (Path(td) / e["file"]).parent.mkdir(parents=True, exist_ok=True)
            (Path(td) / e["file"]).write_bytes((EXAMPLE / e["file"]).read_bytes())
        b = steerid.fit_motor(steerid.read_set(td))
    assert same(a.to_dict()["motor"], b.to_dict()["motor"]) == []


def test_recording_set_checks_as_the_reader_does():
    from steerid.errors import InputError

    frames = {"sv": pd.DataFrame({"voltage_V": [1.0, 2.0], "speed_furlongs": [1.0, 2.0]})}
    with pytest.raises(InputError, match=r"<notebook>: experiment 'sv': column 'speed_furlongs'"):
        steerid.recording_set(frames, experiments=[{"id": "sv", "kind": "speed-vs-voltage"}])
    with pytest.raises(InputError, match="no frame for this experiment"):
        steerid.recording_set({}, experiments=[{"id": "sv", "kind": "speed-vs-voltage"}])
    frames = {"sv": pd.DataFrame({"voltage_V": [1.0, np.nan], "speed_rpm": [1.0, 2.0]})}
    with pytest.raises(InputError, match="row 2 .* is not a finite number"):
        steerid.recording_set(frames, experiments=[{"id": "sv", "kind": "speed-vs-voltage"}])


@pytest.mark.parametrize("module", ["steerid", "steerid.api", "steerid.io.recordings", "steerid.tune.linear"])
@pytest.mark.slow
def test_doctests(module, monkeypatch):
    monkeypatch.chdir(ROOT)
    res = doctest.testmod(importlib.import_module(module), optionflags=doctest.ELLIPSIS)
    assert res.failed == 0 and res.attempted > 0


# --- the import structure --------------------------------------------------------------------------
# layers from the bottom; a module may import its own layer's packages only as listed in ORDER
LAYERS = [
    {"errors", "version", "lazy", "jitcache", "models"},
    {"effects"},
    {"core"},
    {"io"},
    {"result"},
    {"motor", "load", "diagnosis", "tune", "bench", "simulation", "ingest", "compare", "nextexp"},
    {"api"},
    {"steps"},
    {"batch"},
    {"cli", "demo", "__main__", ""},
]
ORDER = {
    "load": {"motor"},
    "diagnosis": {"load"},
    "simulation": {"bench"},
    "nextexp": {"motor", "load"},
    "__main__": {"cli"},
    "": {"api", "version", "jitcache"},
}


def test_the_layout_document_names_every_layer_and_module():
    """docs/layout.md's table: each row's packages are that layer's (LAYERS), and every module of the shared
    packages (models, core, io) is named in its package's row."""
    table = {}
    for row in re.findall(r"^\| (\d+) \| (.*?) \| (.*) \|$", (ROOT / "docs" / "layout.md").read_text(), re.M):
        table[int(row[0])] = (set(re.findall(r"`([^`]+)`", row[1])), set(re.findall(r"`([^`]+)`", row[2])))
    assert sorted(table) == list(range(len(LAYERS)))
    for i, names in enumerate(LAYERS):
        assert table[i][0] == names - {""}, (i, table[i][0] ^ (names - {""}))
    for pkg in ("models", "core", "io"):
        row = next(i for i, names in enumerate(LAYERS) if pkg in names)
        modules = {p.stem for p in (ROOT / "steerid" / pkg).glob("*.py") if p.stem != "__init__"}
        missing = modules - table[row][1]
        assert not missing, f"docs/layout.md's row of {pkg} does not name {sorted(missing)}"


def _graph():
    """(module, imported module, name) of every import inside steerid, relative imports resolved; a name
    that is a module of its own (``from .. import effects``) is that module."""
    pkg = ROOT / "steerid"
    mods = {
        ".".join(p.relative_to(pkg).with_suffix("").parts).removesuffix(".__init__").removesuffix("__init__")
        for p in pkg.rglob("*.py")
    }
    edges = []
    for p in pkg.rglob("*.py"):
        parts = list(p.relative_to(pkg).with_suffix("").parts)
        is_init = parts[-1] == "__init__"
        mod = parts[:-1] if is_init else parts
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level:
                base = mod if is_init else mod[:-1]
                base = base[: len(base) - (node.level - 1)]
                target = base + (node.module.split(".") if node.module else [])
                for a in node.names:
                    sub = ".".join(target + [a.name])
                    edges.append((".".join(mod), sub if sub in mods else ".".join(target), a.name))
            elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("steerid"):
                for a in node.names:
                    edges.append((".".join(mod), node.module[len("steerid.") :] if "." in node.module else "", a.name))
    return edges


def _top(m: str) -> str:
    return m.split(".")[0] if m else ""


def test_no_upward_imports_no_private_names_across_packages_no_cycles():
    layer = {name: i for i, names in enumerate(LAYERS) for name in names}
    bad = []
    pk_edges = set()
    for src, dst, name in _graph():
        a, b = _top(src), _top(dst)
        if a == b:
            continue
        pk_edges.add((a, b))
        if (layer[b] > layer[a] and b not in ORDER.get(a, set())) or (
            layer[b] == layer[a] and b not in ORDER.get(a, set())
        ):
            bad.append(f"steerid.{src} imports steerid.{dst} (layer {layer[b]} from {layer[a]})")
        if name.startswith("_") and not name.startswith("__"):
            bad.append(f"steerid.{src} imports the private {name} of steerid.{dst}")
    assert not bad, "\n".join(bad)
    # and no cycle between modules (relative imports resolved to modules)
    mods = {
        ".".join(p.relative_to(ROOT / "steerid").with_suffix("").parts).removesuffix(".__init__")
        for p in (ROOT / "steerid").rglob("*.py")
    }
    g: dict = {}
    for src, dst, name in _graph():
        t = f"{dst}.{name}" if f"{dst}.{name}" in mods else dst
        if t in mods and t != src:
            g.setdefault(src, set()).add(t)
    state: dict = {}

    def visit(m, stack):
        state[m] = 1
        for n in g.get(m, ()):
            if state.get(n) == 1:
                raise AssertionError("import cycle: " + " -> ".join(stack + [m, n]))
            if n not in state:
                visit(n, stack + [m])
        state[m] = 2

    for m in sorted(g):
        if m not in state:
            visit(m, [])


def test_the_python_api_runs_blas_on_one_thread_unless_the_user_chose():
    """From Python numpy is loaded before steerid can set the BLAS variables the command line sets: the steps
    limit BLAS to one thread while they run (two BLAS threads beside steerid's two made diagnose on EMPS 25 s
    instead of 16 s), and leave a user's own choice alone."""
    import os
    import subprocess
    import sys

    code = (
        "from threadpoolctl import threadpool_info\n"
        "from steerid import api\n"
        "def blas():\n"
        "    return max([i['num_threads'] for i in threadpool_info() if i['user_api'] == 'blas'] or [0])\n"
        "seen = []\n"
        "@api._warns\n"
        "def step():\n"
        "    seen.append(blas())\n"
        "    class R:\n"
        "        warnings = ()\n"
        "    return R()\n"
        "step()\n"
        "print(seen[0], blas())\n"
    )
    env = {
        k: v for k, v in os.environ.items() if k not in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
    }
    inside, outside = map(
        int,
        subprocess.run(
            [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True, cwd=ROOT
        ).stdout.split(),
    )
    assert inside == 1
    if (os.cpu_count() or 1) > 1:
        assert outside > 1  # (the test would pass on a machine that never had more)
    env["OPENBLAS_NUM_THREADS"] = "2"
    inside, _ = map(
        int,
        subprocess.run(
            [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True, cwd=ROOT
        ).stdout.split(),
    )
    assert inside == 2 or (os.cpu_count() or 1) == 1
    for name in ("fit_motor", "fit_load", "diagnose", "tune_pid", "calibrate_bench", "compare"):
        assert hasattr(getattr(steerid, name), "__wrapped__"), name
