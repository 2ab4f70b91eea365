"""Figure style, the study's plotting helpers and the functions that save figures and tables.

:func:`~bearingmodel.plotting.use_style` sets the figures' look
(:data:`~bearingmodel.plotting.STYLE`) and :data:`~bearingmodel.plotting.COLORS` gives colours one
meaning across every figure. :func:`~bearingmodel.plotting.save_figure` writes PNG and PDF,
byte-stable (fixed dpi, no timestamps or software tags) and atomically, with the readability
measures (:func:`~bearingmodel.plotting.readability`) in the PNG;
:func:`~bearingmodel.plotting.save_table` and :func:`~bearingmodel.plotting.save_text` write the
tables. The figure helpers (:func:`~bearingmodel.plotting.stacked_spectra`,
:func:`~bearingmodel.plotting.envelope_pairs`, :func:`~bearingmodel.plotting.pulse_and_response`,
:func:`~bearingmodel.plotting.spectrum_and_envelope`, :func:`~bearingmodel.plotting.plot_checked`)
draw the studies' recurring figures.
"""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np

#: The resolution of the saved PNGs [dots per inch].
DPI = 150


def results_dir() -> Path:
    """Where :func:`save_figure` and :func:`save_table` write: ``$BEARINGMODEL_RESULTS``, else ``results/``.

    ``results/`` is taken in the working directory. ``make figures`` points the variable at the
    repository's ``results/`` and ``make quick`` at ``build/quick``.

    Returns
    -------
    pathlib.Path
        The results folder.

    Examples
    --------
    >>> import os
    >>> from bearingmodel.plotting import results_dir
    >>> before = os.environ.get("BEARINGMODEL_RESULTS")
    >>> os.environ["BEARINGMODEL_RESULTS"] = "/tmp/out"
    >>> results_dir().as_posix()
    '/tmp/out'
    >>> if before is None:
    ...     del os.environ["BEARINGMODEL_RESULTS"]
    ... else:
    ...     os.environ["BEARINGMODEL_RESULTS"] = before
    """
    return Path(os.environ.get("BEARINGMODEL_RESULTS", "results"))


#: A study's curves share one colour map, sampled in a fixed order.
CMAP = "viridis"
#: Colours with one meaning across every figure.
COLORS = {
    "healthy": "0.45",
    "defect": "C3",
    "model": "C0",
    "measured": "C1",
    "reference": "k",
    "bpfo": "C3",
    "shaft": "C2",
}

#: The figures' matplotlib rcParams (:func:`~bearingmodel.plotting.use_style`): size, grid, fonts, and what keeps the
#: saved files byte-stable (a fixed SVG hash salt, a fixed PDF compression).
STYLE = {
    "figure.figsize": (7.0, 4.0),
    "figure.dpi": 100,
    "savefig.dpi": DPI,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "font.size": 9,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "svg.hashsalt": "bearingmodel",
    "pdf.compression": 6,
}


def use_style() -> None:
    """Set the figures' style: :data:`~bearingmodel.plotting.STYLE` into matplotlib's rcParams.

    Examples
    --------
    >>> import matplotlib as mpl
    >>> from bearingmodel.plotting import use_style
    >>> with mpl.rc_context():  # restores the rcParams after
    ...     use_style()
    ...     print(mpl.rcParams["savefig.dpi"], mpl.rcParams["font.size"])
    150.0 9.0
    """
    mpl.rcParams.update(STYLE)


def study_colors(n: int):
    """``n`` colours from the study colour map (:data:`~bearingmodel.plotting.CMAP`), in a fixed order.

    Sampled evenly from 0.1 to 0.9 of the map (0.1 alone for ``n = 1``).

    Parameters
    ----------
    n : int
        The number of colours.

    Returns
    -------
    list of tuple
        RGBA colours.

    Examples
    --------
    >>> from bearingmodel.plotting import study_colors
    >>> print([" ".join(f"{c:.3f}" for c in rgba) for rgba in study_colors(2)])
    ['0.283 0.141 0.458 1.000', '0.741 0.873 0.150 1.000']
    """
    cmap = mpl.colormaps[CMAP]
    return [cmap(0.1 + 0.8 * i / max(n - 1, 1)) for i in range(n)]


