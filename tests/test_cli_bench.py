"""calibrate-bench and the bench kinds of simulate on the command line (docs/cli.md)."""

import pytest
import shutil

import yaml

from support.tolerance import set_differences
from support import BENCH_EXAMPLE, CONFIGS, EXAMPLE
from support.commands import run


@pytest.mark.slow
def test_calibrate_bench_writes_the_contract_keys_and_figures(tmp_path):
    out = tmp_path / "bench.yaml"
    p = run("calibrate-bench", BENCH_EXAMPLE, "-o", out, "--report", tmp_path / "fig")
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(out.read_text())
    ic, dc = doc["inertia_compensation"], doc["delay_compensation"]
    assert isinstance(ic["mass_kg"], float) and isinstance(dc["delay_ms"], float)
    # the example's bench: 205 kg; the optimum of its criteria is within a few kg, both ways
    assert 195 < ic["mass_kg"] < 212 and abs(ic["from_model"]["mass_kg"] - ic["mass_kg"]) < 5
    assert abs(dc["from_model"]["delay_ms"] - dc["delay_ms"]) < 0.5
    assert [r["frequency_Hz"] for r in dc["table"]] == [0.5 * i for i in range(1, 10)]
    assert all(isinstance(r["delay_ms"], float) for r in dc["table"])
    rows = doc["ratio"]["table"]
    assert len(rows) > 50 and all(set(r) == {"steering_angle_deg", "ratio_mm_per_rad"} for r in rows)
    assert all(8.0 < r["ratio_mm_per_rad"] < 8.7 for r in rows)  # 8.3 mm/rad +- 3.5 %
    fb = {f["id"]: f for f in doc["feedback_sweeps"]}
    assert fb["feedback"]["measured"]["mean_pct"] > 25 and fb["feedback"]["simulated_with_pvc"]["max_pct"] < 10
    assert fb["feedback-pvc"]["measured"]["max_pct"] < 10
    names = sorted(f.name for f in (tmp_path / "fig").glob("[!.]*"))
    assert names == [
        "bench-delay-compensation.png",
        "bench-feedback-feedback-pvc.png",
        "bench-feedback-feedback.png",
        "bench-gff.png",
        "bench-inertia-compensation.png",
        "bench-optimum.png",
        "bench-ratio.png",
        "bench-tables.md",
        "index.html",
        "report-calibrate-bench.html",
    ]
    assert "table 3" in (tmp_path / "fig" / "bench-tables.md").read_text()


def test_calibrate_bench_without_bench_experiments_exits_1(tmp_path):
    out = tmp_path / "bench.yaml"
    p = run("calibrate-bench", EXAMPLE, "-o", out)
    assert p.returncode == 1 and "no bench experiments" in p.stderr and "Traceback" not in p.stderr
    assert not out.exists()


def test_calibrate_bench_bad_manifest_names_experiment_and_key(tmp_path):
    s = tmp_path / "set"
    shutil.copytree(BENCH_EXAMPLE, s)
    man = s / "manifest.yaml"
    doc = yaml.safe_load(man.read_text())
    del doc["experiments"][2]["compensation"]["delay_ms"]
    man.write_text(yaml.safe_dump(doc))
    p = run("calibrate-bench", s, "-o", tmp_path / "b.yaml")
    assert p.returncode == 2 and "experiment 'ic-160'" in p.stderr and "compensation.delay_ms" in p.stderr


@pytest.mark.slow
def test_shipped_bench_example_is_what_its_plan_gives(tmp_path):
    p = run("simulate", "--plan", CONFIGS / "bench-plan.yaml", "--out", tmp_path / "b")
    assert p.returncode == 0, p.stderr
    assert set_differences(BENCH_EXAMPLE, tmp_path / "b") == []  # within another CPU's rounding
