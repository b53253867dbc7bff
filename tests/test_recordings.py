"""The reader against docs/recordings.md: conversions, and every rule that says 'error'."""

import math
import textwrap

import numpy as np
from pathlib import Path
import pytest

from steerid.errors import InputError
from steerid.io.recordings import read_set
from support import EMPS, EXAMPLE


def make_set(tmp_path, manifest: str, files: dict[str, str]):
    (tmp_path / "manifest.yaml").write_text(textwrap.dedent(manifest))
    for name, text in files.items():
        p = tmp_path / name
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(textwrap.dedent(text).lstrip())
    return tmp_path


GOOD_STEP = """
    time_ms,voltage_V,position_counts
    0,0,0
    1,5,0
    2,5,3
    3,5,10
"""

BASE = """
    format: steerid/1
    name: test set
    rig:
      gear_ratio: 5.0
      encoder_counts_per_rev: 4096
      motor_resistance_ohm: 2.0
      voltage_limit_V: 24
    experiments:
      - file: motor/step.csv
        kind: motor-step
"""


def expect_error(tmp_path, manifest, files, *fragments):
    make_set(tmp_path, manifest, files)
    with pytest.raises(InputError) as err:
        read_set(tmp_path)
    msg = str(err.value)
    for f in fragments:
        assert f in msg, f"{f!r} not in message: {msg}"
    return msg


# --- a good set and the conversions -------------------------------------------------------


def test_good_set_converts_to_si(tmp_path):
    make_set(tmp_path, BASE, {"motor/step.csv": GOOD_STEP})
    s = read_set(tmp_path / "manifest.yaml")
    r = s.recordings[0]
    assert r.id == "motor/step"  # default id: path without suffix
    assert np.allclose(r.t, [0, 1e-3, 2e-3, 3e-3])  # ms -> s
    assert np.allclose(r["position"], np.array([0, 0, 3, 10]) * 2 * math.pi / 4096)
    assert s.rig.gear_ratio == 5.0 and s.rig.axis == "rotary"


@pytest.mark.parametrize(
    "header,values,factor",
    [
        ("speed_rpm", [60.0], 2 * math.pi / 60),
        ("speed_rad_per_s", [3.0], 1.0),
        ("position_deg", [180.0], math.pi / 180),
        ("position_rev", [1.0], 2 * math.pi),
        ("position_rad", [2.0], 1.0),
    ],
)
def test_units(tmp_path, header, values, factor):
    qty = header.split("_")[0]
    man = BASE.replace("motor/step.csv\n        kind: motor-step", "motor/sv.csv\n        kind: speed-vs-voltage")
    other = "voltage_V" if qty != "voltage" else "speed_rpm"
    cols = f"{other},{header}\n1,{values[0]}\n"
    if qty == "position":
        man = man.replace("speed-vs-voltage", "generator")
        cols = f"time_s,voltage_V,{header}\n0,0,{values[0]}\n"
    make_set(tmp_path, man, {"motor/sv.csv": cols})
    r = read_set(tmp_path).recordings[0]
    assert r[qty][0] == pytest.approx(values[0] * factor)


def test_bench_units_and_unknown_keys_kept(tmp_path):
    man = """
        format: steerid/1
        name: bench
        experiments:
          - file: g.csv
            kind: guidance-sweep
            virtual_stiffness_N_per_mm: 400
            compensation: {inertia_mass_kg: 0, delay_ms: 0}
            vehicle_speed_kmh: 30
            my_own_key: kept
    """
    data = "time_s,steering_angle_deg,rack_position_mm,force_ref_kN,force_meas_N\n0,90,2,1.5,1400\n0.1,91,3,1.6,1500\n"
    make_set(tmp_path, man, {"g.csv": data})
    r = read_set(tmp_path).recordings[0]
    assert r["rack_position"][0] == pytest.approx(2e-3)
    assert r["force_ref"][0] == pytest.approx(1500.0)
    assert r["steering_angle"][0] == pytest.approx(math.pi / 2)
    assert r.keys["my_own_key"] == "kept" and r.keys["vehicle_speed_kmh"] == 30


def test_non_uniform_time_is_accepted(tmp_path):
    data = "time_s,voltage_V,position_rad\n0,0,0\n0.001,1,0\n0.0023,1,0.1\n0.0029,1,0.2\n"
    make_set(tmp_path, BASE, {"motor/step.csv": data})
    assert len(read_set(tmp_path).recordings[0]) == 4


