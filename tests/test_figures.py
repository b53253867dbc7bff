"""Every figure the commands draw on the shipped sets (the example, its bench, EMPS; next-experiment's plan too): no
text over other text, no text cut by its table cell.

The figures are written with ``bbox_inches="tight"`` (the file, and a notebook's inline view, grow to hold
every text), so the figure's edge cuts nothing; what can still go wrong is text drawn over text (tick labels,
titles, legends, table cells) and a table cell narrower than its text. matplotlib's renderer gives every
text's extent; rotated labels are judged by their axis-aligned boxes, which is stricter than the glyphs.
"""

import warnings

import pytest

import steerid
from support import EXAMPLE, ROOT
from steerid.errors import SteeridWarning
from steerid.models.params import Model

OVERLAP_PX = 1.5  # two boxes that share more than this in both directions overlap


def _texts(fig):
    """Every visible, non-empty text drawn on ``fig``, with what it belongs to."""
    out = [("figure", t) for t in fig.texts]
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        out += [(ax, t) for t in (ax.title, ax._left_title, ax._right_title)] + [(ax, t) for t in ax.texts]
        if ax.axison:
            for axis in (ax.xaxis, ax.yaxis):
                out += [(ax, axis.label), (ax, axis.offsetText)]
                for tick in axis._update_ticks():  # the ticks drawn (within the view)
                    out += [(ax, tick.label1), (ax, tick.label2)]
        leg = ax.get_legend()
        if leg is not None:
            out += [(leg, t) for t in leg.get_texts()] + [(leg, leg.get_title())]
        for tab in ax.tables:
            out += [(tab, cell.get_text()) for cell in tab.get_celld().values()]
    return [(o, t) for o, t in out if t.get_visible() and t.get_text().strip()]


def text_problems(fig, name: str) -> list[str]:
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [(t, t.get_window_extent(r)) for _, t in _texts(fig)]
    out = []
    for ax in fig.axes:
        for tab in ax.tables:
            for cell in tab.get_celld().values():
                tb, cb = cell.get_text().get_window_extent(r), cell.get_window_extent(r)
                if cell.get_text().get_text().strip() and (tb.width > cb.width + 1 or tb.height > cb.height + 1):
                    out.append(f"{name}: a table cell cuts {cell.get_text().get_text()[:40]!r}")
    for i, (ta, a) in enumerate(boxes):
        for tb, b in boxes[i + 1 :]:
            if min(a.x1, b.x1) - max(a.x0, b.x0) > OVERLAP_PX and min(a.y1, b.y1) - max(a.y0, b.y0) > OVERLAP_PX:
                out.append(f"{name}: {ta.get_text()[:40]!r} over {tb.get_text()[:40]!r}")
    return out


@pytest.fixture(scope="module")
def results():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SteeridWarning)
        rset = steerid.read_set(EXAMPLE)
        motor = steerid.fit_motor(rset)
        load = steerid.fit_load(rset, motor=motor)
        diag = steerid.diagnose(rset, load)
        # an effect found (the residuals after, the overlays): the example without the drive's current limit
        plain = steerid.fit_load(rset, Model(motor.value.motor))
        emps = steerid.read_set(ROOT / "recordings" / "emps")  # a linear axis
        emps_load = steerid.fit_load(emps, holdout=("validation-pulses",))
        return [
            motor,
            load,
            diag,
            steerid.tune_pid(diag, baseline=rset),
            steerid.calibrate_bench(ROOT / "recordings" / "bench-example"),
            steerid.compare(rset, load),
            steerid.diagnose(rset, plain),
            emps_load,
            steerid.compare(emps, emps_load),
            steerid.next_experiment(rset, load, budget_s=20.0),
        ]


@pytest.mark.scorecard
def test_no_figure_draws_text_over_text(results):
    import matplotlib.pyplot as plt

    problems, n = [], 0
    for res in results:
        for fig in res.plot():
            n += 1
            problems += text_problems(fig, f"{res.step}/{fig.get_label()}")
            plt.close(fig)
    assert n >= 50, n  # every command's figures on the example (39), its story (8) and EMPS (6)
    assert not problems, "\n".join(problems)


@pytest.mark.slow
def test_a_sets_signal_figures_draw_no_text_over_text(tmp_path):
    """simulate's and import's figures (io.setfigures): every kind of the example, the bench example and EMPS (a
    linear axis, its positions in m)."""
    import matplotlib.pyplot as plt
    from steerid.io.figures import collecting
    from steerid.io.setfigures import signal_figures

    problems, labels = [], []
    with warnings.catch_warnings(), collecting() as figs:
        warnings.simplefilter("ignore", SteeridWarning)
        for name in ("example", "bench-example", "emps"):
            signal_figures(steerid.read_set(ROOT / "recordings" / name), tmp_path, "recorded")
    for name, fig in figs:
        problems += text_problems(fig, name)
        labels += [ax.get_ylabel() for ax in fig.axes]
        plt.close(fig)
    assert len(figs) >= 11 and not problems, "\n".join(problems)
    assert "position (m)" in labels and "position (rad)" in labels and "force (N)" in labels, labels


def test_figures_are_written_at_150_dpi_for_slides(tmp_path):
    """A saved figure holds 150 pixels per inch (a 9 in wide figure, its white margin cropped, is 1120 px wide; at
    the 110 dpi it was written at, 820)."""
    import matplotlib.image as mpimg
    from steerid.io.figures import new_figure, save

    fig, ax = new_figure(1, 1, (9, 4))
    ax[0, 0].plot([0, 1], [0, 1])
    ax[0, 0].set_xlabel("time (s)")
    img = mpimg.imread(save(fig, tmp_path, "probe"))
    assert img.shape[1] >= 0.75 * 9 * 150, img.shape


def test_the_checker_sees_an_overlap_and_a_cut_cell():
    """The check itself: two labels at one place, and a table whose cell is narrower than its text."""
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2)
    a.text(0.5, 0.5, "one label here", transform=a.transAxes)
    a.text(0.52, 0.5, "and another", transform=a.transAxes)
    b.axis("off")
    tab = b.table(cellText=[["a cell text far too long for its width"]], colWidths=[0.1])
    tab.auto_set_font_size(False)  # (as steerid's tables: no shrinking to fit)
    tab.set_fontsize(10)
    found = text_problems(fig, "probe")
    plt.close(fig)
    assert any("over" in p for p in found) and any("cell cuts" in p for p in found), found


@pytest.mark.slow
def test_an_adequate_verdict_says_on_its_residual_figure_why_the_structure_is_no_cause(results):
    """The example's diagnosis is adequate while its position residual is not white: the figure says why."""
    import matplotlib.pyplot as plt

    diag = results[2]
    assert diag.value.cause == "none"
    fig = next(f for f in diag.plot() if f.get_label() == "diagnose-residuals-before")
    text = " ".join(" ".join(t.get_text() for t in fig.findobj(match=lambda o: hasattr(o, "get_text"))).split())
    plt.close("all")
    assert "not white" in text and "Why no cause" in text and "verdict is adequate" in text
