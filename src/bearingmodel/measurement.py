"""From the bearing's force to the accelerometer's signal: a housing mode, the sensor's rate, noise.

The paper's model ends at the rotor (Eqs. 10-11, the outer race fixed to the ground); every
measurement is an accelerometer on the housing. The chain here (notebook 13):

1. **Force on the housing** along the load line (the sensor's axis: CWRU's accelerometer sits at
   12:00 over a load at 6:00). The balls' forces and the damper's both end on the housing, so by
   Eq. (10) their sum is ``F_h(t) = W - M x''(t)``; the constant W goes on to the foundation and
   excites nothing in steady state, so only the dynamic part ``-M x''`` is passed on.
2. **One resonance** between that force and the sensor, natural frequency f_r, damping ratio
   zeta, gain g [(m/s^2)/N], in one of two forms (``kind``):

   * ``"driven"`` (the default): a housing mode of modal mass m_r = 1/g driven by F_h at the
     bearing and read there, ``m_r z'' + c_r z' + k_r z = F_h``, sensor ``z''``: the
     driving-point accelerance ``H(s) = g s^2 / (s^2 + 2 zeta w_r s + w_r^2)``, rising as f^2
     below f_r, Q = 1/(2 zeta) at it and flat at g (the mass line) above;
   * ``"sprung"``: a rigid housing (acceleration g F_h) carrying a sprung mass on which the sensor
     sits, as in Sawalhi & Randall's model (2008, MSSP 22, 1924-1951, Section 3: a "typical
     high-frequency resonance" of the housing): ``H(s) = g (2 zeta w_r s + w_r^2) / (s^2 + 2 zeta
     w_r s + w_r^2)``, flat at g below f_r and falling as 1/f above.

   w_r = 2 pi f_r. Either is driven one way: the housing's motion does not feed back into the
   rotor, which keeps the paper's equations as they are and holds while the housing moves little
   against the contacts' deflection (notebook 13 prints both). One resonance, not several: what
   that misses is measured in notebook 13, which fits both forms and shows what the choice changes.
3. **The sensor's rate**: the path is run at the model's step and the result resampled to the
   record's rate by scipy.signal.resample_poly (a polyphase FIR low-pass, Kaiser window: the
   anti-aliasing filter). The model's rate must be an integer multiple of it:
   :func:`~bearingmodel.measurement.sensor_dt`.
4. **Noise**: white Gaussian noise of a spectral density [(m/s^2)/sqrt(Hz)] (its RMS at rate fs is
   density sqrt(fs/2)), or of a stated signal-to-noise ratio, from a stream seeded by the case. A
   rig's density is that of its fault-free record spread evenly over the record's band
   (:func:`~bearingmodel.measurement.noise_density_of`), so that the noise alone has that record's RMS at its rate.

The path's parameters are per rig (the packaged table ``bearingmodel/tables/rigs.csv``) and
estimated from measured records by :func:`~bearingmodel.measurement.fit_transfer_path`, on records
that are then not used to judge the model (notebook 13).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ._checks import check_choice, check_int, check_positive, check_real
from .constants import PAPER_DT, G

#: The stream of a case's measurement noise: spawned from its seed, apart from its slip's stream.
NOISE_STREAM = 1


#: The forms of the resonance: numerator of H(s) / g over (s^2 + 2 zeta w s + w^2), as (s^2, s, 1) coefficients.
KINDS = ("driven", "sprung")


@dataclass(frozen=True)
class TransferPath:
    """One resonance from the bearing force to the sensor's acceleration, and the sensor's noise.

    ``H(s) = g N(s) / (s^2 + 2 zeta w_r s + w_r^2)``, w_r = 2 pi f_r, with ``N(s) = s^2`` for the
    driven housing mode and ``N(s) = 2 zeta w_r s + w_r^2`` for the sprung mass (module docstring).

    Parameters
    ----------
    frequency : float
        The resonance frequency f_r [Hz].
    damping : float
        The damping ratio zeta [-], 0 < zeta < 1.
    gain : float
        The gain g [(m/s^2)/N]: 1/m_r for the driven mode, 1/housing mass for the sprung one.
    noise_density : float, optional
        The density of the additive white noise [(m/s^2)/sqrt(Hz)] (default 0: none).
    kind : str, optional
        ``"driven"`` (default) or ``"sprung"`` (:data:`~bearingmodel.measurement.KINDS`).

    Raises
    ------
    ValueError
        If a parameter is out of range.

    See Also
    --------
    bearingmodel.measurement.sensor_signal : Runs a simulated result through the path.
    bearingmodel.measurement.fit_transfer_path : Estimates one from a measured record.

    Examples
    --------
    >>> from bearingmodel.measurement import TransferPath
    >>> path = TransferPath(frequency=3000.0, damping=0.05, gain=0.25)
    >>> h = abs(path.frequency_response([300.0, 3000.0, 30000.0]))
    >>> print(" ".join(f"{v:.4f}" for v in h))
    0.0025 2.5000 0.2525
    >>> print(path.with_(kind="sprung").kind)
    sprung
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
        """Refuse a rate whose Nyquist frequency does not lie above the resonance.

        Parameters
        ----------
        fs : float
            The sample rate [Hz].
        what : str, optional
            The rate's name in the message (default ``"fs"``).

        Returns
        -------
        float
            ``fs``.

        Raises
        ------
        ValueError
            If ``fs`` is not positive or the resonance lies at or above ``fs / 2``.

        Examples
        --------
        >>> from bearingmodel.measurement import TransferPath
        >>> TransferPath(3000.0, 0.05, 0.25).check_rate(12000.0)
        12000.0
        """
        fs = check_positive(what, fs, " Hz")
        if self.frequency >= 0.5 * fs:
            raise ValueError(
                f"resonance frequency = {self.frequency:g} Hz lies at or above the Nyquist frequency "
                f"{0.5 * fs:g} Hz of {what} = {fs:g} Hz: allowed resonance < {0.5 * fs:g} Hz "
                "(or a higher rate)"
            )
        return fs

    def with_(self, **changes) -> "TransferPath":
        """A copy with the fields in ``changes`` replaced (dataclasses.replace).

        Parameters
        ----------
        **changes
            Fields and their new values.

        Returns
        -------
        TransferPath
            The new path, checked as the constructor checks.
        """
        return replace(self, **changes)

    def _numerator(self):
        w, z = 2.0 * math.pi * self.frequency, self.damping
        return (1.0, 0.0, 0.0) if self.kind == "driven" else (0.0, 2.0 * z * w, w * w)

    def frequency_response(self, f) -> np.ndarray:
        """``H(i 2 pi f)`` [(m/s^2)/N], complex, at the frequencies ``f`` [Hz].

        Parameters
        ----------
        f : array_like
            The frequencies [Hz].

        Returns
        -------
        numpy.ndarray
            The complex frequency response, the shape of ``f`` [(m/s^2)/N].

        Examples
        --------
        At the resonance the driven mode's response is g Q, Q = 1/(2 zeta):

        >>> from bearingmodel.measurement import TransferPath
        >>> print(f"{abs(TransferPath(3000.0, 0.05, 0.25).frequency_response(3000.0)):.3f}")
        2.500
        """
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
        """The sensor's acceleration [m/s^2] for the force ``force`` [N] sampled at ``fs`` [Hz].

        The resonator starts at rest at the first sample. With states q, q' of ``q'' + 2 zeta w q' +
        w^2 q = g F``, ``H = g (n2 s^2 + n1 s + n0) / (s^2 + 2 zeta w s + w^2)`` is ``n2 q'' + n1 q' + n0
        q``, that is ``(n0 - n2 w^2) q + (n1 - 2 zeta w n2) q' + n2 g F``. The state-space system is
        discretised with a first-order hold (scipy.signal.cont2discrete, ``"foh"``: exact for a force
        linear between samples) and run by scipy.signal.lfilter.

        Parameters
        ----------
        force : array_like
            The force on the housing [N], time along the last axis.
        fs : float
            The force's sample rate [Hz], whose Nyquist frequency must lie above the resonance.

        Returns
        -------
        numpy.ndarray
            The acceleration [m/s^2], the shape of ``force``.

        Raises
        ------
        ValueError
            If the resonance lies at or above ``fs / 2``.

        Examples
        --------
        A step of 1 N: the driven mode's acceleration jumps to about g, then rings down at f_r.

        >>> import numpy as np
        >>> from bearingmodel.measurement import TransferPath
        >>> a = TransferPath(3000.0, 0.05, 0.25).apply(np.ones(600), 60000.0)
        >>> print(f"{a.max():.3f} {abs(a[-1]):.3f}")
        0.242 0.000
        """
        w, z = 2.0 * math.pi * self.frequency, self.damping
        n2, n1, n0 = self._numerator()
        return self._run(force, fs, [n0 - n2 * w * w, n1 - 2.0 * z * w * n2], [n2 * self.gain])

    def displacement(self, force, fs: float) -> np.ndarray:
        """The driven housing mode's displacement z [m] (q itself: ``z'' + 2 zeta w z' + w^2 z = g F``).

        Parameters
        ----------
        force : array_like
            The force on the housing [N], time along the last axis.
        fs : float
            The force's sample rate [Hz].

        Returns
        -------
        numpy.ndarray
            The displacement [m], the shape of ``force``.

        Raises
        ------
        ValueError
            If the path's kind is not ``"driven"``, or the resonance lies at or above ``fs / 2``.

        Examples
        --------
        A constant force settles at the static deflection g F / w_r^2:

        >>> import numpy as np
        >>> from bearingmodel.measurement import TransferPath
        >>> path = TransferPath(3000.0, 0.5, 0.25)
        >>> z = path.displacement(np.ones(6000), 60000.0)
        >>> print(f"{z[-1] * (2 * np.pi * 3000.0) ** 2 / 0.25:.4f}")
        1.0000
        """
        if self.kind != "driven":
            raise ValueError(f"displacement is the driven mode's; this path's kind = {self.kind!r}")
        return self._run(force, fs, [1.0, 0.0], [0.0])


