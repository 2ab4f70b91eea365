"""From the bearing's force to the accelerometer's signal: a housing mode, the sensor's rate, noise.

The paper's model ends at the rotor (Eqs. 10-11, the outer race fixed to the ground); every
measurement is an accelerometer on the housing. The chain here (notebook 13):

1. **Force on the housing** along the load line (the sensor's axis: CWRU's accelerometer sits at
   12:00 over a load at 6:00). The balls' forces and the damper's both end on the housing, so by
   Eq. (10) their sum is F_h(t) = W - M x''(t); the constant W goes on to the foundation and excites
   nothing in steady state, so only the dynamic part -M x'' is passed on.
2. **One resonance** between that force and the sensor, natural frequency f_r, damping ratio
   zeta, gain g [(m/s^2)/N], in one of two forms (``kind``):

   * ``"driven"`` (the default): a housing mode of modal mass m_r = 1/g driven by F_h at the
     bearing and read there, m_r z'' + c_r z' + k_r z = F_h, sensor z'': the driving-point
     accelerance H(s) = g s^2 / (s^2 + 2 zeta w_r s + w_r^2), rising as f^2 below f_r, Q = 1/(2 zeta)
     at it and flat at g (the mass line) above;
   * ``"sprung"``: a rigid housing (acceleration g F_h) carrying a sprung mass on which the sensor
     sits, as in Sawalhi & Randall's model (2008, MSSP 22, 1924-1951, Section 3: a "typical
     high-frequency resonance" of the housing): H(s) = g (2 zeta w_r s + w_r^2) / (s^2 + 2 zeta w_r
     s + w_r^2), flat at g below f_r and falling as 1/f above.

   w_r = 2 pi f_r. Either is driven one way: the housing's motion does not feed back into the
   rotor, which keeps the paper's equations as they are and holds while the housing moves little
   against the contacts' deflection (notebook 13 prints both). One resonance, not several: what
   that misses is measured in notebook 13, which fits both forms and shows what the choice changes.
3. **The sensor's rate**: the path is run at the model's step and the result resampled to the
   record's rate by scipy.signal.resample_poly (a polyphase FIR low-pass, Kaiser window: the
   anti-aliasing filter). The model's rate must be an integer multiple of it: :func:`sensor_dt`.
4. **Noise**: white Gaussian noise of a spectral density [(m/s^2)/sqrt(Hz)] (its RMS at rate fs is
   density sqrt(fs/2)), or of a stated signal-to-noise ratio, from a stream seeded by the case. A
   rig's density is that of its fault-free record spread evenly over the record's band
   (:func:`noise_density_of`), so that the noise alone has that record's RMS at its rate.

The path's parameters are per rig (``data/rigs.csv``) and estimated from measured records by
:func:`fit_transfer_path`, on records that are then not used to judge the model (notebook 13).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real

#: The stream of a case's measurement noise: spawned from its seed, apart from its slip's stream.
NOISE_STREAM = 1


#: The forms of the resonance: numerator of H(s) / g over (s^2 + 2 zeta w s + w^2), as (s^2, s, 1) coefficients.
KINDS = ("driven", "sprung")


@dataclass(frozen=True)
class TransferPath:
    """One resonance from the bearing force to the sensor's acceleration, and the sensor's noise.

    ``frequency`` f_r [Hz], ``damping`` zeta [-] (0 < zeta < 1), ``gain`` g [(m/s^2)/N] (1/m_r for
    the driven mode, 1/housing mass for the sprung one), ``noise_density`` of the additive white
    noise [(m/s^2)/sqrt(Hz)] (0: none), ``kind`` "driven" or "sprung" (module docstring).
    """

    frequency: float
    damping: float
    gain: float
    noise_density: float = 0.0
    kind: str = "driven"

    def __post_init__(self):
        check_positive("resonance frequency", self.frequency, " Hz")
        check_real("damping ratio", self.damping, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
        check_positive("gain", self.gain, " (m/s^2)/N")
        check_real("noise_density", self.noise_density, lo=0.0, unit=" (m/s^2)/sqrt(Hz)")
        check_choice("kind", self.kind, KINDS)

    def check_rate(self, fs: float, what: str = "fs") -> float:
        """Refuse a rate whose Nyquist frequency does not lie above the resonance."""
        fs = check_positive(what, fs, " Hz")
        if self.frequency >= 0.5 * fs:
            raise ValueError(
                f"resonance frequency = {self.frequency:g} Hz lies at or above the Nyquist frequency "
                f"{0.5 * fs:g} Hz of {what} = {fs:g} Hz: allowed resonance < {0.5 * fs:g} Hz "
                "(or a higher rate)"
            )
        return fs

    def with_(self, **changes) -> "TransferPath":
        return replace(self, **changes)

    def _numerator(self):
        w, z = 2.0 * math.pi * self.frequency, self.damping
        return (1.0, 0.0, 0.0) if self.kind == "driven" else (0.0, 2.0 * z * w, w * w)

    def frequency_response(self, f) -> np.ndarray:
        """H(i 2 pi f) [(m/s^2)/N], complex, at the frequencies ``f`` [Hz]."""
        s = 2j * math.pi * np.asarray(f, float)
        w = 2.0 * math.pi * self.frequency
        n2, n1, n0 = self._numerator()
        return self.gain * (n2 * s * s + n1 * s + n0) / (s * s + 2.0 * self.damping * w * s + w * w)

    def _run(self, force, fs: float, C, D) -> np.ndarray:
        """y of x' = A x + B F, y = C x + D F (states q, q' of q'' + 2 zeta w q' + w^2 q = g F),
        discretised with a first-order hold (scipy.signal.cont2discrete, "foh": exact for a force
        linear between samples) and run by scipy.signal.lfilter from rest."""
        from scipy import signal

        fs = self.check_rate(fs, "the model's sample rate")
        w, z = 2.0 * math.pi * self.frequency, self.damping
        A = np.array([[0.0, 1.0], [-w * w, -2.0 * z * w]])
        B = np.array([[0.0], [self.gain]])
        Ad, Bd, Cd, Dd, _ = signal.cont2discrete((A, B, np.atleast_2d(C), np.atleast_2d(D)), 1.0 / fs, method="foh")
        num, den = signal.ss2tf(Ad, Bd, Cd, Dd)
        return signal.lfilter(num[0], den, np.asarray(force, float), axis=-1)

    def apply(self, force, fs: float) -> np.ndarray:
        """The sensor's acceleration [m/s^2] for the force ``force`` [N] sampled at ``fs`` [Hz] (last axis),
        the resonator at rest at the first sample.

        H = g (n2 s^2 + n1 s + n0) / (s^2 + 2 zeta w s + w^2) is n2 q'' + n1 q' + n0 q, that is
        (n0 - n2 w^2) q + (n1 - 2 zeta w n2) q' + n2 g F.
        """
        w, z = 2.0 * math.pi * self.frequency, self.damping
        n2, n1, n0 = self._numerator()
        return self._run(force, fs, [n0 - n2 * w * w, n1 - 2.0 * z * w * n2], [n2 * self.gain])

    def displacement(self, force, fs: float) -> np.ndarray:
        """The driven housing mode's displacement z [m] (q itself: z'' + 2 zeta w z' + w^2 z = g F)."""
        if self.kind != "driven":
            raise ValueError(f"displacement is the driven mode's; this path's kind = {self.kind!r}")
        return self._run(force, fs, [1.0, 0.0], [0.0])


def sensor_dt(fs: float, max_dt: float | None = None) -> float:
    """The largest step [s] not above ``max_dt`` (default: the paper's) whose rate is a multiple of ``fs``."""
    from .dynamics import PAPER_DT

    fs = check_positive("fs", fs, " Hz")
    max_dt = PAPER_DT if max_dt is None else check_positive("max_dt", max_dt, " s")
    return 1.0 / (fs * math.ceil(1.0 / (fs * max_dt) - 1e-9))


def housing_force(result) -> np.ndarray:
    """The dynamic force on the housing along the load line, -M x'' [N], shape (cases, samples).

    Eq. (10): the balls' forces plus the damper's are W - M x''; the constant W is left out.
    """
    if result.ax is None:
        raise ValueError("result must keep the acceleration 'ax' (simulate with outputs including 'ax')")
    return -result.rig.mass * result.ax


def _factor(model_fs: float, fs: float) -> int:
    q = model_fs / fs
    if abs(q - round(q)) > 1e-6 * q or round(q) < 1:
        raise ValueError(
            f"fs = {fs:g} Hz: the model's sample rate {model_fs:.6g} Hz must be an integer multiple of it; "
            f"simulate with dt = sensor_dt({fs:g}) = {sensor_dt(fs):.6g} s"
        )
    return int(round(q))


def resample_to(x, model_fs: float, fs: float) -> np.ndarray:
    """``x`` (last axis, sampled at ``model_fs``) at ``fs``: anti-aliasing FIR and decimation
    (scipy.signal.resample_poly); the first sample stays at t = 0."""
    from scipy import signal

    q = _factor(model_fs, fs)
    return np.asarray(x, float) if q == 1 else signal.resample_poly(x, 1, q, axis=-1)


def output_times(t, model_fs: float, fs: float, t_discard: float = 0.0) -> np.ndarray:
    """The sample times [s] of :func:`sensor_signal` for a run sampled at ``t`` (rate ``model_fs``):
    every q-th (q = model_fs / fs), those from ``t_discard`` on."""
    t = np.asarray(t)[:: _factor(model_fs, fs)]
    t0 = check_real("t_discard", t_discard, lo=0.0, hi=float(t[-1]), hi_open=True, unit=" s")
    return t[t >= t0 - 1e-12 * max(1.0, t0)]


def noise(seed: int, n: int, rms: float) -> np.ndarray:
    """White Gaussian noise of RMS ``rms`` [m/s^2], ``n`` samples, from the case seed's noise stream."""
    seed = check_int("seed", seed, lo=0)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(NOISE_STREAM,))))
    return rms * rng.standard_normal(n)


