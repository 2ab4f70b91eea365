"""Internal speeds and characteristic defect frequencies (paper Eqs. 1-3; Harris ch. 8).

Outer race fixed, inner race turning with the shaft at omega_s, no slip. With
gamma' = D cos(alpha) / d_m:

* cage, Eq. (2): omega_c = omega_s (1 - gamma') / 2
* ball spin about its own axis, Eq. (3): omega_R = omega_s d_m / (2 D) (1 - gamma'^2)

Eq. (3) of the paper writes n_s (rpm) beside an angular velocity; here every speed is rad/s and
every frequency Hz, consistently. The defect frequencies follow from the same two speeds:
FTF = omega_c / 2 pi, BPFO = Z FTF, BPFI = Z (f_s - FTF), BSF = omega_R / 2 pi.

A :class:`SpeedProfile` (constant, linear ramp, sinusoidal fluctuation, tachometer samples) gives
the shaft angle theta_s(t), the exact integral of omega_s(t); the cage and spin angles follow in the
ratios of Eqs. (2)-(3). The solver reads these angles at every step instead of omega_c t.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import check_positive, check_real
from .bearing import Bearing


def _gamma(bearing: Bearing) -> float:
    return bearing.ball_diameter * math.cos(bearing.contact_angle) / bearing.pitch_diameter


def cage_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Cage (ball-set) angular velocity omega_c [rad/s], Eq. (2).

    omega_c = omega_s (1 - gamma') / 2 with gamma' = D cos(alpha) / d_m: outer race fixed, inner
    race turning with the shaft, no slip.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha).
    shaft_speed : float
        Shaft speed omega_s [rad/s], > 0.

    Returns
    -------
    float
        omega_c [rad/s].

    Raises
    ------
    ValueError
        If ``shaft_speed`` is not positive.

    See Also
    --------
    bearingmodel.model.kinematics.defect_frequencies : The frequencies that follow from it.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> round(bm.cage_speed(rig.bearing, rig.shaft_speed), 3)
    100.106
    """
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    return 0.5 * ws * (1.0 - _gamma(bearing))