def test_shipped_sets_read():
    ex = read_set(EXAMPLE)
    assert {
        "speed-vs-voltage",
        "generator",
        "torque-arm",
        "breakaway",
        "motor-step",
        "open-loop-step",
        "loaded-breakaway",
        "closed-loop",
    } <= ex.kinds()
    cl = ex.of_kind("closed-loop")[0]
    assert cl.controller.rate_hz == 20
    emps = read_set(EMPS)
    assert emps.rig.linear
    est = emps.by_id("estimation")
    assert len(est) == 24841 and est.has("force") and est.has("reference")


# --- manifest rules: the message names manifest, experiment and key ------------------------


@pytest.mark.parametrize("key", ["format", "name", "experiments"])
def test_missing_top_level_key(tmp_path, key):
    lines = [line for line in BASE.splitlines() if not line.strip().startswith(key + ":")]
    if key == "experiments":
        lines = [line for line in lines if "motor/step.csv" not in line and "kind:" not in line]
    expect_error(
        tmp_path,
        "\n".join(lines),
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        f"key '{key}'",
        "missing required key",
    )


@pytest.mark.parametrize("key", ["file", "kind"])
def test_missing_experiment_key(tmp_path, key):
    man = BASE + "      - file: motor/step.csv\n        kind: motor-step\n        id: second\n"
    if key == "file":
        man = man.replace(
            "      - file: motor/step.csv\n        kind: motor-step\n        id: second\n",
            "      - kind: motor-step\n        id: second\n",
        )
    else:
        man = man.replace("        kind: motor-step\n        id: second\n", "        id: second\n")
    expect_error(
        tmp_path,
        man,
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "experiment '#2",
        f"key '{key}'",
        "missing required key",
    )


def test_unknown_format(tmp_path):
    expect_error(
        tmp_path,
        BASE.replace("steerid/1", "steerid/9"),
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "key 'format'",
        "unknown format 'steerid/9'",
    )


def test_unknown_kind(tmp_path):
    expect_error(
        tmp_path,
        BASE.replace("kind: motor-step", "kind: motor-stepp"),
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "experiment 'motor/step'",
        "key 'kind'",
        "unknown kind 'motor-stepp'",
    )


def test_missing_file(tmp_path):
    expect_error(tmp_path, BASE, {}, "manifest.yaml", "experiment 'motor/step'", "key 'file'", "does not exist")


def test_id_used_twice(tmp_path):
    man = BASE + "        id: a\n      - file: motor/step.csv\n        kind: motor-step\n        id: a\n"
    expect_error(
        tmp_path, man, {"motor/step.csv": GOOD_STEP}, "manifest.yaml", "experiment 'a'", "key 'id'", "used twice"
    )


def test_missing_kind_key(tmp_path):
    man = BASE.replace("motor/step.csv\n        kind: motor-step", "motor/arm.csv\n        kind: torque-arm")
    expect_error(
        tmp_path,
        man,
        {"motor/arm.csv": "mass_kg,current_A\n0.1,1\n"},
        "manifest.yaml",
        "experiment 'motor/arm'",
        "key 'arm_length_m'",
        "missing required key",
    )


def test_missing_controller_gain(tmp_path):
    man = BASE.replace(
        "motor/step.csv\n        kind: motor-step",
        "cl.csv\n        kind: closed-loop\n        controller: {kp: 1, kd: 0, rate_hz: 20}",
    )
    expect_error(
        tmp_path,
        man,
        {"cl.csv": "time_s,reference_rad,position_counts,voltage_V\n0,0,0,0\n"},
        "manifest.yaml",
        "experiment 'cl'",
        "key 'controller.ki'",
        "missing required key",
    )


def test_counts_need_encoder_resolution(tmp_path):
    man = "\n".join(line for line in BASE.splitlines() if "encoder_counts_per_rev" not in line)
    expect_error(
        tmp_path,
        man,
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "experiment 'motor/step'",
        "step.csv",
        "column 'position_counts'",
        "rig.encoder_counts_per_rev",
    )


# --- data-file rules: the message names file, column and row ------------------------------


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", "", "abc"])
def test_non_finite_value(tmp_path, bad):
    data = f"time_s,voltage_V,position_counts\n0,0,0\n0.001,{bad},1\n0.002,5,2\n"
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": data},
        "manifest.yaml",
        "experiment 'motor/step'",
        "step.csv",
        "column 'voltage_V'",
        "row 2 (line 3)",
        "not a finite number",
    )