def mark_harmonics(
    ax,
    fundamental: float,
    n: int = 4,
    label: str = "BPFO",
    color: str | None = None,
    fmax: float | None = None,
    orders=None,
) -> None:
    """Dashed vertical lines at k * ``fundamental``, labelled k x ``label``.

    k = 1..n, or the multiples ``orders`` (e.g. (2, 4, 6) of BSF for a ball defect's lines); the
    lines stop at the first one beyond ``fmax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    fundamental : float
        The fundamental frequency [Hz].
    n : int, optional
        The number of harmonics (default 4).
    label : str, optional
        The fundamental's name (default ``"BPFO"``).
    color : str, optional
        The lines' colour (default ``COLORS["bpfo"]``).
    fmax : float, optional
        The highest frequency marked [Hz] (default: the axes' right limit).
    orders : sequence of int, optional
        The multiples marked instead of 1..n.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from bearingmodel.plotting import mark_harmonics
    >>> fig, ax = plt.subplots()
    >>> _ = ax.set_xlim(0, 500)
    >>> mark_harmonics(ax, 107.4)
    >>> print([t.get_text() for t in ax.texts])
    ['BPFO', '2×BPFO', '3×BPFO', '4×BPFO']
    >>> plt.close(fig)
    """
    color = color or COLORS["bpfo"]
    lim = fmax if fmax is not None else ax.get_xlim()[1]
    for k in orders if orders is not None else range(1, n + 1):
        f = k * fundamental
        if f > lim:
            break
        ax.axvline(f, color=color, lw=0.8, ls="--", alpha=0.7, zorder=0)
        label_line(ax, f, 1.0, f"{k}×{label}" if k > 1 else label, color)


def label_line(ax, f: float, height: float, text: str, color: str) -> None:
    """``text`` just right of the vertical line at ``f`` [Hz], at ``height`` (axes fraction), top-aligned.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    f : float
        The line's frequency [Hz] (data coordinates).
    height : float
        The label's height, as a fraction of the axes.
    text : str
        The label.
    color : str
        Its colour.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from bearingmodel.plotting import label_line
    >>> fig, ax = plt.subplots()
    >>> label_line(ax, 29.95, 0.9, "$f_s$", "C2")
    >>> print(ax.texts[0].get_text())
    $f_s$
    >>> plt.close(fig)
    """
    ax.annotate(
        text,
        (f, height),
        xycoords=("data", "axes fraction"),
        xytext=(2, -2),
        textcoords="offset points",
        ha="left",
        va="top",
        fontsize=7,
        color=color,
    )


def mark_sidebands(
    ax,
    center: float,
    spacing: float,
    n: int = 2,
    label: str = "$f_s$",
    color: str | None = None,
    top: float | None = None,
) -> None:
    """Dotted vertical lines at ``center`` +- k ``spacing`` (k = 1..n), the outermost pair labelled.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    center : float
        The carrier's frequency [Hz].
    spacing : float
        The sidebands' spacing [Hz].
    n : int, optional
        The number of sideband pairs (default 2).
    label : str, optional
        The spacing's name (default ``"$f_s$"``).
    color : str, optional
        The lines' colour (default ``COLORS["shaft"]``).
    top : float, optional
        An axes fraction: the lines stop there, below the harmonics' labels, and the label sits
        just above their ends (default: full height, the label at 0.85).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from bearingmodel.plotting import mark_sidebands
    >>> fig, ax = plt.subplots()
    >>> mark_sidebands(ax, 162.2, 29.95)
    >>> print(len(ax.lines), ax.texts[0].get_text())
    4 ±k·$f_s$
    >>> plt.close(fig)
    """
    color = color or COLORS["shaft"]
    for k in range(1, n + 1):
        for sign in (-1, 1):
            ax.axvline(
                center + sign * k * spacing,
                ymax=1.0 if top is None else top,
                color=color,
                lw=0.8,
                ls=":",
                alpha=0.9,
                zorder=0,
            )
    label_line(
        ax, center + n * spacing, 0.85 if top is None else top + 0.05, f"±{label}" if n == 1 else f"±k·{label}", color
    )


#: Prefix of the temporary files that every save_* function moves into place.
TMP_PREFIX = ".tmp-"


#: The members' spread, relative to their mean, below which plot_checked draws a sensitive case as one
#: run (its twins drift apart, slowly, but its ensemble members agree).
SCATTER = 1e-3


