"""A fault classifier for measured records, trained on model signals: its features and :func:`classify`.

The features are those a diagnostician reads, made comparable across rigs by expressing every
frequency in the bearing's own fault orders and every line as a ratio to its neighbourhood
(Randall & Antoni, MSSP 25 (2011) 485, for the quantities):

* from two envelope spectra, the kurtogram's (benchmark method 3: the linear-prediction residual,
  its fast kurtogram's best band at least :func:`~bearingmodel.diagnosis.narrowest_band` wide,
  :func:`~bearingmodel.diagnosis.kurtogram_envelope`) and the cepstrum-prewhitened whole band's
  (method 2, :func:`~bearingmodel.diagnosis.envelope_method`): the line at k x f, k = 1..3, for f =
  BPFO, BPFI and 2 x BSF, each the largest bin within +- :data:`~bearingmodel.diagnosis.SLIP` of
  k x f over the median of +- f/4 about it outside that window
  (:func:`~bearingmodel.diagnosis.local_line_ratio`, the grading rule's local floor); the mean of the
  inner race's sidebands BPFI +- f_s and the ball's 2 x BSF +- FTF by the same ratio; the shaft
  line f_s; each as log10 of the ratio (1 for noise: 0);
* the kurtosis of the signal and of its best kurtogram band (the spectral kurtosis, 0 for Gaussian
  noise), and that band's centre as a fraction of the Nyquist frequency.

:func:`classify` cuts a record into segments of the training length, computes the features of
each, and returns the location the trained model finds most probable, with the probabilities and
the share of segments voting for each. It refuses a rate, a speed or a record shorter than one
segment outside what the model was trained on, by name. A model is saved and loaded with skops
(:func:`save_model`, :func:`load_model`), whose loader refuses any type not named as trusted: a file
from elsewhere cannot run code when it is loaded. scikit-learn and skops are imported only here.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._checks import check_positive, check_signal
from ..diagnosis import (
    envelope_method,
    kurtogram_envelope,
    line_window,
    linear_prediction_residual,
    local_line_ratio,
    narrowest_band,
)
from ..model.bearing import Bearing
from ..model.defects import LOCATIONS
from ..model.kinematics import defect_frequencies

#: The classes (a trained estimator orders its probabilities by its own ``classes_``).
CLASSES = ("none", "outer", "inner", "ball")
#: The envelope spectra read: the kurtogram's band (method 3) and the cepstrum-prewhitened whole band (method 2).
SPECTRA = ("kurtogram", "prewhitened")
#: Harmonics read of each fault frequency.
HARMONICS = 3
#: The smallest ratio kept before the logarithm (a line below a thousandth of its floor is no line).
FLOOR_RATIO = 1e-3
#: A sample rate is taken as one the model was trained at within this fraction.
RATE_TOLERANCE = 0.01


def feature_names() -> list[str]:
    """The names of :func:`fault_features`' values, in their order.

    Returns
    -------
    list of str
        The names.

    Examples
    --------
    >>> from bearingmodel.analysis.classifier import feature_names
    >>> names = feature_names()
    >>> print(len(names), names[0], names[-1])
    27 kurtogram_outer_1 band_centre
    """
    names = []
    for s in SPECTRA:
        for loc in ("outer", "inner", "ball"):
            names += [f"{s}_{loc}_{k}" for k in range(1, HARMONICS + 1)]
        names += [f"{s}_inner_sidebands", f"{s}_ball_sidebands", f"{s}_shaft"]
    return names + ["kurtosis", "band_kurtosis", "band_centre"]


#: The largest integer factor a record's rate may be above a trained rate (it is decimated to it).
MAX_DECIMATION = 8


def to_rate(signal, fs: float, rates):
    """``signal`` at the rate of ``rates`` it is a whole multiple of: decimated by that factor
    (scipy.signal.resample_poly, its anti-aliasing filter), or as it is at a rate of ``rates``.

    Parameters
    ----------
    signal : array_like
        The signal, 1-D.
    fs : float
        Its sample rate [Hz].
    rates : sequence of float
        The rates allowed [Hz]; a match within :data:`RATE_TOLERANCE` of q times one of them, q = 1
        .. :data:`MAX_DECIMATION`, the smallest q first.

    Returns
    -------
    x : numpy.ndarray
        The signal, decimated by q.
    rate : float
        Its rate, ``fs / q`` [Hz] (within :data:`RATE_TOLERANCE` of the trained rate it matched).

    Raises
    ------
    ValueError
        If ``fs`` is no such multiple of any of ``rates`` (the rates named).

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.analysis.classifier import to_rate
    >>> x, rate = to_rate(np.zeros(97656), 97656.0, (12000.0, 24414.0))
    >>> print(x.size, rate)
    24414 24414.0
    """
    from scipy.signal import resample_poly

    x = check_signal("signal", signal)
    fs = check_positive("fs", fs, " Hz")
    for q in range(1, MAX_DECIMATION + 1):
        for r in rates:
            if abs(fs - q * r) <= RATE_TOLERANCE * fs:
                return (x if q == 1 else resample_poly(x, 1, q)), fs / q
    raise ValueError(
        f"fs = {fs:g} Hz is outside the rates the model was trained at ({', '.join(f'{r:g}' for r in rates)} Hz) "
        f"and their multiples up to {MAX_DECIMATION} (+-{RATE_TOLERANCE:.0%}): resample the record to one of them"
    )


def _ratio(env, f, res):
    return math.log10(max(local_line_ratio(env, f, line_window(f, res), 0.25 * f), FLOOR_RATIO))


def fault_features(signal, fs: float, bearing: Bearing, shaft_speed: float) -> dict:
    """The features of the module docstring of one ``signal``.

    Parameters
    ----------
    signal : array_like
        The acceleration, 1-D (any unit: the features are ratios).
    fs : float
        The sample rate [Hz].
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (its fault orders).
    shaft_speed : float
        The shaft speed [rad/s].

    Returns
    -------
    dict
        ``{name: value}`` in the order of :func:`feature_names`.

    Raises
    ------
    ValueError
        If the signal is not 1-D, holds NaN or infinite samples or is constant, or ``fs`` or
        ``shaft_speed`` is not positive.

    Examples
    --------
    An impulse train at BPFO in noise stands out at the outer race's lines:

    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.classifier import fault_features
    >>> b, w, fs = bm.load_bearing("SKF6205"), bm.rpm_to_rad_s(1797.0), 12000.0
    >>> x = np.random.default_rng(0).standard_normal(12000)
    >>> f = bm.defect_frequencies(b, w).bpfo
    >>> x[np.round(np.arange(0.0, 1.0, 1 / f) * fs).astype(int)] += 15.0
    >>> v = fault_features(x, fs, b, w)
    >>> print(v["kurtogram_outer_1"] > 1.0, v["kurtogram_inner_1"] < 0.7)
    True True
    """
    x = check_signal("signal", signal)
    fs = check_positive("fs", fs, " Hz")
    shaft_speed = check_positive("shaft_speed", shaft_speed, " rad/s")
    if not np.ptp(x) > 0.0:
        raise ValueError(f"signal is constant ({x.size} samples of {x[0]!r}): it holds no vibration to classify")
    freqs = defect_frequencies(bearing, shaft_speed)
    kg_env, band, best = kurtogram_envelope(linear_prediction_residual(x), fs, narrowest_band(freqs))
    pw_env, _, _ = envelope_method(x, fs, 2)
    f_s = shaft_speed / (2.0 * math.pi)
    out = {}
    for name, env in zip(SPECTRA, (kg_env, pw_env)):
        res = env.resolution
        for loc in ("outer", "inner", "ball"):
            f = LOCATIONS[loc].characteristic_frequency(freqs)
            for k in range(1, HARMONICS + 1):
                out[f"{name}_{loc}_{k}"] = _ratio(env, k * f, res)
        f_i, f_b = freqs.bpfi, LOCATIONS["ball"].characteristic_frequency(freqs)
        out[f"{name}_inner_sidebands"] = 0.5 * (_ratio(env, f_i - f_s, res) + _ratio(env, f_i + f_s, res))
        out[f"{name}_ball_sidebands"] = 0.5 * (_ratio(env, f_b - freqs.ftf, res) + _ratio(env, f_b + freqs.ftf, res))
        out[f"{name}_shaft"] = _ratio(env, f_s, res)
    dev = x - x.mean()
    out["kurtosis"] = math.log10(float(np.mean(dev**4) / np.mean(dev**2) ** 2))
    out["band_kurtosis"] = math.log10(1.0 + max(float(best["kurtosis"]), 0.0))
    out["band_centre"] = float(np.mean(band)) / (0.5 * fs)
    return out


def store_features(store, start: int = 0, stop: int | None = None) -> np.ndarray:
    """:func:`fault_features` of cases ``start`` .. ``stop - 1`` of a sweep store of sensor signals
    (:func:`~bearingmodel.analysis.sweeps.sweep` with ``sensor=``), each at the store's rate, on its
    bearing, at the case's own speed; verified first, as every reader of a store does.

    Parameters
    ----------
    store : str or pathlib.Path
        The store.
    start, stop : int, optional
        The cases (default: all).

    Returns
    -------
    numpy.ndarray
        Shape (cases, features), the columns of :func:`feature_names`.
    """
    from ..model.bearing import load_bearing
    from .sweeps import open_store

    ds = open_store(store).isel(case=slice(start, stop))
    fs = float(ds.attrs["sample_rate_Hz"])
    bearing = load_bearing(ds.attrs["bearing"])
    speed = ds["speed_value"] if "speed_value" in ds.coords else ds["speed"]
    x = np.asarray(ds["acceleration"].values, float)
    rows = [list(fault_features(x[b], fs, bearing, float(speed.values[b])).values()) for b in range(x.shape[0])]
    return np.asarray(rows, float).reshape(len(rows), len(feature_names()))


@dataclass(frozen=True)
class Classification:
    """What :func:`classify` finds in one record.

    Parameters
    ----------
    location : str
        The most probable class (:data:`CLASSES`): the largest mean probability over the segments.
    probability : dict
        ``{class: mean probability over the segments}``.
    share_of_segments : dict
        ``{class: share of the segments whose most probable class it is}``.
    segments : int
        The number of segments read.

    Examples
    --------
    >>> from bearingmodel.analysis.classifier import Classification
    >>> c = Classification("outer", {"none": 0.1, "outer": 0.9}, {"outer": 1.0}, 3)
    >>> print(c.location, c.segments)
    outer 3
    """

    location: str
    probability: dict
    share_of_segments: dict
    segments: int


#: The types a saved model may hold besides skops' defaults: the scikit-learn estimators notebook 18 may choose.
TRUSTED = (
    "sklearn.pipeline.Pipeline",
    "sklearn.preprocessing._data.StandardScaler",
    "sklearn.linear_model._logistic.LogisticRegression",
    "sklearn.ensemble._forest.RandomForestClassifier",
    "sklearn.tree._classes.DecisionTreeClassifier",
    "sklearn.tree._tree.Tree",
    "sklearn.ensemble._hist_gradient_boosting.gradient_boosting.HistGradientBoostingClassifier",
    "sklearn.ensemble._hist_gradient_boosting.binning._BinMapper",
    "sklearn.ensemble._hist_gradient_boosting.predictor.TreePredictor",
    "sklearn._loss.loss.HalfMultinomialLoss",
    "sklearn._loss.link.MultinomialLogit",
    "sklearn._loss.link.Interval",
    "sklearn._loss._loss.CyHalfMultinomialLoss",
    "numpy.dtype",
    "builtins.slice",
)


def save_model(path, estimator, *, rates, speed_range, segment_s: float, trained_on: str, bearings=()) -> Path:
    """Save a fitted estimator with what :func:`classify` checks (skops), written atomically.

    Parameters
    ----------
    path : str or pathlib.Path
        The file (``.skops``).
    estimator : sklearn estimator
        Fitted on :func:`feature_names`' columns, classes :data:`CLASSES`.
    rates : sequence of float
        The sample rates trained at [Hz].
    speed_range : tuple of float
        The shaft speeds trained over ``(lo, hi)`` [rad/s].
    segment_s : float
        The length of a training signal [s].
    trained_on : str
        What it was trained on (a sentence for the reader).
    bearings : sequence of str, optional
        The names of the bearings trained on (:func:`classify` warns for another).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import os
    import tempfile

    import skops.io as sio

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    bundle = {
        "estimator": estimator,
        "features": feature_names(),
        "classes": [str(c) for c in estimator.classes_],  # the order of predict_proba's columns
        "bearings": [str(b) for b in bearings],
        "rates_Hz": [float(r) for r in rates],
        "speed_range_rad_s": [float(v) for v in speed_range],
        "segment_s": float(segment_s),
        "trained_on": str(trained_on),
    }
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        sio.dump(bundle, tmp)
        _fixed_zip(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _fixed_zip(path) -> None:
    """Rewrite the zip file skops wrote so that the same model gives the same bytes: skops names each
    array's file, and marks each object it may meet twice, by the Python id of the object (different
    in every process) and stamps the time of writing; the files and marks are renumbered by their
    order in ``schema.json`` (which is rewritten to match),
    every entry's time set to 1980-01-01 and the entries written in name order."""
    import re
    import zipfile

    with zipfile.ZipFile(path) as z:
        entries = {i.filename: z.read(i) for i in z.infolist()}
    schema = entries.pop("schema.json").decode()
    names = list(dict.fromkeys(re.findall(r'"([0-9]+\.npy)"', schema)))
    rename = {old: f"array-{k:06d}.npy" for k, old in enumerate(names)}
    schema = re.sub(r'"([0-9]+\.npy)"', lambda m: f'"{rename[m.group(1)]}"', schema)
    ids = {v: k for k, v in enumerate(dict.fromkeys(re.findall(r'"__id__": ([0-9]+)', schema)))}
    schema = re.sub(r'"__id__": ([0-9]+)', lambda m: f'"__id__": {ids[m.group(1)]}', schema)
    entries = {rename.get(k, k): v for k, v in entries.items()} | {"schema.json": schema.encode()}
    entries = list(entries.items())
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in sorted(entries):
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)


