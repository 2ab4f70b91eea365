"""save_figure lays a figure out once and cuts both files to that layout's tight box: the PNG must be
the one matplotlib's own bbox_inches="tight" writes (pixel for pixel), and the PDF's page may differ
from matplotlib's tight PDF only by how the PDF renderer measures text (less than the padding, so
nothing is cut off)."""

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image, ImageChops  # noqa: E402

from bearingmodel.figures import DPI, save_figure, use_style  # noqa: E402


def _figure():
    use_style()
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.0))
    t = np.linspace(0.0, 0.1, 2000)
    for k, ax in enumerate(axes):
        ax.plot(t, np.sin(2 * np.pi * 50 * t + k), label=f"case {k}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("x [µm]")
        ax.legend(loc="upper right", bbox_to_anchor=(1.0, 1.25))
    fig.suptitle("a long title that reaches past the axes on both sides of the figure, $\\omega_c$ [rad/s]")
    fig.tight_layout()
    return fig


def _media_box(path):
    return [float(v) for v in re.search(rb"MediaBox \[([^\]]*)\]", path.read_bytes()).group(1).split()]


def test_the_png_is_matplotlibs_tight_png_and_the_pdf_page_is_within_the_padding(tmp_path):
    fig = _figure()
    fig.savefig(tmp_path / "tight.png", dpi=DPI, bbox_inches="tight")
    fig.savefig(tmp_path / "tight.pdf", dpi=DPI, bbox_inches="tight")
    save_figure(fig, "once", directory=tmp_path)
    with Image.open(tmp_path / "tight.png") as a, Image.open(tmp_path / "once.png") as b:
        assert a.size == b.size
        assert ImageChops.difference(a.convert("RGBA"), b.convert("RGBA")).getbbox() is None
        # the width recorded for the readability test is the saved image's
        assert abs(float(b.info["bearingmodel width_in"]) - b.size[0] / DPI) < 2.0 / DPI
    pad_pt = 72 * matplotlib.rcParams["savefig.pad_inches"]
    theirs, ours = _media_box(tmp_path / "tight.pdf"), _media_box(tmp_path / "once.pdf")
    assert np.all(np.abs(np.subtract(ours, theirs)) < 0.5 * pad_pt), (theirs, ours)
    # outside IPython's inline backend the figure is left open, as it was, for more drawing
    assert plt.fignum_exists(fig.number)
    assert fig.dpi == matplotlib.rcParams["figure.dpi"]
    plt.close(fig)


def test_two_saves_give_the_same_bytes(tmp_path):
    for name in ("a", "b"):
        fig = _figure()
        save_figure(fig, name, directory=tmp_path)
        plt.close(fig)
    for ext in ("png", "pdf"):
        assert (tmp_path / f"a.{ext}").read_bytes() == (tmp_path / f"b.{ext}").read_bytes()
