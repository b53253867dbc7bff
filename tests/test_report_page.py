"""The design-review page (index.html of a --report folder), checked in a real browser: headless chromium
loads it, every figure loads, and a page with a missing figure says so."""

import re
import shutil
import subprocess
from html.parser import HTMLParser

import numpy as np
import pytest

from support import BENCH_EXAMPLE, CONFIGS, EXAMPLE
from support.commands import run

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")


class _Images(HTMLParser):
    def __init__(self):
        super().__init__()
        self.src, self.sections = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.src.append(a["src"])
        if tag == "section":
            self.sections.append(a["id"])


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("page")
    fig = tmp / "review"
    for args in (
        ["tune-pid", "--model", CONFIGS / "example-model.yaml", "--baseline", EXAMPLE, "-o", tmp / "pid.yaml"],
        ["fit-motor", EXAMPLE, "-o", tmp / "motor.yaml"],
    ):
        p = run(*args, "--report", fig, "-q")
        assert p.returncode == 0, p.stderr
    return fig


@pytest.mark.scorecard
def test_one_page_holds_every_step_in_pipeline_order_with_its_figures_and_warnings(report):
    page = (report / "index.html").read_text()
    parsed = _Images()
    parsed.feed(page)
    assert parsed.sections == ["fit-motor", "tune-pid"]  # pipeline order, not the order they ran
    pngs = {p.name for p in report.glob("*.png")}
    assert set(parsed.src) == pngs and len(pngs) == 10  # (5 of fit-motor, 5 of tune-pid: tune-forms.png beside its own)
    assert "warning: drive current limit detected" in page and "steady-state tolerance" in page
    assert (report / "report-fit-motor.html").is_file() and (report / "report-tune-pid.html").is_file()


def _load(page):
    """(the DOM after the page's scripts ran, its console messages: console.log/error and uncaught errors)."""
    out = subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=10000",
            "--enable-logging=stderr",
            "--v=0",
            "--dump-dom",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    return out.stdout, [ln for ln in out.stderr.splitlines() if ":CONSOLE" in ln]


def _dom(page):
    return _load(page)[0]


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
@pytest.mark.slow
def test_chromium_loads_every_figure_and_draws_the_page(report, tmp_path):
    dom, console = _load(report / "index.html")
    assert console == [], console  # no console message, no script error
    m = re.search(r'data-figures-loaded="(\d+)" data-figures="(\d+)"', dom)
    assert m and m.group(1) == m.group(2) == "10", dom[:300]
    shot = tmp_path / "page.png"
    subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1300,1800",
            f"--screenshot={shot}",
            (report / "index.html").as_uri(),
        ],
        capture_output=True,
        timeout=120,
        cwd=tmp_path,
    )
    import matplotlib.image as mpimg

    img = mpimg.imread(shot)
    assert img.shape[0] == 1800 and float(np.std(img[..., :3])) > 0.05  # not a blank page


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
@pytest.mark.slow
def test_a_page_with_a_missing_figure_says_so(report, tmp_path):
    copy = tmp_path / "review"
    shutil.copytree(report, copy)
    (copy / "tune-loop.png").unlink()
    dom = _dom(copy / "index.html")
    assert 'data-figures-loaded="9" data-figures="10"' in dom
    assert "1 of 10 figures did not load" in dom


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
def test_the_console_check_sees_a_script_error(tmp_path):
    page = tmp_path / "bad.html"
    page.write_text("<html><body><script>undefinedFunction();</script></body></html>")
    _, console = _load(page)
    assert any("Uncaught ReferenceError" in ln for ln in console), console


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
@pytest.mark.scorecard
def test_the_bench_page_shows_its_tables_as_tables_and_loads_every_figure(tmp_path):
    """calibrate-bench's page: its tables (bench-tables.md) an HTML table and a link, never an image (the browser
    said "1 of 8 figures did not load"); every figure it embeds loads."""
    fig = tmp_path / "bench"
    p = run("calibrate-bench", BENCH_EXAMPLE, "-o", tmp_path / "bench.yaml", "--report", fig, "-q")
    assert p.returncode == 0, p.stderr
    page = (fig / "index.html").read_text()
    parsed = _Images()
    parsed.feed(page)
    assert parsed.src and all(s.endswith(".png") for s in parsed.src), parsed.src
    assert "<table>" in page and 'href="bench-tables.md"' in page
    dom, console = _load(fig / "index.html")
    assert console == [], console
    m = re.search(r'data-figures-loaded="(\d+)" data-figures="(\d+)"', dom)
    assert m and m.group(1) == m.group(2) == str(len(parsed.src)), dom[:300]


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
@pytest.mark.slow
def test_one_index_links_every_steps_page_with_its_headline_figures(report, tmp_path):
    """make demo's one index (io.report.write_run_index): every step's page linked in pipeline order with its first
    figures, which load from the index's folder; a page that was not written is named as such."""
    from steerid.io.report import write_run_index

    out = tmp_path / "run"
    shutil.copytree(report, out / "figures")
    index = write_run_index(
        out, [("fit-motor and tune-pid", "figures/index.html"), ("bench", "figures/bench/index.html")]
    )
    page = index.read_text()
    assert 'href="figures/index.html"' in page and "not written (figures/bench/index.html)" in page
    parsed = _Images()
    parsed.feed(page)
    assert len(parsed.src) == 2 and all(s.startswith("figures/") for s in parsed.src)
    dom, console = _load(index)
    assert console == [], console
    assert 'data-figures-loaded="2" data-figures="2"' in dom


@pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (.ci/run installs it)")
@pytest.mark.scorecard
def test_every_commands_page_loads_every_figure(tmp_path):
    """fit-load, diagnose, compare, next-experiment, simulate and import with --report on the example: each page
    loads in the browser with every figure it embeds, no console message."""
    import yaml
    from support.exporters import FORMATS, example_experiments

    (tmp_path / "csv").mkdir()
    imap = FORMATS["csv-units-row"](tmp_path / "csv", *example_experiments(EXAMPLE))
    (tmp_path / "csv" / "map.yaml").write_text(yaml.safe_dump(imap, sort_keys=False, allow_unicode=True))
    runs = {
        "import": ["import", tmp_path / "csv" / "map.yaml", "-o", tmp_path / "imported"],
        "fit-load": ["fit-load", EXAMPLE, "--motor", CONFIGS / "example-model.yaml", "-o", tmp_path / "m.yaml"],
        "diagnose": ["diagnose", EXAMPLE, "--model", CONFIGS / "example-model.yaml", "-o", tmp_path / "d.yaml"],
        "compare": ["compare", EXAMPLE, "--model", CONFIGS / "example-model.yaml", "-o", tmp_path / "c.yaml"],
        "next-experiment": [
            "next-experiment",
            EXAMPLE,
            "--model",
            CONFIGS / "example-model.yaml",
            "--budget-s",
            "20",
            "-o",
            tmp_path / "n.yaml",
        ],
        "simulate": [
            "simulate",
            "--model",
            CONFIGS / "example-model.yaml",
            "--plan",
            CONFIGS / "example-plan.yaml",
            "--out",
            tmp_path / "sim",
        ],
    }
    for step, args in runs.items():
        fig = tmp_path / step
        p = run(*args, "--report", fig, "-q")
        assert p.returncode == 0, (step, p.stderr)
        parsed = _Images()
        parsed.feed((fig / "index.html").read_text())
        assert parsed.src and parsed.sections == [step], (step, parsed.sections)
        dom, console = _load(fig / "index.html")
        assert console == [], (step, console)
        m = re.search(r'data-figures-loaded="(\d+)" data-figures="(\d+)"', dom)
        assert m and m.group(1) == m.group(2) == str(len(parsed.src)), (step, dom[:300])