def plot_checked(ax, x, table, column, *, marker="o", color=None, label=None, log=False, scale=1.0):
    """``table[column]`` against ``x`` as a line, with a study's sensitivity verdicts.

    The verdicts are those of :func:`~bearingmodel.analysis.chaos.checked_measures`: filled markers
    for runs checked regular, open markers with bars of +- the ensemble's standard deviation
    (``column + "_sd"``) for the sensitive cases whose members scatter (by more than
    :data:`~bearingmodel.plotting.SCATTER` of their mean). A sensitive case whose members agree to
    within that (a slow divergence of the twins) is its one run, drawn as one. The legend names what
    the open markers are.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes.
    x : array_like
        The abscissae.
    table : pandas.DataFrame or xarray.Dataset
        The checked measures: ``column``, ``column + "_sd"``, ``sensitivity`` and ``members``.
    column : str
        The measure drawn.
    marker : str, optional
        The marker (default ``"o"``).
    color : str, optional
        The colour (default: the axes' next).
    label : str, optional
        The legend label of the regular runs (and, with it, of the sensitive ones).
    log : bool, optional
        A logarithmic y axis (default False).
    scale : float, optional
        The values are multiplied by it (default 1), e.g. 1e6 for m to µm.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> from bearingmodel.plotting import plot_checked
    >>> table = pd.DataFrame({"a": [1.0, 2.0, 3.0], "a_sd": [0.0, 0.5, 0.0],
    ...                       "sensitivity": ["regular", "sensitive", "regular"], "members": [1, 16, 1]})
    >>> fig, ax = plt.subplots()
    >>> plot_checked(ax, [0, 1, 2], table, "a", label="a")
    >>> print(ax.get_legend_handles_labels()[1])
    ['a', 'a: sensitive, mean ± SD of 16 members']
    >>> plt.close(fig)
    """
    x = np.asarray(x, float)
    y = np.asarray(table[column], float) * scale
    sd = np.asarray(table[column + "_sd"], float) * scale
    # open markers where the members do scatter; a sensitive case whose members agree to within
    # SCATTER of the mean (a slow divergence of the twins) is its one run, drawn as one
    sens = (np.asarray(table["sensitivity"]) == "sensitive") & (sd > SCATTER * np.abs(y))
    (line,) = (ax.semilogy if log else ax.plot)(x, y, "-", color=color, lw=1.0)
    c = line.get_color()
    ax.plot(x[~sens], y[~sens], marker, ls="none", ms=4, color=c, label=label)
    if sens.any():
        n = int(np.max(np.asarray(table["members"])[sens]))
        ax.errorbar(
            x[sens],
            y[sens],
            yerr=sd[sens],
            fmt=marker,
            mfc="white",
            ms=5,
            capsize=2,
            color=c,
            label=f"{label}: sensitive, mean ± SD of {n} members" if label else None,
        )


def _write_atomically(directory: Path, filename: str, write) -> None:
    """Call ``write(tmp_path)`` on a temporary file in ``directory``, then move it to ``filename``.

    An interrupted run never leaves half a file under a final name; the temporary file of a run that
    was killed mid-write (SIGKILL skips the clean-up below) is removed by the next save of that name.
    """
    directory.mkdir(parents=True, exist_ok=True)
    for left in directory.glob(f"{TMP_PREFIX}{filename}-*"):
        left.unlink(missing_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=f"{TMP_PREFIX}{filename}-")
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, directory / filename)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _tables_dir(directory: Path | None) -> Path:
    return Path(directory) if directory is not None else results_dir() / "tables"


#: The readability rules every saved figure is measured against (tests/test_readable.py reads the
#: measures from each PNG): the smallest text, as shown at the README's width of the figure
#: (README_COLUMN_PX times its width="NN%", or the whole column for a figure not in the README),
#: at least MIN_TEXT_PX pixels; no legend over plotted data.
README_COLUMN_PX = 880
#: The smallest text allowed, as shown at the README's width of the figure [px].
MIN_TEXT_PX = 7.0


def _inside(points, box) -> np.ndarray:
    """Which of ``points`` (display coordinates, N x 2) lie inside ``box`` (a Bbox)."""
    q = np.asarray(points, float).reshape(-1, 2)
    return (q[:, 0] > box.x0) & (q[:, 0] < box.x1) & (q[:, 1] > box.y0) & (q[:, 1] < box.y1)


def _segments_hit(points, box) -> bool:
    """Whether the polyline ``points`` (display coordinates, N x 2) enters ``box`` (a Bbox): a
    vertex inside, or a segment that crosses it (its bounding box overlaps the box and the box's
    corners do not all lie on one side of its line), for all segments at once."""
    p = np.asarray(points, float).reshape(-1, 2)
    p = p[np.all(np.isfinite(p), axis=1)]
    if p.size == 0:
        return False
    if _inside(p, box).any():
        return True
    a, b = p[:-1], p[1:]
    near = (
        (np.minimum(a[:, 0], b[:, 0]) < box.x1)
        & (np.maximum(a[:, 0], b[:, 0]) > box.x0)
        & (np.minimum(a[:, 1], b[:, 1]) < box.y1)
        & (np.maximum(a[:, 1], b[:, 1]) > box.y0)
    )
    a, d = a[near], (b - a)[near]
    if not a.size:
        return False
    corners = np.array([[box.x0, box.y0], [box.x1, box.y0], [box.x0, box.y1], [box.x1, box.y1]])
    side = d[:, None, 0] * (corners[None, :, 1] - a[:, None, 1]) - d[:, None, 1] * (corners[None, :, 0] - a[:, None, 0])
    return bool(np.any((side.max(axis=1) > 0) & (side.min(axis=1) < 0)))


