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

from ._checks import check_int, check_positive
from .results import OUTPUT_ATTRS, unit_suffix
from .spectra import amplitude_spectrum

#: Half-width of the band in which a line at k x BPFO is looked for [Hz] (the spectra have 1 Hz bins).
LINE_TOLERANCE = 3.0
#: The signals measured; their units are those of the run's outputs (results.OUTPUT_ATTRS).
SIGNALS = ("x", "ax")


def line_name(signal: str, k: int, name: str = "bpfo") -> str:
    """The variable name of the line at k x ``name`` of ``signal``: x_bpfo_line_m, x_2bpfo_line_m, ..."""
    return f"{signal}_{'' if k == 1 else k}{name}_line_{unit_suffix(OUTPUT_ATTRS[signal][0])}"


def amplitude_measures(data, fundamental: float, n_harmonics: int = 3, name: str = "bpfo"):
    """The measures of every case of ``data`` (a Dataset of ``to_xarray``/``sweep``, or a Result).

    Returns an :class:`xarray.Dataset` over ``case`` with the case coordinates of ``data`` (so a
    study selects by value, and ``.to_dataframe()`` gives its table) and one variable per measure.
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
    """A flat table (pandas) of a measures Dataset: its case coordinates and measures, one row per case."""
    df = measures.to_dataframe().reset_index()
    if "case" in df.columns and df["case"].dtype.kind in "iu":
        df = df.drop(columns="case")
    return df if columns is None else df[list(columns)]


def cut_to_fast_length(ds):
    """``ds`` (a Dataset of ``to_xarray``/``sweep``) with its time axis cut to
    :func:`~bearingmodel.spectra.fast_length`, so that its spectra are computed quickly."""
    from .spectra import fast_length

    return ds.isel(time=slice(0, fast_length(ds.sizes["time"])))
