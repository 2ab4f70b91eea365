"""Bearing diagnosis: the three methods of Smith & Randall's CWRU benchmark and a written grading rule.

Smith & Randall (2015, MSSP 64-65, 100-131) ran three methods on every CWRU record and graded each
record Y (diagnosable), P (partly) or N (not) by eye. Here, each method returns an envelope
spectrum, and :func:`grade` reads it by a rule written down, so the benchmark can be rerun:

1. **Envelope of the raw signal** in a fixed band (:func:`~bearingmodel.spectra.envelope_spectrum`).
2. **Cepstral prewhitening** (Sawalhi & Randall; Borghesani et al. 2013, MSSP 36, 370-384): the
   signal's spectrum divided by its own magnitude, x_cpw = IFFT(X / |X|), which flattens every
   line and resonance to the same level, then the envelope of the whole band.
3. **Discrete/random separation, kurtogram band, envelope**: the deterministic part (shaft and
   gear lines, everything predictable from the recent past) removed by linear prediction (an
   autoregressive model fitted by the Yule-Walker equations, scipy.linalg.solve_toeplitz; its
   residual keeps the impulsive, unpredictable part; Randall & Antoni 2011, MSSP 25, 485-520,
   Section 3), then the band of largest spectral kurtosis (:mod:`.kurtogram`), then its envelope.

**The grading rule** (:func:`grade`), for each location (outer race: BPFO; inner race: BPFI, with
sidebands at the shaft rate f_s; ball: 2 x BSF, with sidebands at the cage rate FTF):

* the fundamental is the largest line of the envelope spectrum within ``slip`` (2 %) of its
  kinematic frequency; its harmonics and sidebands are looked for where that line puts them (at
  2 and 3 times its frequency, at it +- f_s or FTF), within :data:`LOCK_BINS` bins: slip moves the
  fundamental, and the lines locked to it move with it. (A 2 % window about 3 x BPFI itself would
  hold CWRU's 16th shaft harmonic, and one about 2 x BPFI the 11th);
* a *feature* is one of those lines standing at least ``threshold`` times above the median level
  (5 Hz to 4 x the fundamental): the fundamental, its 2nd and 3rd harmonics, and (inner race,
  ball) the sideband pair about the fundamental, both of whose lines must stand out;
* **Y**: the fundamental and at least one more feature; **P**: one or more features without the
  fundamental, or the fundamental alone; **N**: no feature.

The threshold is set on noise, not on the benchmark: the envelope spectrum of Gaussian noise has
Rayleigh-distributed bins, P(A > t median) = 2^(-t^2), so over a window of about 40 bins (2 % of
100 Hz at 0.1 Hz resolution) t = 4 gives a false line in 0.06 % of windows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real
from .bearing import Bearing
from .defects import LOCATIONS
from .kinematics import defect_frequencies
from .kurtogram import check_signal, fast_kurtogram
from .spectra import Spectrum, amplitude_spectrum, envelope_spectrum, find_line

#: Grade a feature needs: its line/median ratio (see the module docstring for why 4).
THRESHOLD = 4.0
#: How far a line may lie from its kinematic frequency: slip, 1-2 % (Smith & Randall 2015, Section 2).
SLIP = 0.02
#: Half-width [bins] of the windows of the lines locked to the fundamental (harmonics, sidebands).
LOCK_BINS = 3
#: The lines of each location: (name, attribute of DefectFrequencies of the sideband spacing or None).
LOCATION_LINES = {"outer": ("BPFO", None), "inner": ("BPFI", "shaft"), "ball": ("2xBSF", "ftf")}
METHODS = {
    1: "envelope of the raw signal in a fixed band",
    2: "cepstral prewhitening, envelope of the whole band",
    3: "linear prediction, kurtogram band, envelope",
}
#: Shaft turns a signal must cover (the envelope spectrum must resolve f_s and its sidebands).
MIN_TURNS = 20
#: Order of the linear predictor of method 3: 100 coefficients (8 ms at 12 kHz) predict lines
#: down to some tens of Hz and stay short against the 30-80 ms between a bearing's impacts.
LP_ORDER = 100
#: The kurtogram band of method 3 must be at least this many times the highest fault frequency
#: wide, so that its envelope holds the fundamental's 3rd harmonic and sidebands.
MIN_BAND_ORDERS = 3.5


def cepstral_prewhitening(x) -> np.ndarray:
    """x_cpw = IFFT(X / |X|) (the mean removed first; bins of zero magnitude stay zero)."""
    x = np.asarray(x, float)
    X = np.fft.rfft(x - x.mean())
    mag = np.abs(X)
    return np.fft.irfft(np.divide(X, mag, out=np.zeros_like(X), where=mag > 0), x.size)


def linear_prediction_residual(x, order: int = LP_ORDER) -> np.ndarray:
    """The residual of an order-``order`` linear predictor fitted to ``x`` (Yule-Walker).

    x_k is predicted as sum_j a_j x_{k-j} with a from the autocorrelation's Toeplitz system
    (scipy.linalg.solve_toeplitz); the residual e_k = x_k - prediction keeps what the past does not
    predict. The first ``order`` samples, without a full past, are dropped.
    """
    from scipy import linalg, signal

    x = np.asarray(x, float)
    x = x - x.mean()
    p = check_int("order", order, lo=1, hi=x.size // 10)
    n = x.size
    r = np.fft.irfft(np.abs(np.fft.rfft(x, 2 * n)) ** 2, 2 * n)[: p + 1] / n  # biased autocorrelation
    a = linalg.solve_toeplitz(r[:p], r[1 : p + 1])
    return signal.lfilter(np.concatenate(([1.0], -a)), [1.0], x)[p:]


def envelope_method(x, fs: float, method: int, band=None, min_bandwidth: float = 0.0):
    """The envelope spectrum of ``x`` by benchmark method 1, 2 or 3 (module docstring), and the band
    [Hz] demodulated. ``band`` is method 1's fixed band; method 3's band is the kurtogram's best
    among those at least ``min_bandwidth`` [Hz] wide."""
    method = check_int("method", method, lo=1, hi=3)
    nyq = 0.5 * fs
    whole = (0.01 * nyq, 0.99 * nyq)
    if method == 1:
        if band is None:
            raise ValueError("method 1 needs its fixed band= (f_lo, f_hi) [Hz]")
        return envelope_spectrum(x, fs, band=band), tuple(band), None
    if method == 2:
        return envelope_spectrum(cepstral_prewhitening(x), fs, band=whole), whole, None
    e = linear_prediction_residual(x)
    kg = fast_kurtogram(e, fs, nlevel=6)
    best = kg.best(min_bandwidth=min_bandwidth)
    lo, hi = best["band_hz"]
    chosen = (max(lo, whole[0]), min(hi, whole[1]))
    return envelope_spectrum(e, fs, band=chosen), chosen, best


@dataclass(frozen=True)
class LocationGrade:
    """The grade of one location: ``grade`` Y/P/N, the ``features`` found ({name: line/median}),
    the fundamental's frequency and line/median ratio."""

    location: str
    grade: str
    fundamental_hz: float
    fundamental_ratio: float
    features: dict = field(default_factory=dict)