def sensor_dt(fs: float, max_dt: float | None = None) -> float:
    """The largest step [s] not above ``max_dt`` whose rate is a multiple of ``fs``.

    Parameters
    ----------
    fs : float
        The sensor's sample rate [Hz].
    max_dt : float, optional
        The longest step allowed [s] (default: the paper's, :data:`bearingmodel.constants.PAPER_DT`).

    Returns
    -------
    float
        The model's step [s], ``1 / (q fs)`` for the smallest integer q that makes it at most
        ``max_dt``.

    Examples
    --------
    >>> from bearingmodel.measurement import sensor_dt
    >>> dt = sensor_dt(12000.0)
    >>> print(f"{dt:.6g} {1 / dt:.0f}")
    1.66667e-05 60000
    """

    fs = check_positive("fs", fs, " Hz")
    max_dt = PAPER_DT if max_dt is None else check_positive("max_dt", max_dt, " s")
    return 1.0 / (fs * math.ceil(1.0 / (fs * max_dt) - 1e-9))


def housing_force(result, axis=0.0) -> np.ndarray:
    """The dynamic force on the housing along an axis, the rotor's inertia projected [N], shape (cases, samples).

    Eq. (10): the balls' forces plus the damper's are ``W - M x''`` along the load line (and ``-M y''``
    across it); the constant W is left out. A sensor whose axis makes the angle ``axis`` with the
    load line reads the projection ``-M (x'' cos(axis) + y'' sin(axis))``; on the load line
    (``axis = 0``, the default) that is ``-M x''`` and only ``ax`` is needed.

    Parameters
    ----------
    result : bearingmodel.model.results.Result
        A simulated result that kept the acceleration ``ax`` (and ``ay`` for an axis off the load line).
    axis : float or array_like, default 0.0
        The sensor axis's angle from the load line [rad], in the defects' angular sense, one value or
        one per case, in [-2 pi, 2 pi].

    Returns
    -------
    numpy.ndarray
        The force [N], shape (cases, samples).

    Raises
    ------
    ValueError
        If ``result`` did not keep ``ax`` (or ``ay`` where an axis is off the load line), or ``axis``
        has the wrong shape or is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.measurement import housing_force, sensor_dt
    >>> result = bm.simulate(bm.load_rig(), t_end=0.05, dt=sensor_dt(12000.0), outputs=("ax", "ay"))
    >>> print(housing_force(result).shape)
    (1, 3001)
    >>> import math, numpy as np
    >>> bool(np.allclose(housing_force(result, math.pi / 2), -result.rig.mass * result.ay))
    True
    """
    if result.ax is None:
        raise ValueError("result must keep the acceleration 'ax' (simulate with outputs including 'ax')")
    B = result.ax.shape[0]
    if np.ndim(axis) > 1 or np.size(axis) not in (1, B):
        raise ValueError(f"axis must be one value or one per case ({B}); got shape {np.shape(axis)}")
    angles = [check_real("axis", a, lo=-2.0 * math.pi, hi=2.0 * math.pi, unit=" rad") for a in np.ravel(axis)]
    if all(a == 0.0 for a in angles):
        return -result.rig.mass * result.ax
    if result.ay is None:
        raise ValueError(
            "a sensor axis off the load line needs the acceleration 'ay' (simulate with outputs ('ax', 'ay'))"
        )
    a = np.asarray(angles, float)[:, None] if len(angles) == B else np.asarray(angles[0])
    return -result.rig.mass * (result.ax * np.cos(a) + result.ay * np.sin(a))


