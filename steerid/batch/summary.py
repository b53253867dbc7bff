"""The batch summaries: Markdown for people, JSON for machines, JUnit XML for CI (one test case per set)."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import yaml

from .checks import lookup
from ..steps import STEPS
from .worker import OUTPUT
from ..io.yamlio import atomic_write_text, parse

# per step: the columns of its table (header, key in its output, format)
COLUMNS = {name: s.columns for name, s in STEPS.items()}


def _cell(doc, key, fmt) -> str:
    try:
        v = lookup(doc, key)
    except KeyError:
        return "-"
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return format(v, fmt) if fmt != "s" else str(v)


def _load(out: Path, name: str, step: str):
    try:
        return parse((out / name / OUTPUT[step]).read_text())
    except (OSError, yaml.YAMLError):
        return None


def _failures(s: dict) -> list[str]:
    """One line per problem, naming set, step and figure."""
    r = s["result"]
    lines = []
    if s["status"] == "broken":
        lines.append(f"{s['name']}: set broken: {r.get('error')}")
    for st in r.get("steps", []):
        if st["status"] == "failed":
            lines.append(f"{s['name']}: {st['step']} failed: {st.get('error')}")
    for c in s["checks"]:
        if not c["passed"]:
            fig = f" (figure {s['name']}/{c['figure']})" if c.get("figure") else ""
            lines.append(f"{s['name']}: {c['step']}: check failed: {c['message']}{fig}")
    return lines


def summary_md(summary: dict) -> str:
    """summary.md: the batch's counts and a row per set (status, steps, failed checks, time)."""
    out = Path(summary["out"])
    c = summary["counts"]
    lines = [
        f"# steerid batch: {c['pass']} passed, {c['fail']} failed, {c['broken']} broken",
        "",
        f"steerid {summary['steerid']} on `{summary['root']}`; {summary['engine']}; "
        f"{summary['cached']} set(s) unchanged since the last run and not rerun.",
        "",
        "| set | status | steps | checks | time (s) |",
        "|---|---|---|---|---|",
    ]
    for s in summary["sets"]:
        r = s["result"]
        steps = ", ".join(f"{st['step']} {st['status']}" for st in r.get("steps", [])) or "-"
        nc = len(s["checks"])
        ok = sum(x["passed"] for x in s["checks"])
        mark = {"pass": "pass", "fail": "**FAIL**", "broken": "**BROKEN**"}[s["status"]]
        lines.append(
            f"| [{s['name']}]({s['name']}/) | {mark}{' (cached)' if s['cached'] else ''} | {steps} | "
            f"{ok}/{nc} | {r.get('seconds', 0):.1f} |"
        )
    problems = [p for s in summary["sets"] for p in _failures(s)]
    if problems:
        lines += ["", "## Problems", ""] + [f"- {p}" for p in problems]
    for step, cols in COLUMNS.items():
        rows = [s for s in summary["sets"] if any(st["step"] == step for st in s["result"].get("steps", []))]
        if not rows:
            continue
        lines += [
            "",
            f"## {step}",
            "",
            "| set | status | " + " | ".join(h for h, _, _ in cols) + " | figures |",
            "|---" * (len(cols) + 3) + "|",
        ]
        for s in rows:
            st = next(x for x in s["result"]["steps"] if x["step"] == step)
            # (a no answer is written too: its document says what was found, and what is left)
            doc = _load(out, s["name"], step) if st["status"] in ("ok", "no answer") else None
            cells = [_cell(doc, k, f) if doc is not None else "-" for _, k, f in cols]
            failed = [x for x in s["checks"] if x["step"] == step and not x["passed"]]
            status = st["status"] + (f", {len(failed)} check(s) failed" if failed else "")
            figs = " ".join(f"[{Path(f).stem}]({s['name']}/{f})" for f in st.get("figures", []))
            lines.append(f"| {s['name']} | {status} | " + " | ".join(cells) + f" | {figs or '-'} |")
    return "\n".join(lines) + "\n"


def junit_xml(summary: dict) -> str:
    """One <testcase> per set: a <failure> for failed steps or checks, an <error> for a broken set."""
    c = summary["counts"]
    suite = ET.Element(
        "testsuite",
        name="steerid batch",
        tests=str(len(summary["sets"])),
        failures=str(c["fail"]),
        errors=str(c["broken"]),
        skipped="0",
        time=f"{sum(s['result'].get('seconds', 0) for s in summary['sets']):.3f}",
    )
    for s in summary["sets"]:
        case = ET.SubElement(
            suite, "testcase", classname="steerid.batch", name=s["name"], time=f"{s['result'].get('seconds', 0):.3f}"
        )
        probs = _failures(s)
        if s["status"] == "broken":
            ET.SubElement(case, "error", message=probs[0] if probs else "broken", type="broken").text = "\n".join(probs)
        elif s["status"] == "fail":
            ET.SubElement(case, "failure", message=probs[0] if probs else "failed", type="failed").text = "\n".join(
                probs
            )
        out_lines = [
            f"{st['step']}: {st['status']}" + "".join(f"\n  {ln}" for ln in st.get("summary", []))
            for st in s["result"].get("steps", [])
        ]
        ET.SubElement(case, "system-out").text = "\n".join(out_lines)
    root = ET.Element(
        "testsuites",
        name="steerid batch",
        tests=suite.get("tests"),
        failures=suite.get("failures"),
        errors=suite.get("errors"),
    )
    root.append(suite)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_summaries(summary: dict, out: Path) -> list[Path]:
    """Write summary.md, summary.json, junit.xml and index.html (the design-review index over the sets) into ``out``
    (each atomically); their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    from ..io.report import batch_index_html

    return [
        atomic_write_text(out / "summary.md", summary_md(summary)),
        atomic_write_text(out / "summary.json", json.dumps(summary, indent=1, sort_keys=True, default=str) + "\n"),
        atomic_write_text(out / "junit.xml", junit_xml(summary)),
        atomic_write_text(out / "index.html", batch_index_html(summary)),
    ]


def problems(summary: dict) -> list[str]:
    """Every failed check and broken step of the batch, one line each."""
    return [p for s in summary["sets"] for p in _failures(s)]
