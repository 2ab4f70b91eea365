"""The fast spectral coherence (bearingmodel.signal.cyclostationary) against closed forms and a slow,
direct estimator.

Closed forms: white noise ``n`` modulated as ``(1 + m cos 2 pi a0 t) n`` has ``|gamma| = m / (1 +
m^2/2)`` at ``alpha = a0`` and ``(m^2/4) / (1 + m^2/2)`` at ``2 a0``, at every carrier (its squared
modulation's Fourier coefficients over its mean); impulses of random sign every P samples in white
noise have ``|gamma| = s / (s + sigma^2)`` at every multiple of fs/P (``s = 1/P``, the impulses'
spectrum per sample, flat). The direct estimator is the averaged cyclic periodogram (Antoni 2007,
JSV 304): the signal shifted by -alpha in frequency against itself, frame by frame
(scipy.signal.stft with the same window and hop), their cross-spectrum averaged and divided by the
two spectra.
"""

import numpy as np
import pytest
from scipy import signal

from bearingmodel.signal.cyclostationary import spectral_coherence, window_cyclic_response

FS = 1000.0
#: 10000 frames of 64 samples, hop 16: cyclic bins 62.5 / 10000 Hz apart, so that 25 Hz and its
#: multiples fall on bins (between two bins, a line loses up to 15 % under the frames' taper)
N_GRID = 16 * 9999 + 64


def am_noise(m, a0, n, seed=0):
    t = np.arange(n) / FS
    return (1.0 + m * np.cos(2 * np.pi * a0 * t)) * np.random.default_rng(seed).standard_normal(n)


def direct_coherence(x, alpha, carriers, nperseg):
    """|gamma(alpha, f)| at ``carriers`` by the averaged cyclic periodogram (module docstring): the
    signal shifted by -alpha in frequency beside the signal itself, so that the bin ``f - alpha/2``
    pairs ``X(f + alpha/2)`` with ``X(f - alpha/2)``; their frames by scipy.signal.stft (the
    estimator's Hann window and hop), averaged with the same Hann taper over the frames. Carriers
    must lie alpha/2 from a bin."""
    x = x - x.mean()  # as the fast estimator does
    t = np.arange(x.size) / FS
    u = x * np.exp(-2j * np.pi * alpha * t)  # U(f) = X(f + alpha): at f = carrier - alpha/2, X(carrier + alpha/2)
    v = x.astype(complex)  # V(f) = X(f): X(carrier - alpha/2)
    kw = dict(
        fs=FS,
        window=np.hanning(nperseg + 2)[1:-1],
        nperseg=nperseg,
        noverlap=nperseg - nperseg // 4,
        detrend=False,
        return_onesided=False,
        boundary=None,
        padded=False,
    )
    f, _, su = signal.stft(u, **kw)
    _, _, sv = signal.stft(v, **kw)
    taper = np.hanning(su.shape[1] + 2)[1:-1]
    s_uv = (su * np.conj(sv)) @ taper
    gamma = np.abs(s_uv) / np.sqrt((np.abs(su) ** 2 @ taper) * (np.abs(sv) ** 2 @ taper))
    return np.interp(np.asarray(carriers) - alpha / 2, np.fft.fftshift(f), np.fft.fftshift(gamma))


def test_amplitude_modulated_noise_has_the_closed_form_coherence_at_its_modulation_and_its_double():
    m, a0 = 0.8, 25.0
    sc = spectral_coherence(am_noise(m, a0, N_GRID), FS, alpha_max=60.0, nperseg=64)
    ies = sc.improved_envelope(band=(100.0, 400.0))
    # the mean of |gamma| over ~20 carriers of K = 10000 frames: each estimate's scatter is about
    # 1.5/sqrt(K) ~ 0.015 (the taper's and the overlap's loss of averages), the mean's less; 0.02 is
    # 3 % of the first line and 16 % of the second
    j1 = int(np.argmin(np.abs(sc.alpha - a0)))
    j2 = int(np.argmin(np.abs(sc.alpha - 2 * a0)))
    assert ies.amplitude[j1] == pytest.approx(m / (1 + m**2 / 2), abs=0.02)
    assert ies.amplitude[j2] == pytest.approx(m**2 / 4 / (1 + m**2 / 2), abs=0.02)
    assert sc.alpha[j1] == pytest.approx(a0, abs=1e-9) and sc.alpha[j2] == pytest.approx(2 * a0, abs=1e-9)
    # elsewhere only the estimator's bias on noise, of order 1/sqrt(K) (K frames; their overlap
    # and taper make fewer independent averages): its largest a twelfth of the line
    off = (np.abs(sc.alpha - a0) > 1) & (np.abs(sc.alpha - 2 * a0) > 1) & (sc.alpha > 1)
    assert np.median(ies.amplitude[off]) < 2 / np.sqrt(sc.frames) and np.max(ies.amplitude[off]) < 0.05


