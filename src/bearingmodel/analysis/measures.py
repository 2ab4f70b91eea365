"""The amplitude measures the parametric studies report (notebooks 05-09).

The paper plots an "amplitude" against defect position, load, size and number of defects
(Figs. 11, 13-15) without defining it. The studies report two measures of a signal after the
start-up transient, side by side:

* ``<signal>_rms``: the RMS of the signal about its mean, the overall vibration level;
* ``<signal>_<k><name>_line``: the amplitude of the spectral line at k x the characteristic
  frequency (``name`` "bpfo" for an outer-race defect; flat-top window, so a line reads its
  amplitude; largest bin within +-3 Hz),

each with its SI unit in the variable name and in ``attrs["units"]``: ``x_rms_m``,
``x_bpfo_line_m``, ``x_2bpfo_line_m``, ... for the displacement x, ``ax_rms_m_s2``,
``ax_bpfo_line_m_s2``, ... for the acceleration ax where it is kept.
"""

from __future__ import annotations

import numpy as np

from .._checks import check_int, check_positive
from ..model.results import OUTPUT_ATTRS, unit_suffix
from ..signal.spectra import amplitude_spectrum, fast_length

#: Half-width of the band in which a line at k x BPFO is looked for [Hz] (the spectra have 1 Hz bins).
LINE_TOLERANCE = 3.0
#: The signals measured; their units are those of the run's outputs (results.OUTPUT_ATTRS).
SIGNALS = ("x", "ax")


def line_name(signal: str, k: int, name: str = "bpfo") -> str:
    """The variable name of the line at k x ``name`` of ``signal``.

    Parameters
    ----------
    signal : str
        ``"x"`` or ``"ax"`` (or another output of the run).
    k : int
        The harmonic (1: no number in the name).
    name : str, optional
        The characteristic frequency's name (default ``"bpfo"``).

    Returns
    -------
    str
        ``x_bpfo_line_m``, ``x_2bpfo_line_m``, ``ax_3bpfo_line_m_s2``, ...

    Examples
    --------
    >>> from bearingmodel.analysis.measures import line_name
    >>> print(line_name("x", 1), line_name("ax", 2))
    x_bpfo_line_m ax_2bpfo_line_m_s2
    """
    return f"{signal}_{'' if k == 1 else k}{name}_line_{unit_suffix(OUTPUT_ATTRS[signal][0])}"


