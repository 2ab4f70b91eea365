"""The fast kurtogram, the benchmark's three methods and the grading rule.

Checked on signals whose answer is known by construction: Gaussian noise (spectral kurtosis 0),
impulses ringing a resonance at a known frequency, fault impulse trains at a bearing's own
frequencies, shaft harmonics at a known rate.
"""

import math

import numpy as np
import pytest

import bearingmodel as bm
from bearingmodel import diagnosis as dg
from bearingmodel.signal.kurtogram import fast_kurtogram
from bearingmodel.signal.spectra import Spectrum

FS = 12000.0
N = 120000  # 10 s, as CWRU's records


def ringing_impulses(rate_hz, f_r=3000.0, zeta=0.03, n=N, fs=FS, jitter=0.01, seed=0, modulation=None):
    """Impulses at ``rate_hz`` (each interval jittered by ``jitter``, as slip does), each ringing a
    resonance f_r, zeta; amplitudes times ``modulation(t)`` if given. Unit RMS."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs
    ring = np.exp(-zeta * 2 * math.pi * f_r * t[:600]) * np.sin(2 * math.pi * f_r * t[:600])
    x = np.zeros(n + 600)
    tk = 0.01
    while tk < n / fs:
        i = int(tk * fs)
        x[i : i + 600] += ring * (1.0 if modulation is None else modulation(tk))
        tk += (1.0 + jitter * rng.standard_normal()) / rate_hz
    x = x[:n]
    return x / x.std()


def test_the_kurtogram_of_gaussian_noise_is_zero_in_every_band_but_the_mirrored_edges():
    """White Gaussian noise: SK 0 in every band that the real signal's mirror frequencies do not
    reach; in the bands at 0 Hz and at fs/2, whose quasi-analytic filter also passes a little of the
    negative frequencies (the transition band of Antoni's prototype), the band's signal is complex
    Gaussian but not circular, and its SK is |E c^2|^2 / (E |c|^2)^2 = |sum h^2|^2 / (sum |h|^2)^2
    for the filter h (0.182 for the first split: openConMo's port of Antoni's code gives the same)."""
    from bearingmodel.signal.kurtogram import _filters

    x = np.random.default_rng(3).standard_normal(N)
    kg = fast_kurtogram(x, FS, nlevel=6)
    (h, _), _ = _filters()
    bias = abs(np.sum(h**2)) ** 2 / np.sum(np.abs(h) ** 2) ** 2
    assert bias == pytest.approx(0.1823, abs=5e-5)  # the closed form of the order-16, 0.4 prototype
    for level, n_bands, sk in zip(kg.levels, kg.bands, kg.sk):
        # a band's signal has about N / n_bands samples; SK's standard error for complex Gaussian
        # samples is 2 / sqrt(n) (delta method: var(|c|^4) = 20, cov = 4), doubled for the overlap
        # of neighbouring filters (their samples are correlated); 6 of those bound the largest of ~300
        se = 2.0 * math.sqrt(2.0) / math.sqrt(N / n_bands)
        if n_bands == 1:
            continue  # level 0, the real signal's own kurtosis: the test below
        interior = sk[1:-1]
        assert np.all(np.abs(interior) < 6 * se), (level, float(np.abs(interior).max()), se)
        if level in (1.0, 1.6):  # the first splits of the real signal: the closed form above
            assert np.all(np.abs(sk[[0, -1]] - bias) < 6 * se), (level, sk[[0, -1]], bias, se)
        else:  # deeper edge bands: between circular (0) and the first split's non-circularity
            assert np.all((sk[[0, -1]] > -6 * se) & (sk[[0, -1]] < bias + 6 * se)), (level, sk[[0, -1]])


def test_level_zero_is_the_kurtosis_of_the_signal_itself():
    """Level 0 is the real signal, as in Antoni's code: its excess kurtosis <x^4>/<x^2>^2 - 3,
    against scipy.stats.kurtosis (Fisher's, biased: the same estimator) to rounding."""
    from scipy.stats import kurtosis

    x = ringing_impulses(107.0) + np.random.default_rng(4).standard_normal(N)
    kg = fast_kurtogram(x, FS, nlevel=6)
    assert kg.levels[0] == 0.0 and kg.bands[0] == 1
    assert kg.sk[0][0] == pytest.approx(kurtosis(x, fisher=True, bias=True), rel=1e-12, abs=0)


def test_a_record_whose_ends_do_not_meet_shows_no_band_at_the_nyquist_frequency():
    """A measured-like record: noise the anti-aliasing filter leaves empty above 0.8 of the Nyquist
    frequency, and a slow drift, so that it ends 4 standard deviations from where it starts. Cutting
    bands out of one FFT of the record made that jump an impulse in every band, and in the empty
    ones the only thing there: SK 4631 at 5250-6000 Hz. The filter bank keeps only the samples
    whose window lies inside the record, so no band sees the ends: the best band is noise."""
    from scipy.signal import butter, sosfiltfilt

    x = sosfiltfilt(butter(8, 0.8 * FS / 2, fs=FS, output="sos"), np.random.default_rng(1).standard_normal(N))
    x = x / x.std() + np.linspace(0.0, 4.0, N)
    kg = fast_kurtogram(x, FS, nlevel=6)
    assert kg.best()["kurtosis"] < 0.5  # the largest SK of noise over ~300 bands (0.12 seen)
    top = [float(sk[-1]) for sk in kg.sk[1:]]  # the band at fs/2 of every level
    assert max(top) < 0.5, top  # noise there too (at most the mirrored edge's 0.18 + its spread)


def test_each_split_is_scipys_polyphase_filter_and_decimation_inside_the_record():
    """The filter bank's split, a strided matrix-vector product, against scipy.signal.upfirdn (an
    independent polyphase filter and decimator), the samples whose window lies inside the node
    kept: the same to rounding, for the real signal and a complex node, halves and thirds."""
    from scipy.signal import upfirdn

    from bearingmodel.signal.kurtogram import _filters, _split

    rng = np.random.default_rng(5)
    for s in (rng.standard_normal(4001), rng.standard_normal(3000) + 1j * rng.standard_normal(3000)):
        for filters in _filters():
            q = len(filters)
            for k, (h, y) in enumerate(zip(filters, _split(s, filters))):
                ref = upfirdn(h, s, down=q)[-(-(h.size - 1) // q) : (s.size - 1) // q + 1]
                if k % 2:
                    ref = ref * np.where(np.arange(ref.size) % 2, -1.0, 1.0)
                np.testing.assert_allclose(y, ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def test_the_tree_has_antonis_levels_and_band_counts():
    from bearingmodel.signal.kurtogram import _levels

    # Antoni 2007, Fig. 3: levels 0, 1, 1.6, 2, 2.6, ... with 1, 2, 3, 4, 6, 8, ... bands
    assert _levels(4) == [(0.0, 1), (1.0, 2), (1.6, 3), (2.0, 4), (2.6, 6), (3.0, 8), (3.6, 12), (4.0, 16)]
    kg = fast_kurtogram(np.random.default_rng(0).standard_normal(N), FS, nlevel=4)
    assert kg.bands == (1, 2, 3, 4, 6, 8, 12, 16) and [s.size for s in kg.sk] == list(kg.bands)
    assert kg.band(kg.levels.index(2.6), 5) == (5000.0, 6000.0)


def test_the_kurtogram_finds_the_band_of_a_resonance_rung_by_impulses_in_noise():
    f_r, zeta = 4200.0, 0.03  # on no band's edge at any level to 6 (a mirrored or shifted band fails)
    noise = np.random.default_rng(5).standard_normal(N)
    x = 0.5 * ringing_impulses(107.0, f_r, zeta) + noise  # impulses 6 dB under the noise
    best = fast_kurtogram(x, FS, nlevel=6).best()
    lo, hi = best["band_hz"]
    assert lo < f_r < hi
    # the right level: no wider than a sixth of the spectrum (which would take in noise the
    # resonance does not ring), no narrower than the resonance's half-power width 2 zeta f_r
    # (which would blur the impulses in time)
    assert 2 * zeta * f_r <= best["bandwidth_hz"] <= FS / 6
    # and it stands out: ten times the standard error of SK for noise in a band that wide (the
    # bound of the noise test above)
    n_band = N * best["bandwidth_hz"] / (FS / 2)
    assert best["kurtosis"] > 10 * 2.0 * math.sqrt(2.0) / math.sqrt(n_band)


def test_the_kurtogram_does_not_change_when_the_signal_is_scaled_or_offset():
    x = ringing_impulses(90.0) + np.random.default_rng(1).standard_normal(N)
    a, b = fast_kurtogram(x, FS), fast_kurtogram(-3.7 * x + 12.0, FS)
    # SK has no scale and its bands no mean: only rounding differs (7.5e-13 relative seen)
    assert all(np.allclose(p, q, rtol=1e-9, atol=1e-12) for p, q in zip(a.sk, b.sk))


def test_cepstral_prewhitening_leaves_a_flat_spectrum_and_linear_prediction_removes_a_line():
    rng = np.random.default_rng(2)
    t = np.arange(N) / FS
    x = 5.0 * np.sin(2 * math.pi * 50.0 * t) + rng.standard_normal(N)
    X, W = np.fft.rfft(x), np.fft.rfft(dg.cepstral_prewhitening(x))
    # W = X / |X| but for the rounding of the irfft / rfft round trip (2e-15 seen), so the phase, which
    # holds the impulses, is kept: W |X| = X to rounding relative to the largest bin (an angle test
    # would be ill-conditioned at the smallest bins, whose phase rounding moves by eps / |X_k|)
    assert np.allclose(np.abs(W[1:]), 1.0, rtol=0, atol=1e-12)
    assert np.allclose(W[1:-1] * np.abs(X[1:-1]), X[1:-1], rtol=0, atol=1e-12 * np.abs(X).max())
    e = dg.linear_prediction_residual(x)
    spec = bm.amplitude_spectrum(x, FS)
    res = bm.amplitude_spectrum(e, FS)
    # the 50 Hz line is predictable from the past: it falls to the noise floor (the residual's median
    # bin is 1.2e-3 of the line; 1.8e-3 seen at 50 Hz), so more than 40 dB, and the noise stays: the
    # residual's std is the unit innovation's plus the predictor's error on noise (1.011 seen)
    assert res.amplitude_at(50.0)[0] < 0.01 * spec.amplitude_at(50.0)[0]
    assert np.std(e) == pytest.approx(1.0, rel=0.03)


def test_the_linear_predictor_is_the_one_of_the_autocorrelation_summed_directly():
    # the autocorrelation comes from an FFT of a padded length; the predictor of the plain sums
    # r_k = sum x_i x_(i+k) / n must give the same residual (to rounding: 1e-9 of its RMS)
    from scipy import linalg, signal

    rng = np.random.default_rng(5)
    x = signal.lfilter([1.0], [1.0, -1.2, 0.6], rng.standard_normal(12007))  # an AR(2) process, prime length
    p = 20
    xc = x - x.mean()
    r = np.array([xc[: xc.size - k] @ xc[k:] for k in range(p + 1)]) / xc.size
    a = linalg.solve_toeplitz(r[:p], r[1 : p + 1])
    direct = signal.lfilter(np.concatenate(([1.0], -a)), [1.0], xc)[p:]
    e = dg.linear_prediction_residual(x, order=p)
    assert np.max(np.abs(e - direct)) < 1e-9 * np.std(direct)  # a wrap-around would be ~p/n = 2e-3 off


@pytest.mark.parametrize("bearing_name", ["SKF6205", "SKF6203"])
@pytest.mark.parametrize("method", [1, 2, 3, 4])
def test_diagnose_finds_each_location_at_a_bearings_own_frequencies(bearing_name, method):
    bearing = bm.load_bearing(bearing_name)
    shaft = 2 * math.pi * 29.5
    f = bm.defect_frequencies(bearing, shaft)
    rng = np.random.default_rng(7)
    cases = {
        "outer": ringing_impulses(f.bpfo),
        # an inner-race fault passes the load zone once a turn: impacts modulated at f_s
        "inner": ringing_impulses(f.bpfi, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.shaft * t)),
        # a ball strikes both races once per spin turn and is loaded once per cage turn
        "ball": ringing_impulses(f.two_bsf, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.ftf * t)),
    }
    for location, x in cases.items():
        x = x + 0.5 * rng.standard_normal(N)
        r = dg.diagnose(x, FS, bearing, shaft, method=method, band=(2000.0, 5500.0))
        assert r.found == location, (location, {k: (g.grade, g.features) for k, g in r.grades.items()})
        assert r.grade_of(location) == "Y"
        assert "FTF" not in r.grades["ball"].features  # the cage line is read only without the fundamental
        if method == 4:  # its grades are those of the band kept, graded once there: the same as grading its IES
            again = dg.grade(r.envelope, f)
            assert again["found"] == r.found and again["grades"] == r.grades


def test_pure_noise_is_rarely_graded_anything_but_not_diagnosable():
    """The threshold is designed for about 1 % false features per diagnosis of noise: 60 diagnoses
    (20 records, methods 1-3) may show a few; 4 would be more than 6 times the design rate."""
    bearing = bm.load_bearing("SKF6205")
    false = {m: 0 for m in dg.METHODS}
    for seed in range(20):
        x = np.random.default_rng(100 + seed).standard_normal(N)
        for method in dg.METHODS:
            r = dg.diagnose(x, FS, bearing, 2 * math.pi * 29.9, method=method, band=(2000.0, 5500.0))
            false[method] += r.found is not None
            assert all(g.grade != "Y" for g in r.grades.values())  # never a Y: that needs two features
    assert sum(false[m] for m in (1, 2, 3)) <= 3
    # method 4 reads 15 bands and keeps the clearest: its IES averages |gamma| over at least eight
    # carriers, whose tail is far lighter than an envelope spectrum's Rayleigh bins, so that the
    # 15 looks do not add up to more alarms than the other methods' one
    assert false[4] <= 1, false


def test_harmonics_without_their_fundamental_are_not_the_location_and_a_modulated_outer_race_is_no_ball_fault():
    bearing = bm.load_bearing("SKF6205")
    shaft = 2 * math.pi * 29.5
    f = bm.defect_frequencies(bearing, shaft)
    noise = 0.5 * np.random.default_rng(3).standard_normal(N)
    # impulses at 2 x BPFO: lines at 2, 4, ... x BPFO and none at BPFO: no outer-race feature (a
    # location is opened only by its fundamental), while the same train at BPFO grades Y
    r = dg.diagnose(ringing_impulses(2 * f.bpfo) + noise, FS, bearing, shaft, band=(2000.0, 5500.0))
    assert r.grade_of("outer") == "N"
    r = dg.diagnose(ringing_impulses(f.bpfo) + noise, FS, bearing, shaft, band=(2000.0, 5500.0))
    assert r.grade_of("outer") == "Y" and {"BPFO", "2xBPFO"} <= set(r.grades["outer"].features)
    # an outer-race fault modulated at the cage rate: BPFO + 3 FTF lies within 2 % of 2 x BSF,
    # BPFO + 2 FTF and + 4 FTF at its FTF sidebands; the lines are the outer race's, explained once
    x = ringing_impulses(f.bpfo, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.ftf * t)) + noise
    r = dg.diagnose(x, FS, bearing, shaft, band=(2000.0, 5500.0))
    assert r.found == "outer" and r.grade_of("ball") != "Y"


def poisson_impulses(rate_hz, modulation=None, f_r=3000.0, zeta=0.03, n=N, fs=FS, seed=0):
    """Impulses at random instants (a Poisson process of mean rate ``rate_hz``: strikes with no
    period, as a ball's defect makes when its spin axis wanders), each ringing f_r, zeta; amplitudes
    times ``modulation(t)`` if given. Unit RMS."""
    rng = np.random.default_rng(seed)
    t = np.arange(600) / fs
    ring = np.exp(-zeta * 2 * math.pi * f_r * t) * np.sin(2 * math.pi * f_r * t)
    x = np.zeros(n + 600)
    for tk in np.sort(rng.uniform(0.0, n / fs, rng.poisson(rate_hz * n / fs))):
        i = int(tk * fs)
        x[i : i + 600] += ring * (1.0 if modulation is None else modulation(tk))
    x = x[:n]
    return x / x.std()


@pytest.mark.parametrize("method", [1, 4])
def test_a_ball_carried_through_the_load_zone_reads_by_its_cage_line_alone_as_partly(method):
    """Strikes without a period at 2 x BSF make no line there; loaded once a cage turn, their
    envelope rises and falls at FTF: the cage line grades the ball P, and without the load zone's
    modulation nothing is found."""
    bearing = bm.load_bearing("SKF6205")
    shaft = 2 * math.pi * 29.5
    f = bm.defect_frequencies(bearing, shaft)
    noise = 0.5 * np.random.default_rng(5).standard_normal(N)
    loaded = poisson_impulses(f.two_bsf, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.ftf * t))
    r = dg.diagnose(loaded + noise, FS, bearing, shaft, method=method, band=(2000.0, 5500.0))
    assert r.found == "ball" and r.grade_of("ball") == "P", {k: (g.grade, g.features) for k, g in r.grades.items()}
    assert set(r.grades["ball"].features) == {"FTF"}
    r = dg.diagnose(poisson_impulses(f.two_bsf) + noise, FS, bearing, shaft, method=method, band=(2000.0, 5500.0))
    assert r.found is None, {k: (g.grade, g.features) for k, g in r.grades.items()}


def test_the_cage_line_is_read_in_its_own_slip_window_and_leaves_the_races_grades_as_they_were(monkeypatch):
    """A line at FTF is the ball's P; the same line 3 % off FTF (outside its 2 % window) is
    nothing. On an outer-race fault modulated at FTF and an inner-race fault, every race grade is
    the same with and without the cage line: it adds nothing to a location read by its fault line."""
    from bearingmodel.model.defects import LOCATIONS

    bearing = bm.load_bearing("SKF6205")
    shaft = 2 * math.pi * 29.5
    f = bm.defect_frequencies(bearing, shaft)
    freq = np.arange(0.0, 800.0, 0.1)
    for at, expected in ((f.ftf, "P"), (1.03 * f.ftf, "N")):
        amp = np.ones_like(freq)
        amp[np.argmin(np.abs(freq - at))] = 30.0
        assert dg.grade(Spectrum(freq, amp, "hann"), f)["grades"]["ball"].grade == expected, at
    noise = 0.5 * np.random.default_rng(3).standard_normal(N)
    signals = [
        ringing_impulses(f.bpfo, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.ftf * t)) + noise,
        ringing_impulses(f.bpfi, modulation=lambda t: 1.0 + 0.8 * math.cos(2 * math.pi * f.shaft * t)) + noise,
    ]
    envs = [bm.envelope_spectrum(x, FS, band=(2000.0, 5500.0)) for x in signals]
    with_cage = [dg.grade(e, f) for e in envs]
    # the cage modulation of the outer race's impacts puts a line at FTF, which the ball reads
    assert with_cage[0]["grades"]["ball"].features.get("FTF", 0.0) >= dg.THRESHOLD
    monkeypatch.setattr(type(LOCATIONS["ball"]), "modulation_line", False)
    without = [dg.grade(e, f) for e in envs]
    for a, b in zip(with_cage, without):
        assert a["found"] == b["found"] and a["grades"]["outer"] == b["grades"]["outer"]
        assert a["grades"]["inner"] == b["grades"]["inner"]