def test_random_impulses_in_noise_have_their_share_of_the_spectrum_at_every_multiple_of_their_rate():
    period, n = 40, N_GRID  # 25 Hz at 1 kHz, and its multiples well beyond one STFT bin (15.6 Hz)
    rng = np.random.default_rng(1)
    for noise_var in (1.0 / period, 3.0 / period):  # share 1/2, then 1/4
        x = np.sqrt(noise_var) * rng.standard_normal(n)
        hits = np.arange(0, n, period)
        x[hits] += rng.choice([-1.0, 1.0], hits.size)
        sc = spectral_coherence(x, FS, alpha_max=110.0, nperseg=64)
        ies = sc.improved_envelope()
        expected = (1.0 / period) / (1.0 / period + noise_var)
        for k in (1, 2, 3, 4):
            j = int(np.argmin(np.abs(sc.alpha - k * FS / period)))
            # the shift p of 25 k Hz is 1.6 k bins: every cyclic frequency read off a product of
            # bins up to 7 apart, each corrected by the window's cyclic response
            assert ies.amplitude[j] == pytest.approx(expected, abs=0.02), (k, noise_var)


def test_a_line_between_cyclic_bins_loses_at_most_the_tapers_scalloping():
    """AM noise modulated half a cyclic bin off the grid: the frames' Hann taper loses at most
    15 % of a line between bins (its scalloping loss, 1.42 dB), so that the largest of the two
    bins about it reads 0.85 to 1 times the closed form (0.02 for the estimate's scatter)."""
    m = 0.8
    grid = spectral_coherence(np.zeros(N_GRID) + np.arange(N_GRID) % 2, FS, alpha_max=60.0, nperseg=64).alpha
    a0 = 25.0 + 0.5 * grid[1]  # midway between two cyclic bins
    ies = spectral_coherence(am_noise(m, a0, N_GRID), FS, alpha_max=60.0, nperseg=64).improved_envelope((100.0, 400.0))
    peak = ies.amplitude_at(a0, tolerance=grid[1])[0]
    closed = m / (1 + m**2 / 2)
    assert 0.85 * closed - 0.02 <= peak <= closed + 0.02, (peak, closed)
    assert peak < 0.95 * closed  # the loss is there: the line is not read as if on a bin


def test_a_modulation_confined_to_one_band_of_carriers_is_found_there_and_not_elsewhere():
    """Noise band-limited to 200-300 Hz and modulated at 25 Hz, in white noise of 0.3 its RMS:
    the IES of 200-300 Hz reads the modulation, one of 350-450 Hz only the floor, and the
    carriers where the coherence at 25 Hz is high lie in the modulated band (carriers() places
    each cell at the centre of its pair of bins)."""
    rng = np.random.default_rng(6)
    t = np.arange(N_GRID) / FS
    b, a = signal.butter(6, (200.0, 300.0), btype="bandpass", fs=FS)
    narrow = signal.filtfilt(b, a, rng.standard_normal(t.size))
    x = (1.0 + 0.8 * np.cos(2 * np.pi * 25.0 * t)) * narrow + 0.3 * np.std(narrow) * rng.standard_normal(t.size)
    sc = spectral_coherence(x, FS, alpha_max=60.0, nperseg=64)
    j = int(np.argmin(np.abs(sc.alpha - 25.0)))
    inside = sc.improved_envelope((200.0, 300.0)).amplitude[j]
    outside = sc.improved_envelope((350.0, 450.0)).amplitude[j]
    assert inside > 0.3 and outside < 0.05, (inside, outside)
    carriers = sc.carriers()[j]
    high = carriers[np.nan_to_num(sc.coherence[j]) > 0.3]
    assert high.size and high.min() >= 180.0 and high.max() <= 320.0, high  # within a bin (15.6 Hz) or so of the band