def load_model(path) -> dict:
    """A model saved by :func:`save_model`, loaded only if it holds nothing but :data:`TRUSTED` types.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    dict
        ``estimator``, ``features``, ``classes`` (the order of the estimator's probabilities),
        ``bearings``, ``rates_Hz``, ``speed_range_rad_s``, ``segment_s``, ``trained_on``.

    Raises
    ------
    ValueError
        If the file holds a type that is not trusted (named), or is not such a bundle.
    """
    import skops.io as sio

    path = Path(path)
    untrusted = [t for t in sio.get_untrusted_types(file=path) if t not in TRUSTED]
    if untrusted:
        raise ValueError(f"{path}: holds types not trusted, not loaded: {', '.join(untrusted)}")
    bundle = sio.load(path, trusted=list(sio.get_untrusted_types(file=path)))
    if not isinstance(bundle, dict) or bundle.get("features") != feature_names():
        raise ValueError(f"{path}: not a classifier saved by bearingmodel.analysis.classifier.save_model")
    return bundle


def classify(signal, fs: float, bearing: Bearing, shaft_speed: float, model) -> Classification:
    """The fault location of one record by a trained ``model``, with the probability of each.

    The record is cut into whole segments of the model's training length (the rest dropped), each
    segment's :func:`fault_features` scored, and the probabilities averaged. A bearing the model was
    not trained on is classified with a warning: the features are in its own fault orders, but the
    model never simulated its dynamics.

    Parameters
    ----------
    signal : array_like
        The acceleration, 1-D, at least one segment long.
    fs : float
        The sample rate [Hz]: one the model was trained at or a whole multiple of one
        (:func:`to_rate`, which decimates to it).
    bearing : bearingmodel.model.bearing.Bearing
        The bearing.
    shaft_speed : float
        The shaft speed [rad/s], within the model's training range.
    model : dict or str or pathlib.Path
        A model of :func:`load_model`, or its file.

    Returns
    -------
    Classification
        The location, the probabilities and each class's share of the segments.

    Raises
    ------
    ValueError
        Each by name: a rate or a speed outside the training's, a signal shorter than one segment,
        not 1-D, constant, or with NaN or infinite samples.
    """
    m = model if isinstance(model, dict) else load_model(model)
    if m.get("bearings") and getattr(bearing, "name", None) not in m["bearings"]:
        warnings.warn(
            f"bearing {getattr(bearing, 'name', bearing)!r} is not one the model was trained on "
            f"({', '.join(m['bearings'])}): the features are in its own fault orders, but its dynamics were not simulated",
            stacklevel=2,
        )
    x = check_signal("signal", signal)
    fs = check_positive("fs", fs, " Hz")
    w = check_positive("shaft_speed", shaft_speed, " rad/s")
    x, fs = to_rate(x, fs, m["rates_Hz"])
    lo, hi = m["speed_range_rad_s"]
    if not lo <= w <= hi:
        raise ValueError(
            f"shaft_speed = {w:g} rad/s ({w * 30 / math.pi:.0f} rpm) is outside the training range "
            f"[{lo:g}, {hi:g}] rad/s ({lo * 30 / math.pi:.0f}-{hi * 30 / math.pi:.0f} rpm)"
        )
    n = int(round(m["segment_s"] * fs))
    if x.size < n:
        raise ValueError(
            f"signal has {x.size} samples: at least one segment of {m['segment_s']:g} s ({n} samples at {fs:g} Hz) is needed"
        )
    rows = [list(fault_features(x[k * n : (k + 1) * n], fs, bearing, w).values()) for k in range(x.size // n)]
    proba = m["estimator"].predict_proba(np.asarray(rows))
    classes = list(m["estimator"].classes_)
    mean = proba.mean(axis=0)
    votes = np.asarray(classes)[np.argmax(proba, axis=1)]
    return Classification(
        location=str(classes[int(np.argmax(mean))]),
        probability={str(c): float(p) for c, p in zip(classes, mean)},
        share_of_segments={str(c): float(np.mean(votes == c)) for c in classes},
        segments=len(rows),
    )