def readability(fig) -> dict:
    """The measures of the readability rules for ``fig`` as it will be saved (tight bounding box).

    The rules are those of :data:`~bearingmodel.plotting.MIN_TEXT_PX` and
    :data:`~bearingmodel.plotting.README_COLUMN_PX`: the figure is laid out once at the PNG's dpi,
    as a draw lays it out (without painting the pixels).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.

    Returns
    -------
    dict
        ``width_in`` its width [in], ``min_font_pt`` the smallest font size of any visible text [pt],
        and ``legend_over_data``, the legends that lie over plotted data (lines, markers, scatter
        points, error bars, bars, reference lines; shaded areas are background), as ``"axes k:
        label"`` entries.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from bearingmodel.plotting import readability
    >>> fig, ax = plt.subplots(figsize=(4.0, 3.0))
    >>> _ = ax.plot([0, 1], [0, 1], label="data")
    >>> _ = ax.legend(loc="center", fontsize=6)  # the smallest text, over the line
    >>> m = readability(fig)
    >>> print(f"{m['min_font_pt']:.1f}", m["legend_over_data"])
    6.0 ['axes 0: data']
    >>> plt.close(fig)
    """
    return _laid_out(fig)[0]


def _laid_out(fig):
    """``fig`` laid out once at the PNG's dpi, as a draw lays it out (without painting the pixels):
    (:func:`~bearingmodel.plotting.readability`'s measures, the tight box [in]). The dpi is restored
    after, and a figure's
    window is not resized meanwhile (its manager set aside, as savefig does)."""
    canvas = fig.canvas
    manager, dpi = canvas.manager, fig.dpi
    canvas.manager = None
    try:
        fig.dpi = DPI
        fig.draw_without_rendering()
        r = canvas.get_renderer()
        tight = fig.get_tightbbox(r)
        return _measures(fig, r, tight), tight
    finally:
        fig.dpi = dpi
        canvas.manager = manager


def _measures(fig, r, tight) -> dict:
    """:func:`readability`'s measures of ``fig`` laid out by the renderer ``r``, ``tight`` its tight box."""
    from matplotlib.collections import LineCollection, PathCollection
    from matplotlib.lines import Line2D
    from matplotlib.text import Text

    width = tight.width + 2 * mpl.rcParams["savefig.pad_inches"]
    sizes = [t.get_fontsize() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]
    over = []
    axes = fig.get_axes()
    legends = [(ax.get_legend(), [ax]) for ax in axes if ax.get_legend() is not None]
    legends += [(leg, axes) for leg in fig.legends]
    for leg, targets in legends:
        box = leg.get_window_extent(r).shrunk(0.98, 0.98)
        for ax in targets:
            k = axes.index(ax)
            for art in ax.get_children():
                if not art.get_visible():
                    continue
                if isinstance(art, Line2D):
                    xy = art.get_transform().transform(np.column_stack(art.get_data()).astype(float))
                    hit = _segments_hit(xy, box) if art.get_linestyle() not in ("None", "none", "") else False
                    if not hit and art.get_marker() not in (None, "None", "none", ""):
                        hit = bool(_inside(xy, box).any())
                elif isinstance(art, (LineCollection, PathCollection)) and len(art.get_offsets()):
                    xy = art.get_offset_transform().transform(np.asarray(art.get_offsets(), float))
                    hit = bool(_inside(xy, box).any())
                    if not hit:  # error bars: their segments
                        hit = any(
                            _segments_hit(art.get_transform().transform(p.vertices), box) for p in art.get_paths()
                        )
                else:
                    continue
                if hit:
                    over.append(
                        f"axes {k}: {art.get_label() if not art.get_label().startswith('_') else type(art).__name__}"
                    )
            for bars in ax.containers:  # bar charts: their bars are data
                if hasattr(bars, "patches") and any(
                    p.get_visible() and p.get_window_extent(r).overlaps(box) for p in bars.patches
                ):
                    over.append(f"axes {k}: {bars.get_label() or 'bars'}")
    return {"width_in": float(width), "min_font_pt": float(min(sizes)) if sizes else 0.0, "legend_over_data": over}


IMG = re.compile(r'<img src="results/figures/([\w.-]+)\.png"[^>]*?(?:width="(\d+)%")?[^>]*>')


def readme_widths(readme: Path) -> dict:
    """{figure stem: the fraction of the README column it is shown at}: an <img width="NN%">, inside
    a table cell <td width="MM%"> if it is in one (NN% of MM%)."""
    text = readme.read_text()
    out = {}
    cells = [(m.start(), m.end(), m.group(1)) for m in re.finditer(r"<td([^>]*)>.*?</td>", text, flags=re.S)]
    for m in IMG.finditer(text):
        frac = int(m.group(2)) / 100 if m.group(2) else 1.0
        for start, end, attrs in cells:
            if start <= m.start() < end:
                w = re.search(r'width="(\d+)%"', attrs)
                frac *= int(w.group(1)) / 100 if w else 1.0
        out[m.group(1)] = min(out.get(m.group(1), 1.0), frac)
    return out


def shown_text(folder: Path, readme: Path):
    """Per PNG of ``folder``: (stem, the fraction of the README column it is shown at, the height of
    its smallest text there [px], the legends over data that :func:`readability` found)."""
    from PIL import Image

    widths = readme_widths(readme)
    for png in sorted(folder.glob("*.png")):
        with Image.open(png) as im:
            t, width_px = im.info, im.size[0]
        fraction = widths.get(png.stem, 1.0)
        shown_px = min(fraction * README_COLUMN_PX, width_px)
        text_px = float(t["bearingmodel min_font_pt"]) / 72 * shown_px / float(t["bearingmodel width_in"])
        yield png.stem, fraction, text_px, t["bearingmodel legend_over_data"]