def test_band_means_are_the_plain_means_over_each_bands_carriers():
    """band_means' cumulative sums against the plain mean of |gamma| over the cells whose carrier
    ((k - p/2) df, carriers()) lies in the band, NaN cells left out, for bands of one to all bins,
    one off the bin grid and one within alpha/2 of fs/2, where the high cyclic frequencies have no
    pair (NaN). A band's sum is a difference of two running sums along its row, whose rounding
    grows with the row's total (1.2e-13 of the mean measured on bands of one carrier): within 1e-12."""
    sc = spectral_coherence(am_noise(0.8, 25.0, N_GRID), FS, alpha_max=60.0, nperseg=64)
    bands = [(0.0, FS / 2), (100.0, 400.0), (101.3, 117.0), (40.0, 56.0), (480.0, 500.0)]
    means = sc.band_means(bands)
    car = sc.carriers()
    for (f1, f2), row in zip(bands, means):
        inside = (car >= f1 - 1e-9) & (car <= f2 + 1e-9) & ~np.isnan(sc.coherence)
        count = inside.sum(axis=1)
        with np.errstate(invalid="ignore"):
            plain = np.where(count > 0, np.where(inside, sc.coherence, 0.0).sum(axis=1) / count, np.nan)
        np.testing.assert_allclose(row, plain, rtol=1e-12, atol=1e-15, equal_nan=True)
    assert np.isnan(means[4]).any() and not np.isnan(means[1]).any()  # no pair at high alpha near fs/2
    for bad in ([(10.0, 20.0), (300.0, 200.0)], [(-1.0, 100.0)], [(100.0, 600.0)], [(100.0, 100.0)], [(np.nan, 9.0)]):
        with pytest.raises(
            ValueError, match=rf"bands\[{len(bad) - 1}\] = .* out of range: each band needs 0 <= f1 < f2 <= 500 Hz"
        ):
            sc.band_means(bad)
    for bad in ([100.0, 200.0], [(1.0, 2.0, 3.0)]):
        with pytest.raises(ValueError, match=r"bands must have shape \(n, 2\)"):
            sc.band_means(bad)
    with pytest.raises(ValueError, match="bands must be rows"):
        sc.band_means([("a", "b")])


def test_the_fast_estimator_is_the_direct_one_on_short_signals():
    """On the bins' own spacings (alpha = p df) the two estimators are the same sums and agree to
    rounding; between them the fast one's window correction approximates the direct one's exact
    shift, and on white carriers they agree within the estimators' own scatter."""
    nperseg = 32
    x = am_noise(0.8, 93.75, 8192, seed=4)  # 93.75 Hz = 3 df: a modulation on a bin spacing
    sc = spectral_coherence(x, FS, alpha_max=150.0, nperseg=nperseg)
    df = FS / nperseg
    k = np.arange(sc.coherence.shape[1])
    for p in (0, 1, 3):
        j = int(np.argmin(np.abs(sc.alpha - p * df)))
        assert sc.alpha[j] == pytest.approx(p * df, abs=1e-9)
        carriers = (k[p:] - p / 2) * df
        fast = sc.coherence[j, p:]
        direct = direct_coherence(x, p * df, carriers, nperseg)
        inner = (carriers > df) & (carriers < FS / 2 - df)  # the real signal's mirror bins aside
        np.testing.assert_allclose(fast[inner], direct[inner], rtol=1e-9)
    # between bins: alpha = 93.75 + 7.3 Hz, under half a bin from 3 df
    j = int(np.argmin(np.abs(sc.alpha - 101.05)))
    carriers = (k[3:] - 1.5) * df
    direct = direct_coherence(x, sc.alpha[j], carriers, nperseg)
    inner = (carriers > df) & (carriers < FS / 2 - df)
    # both are |gamma| of noise there (no modulation at 101 Hz): estimates of the same bias, whose
    # carrier-by-carrier values differ by the fast one's approximation (a shift by whole bins and a
    # correction for the rest); their means over 13 carriers agree within a tenth
    fast = sc.coherence[j, 3:][inner]
    assert np.mean(fast) == pytest.approx(np.mean(direct[inner]), rel=0.1)
    assert np.corrcoef(fast, direct[inner])[0, 1] > 0.8  # the same noise read twice, not two draws


