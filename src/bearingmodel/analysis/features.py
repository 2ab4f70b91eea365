"""Per-case features of a sweep's signals, with every label, as one flat table (pandas).

What diagnosis methods are trained and tested on (Randall & Antoni, MSSP 25 (2011) 485, for the
quantities): for the signal of every case (the sensor's ``acceleration`` [m/s^2] when the sweep
has one, else the rotor's ``ax``, else ``x``):

* ``rms`` about the mean, ``kurtosis`` (Pearson's: 3 for a Gaussian signal), ``crest_factor``
  (largest ``|x - mean|`` over the RMS);
* ``line_<f>_<k>``: the amplitude of the spectral line at k x f, k = 1..3, for each fault frequency
  f of the case's speed (:data:`~bearingmodel.analysis.features.FREQUENCIES`: BPFO, BPFI, 2 x BSF,
  the frequencies at which an outer-race, inner-race and rolling-element defect strike, Eqs. 1-3; at
  the mean speed of a varying one), the largest bin of the flat-top amplitude spectrum within +-
  :data:`~bearingmodel.analysis.features.SLIP` of k x f (the slip of real bearings; at least 1.5
  bins);
* ``env_line_<f>`` and ``env_ratio_<f>``: the same line in the envelope spectrum of the signal
  band-passed around the band where impacts ring
  (:func:`~bearingmodel.analysis.features.envelope_band`), and its ratio to the median level of that
  envelope spectrum from 5 Hz to 4 f (:func:`~bearingmodel.signal.spectra.find_line`): the "clear
  line" of envelope analysis, about 1 for noise.

The columns: ``case`` (the case's position in the sweep), then the labels (every coordinate of the
case: load, speed, slip, seed, noise, the swept axes, and the first defect's location, position,
width, depth, amplitude), then the features with their units in the names, as in
:mod:`bearingmodel.analysis.measures`.
"""

from __future__ import annotations

import numpy as np

from .._checks import check_positive
from ..diagnosis import SLIP as DIAGNOSIS_SLIP
from ..model.kinematics import defect_frequencies
from ..model.results import CASE_COORDS, DEFECT_COORDS, OUTPUT_ATTRS, unit_suffix
from ..signal.spectra import amplitude_spectrum, envelope_spectrum, find_line

#: The fault frequencies read, as names of :class:`~bearingmodel.model.kinematics.DefectFrequencies`.
FREQUENCIES = ("bpfo", "bpfi", "two_bsf")
#: Harmonics read of each fault frequency in the plain spectrum.
N_HARMONICS = 3
#: Half-width of the window a line is looked for in, as a fraction of its frequency: the slip of
#: rolling elements, the diagnosis methods' own window (diagnosis.SLIP)
SLIP = DIAGNOSIS_SLIP
#: Units of the signals a feature table may be computed from.
SIGNAL_UNITS = {"acceleration": "m/s^2"} | {k: u for k, (u, _) in OUTPUT_ATTRS.items()}


def signal_of(ds) -> str:
    """The signal the features are computed from: ``acceleration``, else ``ax``, else ``x``.

    Parameters
    ----------
    ds : xarray.Dataset
        A Dataset of a sweep, a result or a sensor signal.

    Returns
    -------
    str
        The name of the data variable.

    Raises
    ------
    ValueError
        If ``ds`` holds none of the three.

    Examples
    --------
    >>> import xarray as xr
    >>> from bearingmodel.analysis.features import signal_of
    >>> print(signal_of(xr.Dataset({"x": ("time", [0.0, 1.0]), "ax": ("time", [0.0, 1.0])})))
    ax
    """
    for name in ("acceleration", "ax", "x"):
        if name in ds.data_vars:
            return name
    raise ValueError(f"the Dataset holds none of the signals acceleration, ax, x; it has {list(ds.data_vars)}")


def envelope_band(ds) -> tuple[float, float]:
    """The band [Hz] the envelope is taken in.

    0.6 to 1.6 x the sensor's resonance where the Dataset has one (where the impacts ring at the
    sensor: notebook 13), else 1 kHz to 0.4 x the sample rate; capped at 0.45 x the sample rate.

    Parameters
    ----------
    ds : xarray.Dataset or dict
        A Dataset with the attribute ``sample_rate_Hz`` (and ``resonance_Hz`` for a sensor signal), or those attributes.

    Returns
    -------
    tuple of float
        ``(f_lo, f_hi)`` [Hz].

    Examples
    --------
    >>> import xarray as xr
    >>> from bearingmodel.analysis.features import envelope_band
    >>> print(envelope_band(xr.Dataset(attrs={"sample_rate_Hz": 12000.0, "resonance_Hz": 3400.0})))
    (2040.0, 5400.0)
    >>> print(envelope_band(xr.Dataset(attrs={"sample_rate_Hz": 60000.0})))
    (1000.0, 24000.0)
    """
    attrs = ds if isinstance(ds, dict) else ds.attrs
    fs = float(attrs["sample_rate_Hz"])
    if "resonance_Hz" in attrs:
        f_r = float(attrs["resonance_Hz"])
        return 0.6 * f_r, min(1.6 * f_r, 0.45 * fs)
    return 1000.0, 0.4 * fs


def _speeds(ds) -> np.ndarray:
    name = "speed_value" if "speed_value" in ds.coords else "speed"
    return np.asarray(ds[name].values, float)


