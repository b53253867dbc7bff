"""steerid import keeps every channel's clock: absolute starts (TDMS wf_start_time, MDF group
timestamps, Parquet datetimes), MAT time vectors that do not start at 0, MAT matrix columns, German
units and thousands separators. The files are written with the libraries a bench uses (npTDMS,
asammdf, scipy, pandas), never through steerid's own exporters."""

import numpy as np
import pandas as pd
import pytest
import yaml

from steerid.io.recordings import read_set
from support.commands import cli as run

RIG = {"gear_ratio": 5.0, "encoder_counts_per_rev": 4096, "motor_resistance_ohm": 1.0, "voltage_limit_V": 24.0}
DT = 0.005
N = 200
T0 = np.datetime64("2026-03-10T09:00:00.000000", "us")
STEP_AT = 0.2  # the voltage steps at 0.2 s on the voltage channel's clock
LAG = 0.05  # the encoder channel starts 50 ms after the voltage channel


def _signals():
    """A voltage step and the motion it causes, each on its own channel clock: the encoder's first sample is
    LAG after the voltage's; the motion starts when the voltage steps (absolute time T0 + STEP_AT)."""
    tv = np.arange(N) * DT
    volts = np.where(tv >= STEP_AT - 1e-9, 6.0, 0.0)
    te = np.arange(N) * DT + LAG  # the encoder's samples on the voltage's clock
    counts = np.where(te >= STEP_AT - 1e-9, np.round((te - STEP_AT) * 2000.0), 0.0)
    return volts, counts


def _map(folder, source, columns, **extra):
    m = {
        "format": "steerid-import/1",
        "name": "clocks",
        "rig": RIG,
        "experiments": [{"id": "step", "kind": "motor-step", "source": source, "columns": columns, **extra}],
    }
    path = folder / "map.yaml"
    path.write_text(yaml.safe_dump(m, sort_keys=False))
    return path


def _first(t, v):
    return float(t[np.argmax(v > 0)])


def _recording(out):
    rs = read_set(out)
    return rs.recordings[0]


def _aligned(out, window_start):
    rec = _recording(out)
    t, u, th = rec.data["time"], rec.data["voltage"], rec.data["position"]
    assert t[0] == pytest.approx(0.0, abs=1e-12)
    assert _first(t, u) == pytest.approx(STEP_AT - window_start, abs=1e-9)
    assert _first(t, th) == pytest.approx(STEP_AT - window_start + DT, abs=1e-9)
    return rec


def test_tdms_start_times_are_kept_and_shown(tmp_path):
    nptdms = pytest.importorskip("nptdms")
    volts, counts = _signals()
    with nptdms.TdmsWriter(tmp_path / "run.tdms") as w:
        w.write_segment(
            [
                nptdms.ChannelObject(
                    "Drive",
                    "Voltage",
                    volts,
                    properties={"wf_start_time": T0, "wf_increment": DT, "wf_start_offset": 0.0, "unit_string": "V"},
                ),
                nptdms.ChannelObject(
                    "Encoder",
                    "Count",
                    counts,
                    properties={
                        "wf_start_time": T0 + np.timedelta64(int(LAG * 1e6), "us"),
                        "wf_increment": DT,
                        "wf_start_offset": 0.0,
                    },
                ),
            ]
        )
    p = run("import", "--list", tmp_path / "run.tdms")
    assert p.returncode == 0
    lines = {ln.split()[0]: ln for ln in p.stdout.splitlines()[2:]}
    assert "2026-03-10T09:00:00.000000000Z" in lines["Drive/Voltage"]
    assert "2026-03-10T09:00:00.050000000Z" in lines["Encoder/Count"]
    cols = {"voltage_V": {"channel": "Drive/Voltage"}, "position_counts": {"channel": "Encoder/Count"}}
    # before: both read as starting at 0 and were taken as one time base, the motion 50 ms early
    p = run("import", _map(tmp_path, "run.tdms", cols), "-o", tmp_path / "a")
    assert p.returncode == 2 and "different time bases" in p.stderr, p.stderr
    # resampled onto the encoder without a window: the encoder runs past the voltage's last sample
    p = run(
        "import",
        _map(tmp_path, "run.tdms", cols, resample={"to": "Encoder/Count", "method": "previous"}),
        "-o",
        tmp_path / "b",
    )
    assert p.returncode == 2 and "cut both with window_s" in p.stderr, p.stderr
    end = (N - 1) * DT
    path = _map(tmp_path, "run.tdms", cols, resample={"to": "Encoder/Count", "method": "previous"}, window_s=[LAG, end])
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    _aligned(tmp_path / "c", LAG)
    prov = yaml.safe_load((tmp_path / "c" / "manifest.yaml").read_text())["experiments"][0]["provenance"]
    assert prov["clock"]["channels"]["position_counts"]["offset_s"] == pytest.approx(LAG)
    assert prov["clock"]["channels"]["voltage_V"]["start"] == "2026-03-10T09:00:00.000000000Z"


