"""Output folders that are never someone else's (docs/cli.md, "Output folders"): every command
refuses, with exit 2 naming it and before anything is computed, a folder that holds files steerid
did not write, a folder holding an input of the same run, the current folder and its parents; a
file output that is an input, or a file steerid did not write. Two writers of one output: one
whole set, the other an error. Data files outside the set are refused."""

import os
import shutil
import signal
import subprocess
import sys
import time

import pytest
import yaml

from support.tolerance import set_differences
from support import BENCH_EXAMPLE, CONFIGS, EXAMPLE, ROOT
from support.commands import cli as run

MODEL = CONFIGS / "example-model.yaml"
PLAN = CONFIGS / "example-plan.yaml"


def _tree(folder):
    """Every file below ``folder`` with its bytes: what must stay untouched."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def _victim(tmp_path, name="victim"):
    v = tmp_path / name
    (v / "sub").mkdir(parents=True)
    (v / "notes.txt").write_text("my notes")
    (v / "sub" / "keep.txt").write_text("keep me")
    return v


def _commands(out):
    """Every command with ``out`` as its output folder (set, batch results or report)."""
    return {
        "simulate --out": ("simulate", "--model", MODEL, "--plan", PLAN, "--out", out),
        "simulate --report": (
            "simulate",
            "--model",
            MODEL,
            "--plan",
            PLAN,
            "--out",
            out.parent / "fresh-set",
            "--report",
            out,
        ),
        "fit-motor --report": ("fit-motor", EXAMPLE, "-o", out.parent / "m.yaml", "--report", out),
        "fit-load --report": ("fit-load", EXAMPLE, "--motor", MODEL, "-o", out.parent / "l.yaml", "--report", out),
        "diagnose --report": ("diagnose", EXAMPLE, "--model", MODEL, "-o", out.parent / "d.yaml", "--report", out),
        "tune-pid --report": ("tune-pid", "--model", MODEL, "-o", out.parent / "p.yaml", "--report", out),
        "calibrate-bench --report": ("calibrate-bench", BENCH_EXAMPLE, "-o", out.parent / "b.yaml", "--report", out),
        "batch -o": ("batch", EXAMPLE.parent / "example", "-o", out, "--workers", "1"),
    }


@pytest.mark.parametrize("command", list(_commands(ROOT)))
def test_a_folder_with_someone_elses_files_is_refused_untouched(tmp_path, command):
    v = _victim(tmp_path)
    before = _tree(v)
    p = run(*_commands(v)[command])
    assert p.returncode == 2, p.stdout + p.stderr
    assert str(v) in p.stderr and "did not write (notes.txt, sub)" in p.stderr, p.stderr
    assert _tree(v) == before and sorted(x.name for x in v.iterdir()) == ["notes.txt", "sub"]
    assert not (tmp_path / "fresh-set").exists()


def test_import_onto_the_maps_own_folder_is_refused(tmp_path):
    trap = tmp_path / "trap"
    trap.mkdir()
    (trap / "sv.csv").write_text("u,n\n1,100\n2,200\n3,300\n")
    m = {
        "format": "steerid-import/1",
        "name": "trap",
        "rig": {"voltage_limit_V": 24},
        "experiments": [
            {
                "id": "sv",
                "kind": "speed-vs-voltage",
                "source": "sv.csv",
                "columns": {"voltage_V": {"channel": "u"}, "speed_rpm": {"channel": "n"}},
            }
        ],
    }
    (trap / "map.yaml").write_text(yaml.safe_dump(m))
    before = _tree(trap)
    p = run("import", trap / "map.yaml", "-o", trap)
    assert p.returncode == 2 and "holds an input of this run" in p.stderr, p.stderr
    assert _tree(trap) == before
    # the source in a sub-folder of the output: refused too
    (trap / "raw").mkdir()
    shutil.move(trap / "sv.csv", trap / "raw" / "sv.csv")
    m["experiments"][0]["source"] = "trap/raw/sv.csv"
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(m))
    p = run("import", tmp_path / "map.yaml", "-o", trap / "raw")
    assert p.returncode == 2 and "holds an input of this run" in p.stderr, p.stderr
    # the current folder, and a parent of it
    cwd = os.getcwd()
    try:
        os.chdir(trap)
        for out in (".", "..", str(tmp_path)):
            p = run("import", trap / "map.yaml", "-o", out)
            assert p.returncode == 2 and "current folder or one of its parents" in p.stderr, (out, p.stderr)
    finally:
        os.chdir(cwd)
    assert (trap / "map.yaml").is_file() and (trap / "raw" / "sv.csv").is_file()
    # a new folder beside it is written, marked, and then replaced on the next run
    assert run("import", tmp_path / "map.yaml", "-o", tmp_path / "set", "-q").returncode == 0
    assert (tmp_path / "set" / ".steerid").is_file()
    assert run("import", tmp_path / "map.yaml", "-o", tmp_path / "set", "-q").returncode == 0


def test_the_shipped_recordings_folder_is_refused(tmp_path):
    recs = tmp_path / "recordings"
    shutil.copytree(ROOT / "recordings", recs)
    before = _tree(recs)
    for args in (
        ("simulate", "--model", MODEL, "--plan", PLAN, "--out", recs),
        ("batch", recs / "example", "-o", recs, "--workers", "1"),
    ):
        p = run(*args)
        assert p.returncode == 2, p.stderr
    assert _tree(recs) == before
    # a shipped set that steerid wrote carries the marker: regenerating it in place is allowed
    assert (ROOT / "recordings" / "example" / ".steerid").is_file()
    assert not (ROOT / "recordings" / "emps" / ".steerid").exists()  # imported by hand: never replaced


def test_batch_output_holding_its_input_is_refused(tmp_path):
    shutil.copytree(EXAMPLE, tmp_path / "recs" / "example")
    p = run("batch", tmp_path / "recs" / "example", "-o", tmp_path / "recs")
    assert p.returncode == 2 and "holds an input of this run" in p.stderr, p.stderr


def test_a_report_into_the_set_it_reads_is_refused(tmp_path):
    shutil.copytree(EXAMPLE, tmp_path / "example")
    before = _tree(tmp_path / "example")
    p = run("fit-motor", tmp_path / "example", "-o", tmp_path / "m.yaml", "--report", tmp_path / "example")
    assert p.returncode == 2 and "holds an input of this run" in p.stderr, p.stderr
    assert _tree(tmp_path / "example") == before


def test_a_file_output_that_is_an_input_or_not_steerids_is_refused(tmp_path):
    model = tmp_path / "model.yaml"
    shutil.copy(MODEL, model)
    before = model.read_bytes()
    p = run("tune-pid", "--model", model, "-o", model)
    assert p.returncode == 2 and "is an input of this run" in p.stderr, p.stderr
    assert model.read_bytes() == before
    mine = tmp_path / "results.yaml"
    mine.write_text("my: own file\n")
    p = run("tune-pid", "--model", model, "-o", mine)
    assert p.returncode == 2 and "steerid did not write it" in p.stderr, p.stderr
    assert mine.read_text() == "my: own file\n"
    p = run("tune-pid", "--model", model, "-o", tmp_path)
    assert p.returncode == 2 and "is a folder" in p.stderr, p.stderr


def _held(folder) -> bool:
    """True while some process holds a flock on ``folder`` (read from /proc/locks: probing with a lock of
    our own could itself refuse the writer)."""
    ino = os.stat(folder).st_ino
    try:
        lines = open("/proc/locks").read().splitlines()
    except OSError:
        pytest.skip("no /proc/locks")
    return any(
        ln.split()[1] == "FLOCK" and ln.split()[5].rsplit(":", 1)[-1] == str(ino) for ln in lines if len(ln.split()) > 5
    )


@pytest.mark.slow
def test_two_writers_of_one_set_one_whole_the_other_an_error(tmp_path):
    out = tmp_path / "set"
    cmd = [sys.executable, "-m", "steerid", "simulate", "--model", str(MODEL), "--plan", str(PLAN), "--out", str(out)]
    first = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=tmp_path)
    deadline = time.monotonic() + 60
    while not _held(tmp_path):
        assert first.poll() is None and time.monotonic() < deadline, "the first writer never took the lock"
        time.sleep(0.02)
    os.kill(first.pid, signal.SIGSTOP)  # the first writer paused while it holds the folder
    try:
        second = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, timeout=120)
    finally:
        os.kill(first.pid, signal.SIGCONT)
    assert first.wait(timeout=120) == 0, first.stderr.read()
    assert second.returncode == 2 and "another steerid process is writing there now" in second.stderr, second.stderr
    # the set is whole: it is the shipped example (to within another CPU's rounding)
    assert set_differences(EXAMPLE, out) == []
    assert not [p for p in tmp_path.iterdir() if ".steerid-" in p.name]


@pytest.mark.parametrize("entry", ["../outside.csv", "/etc/passwd", "link.csv", "loaded/../../outside.csv"])
def test_a_data_file_outside_the_set_is_refused(tmp_path, entry):
    s = tmp_path / "set"
    shutil.copytree(EXAMPLE, s)
    shutil.copy(EXAMPLE / "loaded" / "closed-loop.csv", tmp_path / "outside.csv")
    (s / "link.csv").symlink_to(tmp_path / "outside.csv")
    doc = yaml.safe_load((s / "manifest.yaml").read_text())
    doc["experiments"][-1]["file"] = entry
    (s / "manifest.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    p = run("fit-load", s, "--motor", MODEL, "-o", tmp_path / "m.yaml")
    assert p.returncode == 2 and "key 'file'" in p.stderr and repr(entry) in p.stderr, p.stderr
    assert "experiment 'closed-loop'" in p.stderr
    # batch neither reads it into its hash nor runs it
    p = run("batch", tmp_path / "set", "-o", tmp_path / "b", "--workers", "1", "--no-figures")
    assert p.returncode == 1 and "key 'file'" in (p.stdout + p.stderr + (tmp_path / "b" / "summary.md").read_text())


def test_a_folder_of_steerids_own_yaml_takes_its_figures(tmp_path):
    """`-o results/motor.yaml --report results`: a file with steerid's header is steerid's."""
    from steerid.errors import InputError
    from steerid.io.outputs import claim_dir

    r = tmp_path / "results"
    r.mkdir()
    (r / "motor.yaml").write_text("# steerid 0.1.0 fit-motor recordings/example/manifest.yaml\nmotor: {}\n")
    assert claim_dir(r, option="--report") == r
    (r / "motor-notes.yaml").write_text("motor: mine\n")
    with pytest.raises(InputError, match=r"did not write \(motor-notes.yaml\)"):
        claim_dir(r, option="--report")