def grade_location(
    env: Spectrum, freqs, location: str, threshold: float = THRESHOLD, slip: float = SLIP
) -> LocationGrade:
    """Grade one location in the envelope spectrum ``env`` at the characteristic frequencies ``freqs``
    (:class:`~bearingmodel.kinematics.DefectFrequencies`) by the rule of the module docstring."""
    check_choice("location", location, LOCATION_LINES)
    name, sb = LOCATION_LINES[location]
    f0 = LOCATIONS[location].characteristic_frequency(freqs)
    floor = (5.0, 4.0 * f0)
    lock = LOCK_BINS * env.resolution
    found = {}
    first = find_line(env, f0, max(slip * f0, 1.6 * env.resolution), floor)
    if first.clear(threshold):
        found[name] = first.to_floor
    for h in (2, 3):
        if h * first.freq + lock >= env.freq[-1]:
            break
        line = find_line(env, h * first.freq, lock, floor)
        if line.clear(threshold):
            found[f"{h}x{name}"] = line.to_floor
    if sb is not None:
        d = getattr(freqs, sb)
        lo = find_line(env, first.freq - d, lock, floor)
        hi = find_line(env, first.freq + d, lock, floor)
        if lo.clear(threshold) and hi.clear(threshold):
            found[f"{name}+-{'f_s' if sb == 'shaft' else 'FTF'}"] = min(lo.to_floor, hi.to_floor)
    g = "Y" if name in found and len(found) >= 2 else ("P" if found else "N")
    return LocationGrade(location, g, first.freq, first.to_floor, found)