def _window(freq, f0, half):
    return np.flatnonzero(np.abs(freq - f0) <= half)


def case_features(ds, rig, band: tuple[float, float] | None = None):
    """The feature table of every case of ``ds`` simulated with ``rig``: labels then features.

    The features and columns of the module docstring. The signal is copied to C order first:
    numpy's reductions and FFTs then give a case the same bits in any batch.

    Parameters
    ----------
    ds : xarray.Dataset
        A Dataset of :func:`~bearingmodel.analysis.sweeps.sweep`,
        :meth:`~bearingmodel.model.results.Result.to_xarray` or
        :func:`~bearingmodel.measurement.sensor_signal`.
    rig : bearingmodel.model.bearing.Rig
        The rig it was simulated with (its bearing's fault frequencies).
    band : tuple of float, optional
        The envelope's band ``(f_lo, f_hi)`` [Hz] (default :func:`~bearingmodel.analysis.features.envelope_band`).

    Returns
    -------
    pandas.DataFrame
        One row per case: ``case``, the labels, then the features.

    Raises
    ------
    ValueError
        If the signal holds NaN or infinite values, or ``ds`` holds no signal.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.features import case_features
    >>> rig = bm.load_rig()
    >>> ds = bm.sweep(rig, t_end=0.05, load=[424.0, 636.0], simulate_kwargs={"outputs": ("x",)})
    >>> table = case_features(ds, rig)
    >>> print(table["load"].tolist(), [c for c in table.columns if "bpfo" in c])
    [424.0, 636.0] ['line_bpfo_1_m', 'line_bpfo_2_m', 'line_bpfo_3_m', 'env_line_bpfo_m', 'env_ratio_bpfo']
    >>> print(f"{table['kurtosis'][0]:.2f}")
    2.44
    """
    import pandas as pd

    sig = signal_of(ds)
    suffix = unit_suffix(SIGNAL_UNITS[sig])
    fs = check_positive("sample_rate_Hz", float(ds.attrs["sample_rate_Hz"]), " Hz")
    # C order: numpy's reductions and FFTs then give a case the same bits in any batch (an
    # F-ordered array, as xarray may hand over, sums in another order)
    x = np.ascontiguousarray(ds[sig].values, dtype=float)
    if not np.all(np.isfinite(x)):
        raise ValueError(f"the signal {sig!r} holds NaN or infinite values: no features are computed from it")
    dev = x - x.mean(axis=-1, keepdims=True)
    rms = np.sqrt(np.mean(dev**2, axis=-1))
    feats = {
        f"rms_{suffix}": rms,
        "kurtosis": np.mean(dev**4, axis=-1) / np.mean(dev**2, axis=-1) ** 2,
        "crest_factor": np.max(np.abs(dev), axis=-1) / rms,
    }
    spec = amplitude_spectrum(x, fs, window="flattop")
    per_case = band is None and "resonance" in ds.coords and ds["resonance"].dims == ("case",)
    if per_case:  # a path per case: each case's band about its own resonance
        bands = [envelope_band(ds.attrs | {"resonance_Hz": float(f)}) for f in ds["resonance"].values]
        env = [envelope_spectrum(x[b], fs, band=bands[b]) for b in range(x.shape[0])]
    else:
        band = envelope_band(ds) if band is None else band
        env = envelope_spectrum(x, fs, band=band)
    res = spec.resolution
    B = x.shape[0]
    freqs = [defect_frequencies(rig.bearing, w) for w in _speeds(ds)]  # once per case
    for f_name in FREQUENCIES:
        lines = np.empty((B, N_HARMONICS))
        env_line, env_ratio = np.empty(B), np.empty(B)
        for b, fr in enumerate(freqs):
            f0 = getattr(fr, f_name)
            for k in range(N_HARMONICS):
                win = _window(spec.freq, (k + 1) * f0, max(SLIP * (k + 1) * f0, 1.5 * res))
                lines[b, k] = spec.amplitude[b, win].max()
            one = env[b] if per_case else type(env)(env.freq, env.amplitude[b], env.window)
            line = find_line(one, f0, max(SLIP * f0, 1.5 * one.resolution))
            env_line[b], env_ratio[b] = line.amplitude, line.to_floor
        short = f_name.replace("two_", "2")
        for k in range(N_HARMONICS):
            feats[f"line_{short}_{k + 1}_{suffix}"] = lines[:, k]
        feats[f"env_line_{short}_{suffix}"] = env_line
        feats[f"env_ratio_{short}"] = env_ratio
    labels = {"case": np.asarray(ds["case_number"].values, np.int64)}
    for k, v in ds.coords.items():
        if v.dims == ("case",) and k not in ("case", "case_number"):
            labels[k] = v.values
        elif v.dims == ("case", "defect"):
            labels[k] = v.values[:, 0]
    for k, v in ds.data_vars.items():
        if v.dims == ("case",):
            labels[k] = v.values
    known = ["case", *CASE_COORDS, *DEFECT_COORDS]  # the same order whatever the Dataset's
    order = [k for k in known if k in labels] + sorted(k for k in labels if k not in known)
    table = pd.DataFrame({k: labels[k] for k in order} | feats)
    for k in table.columns:
        if table[k].dtype == object or str(table[k].dtype).startswith("String"):
            table[k] = table[k].astype(str)
    return table
