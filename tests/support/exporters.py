"""The shipped example exported to the files benches write, with the libraries that write them
(npTDMS, asammdf, scipy, h5py, pyarrow; LVM and the CSV dialects as text), and the import map
that reads each back. Used by tests/test_import.py: nothing here is committed as a binary."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from steerid.core.units import parse_column

STATED = {"N_m": "N·m", "rad_per_s": "rad/s"}


def example_experiments(set_dir: Path) -> tuple[dict, list[dict]]:
    """(manifest, [{entry, frame, keys}]) of a steerid/1 set, the CSVs read to the exact doubles."""
    man = yaml.safe_load((set_dir / "manifest.yaml").read_text())
    out = []
    for e in man["experiments"]:
        df = pd.read_csv(set_dir / e["file"])
        keys = {k: v for k, v in e.items() if k not in ("file", "kind", "id")}
        out.append({"entry": e, "frame": df, "keys": keys})
    return man, out


def channel_name(col: str) -> tuple[str, str]:
    """(channel name, stated unit) a bench would give the column ``col`` (``voltage_V`` -> Voltage, V)."""
    c = parse_column(col)
    return c.quantity.capitalize(), STATED.get(c.unit, c.unit)


def _timed(x: dict) -> bool:
    return "time_s" in x["frame"].columns


def _map(man: dict, exps: list[dict], source_of, columns_of, time_of=None) -> dict:
    """The import map: per experiment its source, its columns by channel, the time where named."""
    out = []
    for k, x in enumerate(exps):
        e = x["entry"]
        m = {
            "id": e["id"],
            "kind": e["kind"],
            "source": source_of(k, x),
            "file": e["file"],
            "columns": {
                c: {"channel": columns_of(k, x, c)} for c in x["frame"].columns if not (time_of and c == "time_s")
            },
            "keys": x["keys"],
        }
        if time_of and _timed(x):
            t = time_of(k, x)
            if t is not None:
                m["time"] = {"channel": t}
            else:
                m["columns"].pop("time_s", None)
        out.append(m)
    return {"format": "steerid-import/1", "name": man["name"], "rig": man["rig"], "experiments": out}


def to_csv_units_row(folder: Path, man, exps) -> dict:
    """Comma CSV with a header row of names and a row of units; the time named by ``time``."""
    for k, x in enumerate(exps):
        df = x["frame"]
        names = [channel_name(c) for c in df.columns]
        lines = [",".join(n for n, _ in names), ",".join(u for _, u in names)]
        lines += [
            ",".join(repr(float(v)) if not float(v).is_integer() else str(int(v)) for v in row)
            for row in df.itertuples(index=False)
        ]
        (folder / f"e{k}.csv").write_text("\n".join(lines) + "\n")
    return _map(man, exps, lambda k, x: f"e{k}.csv", lambda k, x, c: channel_name(c)[0], lambda k, x: "Time")


def to_csv_semicolon(folder: Path, man, exps) -> dict:
    """A European DAQ export: preamble lines, ';' separators, decimal commas, CRLF line ends."""
    for k, x in enumerate(exps):
        df = x["frame"]
        lines = ["Device;DAQ-9000", "Operator;bench 3", f"Experiment;{x['entry']['id']}", "", ";".join(df.columns)]
        lines += [";".join(repr(float(v)).replace(".", ",") for v in row) for row in df.itertuples(index=False)]
        (folder / f"e{k}.txt").write_bytes(("\r\n".join(lines) + "\r\n").encode("cp1252"))
    return _map(man, exps, lambda k, x: f"e{k}.txt", lambda k, x, c: c)


def to_csv_tab(folder: Path, man, exps) -> dict:
    """Tab-separated with a BOM and a one-line preamble, names with units in the units row."""
    for k, x in enumerate(exps):
        df = x["frame"]
        names = [channel_name(c) for c in df.columns]
        lines = ["# exported by scope software", "\t".join(n for n, _ in names), "\t".join(f"[{u}]" for _, u in names)]
        lines += ["\t".join(repr(float(v)) for v in row) for row in df.itertuples(index=False)]
        (folder / f"e{k}.csv").write_text("\ufeff" + "\n".join(lines) + "\n\n\n", encoding="utf-8")
    return _map(man, exps, lambda k, x: f"e{k}.csv", lambda k, x, c: channel_name(c)[0])


def _uniform(t: np.ndarray) -> tuple[float, float]:
    dt = float(np.round((t[-1] - t[0]) / (len(t) - 1), 12))
    assert np.allclose(np.diff(t), dt, rtol=0, atol=1e-9), "the example is uniformly sampled"
    return float(t[0]), dt


def to_tdms(folder: Path, man, exps) -> dict:
    """One group per experiment; timed channels are waveforms (wf_start_offset, wf_increment)."""
    from nptdms import ChannelObject, TdmsWriter

    with TdmsWriter(folder / "run.tdms") as w:
        for k, x in enumerate(exps):
            df, objs = x["frame"], []
            props = {}
            if _timed(x):
                t0, dt = _uniform(df["time_s"].to_numpy())
                props = {"wf_start_offset": t0, "wf_increment": dt}
            for c in df.columns:
                if c == "time_s":
                    continue
                name, unit = channel_name(c)
                objs.append(
                    ChannelObject(f"exp{k}", name, df[c].to_numpy(float), properties={**props, "unit_string": unit})
                )
            w.write_segment(objs)
    return _map(man, exps, lambda k, x: "run.tdms", lambda k, x, c: f"exp{k}/{channel_name(c)[0]}", lambda k, x: None)


def to_mdf(folder: Path, man, exps, version: str = "4.10", name: str = "run.mf4") -> dict:
    """One group per experiment, the names repeating across groups (``name@group``)."""
    from asammdf import MDF, Signal

    mdf = MDF(version=version)
    for k, x in enumerate(exps):
        df = x["frame"]
        t = df["time_s"].to_numpy(float) if _timed(x) else np.arange(len(df), dtype=float)
        sigs = [
            Signal(df[c].to_numpy(float), t, name=channel_name(c)[0], unit=channel_name(c)[1])
            for c in df.columns
            if c != "time_s"
        ]
        mdf.append(sigs)
    mdf.save(folder / name, overwrite=True)
    mdf.close()
    return _map(man, exps, lambda k, x: name, lambda k, x, c: f"{channel_name(c)[0]}@{k}", lambda k, x: None)


def to_mat_plain(folder: Path, man, exps) -> dict:
    """MAT v5: a struct per experiment, one variable per column (e3.voltage), time named by ``time``."""
    from scipy.io import savemat

    doc = {
        f"e{k}": {c.split("_")[0]: x["frame"][c].to_numpy(float) for c in x["frame"].columns}
        for k, x in enumerate(exps)
    }
    savemat(folder / "plain.mat", doc)
    return _map(
        man, exps, lambda k, x: "plain.mat", lambda k, x, c: f"e{k}.{c.split('_')[0]}", lambda k, x: f"e{k}.time"
    )


def to_mat_structures(folder: Path, man, exps) -> dict:
    """MAT v5: timed experiments as Simulink (even) and dSPACE (odd) structures with time, the others plain."""
    from scipy.io import savemat

    doc, chan = {}, {}
    for k, x in enumerate(exps):
        df = x["frame"]
        cols = [c for c in df.columns if c != "time_s"]
        if not _timed(x):
            doc[f"p{k}"] = {c.split("_")[0]: df[c].to_numpy(float) for c in cols}
            chan[k] = lambda c, k=k: f"p{k}.{c.split('_')[0]}"
        elif k % 2 == 0:
            sig = np.array(
                [(df[c].to_numpy(float)[:, None], channel_name(c)[0]) for c in cols],
                dtype=[("values", object), ("label", object)],
            )
            doc[f"S{k}"] = {"time": df["time_s"].to_numpy(float)[:, None], "signals": sig}
            chan[k] = lambda c, k=k: f"S{k}.{channel_name(c)[0]}"
        else:
            Y = np.array(
                [(channel_name(c)[0], df[c].to_numpy(float)[None, :]) for c in cols],
                dtype=[("Name", object), ("Data", object)],
            )
            X = np.array([(df["time_s"].to_numpy(float)[None, :],)], dtype=[("Data", object)])
            doc[f"D{k}"] = {"X": X, "Y": Y}
            chan[k] = lambda c, k=k: f"D{k}.Y.{channel_name(c)[0]}"
    savemat(folder / "structures.mat", doc)
    return _map(man, exps, lambda k, x: "structures.mat", lambda k, x, c: chan[k](c), lambda k, x: None)


def to_mat73(folder: Path, man, exps) -> dict:
    """MAT v7.3 as MATLAB writes it: HDF5 with a 512-byte header, structs as groups, vectors as 1 x N
    (stored N x 1, column-major), MATLAB_class attributes."""
    import h5py

    path = folder / "v73.mat"
    with h5py.File(path, "w", userblock_size=512) as f:
        for k, x in enumerate(exps):
            g = f.create_group(f"e{k}")
            g.attrs["MATLAB_class"] = np.bytes_("struct")
            for c in x["frame"].columns:
                d = g.create_dataset(c.split("_")[0], data=x["frame"][c].to_numpy(float)[:, None])
                d.attrs["MATLAB_class"] = np.bytes_("double")
    head = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Tue Dec 15 2026 HDF5 schema 1.00 ."
    with open(path, "r+b") as fh:
        fh.write(head.ljust(116, b" ") + b"\x00" * 8 + b"\x00\x02IM")
    return _map(man, exps, lambda k, x: "v73.mat", lambda k, x, c: f"e{k}.{c.split('_')[0]}", lambda k, x: f"e{k}.time")


def to_parquet(folder: Path, man, exps) -> dict:
    """One file per experiment, the unit in each field's metadata."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    for k, x in enumerate(exps):
        df = x["frame"]
        fields = [pa.field(channel_name(c)[0], pa.float64(), metadata={"unit": channel_name(c)[1]}) for c in df.columns]
        table = pa.table([pa.array(df[c].to_numpy(float)) for c in df.columns], schema=pa.schema(fields))
        pq.write_table(table, folder / f"e{k}.parquet")
    return _map(man, exps, lambda k, x: f"e{k}.parquet", lambda k, x, c: channel_name(c)[0], lambda k, x: "Time")