def amplitude_measures(data, fundamental: float, n_harmonics: int = 3, name: str = "bpfo"):
    """The amplitude measures of every case of ``data`` (module docstring).

    For each of the :data:`~bearingmodel.analysis.measures.SIGNALS` that ``data`` holds: its RMS
    about its mean, and the amplitudes of the lines at k x ``fundamental``, k = 1..``n_harmonics``
    (flat-top window, the largest bin within :data:`~bearingmodel.analysis.measures.LINE_TOLERANCE`
    of each).

    Parameters
    ----------
    data : xarray.Dataset or bearingmodel.model.results.Result
        A Dataset of ``to_xarray`` or :func:`~bearingmodel.analysis.sweeps.sweep`, or a Result.
    fundamental : float
        The characteristic frequency [Hz].
    n_harmonics : int, optional
        The number of harmonics, 1 to 20 (default 3).
    name : str, optional
        The characteristic frequency's name in the variable names (default ``"bpfo"``).

    Returns
    -------
    xarray.Dataset
        Over ``case``, with the case coordinates of ``data`` (so a study selects by value, and
        ``.to_dataframe()`` gives its table) and one variable per measure, its unit in
        ``attrs["units"]``.

    Raises
    ------
    ValueError
        If ``fundamental`` is not positive, ``n_harmonics`` out of range, or ``data`` holds none of
        the measured signals.

    See Also
    --------
    bearingmodel.analysis.measures.measures_table : The measures as a flat table.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.measures import amplitude_measures
    >>> rig = bm.load_rig()
    >>> case = bm.Case(defects=(bm.Defect(position=0.0, width=1e-3),))
    >>> result = bm.simulate(rig, case, t_end=0.05, outputs=("x",))
    >>> bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo
    >>> m = amplitude_measures(result, bpfo)
    >>> print(sorted(m.data_vars), m["x_rms_m"].attrs["units"])
    ['x_2bpfo_line_m', 'x_3bpfo_line_m', 'x_bpfo_line_m', 'x_rms_m'] m
    """
    import xarray as xr

    ds = data if isinstance(data, xr.Dataset) else data.to_xarray()
    f = check_positive("fundamental", fundamental, " Hz")
    n = check_int("n_harmonics", n_harmonics, lo=1, hi=20)
    fs = ds.attrs["sample_rate_Hz"]
    out = {}
    for sig in SIGNALS:
        units = OUTPUT_ATTRS[sig][0]
        suffix = unit_suffix(units)
        if sig not in ds:
            continue
        values = ds[sig].values
        spec = amplitude_spectrum(values, fs, window="flattop")
        lines = spec.harmonics(f, n=n, tolerance=LINE_TOLERANCE)
        out[f"{sig}_rms_{suffix}"] = (
            "case",
            np.std(values, axis=-1),
            {"units": units, "long_name": f"RMS of {sig} about its mean"},
        )
        for k in range(n):
            out[line_name(sig, k + 1, name)] = (
                "case",
                lines[:, k],
                {"units": units, "long_name": f"amplitude of the line at {k + 1} x {name.upper()} in {sig}"},
            )
    if not out:
        raise ValueError(f"data holds none of the measured signals {list(SIGNALS)}; simulate with outputs=('x',)")
    keep = {k: v for k, v in ds.coords.items() if "time" not in v.dims and "defect" not in v.dims}
    return xr.Dataset(out, coords=keep, attrs={"fundamental_hz": f, "line_tolerance_hz": LINE_TOLERANCE})


def measures_table(measures, columns=None):
    """A flat table (pandas) of a measures Dataset: its case coordinates and measures, one row per case.

    An integer ``case`` column (the position, not a label) is dropped.

    Parameters
    ----------
    measures : xarray.Dataset
        The output of :func:`~bearingmodel.analysis.measures.amplitude_measures`.
    columns : sequence of str, optional
        The columns kept, in order (default: all).

    Returns
    -------
    pandas.DataFrame
        The table.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.measures import amplitude_measures, measures_table
    >>> rig = bm.load_rig()
    >>> ds = bm.sweep(rig, t_end=0.05, load=[424.0, 636.0], simulate_kwargs={"outputs": ("x",)})
    >>> table = measures_table(amplitude_measures(ds, 100.0), columns=["load", "x_rms_m"])
    >>> print(table["load"].tolist(), [f"{v * 1e6:.3f}" for v in table["x_rms_m"]])
    [424.0, 636.0] ['16.445', '19.805']
    """
    df = measures.to_dataframe().reset_index()
    if "case" in df.columns and df["case"].dtype.kind in "iu":
        df = df.drop(columns="case")
    return df if columns is None else df[list(columns)]


def cut_to_fast_length(ds):
    """``ds`` with its time axis cut to :func:`~bearingmodel.signal.spectra.fast_length`.

    So that its spectra are computed quickly: a length with a large prime factor FFTs several
    times slower.

    Parameters
    ----------
    ds : xarray.Dataset
        A Dataset of ``to_xarray`` or :func:`~bearingmodel.analysis.sweeps.sweep`.

    Returns
    -------
    xarray.Dataset
        Its first ``fast_length(n)`` samples.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.measures import cut_to_fast_length
    >>> ds = bm.simulate(bm.load_rig(), t_end=0.05, outputs=("x",)).to_xarray()
    >>> print(ds.sizes["time"], cut_to_fast_length(ds).sizes["time"])
    2866 2700
    """

    return ds.isel(time=slice(0, fast_length(ds.sizes["time"])))