def save_figure(fig, stem: str, directory: Path | None = None) -> None:
    """Save ``fig`` as ``<stem>.png`` and ``<stem>.pdf`` in results/figures (or ``directory``).

    In a notebook with the inline backend, the saved PNG is shown as the cell's figure and ``fig``
    closed (what is drawn on it after saving is not shown; save it again to show it).

    Fixed dpi and no timestamps or software tags, so a rebuild gives the same bytes; written
    atomically. The PNG carries the measures of :func:`~bearingmodel.plotting.readability` in its text chunks, which
    tests/test_readable.py holds against the rules. Returns nothing, so that a cell ending with it
    displays no path.

    The PNG is laid out once: that layout at its dpi gives the measures and the tight box it is
    cut to, the same pixels as ``bbox_inches="tight"``, which would lay it out again. The PDF keeps
    ``bbox_inches="tight"`` (its renderer measures text otherwise, so its box is its own). With the
    inline backend's own drawing replaced by the saved PNG, a figure is laid out or drawn four times
    instead of seven.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    stem : str
        The files' name without extension.
    directory : pathlib.Path, optional
        The folder (default: ``results_dir() / "figures"``, :func:`~bearingmodel.plotting.results_dir`).

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import matplotlib.pyplot as plt
    >>> from bearingmodel.plotting import save_figure
    >>> tmp = Path(tempfile.mkdtemp())
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [0, 1])
    >>> save_figure(fig, "line", tmp)
    >>> print(sorted(p.name for p in tmp.iterdir()))
    ['line.pdf', 'line.png']
    >>> first = (tmp / "line.png").read_bytes()
    >>> save_figure(fig, "line", tmp)
    >>> (tmp / "line.png").read_bytes() == first
    True
    >>> plt.close(fig)
    >>> shutil.rmtree(tmp)
    """
    import io

    from matplotlib.layout_engine import PlaceHolderLayoutEngine

    out = Path(directory) if directory is not None else results_dir() / "figures"
    m, tight = _laid_out(fig)
    png_meta = {
        "Software": None,
        "bearingmodel width_in": f"{m['width_in']:.3f}",
        "bearingmodel min_font_pt": f"{m['min_font_pt']:.2f}",
        "bearingmodel legend_over_data": "; ".join(dict.fromkeys(m["legend_over_data"])) or "none",
    }
    engine = fig.get_layout_engine()
    # tight_layout() leaves a placeholder engine that lays nothing out, for which savefig would lay
    # the figure out again: set aside while the PNG is drawn (unless the rc would put another in)
    if isinstance(engine, PlaceHolderLayoutEngine) and not (
        mpl.rcParams["figure.autolayout"] or mpl.rcParams["figure.constrained_layout.use"]
    ):
        fig.set_layout_engine(None)
    png = io.BytesIO()
    try:
        fig.savefig(
            png, format="png", dpi=DPI, metadata=png_meta, bbox_inches=tight.padded(mpl.rcParams["savefig.pad_inches"])
        )
    finally:
        if fig.get_layout_engine() is not engine:
            fig.set_layout_engine(engine)
    png = png.getvalue()  # kept: it is also the figure the notebook shows
    _write_atomically(out, f"{stem}.png", lambda tmp: Path(tmp).write_bytes(png))
    pdf_meta = {"Creator": None, "Producer": None, "CreationDate": None}
    _write_atomically(
        out, f"{stem}.pdf", lambda tmp: fig.savefig(tmp, format="pdf", dpi=DPI, metadata=pdf_meta, bbox_inches="tight")
    )
    _show_saved(fig, png)


def _show_saved(fig, png: bytes) -> None:
    """Under IPython's inline backend: display the saved PNG (its bytes ``png``) as the figure (at
    the size the backend would draw it, figure.dpi) and close ``fig``, so that neither plt.show()
    nor the end of the cell draws it again; the closed figure gets a canvas of its own back, so that
    it can be saved again. Anywhere else (a script, an interactive backend) nothing happens."""
    if "inline" not in mpl.get_backend():
        return
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
    except ImportError:
        return
    if get_ipython() is None:
        return
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    width_px = int.from_bytes(png[16:20], "big")  # the PNG's IHDR chunk: width, then height
    display(Image(data=png, width=round(width_px * fig.dpi / DPI)))
    plt.close(fig)
    FigureCanvasAgg(fig)  # close() left a bare canvas, which cannot draw