def test_tdms_channel_with_and_without_a_start_is_an_error(tmp_path):
    nptdms = pytest.importorskip("nptdms")
    volts, counts = _signals()
    with nptdms.TdmsWriter(tmp_path / "run.tdms") as w:
        w.write_segment(
            [
                nptdms.ChannelObject("Drive", "Voltage", volts, properties={"wf_start_time": T0, "wf_increment": DT}),
                nptdms.ChannelObject("Encoder", "Count", counts, properties={"wf_increment": DT}),
            ]
        )
    cols = {"voltage_V": {"channel": "Drive/Voltage"}, "position_counts": {"channel": "Encoder/Count"}}
    p = run("import", _map(tmp_path, "run.tdms", cols), "-o", tmp_path / "a")
    assert p.returncode == 2 and "cannot be placed on one clock" in p.stderr and "Encoder/Count" in p.stderr


def test_mdf_groups_on_the_measurement_clock(tmp_path):
    asammdf = pytest.importorskip("asammdf")
    volts, counts = _signals()
    mdf = asammdf.MDF(version="4.10")
    tv = np.arange(N) * DT
    mdf.append([asammdf.Signal(volts, tv, name="Voltage", unit="V")])
    mdf.append([asammdf.Signal(counts, tv + LAG, name="Count")])
    mdf.save(tmp_path / "run.mf4", overwrite=True)
    p = run("import", "--list", tmp_path / "run.mf4")
    assert p.returncode == 0 and "Z" in p.stdout  # the measurement's start is shown
    cols = {"voltage_V": {"channel": "Voltage"}, "position_counts": {"channel": "Count"}}
    path = _map(tmp_path, "run.mf4", cols, resample={"to": "Count", "method": "previous"}, window_s=[LAG, (N - 1) * DT])
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    _aligned(tmp_path / "c", LAG)


@pytest.mark.parametrize("named", [False, True])
def test_parquet_datetime_index_is_the_time_base(tmp_path, named):
    pytest.importorskip("pyarrow")
    volts, counts = _signals()
    # both on one grid here: the encoder sampled at the voltage's instants
    tv = np.arange(N) * DT
    counts = np.where(tv >= STEP_AT + DT - 1e-9, np.round((tv - STEP_AT) * 2000.0), 0.0)
    idx = pd.date_range(
        "2026-03-10 09:00:00",
        periods=N,
        freq=f"{int(DT * 1000)}ms",
        tz="Europe/Berlin",
        name="stamp" if named else None,
    )
    pd.DataFrame({"u": volts, "enc": counts}, index=idx).to_parquet(tmp_path / "run.parquet")
    p = run("import", "--list", tmp_path / "run.parquet")
    assert p.returncode == 0, p.stderr
    assert "__index_level_0__" not in p.stdout and ("stamp" if named else "index") in p.stdout
    assert "2026-03-10T08:00:00.000000000Z" in p.stdout  # 09:00 in Berlin is 08:00 UTC
    path = _map(tmp_path, "run.parquet", {"voltage_V": {"channel": "u"}, "position_counts": {"channel": "enc"}})
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    _aligned(tmp_path / "c", 0.0)


