"""Spectra of simulated and measured signals.

Amplitude spectrum (one-sided, windowed): ``A_k = 2 |X_k| / sum(w)`` for ``0 < k < N/2``
(``|X_0| / sum(w)`` at DC), ``X`` the DFT of the windowed signal ``w x``. Dividing by the window's
coherent gain ``sum(w)`` makes a sine of amplitude A that falls on a bin read A, whatever the
window. Between bins the Hann window reads up to 15 % low (scalloping); the flat-top window reads
within 0.1 % everywhere and is the one to use when an amplitude is measured
(:meth:`~bearingmodel.signal.spectra.Spectrum.amplitude_at`).

Envelope spectrum: band-pass (Butterworth, zero phase), the modulus of the analytic signal
(Hilbert transform), its mean removed, then the amplitude spectrum as above.

Lines in a spectrum (:func:`~bearingmodel.signal.spectra.find_line`,
:func:`~bearingmodel.signal.spectra.sidebands`): the largest bin in a window about the expected
frequency, with its ratio to the spectrum's median level (the "floor") and whether it sits on the
window's edge (then the window holds the skirt of something outside it, not a peak). The same rule
reads simulated and measured spectra (notebooks 11, 12).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import check_choice, check_int, check_positive, check_real

#: The windows :func:`~bearingmodel.signal.spectra.amplitude_spectrum` takes (scipy.signal.get_window names).
WINDOWS = ("hann", "flattop", "boxcar")


@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum: ``freq`` [Hz] and ``amplitude`` (units of the signal).

    Made by :func:`~bearingmodel.signal.spectra.amplitude_spectrum` and
    :func:`~bearingmodel.signal.spectra.envelope_spectrum`; ``amplitude`` has shape ``(...,
    len(freq))`` for a signal of shape ``(..., N)``.

    Parameters
    ----------
    freq : numpy.ndarray
        The bin frequencies, 0 to fs/2 [Hz], evenly spaced.
    amplitude : numpy.ndarray
        The amplitude of each bin, shape ``(..., len(freq))`` (units of the signal).
    window : str
        The window the spectrum was taken with, one of :data:`~bearingmodel.signal.spectra.WINDOWS`.

    See Also
    --------
    bearingmodel.signal.spectra.amplitude_spectrum : Makes one.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import amplitude_spectrum
    >>> t = np.arange(1000) / 1000.0
    >>> spec = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 50 * t), 1000.0, window="flattop")
    >>> print(spec.window, spec.freq.size, f"{spec.resolution:.1f}")
    flattop 501 1.0
    """

    freq: np.ndarray
    amplitude: np.ndarray
    window: str

    @property
    def resolution(self) -> float:
        """The bin spacing [Hz]."""
        return float(self.freq[1] - self.freq[0])

    def amplitude_at(self, frequency: float, tolerance: float | None = None):
        """The largest amplitude within ``frequency`` +- ``tolerance`` [Hz], and where it lies.

        Parameters
        ----------
        frequency : float
            The frequency looked at [Hz].
        tolerance : float, optional
            The half-width of the window searched [Hz] (default: 2 bins); below the resolution, the
            nearest bin.

        Returns
        -------
        amplitude : numpy.ndarray or float
            The peak amplitude, the last axis of ``amplitude`` reduced (units of the signal).
        freq : numpy.ndarray or float
            The frequency of that peak [Hz].

        Raises
        ------
        ValueError
            If ``frequency`` is not positive or the window lies outside the spectrum.

        Examples
        --------
        >>> import numpy as np
        >>> from bearingmodel.signal import amplitude_spectrum
        >>> t = np.arange(1000) / 1000.0
        >>> spec = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 50.4 * t), 1000.0, window="flattop")
        >>> a, f = spec.amplitude_at(50.0)
        >>> print(f"{a:.3f} {f:.1f}")
        3.000 50.0
        """
        f0 = check_positive("frequency", frequency, " Hz")
        tol = 2.0 * self.resolution if tolerance is None else check_positive("tolerance", tolerance, " Hz")
        if f0 + tol < self.freq[0] or f0 - tol > self.freq[-1]:
            raise ValueError(f"frequency = {f0!r} Hz is out of range: allowed [0, {self.freq[-1]:g}] Hz")
        band = np.flatnonzero(np.abs(self.freq - f0) <= tol)
        if band.size == 0:  # tolerance below the resolution: the nearest bin
            band = np.array([int(np.argmin(np.abs(self.freq - f0)))])
        sub = self.amplitude[..., band]
        i = np.argmax(sub, axis=-1)
        return np.take_along_axis(sub, i[..., None], -1)[..., 0], self.freq[band][i]

    def harmonics(self, fundamental: float, n: int = 3, tolerance: float | None = None) -> np.ndarray:
        """The amplitudes at ``k * fundamental``, k = 1..n (:meth:`~bearingmodel.signal.spectra.Spectrum.amplitude_at`).

        Parameters
        ----------
        fundamental : float
            The fundamental frequency [Hz].
        n : int, optional
            The number of harmonics (default 3).
        tolerance : float, optional
            As in :meth:`~bearingmodel.signal.spectra.Spectrum.amplitude_at` [Hz].

        Returns
        -------
        numpy.ndarray
            The amplitudes, shape ``(..., n)`` (units of the signal).

        Examples
        --------
        >>> import numpy as np
        >>> from bearingmodel.signal import amplitude_spectrum
        >>> t = np.arange(1000) / 1000.0
        >>> x = np.sin(2 * np.pi * 50 * t) + 0.5 * np.sin(2 * np.pi * 100 * t)
        >>> print(" ".join(f"{a:.3f}" for a in amplitude_spectrum(x, 1000.0).harmonics(50.0)))
        1.000 0.500 0.000
        """
        n = check_int("n", n, lo=1)
        return np.stack([self.amplitude_at(k * fundamental, tolerance)[0] for k in range(1, n + 1)], axis=-1)