def test_a_fault_line_outranks_a_stronger_cage_line():
    """An envelope spectrum with BPFO 8 times its floor (the outer race P) and FTF 30 times (a ball
    P by its cage line): the location opened by its own fault line is found first, though the cage
    line is the larger ratio."""
    bearing = bm.load_bearing("SKF6205")
    f = bm.defect_frequencies(bearing, 2 * math.pi * 29.5)
    freq = np.arange(0.0, 800.0, 0.1)
    amp = np.ones_like(freq)
    amp[np.argmin(np.abs(freq - f.bpfo))] = 8.0
    amp[np.argmin(np.abs(freq - f.ftf))] = 30.0
    g = dg.grade(Spectrum(freq, amp, "hann"), f)
    assert g["found"] == "outer"
    assert (g["grades"]["outer"].grade, g["grades"]["ball"].grade) == ("P", "P")
    assert g["grades"]["ball"].features == {"FTF": 30.0}
    assert dg.rank_key(g["grades"]["outer"]) > dg.rank_key(g["grades"]["ball"])


def test_the_shaft_speed_is_estimated_from_its_harmonics():
    t = np.arange(N) / FS
    f_s = 29.37
    x = sum(np.sin(2 * math.pi * k * f_s * t + k) / k for k in range(1, 9)) + np.random.default_rng(0).standard_normal(
        N
    )
    # 0.1 Hz bins; the comb of 10 harmonics pins the rate to a small fraction of a bin (as does
    # diagnose, below, which calls the same estimate)
    assert dg.estimate_shaft_speed(x, FS, 25.0, 35.0) == pytest.approx(f_s, abs=0.005)
    bearing = bm.load_bearing("SKF6205")
    r = dg.diagnose(x, FS, bearing, speed_range=(2 * math.pi * 25.0, 2 * math.pi * 35.0))
    assert r.speed_estimated and r.shaft_hz == pytest.approx(f_s, abs=0.005)
    with pytest.raises(ValueError, match="speed_range"):  # no speed and no range to refine it in
        dg.diagnose(x, FS, bearing)


