"""steerid import: the shipped example exported to every format a bench writes, with the
libraries that write them (tests/support/exporters.py), imported back byte-identical; the rules' errors; the
listing of every format."""

import shutil
import sys

import numpy as np
import pytest
import yaml

from steerid.errors import InputError
from steerid.ingest.build import import_set
from support import EXAMPLE
from support.commands import cli as run
from support.exporters import FORMATS, example_experiments


@pytest.fixture(scope="module")
def example():
    return example_experiments(EXAMPLE)


@pytest.fixture(scope="module")
def exported(tmp_path_factory, example):
    """Every format written once: fmt -> (map path, map)."""
    man, exps = example
    root = tmp_path_factory.mktemp("exported")
    out = {}
    for fmt, fn in FORMATS.items():
        folder = root / fmt
        folder.mkdir()
        m = fn(folder, man, exps)
        path = folder / "map.yaml"
        path.write_text(yaml.safe_dump(m, sort_keys=False, allow_unicode=True))
        out[fmt] = (path, m)
    return out


def _export(tmp_path, exported, fmt):
    """A private copy of one format's export (for tests that change it)."""
    path, m = exported[fmt]
    folder = tmp_path / fmt
    shutil.copytree(path.parent, folder)
    return folder / "map.yaml", yaml.safe_load((folder / "map.yaml").read_text())


@pytest.mark.parametrize("fmt", list(FORMATS))
def test_every_format_round_trips_to_identical_csvs(tmp_path, example, exported, fmt):
    path, _ = exported[fmt]
    out, sim = import_set(path, tmp_path / "set")
    man, exps = example
    assert len(sim.experiments) == len(exps)
    for x in exps:
        f = x["entry"]["file"]
        assert (out / f).read_bytes() == (EXAMPLE / f).read_bytes(), f"{fmt}: {f}"
    doc = yaml.safe_load((out / "manifest.yaml").read_text())
    prov = doc["experiments"][0]["provenance"]
    assert prov["source"] and len(prov["sha256"]) == 64 and prov["channels"]
    assert doc["rig"] == man["rig"]


@pytest.mark.slow
def test_fit_motor_on_an_imported_set_gives_the_same_motor_constants(tmp_path, exported, example_motor_fit):
    from steerid.motor.fit import fit_motor
    from steerid.io.recordings import read_set

    path, _ = exported["tdms"]
    p = run("import", path, "-o", tmp_path / "set")
    assert p.returncode == 0, p.stderr
    assert "wrote 35 experiments" in p.stdout
    res = fit_motor(read_set(tmp_path / "set"))
    from dataclasses import asdict

    np.testing.assert_equal(asdict(res.motor), asdict(example_motor_fit.motor))  # nan where both are nan
    np.testing.assert_equal(res.std, example_motor_fit.std)


@pytest.mark.parametrize(
    "fmt,expect",
    [
        ("tdms", ["exp6/Voltage", "V", "1000 Hz", "waveform"]),
        ("mf4", ["Voltage@6", "Position@6", "counts", "group 6"]),
        ("mdf3", ["Voltage@6", "counts"]),
        ("mat-v5-plain", ["variables:", "e6  struct", "e6.voltage", "[401]"]),
        (
            "mat-v5-structures",
            ["Simulink structure with time", "dSPACE structure with time", "S6.Voltage", "D7.Y.Voltage", "S6.time"],
        ),
        ("mat-v7.3", ["mat (v7.3)", "e6.position"]),
        ("parquet", ["Voltage", "V", "no time of its own"]),
        ("lvm", ["lvm", "Voltage", "X_Value column", "1000 Hz"]),
        ("csv-units-row", ["Time", "Voltage", "V", "counts"]),
        ("csv-semicolon", ["voltage_V", "position_counts"]),
        ("csv-tab", ["Voltage", "V"]),
    ],
)
def test_list_shows_what_a_map_must_write(exported, fmt, expect):
    path, m = exported[fmt]
    src = path.parent / m["experiments"][6]["source"]
    p = run("import", "--list", src)
    assert p.returncode == 0, p.stderr
    for word in expect:
        assert word in p.stdout, (word, p.stdout[:2000])
    assert "channel (as the map writes it)" in p.stdout and "samples" in p.stdout
    # the listing is what was asked for: -q keeps it (and drops nothing else, there is nothing else)
    quiet = run("import", "--list", src, "-q")
    assert quiet.returncode == 0 and quiet.stdout == p.stdout, quiet.stderr


def _one(tmp_path, exported, fmt, k=6, **change):
    """A map of experiment k alone, with keys changed."""
    path, m = _export(tmp_path, exported, fmt)
    e = {**m["experiments"][k], **change}
    m["experiments"] = [e]
    path.write_text(yaml.safe_dump(m, sort_keys=False, allow_unicode=True))
    return path, e