def test_the_window_correction_is_one_on_a_bin_and_falls_across_it():
    w = np.hanning(66)[1:-1]
    r = np.abs(window_cyclic_response(w, np.array([0.0, FS / 64 / 2, FS / 64]), FS))
    assert r[0] == pytest.approx(1.0)
    # Hann^2 has Fourier coefficients 3/8, 1/4 (one bin), 1/16 (two bins) over its mean 3/8:
    # at one bin 2/3 of its value at zero, in the continuous limit of a long window
    assert r[2] == pytest.approx(2.0 / 3.0, abs=0.02)
    assert r[0] > r[1] > r[2]
    # half a bin: the same coefficients times sinc(u - k) at u = 1/2, (3/8 s(1/2) + 1/4 (s(-1/2) +
    # s(3/2)) + 1/16 (s(-3/2) + s(5/2))) / (3/8) = 0.905; the module docstring's bound on a line
    # read between bins, 1/|R_w(df/2)| = 1.11, rests on it
    u = np.array([0.5, -0.5, 1.5, -1.5, 2.5])
    sinc = np.sinc(u)
    half = (3 / 8 * sinc[0] + 1 / 4 * (sinc[1] + sinc[2]) + 1 / 16 * (sinc[3] + sinc[4])) / (3 / 8)
    assert r[1] == pytest.approx(half, abs=0.01) and 1.0 / r[1] == pytest.approx(1.11, abs=0.01)
    # what the frames' rate (4 bins) folds onto the half bin read comes from 3.5 bins and beyond,
    # past the main lobe: below 0.004 there (the module docstring's aliasing argument)
    far = np.abs(window_cyclic_response(w, np.linspace(3.5, 12.0, 400) * FS / 64, FS))
    assert far.max() < 0.004


def test_the_coherence_of_white_noise_has_the_floor_the_module_docstring_states():
    """|gamma| of white noise, 10 s at 12 kHz with nperseg 128 (as method 4 reads CWRU's records):
    its mean is 1.5 / sqrt(K) for K frames, 0.025 (within 5 %: the mean of ~400,000 cells), and
    averaging over carriers leaves it there, the floor of the IES."""
    x = np.random.default_rng(11).standard_normal(120000)
    sc = spectral_coherence(x, 12000.0, alpha_max=650.0, nperseg=128)
    cells = sc.coherence[sc.alpha > 5.0]
    floor = float(np.nanmean(cells))
    assert floor == pytest.approx(1.5 / np.sqrt(sc.frames), rel=0.05) and floor == pytest.approx(0.025, abs=0.0015)
    ies = sc.improved_envelope().amplitude[sc.alpha > 5.0]
    assert np.mean(ies) == pytest.approx(floor, rel=0.02)


def test_bad_input_is_refused_by_name():
    x = np.random.default_rng(0).standard_normal(4000)
    with pytest.raises(ValueError, match="nperseg"):
        spectral_coherence(x, FS, 100.0, nperseg=30)  # not a multiple of 4
    with pytest.raises(ValueError, match="nperseg"):
        spectral_coherence(x, FS, 100.0, nperseg=4096)  # longer than a quarter of the signal
    with pytest.raises(ValueError, match="alpha_max"):
        spectral_coherence(x, FS, 600.0)  # above fs/2
    with pytest.raises(ValueError, match="constant"):
        spectral_coherence(np.ones(4000), FS, 100.0)
    with pytest.raises(ValueError, match="empty"):
        spectral_coherence(np.array([]), FS, 100.0)
    with pytest.raises(ValueError, match="real"):
        spectral_coherence(x + 1j, FS, 100.0)
    with pytest.raises(ValueError, match="band"):
        spectral_coherence(x, FS, 100.0, nperseg=64).improved_envelope(band=(100.0, 600.0))
