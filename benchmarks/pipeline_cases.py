"""The end-to-end scorecard: fit-motor -> fit-load -> diagnose from the files, on whole
sets from the independent reference plant (tests/support/reference_sets.py), every effect and clean sets.

Prints one line per case with each criterion of tests/support/pipeline.py, then the totals quoted in
docs/diagnose.md: causes named right, false alarms, parameters, final model and motor constants
within their bars, failing commands, and the diagnose wall times.
Usage: python benchmarks/pipeline_cases.py [seeds...]   (default 1 2 3; clean sets 1-6)
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from support.pipeline import judge, run_pipeline, text  # noqa: E402
from support.reference_sets import WHOLE_EFFECTS  # noqa: E402


def main(seeds):
    cases = [(e, s) for e in WHOLE_EFFECTS + ("cogging",) for s in seeds] + [(None, s) for s in range(1, 7)]
    tally: dict[str, list[bool]] = {}
    times = []
    for effect, seed in cases:
        with tempfile.TemporaryDirectory() as td:
            res = run_pipeline(Path(td), effect, seed)
        v = judge(res)
        for k, (ok, _) in v.items():
            tally.setdefault(f"{'clean' if effect is None else 'effect'}:{k}", []).append(ok)
        if "diagnose" in res["seconds"]:
            times.append(res["seconds"]["diagnose"])
        print(text(res, v), flush=True)
    print()
    for k, oks in sorted(tally.items()):
        print(f"{k:22s} {sum(oks):3d} / {len(oks)}")
    t = np.array(times)
    print(f"diagnose: mean {t.mean():.1f} s, max {t.max():.1f} s over {t.size} sets")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [1, 2, 3])
