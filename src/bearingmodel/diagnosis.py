"""Bearing diagnosis: the three methods of Smith & Randall's CWRU benchmark and a written grading rule.

Smith & Randall (2015, MSSP 64-65, 100-131) ran three methods on every CWRU record and graded each
record Y (diagnosable), P (partly) or N (not) by eye. Here, each method returns an envelope
spectrum, and :func:`~bearingmodel.diagnosis.grade` reads it by a rule written down, so the benchmark can be rerun:

1. **Envelope of the raw signal** in a fixed band (:func:`~bearingmodel.signal.spectra.envelope_spectrum`).
2. **Cepstral prewhitening** (Sawalhi & Randall; Borghesani et al. 2013, MSSP 36, 370-384): the
   signal's spectrum divided by its own magnitude, ``x_cpw = IFFT(X / |X|)``, which flattens every
   line and resonance to the same level, then the envelope of the whole band.
3. **Discrete/random separation, kurtogram band, envelope**: the deterministic part (shaft and
   gear lines, everything predictable from the recent past) removed by linear prediction (an
   autoregressive model fitted by the Yule-Walker equations, scipy.linalg.solve_toeplitz; its
   residual keeps the impulsive, unpredictable part; Randall & Antoni 2011, MSSP 25, 485-520,
   Section 3), then the band of largest spectral kurtosis (:mod:`bearingmodel.signal.kurtogram`),
   then its envelope.

A fourth method, which Smith & Randall did not run, reads the signal's cyclostationarity:

4. **Cepstral prewhitening, spectral coherence, improved envelope spectrum** (:func:`~bearingmodel.diagnosis.coherence_envelope`):
   the spectral coherence of the prewhitened signal (:mod:`bearingmodel.signal.cyclostationary`),
   averaged over the carrier band of a dyadic tree in which the rule reads a fault clearest (the
   IESFOgram's choice; Mauricio, Smith, Randall, Antoni & Gryllias 2020, MSSP 144, 106891). The
   coherence weighs a carrier by how strongly its energy is modulated, not by its energy, so that
   a weak resonance the impacts ring counts as much as a strong one that carries noise.

**The grading rule** (:func:`~bearingmodel.diagnosis.grade`), for each location (outer race: BPFO;
inner race: BPFI, with sidebands at the shaft rate f_s; ball: 2 x BSF, with sidebands at the cage
rate FTF):

* the fundamental is the largest line of the envelope spectrum within ``slip`` (2 %) of its
  kinematic frequency; its harmonics and sidebands are looked for where that line puts them (at 2
  and 3 times its frequency, at it +- f_s or FTF), within :data:`~bearingmodel.diagnosis.LOCK_BINS`
  bins: slip moves the fundamental, and the lines locked to it move with it. (A 2 % window about 3 x
  BPFI itself would hold CWRU's 16th shaft harmonic, and one about 2 x BPFI the 11th.) Without a
  fundamental line the location has no feature: a line near 2 or 3 times where it should be has too
  many other sources in a machine's envelope spectrum (in CWRU's records, lines of the other
  locations and of the machine, which a window h times as wide takes in). The shaft's harmonics (the
  machine's own lines) are left out of the fundamental's window;
* a *feature* is one of those lines standing at least ``threshold`` times above the local floor
  (the median over +- a quarter of the fundamental about it, the line's window left out): the
  fundamental, its 2nd and 3rd harmonics, and (inner race, ball) the sideband pair about the
  fundamental, both of whose lines must stand out;
* where a ball's fundamental is not read, its **cage line** FTF is, in its own ``slip`` window over
  the median of +- a quarter of FTF, and grades the ball P. A rolling-element fault's impacts are
  modulated at the cage rate, as the cage carries the damaged ball in and out of the load zone
  (Randall & Antoni 2011, MSSP 25, 485-520, Section 2 and Fig. 1), so the envelope's level rises
  and falls at FTF even where the strikes do not repeat regularly enough to make a line at 2 x
  BSF (the shared data README, CWRU caveat 2 of its ball records: "BSF itself and FTF may show
  too"; Smith & Randall grade the 0.014 in ball records, 185-188, partly diagnosable). The line is
  not specific to a ball fault: outer- and inner-race records show it too (differences between the
  balls, carried through the load zone at FTF, modulate a race fault's impacts). So it never adds
  to a ball whose fundamental is read, it ranks below every location read by its own fault line,
  and it names the ball only where no fault line is read; it is not in a race's family, so a race
  record's ball may still grade P by it while the location found is the race's. The shaft rate, an
  inner race's modulation, is the machine's own line and no feature;
* a line is explained once: the best-graded location is taken first and its family of lines
  (harmonics and their f_s and FTF sidebands; for a ball named by its cage line, that line's
  window) is left out of the others' (:func:`~bearingmodel.diagnosis.grade`); locations are ranked
  by grade, then by whether their own fault line was read, then by their largest feature
  (:func:`~bearingmodel.diagnosis.rank_key`);
* **Y**: the fundamental and at least one more feature; **P**: the fundamental alone, or a ball's
  cage line without it; **N**: no feature.

The threshold is set on noise, not on the benchmark: the envelope spectrum of Gaussian noise has
Rayleigh-distributed bins, ``P(A > t median) = 2^(-t^2)``. One diagnosis of a 10 s record searches
about 800 bins (three locations, up to three harmonics in 2 % windows, 0.1 Hz bins), so t = 4
(2^-16 per bin) gives a false feature in about 1 % of diagnoses of pure noise. The cage line's
window is a few bins over a floor of few bins (FTF/4 each side, the window left out: 55 bins of a
10 s record at 1797 rpm, 9 of a 2 s one; tests/test_diagnosis.py), whose median is itself noisy,
so its false rate per diagnosis is higher than its bins' share; notebook 14 (section 1) measures
both on noise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real, check_signal
from .model.bearing import Bearing
from .model.defects import LOCATIONS
from .model.kinematics import defect_frequencies
from .signal.kurtogram import fast_kurtogram
from .signal.spectra import Spectrum, amplitude_spectrum, envelope_spectrum

#: Grade a feature needs: its line/median ratio (see the module docstring for why 4).
THRESHOLD = 4.0
#: How far a line may lie from its kinematic frequency: slip, 1-2 % (Smith & Randall 2015, Section 2).
SLIP = 0.02
#: Half-width [bins] of the windows of the lines locked to the fundamental (harmonics, sidebands).
LOCK_BINS = 3
#: The benchmark methods, by number (module docstring).
METHODS = {
    1: "envelope of the raw signal in a fixed band",
    2: "cepstral prewhitening, envelope of the whole band",
    3: "linear prediction, kurtogram band, envelope",
    4: "spectral coherence, improved envelope of the clearest carrier band",
}
#: Shaft turns a signal must cover (the envelope spectrum must resolve f_s and its sidebands).
MIN_TURNS = 20
#: Order of the linear predictor of method 3: 100 coefficients (8 ms at 12 kHz) predict lines
#: down to some tens of Hz and stay short against the 30-80 ms between a bearing's impacts.
LP_ORDER = 100
#: The kurtogram band of method 3 must be at least this many times the highest fault frequency
#: wide, so that its envelope holds the fundamental's 3rd harmonic and sidebands.
MIN_BAND_ORDERS = 3.5
#: Method 4's STFT window [s]: 10.7 ms (128 samples at 12 kHz), carriers 94 Hz apart, finer than
#: the bandwidth of a resonance the impacts ring (2 zeta f_n: 300 Hz at 3 kHz and 5 % damping).
#: Chosen among 128, 256 and 512 samples on the CWRU records, where 128 and 256 tie and the order
#: of the table decides (notebook 14, section 4c, shows every choice and the rule).
IES_WINDOW = 128 / 12000.0
#: The deepest level of method 4's tree of carrier bands: 2^3 bands of 750 Hz at 12 kHz, eight
#: carriers each (chosen among 3, 4 and 5 with the window).
IES_LEVELS = 3


def cepstral_prewhitening(x) -> np.ndarray:
    """Cepstral prewhitening: the signal's spectrum divided by its own magnitude.

    ``x_cpw = IFFT(X / |X|)``, ``X`` the FFT of ``x`` with its mean removed first. Every line and
    resonance comes out at the same level, so that what is left to the envelope is the timing of the
    impacts (Sawalhi & Randall; Borghesani et al. 2013 [1]_): benchmark method 2. Bins of zero
    magnitude stay zero.

    Parameters
    ----------
    x : array_like
        The signal, 1-D (units of the signal).

    Returns
    -------
    numpy.ndarray
        The prewhitened signal, of the length of ``x`` (dimensionless: unit magnitude per bin).

    See Also
    --------
    bearingmodel.diagnosis.envelope_method : Method 2 is this, then the envelope of the whole band.

    References
    ----------
    .. [1] P. Borghesani, P. Pennacchi, R. B. Randall, N. Sawalhi, R. Ricci, "Application of
       cepstrum pre-whitening for the diagnosis of bearing faults under variable speed conditions",
       Mechanical Systems and Signal Processing 36 (2013) 370-384.

    Examples
    --------
    A sine and a much weaker one come out at the same level:

    >>> import numpy as np
    >>> from bearingmodel.diagnosis import cepstral_prewhitening
    >>> t = np.arange(1000) / 1000.0
    >>> x = np.sin(2 * np.pi * 50 * t) + 0.01 * np.sin(2 * np.pi * 120 * t)
    >>> mag = np.abs(np.fft.rfft(cepstral_prewhitening(x)))
    >>> print(f"{mag[50]:.3f} {mag[120]:.3f}")
    1.000 1.000
    """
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

    ``x_k`` is predicted as ``sum_j a_j x_{k-j}``, with the coefficients ``a`` from the Toeplitz
    system of the autocorrelation (scipy.linalg.solve_toeplitz); the residual ``e_k = x_k -
    prediction`` keeps what the past does not predict: the impulsive part of a bearing signal, with
    the shaft and gear lines removed (Randall & Antoni 2011 [1]_, Section 3). The mean is removed
    first. The biased autocorrelation is computed as ``|FFT|^2`` of ``x`` zero-padded to a fast FFT
    length of at least ``n + order`` samples, so that no lag up to ``order`` wraps round.

    Parameters
    ----------
    x : array_like
        The signal, 1-D (units of the signal).
    order : int, optional
        The number of predictor coefficients, 1 to ``len(x) // 10`` (default :data:`~bearingmodel.diagnosis.LP_ORDER`).

    Returns
    -------
    numpy.ndarray
        The residual ``e``, ``len(x) - order`` samples (units of the signal): the first ``order``
        samples, without a full past, are dropped.

    Raises
    ------
    ValueError
        If ``order`` is out of range.

    See Also
    --------
    bearingmodel.diagnosis.envelope_method : Method 3 demodulates this residual.

    References
    ----------
    .. [1] R. B. Randall, J. Antoni, "Rolling element bearing diagnostics: a tutorial", Mechanical
       Systems and Signal Processing 25 (2011) 485-520.

    Examples
    --------
    A sine is predictable from its past, noise is not: the residual keeps the noise.

    >>> import numpy as np
    >>> from bearingmodel.diagnosis import linear_prediction_residual
    >>> rng = np.random.default_rng(0)
    >>> t = np.arange(4000) / 4000.0
    >>> noise = 0.1 * rng.standard_normal(t.size)
    >>> e = linear_prediction_residual(np.sin(2 * np.pi * 50 * t) + noise, order=20)
    >>> print(e.size, f"{e.std():.3f}")
    3980 0.108
    """
    from scipy import fft, linalg, signal

    x = np.asarray(x, float)
    x = x - x.mean()
    p = check_int("order", order, lo=1, hi=x.size // 10)
    r = _autocorrelation(x, p, fft.next_fast_len(x.size + p, real=True))
    a = linalg.solve_toeplitz(r[:p], r[1 : p + 1])
    return signal.lfilter(np.concatenate(([1.0], -a)), [1.0], x)[p:]


#: The pre-whitenings :func:`~bearingmodel.diagnosis.coherence_envelope` offers, by name, with the
#: function of each (None: the signal as it is).
PREWHITENINGS = {"cepstral": cepstral_prewhitening, "linear prediction": linear_prediction_residual, None: None}


def envelope_method(x, fs: float, method: int, band=None, min_bandwidth: float = 0.0):
    """The envelope spectrum of ``x`` by benchmark method 1, 2 or 3, and the band demodulated.

    The methods are those of the module docstring: 1, the envelope of ``x`` in the fixed ``band``;
    2, :func:`~bearingmodel.diagnosis.cepstral_prewhitening`, then the envelope of the whole band (1 % to 99 % of the
    Nyquist frequency); 3, :func:`~bearingmodel.diagnosis.linear_prediction_residual`, then the kurtogram
    (:func:`~bearingmodel.signal.kurtogram.fast_kurtogram`, 6 levels) of the residual, then the
    envelope of its best band (:meth:`~bearingmodel.signal.kurtogram.Kurtogram.best`) among those at
    least ``min_bandwidth`` wide, clipped to the whole band.

    Parameters
    ----------
    x : array_like
        The signal, 1-D (units of the signal, e.g. [m/s^2]).
    fs : float
        The sample rate [Hz].
    method : int
        The benchmark method: 1, 2 or 3.
    band : tuple of float, optional
        Method 1's fixed band ``(f_lo, f_hi)`` [Hz]; required for method 1, ignored by the others.
    min_bandwidth : float, optional
        The narrowest kurtogram band method 3 may choose [Hz] (default 0).

    Returns
    -------
    envelope : bearingmodel.signal.spectra.Spectrum
        The envelope spectrum.
    band : tuple of float
        The band demodulated ``(f_lo, f_hi)`` [Hz].
    kurtogram : dict or None
        Method 3: the kurtogram's best band (the dict of
        :meth:`~bearingmodel.signal.kurtogram.Kurtogram.best`), with the whole kurtogram under
        ``"map"`` and the ``"min_bandwidth_hz"`` it was chosen under; None for methods 1 and 2.

    Raises
    ------
    ValueError
        If ``method`` is not 1, 2 or 3, or method 1 is given no ``band``.

    See Also
    --------
    bearingmodel.diagnosis.diagnose : Runs one method and grades its envelope spectrum.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.diagnosis import envelope_method
    >>> fs = 12000.0
    >>> rng = np.random.default_rng(0)
    >>> x = rng.standard_normal(12000)
    >>> x[::120] += 20.0  # an impulse every 10 ms: a 100 Hz line in the envelope
    >>> env, band, kg = envelope_method(x, fs, 1, band=(2000.0, 5000.0))
    >>> print(band, kg, f"{env.freq[np.argmax(env.amplitude)]:.1f}")
    (2000.0, 5000.0) None 100.0
    >>> env, band, kg = envelope_method(x, fs, 3)
    >>> print(sorted(kg), f"{env.freq[np.argmax(env.amplitude)]:.1f}")
    ['band_hz', 'bandwidth_hz', 'center_hz', 'kurtosis', 'level', 'map', 'min_bandwidth_hz'] 99.8
    """
    method = check_int("method", method, lo=1, hi=3)
    nyq = 0.5 * fs
    whole = (0.01 * nyq, 0.99 * nyq)
    if method == 1:
        if band is None:
            raise ValueError("method 1 needs its fixed band= (f_lo, f_hi) [Hz]")
        return envelope_spectrum(x, fs, band=band), tuple(band), None
    if method == 2:
        return envelope_spectrum(cepstral_prewhitening(x), fs, band=whole), whole, None
    return kurtogram_envelope(linear_prediction_residual(x), fs, min_bandwidth)


def narrowest_band(freqs) -> float:
    """The narrowest kurtogram band method 3 may choose [Hz]: :data:`MIN_BAND_ORDERS` times the
    highest characteristic frequency of ``freqs`` (:class:`~bearingmodel.model.kinematics.DefectFrequencies`).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.diagnosis import narrowest_band
    >>> f = bm.defect_frequencies(bm.load_bearing(), bm.rpm_to_rad_s(1797.0))
    >>> print(f"{narrowest_band(f):.0f} Hz = 3.5 x BPFI {f.bpfi:.1f} Hz")
    568 Hz = 3.5 x BPFI 162.2 Hz
    """
    return MIN_BAND_ORDERS * max(LOCATIONS[loc].characteristic_frequency(freqs) for loc in LOCATIONS)


def kurtogram_envelope(e, fs: float, min_bandwidth: float = 0.0):
    """Method 3's last steps: the envelope spectrum of ``e`` in its fast kurtogram's best band.

    The kurtogram (6 levels, :func:`~bearingmodel.signal.kurtogram.fast_kurtogram`) of ``e``, its
    best band at least ``min_bandwidth`` wide, kept within 1-99 % of the Nyquist frequency, and the
    envelope spectrum there. Method 3 gives it the linear-prediction residual; another
    pre-whitening's output may be given instead (notebook 14 puts openConMo's DRS in its place).

    Parameters
    ----------
    e : array_like
        The pre-whitened signal.
    fs : float
        Its sample rate [Hz].
    min_bandwidth : float, optional
        The narrowest band that may be chosen [Hz] (default 0).

    Returns
    -------
    env : Spectrum
        The envelope spectrum.
    band : tuple of float
        The band demodulated [Hz].
    best : dict
        The kurtogram's best band (:meth:`~bearingmodel.signal.kurtogram.Kurtogram.best`) with the
        kurtogram itself (``map``) and ``min_bandwidth_hz``.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.diagnosis import kurtogram_envelope
    >>> fs = 12000.0
    >>> e = np.random.default_rng(0).standard_normal(24000)
    >>> e[::120] += 8.0  # impulses at 100 Hz
    >>> env, band, best = kurtogram_envelope(e, fs)
    >>> bool(abs(env.amplitude_at(100.0, tolerance=1.0)[1] - 100.0) < 1.0)
    True
    """
    nyq = 0.5 * fs
    whole = (0.01 * nyq, 0.99 * nyq)
    kg = fast_kurtogram(e, fs, nlevel=6)
    best = kg.best(min_bandwidth=min_bandwidth) | {"map": kg, "min_bandwidth_hz": min_bandwidth}
    lo, hi = best["band_hz"]
    chosen = (max(lo, whole[0]), min(hi, whole[1]))
    return envelope_spectrum(e, fs, band=chosen), chosen, best


def _dyadic_bands(fs: float, levels: int) -> list[tuple[int, tuple[float, float]]]:
    """The carrier bands method 4 chooses among: level l splits 0 to fs/2 into 2^l equal bands
    (l = 0 .. ``levels``), each clipped to 1-99 % of the Nyquist frequency."""
    nyq = 0.5 * fs
    out = []
    for level in range(levels + 1):
        width = nyq / 2**level
        for j in range(2**level):
            out.append((level, (max(j * width, 0.01 * nyq), min((j + 1) * width, 0.99 * nyq))))
    return out


def coherence_envelope(
    x,
    fs: float,
    freqs,
    threshold: float = THRESHOLD,
    levels: int = IES_LEVELS,
    window: float = IES_WINDOW,
    prewhitening: str | None = "cepstral",
):
    """Method 4: the improved envelope spectrum over the carrier band in which the rule reads a fault
    clearest.

    The signal is pre-whitened (by default as method 2 does it,
    :func:`~bearingmodel.diagnosis.cepstral_prewhitening`: the shaft's and the machine's lines are
    periodic, and a periodic part has a spectral coherence of its own at the differences of its
    lines; Antoni 2007, JSV 304, Section 5). Its spectral coherence
    (:func:`~bearingmodel.signal.cyclostationary.spectral_coherence`, an STFT window of ``window``
    seconds) is taken for cyclic frequencies up to 4 times the highest characteristic frequency;
    its improved envelope spectrum over every band of a dyadic tree of carriers (level l: 2^l equal
    bands of 0 to fs/2, l = 0 .. ``levels``, clipped to 1-99 % of the Nyquist frequency, none
    narrower than a carrier's spacing) is graded by the rule (:func:`~bearingmodel.diagnosis.grade`),
    and the band kept is the one whose best location ranks highest by
    :func:`~bearingmodel.diagnosis.rank_key` (the order :func:`~bearingmodel.diagnosis.grade` ranks
    locations by: grade, then whether its own fault line was read, then its largest ratio). This is the
    choice the IESFOgram makes (Mauricio et al. 2020, MSSP 144, 106891: the band whose IES shows a
    fault's lines best), with the written rule as its measure; with no feature in any band, the
    whole band is kept. Keeping the best of several graded spectra is a search: its chance of a
    false feature in noise is not the rule's per-spectrum design rate (module docstring) but that
    of the best of the bands; the IES's floor, an average over the band's carriers and the frames,
    has a lighter tail than an envelope spectrum's Rayleigh bins, and tests/test_diagnosis.py and
    notebook 14 measure it on noise and on the fault-free record.

    Parameters
    ----------
    x : array_like
        The signal, 1-D (units of the signal).
    fs : float
        Its sample rate [Hz].
    freqs : bearingmodel.model.kinematics.DefectFrequencies
        The characteristic frequencies [Hz] at the shaft speed.
    threshold : float, optional
        The rule's threshold (default :data:`~bearingmodel.diagnosis.THRESHOLD`).
    levels : int, optional
        The deepest level of the tree of carrier bands, 0 to 6 (default :data:`~bearingmodel.diagnosis.IES_LEVELS`).
    window : float, optional
        The STFT window [s] (default :data:`~bearingmodel.diagnosis.IES_WINDOW`); rounded to a
        multiple of 4 samples.
    prewhitening : str or None, optional
        ``"cepstral"`` (default), ``"linear prediction"``
        (:func:`~bearingmodel.diagnosis.linear_prediction_residual`) or None (none).

    Returns
    -------
    env : bearingmodel.signal.spectra.Spectrum
        The improved envelope spectrum of the band kept (over cyclic frequency [Hz]; dimensionless).
    band : tuple of float
        The carrier band kept [Hz].
    selection : dict
        ``level`` and ``band_hz`` of the band kept, ``graded``: the location the rule found there
        (None: none in any band), ``grading``: :func:`~bearingmodel.diagnosis.grade`'s result for
        that band, ``bands``: the number of bands graded, ``nperseg``, and
        ``table``: for every band its ``level``, ``band_hz``, the location ``found`` and the
        ``key`` it was ranked by (:func:`~bearingmodel.diagnosis.rank_key`; ``(-1, False, -1.0)`` for none).

    Raises
    ------
    ValueError
        If ``levels``, ``window`` or ``prewhitening`` is out of range.

    Examples
    --------
    Impulses of random sign at BPFO in white noise:

    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.diagnosis import coherence_envelope
    >>> freqs = bm.defect_frequencies(bm.load_bearing("SKF6205"), 2 * np.pi * 29.95)
    >>> fs, rng = 12000.0, np.random.default_rng(0)
    >>> x = rng.standard_normal(24000)
    >>> hits = (np.arange(0, 1.99, 1 / freqs.bpfo) * fs).astype(int)
    >>> x[hits] += 8.0 * rng.choice([-1.0, 1.0], hits.size)
    >>> env, band, sel = coherence_envelope(x, fs, freqs)
    >>> print(sel["graded"], sel["bands"], f"{env.amplitude_at(freqs.bpfo, tolerance=1.0)[0]:.2f}")
    outer 15 0.33
    """
    from .signal.cyclostationary import spectral_coherence

    levels = check_int("levels", levels, lo=0, hi=6)
    window = check_real("window", window, lo=16 / fs, hi=0.25 * np.size(x) / fs, unit=" s")
    check_choice("prewhitening", prewhitening, tuple(PREWHITENINGS))
    if PREWHITENINGS[prewhitening] is not None:
        x = PREWHITENINGS[prewhitening](x)
    top = 4.0 * max(LOCATIONS[loc].characteristic_frequency(freqs) for loc in LOCATIONS)
    nperseg = max(16, 4 * round(window * fs / 4))
    sc = spectral_coherence(x, fs, alpha_max=min(top, 0.5 * fs), nperseg=nperseg)
    bands = [(lv, b) for lv, b in _dyadic_bands(fs, levels) if b[1] - b[0] >= sc.df]
    means = sc.band_means([b for _, b in bands])
    best, key, kept, table = 0, None, None, []
    for i, amp in enumerate(means):
        g = grade(Spectrum(sc.alpha, amp, "hann"), freqs, threshold=threshold)
        lg = g["grades"][g["found"]] if g["found"] else None
        k = rank_key(lg) if lg else (-1, False, -1.0)
        table.append({"level": bands[i][0], "band_hz": bands[i][1], "found": g["found"], "key": k})
        if key is None or k > key:
            best, key, kept = i, k, g
    level, band = bands[best]
    selection = {
        "level": level,
        "band_hz": band,
        "graded": kept["found"],
        "grading": kept,
        "bands": len(bands),
        "nperseg": nperseg,
        "table": table,
    }
    return Spectrum(sc.alpha, means[best], "hann"), band, selection


@dataclass(frozen=True)
class LocationGrade:
    """The grade of one location, by the rule of the module docstring.

    Parameters
    ----------
    location : str
        The location graded: a key of :data:`bearingmodel.model.defects.LOCATIONS` (``"outer"``,
        ``"inner"``, ``"ball"``).
    grade : str
        ``"Y"`` (the fundamental and at least one more feature), ``"P"`` (the fundamental alone, or a
        ball's cage line without it) or
        ``"N"`` (no feature).
    fundamental_hz : float
        The frequency of the largest line in the fundamental's window [Hz] (the kinematic frequency
        if the window holds too few bins).
    fundamental_ratio : float
        That line's ratio to the local floor (line/median) [-].
    features : dict, optional
        The features found, ``{name: line/median}``: names such as ``"BPFO"``, ``"2xBPFO"``,
        ``"BPFI+-f_s"``, ``"2xBSF+-FTF"``, a ball's cage line ``"FTF"`` (default: none).

    See Also
    --------
    bearingmodel.diagnosis.grade_location : Makes one.

    Examples
    --------
    >>> from bearingmodel.diagnosis import LocationGrade
    >>> g = LocationGrade("outer", "Y", 107.5, 64.1, {"BPFO": 64.1, "2xBPFO": 37.1})
    >>> print(g.grade, sorted(g.features))
    Y ['2xBPFO', 'BPFO']
    """

    location: str
    grade: str
    fundamental_hz: float
    fundamental_ratio: float
    features: dict = field(default_factory=dict)

    @property
    def fault_line_read(self) -> bool:
        """Whether the location's own fault line (BPFO, BPFI, 2xBSF) is among its features: False
        for N, and for a ball graded P by its cage line alone.

        Examples
        --------
        >>> from bearingmodel.diagnosis import LocationGrade
        >>> LocationGrade("ball", "P", 141.0, 1.2, {"FTF": 20.0}).fault_line_read
        False
        """
        return LOCATIONS[self.location].line_name in self.features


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


def local_line_ratio(env: Spectrum, f: float, half: float, floor_half: float) -> float:
    """The largest line of ``env`` within ``f`` +- ``half`` [Hz] over its local floor, the median
    over ``f`` +- ``floor_half`` outside that window: the ratio the grading rule reads (0 if the
    window holds fewer than 3 bins or the floor is not positive).

    Parameters
    ----------
    env : bearingmodel.signal.spectra.Spectrum
        A 1-D spectrum.
    f : float
        The frequency [Hz].
    half : float
        The window's half-width [Hz].
    floor_half : float
        The half-width of the neighbourhood the floor is the median of [Hz].

    Returns
    -------
    float
        The line/median ratio [-].

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.diagnosis import local_line_ratio
    >>> from bearingmodel.signal.spectra import Spectrum
    >>> freq = np.arange(0.0, 200.0, 0.5)
    >>> amp = np.ones_like(freq)
    >>> amp[200] = 10.0  # 100 Hz
    >>> print(local_line_ratio(Spectrum(freq, amp, "hann"), 100.0, 2.0, 25.0))
    10.0
    """
    return _read(env.freq, env.amplitude, f, half, floor_half, THRESHOLD)[1]


def _mask_near(freq, amp, centres, half):
    """A copy of ``amp`` with the bins within ``half`` [Hz] of any of ``centres`` set to NaN."""
    out = amp.copy()
    for c in centres:
        out[np.abs(freq - c) <= half] = np.nan
    return out


def grade_location(
    env: Spectrum, freqs, location: str, threshold: float = THRESHOLD, slip: float = SLIP, explained=None
) -> LocationGrade:
    """Grade one location in the envelope spectrum ``env``, by the rule of the module docstring.

    The fundamental is the largest line within ``slip`` (at least 1.6 bins) of the location's
    kinematic frequency, the shaft's harmonics left out of that window; its 2nd and 3rd harmonics
    and (inner race, ball) its sideband pair are read within
    :data:`~bearingmodel.diagnosis.LOCK_BINS` bins of where that line puts them, and only if the
    fundamental stands out. Each line is compared with the local floor, the median over +- a quarter
    of the fundamental about it outside the line's window (the envelope spectrum of a narrow band
    slopes, and a global median would not be its level there); a line is clear if its largest bin
    lies inside the window, not on its edge, and stands ``threshold`` times above that floor. Where
    a ball's fundamental is not read, its cage line FTF is, in a ``slip`` window of its own over the
    median of +- a quarter of FTF, and grades the ball P (module docstring).

    Parameters
    ----------
    env : bearingmodel.signal.spectra.Spectrum
        A 1-D envelope spectrum.
    freqs : bearingmodel.model.kinematics.DefectFrequencies
        The characteristic frequencies [Hz] at the shaft speed.
    location : str
        ``"outer"``, ``"inner"`` or ``"ball"`` (:data:`bearingmodel.model.defects.LOCATIONS`).
    threshold : float, optional
        The line/median ratio a feature needs [-] (default :data:`~bearingmodel.diagnosis.THRESHOLD`).
    slip : float, optional
        The half-width of the fundamental's window, as a fraction of its kinematic frequency [-]
        (default :data:`~bearingmodel.diagnosis.SLIP`).
    explained : numpy.ndarray of bool, optional
        The bins already taken by a stronger location's lines, left out (default: none).

    Returns
    -------
    LocationGrade
        The location's grade, features and fundamental.

    Raises
    ------
    ValueError
        If ``location`` is not one of the locations.

    See Also
    --------
    bearingmodel.diagnosis.grade : Grades every location, each line explained once.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel import defect_frequencies, load_bearing
    >>> from bearingmodel.diagnosis import grade_location
    >>> from bearingmodel.signal.spectra import envelope_spectrum
    >>> freqs = defect_frequencies(load_bearing("SKF6205"), 2 * np.pi * 29.95)
    >>> fs, rng = 12000.0, np.random.default_rng(0)
    >>> x = rng.standard_normal(24000)
    >>> x[(np.arange(0, 1.99, 1 / freqs.bpfo) * fs).astype(int)] += 30.0  # impulses at BPFO
    >>> env = envelope_spectrum(x, fs, band=(2000.0, 5000.0))
    >>> g = grade_location(env, freqs, "outer")
    >>> print(g.grade, f"{g.fundamental_hz:.1f}", sorted(g.features))
    Y 107.5 ['2xBPFO', '3xBPFO', 'BPFO']
    >>> print(grade_location(env, freqs, "inner").grade)
    N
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
    f1, r1, ok = _read(freq, without_shaft, f0, line_window(f0, env.resolution, slip), floor_half, threshold)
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
    if not ok and LOCATIONS[location].modulation_line:  # a ball's cage line FTF, in its own window
        fm = getattr(freqs, sb)
        _, r, c = _read(freq, amp, fm, line_window(fm, env.resolution, slip), 0.25 * fm, threshold)
        if c:
            found[sb.upper()] = r
    g = "Y" if len(found) >= 2 else ("P" if found else "N")
    return LocationGrade(location, g, f1, r1, found)


def line_window(f: float, resolution: float, slip: float = SLIP) -> float:
    """The half-width [Hz] of the window a fundamental (or a ball's cage line) at ``f`` is read in.

    ``slip`` of ``f``, as the rolling elements' slip moves the line (module docstring), and at least
    1.6 bins, so that a line between two bins is still inside.

    Parameters
    ----------
    f : float
        The line's kinematic frequency [Hz].
    resolution : float
        The spectrum's bin spacing [Hz].
    slip : float, optional
        The window's half-width as a fraction of ``f`` [-] (default :data:`~bearingmodel.diagnosis.SLIP`).

    Returns
    -------
    float
        The half-width [Hz].

    Examples
    --------
    >>> from bearingmodel.diagnosis import line_window
    >>> print(round(line_window(107.4, 0.1), 3), round(line_window(11.93, 0.1), 3))  # BPFO, FTF; 10 s, 1797 rpm
    2.148 0.239
    """
    return max(slip * f, 1.6 * resolution)


#: Sideband orders of a location's family taken out of the others' search once it is found.
FAMILY_ORDERS = 4


_GRADE_RANK = {"Y": 2, "P": 1, "N": 0}


def rank_key(g: LocationGrade) -> tuple[int, bool, float]:
    """The key locations are ranked by: grade (Y over P over N), then whether the location's own
    fault line was read (a ball named by its cage line alone ranks below a location opened by its
    fundamental), then the largest feature ratio (module docstring).

    Parameters
    ----------
    g : LocationGrade
        A location's grade.

    Returns
    -------
    tuple
        ``(grade rank 2/1/0, fault line read, largest feature ratio)``; larger ranks first.

    Examples
    --------
    >>> from bearingmodel.diagnosis import LocationGrade, rank_key
    >>> outer = LocationGrade("outer", "P", 107.5, 5.0, {"BPFO": 5.0})
    >>> ball = LocationGrade("ball", "P", 141.0, 1.2, {"FTF": 20.0})
    >>> print(rank_key(outer) > rank_key(ball))
    True
    """
    return (_GRADE_RANK[g.grade], g.fault_line_read, max(g.features.values(), default=0.0))


def grade(env: Spectrum, freqs, threshold: float = THRESHOLD, slip: float = SLIP) -> dict:
    """Every location's :class:`~bearingmodel.diagnosis.LocationGrade`, and the location found.

    A line is explained once: the best-ranked location (:func:`~bearingmodel.diagnosis.rank_key`)
    is taken first, and its family of lines (its fundamental's 1st-3rd harmonics, each with
    sidebands at up to :data:`~bearingmodel.diagnosis.FAMILY_ORDERS` times f_s and FTF, as load-zone
    and cage modulation make them; for a ball named by its cage line alone, that line's window) is
    taken out of the spectrum before the next is graded. Without it an
    outer-race fault modulated at FTF reads as a ball fault too (BPFO + 3 FTF lies within 2 % of 2 x
    BSF on the 6205). The spectrum is first cut at 4 times the highest fundamental: every window and
    floor lies below it, so this changes nothing.

    Parameters
    ----------
    env : bearingmodel.signal.spectra.Spectrum
        A 1-D envelope spectrum.
    freqs : bearingmodel.model.kinematics.DefectFrequencies
        The characteristic frequencies [Hz] at the shaft speed.
    threshold : float, optional
        The line/median ratio a feature needs [-] (default :data:`~bearingmodel.diagnosis.THRESHOLD`).
    slip : float, optional
        The half-width of each fundamental's window, as a fraction of its kinematic frequency [-]
        (default :data:`~bearingmodel.diagnosis.SLIP`).

    Returns
    -------
    dict
        ``"grades"``: ``{location: LocationGrade}`` for every location, in the order of
        :data:`bearingmodel.model.defects.LOCATIONS`; ``"found"``: the best-graded location, or None
        if every location is N.

    See Also
    --------
    bearingmodel.diagnosis.grade_location : Grades one location.
    bearingmodel.diagnosis.diagnose : Computes the envelope spectrum and grades it.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel import defect_frequencies, load_bearing
    >>> from bearingmodel.diagnosis import grade
    >>> from bearingmodel.signal.spectra import envelope_spectrum
    >>> freqs = defect_frequencies(load_bearing("SKF6205"), 2 * np.pi * 29.95)
    >>> fs, rng = 12000.0, np.random.default_rng(0)
    >>> x = rng.standard_normal(24000)
    >>> x[(np.arange(0, 1.99, 1 / freqs.bpfo) * fs).astype(int)] += 30.0  # impulses at BPFO
    >>> g = grade(envelope_spectrum(x, fs, band=(2000.0, 5000.0)), freqs)
    >>> print(g["found"], {loc: lg.grade for loc, lg in g["grades"].items()})
    outer {'outer': 'Y', 'inner': 'N', 'ball': 'N'}
    """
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
        best = max(gs.values(), key=rank_key)
        if best.grade == "N":
            out.update(gs)
            break
        out[best.location] = best
        remaining.remove(best.location)
        found = found or best.location
        if not best.fault_line_read:  # a ball by its cage line alone
            fm = getattr(freqs, LOCATIONS[best.location].modulation)
            explained |= np.abs(env.freq - fm) <= line_window(fm, env.resolution, slip)
            continue
        f1 = best.fundamental_hz
        for h in (1, 2, 3):
            for j in range(-FAMILY_ORDERS, FAMILY_ORDERS + 1):
                for d in (freqs.shaft, freqs.ftf):
                    explained |= np.abs(env.freq - (h * f1 + j * d)) <= lock
    return {"grades": {loc: out[loc] for loc in LOCATIONS}, "found": found}


def speed_limits(bearing: Bearing, fs: float, duration: float) -> tuple[float, float]:
    """The shaft speeds [Hz] a record of ``duration`` [s] at ``fs`` [Hz] can be diagnosed at.

    The lowest is that of :data:`~bearingmodel.diagnosis.MIN_TURNS` shaft turns in the record (the
    envelope spectrum must resolve f_s and its sidebands); the highest puts the inner race's 3rd
    harmonic with its sideband, ``3 BPFI + f_s``, at a quarter of the sample rate, half the Nyquist
    frequency (the envelope of a band must hold it).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (its kinematic orders).
    fs : float
        The sample rate [Hz].
    duration : float
        The record's duration [s].

    Returns
    -------
    tuple of float
        ``(f_min, f_max)``, the lowest and highest shaft rate [Hz]; none is diagnosable if
        ``f_min >= f_max``.

    Examples
    --------
    >>> from bearingmodel import load_bearing
    >>> from bearingmodel.diagnosis import speed_limits
    >>> lo, hi = speed_limits(load_bearing("SKF6205"), 12000.0, 10.0)
    >>> print(f"{lo:.1f} {hi:.1f}")
    2.0 174.0
    """
    orders = defect_frequencies(bearing, 2 * math.pi).orders()
    return MIN_TURNS / duration, 0.25 * fs / (3.0 * orders["BPFI"] + 1.0)


def estimate_shaft_speed(x, fs: float, lo: float, hi: float, n_harmonics: int = 10) -> float:
    """The shaft rate [Hz] in [``lo``, ``hi``] whose first ``n_harmonics`` harmonics stand highest.

    The score of a rate f is the mean over k of ``log(line/median)`` at ``k f`` in the signal's
    amplitude spectrum (Hann window, read between bins by linear interpolation), on a grid a tenth
    of a bin fine, the best refined to a hundredth. A comb scores its harmonics on lines; half the
    rate scores half of its on the floor, so the true rate wins over its subharmonics (a multiple of
    the rate scores as high only where the odd harmonics are missing).

    Parameters
    ----------
    x : array_like
        The signal, 1-D (units of the signal).
    fs : float
        The sample rate [Hz].
    lo, hi : float
        The range searched [Hz].
    n_harmonics : int, optional
        The number of harmonics scored (default 10).

    Returns
    -------
    float
        The estimated shaft rate [Hz].

    Raises
    ------
    ValueError
        If ``fs`` is not positive.

    See Also
    --------
    bearingmodel.diagnosis.diagnose : Estimates the speed this way when it is not given.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.diagnosis import estimate_shaft_speed
    >>> fs = 12000.0
    >>> t = np.arange(24000) / fs
    >>> rng = np.random.default_rng(0)
    >>> x = sum(0.1 * np.sin(2 * np.pi * k * 29.95 * t) for k in range(1, 11))
    >>> x = x + 0.2 * rng.standard_normal(t.size)
    >>> print(f"{estimate_shaft_speed(x, fs, 28.0, 32.0):.2f}")
    29.94
    """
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
    """What :func:`~bearingmodel.diagnosis.diagnose` finds.

    Parameters
    ----------
    found : str or None
        The location found (``"outer"``, ``"inner"``, ``"ball"``), or None: nothing.
    grades : dict
        ``{location: LocationGrade}`` for every location (:func:`~bearingmodel.diagnosis.grade`).
    shaft_hz : float
        The shaft rate used [Hz].
    speed_estimated : bool
        Whether ``shaft_hz`` was estimated from the signal (:func:`~bearingmodel.diagnosis.estimate_shaft_speed`).
    band_hz : tuple of float
        The band demodulated ``(f_lo, f_hi)`` [Hz] (method 4: the carriers averaged).
    method : int
        The method, 1 to 4.
    kurtogram : dict or None
        Method 3: the kurtogram's best band with the kurtogram itself (:func:`~bearingmodel.diagnosis.envelope_method`);
        None for the others.
    envelope : bearingmodel.signal.spectra.Spectrum
        The envelope spectrum read (method 4: the improved envelope spectrum, dimensionless).
    carrier_band : dict or None, optional
        Method 4: the carrier band kept and how it was chosen (the ``selection`` of
        :func:`~bearingmodel.diagnosis.coherence_envelope`); None for the others.

    See Also
    --------
    bearingmodel.diagnosis.diagnose : Makes one.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel import load_bearing
    >>> from bearingmodel.diagnosis import diagnose
    >>> fs, rng = 12000.0, np.random.default_rng(0)
    >>> report = diagnose(rng.standard_normal(24000), fs, load_bearing("SKF6205"), 2 * np.pi * 29.95)
    >>> print(report.found, report.grade_of("outer"), f"{report.shaft_hz:.2f}", report.speed_estimated)
    None N 29.95 False
    """

    found: str | None
    grades: dict
    shaft_hz: float
    speed_estimated: bool
    band_hz: tuple
    method: int
    kurtogram: dict | None
    envelope: Spectrum
    carrier_band: dict | None = None

    def grade_of(self, location: str) -> str:
        """The grade, ``"Y"``, ``"P"`` or ``"N"``, of ``location`` (``"outer"``, ``"inner"``, ``"ball"``).

        Parameters
        ----------
        location : str
            A key of :data:`bearingmodel.model.defects.LOCATIONS`.

        Returns
        -------
        str
            The location's grade.
        """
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

    The envelope spectrum of ``signal`` by benchmark ``method``
    (:func:`~bearingmodel.diagnosis.envelope_method`; method 4, the improved envelope spectrum of
    :func:`~bearingmodel.diagnosis.coherence_envelope`) is graded by the written rule
    (:func:`~bearingmodel.diagnosis.grade`, module docstring) at the characteristic frequencies of
    the shaft speed. The speed is given, or estimated from the signal's shaft harmonics
    (:func:`~bearingmodel.diagnosis.estimate_shaft_speed`) within ``speed_range``, which must then
    be given: over a wide range the comb of a fault's own lines (BPFO and its harmonics) or a
    multiple of the shaft rate can score as high as the shaft's, so the estimate refines a nominal
    speed (a record's label +- a few per cent), it does not find one from nothing. Method 3's
    kurtogram band must be at least :data:`~bearingmodel.diagnosis.MIN_BAND_ORDERS` times the
    highest fault frequency wide.

    Parameters
    ----------
    signal : array_like
        The acceleration, 1-D (e.g. [m/s^2] or [g]: the grading reads ratios).
    fs : float
        The sample rate [Hz].
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (``bearingmodel.load_bearing``).
    shaft_speed : float, optional
        The shaft speed [rad/s] if known; None estimates it within ``speed_range``.
    method : int, optional
        The method, 1 to 4 (module docstring; default 1).
    band : tuple of float, optional
        Method 1's fixed band ``(f_lo, f_hi)`` [Hz] (default: fs/6 to fs/2.2, CWRU's 2-5.5 kHz at
        12 kHz).
    speed_range : tuple of float, optional
        ``(lo, hi)`` [rad/s], the range the speed is estimated within when ``shaft_speed`` is None
        (for example the nominal speed +- 5 %).
    threshold : float, optional
        The line/median ratio a feature needs [-] (default :data:`~bearingmodel.diagnosis.THRESHOLD`).

    Returns
    -------
    Report
        The location found, every location's grade, the speed, band and method used, and the
        envelope spectrum read.

    Raises
    ------
    ValueError
        Each by name: a ``bearing`` that is not a :class:`~bearingmodel.model.bearing.Bearing`, a
        signal that is not 1-D, has NaN or infinite samples or is shorter than
        :data:`~bearingmodel.diagnosis.MIN_TURNS` shaft turns, a ``band`` above the Nyquist
        frequency, a speed (or ``speed_range``) outside the diagnosable range
        (:func:`~bearingmodel.diagnosis.speed_limits`), or neither ``shaft_speed`` nor
        ``speed_range``.

    See Also
    --------
    bearingmodel.diagnosis.envelope_method : Methods 1-3.
    bearingmodel.diagnosis.coherence_envelope : Method 4.
    bearingmodel.diagnosis.grade : The grading rule.

    References
    ----------
    .. [1] W. A. Smith, R. B. Randall, "Rolling element bearing diagnostics using the Case Western
       Reserve University data: a benchmark study", Mechanical Systems and Signal Processing 64-65
       (2015) 100-131.

    Examples
    --------
    Two seconds of a synthetic outer-race fault at 1797 rpm, CWRU's 0 hp speed: an impact at every
    BPFO period rings a 3 kHz resonance, under noise and the shaft's harmonics.

    >>> import numpy as np
    >>> from bearingmodel import defect_frequencies, load_bearing
    >>> from bearingmodel.diagnosis import diagnose
    >>> bearing, fs, f_s = load_bearing("SKF6205"), 12000.0, 29.95
    >>> bpfo = defect_frequencies(bearing, 2 * np.pi * f_s).bpfo
    >>> t = np.arange(24000) / fs
    >>> rng = np.random.default_rng(0)
    >>> x = 0.2 * rng.standard_normal(t.size) + sum(0.1 * np.sin(2 * np.pi * k * f_s * t) for k in range(1, 11))
    >>> n = np.arange(60)
    >>> ring = np.exp(-0.05 * n) * np.sin(2 * np.pi * 3000 * n / fs)
    >>> for k in (np.arange(0, 1.99, 1 / bpfo) * fs).astype(int):
    ...     x[k : k + 60] += ring
    >>> report = diagnose(x, fs, bearing, 2 * np.pi * f_s)
    >>> print(report.found, {loc: g.grade for loc, g in report.grades.items()})
    outer {'outer': 'Y', 'inner': 'N', 'ball': 'N'}
    >>> print(sorted(report.grades["outer"].features))
    ['2xBPFO', '3xBPFO', 'BPFO']

    The speed estimated within +- 3 % of the nominal one:

    >>> w = 2 * np.pi * f_s
    >>> report = diagnose(x, fs, bearing, speed_range=(0.97 * w, 1.03 * w), method=3)
    >>> print(report.found, f"{report.shaft_hz:.2f}", report.speed_estimated)
    outer 29.95 True
    """
    if not isinstance(bearing, Bearing):
        raise ValueError(f"bearing must be a Bearing (bearingmodel.load_bearing); got {type(bearing).__name__}")
    fs = check_positive("fs", fs, " Hz")
    method = check_int("method", method, lo=1, hi=len(METHODS))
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
    if method == 4:
        env, used, selection = coherence_envelope(x, fs, freqs, threshold=threshold)
        kg, g = None, selection["grading"]  # (graded there already)
    else:
        env, used, kg = envelope_method(x, fs, method, band=band, min_bandwidth=narrowest_band(freqs))
        selection = None
        g = grade(env, freqs, threshold=threshold)
    return Report(g["found"], g["grades"], f_s, estimated, used, method, kg, env, selection)