def _factor(model_fs: float, fs: float) -> int:
    q = model_fs / fs
    if abs(q - round(q)) > 1e-6 * q or round(q) < 1:
        raise ValueError(
            f"fs = {fs:g} Hz: the model's sample rate {model_fs:.6g} Hz must be an integer multiple of it; "
            f"simulate with dt = sensor_dt({fs:g}) = {sensor_dt(fs):.6g} s"
        )
    return int(round(q))


def resample_to(x, model_fs: float, fs: float) -> np.ndarray:
    """``x`` (last axis, sampled at ``model_fs``) at ``fs``: anti-aliasing FIR and decimation.

    scipy.signal.resample_poly (a polyphase FIR low-pass, Kaiser window); the first sample stays at
    t = 0, and ``ceil(N / q)`` samples are kept, q = ``model_fs / fs``.

    Parameters
    ----------
    x : array_like
        The signal, time along the last axis.
    model_fs : float
        Its sample rate [Hz], an integer multiple of ``fs``.
    fs : float
        The rate wanted [Hz].

    Returns
    -------
    numpy.ndarray
        ``x`` at ``fs`` (``x`` itself, as floats, if the rates are equal).

    Raises
    ------
    ValueError
        If ``model_fs`` is not an integer multiple of ``fs``.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.measurement import resample_to
    >>> x = np.sin(2 * np.pi * 100 * np.arange(6000) / 60000.0)
    >>> y = resample_to(x, 60000.0, 12000.0)
    >>> print(y.size, f"{y[1:-10].max():.3f}")
    1200 1.000
    """
    from scipy import signal

    q = _factor(model_fs, fs)
    return np.asarray(x, float) if q == 1 else signal.resample_poly(x, 1, q, axis=-1)