def save_table(df, name: str, directory: Path | None = None, float_format: str = "%.6g") -> None:
    """Write a pandas DataFrame to results/tables/<name>.csv atomically (returns nothing).

    No index column, ``"\\n"`` line endings, floats by ``float_format``.

    Parameters
    ----------
    df : pandas.DataFrame
        The table.
    name : str
        The file's name without ``.csv``.
    directory : pathlib.Path, optional
        The folder (default: ``results_dir() / "tables"``, :func:`~bearingmodel.plotting.results_dir`).
    float_format : str, optional
        The format of the floats (default ``"%.6g"``).

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import pandas as pd
    >>> from bearingmodel.plotting import save_table
    >>> tmp = Path(tempfile.mkdtemp())
    >>> save_table(pd.DataFrame({"load_n": [424.0], "x_rms_m": [1.23456789e-6]}), "t", tmp)
    >>> print((tmp / "t.csv").read_text(), end="")
    load_n,x_rms_m
    424,1.23457e-06
    >>> shutil.rmtree(tmp)
    """
    _write_atomically(
        _tables_dir(directory),
        f"{name}.csv",
        lambda tmp: df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n"),
    )


def save_text(text: str, filename: str, directory: Path | None = None) -> None:
    """Write ``text`` to results/tables/<filename> atomically (returns nothing).

    UTF-8, ``"\\n"`` line endings.

    Parameters
    ----------
    text : str
        The text.
    filename : str
        The file's name, with its extension.
    directory : pathlib.Path, optional
        The folder (default: ``results_dir() / "tables"``, :func:`~bearingmodel.plotting.results_dir`).

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> from bearingmodel.plotting import save_text
    >>> tmp = Path(tempfile.mkdtemp())
    >>> save_text("twin check: 2 of 2 runs regular", "check.txt", tmp)
    >>> print((tmp / "check.txt").read_text())
    twin check: 2 of 2 runs regular
    >>> shutil.rmtree(tmp)
    """
    _write_atomically(
        _tables_dir(directory), filename, lambda tmp: Path(tmp).write_text(text, encoding="utf-8", newline="\n")
    )


