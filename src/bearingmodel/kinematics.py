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

from ._checks import check_positive, check_real
from .bearing import Bearing


def _gamma(bearing: Bearing) -> float:
    return bearing.ball_diameter * math.cos(bearing.contact_angle) / bearing.pitch_diameter


def cage_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Cage (ball-set) angular velocity omega_c [rad/s], Eq. (2)."""
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    return 0.5 * ws * (1.0 - _gamma(bearing))


def ball_spin_speed(bearing: Bearing, shaft_speed: float) -> float:
    """Ball angular velocity about its own axis omega_R [rad/s], Eq. (3) in consistent units."""
    ws = check_positive("shaft_speed", shaft_speed, " rad/s")
    g = _gamma(bearing)
    return 0.5 * ws * bearing.pitch_diameter / bearing.ball_diameter * (1.0 - g * g)


@dataclass(frozen=True)
class DefectFrequencies:
    """Characteristic frequencies [Hz] at one shaft speed."""

    shaft: float
    ftf: float
    bpfo: float
    bpfi: float
    bsf: float

    @property
    def two_bsf(self) -> float:
        return 2.0 * self.bsf

    def orders(self) -> dict[str, float]:
        """The frequencies as multiples of the shaft frequency (CWRU publishes these)."""
        return {
            "FTF": self.ftf / self.shaft,
            "BPFO": self.bpfo / self.shaft,
            "BPFI": self.bpfi / self.shaft,
            "BSF": self.bsf / self.shaft,
            "2xBSF": self.two_bsf / self.shaft,
        }


def defect_frequencies(bearing: Bearing, shaft_speed: float) -> DefectFrequencies:
    """FTF, BPFO, BPFI and BSF [Hz] for ``shaft_speed`` [rad/s]."""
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
CAGE = 3


def speed_ratios(bearing: Bearing) -> tuple[float, float]:
    """(omega_c / omega_s, omega_R / omega_s): Eqs. (2) and (3) per unit shaft speed, no slip."""
    g = _gamma(bearing)
    return 0.5 * (1.0 - g), 0.5 * bearing.pitch_diameter / bearing.ball_diameter * (1.0 - g * g)


class SpeedProfile:
    """Shaft speed omega_s(t) [rad/s] and its exact integral, the shaft angle theta_s(t) [rad].

    Subclasses give :meth:`speed` and :meth:`shaft_angle` in closed form. Without slip the cage and
    the ball spin turn in fixed ratios to the shaft (Eqs. 2-3), so their angles are those ratios
    times theta_s(t); :meth:`angles` returns the table the kernel reads, one row per time.
    """

    kind = "profile"

    def speed(self, t):
        raise NotImplementedError

    def shaft_angle(self, t):
        raise NotImplementedError

    def check_covers(self, t_end: float) -> None:
        """Refuse a run longer than the profile is defined for (only sampled profiles end)."""

    def mean_speed(self, t_end: float) -> float:
        """Mean shaft speed over [0, t_end], theta_s(t_end) / t_end [rad/s]."""
        return float(self.shaft_angle(np.array([t_end]))[0]) / t_end

    def angles(self, bearing: Bearing, t) -> np.ndarray:
        """Angles [rad] at the times ``t``, shape (4, len(t)): rows fixed (0), shaft, ball spin, cage (:data:`FRAMES`)."""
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
    """omega_s constant: theta_s = omega_s t (the paper's case)."""

    speed_value: float
    kind = "constant"

    def __post_init__(self):
        check_positive("speed", self.speed_value, " rad/s")

    def speed(self, t):
        return np.full(np.shape(t), self.speed_value)

    def shaft_angle(self, t):
        return self.speed_value * np.asarray(t, float)

    def mean_speed(self, t_end: float) -> float:
        return float(self.speed_value)

    def angles(self, bearing: Bearing, t) -> np.ndarray:
        # Each angle is its speed times t (Eqs. 2-3 evaluated first), so the cage angle is bit for bit
        # the omega_c t of the constant-speed kernel this replaces.
        t = np.asarray(t, float)
        out = np.empty((4, t.size))
        out[0] = 0.0
        np.multiply(self.speed_value, t, out=out[1])
        np.multiply(ball_spin_speed(bearing, self.speed_value), t, out=out[2])
        np.multiply(cage_speed(bearing, self.speed_value), t, out=out[CAGE])
        return out


@dataclass(frozen=True)
class LinearRamp(SpeedProfile):
    """omega_s rises (or falls) linearly from ``start`` to ``end`` [rad/s] over ``duration`` [s], then stays.

    theta_s = start t + (end - start) t^2 / (2 duration) for t <= duration.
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
        t = np.asarray(t, float)
        return self.start + (self.end - self.start) * np.clip(t / self.duration, 0.0, 1.0)

    def shaft_angle(self, t):
        t = np.asarray(t, float)
        a = (self.end - self.start) / self.duration
        tr = np.minimum(t, self.duration)
        return self.start * tr + 0.5 * a * tr * tr + self.end * np.maximum(t - self.duration, 0.0)


@dataclass(frozen=True)
class SinusoidalSpeed(SpeedProfile):
    """omega_s = mean + amplitude sin(2 pi frequency t + phase): a speed fluctuation.

    theta_s = mean t + amplitude / (2 pi f) [cos(phase) - cos(2 pi f t + phase)].
    ``amplitude`` [rad/s] must stay below ``mean`` so that the shaft never stops or turns back.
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
        return self.mean + self.amplitude * np.sin(2.0 * math.pi * self.frequency * np.asarray(t, float) + self.phase)

    def shaft_angle(self, t):
        w = 2.0 * math.pi * self.frequency
        t = np.asarray(t, float)
        return self.mean * t + self.amplitude / w * (math.cos(self.phase) - np.cos(w * t + self.phase))


@dataclass(frozen=True, eq=False)
class TachometerSpeed(SpeedProfile):
    """omega_s sampled at ``times`` [s] (a tachometer), linear between samples.

    The angle is the exact integral of the piecewise-linear speed (the trapezoidal sums, and a
    quadratic inside each interval). ``times`` start at 0 and increase; speeds are > 0 [rad/s].
    Compared by identity (it holds arrays).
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
        return np.interp(np.asarray(t, float), self.times, self.speeds)

    def shaft_angle(self, t):
        t, i, tau = self._where(t)
        slope = (self.speeds[i + 1] - self.speeds[i]) / (self.times[i + 1] - self.times[i])
        return self._cumulative[i] + self.speeds[i] * tau + 0.5 * slope * tau * tau


def as_profile(speed) -> SpeedProfile:
    """A :class:`SpeedProfile` from a profile or a constant shaft speed [rad/s]."""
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
    """Each ball's random deviation [rad] from its kinematic angle, shape (Z, len(cage_angle)).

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
    """
    s = bearing.ball_spacing
    theta = np.asarray(cage_angle, float)
    if slip == 0.0 or theta.size == 0:
        return np.zeros((bearing.n_balls, theta.size))
    if np.any(theta < 0.0):
        raise ValueError(
            f"cage_angle must be >= 0 rad for slip (the deviation starts with the run); got {theta.min()!r}"
        )
    from scipy.interpolate import BSpline

    n = int(math.floor(float(theta.max()) / s)) + 4  # B-spline coefficients covering [0, max]
    coef = np.random.Generator(np.random.PCG64(seed)).standard_normal((n, bearing.n_balls))
    knots = (np.arange(n + 4) - 3.0) * s
    sigma_c = slip * s / math.sqrt(_B3_SQUARED_MEAN)
    return (sigma_c * BSpline(knots, coef, 3, extrapolate=False)(theta)).T
