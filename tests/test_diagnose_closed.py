"""diagnose on a rig whose loaded experiments are closed-loop logs only (a steering column whose position loop stays
closed): the residual analysis then reads the closed-loop logs (they were left out as confounded by the feedback,
and a set of nothing else stopped diagnose with exit 3: min() of an empty sequence). Two logs of the reference
plant's own loop (tests/support/reference_effects.py, its original PID at 20 Hz with its trapezoidal profile)."""

import warnings

import pytest
import yaml

import steerid
from support.commands import run
from support.reference_sets import closed_loop_move, draw_plant, fit_written


def _set(tmp, cause, seed):
    plant = draw_plant(cause, seed)
    exps = [
        closed_loop_move(plant, "cl-a", [(0.0, 0.0), (0.3, 20.0), (4.3, -20.0), (8.3, 0.0)], 12.0, 0.0),
        closed_loop_move(plant, "cl-b", [(0.0, 5.0), (0.3, 30.0), (4.3, -10.0), (8.3, 5.0)], 12.0, 5.0),
    ]
    rs, folder, fit = fit_written(tmp, f"{cause or 'clean'}-{seed}", plant, exps)
    return plant, rs, folder, fit


@pytest.mark.parametrize("cause,seed", [("constant-load", 1), ("centering-spring", 2), ("gravity", 1)])
@pytest.mark.scorecard
def test_a_closed_loop_rig_gets_its_cause_named(tmp_path, cause, seed):
    """Measured: constant-load 0.0256 for 0.0256 (tie asymmetric-friction), the spring's stiffness and centre and
    gravity's torque and zero angle within 0.1 %."""
    plant, rs, _, fit = _set(tmp_path, cause, seed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        d = steerid.diagnose(rs, fit).to_dict()["diagnosis"]
    assert d["cause"] == cause, d["verdict"]
    for k, v in plant["truth"].items():
        assert d["parameters"][k] == pytest.approx(v, rel=0.05, abs=0.01 * abs(v) + 1e-9), k


@pytest.mark.slow
def test_a_clean_closed_loop_rig_is_adequate_from_the_files(tmp_path):
    """From the files, as a user runs it: fit-load's model.yaml, then `steerid diagnose` exits 0 with `none`."""
    _, _, folder, fit = _set(tmp_path, None, 1)
    model = tmp_path / "model.yaml"
    fit.to_yaml(model)
    p = run("diagnose", folder, "--model", model, "-o", tmp_path / "diagnosis.yaml", "-q")
    assert p.returncode == 0, p.stderr
    d = yaml.safe_load((tmp_path / "diagnosis.yaml").read_text())["diagnosis"]
    assert d["cause"] == "none" and d["effects"] == []


@pytest.mark.slow
def test_the_examples_closed_loop_log_beside_its_ramp_is_adequate(tmp_path):
    """The shipped example without its open-loop steps: one closed-loop log and the loaded break-away ramp. Held
    out whole, the log was predicted by a fit of the ramp alone and the verdict was `unexplained` (9 noise floors,
    no structure); its windows are now split as a single long log's, the ramp always in the fit: `none` (held-out
    RMS 0.00063 rad, noise floor 0.001)."""
    import shutil
    from support import EXAMPLE, ROOT

    folder = tmp_path / "closed-only"
    shutil.copytree(EXAMPLE, folder)
    man = yaml.safe_load((folder / "manifest.yaml").read_text())
    man["experiments"] = [e for e in man["experiments"] if e["kind"] != "open-loop-step"]
    (folder / "manifest.yaml").write_text(yaml.safe_dump(man, sort_keys=False))
    rs = steerid.read_set(folder)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = steerid.fit_load(rs, ROOT / "tests" / "reference_outputs" / "example-motor.yaml")
        d = steerid.diagnose(rs, fit).to_dict()["diagnosis"]
    assert d["cause"] == "none", d["verdict"]
    assert "beside break-away ramps" in d["gain"]["measure"]
