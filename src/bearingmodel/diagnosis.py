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
  Without a fundamental line the location has no feature: a line near 2 or 3 times where it should
  be has too many other sources in a machine's envelope spectrum (in CWRU's records, lines of the
  other locations and of the machine, which a window h times as wide takes in). The shaft's
  harmonics (the machine's own lines) are left out of the fundamental's window;
* a *feature* is one of those lines standing at least ``threshold`` times above the local floor
  (the median over +- a quarter of the fundamental about it, the line's window left out): the
  fundamental, its 2nd and 3rd harmonics, and (inner race, ball) the sideband pair about the
  fundamental, both of whose lines must stand out;
* a line is explained once: the best-graded location is taken first and its family of lines
  (harmonics and their f_s and FTF sidebands) is left out of the others' (:func:`grade`);
* **Y**: the fundamental and at least one more feature; **P**: the fundamental alone; **N**: no
  feature.

The threshold is set on noise, not on the benchmark: the envelope spectrum of Gaussian noise has
Rayleigh-distributed bins, P(A > t median) = 2^(-t^2). One diagnosis of a 10 s record searches about
800 bins (three locations, up to three harmonics in 2 % windows, 0.1 Hz bins), so t = 4 (2^-16 per
bin) gives a false feature in about 1 % of diagnoses of pure noise (notebook 14 measures it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real, check_signal
from .bearing import Bearing
from .defects import LOCATIONS
from .kinematics import defect_frequencies
from .kurtogram import fast_kurtogram
from .spectra import Spectrum, amplitude_spectrum, envelope_spectrum

#: Grade a feature needs: its line/median ratio (see the module docstring for why 4).
THRESHOLD = 4.0
#: How far a line may lie from its kinematic frequency: slip, 1-2 % (Smith & Randall 2015, Section 2).
SLIP = 0.02
#: Half-width [bins] of the windows of the lines locked to the fundamental (harmonics, sidebands).
LOCK_BINS = 3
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


def _autocorrelation(x: np.ndarray, p: int, m: int) -> np.ndarray:
    """The biased autocorrelation r_0..r_p of the zero-mean ``x``: |FFT|^2 of ``x`` zero-padded to
    ``m`` >= n + p samples, so that no lag up to p wraps a sample round. The residual takes the next
    length >= n + p that FFTs fast: 2n, of a record's length, can hold a large prime (make bench,
    part g, times the two)."""
    return np.fft.irfft(np.abs(np.fft.rfft(x, m)) ** 2, m)[: p + 1] / x.size


def linear_prediction_residual(x, order: int = LP_ORDER) -> np.ndarray:
    """The residual of an order-``order`` linear predictor fitted to ``x`` (Yule-Walker).

    x_k is predicted as sum_j a_j x_{k-j} with a from the autocorrelation's Toeplitz system
    (scipy.linalg.solve_toeplitz); the residual e_k = x_k - prediction keeps what the past does not
    predict. The first ``order`` samples, without a full past, are dropped.
    """
    from scipy import fft, linalg, signal

    x = np.asarray(x, float)
    x = x - x.mean()
    p = check_int("order", order, lo=1, hi=x.size // 10)
    r = _autocorrelation(x, p, fft.next_fast_len(x.size + p, real=True))
    a = linalg.solve_toeplitz(r[:p], r[1 : p + 1])
    return signal.lfilter(np.concatenate(([1.0], -a)), [1.0], x)[p:]


def envelope_method(x, fs: float, method: int, band=None, min_bandwidth: float = 0.0):
    """The envelope spectrum of ``x`` by benchmark method 1, 2 or 3 (module docstring), and the band
    [Hz] demodulated, and for method 3 the kurtogram's best band (:meth:`~bearingmodel.kurtogram.Kurtogram.best`)
    with the whole kurtogram (``map``) and the ``min_bandwidth_hz`` it was chosen under. ``band`` is
    method 1's fixed band; method 3's band is the kurtogram's best among those at least
    ``min_bandwidth`` [Hz] wide."""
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
    best = kg.best(min_bandwidth=min_bandwidth) | {"map": kg, "min_bandwidth_hz": min_bandwidth}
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


def _read(freq, amp, f, half, floor_half, threshold):
    """The largest bin of ``amp`` within ``f`` +- ``half`` [Hz] (NaN bins, masked, never chosen) and
    its ratio to the median of ``amp`` over ``f`` +- ``floor_half`` outside that window (the local
    floor: the envelope spectrum of a narrow band slopes, and a global median would not be its
    level there). Returns (frequency, ratio, clear): clear if the peak is inside the window, not on
    its edge, and ``threshold`` times the floor."""
    win = np.flatnonzero(np.abs(freq - f) <= half)
    if win.size < 3:
        return f, 0.0, False
    sub = amp[win]
    if np.all(np.isnan(sub)):
        return f, 0.0, False
    j = int(np.nanargmax(sub))
    near = (np.abs(freq - f) <= floor_half) & (np.abs(freq - f) > half)
    fl = float(np.nanmedian(amp[near])) if np.any(near & ~np.isnan(amp)) else math.nan
    ratio = float(sub[j] / fl) if fl > 0 else 0.0
    return float(freq[win[j]]), ratio, bool(0 < j < win.size - 1 and ratio >= threshold)


def _mask_near(freq, amp, centres, half):
    """A copy of ``amp`` with the bins within ``half`` [Hz] of any of ``centres`` set to NaN."""
    out = amp.copy()
    for c in centres:
        out[np.abs(freq - c) <= half] = np.nan
    return out


def grade_location(
    env: Spectrum, freqs, location: str, threshold: float = THRESHOLD, slip: float = SLIP, explained=None
) -> LocationGrade:
    """Grade one location in the envelope spectrum ``env`` at the characteristic frequencies ``freqs``
    (:class:`~bearingmodel.kinematics.DefectFrequencies`) by the rule of the module docstring.

    ``explained``: bins already taken by a stronger location's lines (a boolean mask), left out.
    """
    check_choice("location", location, LOCATIONS)
    name, sb = LOCATIONS[location].line_name, LOCATIONS[location].modulation
    f0 = LOCATIONS[location].characteristic_frequency(freqs)
    freq, amp = env.freq, np.asarray(env.amplitude, float).copy()
    if explained is not None:
        amp[explained] = np.nan
    lock = LOCK_BINS * env.resolution
    floor_half = 0.25 * f0
    # shaft harmonics are the machine's own lines: out of the fundamental's window
    shaft = np.arange(1, int(freq[-1] / freqs.shaft) + 1) * freqs.shaft
    without_shaft = _mask_near(freq, amp, shaft, lock)
    found = {}
    f1, r1, ok = _read(freq, without_shaft, f0, max(slip * f0, 1.6 * env.resolution), floor_half, threshold)
    if ok:
        found[name] = r1
    for h in (2, 3):
        if not ok or h * f1 + lock >= freq[-1]:
            break  # harmonics are read only where a fundamental puts them
        _, r, c = _read(freq, amp, h * f1, lock, floor_half, threshold)
        if c:
            found[f"{h}x{name}"] = r
    if sb is not None and ok:  # sidebands need their carrier
        d = getattr(freqs, sb)
        _, r_lo, c_lo = _read(freq, amp, f1 - d, lock, floor_half, threshold)
        _, r_hi, c_hi = _read(freq, amp, f1 + d, lock, floor_half, threshold)
        if c_lo and c_hi:
            found[f"{name}+-{'f_s' if sb == 'shaft' else 'FTF'}"] = min(r_lo, r_hi)
    g = "Y" if len(found) >= 2 else ("P" if found else "N")
    return LocationGrade(location, g, f1, r1, found)


#: Sideband orders of a location's family taken out of the others' search once it is found.
FAMILY_ORDERS = 4


def grade(env: Spectrum, freqs, threshold: float = THRESHOLD, slip: float = SLIP) -> dict:
    """Every location's :class:`LocationGrade`, and the location found (None if all are N).

    A line is explained once: the best-graded location (Y over P, then the larger line) is taken
    first, and its family of lines (its fundamental's 1st-3rd harmonics, each with sidebands at up
    to :data:`FAMILY_ORDERS` times f_s and FTF, as load-zone and cage modulation make them) is taken
    out of the spectrum before the next is graded. Without it an outer-race fault modulated at FTF
    reads as a ball fault too (BPFO + 3 FTF lies within 2 % of 2 x BSF on the 6205).
    """
    rank = {"Y": 2, "P": 1, "N": 0}
    # every window and floor lies below 3 x the highest fundamental plus a floor's half-width:
    # the spectrum is cut there (a tenth of its bins for CWRU's envelopes), which changes nothing
    top = 4.0 * max(LOCATIONS[loc].characteristic_frequency(freqs) for loc in LOCATIONS)
    keep = env.freq <= top
    env = Spectrum(freq=env.freq[keep], amplitude=np.asarray(env.amplitude)[keep], window=env.window)
    explained = np.zeros(env.freq.shape, bool)
    lock = LOCK_BINS * env.resolution
    remaining, out, found = list(LOCATIONS), {}, None
    while remaining:
        gs = {loc: grade_location(env, freqs, loc, threshold, slip, explained) for loc in remaining}
        best = max(gs.values(), key=lambda g: (rank[g.grade], max(g.features.values(), default=0.0)))
        if best.grade == "N":
            out.update(gs)
            break
        out[best.location] = best
        remaining.remove(best.location)
        found = found or best.location
        f1 = best.fundamental_hz
        for h in (1, 2, 3):
            for j in range(-FAMILY_ORDERS, FAMILY_ORDERS + 1):
                for d in (freqs.shaft, freqs.ftf):
                    explained |= np.abs(env.freq - (h * f1 + j * d)) <= lock
    return {"grades": {loc: out[loc] for loc in LOCATIONS}, "found": found}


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
    kurtogram's best band with the kurtogram itself (method 3, :func:`envelope_method`) and the
    envelope spectrum read."""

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
    (:func:`estimate_shaft_speed`) within ``speed_range`` [rad/s], which must then be given: over a
    wide range the comb of a fault's own lines (BPFO and its harmonics) or a multiple of the shaft
    rate can score as high as the shaft's, so the estimate refines a nominal speed (a record's
    label +- a few per cent), it does not find one from nothing. ``method`` 1-3 (module docstring); ``band`` [Hz]
    method 1's fixed band (default: fs/6 to fs/2.2, CWRU's 2-5.5 kHz at 12 kHz). Refuses a signal
    shorter than :data:`MIN_TURNS` shaft turns, NaN samples, a band above the Nyquist frequency and
    a speed outside the diagnosable range, each by name.
    """
    if not isinstance(bearing, Bearing):
        raise ValueError(f"bearing must be a Bearing (bearingmodel.load_bearing); got {type(bearing).__name__}")
    fs = check_positive("fs", fs, " Hz")
    x = check_signal("signal", signal)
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
        if speed_range is None:
            raise ValueError(
                "shaft_speed is None: give speed_range = (lo, hi) [rad/s] to estimate it within (for example "
                "the nominal speed +- 5 %), or the shaft_speed itself; allowed within "
                f"[{2 * math.pi * f_min:.4g}, {2 * math.pi * f_max:.4g}] rad/s"
            )
        lo, hi = (check_positive("speed_range", v, " rad/s") / (2 * math.pi) for v in speed_range)
        if not f_min <= lo < hi <= f_max:
            raise ValueError(
                f"speed_range = {speed_range!r} rad/s must lie within [{2 * math.pi * f_min:.4g}, "
                f"{2 * math.pi * f_max:.4g}] rad/s"
            )
        f_s = estimate_shaft_speed(x, fs, lo, hi)
        estimated = True
    freqs = defect_frequencies(bearing, 2 * math.pi * f_s)
    highest = max(LOCATIONS[loc].characteristic_frequency(freqs) for loc in LOCATIONS)
    env, used, kg = envelope_method(x, fs, method, band=band, min_bandwidth=MIN_BAND_ORDERS * highest)
    g = grade(env, freqs, threshold=threshold)
    return Report(g["found"], g["grades"], f_s, estimated, used, method, kg, env)