@dataclass(frozen=True)
class Line:
    """A line found in a spectrum (:func:`~bearingmodel.signal.spectra.find_line`).

    Parameters
    ----------
    freq : float
        The frequency of the line's largest bin [Hz].
    amplitude : float
        Its amplitude (units of the spectrum).
    to_floor : float
        Its ratio to the median level of the floor band [-] (inf if that median is 0).
    at_edge : bool
        True if the largest bin of the window is one of its two end bins: the window then holds the
        skirt of something outside it, not a peak.

    See Also
    --------
    bearingmodel.signal.spectra.find_line : Makes one.

    Examples
    --------
    >>> from bearingmodel.signal import Line
    >>> line = Line(freq=107.4, amplitude=0.02, to_floor=35.0, at_edge=False)
    >>> print(line.clear(20.0), line.clear(40.0))
    True False
    """

    freq: float
    amplitude: float
    to_floor: float
    at_edge: bool

    def clear(self, threshold: float) -> bool:
        """Whether the line is a peak inside its window standing ``threshold`` times above the floor.

        Parameters
        ----------
        threshold : float
            The line/floor ratio it needs [-].

        Returns
        -------
        bool
            ``not at_edge and to_floor >= threshold``.
        """
        return (not self.at_edge) and self.to_floor >= threshold


def find_line(
    spec: Spectrum, expected: float, half_width: float, floor_band: tuple[float, float] | None = None
) -> Line:
    """The largest bin of a 1-D spectrum within ``expected`` +- ``half_width`` [Hz].

    The line's floor is the median level of the spectrum over ``floor_band``.

    Parameters
    ----------
    spec : Spectrum
        A 1-D spectrum.
    expected : float
        The frequency expected [Hz].
    half_width : float
        The half-width of the window searched [Hz]; the window must hold at least 3 bins.
    floor_band : tuple of float, optional
        ``(f_lo, f_hi)`` [Hz], where the median level is taken (default 5 Hz to 4 x ``expected``).

    Returns
    -------
    Line
        The line: its frequency, amplitude, ratio to the floor and whether it lies on the window's
        edge.

    Raises
    ------
    ValueError
        If ``spec`` is not 1-D, the window holds fewer than 3 bins, or ``floor_band`` holds no bin.

    See Also
    --------
    bearingmodel.signal.spectra.sidebands : The lines on either side of a carrier.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import amplitude_spectrum, find_line
    >>> rng = np.random.default_rng(0)
    >>> t = np.arange(10000) / 1000.0
    >>> x = np.sin(2 * np.pi * 107.0 * t) + rng.standard_normal(t.size)
    >>> line = find_line(amplitude_spectrum(x, 1000.0), 105.0, 5.0)
    >>> print(f"{line.freq:.1f} {line.to_floor:.0f}", line.at_edge)
    107.0 47 False
    """
    f0 = check_positive("expected", expected, " Hz")
    hw = check_positive("half_width", half_width, " Hz")
    if np.ndim(spec.amplitude) != 1:
        raise ValueError(f"find_line takes one spectrum; got amplitudes of shape {np.shape(spec.amplitude)}")
    lo, hi = floor_band if floor_band is not None else (5.0, 4.0 * f0)
    window = np.flatnonzero(np.abs(spec.freq - f0) <= hw)
    if window.size < 3:
        raise ValueError(
            f"half_width = {hw!r} Hz is out of range: the window must hold at least 3 bins of "
            f"{spec.resolution:.4g} Hz (allowed half_width >= {1.5 * spec.resolution:.4g} Hz) inside [0, {spec.freq[-1]:g}] Hz"
        )
    floor_bins = (spec.freq >= lo) & (spec.freq <= hi)
    if not np.any(floor_bins):
        raise ValueError(f"floor_band = {(lo, hi)!r} Hz holds no bin of the spectrum")
    floor = float(np.median(spec.amplitude[floor_bins]))
    k = window[int(np.argmax(spec.amplitude[window]))]
    amp = float(spec.amplitude[k])
    return Line(float(spec.freq[k]), amp, amp / floor if floor > 0 else math.inf, k in (window[0], window[-1]))