def output_times(t, model_fs: float, fs: float, t_discard: float = 0.0) -> np.ndarray:
    """The sample times [s] of :func:`sensor_signal` for a run sampled at ``t`` (rate ``model_fs``).

    Every q-th sample time (q = ``model_fs / fs``), those from ``t_discard`` on.

    Parameters
    ----------
    t : array_like
        The run's sample times [s].
    model_fs : float
        The run's sample rate [Hz], an integer multiple of ``fs``.
    fs : float
        The sensor's sample rate [Hz].
    t_discard : float, optional
        The start-up time dropped [s] (default 0), below the last sample time.

    Returns
    -------
    numpy.ndarray
        The sensor's sample times [s].

    Raises
    ------
    ValueError
        If ``model_fs`` is not an integer multiple of ``fs`` or ``t_discard`` is out of range.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.measurement import output_times
    >>> t = output_times(np.arange(13) / 60000.0, 60000.0, 12000.0, t_discard=1e-4)
    >>> print(" ".join(f"{v * 1e3:.4f}" for v in t))
    0.1667
    """
    t = np.asarray(t)[:: _factor(model_fs, fs)]
    t0 = check_real("t_discard", t_discard, lo=0.0, hi=float(t[-1]), hi_open=True, unit=" s")
    return t[t >= t0 - 1e-12 * max(1.0, t0)]