def sensor_signal(
    result,
    path: TransferPath,
    fs: float,
    *,
    snr_db: float | None = None,
    noise_density=None,
    t_discard: float = 0.0,
    defect_slots: int | None = None,
):
    """The accelerometer's signal of every case of ``result`` at the rate ``fs`` [Hz], as a Dataset.

    ``result`` from :func:`~bearingmodel.dynamics.simulate` with ``ax`` kept and dt =
    :func:`sensor_dt` (fs), its start-up transient still in it: the path is run from the start and
    the first ``t_discard`` [s] dropped at the end (after the noise is drawn, so that a case's noise
    does not depend on how much is dropped). Noise: ``path.noise_density`` unless
    ``noise_density`` [(m/s^2)/sqrt(Hz)] (one value, or one per case) or ``snr_db`` (RMS of the
    noiseless signal over the noise's, in dB) is given; each case's noise comes from its own ``seed``. Returns ``acceleration``
    [m/s^2] and ``acceleration_g`` [g] on (case, time), and ``noiseless`` [m/s^2], with the cases'
    coordinates of :meth:`~bearingmodel.results.Result.to_xarray` (``defect_slots`` as there).
    """
    import xarray as xr

    from .data import G

    path.check_rate(fs, "fs")
    if snr_db is not None and noise_density is not None:
        raise ValueError("give snr_db or noise_density, not both")
    if snr_db is not None:
        snr_db = check_real("snr_db", snr_db, lo=-60.0, hi=200.0, unit=" dB")
    B = len(result.cases)
    if noise_density is not None and (np.ndim(noise_density) > 1 or np.size(noise_density) not in (1, B)):
        raise ValueError(f"noise_density must be one value or one per case ({B}); got shape {np.shape(noise_density)}")
    density = np.broadcast_to(path.noise_density if noise_density is None else noise_density, (B,))
    if noise_density is not None:
        density = [check_real("noise_density", v, lo=0.0, unit=" (m/s^2)/sqrt(Hz)") for v in density]
    model_fs = result.sample_rate
    q = _factor(model_fs, fs)
    clean = resample_to(path.apply(housing_force(result), model_fs), model_fs, fs)
    n = clean.shape[-1]
    out = np.empty_like(clean)
    level = np.empty(clean.shape[0])
    for b, case in enumerate(result.cases):
        if snr_db is not None:
            rms = float(np.sqrt(np.mean(clean[b] ** 2))) / 10.0 ** (snr_db / 20.0)
        else:
            rms = float(density[b]) * math.sqrt(0.5 * fs)
        level[b] = rms
        out[b] = clean[b] + noise(case.seed, n, rms) if rms > 0 else clean[b]
    cases = (
        replace(result, **{k: None for k in result.outputs()}).to_xarray(defect_slots).drop_vars("time")
    )  # the coordinates
    t = result.t[::q]
    assert len(t) == n  # resample_poly(x, 1, q) keeps ceil(N / q) samples: those at t[::q]
    coords = {k: v for k, v in cases.coords.items()}
    coords["time"] = ("time", t, {"units": "s", "long_name": "time"})
    ds = xr.Dataset(
        {
            "acceleration": (
                ("case", "time"),
                out,
                {"units": "m/s^2", "long_name": "sensor acceleration along the load line"},
            ),
            "acceleration_g": (("case", "time"), out / G, {"units": "g", "long_name": "the same in g (9.80665 m/s^2)"}),
            "noiseless": (("case", "time"), clean, {"units": "m/s^2", "long_name": "before the noise"}),
            "noise_rms": ("case", level, {"units": "m/s^2", "long_name": "RMS of the added noise"}),
        },
        coords=coords,
        attrs=cases.attrs
        | {
            "sample_rate_Hz": float(fs),
            "resonance_Hz": path.frequency,
            "damping_ratio": path.damping,
            "gain_per_kg": path.gain,
            "chain": "force -M x'' -> one housing mode (bearingmodel.sensor) -> resample_poly -> white noise",
        },
    )
    return ds.sel(time=output_times(result.t, model_fs, fs, t_discard))