def test_parquet_datetime_column_maps_as_time(tmp_path):
    pytest.importorskip("pyarrow")
    tv = np.arange(N) * DT
    stamps = pd.Timestamp("2026-03-10 09:00:00") + pd.to_timedelta(tv + 3.0, unit="s")
    pd.DataFrame({"when": stamps, "u": np.full(N, 2.0), "enc": np.arange(N, dtype=float)}).to_parquet(
        tmp_path / "run.parquet", index=False
    )
    path = _map(
        tmp_path,
        "run.parquet",
        {"time_s": {"channel": "when"}, "voltage_V": {"channel": "u"}, "position_counts": {"channel": "enc"}},
    )
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    t = _recording(tmp_path / "c").data["time"]
    np.testing.assert_allclose(t, tv, atol=1e-9)


def test_mat_time_vector_not_at_zero_and_matrix_columns(tmp_path):
    from scipy.io import savemat

    tv = np.arange(N) * DT + 12.5  # a logger that started its clock earlier
    volts = np.where(tv >= 12.5 + STEP_AT - 1e-9, 6.0, 0.0)
    counts = np.where(tv >= 12.5 + STEP_AT + DT - 1e-9, np.round((tv - 12.5 - STEP_AT) * 2000.0), 0.0)
    savemat(tmp_path / "run.mat", {"data": np.column_stack([tv, volts, counts])})
    p = run("import", "--list", tmp_path / "run.mat")
    assert p.returncode == 0 and "data(:,2)" in p.stdout, p.stdout
    path = _map(
        tmp_path,
        "run.mat",
        {
            "time_s": {"channel": "data(:,1)"},
            "voltage_V": {"channel": "data(:,2)"},
            "position_counts": {"channel": "data(:,3)"},
        },
    )
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    _aligned(tmp_path / "c", 0.0)
    prov = yaml.safe_load((tmp_path / "c" / "manifest.yaml").read_text())["experiments"][0]["provenance"]
    assert prov["clock"]["zero_s"] == pytest.approx(12.5)


def test_mat_structure_with_time_not_at_zero(tmp_path):
    from scipy.io import savemat

    tv = np.arange(N) * DT + 7.0
    volts = np.where(tv >= 7.0 + STEP_AT - 1e-9, 6.0, 0.0)
    counts = np.where(tv >= 7.0 + STEP_AT + DT - 1e-9, np.round((tv - 7.0 - STEP_AT) * 2000.0), 0.0)
    sig = np.array(
        [(volts.reshape(-1, 1), "u"), (counts.reshape(-1, 1), "enc")], dtype=[("values", object), ("label", object)]
    )
    savemat(tmp_path / "run.mat", {"log": {"time": tv.reshape(-1, 1), "signals": sig}})
    path = _map(tmp_path, "run.mat", {"voltage_V": {"channel": "log.u"}, "position_counts": {"channel": "log.enc"}})
    p = run("import", path, "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    _aligned(tmp_path / "c", 0.0)


def test_german_csv_with_u_per_min_and_thousands(tmp_path):
    (tmp_path / "sv.csv").write_text(
        "Spannung;Drehzahl\nV;U/min\n1,0;1.234,5\n2,0;2.469,0\n3,0;3.703,5\n", encoding="cp1252"
    )
    m = {
        "format": "steerid-import/1",
        "name": "german",
        "rig": RIG,
        "experiments": [
            {
                "id": "sv",
                "kind": "speed-vs-voltage",
                "source": "sv.csv",
                "columns": {"voltage_V": {"channel": "Spannung"}, "speed_rpm": {"channel": "Drehzahl"}},
            }
        ],
    }
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(m))
    p = run("import", tmp_path / "map.yaml", "-o", tmp_path / "c", "-q")
    assert p.returncode == 0, p.stderr
    rec = _recording(tmp_path / "c")
    np.testing.assert_allclose(rec.data["speed"], np.array([1234.5, 2469.0, 3703.5]) * 2 * np.pi / 60, rtol=1e-12)
    np.testing.assert_allclose(rec.data["voltage"], [1.0, 2.0, 3.0])


def test_thousands_separator_out_of_groups_is_an_error(tmp_path):
    from steerid.errors import InputError
    from steerid.ingest.textsrc import read_csv

    (tmp_path / "bad.csv").write_text("a;b\n1,5;1.000,0\n2,5;1.2345,0\n3,5;2.000,0\n")
    with pytest.raises(InputError, match="not a number under this file's marks"):
        read_csv(tmp_path / "bad.csv")