def test_a_long_run_is_cut_by_window_and_two_time_bases_need_resample(tmp_path):
    """One TDMS run at 1 kHz with two steps, the encoder logged at 500 Hz in another group."""
    from nptdms import ChannelObject, TdmsWriter

    t = np.arange(0, 10, 1e-3)
    v = np.where((t >= 2) & (t < 5), 6.0, 0.0) + np.where(t >= 7, -6.0, 0.0)
    pos = np.cumsum(v) * 1e-3 * 100
    src = tmp_path / "run.tdms"
    with TdmsWriter(src) as w:
        w.write_segment(
            [
                ChannelObject(
                    "Drive", "Voltage", v, properties={"wf_increment": 1e-3, "wf_start_offset": 0.0, "unit_string": "V"}
                ),
                ChannelObject(
                    "Encoder",
                    "Count",
                    np.floor(pos[::2]),
                    properties={"wf_increment": 2e-3, "wf_start_offset": 0.0, "unit_string": "counts"},
                ),
            ]
        )
    exp = {
        "kind": "motor-step",
        "source": "run.tdms",
        "columns": {"voltage_V": {"channel": "Drive/Voltage"}, "position_counts": {"channel": "Encoder/Count"}},
    }
    doc = {
        "format": "steerid-import/1",
        "name": "long run",
        "rig": {"encoder_counts_per_rev": 4096},
        "experiments": [{"id": "step-a", **exp, "window_s": [1.5, 4.5]}],
    }
    mp = tmp_path / "map.yaml"
    mp.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(InputError, match=r"'Drive/Voltage' .*and 'Encoder/Count' .* different time bases.*resample"):
        import_set(mp, tmp_path / "set")
    assert not (tmp_path / "set").exists()
    doc["experiments"] = [
        {"id": "step-a", **exp, "window_s": [1.5, 4.5], "resample": {"to": "Encoder/Count", "method": "previous"}},
        {"id": "step-b", **exp, "window_s": [6.5, 9.5], "resample": {"to": "Encoder/Count", "method": "previous"}},
    ]
    mp.write_text(yaml.safe_dump(doc, sort_keys=False))
    out, sim = import_set(mp, tmp_path / "set")
    a = sim.experiments[0].columns
    assert a["time_s"][0] == 0.0 and a["time_s"][-1] == pytest.approx(3.0)
    assert np.all(np.diff(a["time_s"]) == pytest.approx(2e-3))  # onto the encoder's 500 Hz
    k = np.searchsorted(a["time_s"], 0.5)  # the step at 2.0 s = 0.5 s re-based
    assert a["voltage_V"][k - 1] == 0.0 and a["voltage_V"][k] == 6.0
    assert sim.experiments[1].columns["voltage_V"][-1] == -6.0
    man = yaml.safe_load((out / "manifest.yaml").read_text())
    assert man["experiments"][0]["provenance"]["resample"] == {"to": "Encoder/Count", "method": "previous"}
    assert man["experiments"][1]["provenance"]["window_s"] == [6.5, 9.5]
    # a window outside the record
    doc["experiments"][1]["window_s"] = [8.0, 12.0]
    mp.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.raises(InputError, match=r"experiment 'step-b': key 'window_s': \[8, 12\] s is outside the record"):
        import_set(mp, tmp_path / "set2")
    assert not (tmp_path / "set2").exists()


def test_a_unit_that_disagrees_is_an_error_unless_scale_is_given(tmp_path, exported):
    path, m = _export(tmp_path, exported, "csv-units-row")
    src = path.parent / m["experiments"][6]["source"]
    text = src.read_text().splitlines()
    text[1] = text[1].replace(",V,", ",mV,")
    src.write_text("\n".join(text) + "\n")
    m["experiments"] = [m["experiments"][6]]
    path.write_text(yaml.safe_dump(m))
    p = run("import", path, "-o", tmp_path / "set")
    assert p.returncode == 2
    assert "channel 'Voltage' states unit 'mV', the target column 'voltage_V' is in 'V'" in p.stderr
    assert "experiment 'step-02p0V-1'" in p.stderr and str(path) in p.stderr
    m["experiments"][0]["columns"]["voltage_V"]["scale"] = 1.0  # the user says so
    path.write_text(yaml.safe_dump(m))
    assert run("import", path, "-o", tmp_path / "set").returncode == 0


def test_a_missing_channel_names_map_experiment_and_channel(tmp_path, exported):
    path, m = _export(tmp_path, exported, "tdms")
    m["experiments"][6]["columns"]["voltage_V"]["channel"] = "exp6/Voltag"
    path.write_text(yaml.safe_dump(m))
    p = run("import", path, "-o", tmp_path / "set")
    assert p.returncode == 2 and "Traceback" not in p.stderr
    assert "experiment 'step-02p0V-1': key 'columns.voltage_V': channel 'exp6/Voltag' is not in" in p.stderr
    assert "did you mean 'exp6/Voltage'" in p.stderr
    assert not (tmp_path / "set").exists()