@pytest.mark.parametrize("times", [(0, 0.002, 0.001), (0, 0.001, 0.001)])
def test_time_not_increasing(tmp_path, times):
    data = "time_s,voltage_V,position_counts\n" + "".join(f"{t},1,0\n" for t in times)
    expect_error(
        tmp_path, BASE, {"motor/step.csv": data}, "step.csv", "column 'time_s'", "row 3 (line 4)", "does not increase"
    )


def test_unknown_quantity(tmp_path):
    data = "time_s,voltage_V,position_counts,temperature_C\n0,0,0,20\n"
    expect_error(tmp_path, BASE, {"motor/step.csv": data}, "step.csv", "column 'temperature_C'", "unknown quantity")


def test_unknown_unit(tmp_path):
    data = "time_s,voltage_mV,position_counts\n0,0,0\n"
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": data},
        "step.csv",
        "column 'voltage_mV'",
        "unknown unit 'mV' for quantity 'voltage'",
        "accepted: V",
    )


def test_length_on_rotary_axis(tmp_path):
    data = "time_s,voltage_V,position_mm\n0,0,0\n"
    expect_error(tmp_path, BASE, {"motor/step.csv": data}, "column 'position_mm'", "rotary")


def test_kind_needs_columns(tmp_path):
    data = "time_s,voltage_V\n0,0\n"
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": data},
        "experiment 'motor/step'",
        "step.csv",
        "kind motor-step needs column(s) position_<unit>",
    )


def test_empty_file(tmp_path):
    expect_error(tmp_path, BASE, {"motor/step.csv": "time_s,voltage_V,position_counts\n"}, "step.csv", "no data rows")


def test_manifest_not_yaml(tmp_path):
    (tmp_path / "manifest.yaml").write_text("format: [unclosed\n")
    with pytest.raises(InputError, match="not valid YAML at line"):
        read_set(tmp_path)


# --- hostile input: each case the fuzzer found, with the message it now gives ---------


@pytest.mark.parametrize("file", ['"."', '"  "', "motor/..", '"/"'])
def test_a_file_that_names_no_file(tmp_path, file):
    expect_error(
        tmp_path,
        BASE.replace("file: motor/step.csv", f"file: {file}"),
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "key 'file'",
        "must be the path of a file",
    )


def test_a_kind_that_is_a_mapping(tmp_path):
    expect_error(
        tmp_path,
        BASE.replace("kind: motor-step", "kind: {a: 1}"),
        {"motor/step.csv": GOOD_STEP},
        "manifest.yaml",
        "experiment 'motor/step'",
        "key 'kind'",
        "unknown kind {'a': 1}",
    )


@pytest.mark.parametrize(
    "key,value",
    [
        ("gear_ratio", "1.0e+308"),
        ("motor_resistance_ohm", "1.0e+300"),
        ("encoder_counts_per_rev", "1.0e+12"),
        ("voltage_limit_V", "1.0e+9"),
    ],
)
def test_rig_facts_outside_any_rig(tmp_path, key, value):
    text = "\n".join(f"      {key}: {value}" if ln.strip().startswith(key + ":") else ln for ln in BASE.splitlines())
    expect_error(
        tmp_path, text, {"motor/step.csv": GOOD_STEP}, "manifest.yaml", f"key 'rig.{key}'", "outside any plausible rig"
    )


def test_an_arm_length_outside_any_rig(tmp_path):
    manifest = BASE.replace(
        """      - file: motor/step.csv
        kind: motor-step""",
        """      - file: motor/arm.csv
        kind: torque-arm
        arm_length_m: 1.0e+308""",
    )
    expect_error(
        tmp_path,
        manifest,
        {"motor/arm.csv": "mass_kg,current_A\n0.1,1\n0.2,2\n"},
        "experiment 'motor/arm'",
        "key 'arm_length_m'",
        "outside any plausible rig (at most 100)",
    )


@pytest.mark.parametrize("cell", ["1e308", "-1e300", "inf", "nan", "text", ""])
def test_a_cell_that_is_no_measurement(tmp_path, cell):
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": GOOD_STEP.replace("2,5,3", f"2,{cell},3")},
        "experiment 'motor/step'",
        "column 'voltage_V'",
        "row 3",
    )