def noise(seed: int, n: int, rms: float) -> np.ndarray:
    """White Gaussian noise of RMS ``rms`` [m/s^2], ``n`` samples, from the case seed's noise stream.

    The stream is spawned from ``seed`` with the key :data:`~bearingmodel.measurement.NOISE_STREAM`,
    apart from the stream of the case's slip: the same seed, the same noise.

    Parameters
    ----------
    seed : int
        The case's seed, at least 0.
    n : int
        The number of samples.
    rms : float
        The noise's RMS (standard deviation) [m/s^2].

    Returns
    -------
    numpy.ndarray
        ``n`` samples [m/s^2].

    Examples
    --------
    >>> from bearingmodel.measurement import noise
    >>> print(" ".join(f"{v:.3f}" for v in noise(3, 4, 1.0)))
    -1.298 0.075 0.253 0.338
    """
    seed = check_int("seed", seed, lo=0)
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(NOISE_STREAM,))))
    return rms * rng.standard_normal(n)


def path_variables(paths) -> dict:
    """The parameters of one transfer path per case, as the Dataset variables on ``case`` that
    :func:`~bearingmodel.measurement.sensor_signal` returns for them: ``resonance`` [Hz],
    ``damping_ratio`` and ``gain`` [1/kg].

    Parameters
    ----------
    paths : sequence of TransferPath
        One path per case.

    Returns
    -------
    dict
        ``{name: ("case", values, attrs)}``, for ``xarray.Dataset``.

    Examples
    --------
    >>> from bearingmodel.measurement import TransferPath, path_variables
    >>> v = path_variables([TransferPath(3000.0, 0.05, 0.25), TransferPath(9000.0, 0.03, 0.01)])
    >>> print(v["resonance"][1], v["resonance"][2]["units"])
    [3000.0, 9000.0] Hz
    """
    return {
        "resonance": ("case", [p.frequency for p in paths], {"units": "Hz", "long_name": "the path's resonance"}),
        "damping_ratio": ("case", [p.damping for p in paths], {"units": "1", "long_name": "the path's damping ratio"}),
        "gain": ("case", [p.gain for p in paths], {"units": "1/kg", "long_name": "the path's gain"}),
    }


def acceleration_name(axis) -> str:
    """The long name of the sensor's acceleration for sensor axes ``axis`` [rad] (one or one per
    case): along the load line where every axis is 0, else along the sensor's axis.

    Examples
    --------
    >>> from bearingmodel.measurement import acceleration_name
    >>> acceleration_name(0.0), acceleration_name([0.0, 0.5])
    ('sensor acceleration along the load line', "sensor acceleration along the sensor's axis")
    """
    return "sensor acceleration along the " + ("load line" if np.all(np.asarray(axis) == 0.0) else "sensor's axis")