def sidebands(spec: Spectrum, line: float, spacing: float, half_width: float, floor_band=None) -> tuple[Line, Line]:
    """The lines found at ``line - spacing`` and ``line + spacing`` [Hz] (:func:`find_line`).

    Parameters
    ----------
    spec : Spectrum
        A 1-D spectrum.
    line : float
        The carrier's frequency [Hz].
    spacing : float
        The sidebands' distance from the carrier [Hz].
    half_width : float
        The half-width of the window searched about each [Hz].
    floor_band : tuple of float, optional
        ``(f_lo, f_hi)`` [Hz], where the median level is taken (default 5 Hz to 4 x ``line``).

    Returns
    -------
    lower, upper : Line
        The lower and the upper sideband.

    Raises
    ------
    ValueError
        If ``spacing`` is not positive, or as :func:`~bearingmodel.signal.spectra.find_line`.

    Examples
    --------
    A 160 Hz carrier amplitude-modulated at 30 Hz:

    >>> import numpy as np
    >>> from bearingmodel.signal import amplitude_spectrum, sidebands
    >>> t = np.arange(10000) / 1000.0
    >>> x = (1 + 0.5 * np.cos(2 * np.pi * 30 * t)) * np.sin(2 * np.pi * 160 * t)
    >>> lo, hi = sidebands(amplitude_spectrum(x, 1000.0), 160.0, 30.0, 2.0)
    >>> print(f"{lo.freq:.1f} {hi.freq:.1f} {lo.amplitude:.3f} {hi.amplitude:.3f}")
    130.0 190.0 0.250 0.250
    """
    d = check_positive("spacing", spacing, " Hz")
    band = floor_band if floor_band is not None else (5.0, 4.0 * line)
    return find_line(spec, line - d, half_width, band), find_line(spec, line + d, half_width, band)


def fast_length(n: int) -> int:
    """The largest signal length <= ``n`` whose FFT is fast (5-smooth: scipy.fft.prev_fast_len).

    A simulated run of t seconds has ``round(t / dt) + 1`` samples, often a length with a large prime
    factor, whose FFT takes several times longer than that of a 5-smooth length near it. Cutting a
    signal to this length costs at most a few per cent of it, and changes the bin spacing by as much.

    Parameters
    ----------
    n : int
        A signal length, at least 1.

    Returns
    -------
    int
        The largest length ``<= n`` whose real FFT is fast.

    Examples
    --------
    >>> from bearingmodel.signal import fast_length
    >>> print(fast_length(573066))
    562500
    """
    from scipy.fft import prev_fast_len

    return int(prev_fast_len(check_int("n", n, lo=1), real=True))