def test_bad_input_to_coherence_envelope_is_refused_by_name():
    f = bm.defect_frequencies(bm.load_bearing("SKF6205"), 2 * math.pi * 29.9)
    x = np.random.default_rng(0).standard_normal(N)
    with pytest.raises(
        ValueError,
        match=r"prewhitening = 'bogus' is not one of the allowed values \['cepstral', 'linear prediction', None\]",
    ):
        dg.coherence_envelope(x, FS, f, prewhitening="bogus")  # (the allowed values mix names and None)
    with pytest.raises(ValueError, match="levels"):
        dg.coherence_envelope(x, FS, f, levels=7)
    with pytest.raises(ValueError, match="window"):
        dg.coherence_envelope(x, FS, f, window=1e-4)  # 1.2 samples


def test_bad_input_to_diagnose_is_refused_by_name():
    bearing = bm.load_bearing("SKF6205")
    x = np.random.default_rng(0).standard_normal(N)
    w = 2 * math.pi * 29.9
    with pytest.raises(ValueError, match="too short"):
        dg.diagnose(x[:2000], FS, bearing, w)  # 0.17 s: 5 turns at 29.9 Hz
    with pytest.raises(ValueError, match="band"):
        dg.diagnose(x, FS, bearing, w, band=(2000.0, 7000.0))  # above the Nyquist frequency
    bad = x.copy()
    bad[100] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        dg.diagnose(bad, FS, bearing, w)
    with pytest.raises(ValueError, match="band"):
        dg.diagnose(x, 9000.0, bearing, w, band=(2000.0, 5500.0))  # fs below twice the band
    with pytest.raises(ValueError, match="shaft_speed"):
        dg.diagnose(x, FS, bearing, 2 * math.pi * 500.0)  # 3 x BPFI would lie above fs/4
    with pytest.raises(ValueError, match="too short"):
        dg.diagnose(x, FS, bearing, 2 * math.pi * 1.0)  # 10 turns in 10 s
    with pytest.raises(ValueError, match="method"):
        dg.diagnose(x, FS, bearing, w, method=5)
    with pytest.raises(ValueError, match="empty"):
        dg.diagnose(np.array([]), FS, bearing, w)
    with pytest.raises(ValueError, match="real"):
        dg.diagnose(x + 0j, FS, bearing, w)


@pytest.mark.parametrize("seconds, floor_bins, window_bins", [(10.0, 55, 5), (2.0, 9, 3)])
def test_the_cage_lines_floor_has_the_bins_the_module_docstring_gives(seconds, floor_bins, window_bins):
    # FTF +- FTF/4 with the line's own window left out (diagnosis._read's floor), of a record of
    # ``seconds`` at 12 kHz and 1797 rpm: the numbers the module docstring quotes
    f = bm.defect_frequencies(bm.load_bearing("SKF6205"), 2 * math.pi * 1797 / 60)
    env = bm.envelope_spectrum(np.zeros(int(seconds * FS)), FS, band=(2000.0, 5000.0))
    half = dg.line_window(f.ftf, env.resolution)
    offset = np.abs(env.freq - f.ftf)
    assert int(np.sum(offset <= half)) == window_bins
    assert int(np.sum((offset <= 0.25 * f.ftf) & (offset > half))) == floor_bins
