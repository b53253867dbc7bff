"""Signals the rig cannot have produced are refused by every reader (read_set, recording_set, import)
with the experiment, column, peak and row, and the likely cause: a voltage in mV, a current in mA, a
position in other units than its column says. A NaN in a DataFrame names its row plainly."""

import shutil

import numpy as np
import pandas as pd
import pytest
import yaml

from steerid.errors import InputError
from steerid.io.recordings import read_set, recording_set
from support import CONFIGS, EXAMPLE
from support.commands import cli as run

RIG = {"gear_ratio": 5.0, "encoder_counts_per_rev": 4096, "motor_resistance_ohm": 1.0, "voltage_limit_V": 24.0}


def _step(volts=6.0, n=400, dt=0.005, counts_per_s=2000.0):
    t = np.arange(n) * dt
    u = np.where(t >= 0.2, volts, 0.0)
    pos = np.where(t >= 0.2, np.round((t - 0.2) * counts_per_s), 0.0)
    return pd.DataFrame({"time_s": t, "voltage_V": u, "position_counts": pos})


def test_a_voltage_logged_in_millivolts_is_refused_in_a_set(tmp_path):
    s = tmp_path / "set"
    shutil.copytree(EXAMPLE, s)
    f = s / "loaded" / "ol-06V.csv" if (s / "loaded" / "ol-06V.csv").exists() else next((s / "loaded").glob("ol*.csv"))
    d = pd.read_csv(f)
    d["voltage_V"] *= 1000.0
    d.to_csv(f, index=False)
    with pytest.raises(InputError) as exc:
        read_set(s)
    msg = str(exc.value)
    row = int(np.argmax(np.abs(d["voltage_V"].to_numpy())))
    assert "column 'voltage_V'" in msg and f"row {row + 1} " in msg and "logged in mV?" in msg and "scale 0.001" in msg
    assert "experiment '" in msg and "voltage_limit_V 24 V" in msg
    # and the command exits 2 before any fit
    p = run("fit-load", s, "--motor", CONFIGS / "example-model.yaml", "-o", tmp_path / "m.yaml")
    assert p.returncode == 2 and "logged in mV?" in p.stderr


def test_recording_set_checks_the_rig_too():
    frame = _step(volts=6000.0)
    with pytest.raises(InputError, match=r"experiment 'step': column 'voltage_V': row 41 \(line 42\): 6000 V"):
        recording_set({"step": frame}, rig=RIG, experiments=[{"id": "step", "kind": "motor-step"}])
    ok = recording_set({"step": _step()}, rig=RIG, experiments=[{"id": "step", "kind": "motor-step"}])
    assert ok.recordings[0].kind == "motor-step"


def test_a_current_in_milliamps_and_a_stated_drive_limit():
    t = np.arange(200) * 0.01
    frame = pd.DataFrame({"time_s": t, "current_A": np.linspace(0, 3000.0, 200), "position_counts": np.zeros(200)})
    with pytest.raises(InputError, match="logged in mA"):
        recording_set({"brk": frame}, rig=RIG, experiments=[{"id": "brk", "kind": "breakaway"}])
    frame["current_A"] = np.linspace(0, 8.0, 200)
    recording_set({"brk": frame}, rig=RIG, experiments=[{"id": "brk", "kind": "breakaway"}])  # 8 A < 2.2 x 24 A
    with pytest.raises(InputError, match="current_limit_A 5 A"):
        recording_set(
            {"brk": frame}, rig={**RIG, "current_limit_A": 5.0}, experiments=[{"id": "brk", "kind": "breakaway"}]
        )


def test_a_position_the_encoder_cannot_count():
    frame = _step()
    frame = frame.rename(columns={"position_counts": "position_rad"})
    frame["position_rad"] *= 400.0  # counts x 400 logged as rad: 800,000 rad/s
    with pytest.raises(InputError, match="beyond what the encoder can count"):
        recording_set({"step": frame}, rig=RIG, experiments=[{"id": "step", "kind": "motor-step"}])


