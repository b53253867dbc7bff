"""tune-pid judged on the truth: fit-motor -> fit-load -> diagnose -> tune-pid --baseline on
whole reference sets, the tuned and the original controllers then run on the truth plant's own loop
(tests/reference_effects.ref_closed_loop) and linearised by python-control (tests/support/pipeline.py).

Prints a markdown table (docs/tune-pid.md): per effect and seed, the gains, the margins on the
model and on the truth, the worst final error and overshoot on the truth against the original's,
and the criteria failed; or the exit-1 message where no gains met the constraints.
Usage: python benchmarks/tune_cases.py [seeds...]   (default 1)
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from support.pipeline import judge_tune, run_pipeline, run_tune, truth_runs  # noqa: E402
from support.reference_sets import WHOLE_EFFECTS  # noqa: E402
from steerid.errors import NoAnswerError  # noqa: E402


def main(seeds):
    print(
        "| plant | gains kp, ki, kd | margins on the model | on the truth | final error tuned / original (rad) "
        "| within tolerance (pid.yaml / truth) | overshoot tuned / original | criteria |"
    )
    print("|---|---|---|---|---|---|---|---|")
    passed = total = 0
    for effect in WHOLE_EFFECTS + (None,):
        for seed in seeds:
            with tempfile.TemporaryDirectory() as td:
                tmp = Path(td)
                res = run_pipeline(tmp, effect, seed)
                tag = f"{effect or 'clean'} {seed}"
                if res["errors"]:
                    print(f"| {tag} | pipeline failed: {res['errors'][0]} |||||")
                    continue
                total += 1
                try:
                    tu = run_tune(tmp, res)
                except NoAnswerError as exc:
                    print(f"| {tag} | exit 1: {str(exc)[:90]}... |||||")
                    continue
                v = judge_tune(res, tu)
                r = truth_runs(res, tu)
                pid, tr, og, mt = tu["pid"], r["tuned"], r["original"], r["margins"]
                ok = all(o for o, _ in v.values())
                passed += ok
                m = pid["margins"]
                gm = math.inf if m["gain_margin_dB"] is None else m["gain_margin_dB"]  # null: infinite
                tol = pid["metrics"]["steady_state_tolerance_rad"]
                claim = "yes" if pid["metrics"]["within_tolerance"] else "no"
                print(
                    f"| {tag} | {pid['pid']['kp']:.3g}, {pid['pid']['ki']:.3g}, {pid['pid']['kd']:.3g} | "
                    f"{gm:.3g} dB, {m['phase_margin_deg']:.3g} deg, Ms {m['peak_sensitivity']:.3g} | "
                    f"{mt['gm']:.3g} dB, {mt['pm']:.3g} deg, Ms {mt['ms']:.3g} | "
                    f"{tr['finals'].max():.3g} / {og['finals'].max():.3g} | "
                    f"{claim} / {'yes' if tr['finals'].max() <= tol else 'no'} | "
                    f"{tr['overshoot']:.1f} % / {og['overshoot']:.1f} % | "
                    f"{'all met' if ok else ', '.join(k for k, (o, _) in v.items() if not o)} |"
                )
    print(f"\n{passed}/{total} tuned loops meet every criterion on the truth")


if __name__ == "__main__":
    main([int(a) for a in sys.argv[1:]] or [1])