def fit_transfer_path(
    force, model_fs: float, measured, fs: float, band, kind: str = "driven", smooth_hz: float = 200.0
):
    """A :class:`TransferPath` (no noise) of form ``kind`` estimated from a model force and a measured record.

    |H(f)|^2 is estimated as S_meas(f) / S_F(f), the measured acceleration's power spectral density
    over the model force's (Welch, 25 Hz bins, same segments; the force resampled to ``fs`` first) in
    the ``band`` (f_lo, f_hi) [Hz], smoothed over ``smooth_hz`` (an odd number of bins, centred).
    f_r and zeta: the least-squares fit of the mode's |H|^2 to that estimate on a linear scale
    (scipy.optimize.least_squares), so that the bins that carry the power decide them. g: the
    band's power matched, sum |H|^2 S_F = sum S_meas over the band, because the power in the band
    is what the RMS and the envelope are made of. The measured record must not be one the fitted
    path is then judged on. Returns (path, frequencies [Hz], the estimated |H|^2 [((m/s^2)/N)^2]).
    """
    from scipy import optimize, signal

    check_choice("kind", kind, KINDS)
    f_lo, f_hi = (check_positive("band", v, " Hz") for v in band)
    if not f_lo < f_hi < 0.5 * fs:
        raise ValueError(f"band = {band!r} Hz must be increasing and below the Nyquist frequency {0.5 * fs:g} Hz")
    nperseg = int(round(fs / 25.0))
    F = resample_to(force, model_fs, fs)
    f, s_f = signal.welch(F, fs, nperseg=nperseg)
    _, s_m = signal.welch(np.asarray(measured, float), fs, nperseg=nperseg)
    k = 2 * int(round(0.5 * smooth_hz / (f[1] - f[0]))) + 1
    ratio = s_m / np.where(s_f > 0, s_f, np.inf)
    smooth = np.convolve(ratio, np.ones(k) / k, mode="same")  # centred; the band lies inside the spectrum
    sel = (f >= f_lo) & (f <= f_hi)
    f_b, h2 = f[sel], smooth[sel]
    scale = float(h2.max())

    def shape(p):
        return np.abs(TransferPath(p[0], math.exp(p[1]), 1.0, kind=kind).frequency_response(f_b)) ** 2

    def resid(p):
        m = shape(p)
        return (m * (np.dot(m, h2) / np.dot(m, m)) - h2) / scale  # the best gain for each shape

    i0 = int(np.argmax(h2))
    f0 = float(f_b[i0])
    above = f_b[h2 >= 0.5 * h2[i0]]
    z0 = min(max((above.max() - above.min()) / (2.0 * f0), 0.01), 0.5)
    fit = optimize.least_squares(
        resid, [f0, math.log(z0)], bounds=([f_lo, math.log(1e-3)], [f_hi, math.log(0.9)]), x_scale=[f0, 1.0]
    )
    fr, z = float(fit.x[0]), math.exp(fit.x[1])
    m = shape(fit.x)
    g = math.sqrt(np.sum(s_m[sel]) / np.sum(m * s_f[sel]))
    return TransferPath(fr, z, g, kind=kind), f_b, h2


def noise_density_of(signal_, fs: float) -> float:
    """The white-noise density [(m/s^2)/sqrt(Hz)] of a fault-free record: its RMS spread evenly over
    0..fs/2, RMS / sqrt(fs / 2), so that noise of this density has the record's RMS at its rate."""
    x = np.asarray(signal_, float)
    return float(np.sqrt(np.mean((x - x.mean()) ** 2)) / math.sqrt(0.5 * check_positive("fs", fs, " Hz")))