def test_odd_files_get_a_clear_answer(tmp_path):
    """A BOM, CRLF line ends and trailing blank lines are read; a folder where the file should be, and
    bytes that are not UTF-8, are errors naming the experiment and the file."""
    for text in (
        "\ufeff" + GOOD_STEP.strip() + "\n",
        GOOD_STEP.strip().replace("\n", "\r\n") + "\r\n",
        GOOD_STEP.strip() + "\n\n\n",
    ):
        d = tmp_path / f"s{len(list(tmp_path.iterdir()))}"
        d.mkdir()
        make_set(d, BASE, {})
        (d / "motor").mkdir()
        (d / "motor" / "step.csv").write_bytes(text.encode("utf-8"))
        assert read_set(d).recordings[0].data["time"][-1] == pytest.approx(0.003)
    d = tmp_path / "folder"
    d.mkdir()
    make_set(d, BASE, {})
    (d / "motor" / "step.csv").mkdir(parents=True)
    with pytest.raises(
        InputError, match=r"experiment 'motor/step': key 'file': .*step.csv is a folder, not a data file"
    ):
        read_set(d)
    d = tmp_path / "latin"
    d.mkdir()
    make_set(d, BASE, {})
    (d / "motor").mkdir()
    (d / "motor" / "step.csv").write_bytes(b"time_ms,voltage_V,position_counts\n0,0,0\n1,5\xb5,0\n")
    with pytest.raises(InputError, match=r"experiment 'motor/step': file .*step.csv: not UTF-8 text"):
        read_set(d)


def test_a_row_with_more_fields_than_the_header(tmp_path):
    """pandas would drop the extra field with a warning; the reader names the line instead."""
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    expect_error(
        tmp_path / "a",
        BASE,
        {"motor/step.csv": GOOD_STEP.replace("0,0,0", "0,0,0,7")},
        "experiment 'motor/step'",
        "line 2 has 4 fields, the header 3",
    )
    expect_error(
        tmp_path / "b",
        BASE,
        {"motor/step.csv": GOOD_STEP.replace("2,5,3", "2,5,3,7")},
        "experiment 'motor/step'",
        "Expected 3 fields in line 4, saw 4",
    )


@pytest.mark.parametrize("key,value", [("encoder_counts_per_rev", "1.0e-320"), ("gear_ratio", "1.0e-9")])
def test_rig_facts_too_small_for_any_rig(tmp_path, key, value):
    text = "\n".join(f"      {key}: {value}" if ln.strip().startswith(key + ":") else ln for ln in BASE.splitlines())
    expect_error(tmp_path, text, {"motor/step.csv": GOOD_STEP}, f"key 'rig.{key}'", "at least")


def _same_sets(a, b):
    for x, y in zip(a.recordings, b.recordings, strict=True):
        assert x.columns == y.columns and x.data.keys() == y.data.keys(), x.id
        assert all(np.array_equal(x.data[k], y.data[k]) for k in x.data), x.id


def test_files_parsed_to_numbers_first_give_what_the_text_pass_gives(tmp_path, monkeypatch):
    import steerid.io.recordings as R

    example = Path(__file__).resolve().parents[1] / "recordings" / "example"
    monkeypatch.setattr(R, "PLAIN_MAX_BYTES", -1)  # pandas only
    fast = read_set(example)
    monkeypatch.setattr(R, "NUMERIC_FIRST_BYTES", R.MAX_FILE_BYTES)  # every file through the text pass
    slow = read_set(example)
    _same_sets(slow, fast)
    monkeypatch.setattr(R, "NUMERIC_FIRST_BYTES", 0)
    # a bad cell in a file parsed to numbers first is still named with its row and text
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": GOOD_STEP.replace("2,5,3", "2,five,3")},
        "column 'voltage_V'",
        "row 3",
        "'five'",
    )


def test_a_file_beyond_the_size_limit_is_refused_with_the_limit(tmp_path, monkeypatch):
    import steerid.io.recordings as R

    monkeypatch.setattr(R, "MAX_FILE_BYTES", 40)
    expect_error(
        tmp_path,
        BASE,
        {"motor/step.csv": GOOD_STEP + "4,5,20\n" * 10},
        "experiment 'motor/step'",
        "steerid reads data files of up to",
        "MiB",
    )


