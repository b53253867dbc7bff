import os
import shutil
from pathlib import Path

import pytest
from hypothesis import settings

# The property tests are deterministic in `make test` and `make check` (CI must not fail on a draw
# no one can reproduce); `make fuzz` explores new draws (HYPOTHESIS_PROFILE=explore).
settings.register_profile("ci", derandomize=True, print_blob=True)
settings.register_profile("explore", derandomize=False, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "recordings" / "example"
BENCH_EXAMPLE = ROOT / "recordings" / "bench-example"
EMPS = ROOT / "recordings" / "emps"
CONFIGS = ROOT / "configs"


@pytest.fixture
def example_copy(tmp_path):
    dst = tmp_path / "example"
    shutil.copytree(EXAMPLE, dst)
    return dst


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


class Ran:
    """What a command run in-process gave: as subprocess.CompletedProcess (returncode, stdout, stderr)."""

    def __init__(self, result):
        self.returncode, self.stdout, self.stderr = result.exit_code, result.stdout, result.stderr


def cli(*args):
    """Run a steerid command in this process (Typer's CliRunner): the CLI's parsing, messages and exit
    status without a Python start-up per call. An exception that is not steerid's propagates."""
    from typer.testing import CliRunner
    from steerid.cli import app
    result = CliRunner().invoke(app, [str(a) for a in args], catch_exceptions=False)
    return Ran(result)


@pytest.fixture(scope="session")
def example_motor_fit():
    """fit_motor on the shipped example, once per session."""
    from steerid.motor.fit import fit_motor
    from steerid.io.recordings import read_set
    return fit_motor(read_set(EXAMPLE))