def grade(env: Spectrum, freqs, threshold: float = THRESHOLD, slip: float = SLIP) -> dict:
    """Every location's :class:`LocationGrade`, and the location found: the one graded best (Y over
    P), ties broken by the fundamental's line/median ratio; None if all are N."""
    grades = {loc: grade_location(env, freqs, loc, threshold, slip) for loc in LOCATION_LINES}
    rank = {"Y": 2, "P": 1, "N": 0}
    best = max(grades.values(), key=lambda g: (rank[g.grade], np.nan_to_num(g.fundamental_ratio)))
    return {"grades": grades, "found": best.location if best.grade != "N" else None}


def speed_limits(bearing: Bearing, fs: float, duration: float) -> tuple[float, float]:
    """The shaft speeds [Hz] a record of ``duration`` [s] at ``fs`` [Hz] can be diagnosed at: at least
    :data:`MIN_TURNS` turns, and the inner race's 3rd harmonic with its sideband below half the
    Nyquist frequency (the envelope of a band must hold it)."""
    orders = defect_frequencies(bearing, 2 * math.pi).orders()
    return MIN_TURNS / duration, 0.25 * fs / (3.0 * orders["BPFI"] + 1.0)


def estimate_shaft_speed(x, fs: float, lo: float, hi: float, n_harmonics: int = 10) -> float:
    """The shaft rate [Hz] in [``lo``, ``hi``] whose first ``n_harmonics`` harmonics stand highest in
    the signal's spectrum: the mean over k of log(line/median) at k f, on a grid a tenth of a bin
    fine, the best refined to a hundredth. A comb scores its harmonics on lines; half the rate scores
    half of its on the floor, so the true rate wins over its subharmonics (a multiple of the rate
    scores as high only where the odd harmonics are missing)."""
    fs = check_positive("fs", fs, " Hz")
    x = np.asarray(x, float)
    spec = amplitude_spectrum(x, fs, window="hann")
    amp, df = spec.amplitude, spec.resolution
    top = min(spec.freq[-1], 1.05 * n_harmonics * hi)
    med = float(np.median(amp[(spec.freq > 0.5 * lo) & (spec.freq < top)]))
    log_ratio = np.log(np.maximum(amp, 1e-300) / med)

    def score(f):
        # log(line/median) read between bins (linear interpolation): a comb on its lines' peaks
        # scores highest, so the rate comes out finer than a bin
        k = np.arange(1, n_harmonics + 1)[:, None] * np.atleast_1d(f)[None, :]
        return np.interp(k, spec.freq, log_ratio).mean(axis=0)

    grid = np.arange(lo, hi, 0.1 * df / n_harmonics)
    f1 = float(grid[int(np.argmax(score(grid)))])
    fine = np.linspace(f1 - 0.1 * df, f1 + 0.1 * df, 21)
    return float(fine[int(np.argmax(score(fine)))])


@dataclass(frozen=True)
class Report:
    """What :func:`diagnose` finds: the location (None: nothing), the grade of every location, the
    shaft rate used [Hz] (and whether it was estimated), the band demodulated [Hz], the method, the
    kurtogram's best band (method 3) and the envelope spectrum read."""

    found: str | None
    grades: dict
    shaft_hz: float
    speed_estimated: bool
    band_hz: tuple
    method: int
    kurtogram: dict | None
    envelope: Spectrum

    def grade_of(self, location: str) -> str:
        return self.grades[location].grade


