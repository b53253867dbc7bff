"""The diagnose scorecard: every hidden-effect case of the test suite, the clean sets, and EMPS.

Prints, per case, the named cause against the hidden one, the parameter errors and the
held-out improvement; then how many causes were named right, the false alarms on clean
sets and the median improvement (the figures quoted in docs/diagnose.md).
Usage: python benchmarks/diagnose_cases.py [seeds...]   (default seeds 1 2, as the tests)
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from support.hidden import EFFECT_NAMES, hidden_set, motor  # noqa: E402
from steerid.diagnosis.search import diagnose  # noqa: E402
from steerid.load.fit import fit_load  # noqa: E402
from steerid.io.recordings import read_set  # noqa: E402
from steerid.io.writeset import write_set  # noqa: E402


def run(effect, seed, tmp):
    sim, truth, _ = hidden_set(effect, seed)
    write_set(sim, tmp / "set")
    rset = read_set(tmp / "set")
    t0 = time.perf_counter()
    d = diagnose(rset, fit_load(rset, motor()).model)
    return d, truth, time.perf_counter() - t0


def main(seeds):
    right = total = false_alarms = clean = 0
    gains, worst = [], 0.0
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        for effect in EFFECT_NAMES:
            for seed in seeds:
                d, truth, dt = run(effect, seed, tmp)
                ok = d.cause == effect or effect in d.ties
                cand = next(c for c in d.rounds[0].candidates if c.name == effect)
                errs = {k: 100 * (cand.parameters.get(k, np.nan) - v) / abs(v) for k, v in truth.items()}
                worst = max([worst] + [abs(e) for e in errs.values()])
                total += 1
                right += ok
                gains.append(d.improvement_pct)
                tie = f" (tie: {', '.join(d.ties)})" if d.ties else ""
                print(
                    f"{effect:20s} seed {seed}: {d.cause:20s}{tie:28s} {'right' if ok else 'WRONG'}  "
                    + " ".join(f"{k} {e:+.1f} %" for k, e in errs.items())
                    + f"  gain {d.improvement_pct:.1f} %  {dt:.1f} s",
                    flush=True,
                )
        for seed in (11, 12, 13):
            d, _, dt = run(None, seed, tmp)
            clean += 1
            false_alarms += d.cause != "none"
            print(f"{'clean':20s} seed {seed}: {d.cause:20s} {'' if d.cause == 'none' else 'FALSE ALARM'}  {dt:.1f} s")
    emps = read_set(ROOT / "recordings" / "emps")
    d = diagnose(emps, fit_load(emps, holdout=("validation-pulses",)).model)
    per = {k: (b, a) for k, b, a in d.heldout}
    b, a = per["validation-pulses"]
    print(
        f"EMPS: {d.cause} {d.parameters} (ties {', '.join(d.ties)}); pulses file held out: "
        f"{b * 1e6:.1f} -> {a * 1e6:.1f} um ({100 * (b - a) / b:.1f} %)"
    )
    print(
        f"\ncauses named right: {right}/{total}; false alarms on clean sets: {false_alarms}/{clean}; "
        f"median held-out improvement {np.median(gains):.1f} %; largest parameter error {worst:.1f} %"
    )


if __name__ == "__main__":
    main([int(s) for s in sys.argv[1:]] or [1, 2])
