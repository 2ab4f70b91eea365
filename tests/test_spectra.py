"""Spectra read back signals of known amplitude."""

import numpy as np
import pytest

from bearingmodel import amplitude_spectrum, envelope_spectrum

FS = 20000.0
N = 20000  # 1 s: bins at whole hertz


def test_sine_on_a_bin_reads_its_amplitude():
    t = np.arange(N) / FS
    x = 0.37 + 2.5 * np.sin(2 * np.pi * 143.0 * t + 0.3)
    for window in ("hann", "flattop", "boxcar"):
        a, f = amplitude_spectrum(x, FS, window=window).amplitude_at(143.0)
        assert f == 143.0
        assert a == pytest.approx(2.5, rel=0.005)  # the 0.5 % of the issue; exact to ~1e-12 here


def test_sine_between_bins_flattop_and_hann_scalloping():
    t = np.arange(N) / FS
    x = 2.5 * np.sin(2 * np.pi * 143.5 * t)
    a_flat, _ = amplitude_spectrum(x, FS, window="flattop").amplitude_at(143.5)
    assert a_flat == pytest.approx(2.5, rel=0.005)  # flat-top: < 0.1 % scallop loss
    a_hann, _ = amplitude_spectrum(x, FS, window="hann").amplitude_at(143.5)
    # Hann at half a bin reads 8/(3 pi) ... exactly |W(1/2)|/W(0) = 0.8488 (1.42 dB scallop loss)
    assert a_hann / 2.5 == pytest.approx(0.8488, abs=2e-3)


def test_envelope_spectrum_reads_the_modulation_depth():
    t = np.arange(N) / FS
    m, fm, fc = 0.4, 107.0, 3000.0
    x = (1 + m * np.cos(2 * np.pi * fm * t)) * np.cos(2 * np.pi * fc * t)
    spec = envelope_spectrum(x, FS, band=(2000.0, 4000.0))
    a, f = spec.amplitude_at(fm)
    assert f == fm
    assert a == pytest.approx(m, rel=0.01)  # envelope = 1 + m cos: its line at fm has amplitude m


def test_batched_spectra_and_harmonics():
    t = np.arange(N) / FS
    x = np.stack([np.sin(2 * np.pi * 100 * t), 3 * np.sin(2 * np.pi * 200 * t)])
    h = amplitude_spectrum(x, FS).harmonics(100.0, n=2)
    assert h == pytest.approx(np.array([[1, 0], [0, 3]]), abs=1e-9)
