"""Slip, the transfer path to the sensor and the sensor's signal (issue 12).

Slip is checked against its definition (zero mean, the stated spread, no drift, a seeded stream)
and against what it must do to the spectra; the housing mode against the closed form of a damped
oscillator's impulse and frequency responses, by a fit and by a second method (a steady sinusoid).
"""

import math

import numpy as np
import pytest
from scipy.optimize import curve_fit

import bearingmodel as bm
from bearingmodel import Case, Defect, simulate
from bearingmodel.measurement import TransferPath, housing_force, noise_density_of, sensor_dt, sensor_signal
from bearingmodel.model.kinematics import slip_deviations


def test_zero_slip_is_the_model_without_slip_to_the_bit(rig):
    d = Defect.from_mm_deg(1.0, 0.0)
    res = simulate(rig, [Case(defects=(d,)), Case(defects=(d,), slip=0.0, seed=7)], t_end=0.1)
    assert np.array_equal(res.x[0], res.x[1]) and np.array_equal(res.ay[0], res.ay[1])


def test_slip_is_reproducible_per_seed_and_differs_between_seeds(rig):
    d = Defect.from_mm_deg(1.0, 0.0)
    cases = [Case(defects=(d,), slip=0.02, seed=s) for s in (3, 3, 4)]
    res = simulate(rig, cases, t_end=0.2)
    assert np.array_equal(res.x[0], res.x[1])
    assert not np.array_equal(res.x[0], res.x[2])
    alone = simulate(rig, cases[2], t_end=0.2)  # a case's wander is its own, not the batch's
    assert np.array_equal(alone.x[0], res.x[2])


