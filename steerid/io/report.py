"""The design-review page of a ``--report`` folder: ``index.html``, one section per step that wrote there.

Each step's :meth:`steerid.result.Result.save` writes its figures, then ``report-<step>.html`` (the
command line, its summary, its warnings, its figures with their names) and rebuilds ``index.html`` from
every step page in the folder, in pipeline order: a reviewer opens one page. The pages are plain HTML
with relative image paths (the folder can be zipped or served as it is); a short script marks the body
with how many figures loaded (``data-figures-loaded``), so a browser check (tests/test_report_page.py,
headless chromium) can tell a broken page from a good one, and the page says so to its reader.
"""

from __future__ import annotations

import html
import os
import re
from pathlib import Path

ORDER = ("fit-motor", "fit-load", "diagnose", "compare", "tune-pid", "next-experiment", "calibrate-bench", "simulate")
_SECTION = re.compile(r"<!-- section:(?P<step>[\w-]+) -->(?P<body>.*?)<!-- /section -->", re.S)

STYLE = """body{font-family:sans-serif;max-width:1300px;margin:2em auto;color:#222}
h1{font-size:1.5em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em}
pre{background:#f6f6f6;padding:.8em;overflow-x:auto;font-size:.85em}
.cmd{font-family:monospace;color:#555}.warn{color:#8a3b00}
table{border-collapse:collapse;font-size:.85em;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .5em}
.headline figure{display:inline-block;width:48%;vertical-align:top;margin:.5em 1% .5em 0}
figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.8em;color:#666}
#broken{display:none;background:#f4c7c3;padding:.5em}"""

SCRIPT = """window.addEventListener('load',function(){var imgs=document.images,ok=0;
for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0){ok++;}}
document.body.setAttribute('data-figures-loaded',ok);document.body.setAttribute('data-figures',imgs.length);
if(ok<imgs.length){var b=document.getElementById('broken');b.style.display='block';
b.textContent=(imgs.length-ok)+' of '+imgs.length+' figures did not load';}});"""


def _section(step: str, header: str, lines, warnings, figures) -> str:
    out = [f"<!-- section:{step} -->", f'<section id="{html.escape(step)}">', f"<h2>{html.escape(step)}</h2>"]
    if header:
        out.append(f'<p class="cmd">{html.escape(header)}</p>')
    text = "\n".join(str(x) for x in lines)
    if text:
        out.append(f"<pre>{html.escape(text)}</pre>")
    if warnings:
        out.append('<ul class="warn">' + "".join(f"<li>warning: {html.escape(w)}</li>" for w in warnings) + "</ul>")
    for f in figures:
        name = html.escape(Path(f).name)
        if Path(f).suffix.lower() in IMAGES:
            out.append(f'<figure><img src="{name}" alt="{name}"><figcaption>{name}</figcaption></figure>')
        elif Path(f).suffix.lower() == ".md" and Path(f).is_file():  # (a table is a table, never an image)
            out.append(
                f'<div class="tables">{markdown_tables_html(Path(f).read_text(encoding="utf-8"))}'
                f'<p><a href="{name}">{name}</a></p></div>'
            )
        else:
            out.append(f'<p><a href="{name}">{name}</a></p>')
    out += ["</section>", "<!-- /section -->"]
    return "\n".join(out)


IMAGES = (".png", ".svg", ".jpg", ".jpeg", ".gif")


def markdown_tables_html(text: str) -> str:
    """Markdown's tables (``| a | b |`` rows, a ``|---|`` rule under the header) as HTML tables, its ``#``
    headings as headings and the other lines as paragraphs: the few constructs steerid's .md outputs use.

    Examples
    --------
    >>> markdown_tables_html("# T\n| a | b |\n|---|---|\n| 1 | 2 |")
    '<h3>T</h3>\n<table><tr><th>a</th><th>b</th></tr><tr><td>1</td><td>2</td></tr></table>'
    """
    out, rows = [], []

    def flush():
        if rows:
            head, *body = rows
            cells = "".join(f"<th>{html.escape(c)}</th>" for c in head)
            body_html = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in body)
            out.append(f"<table><tr>{cells}</tr>{body_html}</table>")
            rows.clear()

    for line in text.splitlines():
        s = line.strip()
        if s.startswith("|"):
            cells = [c.strip() for c in s.strip("|").split("|")]
            if not all(set(c) <= set("-: ") for c in cells):
                rows.append(cells)
            continue
        flush()
        if s.startswith("#"):
            out.append(f"<h3>{html.escape(s.lstrip('#').strip())}</h3>")
        elif s:
            out.append(f"<p>{html.escape(s)}</p>")
    flush()
    return "\n".join(out)


def _page(title: str, sections: list[str]) -> str:
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)}</title><style>{STYLE}</style><script>{SCRIPT}</script></head>\n"
        f'<body><h1>{html.escape(title)}</h1><p id="broken"></p>\n' + "\n".join(sections) + "\n</body></html>\n"
    )