def sensor_signal(
    result,
    path,
    fs: float,
    *,
    snr_db: float | None = None,
    noise_density=None,
    t_discard: float = 0.0,
    defect_slots: int | None = None,
    axis=0.0,
):
    """The accelerometer's signal of every case of ``result`` at the rate ``fs`` [Hz], as a Dataset.

    The chain of the module docstring: :func:`~bearingmodel.measurement.housing_force`,
    :meth:`~bearingmodel.measurement.TransferPath.apply` at the model's rate,
    :func:`~bearingmodel.measurement.resample_to` ``fs``, then each case's noise. The path is run
    from the start of the run, its start-up transient still in it, and the first ``t_discard`` [s]
    dropped at the end (after the noise is drawn, so that a case's noise does not depend on how much
    is dropped). The noise has density ``path.noise_density`` unless ``noise_density`` or ``snr_db``
    is given; each case's noise comes from its own ``seed``
    (:func:`~bearingmodel.measurement.noise`).

    Parameters
    ----------
    result : bearingmodel.model.results.Result
        From :func:`~bearingmodel.model.dynamics.simulate` with ``ax`` kept and ``dt =
        sensor_dt(fs)`` (:func:`~bearingmodel.measurement.sensor_dt`).
    path : TransferPath or sequence of TransferPath
        The transfer path, or one per case (an ensemble whose members carry their own fitted path).
    fs : float
        The sensor's sample rate [Hz].
    snr_db : float, optional
        The signal-to-noise ratio, RMS of the noiseless signal over the noise's, in dB (-60 to 200).
    noise_density : float or array_like, optional
        The noise density [(m/s^2)/sqrt(Hz)], one value or one per case.
    t_discard : float, optional
        The start-up time dropped [s] (default 0).
    defect_slots : int, optional
        The number of defect slots of the cases' coordinates, as in
        :meth:`~bearingmodel.model.results.Result.to_xarray`.
    axis : float or array_like, optional
        The sensor axis's angle from the load line [rad], one value or one per case
        (:func:`~bearingmodel.measurement.housing_force`; default 0, the load line).

    Returns
    -------
    xarray.Dataset
        ``acceleration`` [m/s^2] and ``acceleration_g`` [g] on (case, time), ``noiseless`` [m/s^2]
        and ``noise_rms`` [m/s^2] per case, with the cases' coordinates of
        :meth:`~bearingmodel.model.results.Result.to_xarray`; the path's parameters in the
        attributes, or, for one path per case, as the variables ``resonance``, ``damping_ratio``
        and ``gain`` on case.

    Raises
    ------
    ValueError
        If both ``snr_db`` and ``noise_density`` are given, a value is out of range, the model's rate
        is not an integer multiple of ``fs``, or ``result`` did not keep ``ax``.

    See Also
    --------
    bearingmodel.measurement.sensor_dt : The model step to simulate with.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.measurement import TransferPath, sensor_dt, sensor_signal
    >>> case = bm.Case(defects=(bm.Defect(position=0.0, width=1e-3),))
    >>> result = bm.simulate(bm.load_rig(), case, t_end=0.05, dt=sensor_dt(12000.0))
    >>> path = TransferPath(3000.0, 0.05, 0.25, noise_density=1e-3)
    >>> ds = sensor_signal(result, path, 12000.0, t_discard=0.01)
    >>> print(dict(ds.sizes), f"{float(ds.noise_rms[0]):.4f}", ds.acceleration.attrs["units"])
    {'case': 1, 'time': 481, 'defect': 1} 0.0775 m/s^2
    """
    import xarray as xr

    B = len(result.cases)
    paths = None
    if not isinstance(path, TransferPath):
        paths = list(path)
        if len(paths) != B or not all(isinstance(p, TransferPath) for p in paths):
            raise ValueError(f"path must be a TransferPath or one per case ({B}); got {len(paths)} items")
        for p in paths:
            p.check_rate(fs, "fs")
    else:
        path.check_rate(fs, "fs")
    if snr_db is not None and noise_density is not None:
        raise ValueError("give snr_db or noise_density, not both")
    if snr_db is not None:
        snr_db = check_real("snr_db", snr_db, lo=-60.0, hi=200.0, unit=" dB")
    if noise_density is not None and (np.ndim(noise_density) > 1 or np.size(noise_density) not in (1, B)):
        raise ValueError(f"noise_density must be one value or one per case ({B}); got shape {np.shape(noise_density)}")
    if noise_density is not None:
        density = [
            check_real("noise_density", v, lo=0.0, unit=" (m/s^2)/sqrt(Hz)")
            for v in np.broadcast_to(noise_density, (B,))
        ]
    else:
        density = [p.noise_density for p in paths] if paths is not None else np.broadcast_to(path.noise_density, (B,))
    model_fs = result.sample_rate
    q = _factor(model_fs, fs)
    force = housing_force(result, axis)
    if paths is None:
        clean = resample_to(path.apply(force, model_fs), model_fs, fs)
    else:
        clean = resample_to(np.stack([p.apply(f, model_fs) for p, f in zip(paths, force)]), model_fs, fs)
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
    if paths is None:
        path_attrs, path_vars = (
            {"resonance_Hz": path.frequency, "damping_ratio": path.damping, "gain_per_kg": path.gain},
            {},
        )
    else:
        path_attrs = {}
        path_vars = path_variables(paths)
    ds = xr.Dataset(
        {
            "acceleration": (
                ("case", "time"),
                out,
                {
                    "units": "m/s^2",
                    "long_name": acceleration_name(axis),
                },
            ),
            "acceleration_g": (("case", "time"), out / G, {"units": "g", "long_name": "the same in g (9.80665 m/s^2)"}),
            "noiseless": (("case", "time"), clean, {"units": "m/s^2", "long_name": "before the noise"}),
            "noise_rms": ("case", level, {"units": "m/s^2", "long_name": "RMS of the added noise"}),
        }
        | path_vars,
        coords=coords,
        attrs=cases.attrs
        | {
            "sample_rate_Hz": float(fs),
            **path_attrs,
            "chain": "force -M x'' -> one housing mode (bearingmodel.measurement) -> resample_poly -> white noise",
        },
    )
    return ds.sel(time=output_times(result.t, model_fs, fs, t_discard))


