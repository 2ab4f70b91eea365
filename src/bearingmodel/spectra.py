"""Spectra of simulated and measured signals.

Amplitude spectrum (one-sided, windowed): A_k = 2 |X_k| / sum(w) for 0 < k < N/2 (|X_0|/sum(w) at
DC), X the DFT of the windowed signal w x. Dividing by the window's coherent gain sum(w) makes a
sine of amplitude A that falls on a bin read A, whatever the window. Between bins the Hann window
reads up to 15 % low (scalloping); the flat-top window reads within 0.1 % everywhere and is the one
to use when an amplitude is measured (``amplitude_at``).

Envelope spectrum: band-pass (Butterworth, zero phase), the modulus of the analytic signal
(Hilbert transform), its mean removed, then the amplitude spectrum as above.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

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


def amplitude_spectrum(x, fs: float, window: str = "hann", detrend: bool = True) -> Spectrum:
    """One-sided amplitude spectrum of ``x`` (last axis is time) sampled at ``fs`` [Hz].

    ``detrend`` removes the mean first (the static deflection would otherwise leak into the lowest
    bins through the window).
    """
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
    fs = check_positive("fs", fs, " Hz")
    lo = check_positive("band[0]", band[0], " Hz")
    hi = check_real("band[1]", band[1], lo=lo, hi=fs / 2, lo_open=True, hi_open=True, unit=" Hz")
    sos = signal.butter(check_int("order", order, lo=1, hi=12), [lo, hi], btype="bandpass", fs=fs, output="sos")
    xf = signal.sosfiltfilt(sos, np.asarray(x, float), axis=-1)
    return np.abs(signal.hilbert(xf, axis=-1))


def envelope_spectrum(x, fs: float, band: tuple[float, float], window: str = "hann", order: int = 4) -> Spectrum:
    """Amplitude spectrum of the band-passed Hilbert envelope (mean removed)."""
    return amplitude_spectrum(envelope(x, fs, band, order), fs, window=window, detrend=True)
