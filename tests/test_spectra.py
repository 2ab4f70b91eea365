"""Spectra read back signals of known amplitude."""

import numpy as np
import pytest

from bearingmodel import amplitude_spectrum, envelope_spectrum, find_line, sidebands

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
    # Hann at half a bin reads 8/(3 pi) ... exactly |W(1/2)|/W(0) = 0.8488 (1.42 dB scallop loss), to
    # half a unit of its last digit (0.848826 seen)
    assert a_hann / 2.5 == pytest.approx(0.8488, abs=5e-5)


def test_envelope_spectrum_reads_the_modulation_depth():
    t = np.arange(N) / FS
    m, fm, fc = 0.4, 107.0, 3000.0
    x = (1 + m * np.cos(2 * np.pi * fm * t)) * np.cos(2 * np.pi * fc * t)
    spec = envelope_spectrum(x, FS, band=(2000.0, 4000.0))
    a, f = spec.amplitude_at(fm)
    assert f == fm
    # envelope = 1 + m cos: its line at fm has amplitude m; the band-pass's gain at fc +- fm and the
    # filter's end effects over 1 s leave 2.3e-6 (seen): 1e-4
    assert a == pytest.approx(m, rel=1e-4)


def test_batched_spectra_and_harmonics():
    t = np.arange(N) / FS
    x = np.stack([np.sin(2 * np.pi * 100 * t), 3 * np.sin(2 * np.pi * 200 * t)])
    h = amplitude_spectrum(x, FS).harmonics(100.0, n=2)
    assert h == pytest.approx(np.array([[1, 0], [0, 3]]), abs=1e-9)  # lines on bins, Hann: rounding only (3e-16 seen)


def test_amplitude_measures_of_a_known_signal(rig):
    """x = mean + A1 sin(2 pi BPFO t) + A3 sin(2 pi 3 BPFO t): RMS sqrt((A1^2 + A3^2)/2), lines A1, 0, A3."""
    from bearingmodel import Case, Result
    from bearingmodel.analysis.measures import amplitude_measures

    fs, bpfo = 10000.0, 143.0
    t = np.arange(20000) / fs
    x = 5e-5 + 2e-6 * np.sin(2 * np.pi * bpfo * t) + 1e-6 * np.sin(2 * np.pi * 3 * bpfo * t + 1.0)
    res = Result(t=t, cases=(Case(label="a"),), dt=1 / fs, integrator="semi-implicit", rig=rig, x=x[None, :])
    m = amplitude_measures(res, bpfo).isel(case=0)
    # 286 and 858 whole periods in 2 s, on bins: the RMS and the lines are exact but for rounding,
    # and Hann leaks a line into its two neighbouring bins only, so 2 BPFO reads nothing
    assert float(m.x_rms_m) == pytest.approx(np.sqrt((4e-12 + 1e-12) / 2), rel=1e-12, abs=0)
    assert float(m.x_bpfo_line_m) == pytest.approx(2e-6, rel=1e-12, abs=0)
    assert float(m.x_3bpfo_line_m) == pytest.approx(1e-6, rel=1e-12, abs=0)
    assert float(m.x_2bpfo_line_m) < 1e-12 * 1e-6  # 1e-12 of the smaller line (9e-22 m seen)


def test_find_line_and_sidebands_of_an_amplitude_modulated_pulse_train():
    """Carrier line fc modulated at fm with index m: the spectrum of (1 + m cos 2 pi fm t) cos 2 pi fc t
    has fc at amplitude 1 and fc +- fm at m/2 each (the sum-to-carrier ratio m)."""
    t = np.arange(N) / FS
    m, fm, fc = 0.6, 30.0, 162.0
    x = (1 + m * np.cos(2 * np.pi * fm * t)) * np.cos(2 * np.pi * fc * t)
    x = x + 0.01 * np.random.default_rng(0).standard_normal(N)  # a floor to stand above
    spec = amplitude_spectrum(x, FS, window="flattop")
    line = find_line(spec, 161.0, half_width=5.0)  # expected 1 Hz off: found where it is
    # the noise adds about 2 sigma sqrt(ENBW / N) = 3e-4 to a flat-top bin (ENBW 3.8 bins): 0.2 % is
    # seven of that, and the sidebands' ratio (m / 2 each) twice as much again
    assert line.freq == fc and line.amplitude == pytest.approx(1.0, rel=0.002)
    assert not line.at_edge and line.clear(100.0)
    lo, hi = sidebands(spec, line.freq, fm, half_width=3.0)
    assert (lo.freq, hi.freq) == (fc - fm, fc + fm)
    assert (lo.amplitude + hi.amplitude) / line.amplitude == pytest.approx(m, rel=0.005)
    # a window that holds only the skirt of the carrier finds its edge bin, and says so
    skirt = find_line(spec, fc + 8.0, half_width=5.0)
    assert skirt.at_edge and not skirt.clear(1.0)
    with pytest.raises(ValueError, match="half_width = 0.2 Hz is out of range"):
        find_line(spec, fc, half_width=0.2)
