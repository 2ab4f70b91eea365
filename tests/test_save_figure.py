"""save_figure lays the PNG out once and cuts it to that layout's tight box: it must be, pixel for
pixel, the PNG matplotlib's own bbox_inches="tight" writes, and the PDF (saved with "tight") the
same bytes as matplotlib's. In a notebook with the inline backend the saved PNG is the figure shown,
and the figure, closed, can still be saved again."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image, ImageChops  # noqa: E402

from bearingmodel.plotting import DPI, readability, save_figure, use_style  # noqa: E402

PDF_META = {"Creator": None, "Producer": None, "CreationDate": None}


def _figure(colorbar=False):
    use_style()
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.0))
    t = np.linspace(0.0, 0.1, 2000)
    for k, ax in enumerate(axes):
        ax.plot(t, np.sin(2 * np.pi * 50 * t + k), label=f"case {k}")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("x [µm]")
        ax.legend(loc="upper right", bbox_to_anchor=(1.0, 1.25))
    if colorbar:
        m = axes[1].pcolormesh(np.random.default_rng(0).random((5, 5)))
        fig.colorbar(m, ax=axes[1], label="level [-]")
    fig.suptitle("a long title that reaches past the axes on both sides of the figure, $\\omega_c$ [rad/s]")
    fig.tight_layout()
    return fig


def _same_pixels(a, b):
    with Image.open(a) as p, Image.open(b) as q:
        return p.size == q.size and ImageChops.difference(p.convert("RGBA"), q.convert("RGBA")).getbbox() is None


def test_the_png_is_matplotlibs_tight_png_and_the_pdf_its_tight_pdf(tmp_path):
    for colorbar in (False, True):
        fig = _figure(colorbar)
        fig.savefig(tmp_path / "tight.png", dpi=DPI, bbox_inches="tight")
        fig.savefig(tmp_path / "tight.pdf", dpi=DPI, bbox_inches="tight", metadata=PDF_META)
        save_figure(fig, "once", directory=tmp_path)
        assert _same_pixels(tmp_path / "tight.png", tmp_path / "once.png")
        assert (tmp_path / "tight.pdf").read_bytes() == (tmp_path / "once.pdf").read_bytes()
        with Image.open(tmp_path / "once.png") as png:  # the width recorded is the saved image's
            # the PNG is cut to whole pixels (under 1 px) and width_in kept to 0.001 in (0.15 px): 2 px
            assert abs(float(png.info["bearingmodel width_in"]) - png.size[0] / DPI) < 2.0 / DPI
            assert float(png.info["bearingmodel width_in"]) == round(readability(fig)["width_in"], 3)
        # outside IPython's inline backend the figure stays open, as it was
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


def test_under_the_inline_backend_the_saved_png_is_shown_and_the_figure_can_be_saved_again(tmp_path, monkeypatch):
    from IPython.core.interactiveshell import InteractiveShell

    shown = []
    monkeypatch.setattr("IPython.display.display", lambda obj, **kw: shown.append(obj))
    InteractiveShell.instance()
    plt.switch_backend("module://matplotlib_inline.backend_inline")
    try:
        fig = _figure()
        save_figure(fig, "a", directory=tmp_path)
        assert not plt.fignum_exists(fig.number)  # closed: plt.show() draws it no more
        save_figure(fig, "b", directory=tmp_path)  # a closed figure saves again, the same
    finally:
        plt.switch_backend("Agg")
        InteractiveShell.clear_instance()
    assert [s.data for s in shown] == [(tmp_path / f"{n}.png").read_bytes() for n in ("a", "b")]
    with Image.open(tmp_path / "a.png") as png:  # shown at the inline backend's own size (figure.dpi)
        assert shown[0].width == round(png.size[0] * matplotlib.rcParams["figure.dpi"] / DPI)
    assert _same_pixels(tmp_path / "a.png", tmp_path / "b.png")


def test_a_figure_is_drawn_four_times_where_bbox_inches_tight_draws_it_five(tmp_path, monkeypatch):
    # what save_figure's docstring and the README claim: one layout (measures, PNG box), the PNG's
    # draw, the PDF's layout and draw; readability + two tight saves did 1 + 2 + 2
    import matplotlib.figure

    draws = []
    plain = matplotlib.figure.Figure.draw
    monkeypatch.setattr(matplotlib.figure.Figure, "draw", lambda self, r: (draws.append(1), plain(self, r))[1])
    fig = _figure()
    save_figure(fig, "counted", directory=tmp_path)
    assert len(draws) == 4
    draws.clear()
    readability(fig)
    for ext in ("png", "pdf"):
        fig.savefig(tmp_path / f"tight.{ext}", dpi=DPI, bbox_inches="tight")
    assert len(draws) == 5
    plt.close(fig)