def test_a_nan_in_a_dataframe_names_its_row_plainly():
    frame = _step()
    frame.loc[17, "voltage_V"] = np.nan
    with pytest.raises(InputError) as exc:
        recording_set({"step": frame}, rig=RIG, experiments=[{"id": "step", "kind": "motor-step"}])
    msg = str(exc.value)
    assert "row 18 (line 19): value nan is not a finite number" in msg and "np.float64" not in msg


def test_import_of_millivolts_names_the_map_and_the_scale(tmp_path):
    frame = _step()
    frame["voltage_V"] *= 1000.0
    frame.rename(columns={"time_s": "t", "voltage_V": "u", "position_counts": "enc"}).to_csv(
        tmp_path / "run.csv", index=False
    )
    m = {
        "format": "steerid-import/1",
        "name": "mv",
        "rig": RIG,
        "experiments": [
            {
                "id": "step",
                "kind": "motor-step",
                "source": "run.csv",
                "columns": {
                    "time_s": {"channel": "t"},
                    "voltage_V": {"channel": "u"},
                    "position_counts": {"channel": "enc"},
                },
            }
        ],
    }
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(m))
    p = run("import", tmp_path / "map.yaml", "-o", tmp_path / "set")
    assert p.returncode == 2 and "logged in mV? (steerid import: give the channel scale 0.001)" in p.stderr, p.stderr
    assert str(tmp_path / "map.yaml") in p.stderr and "experiment 'step'" in p.stderr
    assert ".steerid-" not in p.stderr and not (tmp_path / "set").exists()
    m["experiments"][0]["columns"]["voltage_V"]["scale"] = 0.001
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(m))
    assert run("import", tmp_path / "map.yaml", "-o", tmp_path / "set", "-q").returncode == 0


def test_import_errors_name_the_map_not_the_staging_folder(tmp_path):
    (tmp_path / "arm.csv").write_text("m;i\n0,1;0,5\n0,2;1,0\n")
    m = {
        "format": "steerid-import/1",
        "name": "arm",
        "rig": RIG,
        "experiments": [
            {
                "id": "arm",
                "kind": "torque-arm",
                "source": "arm.csv",
                "columns": {"mass_kg": {"channel": "m"}, "current_A": {"channel": "i"}},
            }
        ],
    }
    (tmp_path / "map.yaml").write_text(yaml.safe_dump(m))
    p = run("import", tmp_path / "map.yaml", "-o", tmp_path / "set")
    assert p.returncode == 2 and ".steerid-" not in p.stderr and "/set/manifest.yaml" not in p.stderr, p.stderr
    assert p.stderr.startswith(f"steerid: error: {tmp_path / 'map.yaml'}: experiment 'arm': key 'arm_length_m'")
    assert "under the experiment's 'keys'" in p.stderr


def test_a_source_beyond_the_import_limits_is_refused_before_it_is_read(tmp_path, monkeypatch):
    pytest.importorskip("pyarrow")
    from steerid.ingest import binsrc, textsrc
    from steerid.ingest.sources import open_source

    pd.DataFrame({"a": np.arange(1000.0), "b": np.arange(1000.0)}).to_parquet(tmp_path / "big.parquet")
    (tmp_path / "big.csv").write_text("a,b\n" + "1,2\n" * 1000)
    monkeypatch.setattr(binsrc, "MAX_VALUES", 1999)
    monkeypatch.setattr(textsrc, "MAX_TEXT_BYTES", 1000)
    with pytest.raises(InputError, match="1,000 rows x 2 columns: steerid imports at most 1,999 values"):
        open_source(tmp_path / "big.parquet")
    with pytest.raises(InputError, match="CSV-dialect reader takes text files of up to"):
        open_source(tmp_path / "big.csv")
