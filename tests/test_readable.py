"""The reader's rules for figures, stated in bearingmodel.plotting: at the width the README shows a
figure (the whole column for one it does not show: most figures, which the notebooks and the
documentation site show at full width), its smallest text is at least
MIN_TEXT_PX pixels high, and no legend lies over plotted data (lines, markers, scatter points,
error bars, reference lines; shaded areas are background). save_figure measures both before
saving and writes the measures into the PNG; this test opens every PNG and holds them to the rules.
Also: no absolute path of any machine in the README, the docs pages or a notebook."""

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from bearingmodel.plotting import MIN_TEXT_PX, README_COLUMN_PX, readability, readme_widths, shown_text  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "results" / "figures"


def test_every_committed_figure_keeps_the_rules():
    pngs = sorted(FIGURES.glob("*.png"))
    if not pngs:
        pytest.fail("no results/figures: the results are committed; run make figures")
    rows = list(shown_text(FIGURES, ROOT / "README.md"))
    assert len(rows) == len(pngs)
    small = [f"{s} ({px:.1f} px at {frac:.0%} of the README)" for s, frac, px, _ in rows if px < MIN_TEXT_PX]
    over = [f"{s}: {o}" for s, _, _, o in rows if o != "none"]
    assert not small, f"text smaller than {MIN_TEXT_PX} px as the README shows it: {small}"
    assert not over, f"legends over plotted data: {over}"


def test_the_legend_check_finds_a_legend_on_a_line_and_passes_one_beside_it():
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1], [0.9, 0.9], label="a line through the top")  # two vertices, none in the legend
    ax.set_ylim(0, 1)
    ax.legend(loc="upper right")
    assert readability(fig)["legend_over_data"] == ["axes 0: a line through the top"]
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
    assert readability(fig)["legend_over_data"] == []
    ax.axvspan(0.6, 1.0, color="0.9")  # a shaded band is background
    ax.legend(loc="lower right")
    assert readability(fig)["legend_over_data"] == []
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.bar([0, 1, 2], [0.5, 1.0, 0.5], label="tall bars")  # the middle bar reaches under the legend
    ax.legend(loc="upper center")
    assert readability(fig)["legend_over_data"] == ["axes 0: tall bars"]
    plt.close(fig)


def test_the_text_measure_is_the_font_size_scaled_to_the_width_shown(tmp_path):
    """A figure of w inches shown at W pixels draws a font of p points p / 72 * W / w pixels high."""
    import bearingmodel.plotting as bf

    fig, ax = plt.subplots(figsize=(6, 3))
    ax.set_title("six points", fontsize=6)
    ax.tick_params(labelsize=10)
    ax.xaxis.label.set_fontsize(10)
    m = readability(fig)
    assert m["min_font_pt"] == 6.0
    bf.save_figure(fig, "probe", tmp_path)
    (tmp_path / "README.md").write_text('<td width="50%"><img src="results/figures/probe.png" width="100%"></td>')
    ((stem, frac, px, over),) = shown_text(tmp_path, tmp_path / "README.md")
    assert (stem, frac, over) == ("probe", 0.5, "none")
    # the PNG's width is kept to 0.001 in: 1e-4 of a figure ~6 in wide
    assert px == pytest.approx(6.0 / 72 * 0.5 * README_COLUMN_PX / m["width_in"], rel=1e-3)
    assert readme_widths(tmp_path / "README.md") == {"probe": 0.5}
    plt.close(fig)


def test_no_absolute_path_of_a_machine_in_the_readme_the_docs_or_a_notebook():
    pattern = re.compile(r"(?<![\w.])(/work/|/tmp/|/root/|/home/|/Users/|[A-Z]:\\\\)")
    files = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "notebooks").glob("*.py"))]
    files += sorted((ROOT / "results" / "notebooks").glob("*.ipynb"))
    hits = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in files for m in pattern.finditer(f.read_text())]
    assert not hits, hits