@pytest.mark.slow
@pytest.mark.scorecard
def test_ten_million_rows_read_in_bounded_memory_and_fit_load_names_its_limit(tmp_path):
    """A 10-million-row effort log (280 MB) reads in seconds under 1.5 GB; fit-load refuses it with its limit."""
    import subprocess
    import sys

    n = 10_000_000
    t = np.arange(n) / 1000.0
    import pyarrow as pa
    import pyarrow.csv as pcsv

    with open(tmp_path / "log.csv", "wb") as fh:  # (pyarrow's writer: 4 s where pandas' takes 39)
        fh.write(b"time_s,torque_N_m,position_counts\n")
        table = pa.table({"t": t, "q": np.round(np.sin(t) * 0.1, 6), "x": (t * 100).astype(np.int64)})
        pcsv.write_csv(table, fh, write_options=pcsv.WriteOptions(include_header=False))
    (tmp_path / "manifest.yaml").write_text(
        "format: steerid/1\nname: big\nrig: {encoder_counts_per_rev: 4096}\n"
        "experiments:\n  - {file: log.csv, kind: effort-log, id: big}\n"
    )
    code = (
        "import resource, sys; from steerid.io.recordings import read_set; r = read_set(sys.argv[1]); "
        "print(len(r.by_id('big')['time']), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"
    )
    p = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True, text=True)
    rows, peak_kb = map(int, p.stdout.split())
    assert rows == n and peak_kb < 1.5 * 2**20, p.stdout
    p = subprocess.run(
        [sys.executable, "-m", "steerid", "fit-load", str(tmp_path), "-o", str(tmp_path / "m.yaml")],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2 and "10,000,000 samples" in p.stderr and "at most 2,000,000" in p.stderr, p.stderr


def test_plain_files_read_by_numpy_give_what_pandas_gives(tmp_path, monkeypatch):
    """Small plain files are read without pandas (half a second of every command's start-up): the same
    doubles, bit for bit, on the shipped sets and on numbers of every magnitude and spelling; anything
    not plain (quotes, spaces, BOM, CRLF, blank lines, bad cells) still reads or is named as before."""
    import steerid.io.recordings as R

    root = Path(__file__).resolve().parents[1] / "recordings"
    rng = np.random.default_rng(7)
    x = rng.standard_normal((3000, 2)) * 10.0 ** rng.integers(-12, 12, (3000, 2))
    cells = [[repr(float(v)), f"{v:.6g}", f"{v:.3e}", f"{v:+.17g}"][i % 4] for i, v in enumerate(x.ravel())]
    rows = [",".join(cells[2 * i : 2 * i + 2]) for i in range(3000)]
    body = "\n".join(f"{0.001 * i!r},{r}" for i, r in enumerate(rows))
    for name in ("spaced", "quoted"):
        (tmp_path / name).mkdir()
    digits = tmp_path / "digits.csv"
    digits.write_text("time_s,voltage_V,position_rad\n" + body)
    by_numpy = R._read_plain(digits)
    by_pandas = R._read_frame(digits, dtype=np.float64, na_filter=False)
    assert list(by_numpy) == list(by_pandas.columns)
    assert all(np.array_equal(by_numpy[c], by_pandas[c].to_numpy()) for c in by_numpy)
    assert np.array_equal(by_numpy["voltage_V"], np.array([float(c) for c in cells[0::2]]))
    spaced = make_set(
        tmp_path / "spaced",
        BASE,
        {"motor/step.csv": "time_ms, voltage_V , position_counts\n0, 0,0\n1,5 ,0\n\n2,5,3\n3,5,10\n"},
    )
    quoted = make_set(
        tmp_path / "quoted",
        BASE,
        {"motor/step.csv": '"time_ms","voltage_V","position_counts"\n' + GOOD_STEP.strip().split("\n", 1)[1]},
    )
    for folder in (root / "example", root / "emps", spaced, quoted):
        plain = read_set(folder)
        monkeypatch.setattr(R, "PLAIN_MAX_BYTES", -1)
        _same_sets(plain, read_set(folder))
        monkeypatch.setattr(R, "PLAIN_MAX_BYTES", 8 << 20)
    assert read_set(spaced).recordings[0].data["voltage"].tolist() == [0.0, 5.0, 5.0, 5.0]
    assert R._read_plain(quoted / "motor" / "step.csv") is None


def test_a_command_that_reads_plain_files_imports_no_pandas():
    import subprocess
    import sys

    code = (
        "import sys, steerid, steerid.api, steerid.cli\n"
        "from steerid.io.recordings import read_set\n"
        f"read_set({str(EXAMPLE)!r})\n"
        "print('pandas' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
