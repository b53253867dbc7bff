"""The test suite's helpers (no tests here): the repository's paths, the one way to run a command
(:mod:`support.commands`), the independent reference simulators and the scorecards' judges.

Test modules import from here, never from one another."""

import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "recordings" / "example"
BENCH_EXAMPLE = ROOT / "recordings" / "bench-example"
EMPS = ROOT / "recordings" / "emps"
CONFIGS = ROOT / "configs"


def subset(src: Path, dst: Path, ids) -> Path:
    """A copy of the recording set ``src`` at ``dst`` with only the experiments ``ids`` (files and manifest)."""
    import yaml

    man = yaml.safe_load((src / "manifest.yaml").read_text())
    man["experiments"] = [e for e in man["experiments"] if e["id"] in set(ids)]
    assert len(man["experiments"]) == len(set(ids)), f"{src}: not every one of {sorted(ids)} is in it"
    for e in man["experiments"]:
        (dst / e["file"]).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src / e["file"], dst / e["file"])
    (dst / "manifest.yaml").write_text(yaml.safe_dump(man, sort_keys=False))
    return dst
