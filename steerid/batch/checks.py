"""Tolerance checks on a set's step outputs (the YAML files the steps wrote)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ..io.yamlio import parse
from ..steps import STEPS
from .worker import OUTPUT

# which figure shows a key best; otherwise the step's main figure
FIGURES = {name: s.figures for name, s in STEPS.items()}


def lookup(doc: Any, key: str) -> Any:
    """The value at a dotted key; a physical figure {value, unit} gives its value."""
    cur = doc
    for part in key.split("."):
        if isinstance(cur, dict) and part in cur:
            cur = cur[part]
        elif isinstance(cur, list) and part.isdigit() and int(part) < len(cur):
            cur = cur[int(part)]
        else:
            raise KeyError(key)
    if isinstance(cur, dict) and "value" in cur:
        cur = cur["value"]
    return cur


def figure_for(step: str, key: str, figures: list[str]) -> str | None:
    """The figure that shows ``key`` of ``step`` among the set's written ``figures`` (the step's first, else None)."""
    for prefix, name in FIGURES.get(step, []):
        if key.startswith(prefix):
            hit = [f for f in figures if f.endswith("/" + name)]
            if hit:
                return hit[0]
    return figures[0] if figures else None


def _num(v: Any) -> float | None:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else None


_MISSING = object()


def _get(doc: Any, key: str) -> Any:
    try:
        return lookup(doc, key)
    except KeyError:
        return _MISSING


def _step_checks(step: str, c: dict, doc: Any, figs: list[str]) -> list[dict]:
    out = []

    def add(key, passed, message, value=None, limit=None):
        out.append(
            {
                "step": step,
                "name": f"{step} {key}",
                "key": key,
                "passed": bool(passed),
                "value": value,
                "limit": limit,
                "message": message,
                "figure": figure_for(step, key, figs),
            }
        )

    def shown(v):
        return "missing" if v is _MISSING else repr(v)

    if "within_pct" in c:
        ref = parse(Path(c["reference"]).read_text())
        for key, pct in c["within_pct"].items():
            raw = _get(doc, key)
            v, r = _num(raw), _num(_get(ref, key))
            if v is None or r is None or r == 0:
                add(key, False, f"{key}: no number to compare (output {shown(raw)}, reference {shown(_get(ref, key))})")
                continue
            dev = 100.0 * (v / r - 1.0)
            add(
                key,
                abs(dev) <= pct,
                f"{key} = {v:.6g}, {dev:+.2f} % from the reference {r:.6g} (tolerance +-{pct:g} %)",
                v,
                {"reference": r, "within_pct": pct},
            )
    for kind, word in (("min", "at least"), ("max", "at most")):
        for key, bound in c.get(kind, {}).items():
            raw = _get(doc, key)
            v = _num(raw)
            if v is None:
                add(key, False, f"{key}: no number in the output ({shown(raw)})", None, {kind: bound})
                continue
            add(
                key,
                v >= bound if kind == "min" else v <= bound,
                f"{key} = {v:.6g}, must be {word} {bound:g}",
                v,
                {kind: bound},
            )
    if "allowed_causes" in c:
        cause = _get(doc, "diagnosis.cause")
        ok = cause in c["allowed_causes"]
        add(
            "diagnosis.cause",
            ok,
            f"diagnose names {shown(cause)}"
            + ("" if ok else f", not one of the allowed {', '.join(c['allowed_causes'])}: a new effect"),
            None if cause is _MISSING else cause,
            {"allowed": c["allowed_causes"]},
        )
    return out


def _after_accepted(step: str, steps: dict, checks: dict) -> bool:
    """Did the steps before ``step`` end ok, or in a no answer their checks accept, with at least one such no
    answer? (Then a step skipped for want of a model is what the accepted answer implies, not a failure.)"""
    before = [steps[n] for n in list(OUTPUT)[: list(OUTPUT).index(step)] if n in steps]
    accepted = [s for s in before if s["status"] == "no answer" and checks.get(s["step"], {}).get("accept_no_answer")]
    return bool(accepted) and all(s["status"] in ("ok", "not-applicable") or s in accepted for s in before)


def evaluate(result: dict, checks: dict, out_dir: Path) -> list[dict]:
    """Every check of every step that ran; a check on a step that failed or was skipped fails too. A step that
    wrote its output but answered "no answer" (fit-load's bound or free runs below 0 %, a diagnosis that is not
    adequate) fails the set unless its checks accept it (``accept_no_answer: true``: the answer expected of a rig
    the model is known not to explain); its other checks are still evaluated on what it wrote."""
    out = []
    steps = {s["step"]: s for s in result.get("steps", [])}
    for step in sorted(
        set(checks) | {n for n, s in steps.items() if s["status"] == "no answer"}, key=list(OUTPUT).index
    ):
        c = checks.get(step, {})
        s = steps.get(step)
        if s is None or s["status"] == "not-applicable":
            continue  # the set has no experiments for this step, or no use for it
        if s["status"] == "no answer":
            accepted = bool(c.get("accept_no_answer"))
            out.append(
                {
                    "step": step,
                    "name": f"{step} answer",
                    "passed": accepted,
                    "value": None,
                    "limit": None,
                    "key": None,
                    "message": f"{step}: {s.get('error')}" + (" (accepted: accept_no_answer)" if accepted else ""),
                    "figure": figure_for(step, "", s.get("figures", [])),
                }
            )
        elif s["status"] == "skipped" and _after_accepted(step, steps, checks):
            # (the step had no model to run on because an earlier step's no answer, accepted, gave it none)
            out.append(
                {
                    "step": step,
                    "name": f"{step} ran",
                    "passed": True,
                    "value": None,
                    "limit": None,
                    "key": None,
                    "message": f"{step} skipped: {s.get('reason')} (an earlier step's no answer, accepted)",
                    "figure": None,
                }
            )
            continue
        elif s["status"] != "ok":
            out.append(
                {
                    "step": step,
                    "name": f"{step} ran",
                    "passed": False,
                    "message": f"{step} {s['status']}: {s.get('error') or s.get('reason')}",
                    "figure": None,
                }
            )
            continue
        doc = parse((out_dir / OUTPUT[step]).read_text())
        out.extend(_step_checks(step, c, doc, s.get("figures", [])))
    out.extend(_page_checks(result, out_dir))
    return out


def _page_checks(result: dict, out_dir: Path) -> list[dict]:
    """A check per step page the set's report holds (``figures/<step>/index.html``): every figure it embeds is
    there (a page a browser shows with a broken image fails the set)."""
    from ..io.report import missing_figures

    out = []
    for s in result.get("steps", []):
        page = out_dir / "figures" / s["step"] / "index.html"
        if s["status"] not in ("ok", "no answer") or not page.is_file():
            continue
        gone = missing_figures(page)
        out.append(
            {
                "step": s["step"],
                "name": f"{s['step']} page",
                "passed": not gone,
                "value": len(gone),
                "limit": 0,
                "key": None,
                "figure": None,
                "message": (
                    f"{s['step']}: its page {page.relative_to(out_dir).as_posix()} embeds "
                    f"{len(gone)} figure(s) that are not there: {', '.join(gone)}"
                )
                if gone
                else f"{s['step']}: every figure of its page is there",
            }
        )
    return out
