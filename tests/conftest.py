import os
import shutil

import pytest
from hypothesis import settings

from support import EXAMPLE

# The property tests are deterministic in `make test` and `make check` (CI must not fail on a draw
# no one can reproduce); `make fuzz` explores new draws (HYPOTHESIS_PROFILE=explore).
settings.register_profile("ci", derandomize=True, print_blob=True)
settings.register_profile("explore", derandomize=False, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture
def example_copy(tmp_path):
    dst = tmp_path / "example"
    shutil.copytree(EXAMPLE, dst)
    return dst


@pytest.fixture(scope="session")
def example_motor_fit():
    """fit_motor on the shipped example, once per session."""
    from steerid.motor.fit import fit_motor
    from steerid.io.recordings import read_set

    return fit_motor(read_set(EXAMPLE))


@pytest.fixture(scope="module")
def motor_yaml(tmp_path_factory):
    """fit-motor run on the shipped example (by the command), once per module that asks."""
    from support.commands import run

    out = tmp_path_factory.mktemp("motor") / "motor.yaml"
    p = run("fit-motor", EXAMPLE, "-o", out, "-q")
    assert p.returncode == 0, p.stderr
    return out