def amplitude_spectrum(x, fs: float, window: str = "hann", detrend: bool = True) -> Spectrum:
    """One-sided amplitude spectrum of ``x`` (last axis is time) sampled at ``fs`` [Hz].

    ``A_k = 2 |X_k| / sum(w)`` (module docstring): a sine of amplitude A on a bin reads A whatever the
    window; the flat-top window reads within 0.1 % between bins, the Hann window up to 15 % low.

    Parameters
    ----------
    x : array_like
        The signal, time along the last axis, at least 8 samples, finite (units of the signal).
    fs : float
        The sample rate [Hz].
    window : str, optional
        ``"hann"`` (default), ``"flattop"`` or ``"boxcar"`` (:data:`~bearingmodel.signal.spectra.WINDOWS`).
    detrend : bool, optional
        Remove the mean first (default True): the static deflection would otherwise leak into the
        lowest bins through the window.

    Returns
    -------
    Spectrum
        The spectrum, ``amplitude`` of shape ``(..., N // 2 + 1)``.

    Raises
    ------
    ValueError
        If ``fs`` is not positive, ``window`` unknown, the signal shorter than 8 samples or not
        finite.

    See Also
    --------
    bearingmodel.signal.spectra.envelope_spectrum : The spectrum of the envelope.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import amplitude_spectrum
    >>> t = np.arange(1000) / 1000.0
    >>> x = 2.0 * np.sin(2 * np.pi * 50 * t)
    >>> spec = amplitude_spectrum(x, 1000.0)
    >>> print(f"{spec.amplitude.max():.3f} {spec.freq[np.argmax(spec.amplitude)]:.1f}")
    2.000 50.0
    """
    from scipy import (
        signal,
    )  # imported here: scipy.signal is slow to import, and every notebook imports this module

    fs = check_positive("fs", fs, " Hz")
    check_choice("window", window, WINDOWS)
    x = np.asarray(x, float)
    if x.shape[-1] < 8:
        raise ValueError(f"signal length = {x.shape[-1]} samples is too short: allowed >= 8")
    if not np.all(np.isfinite(x)):
        raise ValueError("signal contains NaN or infinite values")
    if detrend:
        x = x - x.mean(axis=-1, keepdims=True)
    n = x.shape[-1]
    w = signal.get_window(window, n, fftbins=True)
    X = np.fft.rfft(x * w, axis=-1)
    amp = np.abs(X) * (2.0 / w.sum())
    amp[..., 0] *= 0.5
    if n % 2 == 0:
        amp[..., -1] *= 0.5
    return Spectrum(freq=np.fft.rfftfreq(n, 1.0 / fs), amplitude=amp, window=window)


def envelope(x, fs: float, band: tuple[float, float], order: int = 4) -> np.ndarray:
    """Hilbert envelope of ``x`` after a zero-phase Butterworth band-pass ``band`` [Hz].

    The band-pass is run forwards and backwards (scipy.signal.sosfiltfilt), so that the envelope is
    not delayed; the envelope is the modulus of the analytic signal (scipy.signal.hilbert).

    Parameters
    ----------
    x : array_like
        The signal, time along the last axis (units of the signal).
    fs : float
        The sample rate [Hz].
    band : tuple of float
        ``(f_lo, f_hi)`` [Hz], ``0 < f_lo < f_hi < fs/2``.
    order : int, optional
        The Butterworth filter's order, 1 to 12 (default 4).

    Returns
    -------
    numpy.ndarray
        The envelope, the shape of ``x`` (units of the signal).

    Raises
    ------
    ValueError
        If ``fs`` is not positive, the band is not inside ``(0, fs/2)`` or ``order`` is out of range.

    See Also
    --------
    bearingmodel.signal.spectra.envelope_spectrum : Its amplitude spectrum.

    Examples
    --------
    A 2 kHz carrier modulated at 100 Hz: the envelope follows the modulation.

    >>> import numpy as np
    >>> from bearingmodel.signal import envelope
    >>> fs = 10000.0
    >>> t = np.arange(10000) / fs
    >>> x = (1 + 0.5 * np.cos(2 * np.pi * 100 * t)) * np.sin(2 * np.pi * 2000 * t)
    >>> e = envelope(x, fs, (1500.0, 2500.0))
    >>> print(f"{e[2000:8000].min():.2f} {e[2000:8000].max():.2f}")
    0.50 1.50
    """
    from scipy import (
        signal,
    )  # imported here: scipy.signal is slow to import, and every notebook imports this module

    fs = check_positive("fs", fs, " Hz")
    lo = check_positive("band[0]", band[0], " Hz")
    hi = check_real("band[1]", band[1], lo=lo, hi=fs / 2, lo_open=True, hi_open=True, unit=" Hz")
    sos = signal.butter(check_int("order", order, lo=1, hi=12), [lo, hi], btype="bandpass", fs=fs, output="sos")
    xf = signal.sosfiltfilt(sos, np.asarray(x, float), axis=-1)
    return np.abs(signal.hilbert(xf, axis=-1))