def fit_transfer_path(
    force, model_fs: float, measured, fs: float, band, kind: str = "driven", smooth_hz: float = 200.0
):
    """A :class:`TransferPath` (no noise) of form ``kind`` estimated from a model force and a measured record.

    ``|H(f)|^2`` is estimated as ``S_meas(f) / S_F(f)``, the measured acceleration's power spectral
    density over the model force's (Welch, 25 Hz bins, same segments; the force resampled to ``fs``
    first) in the ``band``, smoothed over ``smooth_hz`` (an odd number of bins, centred). f_r and
    zeta: the least-squares fit of the mode's ``|H|^2`` to that estimate on a linear scale
    (scipy.optimize.least_squares), so that the bins that carry the power decide them. g: the band's
    power matched, ``sum |H|^2 S_F = sum S_meas`` over the band, because the power in the band is
    what the RMS and the envelope are made of. The measured record must not be one the fitted path is
    then judged on.

    Parameters
    ----------
    force : array_like
        The model's force on the housing [N] (:func:`~bearingmodel.measurement.housing_force`), 1-D.
    model_fs : float
        Its sample rate [Hz], an integer multiple of ``fs``.
    measured : array_like
        The measured acceleration [m/s^2], 1-D.
    fs : float
        Its sample rate [Hz].
    band : tuple of float
        ``(f_lo, f_hi)`` [Hz], increasing, below ``fs / 2``: where the fit is made.
    kind : str, optional
        ``"driven"`` (default) or ``"sprung"``.
    smooth_hz : float, optional
        The width the estimate is smoothed over [Hz] (default 200).

    Returns
    -------
    path : TransferPath
        The fitted path, without noise.
    freq : numpy.ndarray
        The frequencies of the estimate within the band [Hz].
    h2 : numpy.ndarray
        The estimated ``|H|^2`` [((m/s^2)/N)^2].

    Raises
    ------
    ValueError
        If ``kind`` or ``band`` is not allowed, or the rates are not integer multiples.

    Examples
    --------
    The path recovered from white noise run through a known one:

    >>> import numpy as np
    >>> from bearingmodel.measurement import TransferPath, fit_transfer_path, resample_to
    >>> rng = np.random.default_rng(0)
    >>> force = rng.standard_normal(120000)
    >>> measured = resample_to(TransferPath(3000.0, 0.05, 0.25).apply(force, 60000.0), 60000.0, 12000.0)
    >>> path, f, h2 = fit_transfer_path(force, 60000.0, measured, 12000.0, (1000.0, 5000.0))
    >>> print(f"{path.frequency:.0f} {path.damping:.3f} {path.gain:.3f}")
    2997 0.058 0.267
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


def noise_density_of(signal_, fs: float, band=None) -> float:
    """The white-noise density [(m/s^2)/sqrt(Hz)] of a record's background.

    Without ``band``, a fault-free record's RMS (the mean removed) spread evenly over 0..fs/2,
    ``RMS / sqrt(fs / 2)``, so that noise of this density has the record's RMS at its rate. With
    ``band``, the square root of the record's mean one-sided power spectral density over the band
    (scipy.signal.welch, Hann window, segments of up to 4096 samples; the bins at 0 and fs/2, which a
    one-sided spectrum does not double, left out): the density of a white floor read where the
    record holds nothing else, so that a faulty record can give it from a band its fault does not
    reach. For white noise the two agree (to the estimate's scatter).

    Parameters
    ----------
    signal_ : array_like
        The record [m/s^2].
    fs : float
        Its sample rate [Hz].
    band : (float, float or None), optional
        The band [Hz] read, ``0 <= lo < hi <= fs/2``; ``hi`` None: up to fs/2.

    Returns
    -------
    float
        The density [(m/s^2)/sqrt(Hz)].

    Raises
    ------
    ValueError
        If ``fs`` is not positive, or, with ``band``, the band is not within 0..fs/2 with at least
        one of the spectrum's bins in it or the record is not one array of at least 8 samples.

    Examples
    --------
    Ten seconds of white noise of RMS 0.5 at 12 kHz: the density 0.5 / sqrt(6000) = 0.006455, read
    from its whole RMS and from its upper half-band:

    >>> import numpy as np
    >>> from bearingmodel.measurement import noise_density_of
    >>> x = 0.5 * np.random.default_rng(0).standard_normal(120000)
    >>> print(f"{noise_density_of(x, 12000.0):.5f}, {noise_density_of(x, 12000.0, band=(3000.0, None)):.5f}")
    0.00646, 0.00648
    """
    x = np.asarray(signal_, float)
    fs = check_positive("fs", fs, " Hz")
    if band is None:
        return float(np.sqrt(np.mean((x - x.mean()) ** 2)) / math.sqrt(0.5 * fs))
    from scipy import signal

    if np.ndim(band) != 1 or len(band) != 2:
        raise ValueError(
            f"band must be (lo, hi) in Hz with 0 <= lo < hi <= fs/2 = {0.5 * fs:g} Hz (hi None: fs/2); got {band!r}"
        )
    lo = check_real("band[0]", band[0], lo=0.0, hi=0.5 * fs, hi_open=True, unit=" Hz")
    hi = 0.5 * fs if band[1] is None else check_real("band[1]", band[1], lo=lo, hi=0.5 * fs, lo_open=True, unit=" Hz")
    if x.ndim != 1 or x.size < 8:
        raise ValueError(f"signal_ must be one record of at least 8 samples to read a band of; got shape {x.shape}")
    f, p = signal.welch(x, fs, nperseg=min(x.size, 4096))
    # the bins at 0 and fs/2, which a one-sided spectrum does not double, are left out
    sel = (f >= lo) & (f <= hi) & (f > 0.0) & (f < 0.5 * fs)
    if not sel.any():
        raise ValueError(f"band = ({lo:g}, {hi:g}) Hz holds none of the spectrum's bins (spacing {f[1]:g} Hz)")
    return float(np.sqrt(np.mean(p[sel])))
