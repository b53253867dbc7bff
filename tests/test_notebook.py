"""The API as a notebook uses it: figures that show themselves, short reprs, warnings a notebook sees."""

import importlib
import warnings

import matplotlib.pyplot as plt
import pytest

import steerid
from support import CONFIGS, EXAMPLE
from support.commands import cli
from steerid.errors import SteeridWarning


@pytest.fixture(scope="module")
def fitted():
    """The example's motor fit and the warnings Python saw while it ran."""
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        res = steerid.fit_motor(EXAMPLE)
    return res, [w for w in seen if issubclass(w.category, SteeridWarning)]


@pytest.fixture(scope="module")
def motor(fitted):
    return fitted[0]


def test_plot_returns_open_figures_and_writes_nothing(motor, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    figs = motor.plot()
    try:
        assert figs and all(isinstance(f, plt.Figure) and plt.fignum_exists(f.number) for f in figs)
        assert [f.get_label() for f in figs][:2] == ["speed-vs-voltage", "generator"]
        assert list(tmp_path.iterdir()) == []  # nothing written, not even a folder
    finally:
        for f in figs:
            plt.close(f)


@pytest.mark.scorecard
def test_save_writes_the_figures_plot_returns(motor, tmp_path):
    paths = motor.save(tmp_path / "fig")
    assert [p.stem for p in paths][:2] == ["speed-vs-voltage", "generator"]
    assert all(p.is_file() and p.stat().st_size > 1000 for p in paths)
    with pytest.warns(DeprecationWarning, match="save"):
        assert motor.plot(tmp_path / "fig") == paths  # the old spelling still writes


def test_reprs_are_a_few_lines(motor):
    rset = steerid.read_set(EXAMPLE)
    assert len(repr(rset)) < 400 and repr(rset).startswith("<RecordingSet 'steerid-example")
    assert "motor-step 20" in repr(rset)
    assert len(repr(rset.recordings[0])) < 200
    assert "<table>" in rset._repr_html_() and rset._repr_html_().count("<tr>") == 36
    r = repr(motor)
    assert len(r.splitlines()) <= 12 and len(r) < 1500, r
    assert "K    =" in r and "warning: drive current limit detected" in r
    page = motor._repr_html_()
    assert "fit-motor" in page and "<th>value</th><th>std</th><th>unit</th>" in page
    figs = {k: (v, s, u) for k, v, s, u in motor.figures()}
    assert figs["motor.K"][2] == "rad_per_s_per_V" and figs["motor.K"][1] > 0
    assert "<td style='text-align:left'>motor.K</td>" in page and "<pre>" in page  # (the summary's alignment kept)
    assert len(repr(motor.value)) < 2000, len(repr(motor.value))


def test_warnings_reach_python_and_the_terminal_once(fitted, tmp_path):
    res, seen = fitted
    assert any("drive current limit detected" in str(w.message) for w in seen)
    assert len(seen) == len(res.warnings) and any("current limit" in w for w in res.warnings)  # and kept
    p = cli("fit-motor", str(EXAMPLE), "-o", str(tmp_path / "motor.yaml"))
    assert p.returncode == 0 and p.stderr.count("current limit detected") == 1, p.stderr


def test_compare_stays_the_function_beside_its_subpackage():
    """steerid.compare (the function) shares its name with the subpackage steerid.compare, which Python binds
    on the package once imported: a second call, or an import of the subpackage, must not turn it into it."""
    rset = steerid.read_set(EXAMPLE)
    model = steerid.load_model(CONFIGS / "example-model.yaml")
    first = steerid.compare(rset, model)
    importlib.import_module("steerid.compare.run")
    assert callable(steerid.compare) and steerid.compare(rset, model).step == first.step == "compare"