def test_a_missing_reader_names_the_extra(tmp_path, exported, monkeypatch):
    path, _ = exported["tdms"]
    path73, _ = exported["mat-v7.3"]
    monkeypatch.setitem(sys.modules, "nptdms", None)  # as if npTDMS were not installed
    with pytest.raises(InputError, match=r"pip install 'steerid\[tdms\]'"):
        import_set(path, tmp_path / "set")
    monkeypatch.setitem(sys.modules, "h5py", None)
    path = path73
    with pytest.raises(InputError, match=r"steerid\[mat73\]"):
        import_set(path, tmp_path / "set2")


@pytest.mark.parametrize(
    "change,message",
    [
        ({"format": "steerid-import/2"}, "key 'format': must be 'steerid-import/1'"),
        ({"experiments": []}, "key 'experiments': a non-empty list"),
    ],
)
def test_map_errors_name_the_key(tmp_path, exported, change, message):
    path, m = _export(tmp_path, exported, "csv-semicolon")
    m.update(change)
    path.write_text(yaml.safe_dump(m))
    p = run("import", path, "-o", tmp_path / "set")
    assert p.returncode == 2 and message in p.stderr, p.stderr


@pytest.mark.parametrize(
    "change,message",
    [
        ({"kind": "motor-stepp"}, "key 'kind': 'motor-stepp' is not a kind"),
        ({"columns": {"voltage_volt": {"channel": "Voltage"}}}, "key 'columns.voltage_volt': unknown unit 'volt'"),
        ({"window_s": [3, 1]}, "key 'window_s': the start 3 s must be before the end 1 s"),
        ({"source": "nowhere.csv"}, "source file"),
        ({"resample": {"to": "Time", "method": "cubic"}}, "key 'resample'"),
    ],
)
def test_experiment_errors_name_experiment_and_key(tmp_path, exported, change, message):
    path, e = _one(tmp_path, exported, "csv-units-row", **change)
    p = run("import", path, "-o", tmp_path / "set")
    assert p.returncode == 2 and message in p.stderr and f"experiment '{e['id']}'" in p.stderr, p.stderr
    assert not (tmp_path / "set").exists()


def test_import_replaces_a_set_whole_and_needs_an_output(tmp_path, exported):
    path, _ = exported["parquet"]
    out = tmp_path / "set"
    out.mkdir()
    (out / "stale.csv").write_text("old")
    p = run("import", path, "-o", out, "-q")  # a folder steerid did not write: refused, untouched
    assert p.returncode == 2 and "did not write (stale.csv)" in p.stderr and (out / "stale.csv").read_text() == "old"
    (out / "stale.csv").unlink()
    assert run("import", path, "-o", out, "-q").returncode == 0  # empty: written, marked
    (out / "stale.csv").write_text("old")  # beside steerid's own files
    assert run("import", path, "-o", out, "-q").returncode == 0  # marked: replaced whole
    assert not (out / "stale.csv").exists() and (out / "manifest.yaml").is_file() and (out / ".steerid").is_file()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".set")]  # no staging left behind
    p = run("import", path)
    assert p.returncode == 2 and "-o/--out" in p.stderr
    shutil.rmtree(out)


def test_the_python_api_imports_a_set_as_the_command_does(tmp_path, exported):
    """steerid.import_set: the set written and read back, the same files as `steerid import`."""
    import steerid

    path, _ = exported[next(iter(FORMATS))]
    rs = steerid.import_set(path, tmp_path / "api")
    p = run("import", path, "-o", tmp_path / "cli", "-q")
    assert p.returncode == 0, p.stderr
    assert sorted(r.id for r in rs.recordings) == sorted(r.id for r in steerid.read_set(tmp_path / "cli").recordings)
    for f in (tmp_path / "cli").rglob("*.csv"):
        assert (tmp_path / "api" / f.relative_to(tmp_path / "cli")).read_bytes() == f.read_bytes()


@pytest.mark.slow
def test_import_report_shows_each_channel_as_mapped_and_the_signals_read_back(tmp_path, exported):
    """--report: the page names each experiment's source and every column's channel (with its stated unit and
    the map's conversion), one figure per kind; a report folder inside the set it replaces is refused first."""
    path, m = exported["csv-units-row"]
    p = run("import", path, "-o", tmp_path / "set", "--report", tmp_path / "set" / "fig")
    assert p.returncode == 2 and "inside the set's folder" in p.stderr and not (tmp_path / "set").exists(), p.stderr
    p = run("import", path, "-o", tmp_path / "set", "--report", tmp_path / "fig")
    assert p.returncode == 0, p.stderr
    page = (tmp_path / "fig" / "index.html").read_text()
    e = m["experiments"][0]
    assert f"{e['id']} ({e['kind']}) from" in page
    for target, spec in e["columns"].items():
        channel = spec if isinstance(spec, str) else spec["channel"]
        assert f"{target} &lt;- &#x27;{channel}&#x27;" in page or f"{target} <- '{channel}'" in page, target
    kinds = {x["kind"] for x in m["experiments"]}
    assert sorted(f.stem for f in (tmp_path / "fig").glob("*.png")) == sorted(kinds)