def stacked_spectra(
    freq,
    rows,
    side_labels,
    fundamental,
    baselines=None,
    fmax=1000.0,
    scale=1e6,
    shared_y=True,
    ylabel="amplitude of $x$ [µm]",
    xlabel="frequency [Hz]",
    title="",
    n_harmonics=6,
    harmonic_label="BPFO",
    panel_height=1.45,
):
    """One panel per spectrum of ``rows`` (each an amplitude array over ``freq``), stacked.

    ``baselines`` are drawn mirrored below the axis, filled in the healthy grey, so that a baseline
    equal to its row stays visible (the tick labels give magnitudes); the rows take the study
    colours in order; ``side_labels`` go to the right of each panel; the harmonics of
    ``fundamental`` are marked.

    Parameters
    ----------
    freq : numpy.ndarray
        The frequencies [Hz].
    rows : sequence of array_like
        The spectra, each over ``freq`` (units of the signal, e.g. [m]).
    side_labels : sequence of str
        One label per panel, in the right margin.
    fundamental : float
        The frequency whose harmonics are marked [Hz].
    baselines : sequence of array_like, optional
        Spectra of the shape of ``rows`` drawn mirrored below each.
    fmax : float, optional
        The highest frequency shown [Hz] (default 1000).
    scale : float, optional
        The amplitudes are multiplied by it (default 1e6: m to µm).
    shared_y : bool, optional
        One y scale set by the tallest line of any panel (default True), else each panel its own.
    ylabel, xlabel, title : str, optional
        The axis labels and the title.
    n_harmonics : int, optional
        The harmonics marked (default 6).
    harmonic_label : str, optional
        The fundamental's name (default ``"BPFO"``).
    panel_height : float, optional
        The height of one panel [in] (default 1.45).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure.
    axes : numpy.ndarray of matplotlib.axes.Axes
        The panels, top to bottom.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from bearingmodel.plotting import stacked_spectra
    >>> freq = np.linspace(0.0, 1000.0, 1001)
    >>> rows = [1e-6 * np.exp(-((freq - 107.4 * k) ** 2)) for k in (1, 2)]
    >>> fig, axes = stacked_spectra(freq, rows, ["a", "b"], 107.4, baselines=[0.5 * r for r in rows])
    >>> print(len(axes), axes[-1].get_xlabel())
    2 frequency [Hz]
    >>> plt.close(fig)
    """
    import matplotlib.ticker as mticker

    n = len(rows)
    fig, axes = plt.subplots(n, 1, figsize=(7.0, panel_height * n + 0.8), sharex=True, sharey=shared_y, squeeze=False)
    axes = axes[:, 0]
    band = freq <= fmax
    tallest = []
    for k, (ax, row, label, color) in enumerate(zip(axes, rows, side_labels, study_colors(n))):
        lines = [np.asarray(row)[band] * scale]
        if baselines is not None:
            base = np.asarray(baselines[k])[band] * scale
            ax.fill_between(freq[band], -base, 0, color=COLORS["healthy"], lw=0)
            lines.append(base)
            ax.axhline(0, color="k", lw=0.5)
            ax.yaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{abs(v):g}"))
        ax.plot(freq[band], lines[0], color=color, lw=1.0)
        tallest.append(max(line.max() for line in lines))
        ax.text(1.01, 0.5, label, transform=ax.transAxes, ha="left", va="center", fontsize=9)
        ax.set_xlim(0, fmax)
        low = -1.15 if baselines is not None else 0.0
        if not shared_y:
            ax.set_ylim(low * tallest[-1], 1.15 * tallest[-1])
        mark_harmonics(ax, fundamental, n=n_harmonics, label=harmonic_label, fmax=fmax)
    if shared_y:
        axes[0].set_ylim((-1.15 if baselines is not None else 0.0) * max(tallest), 1.15 * max(tallest))
    axes[n // 2].set_ylabel(ylabel)
    axes[-1].set_xlabel(xlabel)
    axes[0].set_title(title, fontsize=9)
    return fig, axes


def envelope_pairs(
    rows, titles, fmax=600.0, line_label="BPFI", spacing_label="$f_s$", orders=(1, 2, 3), sideband_top=None
):
    """Measured beside model envelope spectra, one row per record (notebooks 11, 12).

    Each panel has its own scale; the fundamental's multiples ``orders``, the sidebands of the first
    marked line (+- 1, 2 spacings) and the spacing's own line are marked.

    Parameters
    ----------
    rows : list of dict
        One per record: ``measured`` and ``model`` (each an envelope
        :class:`~bearingmodel.signal.spectra.Spectrum`, 1-D), ``line`` (the fundamental [Hz] whose
        multiples ``orders`` are marked, e.g. BSF with (2, 4, 6)), ``spacing`` [Hz] and ``label`` for
        the right margin.
    titles : tuple of str
        The two column titles.
    fmax : float, optional
        The highest frequency shown [Hz] (default 600).
    line_label : str, optional
        The fundamental's name (default ``"BPFI"``).
    spacing_label : str, optional
        The spacing's name (default ``"$f_s$"``).
    orders : sequence of int, optional
        The multiples of ``line`` marked (default (1, 2, 3)).
    sideband_top : float, optional
        Where the sideband lines stop, an axes fraction (:func:`~bearingmodel.plotting.mark_sidebands`).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure.
    axes : numpy.ndarray of matplotlib.axes.Axes
        The panels, shape (records, 2).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from bearingmodel.plotting import envelope_pairs
    >>> from bearingmodel.signal import Spectrum
    >>> freq = np.linspace(0.0, 1000.0, 2001)
    >>> env = Spectrum(freq, 1.0 + np.exp(-((freq - 162.2) ** 2)), "hann")
    >>> row = {"measured": env, "model": env, "line": 162.2, "spacing": 29.95, "label": "IR007"}
    >>> fig, axes = envelope_pairs([row], ("measured", "model"))
    >>> print(axes.shape, axes[0, 0].get_title())
    (1, 2) measured
    >>> plt.close(fig)
    """
    fig, axes = plt.subplots(len(rows), 2, figsize=(10.0, 1.75 * len(rows) + 0.9), sharex=True, squeeze=False)
    for ax_row, row in zip(axes, rows):
        for ax, key, color in ((ax_row[0], "measured", COLORS["measured"]), (ax_row[1], "model", COLORS["model"])):
            e = row[key]
            sel = (e.freq > 2) & (e.freq <= fmax)
            ax.plot(e.freq[sel], e.amplitude[sel], color=color, lw=0.7)
            ax.set_xlim(0, fmax)
            ax.set_ylim(0, 1.3 * e.amplitude[sel].max())
            mark_harmonics(ax, row["line"], label=line_label, fmax=fmax, orders=orders)
            mark_sidebands(ax, orders[0] * row["line"], row["spacing"], n=2, label=spacing_label, top=sideband_top)
            mark_harmonics(ax, row["spacing"], n=1, label=spacing_label, color=COLORS["shaft"], fmax=fmax)
            ax.set_ylabel("env. [m/s²]")
        ax_row[1].text(1.02, 0.5, row["label"], transform=ax_row[1].transAxes, va="center", fontsize=8)
    axes[0, 0].set_title(titles[0], fontsize=9)
    axes[0, 1].set_title(titles[1], fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("frequency [Hz]   (each panel its own scale)")
    fig.subplots_adjust(hspace=0.35, wspace=0.25, right=0.9)
    return fig, axes


def pulse_and_response(t_ms, delta, in_zone, healthy, defective, *, delta_label, defect_label, title, xlabel, lw=0.7):
    """Two panels over time (notebooks 11, 12): the defect's Delta above, the accelerations below.

    The healthy and the defective bearing's acceleration share the lower panel; the times
    ``in_zone`` are shaded in both.

    Parameters
    ----------
    t_ms : array_like
        The time [ms].
    delta : array_like
        The defect's Delta [m], shown in µm.
    in_zone : array_like of bool
        The samples shaded (e.g. the defect in the load zone).
    healthy, defective : array_like
        The accelerations [m/s^2].
    delta_label : str
        The upper panel's y label.
    defect_label : str
        The defective curve's legend label.
    title : str
        The figure's title.
    xlabel : str
        The time axis's label.
    lw : float, optional
        The defective curve's line width (default 0.7).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure.
    axes : numpy.ndarray of matplotlib.axes.Axes
        The two panels.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from bearingmodel.plotting import pulse_and_response
    >>> t = np.linspace(0.0, 10.0, 201)
    >>> delta = 1e-6 * (np.abs(t - 5.0) < 0.5)
    >>> fig, axes = pulse_and_response(t, delta, t > 4.0, np.sin(t), 3 * np.sin(t), delta_label="Delta [µm]",
    ...                                defect_label="outer race", title="", xlabel="time [ms]")
    >>> print(len(axes), axes[1].get_legend_handles_labels()[1])
    2 ['healthy', 'outer race']
    >>> plt.close(fig)
    """
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.0), sharex=True)
    for ax in axes:
        ax.fill_between(t_ms, 0, 1, where=in_zone, color="C2", alpha=0.12, lw=0, transform=ax.get_xaxis_transform())
    axes[0].plot(t_ms, np.asarray(delta) * 1e6, color=COLORS["defect"], lw=0.8)
    axes[0].set_ylabel(delta_label)
    axes[0].set_title(title, fontsize=9)
    axes[1].plot(t_ms, healthy, color=COLORS["healthy"], lw=0.8, label="healthy")
    axes[1].plot(t_ms, defective, color=COLORS["defect"], lw=lw, label=defect_label)
    axes[1].set_ylabel("acceleration $a_x$ [m/s²]")
    axes[1].set_xlabel(xlabel)
    axes[1].legend(loc="upper right", ncol=2)
    axes[1].set_ylim(top=1.3 * np.abs(defective).max())
    fig.subplots_adjust(top=0.88)
    return fig, axes


