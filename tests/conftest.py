import shutil
from pathlib import Path

import pytest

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
