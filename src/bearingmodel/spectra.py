"""Spectra of simulated and measured signals.

Amplitude spectrum (one-sided, windowed): A_k = 2 |X_k| / sum(w) for 0 < k < N/2 (|X_0|/sum(w) at
DC), X the DFT of the windowed signal w x. Dividing by the window's coherent gain sum(w) makes a
sine of amplitude A that falls on a bin read A, whatever the window. Between bins the Hann window
reads up to 15 % low (scalloping); the flat-top window reads within 0.1 % everywhere and is the one
to use when an amplitude is measured (``amplitude_at``).

Envelope spectrum: band-pass (Butterworth, zero phase), the modulus of the analytic signal
(Hilbert transform), its mean removed, then the amplitude spectrum as above.

Lines in a spectrum (:func:`find_line`, :func:`sidebands`): the largest bin in a window about the
expected frequency, with its ratio to the spectrum's median level (the "floor") and whether it
sits on the window's edge (then the window holds the skirt of something outside it, not a peak).
The same rule reads simulated and measured spectra (notebooks 11, 12).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real

WINDOWS = ("hann", "flattop", "boxcar")


@dataclass(frozen=True)
class Spectrum:
    """One-sided amplitude spectrum: ``freq`` [Hz] and ``amplitude`` (units of the signal).

    ``amplitude`` has shape (..., len(freq)) for a signal of shape (..., N).
    """

    freq: np.ndarray
    amplitude: np.ndarray
    window: str

    @property
    def resolution(self) -> float:
        return float(self.freq[1] - self.freq[0])

    def amplitude_at(self, frequency: float, tolerance: float | None = None):
        """Largest amplitude within ``frequency`` +- ``tolerance`` [Hz] (default: 2 bins).

        Returns (peak amplitude, frequency of that peak) with the last axis reduced.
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
        """Amplitudes at k * ``fundamental``, k = 1..n: shape (..., n)."""
        n = check_int("n", n, lo=1)
        return np.stack([self.amplitude_at(k * fundamental, tolerance)[0] for k in range(1, n + 1)], axis=-1)


@dataclass(frozen=True)
class Line:
    """A line found in a spectrum: ``freq`` [Hz], ``amplitude`` (units of the spectrum),
    ``to_floor`` its ratio to the median level of the floor band, ``at_edge`` True if the largest bin
    of the window is one of its two end bins."""

    freq: float
    amplitude: float
    to_floor: float
    at_edge: bool

    def clear(self, threshold: float) -> bool:
        """A peak inside its window standing ``threshold`` times above the floor."""
        return (not self.at_edge) and self.to_floor >= threshold


def find_line(
    spec: Spectrum, expected: float, half_width: float, floor_band: tuple[float, float] | None = None
) -> Line:
    """The largest bin of a 1-D spectrum within ``expected`` +- ``half_width`` [Hz].

    ``floor_band`` [Hz]: where the median level is taken (default 5 Hz to 4 x ``expected``).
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
    """The lines found at ``line`` - ``spacing`` and ``line`` + ``spacing`` [Hz] (:func:`find_line`)."""
    d = check_positive("spacing", spacing, " Hz")
    band = floor_band if floor_band is not None else (5.0, 4.0 * line)
    return find_line(spec, line - d, half_width, band), find_line(spec, line + d, half_width, band)


def fast_length(n: int) -> int:
    """The largest signal length <= ``n`` whose FFT is fast (5-smooth: scipy.fft.prev_fast_len).

    A simulated run of t seconds has round(t / dt) + 1 samples, often a length with a large prime
    factor, whose FFT takes several times longer (the envelope of 573066 samples: 0.55 s, of 562500:
    0.08 s). Cutting a signal to this length costs at most a few per cent of it, and changes the
    bin spacing by as much.
    """
    from scipy.fft import prev_fast_len

    return int(prev_fast_len(check_int("n", n, lo=1), real=True))


def amplitude_spectrum(x, fs: float, window: str = "hann", detrend: bool = True) -> Spectrum:
    """One-sided amplitude spectrum of ``x`` (last axis is time) sampled at ``fs`` [Hz].

    ``detrend`` removes the mean first (the static deflection would otherwise leak into the lowest
    bins through the window).
    """
    from scipy import (
        signal,
    )  # imported here: scipy.signal costs 0.35 s at import, and every notebook imports this module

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
    """Hilbert envelope of ``x`` after a zero-phase Butterworth band-pass ``band`` [Hz]."""
    from scipy import (
        signal,
    )  # imported here: scipy.signal costs 0.35 s at import, and every notebook imports this module

    fs = check_positive("fs", fs, " Hz")
    lo = check_positive("band[0]", band[0], " Hz")
    hi = check_real("band[1]", band[1], lo=lo, hi=fs / 2, lo_open=True, hi_open=True, unit=" Hz")
    sos = signal.butter(check_int("order", order, lo=1, hi=12), [lo, hi], btype="bandpass", fs=fs, output="sos")
    xf = signal.sosfiltfilt(sos, np.asarray(x, float), axis=-1)
    return np.abs(signal.hilbert(xf, axis=-1))


def envelope_spectrum(x, fs: float, band: tuple[float, float], window: str = "hann", order: int = 4) -> Spectrum:
    """Amplitude spectrum of the band-passed Hilbert envelope (mean removed)."""
    return amplitude_spectrum(envelope(x, fs, band, order), fs, window=window, detrend=True)


def read_line_and_sidebands(env: Spectrum, expected: float, spacing: float, clear_ratio: float = 20.0) -> dict:
    """A fault line and its first sidebands in the (envelope) spectrum ``env``.

    The largest line within ``expected`` +- ``spacing``/2 [Hz] (a window that cannot reach the
    sidebands); its first sidebands, looked for within +-0.2 ``spacing`` of that line +- ``spacing``.
    Returns the found frequency ``line_hz``, its ``line_to_median`` ratio and ``clear`` (a peak
    inside its window at least ``clear_ratio`` times the median level), ``lower_hz``, ``upper_hz``,
    their ``spacing_hz`` = (upper - lower)/2 and ``sideband_ratio`` = (lower + upper)/line amplitudes.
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