def envelope_spectrum(x, fs: float, band: tuple[float, float], window: str = "hann", order: int = 4) -> Spectrum:
    """Amplitude spectrum of the band-passed Hilbert envelope (mean removed).

    :func:`~bearingmodel.signal.spectra.envelope`, then
    :func:`~bearingmodel.signal.spectra.amplitude_spectrum` with the mean removed.

    Parameters
    ----------
    x : array_like
        The signal, time along the last axis (units of the signal).
    fs : float
        The sample rate [Hz].
    band : tuple of float
        ``(f_lo, f_hi)`` [Hz] demodulated, ``0 < f_lo < f_hi < fs/2``.
    window : str, optional
        The spectrum's window (default ``"hann"``, :data:`~bearingmodel.signal.spectra.WINDOWS`).
    order : int, optional
        The Butterworth band-pass's order (default 4).

    Returns
    -------
    Spectrum
        The envelope spectrum.

    Raises
    ------
    ValueError
        As :func:`~bearingmodel.signal.spectra.envelope` and :func:`~bearingmodel.signal.spectra.amplitude_spectrum`.

    Examples
    --------
    Noise amplitude-modulated at 107 Hz (as an outer-race fault's impacts modulate a resonance):

    >>> import numpy as np
    >>> from bearingmodel.signal import envelope_spectrum
    >>> fs = 12000.0
    >>> rng = np.random.default_rng(0)
    >>> t = np.arange(24000) / fs
    >>> x = (1 + 0.8 * np.cos(2 * np.pi * 107.0 * t)) * rng.standard_normal(t.size)
    >>> env = envelope_spectrum(x, fs, (2000.0, 5000.0))
    >>> print(f"{env.freq[np.argmax(env.amplitude)]:.1f}")
    107.0
    """
    return amplitude_spectrum(envelope(x, fs, band, order), fs, window=window, detrend=True)


def read_line_and_sidebands(env: Spectrum, expected: float, spacing: float, clear_ratio: float = 20.0) -> dict:
    """A fault line and its first sidebands in the (envelope) spectrum ``env``.

    The largest line within ``expected`` +- ``spacing``/2 [Hz] (a window that cannot reach the
    sidebands); its first sidebands, looked for within +- 0.2 ``spacing`` of that line +- ``spacing``
    (:func:`~bearingmodel.signal.spectra.find_line`, :func:`~bearingmodel.signal.spectra.sidebands`).

    Parameters
    ----------
    env : Spectrum
        A 1-D (envelope) spectrum.
    expected : float
        The line's expected frequency [Hz].
    spacing : float
        The sidebands' expected spacing [Hz].
    clear_ratio : float, optional
        The line/median ratio for the line to be clear [-] (default 20).

    Returns
    -------
    dict
        ``line_hz`` the line found [Hz], its ``line_to_median`` ratio [-], ``clear`` (a peak inside
        its window at least ``clear_ratio`` times the median level), ``lower_hz`` and ``upper_hz``
        the sidebands [Hz], their ``spacing_hz`` = (upper - lower)/2 [Hz] and ``sideband_ratio`` =
        (lower + upper)/line amplitudes [-].

    Raises
    ------
    ValueError
        If ``spacing`` or ``clear_ratio`` is not positive, or as :func:`~bearingmodel.signal.spectra.find_line`.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import amplitude_spectrum, read_line_and_sidebands
    >>> t = np.arange(10000) / 1000.0
    >>> x = (1 + 0.5 * np.cos(2 * np.pi * 30 * t)) * np.sin(2 * np.pi * 160 * t)
    >>> r = read_line_and_sidebands(amplitude_spectrum(x, 1000.0), 162.0, 30.0)
    >>> print(f"{r['line_hz']:.1f} {r['spacing_hz']:.1f} {r['sideband_ratio']:.2f}", r["clear"])
    160.0 30.0 0.50 True
    """
    s = check_positive("spacing", spacing, " Hz")
    line = find_line(env, expected, 0.5 * s)
    lo, hi = sidebands(env, line.freq, s, 0.2 * s)
    return {
        "line_hz": line.freq,
        "line_to_median": line.to_floor,
        "clear": line.clear(check_positive("clear_ratio", clear_ratio)),
        "lower_hz": lo.freq,
        "upper_hz": hi.freq,
        "spacing_hz": 0.5 * (hi.freq - lo.freq),
        "sideband_ratio": (lo.amplitude + hi.amplitude) / line.amplitude,
    }