def _write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)  # never a half-written page


def write_report_page(folder: str | Path, step: str, header: str, lines, warnings, figures) -> Path:
    """Write ``report-<step>.html`` into ``folder`` and rebuild its ``index.html``; the index's path."""
    folder = Path(folder)
    sec = _section(step, header, lines, warnings, figures)
    _write(folder / f"report-{step}.html", _page(f"steerid {step}", [sec]))
    found = {}
    for p in folder.glob("report-*.html"):
        m = _SECTION.search(p.read_text(encoding="utf-8"))
        if m:
            found[m.group("step")] = m.group(0)
    order = sorted(found, key=lambda s: (ORDER.index(s) if s in ORDER else len(ORDER), s))
    index = folder / "index.html"
    _write(index, _page("steerid design review: " + ", ".join(order), [found[s] for s in order]))
    return index


def missing_figures(page: str | Path) -> list[str]:
    """The images a page embeds (``<img src>``, relative to it) that are not there or are empty: what a browser
    would show as broken.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / "index.html").write_text('<img src="a.png"><img src="b.png">')
    >>> _ = (d / "a.png").write_bytes(b"png")
    >>> missing_figures(d / "index.html")
    ['b.png']
    """
    page = Path(page)
    out = []
    for src in re.findall(r'<img src="([^"]+)"', page.read_text(encoding="utf-8")):
        f = page.parent / html.unescape(src)
        if not f.is_file() or f.stat().st_size == 0:
            out.append(src)
    return out


def write_run_index(out: str | Path, pages: list[tuple[str, str]], headline: int = 2) -> Path:
    """One index for one run (``make demo``): ``out/index.html`` linking every step's page ``(title, path of its
    index.html relative to out)`` in the order given, each with its first ``headline`` figures; pages that were
    not written are listed as such. The index's path."""
    out = Path(out)
    secs = []
    for title, rel in pages:
        page = out / rel
        sid = html.escape(re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-"))
        if not page.is_file():
            secs.append(
                f'<section id="{sid}"><h2>{html.escape(title)}</h2><p>not written ({html.escape(rel)})</p></section>'
            )
            continue
        imgs = re.findall(r'<img src="([^"]+)"', page.read_text(encoding="utf-8"))[:headline]
        base = Path(rel).parent
        figs = "".join(
            f'<figure><img src="{html.escape((base / s).as_posix())}" alt="{html.escape(s)}">'
            f"<figcaption>{html.escape(s)}</figcaption></figure>"
            for s in imgs
        )
        secs.append(
            f'<section id="{sid}"><h2><a href="{html.escape(Path(rel).as_posix())}">{html.escape(title)}</a>'
            f'</h2><div class="headline">{figs}</div></section>'
        )
    index = out / "index.html"
    _write(index, _page("steerid run: " + ", ".join(t for t, _ in pages), secs))
    return index


def batch_index_html(summary: dict) -> str:
    """The batch's design-review index: a row per set (status, time), each step's status linked to that
    step's page in the set's report folder (``<set>/figures/<step>/index.html``), the failed checks."""
    out = Path(summary["out"])
    c = summary["counts"]
    rows = ["<table><tr><th>set</th><th>status</th><th>steps</th><th>failed checks</th><th>time (s)</th></tr>"]
    for s in summary["sets"]:
        r = s["result"]
        steps = []
        for st in r.get("steps", []):
            page = Path(s["name"]) / "figures" / st["step"] / "index.html"
            label = html.escape(f"{st['step']} {st['status']}")
            steps.append(f'<a href="{html.escape(page.as_posix())}">{label}</a>' if (out / page).exists() else label)
        failed = [x for x in s["checks"] if not x["passed"]]
        checks = "<br>".join(html.escape(f"{x['step']}: {x['message']}") for x in failed) or "-"
        status = s["status"] + (" (cached)" if s.get("cached") else "")
        if s["status"] == "broken" and r.get("error"):
            status += ": " + str(r["error"])
        rows.append(
            f'<tr class="{html.escape(s["status"])}"><td>{html.escape(s["name"])}</td>'
            f"<td>{html.escape(status)}</td><td>{', '.join(steps) or '-'}</td><td>{checks}</td>"
            f"<td>{r.get('seconds', 0):.1f}</td></tr>"
        )
    rows.append("</table>")
    intro = (
        f"<p>{c['pass']} passed, {c['fail']} failed, {c['broken']} broken; "
        f"steerid {html.escape(str(summary['steerid']))} "
        f"on <code>{html.escape(str(summary['root']))}</code>; the tables of every step in "
        f'<a href="summary.md">summary.md</a>.</p>'
    )
    css = (
        "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left;"
        "vertical-align:top}tr.fail td:nth-child(2),tr.broken td:nth-child(2){color:#a00;font-weight:bold}"
    )
    return _page("steerid batch", [f"<style>{css}</style>", intro, "\n".join(rows)])