def diagnose(
    signal,
    fs: float,
    bearing: Bearing,
    shaft_speed: float | None = None,
    *,
    method: int = 1,
    band=None,
    speed_range=None,
    threshold: float = THRESHOLD,
) -> Report:
    """Diagnose one acceleration ``signal`` sampled at ``fs`` [Hz] on ``bearing``.

    ``shaft_speed`` [rad/s] if known; None estimates it from the signal's shaft harmonics
    (:func:`estimate_shaft_speed`) within ``speed_range`` [rad/s] (default: the bearing's
    diagnosable range, :func:`speed_limits`). ``method`` 1-3 (module docstring); ``band`` [Hz]
    method 1's fixed band (default: fs/6 to fs/2.2, CWRU's 2-5.5 kHz at 12 kHz). Refuses a signal
    shorter than :data:`MIN_TURNS` shaft turns, NaN samples, a band above the Nyquist frequency and
    a speed outside the diagnosable range, each by name.
    """
    if not isinstance(bearing, Bearing):
        raise ValueError(f"bearing must be a Bearing (bearingmodel.load_bearing); got {type(bearing).__name__}")
    fs = check_positive("fs", fs, " Hz")
    x = check_signal(signal, fs, 0.0)
    duration = x.size / fs
    f_min, f_max = speed_limits(bearing, fs, duration)
    if f_min >= f_max:
        raise ValueError(
            f"signal of {duration:.3g} s is too short for any diagnosable speed at fs = {fs:g} Hz: it must "
            f"cover {MIN_TURNS} shaft turns at the highest speed, {f_max:.3g} Hz (allowed duration >= "
            f"{MIN_TURNS / f_max:.3g} s)"
        )
    if band is None:
        band = (fs / 6.0, fs / 2.2)
    lo_b = check_positive("band[0]", band[0], " Hz")
    check_real("band[1]", band[1], lo=lo_b, hi=0.5 * fs, lo_open=True, hi_open=True, unit=" Hz")
    if shaft_speed is not None:
        f_s = check_positive("shaft_speed", shaft_speed, " rad/s") / (2 * math.pi)
        if f_s * duration < MIN_TURNS:
            raise ValueError(
                f"signal of {duration:.3g} s is too short: it covers {f_s * duration:.3g} shaft turns at "
                f"shaft_speed = {shaft_speed:g} rad/s, fewer than {MIN_TURNS} (allowed duration >= "
                f"{MIN_TURNS / f_s:.3g} s)"
            )
        if not f_min <= f_s <= f_max:
            raise ValueError(
                f"shaft_speed = {shaft_speed:g} rad/s ({f_s:.4g} Hz) is outside the range this {duration:.3g} s "
                f"signal at {fs:g} Hz can be diagnosed at: allowed [{2 * math.pi * f_min:.4g}, "
                f"{2 * math.pi * f_max:.4g}] rad/s ({MIN_TURNS} turns; 3 x BPFI + f_s below fs/4)"
            )
        estimated = False
    else:
        lo, hi = (f_min, f_max) if speed_range is None else (v / (2 * math.pi) for v in speed_range)
        if not f_min <= lo < hi <= f_max:
            raise ValueError(
                f"speed_range = {speed_range!r} rad/s must lie within [{2 * math.pi * f_min:.4g}, "
                f"{2 * math.pi * f_max:.4g}] rad/s"
            )
        f_s = estimate_shaft_speed(x, fs, lo, hi)
        estimated = True
    freqs = defect_frequencies(bearing, 2 * math.pi * f_s)
    highest = max(LOCATIONS[loc].characteristic_frequency(freqs) for loc in LOCATION_LINES)
    env, used, kg = envelope_method(x, fs, method, band=band, min_bandwidth=MIN_BAND_ORDERS * highest)
    g = grade(env, freqs, threshold=threshold)
    return Report(g["found"], g["grades"], f_s, estimated, used, method, kg, env)