def spectrum_and_envelope(spec, env, *, defect_label, band, env_fmax, spec_fmax=1200.0):
    """Two panels (notebooks 11, 12): amplitude spectra above, an envelope spectrum below.

    The amplitude spectra of the healthy (row 0) and defective (row 1) acceleration, on a log scale
    up to ``spec_fmax``; the defective one's envelope spectrum (of ``band``) below, up to
    ``env_fmax``. The caller marks the lines (the axes' limits are set first) and titles the figure.

    Parameters
    ----------
    spec : bearingmodel.signal.spectra.Spectrum
        The amplitude spectra, two rows: healthy, defective [m/s^2].
    env : bearingmodel.signal.spectra.Spectrum
        The envelope spectra, two rows; row 1 is drawn [m/s^2].
    defect_label : str
        The defective curve's legend label.
    band : tuple of float
        The envelope's band [Hz], for the y label.
    env_fmax : float
        The highest frequency of the envelope panel [Hz].
    spec_fmax : float, optional
        The highest frequency of the spectrum panel [Hz] (default 1200).

    Returns
    -------
    fig : matplotlib.figure.Figure
        The figure.
    axes : numpy.ndarray of matplotlib.axes.Axes
        The two panels.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from bearingmodel.plotting import spectrum_and_envelope
    >>> from bearingmodel.signal import amplitude_spectrum, envelope_spectrum
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal((2, 12000))
    >>> spec = amplitude_spectrum(x, 12000.0)
    >>> env = envelope_spectrum(x, 12000.0, (2000.0, 5000.0))
    >>> fig, axes = spectrum_and_envelope(spec, env, defect_label="inner race", band=(2000, 5000), env_fmax=600.0)
    >>> print(axes[1].get_ylabel().splitlines()[1])
    (2000-5000 Hz) [m/s²]
    >>> plt.close(fig)
    """
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.4))
    axes[0].semilogy(spec.freq, spec.amplitude[0], color=COLORS["healthy"], lw=0.7, label="healthy")
    axes[0].semilogy(spec.freq, spec.amplitude[1], color=COLORS["defect"], lw=0.8, label=defect_label)
    axes[0].set_xlim(0, spec_fmax)
    axes[0].set_ylim(1e-4, 3 * spec.amplitude[1][spec.freq < spec_fmax].max())
    axes[0].set_ylabel("amplitude of $a_x$ [m/s²]")
    axes[0].set_xlabel("frequency [Hz]")
    axes[0].legend(loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=2)
    axes[1].plot(env.freq, env.amplitude[1], color=COLORS["defect"], lw=0.9)
    axes[1].set_xlim(0, env_fmax)
    axes[1].set_ylim(0, 1.25 * env.amplitude[1][(env.freq > 5) & (env.freq < env_fmax)].max())
    axes[1].set_ylabel(f"envelope of $a_x$\n({band[0]:g}-{band[1]:g} Hz) [m/s²]")
    axes[1].set_xlabel("frequency [Hz]")
    fig.subplots_adjust(hspace=0.5, top=0.86)
    return fig, axes