def ball_spin_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Ball angular velocity about its own axis omega_R [rad/s], Eq. (3) in consistent units.

    omega_R = omega_s d_m / (2 D) (1 - gamma'^2), gamma' = D cos(alpha) / d_m. The paper's Eq. (3)
    writes n_s (rpm) beside an angular velocity; here both are rad/s.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha).
    shaft_speed : float
        Shaft speed omega_s [rad/s], > 0.

    Returns
    -------
    float
        omega_R [rad/s].

    Raises
    ------
    ValueError
        If ``shaft_speed`` is not positive.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> round(bm.ball_spin_speed(rig.bearing, rig.shaft_speed), 2)
    592.32
    """
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    g = _gamma(bearing)
    return 0.5 * ws * bearing.pitch_diameter / bearing.ball_diameter * (1.0 - g * g)


@dataclass(frozen=True)
class DefectFrequencies:
    """Characteristic frequencies [Hz] at one shaft speed.

    Made by :func:`defect_frequencies`: FTF = omega_c / 2 pi, BPFO = Z FTF, BPFI = Z (f_s - FTF),
    BSF = omega_R / 2 pi (Eqs. 1-3).

    Parameters
    ----------
    shaft : float
        Shaft frequency f_s [Hz].
    ftf : float
        Fundamental train (cage) frequency FTF [Hz].
    bpfo : float
        Ball pass frequency of the outer race BPFO [Hz].
    bpfi : float
        Ball pass frequency of the inner race BPFI [Hz].
    bsf : float
        Ball spin frequency BSF [Hz].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> f = bm.defect_frequencies(rig.bearing, rig.shaft_speed)
    >>> print(f"{f.bpfo:.2f} {f.bpfi:.2f} {f.two_bsf:.2f} Hz")
    143.39 216.61 188.54 Hz
    """

    shaft: float
    ftf: float
    bpfo: float
    bpfi: float
    bsf: float

    @property
    def two_bsf(self) -> float:
        """Twice the ball spin frequency, 2 x BSF [Hz]: a ball defect meets both races every spin turn."""
        return 2.0 * self.bsf

    def orders(self) -> dict[str, float]:
        """Return the frequencies as multiples of the shaft frequency (CWRU publishes these).

        Returns
        -------
        dict of str to float
            ``"FTF"``, ``"BPFO"``, ``"BPFI"``, ``"BSF"`` and ``"2xBSF"`` divided by f_s [-].

        Examples
        --------
        >>> import bearingmodel as bm
        >>> rig = bm.load_rig()
        >>> orders = bm.defect_frequencies(rig.bearing, rig.shaft_speed).orders()
        >>> {k: round(v, 4) for k, v in orders.items()}
        {'FTF': 0.3983, 'BPFO': 3.5848, 'BPFI': 5.4152, 'BSF': 2.3567, '2xBSF': 4.7135}
        """
        return {
            "FTF": self.ftf / self.shaft,
            "BPFO": self.bpfo / self.shaft,
            "BPFI": self.bpfi / self.shaft,
            "BSF": self.bsf / self.shaft,
            "2xBSF": self.two_bsf / self.shaft,
        }


def defect_frequencies(bearing: Bearing, shaft_speed: float) -> DefectFrequencies:
    """Characteristic defect frequencies FTF, BPFO, BPFI and BSF [Hz] at one shaft speed.

    From the cage and ball-spin speeds of Eqs. (2)-(3) (no slip): FTF = omega_c / 2 pi,
    BPFO = Z FTF, BPFI = Z (f_s - FTF), BSF = omega_R / 2 pi.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha, Z).
    shaft_speed : float
        Shaft speed omega_s [rad/s], > 0.

    Returns
    -------
    DefectFrequencies
        The shaft frequency and the four characteristic frequencies [Hz].

    Raises
    ------
    ValueError
        If ``shaft_speed`` is not positive.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> f = bm.defect_frequencies(rig.bearing, rig.shaft_speed)
    >>> print(f"f_s {f.shaft:.1f}, FTF {f.ftf:.3f}, BPFO {f.bpfo:.2f}, BPFI {f.bpfi:.2f}, BSF {f.bsf:.2f} Hz")
    f_s 40.0, FTF 15.932, BPFO 143.39, BPFI 216.61, BSF 94.27 Hz
    """
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    fs = ws / (2.0 * math.pi)
    ftf = cage_speed(bearing, ws) / (2.0 * math.pi)
    Z = bearing.n_balls
    return DefectFrequencies(
        shaft=fs, ftf=ftf, bpfo=Z * ftf, bpfi=Z * (fs - ftf), bsf=ball_spin_speed(bearing, ws) / (2.0 * math.pi)
    )


# ----------------------------------------------------------------------------------------------
# Speed profiles: the shaft, cage and ball-spin angles at every step
# ----------------------------------------------------------------------------------------------
#: Columns of the angle table a profile gives the kernel (:meth:`SpeedProfile.angles`): the frame a
#: defect moves with is one of the first three (fixed in space: outer race; shaft: inner race;
#: ball spin: rolling element), the last places the balls.
FRAMES = {"fixed": 0, "shaft": 1, "spin": 2}
#: Row of the angle table that holds the cage angle, which places the balls.
CAGE = 3


def speed_ratios(bearing: Bearing) -> tuple[float, float]:
    """Cage and ball-spin speeds per unit shaft speed: Eqs. (2) and (3), no slip.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha).

    Returns
    -------
    tuple of float
        (omega_c / omega_s, omega_R / omega_s) [-].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.kinematics import speed_ratios
    >>> [round(r, 4) for r in speed_ratios(bm.load_bearing())]
    [0.3983, 2.3567]
    """
    g = _gamma(bearing)
    return 0.5 * (1.0 - g), 0.5 * bearing.pitch_diameter / bearing.ball_diameter * (1.0 - g * g)


class SpeedProfile:
    """Shaft speed omega_s(t) [rad/s] and its exact integral, the shaft angle theta_s(t) [rad].

    The base class of the speed profiles; it takes no parameters. Subclasses give :meth:`speed` and
    :meth:`shaft_angle` in closed form. Without slip the cage and the ball spin turn in fixed ratios
    to the shaft (Eqs. 2-3), so their angles are those ratios times theta_s(t); :meth:`angles`
    returns the table the kernel reads, one column per time.

    See Also
    --------
    ConstantSpeed, LinearRamp, SinusoidalSpeed, TachometerSpeed

    Examples
    --------
    >>> import bearingmodel as bm
    >>> profile = bm.LinearRamp(start=100.0, end=200.0, duration=1.0)
    >>> isinstance(profile, bm.SpeedProfile), profile.kind
    (True, 'ramp')
    >>> print(profile.angles(bm.load_bearing(), [1.0]).round(3).ravel())
    [  0.    150.    353.512  59.746]
    """

    kind = "profile"

    def speed(self, t):
        """Shaft speed omega_s(t) [rad/s] at the times ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            omega_s [rad/s], the shape of ``t``.
        """
        raise NotImplementedError

    def shaft_angle(self, t):
        """Shaft angle theta_s(t) [rad], the exact integral of omega_s from 0 to ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            theta_s [rad], the shape of ``t``.
        """
        raise NotImplementedError

    def check_covers(self, t_end: float) -> None:
        """Refuse a run longer than the profile is defined for (only sampled profiles end).

        Parameters
        ----------
        t_end : float
            End of the run [s].

        Raises
        ------
        ValueError
            If the profile ends before ``t_end``.
        """

    def mean_speed(self, t_end: float) -> float:
        """Mean shaft speed over [0, t_end], theta_s(t_end) / t_end [rad/s].

        Parameters
        ----------
        t_end : float
            End of the interval [s], > 0.

        Returns
        -------
        float
            The mean speed [rad/s].
        """
        return float(self.shaft_angle(np.array([t_end]))[0]) / t_end

    def angles(self, bearing: Bearing, t) -> np.ndarray:
        """Angles [rad] at the times ``t``: the table the kernel reads.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing, for the ratios of Eqs. (2)-(3).
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            Shape (4, len(t)): the rows are the fixed frame (0), the shaft, the ball spin and the
            cage angle (:data:`FRAMES`, :data:`CAGE`).
        """
        t = np.asarray(t, float)
        rc, rr = speed_ratios(bearing)
        out = np.empty((4, t.size))
        out[0] = 0.0
        out[1] = self.shaft_angle(t)
        np.multiply(rr, out[1], out=out[2])
        np.multiply(rc, out[1], out=out[CAGE])
        return out


@dataclass(frozen=True)
class ConstantSpeed(SpeedProfile):
    """Constant shaft speed: theta_s = omega_s t (the paper's case).

    Parameters
    ----------
    speed_value : float
        Shaft speed omega_s [rad/s], > 0.

    Raises
    ------
    ValueError
        If ``speed_value`` is not positive.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> p = bm.ConstantSpeed(250.0)
    >>> print(p.shaft_angle([0.0, 0.1]), p.mean_speed(1.0))
    [ 0. 25.] 250.0
    """

    speed_value: float
    kind = "constant"

    def __post_init__(self):
        check_positive("speed", self.speed_value, " rad/s")

    def speed(self, t):
        """Shaft speed [rad/s] at the times ``t`` [s]: ``speed_value`` everywhere.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            omega_s [rad/s], the shape of ``t``.
        """
        return np.full(np.shape(t), self.speed_value)

    def shaft_angle(self, t):
        """Shaft angle omega_s t [rad] at the times ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            theta_s [rad], the shape of ``t``.
        """
        return self.speed_value * np.asarray(t, float)

    def mean_speed(self, t_end: float) -> float:
        """Mean shaft speed [rad/s]: ``speed_value`` whatever ``t_end``.

        Parameters
        ----------
        t_end : float
            End of the interval [s].

        Returns
        -------
        float
            omega_s [rad/s].
        """
        return float(self.speed_value)

    def angles(self, bearing: Bearing, t) -> np.ndarray:
        """Angles [rad] at the times ``t``, each its speed (Eqs. 2-3) times t.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing, for the speeds of Eqs. (2)-(3).
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            Shape (4, len(t)): fixed frame (0), shaft, ball spin and cage angle.
        """
        # Each angle is its speed times t (Eqs. 2-3 evaluated first), so the cage angle is bit for bit
        # omega_c t, the paper's constant-speed cage angle.
        t = np.asarray(t, float)
        out = np.empty((4, t.size))
        out[0] = 0.0
        np.multiply(self.speed_value, t, out=out[1])
        np.multiply(ball_spin_speed(bearing, self.speed_value), t, out=out[2])
        np.multiply(cage_speed(bearing, self.speed_value), t, out=out[CAGE])
        return out


@dataclass(frozen=True)
class LinearRamp(SpeedProfile):
    """Shaft speed that rises (or falls) linearly from ``start`` to ``end`` over ``duration``, then stays.

    theta_s = start t + (end - start) t^2 / (2 duration) for t <= duration, and grows at ``end``
    after it.

    Parameters
    ----------
    start : float
        Speed at t = 0 [rad/s], > 0.
    end : float
        Speed from t = ``duration`` on [rad/s], > 0.
    duration : float
        Length of the ramp [s], > 0.

    Raises
    ------
    ValueError
        If a value is not positive.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> ramp = bm.LinearRamp(start=100.0, end=200.0, duration=1.0)
    >>> print(ramp.speed([0.0, 0.5, 2.0]), ramp.shaft_angle([0.5, 1.0, 2.0]))
    [100. 150. 200.] [ 62.5 150.  350. ]
    """

    start: float
    end: float
    duration: float
    kind = "ramp"

    def __post_init__(self):
        check_positive("start", self.start, " rad/s")
        check_positive("end", self.end, " rad/s")
        check_positive("duration", self.duration, " s")

    def speed(self, t):
        """Shaft speed omega_s(t) [rad/s] at the times ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            omega_s [rad/s], the shape of ``t``.
        """
        t = np.asarray(t, float)
        return self.start + (self.end - self.start) * np.clip(t / self.duration, 0.0, 1.0)

    def shaft_angle(self, t):
        """Shaft angle theta_s(t) [rad], the exact integral of the speed from 0 to ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            theta_s [rad], the shape of ``t``.
        """
        t = np.asarray(t, float)
        a = (self.end - self.start) / self.duration
        tr = np.minimum(t, self.duration)
        return self.start * tr + 0.5 * a * tr * tr + self.end * np.maximum(t - self.duration, 0.0)


@dataclass(frozen=True)
class SinusoidalSpeed(SpeedProfile):
    """Sinusoidal speed fluctuation, omega_s = mean + amplitude sin(2 pi frequency t + phase).

    theta_s = mean t + amplitude / (2 pi f) [cos(phase) - cos(2 pi f t + phase)].

    Parameters
    ----------
    mean : float
        Mean shaft speed [rad/s], > 0.
    amplitude : float
        Amplitude of the fluctuation [rad/s], in [0, mean): below ``mean`` so that the shaft never
        stops or turns back.
    frequency : float
        Frequency f of the fluctuation [Hz], > 0.
    phase : float, default 0.0
        Phase at t = 0 [rad].

    Raises
    ------
    ValueError
        If a value is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> p = bm.SinusoidalSpeed(mean=250.0, amplitude=10.0, frequency=5.0)
    >>> print(p.speed([0.0, 0.05]), p.shaft_angle([0.2]), p.mean_speed(0.2))
    [250. 260.] [50.] 250.0
    """

    mean: float
    amplitude: float
    frequency: float
    phase: float = 0.0
    kind = "sinusoidal"

    def __post_init__(self):
        m = check_positive("mean", self.mean, " rad/s")
        check_real("amplitude", self.amplitude, lo=0.0, hi=m, hi_open=True, unit=" rad/s")
        check_positive("frequency", self.frequency, " Hz")
        check_real("phase", self.phase, unit=" rad")

    def speed(self, t):
        """Shaft speed omega_s(t) [rad/s] at the times ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            omega_s [rad/s], the shape of ``t``.
        """
        return self.mean + self.amplitude * np.sin(2.0 * math.pi * self.frequency * np.asarray(t, float) + self.phase)

    def shaft_angle(self, t):
        """Shaft angle theta_s(t) [rad], the exact integral of the speed from 0 to ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            theta_s [rad], the shape of ``t``.
        """
        w = 2.0 * math.pi * self.frequency
        t = np.asarray(t, float)
        return self.mean * t + self.amplitude / w * (math.cos(self.phase) - np.cos(w * t + self.phase))


@dataclass(frozen=True, eq=False)
class TachometerSpeed(SpeedProfile):
    """Shaft speed sampled by a tachometer, linear between samples.

    The angle is the exact integral of the piecewise-linear speed (the trapezoidal sums, and a
    quadratic inside each interval). The profile ends at the last sample: a run must not be longer
    (:meth:`check_covers`). Compared by identity (it holds arrays).

    Parameters
    ----------
    times : array_like
        Sample times [s], 1-D, at least two, starting at 0 and strictly increasing.
    speeds : array_like
        Shaft speed at each sample [rad/s], > 0 (the model has no reversal or standstill).

    Raises
    ------
    ValueError
        If the samples are not finite, not of the same length >= 2, the times do not start at 0 or
        do not increase, or a speed is not positive.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> tach = bm.TachometerSpeed(times=[0.0, 1.0, 2.0], speeds=[100.0, 200.0, 200.0])
    >>> print(tach.speed([0.5, 1.5]), tach.shaft_angle([1.0, 2.0]), tach.mean_speed(2.0))
    [150. 200.] [150. 350.] 175.0
    """

    times: np.ndarray
    speeds: np.ndarray
    kind = "tachometer"

    def __post_init__(self):
        t = np.asarray(self.times, float)
        w = np.asarray(self.speeds, float)
        if t.ndim != 1 or w.shape != t.shape or t.size < 2:
            raise ValueError(
                f"times and speeds must be 1-D arrays of the same length >= 2; got shapes {t.shape} and {w.shape}"
            )
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(w))):
            raise ValueError("times and speeds must be finite (no NaN or infinite samples)")
        if t[0] != 0.0 or np.any(np.diff(t) <= 0.0):
            raise ValueError(
                f"times must start at 0 s and increase strictly; got times[0] = {float(t[0])!r} s and "
                f"{int(np.sum(np.diff(t) <= 0.0))} non-increasing steps"
            )
        if np.any(w <= 0.0):
            i = int(np.argmin(w))
            raise ValueError(
                f"speeds[{i}] = {float(w[i])!r} rad/s is out of range: allowed > 0 rad/s (the model has "
                "no reversal or standstill)"
            )
        object.__setattr__(self, "times", t)
        object.__setattr__(self, "speeds", w)
        cum = np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(t))])
        object.__setattr__(self, "_cumulative", cum)

    def check_covers(self, t_end: float) -> None:
        """Refuse a run that goes past the last sample.

        Parameters
        ----------
        t_end : float
            End of the run [s].

        Raises
        ------
        ValueError
            If ``t_end`` is later than the last sample time.
        """
        if t_end > self.times[-1]:
            raise ValueError(
                f"t_end = {t_end!r} s is out of range for this tachometer profile: allowed "
                f"<= {float(self.times[-1])!r} s, the last sample"
            )

    def _where(self, t):
        t = np.asarray(t, float)
        i = np.clip(np.searchsorted(self.times, t, side="right") - 1, 0, self.times.size - 2)
        return t, i, t - self.times[i]

    def speed(self, t):
        """Shaft speed omega_s(t) [rad/s] at the times ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            omega_s [rad/s], the shape of ``t``.
        """
        return np.interp(np.asarray(t, float), self.times, self.speeds)

    def shaft_angle(self, t):
        """Shaft angle theta_s(t) [rad], the exact integral of the speed from 0 to ``t``.

        Parameters
        ----------
        t : array_like
            Times [s].

        Returns
        -------
        numpy.ndarray
            theta_s [rad], the shape of ``t``.
        """
        t, i, tau = self._where(t)
        slope = (self.speeds[i + 1] - self.speeds[i]) / (self.times[i + 1] - self.times[i])
        return self._cumulative[i] + self.speeds[i] * tau + 0.5 * slope * tau * tau


def as_profile(speed) -> SpeedProfile:
    """Return a :class:`SpeedProfile` for a profile or a constant shaft speed.

    Parameters
    ----------
    speed : SpeedProfile or float
        A profile (returned as it is) or a shaft speed [rad/s], > 0.

    Returns
    -------
    SpeedProfile
        ``speed`` itself, or a :class:`ConstantSpeed`.

    Raises
    ------
    ValueError
        If a number ``speed`` is not positive.

    Examples
    --------
    >>> from bearingmodel.model.kinematics import as_profile
    >>> as_profile(250.0)
    ConstantSpeed(speed_value=250.0)
    """
    if isinstance(speed, SpeedProfile):
        return speed
    return ConstantSpeed(check_positive("speed", speed, " rad/s"))


# ----------------------------------------------------------------------------------------------
# Slip: each ball wanders about its kinematic position
# ----------------------------------------------------------------------------------------------
#: Largest slip accepted [fraction of the ball spacing]: at 0.1 neighbours come within about half a
#: spacing of each other a few times per thousand passes (3 standard deviations each); beyond it
#: the cage could not hold them apart.
MAX_SLIP = 0.1
#: Mean of sum_m B3(u - m)^2 over u for the uniform cubic B-spline B3 (its integral of B3^2): the
#: variance of a B-spline with unit-variance independent coefficients, averaged over a knot span.
_B3_SQUARED_MEAN = 151.0 / 315.0


def slip_deviations(bearing: Bearing, slip: float, seed: int, cage_angle) -> np.ndarray:
    """Return each ball's random deviation [rad] from its kinematic angle.

    Rolling elements do not roll perfectly: the ball loads, hence the rolling radii, change around
    the bearing, and each ball slides a little ahead of or behind its place in the cage pocket.
    Measured as the jitter of the impact intervals it is 1-2 % (Sawalhi & Randall 2008, MSSP 22,
    2003-2019; Smith & Randall 2015, MSSP 64-65, 100-131, Section 2 on CWRU). Modelled here as a
    stationary random process per ball, a function of the cage angle theta_c (the ball wanders as
    it rolls, not while it stands still):

        delta_i(theta_c) = sigma_c sum_m c_{m,i} B3(theta_c / s - m),   s = 2 pi / Z,

    a uniform cubic B-spline (knots one ball spacing s apart) with independent standard-normal
    coefficients c drawn from numpy's PCG64 stream of ``seed`` (knot after knot, so a longer run
    repeats a shorter one's deviations). sigma_c = slip s / sqrt(151/315) makes the mean square of
    delta_i equal (slip s)^2: ``slip`` is the standard deviation of a ball's position as a fraction
    of the ball spacing. delta_i has zero mean and does not drift (the mean spacing stays 2 pi / Z);
    its correlation dies out within four ball spacings of cage rotation, so the Z passes of one ball
    between two visits of a fixed point are independent. The deviation is C2 (smooth angles for the
    integrator); slip = 0 gives zeros.

    Evaluated on the span m = floor(theta_c / s), f = theta_c / s - m, as the four cubic pieces of
    B3 (de Boor 1978, *A Practical Guide to Splines*, the uniform case):

        delta_i = a_{m,i} (1 - f)^3 / 6 + a_{m+1,i} (f^2 (3 f - 6) + 4) / 6
                  + a_{m+2,i} (((3 - 3 f) f + 3) f + 1) / 6 + a_{m+3,i} f^3 / 6,   a = sigma_c c,

    in this order of operations, which the simulation kernel repeats: its deviations are these, to
    the bit (:func:`slip_coefficients` gives a).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (Z, the ball spacing s).
    slip : float
        Standard deviation of each ball's position [fraction of the ball spacing], in
        [0, :data:`MAX_SLIP`]; 0.01-0.02 is typical.
    seed : int
        Seed of the PCG64 stream the coefficients are drawn from (the same seed, the same wander).
    cage_angle : array_like
        Cage angles theta_c [rad], >= 0 (the deviation starts with the run).

    Returns
    -------
    numpy.ndarray
        delta_i [rad], shape (Z, len(cage_angle)).

    Raises
    ------
    ValueError
        If a cage angle is negative (with ``slip`` > 0).

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.kinematics import slip_deviations
    >>> b = bm.load_bearing()
    >>> dev = slip_deviations(b, slip=0.02, seed=1, cage_angle=np.linspace(0.0, 2000.0, 200001))
    >>> dev.shape, round(float(dev.std() / b.ball_spacing), 2)
    ((9, 200001), 0.02)
    """
    s = bearing.ball_spacing
    theta = np.asarray(cage_angle, float)
    if slip == 0.0 or theta.size == 0:
        return np.zeros((bearing.n_balls, theta.size))
    if np.any(theta < 0.0):
        raise ValueError(
            f"cage_angle must be >= 0 rad for slip (the deviation starts with the run); got {theta.min()!r}"
        )
    a = slip_coefficients(bearing, slip, seed, float(theta.max()))
    u = theta / s
    m = np.floor(u)
    f = u - m
    m = m.astype(np.int64)
    w0, w1, w2, w3 = bspline_weights(f)
    return (a[m] * w0[:, None] + a[m + 1] * w1[:, None] + a[m + 2] * w2[:, None] + a[m + 3] * w3[:, None]).T


def bspline_weights(f):
    """The four weights of the uniform cubic B-spline on a span at f in [0, 1) (:func:`slip_deviations`).

    Parameters
    ----------
    f : float or numpy.ndarray
        The place in the span [-].

    Returns
    -------
    tuple
        (w0, w1, w2, w3), summing to 1, each >= 0.

    Examples
    --------
    >>> from bearingmodel.model.kinematics import bspline_weights
    >>> [round(w, 6) for w in bspline_weights(0.5)]
    [0.020833, 0.479167, 0.479167, 0.020833]
    """
    g = 1.0 - f
    return (
        g * g * g / 6.0,
        (f * f * (3.0 * f - 6.0) + 4.0) / 6.0,
        (((3.0 - 3.0 * f) * f + 3.0) * f + 1.0) / 6.0,
        f * f * f / 6.0,
    )


def slip_coefficients(bearing: Bearing, slip: float, seed: int, cage_angle_max: float) -> np.ndarray:
    """The B-spline coefficients a = sigma_c c of :func:`slip_deviations` [rad], shape (n, Z).

    Enough spans to cover cage angles 0..``cage_angle_max``: n = floor(max / s) + 4 rows, each drawn
    knot after knot from the PCG64 stream of ``seed`` (a longer run's first rows are a shorter one's).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (Z, the ball spacing s).
    slip : float
        Standard deviation of each ball's position [fraction of the ball spacing].
    seed : int
        Seed of the PCG64 stream.
    cage_angle_max : float
        The largest cage angle to cover [rad], >= 0.

    Returns
    -------
    numpy.ndarray
        a [rad], shape (n, Z).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.kinematics import slip_coefficients
    >>> b = bm.load_bearing()
    >>> slip_coefficients(b, 0.01, 3, 10.0).shape, (slip_coefficients(b, 0.01, 3, 20.0)[:18] == slip_coefficients(b, 0.01, 3, 10.0)).all()
    ((18, 9), np.True_)
    """
    s = bearing.ball_spacing
    n = int(math.floor(cage_angle_max / s)) + 4  # the spans covering [0, max] and the three after
    coef = np.random.Generator(np.random.PCG64(seed)).standard_normal((n, bearing.n_balls))
    return (slip * s / math.sqrt(_B3_SQUARED_MEAN)) * coef