def test_slip_deviation_has_the_stated_spread_zero_mean_and_no_drift(bearing):
    s = bearing.ball_spacing
    theta = np.linspace(0.0, 20000 * s, 400001)  # 20000 ball spacings of cage rotation
    dev = slip_deviations(bearing, 0.015, 11, theta)
    assert dev.shape == (bearing.n_balls, theta.size)
    # one independent coefficient per knot (20000 a ball), joined by a spline: over 30 seeds the
    # standard errors were 1.0 % of sigma for a ball's mean, 2.2 % for the difference of its two
    # halves' means, 1.4 % for the mean gap between neighbours and 0.19 % for the RMS of all nine
    # balls. Each bound is 4.5 to 7 of them.
    sigma = 0.015 * s
    assert np.sqrt(np.mean(dev**2)) == pytest.approx(sigma, rel=0.01)
    assert np.all(np.abs(dev.mean(axis=1)) < 0.06 * sigma)
    # no drift: the second half sits where the first did
    halves = np.abs(dev[:, : theta.size // 2].mean(axis=1) - dev[:, theta.size // 2 :].mean(axis=1))
    assert np.all(halves < 0.1 * sigma)
    # the mean spacing of neighbouring balls is unchanged
    gaps = np.diff(dev, axis=0).mean(axis=1)
    assert np.all(np.abs(gaps) < 0.1 * sigma)
    # a longer run repeats a shorter one's deviations (the stream is drawn knot after knot)
    short = slip_deviations(bearing, 0.015, 11, theta[:1000])
    assert np.array_equal(short, dev[:, :1000])


def test_slip_smears_the_high_harmonics_and_keeps_the_envelope_line(rig):
    d = Defect.from_mm_deg(1.0, 0.0)
    res = simulate(rig, [Case(defects=(d,)), Case(defects=(d,), slip=0.02, seed=1)], t_end=3.0, outputs=("ax",))
    res = res.after(1.0)
    bp = res.info["bpfo"]
    spec = [bm.amplitude_spectrum(a, res.sample_rate) for a in res.ax]
    env = [bm.envelope_spectrum(a, res.sample_rate, band=(2000.0, 5500.0)) for a in res.ax]
    lines = [e.amplitude_at(bp, tolerance=2.0) for e in env]
    assert abs(lines[1][1] - lines[0][1]) <= env[0].freq[1]  # the line stays within one bin
    # and keeps its height: a jitter of 2 % of a spacing costs the first harmonic exp(-(2 pi 0.02)^2 / 2),
    # 0.8 % (1.1 % seen); 10 % would still catch a line that slip had spread over its neighbours
    assert lines[1][0] == pytest.approx(lines[0][0], rel=0.1)
    orders = range(11, 21)
    ratio = [
        spec[1].amplitude_at(k * bp, tolerance=2.0)[0] / spec[0].amplitude_at(k * bp, tolerance=2.0)[0] for k in orders
    ]
    # 2 % of a spacing is a jitter of 0.02 / BPFO in time: harmonic k keeps about
    # exp(-(2 pi k 0.02)^2 / 2) of its height, 0.38 at k = 11 and 0.04 at k = 20
    assert np.mean(ratio) < 0.5


def test_a_force_impulse_rings_at_the_stated_frequency_and_damping():
    path = TransferPath(3000.0, 0.05, 2.0)
    fs = 60000.0
    force = np.zeros(6000)
    force[1] = fs  # 1 N s spread over the first-order hold's triangle
    a = path.apply(force, fs)
    t = np.arange(a.size) / fs
    keep = slice(4, 3000)

    def ring(t, amp, f, zeta, phase):
        w = 2 * math.pi * f
        return amp * np.exp(-zeta * w * t) * np.cos(w * math.sqrt(1 - zeta**2) * t + phase)

    p, _ = curve_fit(ring, t[keep], a[keep], p0=[a[keep].max(), 2900.0, 0.04, 0.0])
    assert p[1] == pytest.approx(3000.0, rel=0.01)  # the tolerances
    assert p[2] == pytest.approx(0.05, rel=0.05)
    # the closed form: gain s^2 / (s^2 + 2 zeta w s + w^2) is g / (2 i zeta) at resonance
    # the same expression: rounding
    assert abs(path.frequency_response(3000.0)) == pytest.approx(2.0 / (2 * 0.05), rel=1e-12)


@pytest.mark.parametrize("kind", ["driven", "sprung"])
def test_a_steady_sinusoid_comes_out_at_the_frequency_responses_gain(kind):
    path = TransferPath(3000.0, 0.05, 2.0, kind=kind)
    fs = 60000.0
    t = np.arange(int(0.2 * fs)) / fs
    keep = slice(int(0.1 * fs), None)  # the transient is over (decay time 1 / (zeta w) = 1 ms)
    for f in (1000.0, 3000.0, 6000.0):
        a = path.apply(np.sin(2 * math.pi * f * t), fs)[keep]
        w = 2 * math.pi * f * t[keep]  # amplitude of the component at f, over whole periods
        amp = 2 * math.hypot(np.mean(a * np.sin(w)), np.mean(a * np.cos(w)))
        # the first-order hold joins the samples by straight lines: a line spectrum at f + k fs of
        # weights sinc^2(f / fs + k), each through H, all folding back onto f when sampled. The
        # output samples are exact for that input, so the sum says what they must be
        k = np.arange(-200000, 200001)
        expected = abs(np.sum(path.frequency_response(f + k * fs) * np.sinc(f / fs + k) ** 2))
        # the sum cut at |k| <= 2e5 leaves at most 7.3e-8 of it (its tail falls as 1 / k; the sprung
        # path's at once): 2e-7
        assert amp == pytest.approx(expected, rel=2e-7, abs=0)


def test_the_two_forms_have_their_closed_form_limits_and_the_mode_its_static_deflection():
    driven, sprung = TransferPath(3000.0, 0.05, 2.0), TransferPath(3000.0, 0.05, 2.0, kind="sprung")
    # driven: accelerance g f^2/f_r^2 far below, g far above; sprung: g far below, g 2 zeta f_r/f far
    # above. The asymptotes leave out terms of at most 1e-4: (f/f_r)^2 at 30 Hz, and at 3 MHz
    # (f_r/f)^2 = 1e-6 (driven) and (f_r/f)^2 / (8 zeta^2) = 5e-5 (sprung): 1e-3
    assert abs(driven.frequency_response(30.0)) == pytest.approx(2.0 * (30.0 / 3000.0) ** 2, rel=1e-3)
    assert abs(driven.frequency_response(3e6)) == pytest.approx(2.0, rel=1e-3)
    assert abs(sprung.frequency_response(30.0)) == pytest.approx(2.0, rel=1e-3)
    assert abs(sprung.frequency_response(3e6)) == pytest.approx(2.0 * 2 * 0.05 * 3000.0 / 3e6, rel=1e-3)
    # a constant force: the mode settles at F / k_r = F g / w_r^2 (decay time 1 ms, run 0.1 s: e^-94
    # of the transient is left); the filter's transfer-function form loses 2.4e-8 to cancellation
    # (its numerator's coefficients are ~1e-10), so 1e-7
    z = driven.displacement(np.full(6000, 5.0), 60000.0)
    assert z[-1] == pytest.approx(5.0 * 2.0 / (2 * math.pi * 3000.0) ** 2, rel=1e-7, abs=0)
    with pytest.raises(ValueError, match="driven"):
        sprung.displacement(np.zeros(10), 60000.0)


def test_the_sensor_signal_carries_the_stated_noise_reproducibly(rig):
    path = TransferPath(3400.0, 0.04, 3.0, noise_density=0.01)
    res = simulate(rig, [Case(seed=1), Case(seed=1), Case(seed=2)], t_end=1.0, dt=sensor_dt(12000.0), outputs=("ax",))
    ds = sensor_signal(res, path, 12000.0)
    assert ds.acceleration.attrs["units"] == "m/s^2" and ds.sizes["time"] == 12001
    noise = (ds.acceleration - ds.noiseless).values
    assert np.array_equal(noise[0], noise[1]) and not np.array_equal(noise[0], noise[2])
    # white noise of density 0.01 (m/s^2)/sqrt(Hz) over 6 kHz: RMS 0.775 m/s^2; 12001 samples give a
    # standard error of 0.6 %: 3 % is five of them
    assert noise[0].std() == pytest.approx(0.01 * math.sqrt(6000.0), rel=0.03)
    quiet = sensor_signal(res, path, 12000.0, snr_db=20.0)
    n = (quiet.acceleration - quiet.noiseless).values[0]
    assert quiet.noiseless.values[0].std() / n.std() == pytest.approx(10.0, rel=0.03)
    assert np.allclose(ds.acceleration_g.values, ds.acceleration.values / 9.80665, rtol=1e-12, atol=0)  # rounding


def test_the_housing_force_is_the_rotor_inertia(rig):
    res = simulate(rig, Case(), t_end=0.05, outputs=("ax",))
    assert np.array_equal(housing_force(res), -rig.mass * res.ax)


def test_a_noise_floor_read_in_a_band_is_the_white_density_and_ignores_a_tone_outside_it():
    fs, sigma = 48000.0, 0.3
    x = sigma * np.random.default_rng(3).standard_normal(480000)
    exact = sigma / math.sqrt(0.5 * fs)  # the density of white noise of RMS sigma at rate fs
    # Welch over ~230 segments of 4096 samples: each bin's power scatters by about 1/sqrt(230)
    # (7 %); the mean over the 340 bins of 20-24 kHz (neighbours correlated by the window) by about
    # 0.5 %, its square root by half that: 1 % is several of its standard deviations
    assert noise_density_of(x, fs) == pytest.approx(exact, rel=0.01)
    assert noise_density_of(x, fs, band=(20000.0, None)) == pytest.approx(exact, rel=0.01)
    # a tone of 30 times the noise's RMS at 5 kHz, 15 kHz from the band: the whole RMS sees it, the
    # band does not (the Hann window's leakage 1280 bins away is below 1e-8 of the tone's power)
    t = np.arange(x.size) / fs
    y = x + 30 * sigma * math.sqrt(2.0) * np.sin(2 * math.pi * 5000.0 * t)
    assert noise_density_of(y, fs) == pytest.approx(exact * math.sqrt(1 + 30**2), rel=0.01)
    assert noise_density_of(y, fs, band=(20000.0, None)) == pytest.approx(exact, rel=0.01)
    assert noise_density_of(y, fs, band=(2000.0, 8000.0)) > 10 * exact


@pytest.mark.parametrize(
    "band, match",
    [
        ((20000.0, 10000.0), r"band\[1\]"),
        ((-1.0, None), r"band\[0\]"),
        ((0.0, 30000.0), r"band\[1\]"),
        ((1.0,), "band must be"),
        (5000.0, "band must be"),
        ((100.0, 101.0), "none of the spectrum's bins"),  # 1000 samples at 48 kHz: bins 48 Hz apart
    ],
)
def test_a_bad_noise_band_is_refused_by_name(band, match):
    with pytest.raises(ValueError, match=match):
        noise_density_of(np.ones(1000), 48000.0, band=band)


def test_a_record_too_short_for_a_band_is_refused_by_name():
    with pytest.raises(ValueError, match="signal_"):
        noise_density_of(np.ones(4), 48000.0, band=(1000.0, None))


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: Case(slip=-0.01), "slip"),
        (lambda: Case(slip=0.5), "slip"),
        (lambda: Case(slip=0.01, seed=-1), "seed"),
        (lambda: TransferPath(3000.0, 0.0, 1.0), "damping"),
        (lambda: TransferPath(3000.0, 0.05, 1.0, noise_density=math.inf), "noise_density"),
        (lambda: TransferPath(7000.0, 0.05, 1.0).check_rate(12000.0), "resonance frequency"),
        (lambda: TransferPath(3000.0, 0.05, 1.0, kind="floating"), "kind"),
    ],
)
def test_bad_slip_path_and_noise_are_refused_by_name(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_sensor_calls_are_refused_by_name(rig):
    res = simulate(rig, Case(), t_end=0.05, dt=sensor_dt(12000.0), outputs=("ax",))
    with pytest.raises(ValueError, match="resonance frequency"):
        sensor_signal(res, TransferPath(7000.0, 0.05, 1.0), 12000.0)
    with pytest.raises(ValueError, match="snr_db"):
        sensor_signal(res, TransferPath(3000.0, 0.05, 1.0), 12000.0, snr_db=math.nan)
    with pytest.raises(ValueError, match="integer multiple"):
        sensor_signal(res, TransferPath(3000.0, 0.05, 1.0), 11000.0)


def test_a_rig_row_fills_its_sensor_columns_all_or_none(tmp_path):
    from bearingmodel.model.bearing import load_rig

    text = (
        "name,bearing,rotor_mass_kg,damping_ns_per_m,radial_load_n,shaft_speed_rpm,sensor_resonance_hz,"
        "sensor_damping_ratio,sensor_gain_per_kg,sensor_noise_m_s2_per_rt_hz\nr,SKF6205,4,200,424,1797,3000,,2,0\n"
    )
    (tmp_path / "rigs.csv").write_text(text)
    with pytest.raises(ValueError, match="all or none"):
        load_rig("r", path=tmp_path / "rigs.csv")
    assert load_rig("cwru_de").sensor.frequency > 0 and load_rig("kulkarni2014").sensor is None