def to_lvm(folder: Path, man, exps) -> dict:
    """LabVIEW Measurement files: X_Value is the time (X_Columns One); untimed kinds without X (No)."""
    for k, x in enumerate(exps):
        df = x["frame"]
        cols = [c for c in df.columns if c != "time_s"]
        n = len(cols)
        timed = _timed(x)
        head = [
            "LabVIEW Measurement\t",
            "Writer_Version\t2",
            "Reader_Version\t2",
            "Separator\tTab",
            "Decimal_Separator\t.",
            "Multi_Headings\tNo",
            f"X_Columns\t{'One' if timed else 'No'}",
            "Time_Pref\tRelative",
            "Operator\tbench",
            "Date\t2026/12/15",
            "Time\t08:00:00",
            "***End_of_Header***\t",
            "\t",
            f"Channels\t{n}\t",
            "Samples\t" + "\t".join([str(len(df))] * n),
            "Y_Unit_Label\t" + "\t".join(channel_name(c)[1] for c in cols),
            "X_Dimension\t" + "\t".join(["Time"] * n),
            "X0\t" + "\t".join(["0.0000000000000000E+0"] * n),
            "Delta_X\t" + "\t".join(["1.000000"] * n),
            "***End_of_Header***\t",
            ("X_Value\t" if timed else "") + "\t".join(channel_name(c)[0] for c in cols) + "\tComment",
        ]
        rows = [
            "\t".join(repr(float(v)) for v in row)
            for row in (df.itertuples(index=False) if timed else df[cols].itertuples(index=False))
        ]
        (folder / f"e{k}.lvm").write_text("\n".join(head + rows) + "\n")
    return _map(man, exps, lambda k, x: f"e{k}.lvm", lambda k, x, c: channel_name(c)[0], lambda k, x: None)


FORMATS = {
    "csv-units-row": to_csv_units_row,
    "csv-semicolon": to_csv_semicolon,
    "csv-tab": to_csv_tab,
    "tdms": to_tdms,
    "mf4": to_mdf,
    "mdf3": lambda f, m, e: to_mdf(f, m, e, "3.30", "run.mdf"),
    "mat-v5-plain": to_mat_plain,
    "mat-v5-structures": to_mat_structures,
    "mat-v7.3": to_mat73,
    "parquet": to_parquet,
    "lvm": to_lvm,
}
