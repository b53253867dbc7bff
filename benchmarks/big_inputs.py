"""Big inputs: a 10-million-row experiment read from CSV (read_set) and from Parquet (steerid import's
reader and the experiment it builds), each in a fresh process: wall time and the peak memory it adds
(VmHWM minus the RSS before the read) against the experiment's float64 size (target: under 3x).

    python benchmarks/big_inputs.py [ROWS]          (default 10,000,000; part of make bench)
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
COLUMNS = ("time_s", "voltage_V", "position_counts")


def _write(folder: Path, rows: int) -> None:
    """The files, written by a process of their own (its memory is not the reader's)."""
    code = textwrap.dedent(f"""
        import numpy as np, pandas as pd, yaml
        from pathlib import Path
        d = Path({str(folder)!r}); n = {rows}
        t = np.arange(n) * 0.001
        u = np.round(6.0 * np.sign(np.sin(t * 0.5)), 3)
        pos = np.round(np.cumsum(u) * 0.05)
        frame = pd.DataFrame({{"time_s": t, "voltage_V": u, "position_counts": pos}})
        frame.to_csv(d / "big.csv", index=False, float_format="%.9g", lineterminator="\\n")
        frame.rename(columns={{"time_s": "t", "voltage_V": "u", "position_counts": "enc"}}).to_parquet(
            d / "big.parquet", index=False)
        rig = {{"gear_ratio": 5.0, "encoder_counts_per_rev": 4096, "motor_resistance_ohm": 1.0,
               "voltage_limit_V": 24.0}}
        (d / "manifest.yaml").write_text(yaml.safe_dump({{"format": "steerid/1", "name": "big", "rig": rig,
            "experiments": [{{"file": "big.csv", "kind": "motor-step", "id": "big"}}]}}))
        (d / "map.yaml").write_text(yaml.safe_dump({{"format": "steerid-import/1", "name": "big", "rig": rig,
            "experiments": [{{"id": "big", "kind": "motor-step", "source": "big.parquet",
                "columns": {{"time_s": {{"channel": "t"}}, "voltage_V": {{"channel": "u"}},
                             "position_counts": {{"channel": "enc"}}}}}}]}}))
    """)
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


_MEASURE = textwrap.dedent("""
    import json, sys, time
    from pathlib import Path

    def status(key):
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(key):
                return int(line.split()[1]) * 1024
        return 0

    import numpy, pandas, pyarrow.parquet, steerid.io.recordings, steerid.ingest.build  # libraries first
    from steerid.io.recordings import read_set
    from steerid.ingest.build import build
    from steerid.ingest.mapping import read_map
    folder, what = Path(sys.argv[1]), sys.argv[2]
    base = status("VmRSS:")
    t0 = time.perf_counter()
    if what == "csv":
        rs = read_set(folder)
        n = len(rs.recordings[0].data["time"])
    else:
        sim = build(read_map(folder / "map.yaml"))
        n = len(next(iter(sim.experiments[0].columns.values())))
    dt = time.perf_counter() - t0
    print(json.dumps({"rows": n, "seconds": dt, "peak_added": status("VmHWM:") - base}))
""")


def measure(folder: Path, what: str) -> dict:
    p = subprocess.run([sys.executable, "-c", _MEASURE, str(folder), what], capture_output=True, text=True, cwd=ROOT)
    if p.returncode:
        raise RuntimeError(p.stderr)
    return json.loads(p.stdout.strip().splitlines()[-1])


def main(rows: int = 10_000_000) -> list[str]:
    lines = []
    with tempfile.TemporaryDirectory() as td:
        folder = Path(td)
        _write(folder, rows)
        size = rows * len(COLUMNS) * 8
        for what, label in (("csv", "read_set, CSV"), ("parquet", "import reader, Parquet")):
            m = measure(folder, what)
            ratio = m["peak_added"] / size
            lines.append(
                f"big input ({label}, {m['rows']:,} rows x {len(COLUMNS)}): {m['seconds']:6.1f} s, peak "
                f"+{m['peak_added'] / 2**20:,.0f} MiB = {ratio:.2f} x its float64 size "
                f"({size / 2**20:,.0f} MiB; target < 3 x: {'met' if ratio < 3 else 'MISSED'})"
            )
    return lines


if __name__ == "__main__":
    for line in main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000_000):
        print(line, flush=True)
