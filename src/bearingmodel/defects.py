"""Outer-race defects and their pulse shapes (paper Section 2.3, Eqs. 8a-9d).

A localized defect of width L on the outer raceway spans the angle L / R_o around the bearing
axis, R_o = (d_m + D cos alpha)/2 the outer raceway radius. While ball i is inside it
(u = (theta_i - phi_d) / (L/R_o) in [0, 1)), its contact deflection of Eq. (5b) loses the
*additional deflection* Delta = depth * shape(u); outside, Delta = 0 (normal race contact).

Shapes, all on u in [0, 1]:

* ``hermite`` (the paper's): S(u) = -4u^3 + 6u^2 - 1 (Eq. 9c), the cubic Hermite blend of
  P0 = -1 at entry and P1 = +1 at exit with zero end tangents (Eq. 9a).
* ``hermite_flipped``: -S(u), the same blend from +1 to -1: the ball is unloaded at entry ("loss of
  contact", Section 2.3's narrative) and pressed at exit. The sign variant of notebook 04.
* ``rectangular``: 1; ``triangular``: 1 - |2u - 1|; ``half_sine``: sin(pi u), the shapes the paper
  argues against (Section 2.3, after Patil et al. 2010 and Tandon & Choudhury 1997).

Choices where the paper is silent (shown in notebook 03):

* **Amplitude.** The paper gives S only in units of "displacement +-1". ``depth=None`` takes the
  geometric drop of the ball into a gap of width L, r - sqrt(r^2 - L^2/4) with r = D/2
  (7.9, 31.6, 71.5 um for 0.5, 1.0, 1.5 mm), the physical scale of the defect.
* **Sign.** Delta adds to the clearance (Eq. 5b), so Delta > 0 unloads the ball. With Eq. (9c) the
  ball is pressed by ``depth`` at entry (S = -1) and unloaded by ``depth`` at exit (S = +1), taken
  literally as in the speed references of ``shared/bench``.
* **Where the zone starts.** ``position`` is the leading edge phi_d, the angle where a ball enters;
  the zone spans [phi_d, phi_d + L/R_o). Position 0 is on the load line (+X, "just below the load").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .bearing import Bearing
from ._checks import check_choice, check_positive, check_real


def hermite_basis(t):
    """The four cubic Hermite blending functions (Eqs. 8a-8d): (H0, H1, H2, H3) at t."""
    t = np.asarray(t, float)
    return (2 * t**3 - 3 * t**2 + 1, -2 * t**3 + 3 * t**2, t**3 - 2 * t**2 + t, t**3 - t**2)


def hermite_basis_derivative(t):
    """Their slopes (the coefficients of Eq. 9b): (H0', H1', H2', H3') at t."""
    t = np.asarray(t, float)
    return (6 * t**2 - 6 * t, -6 * t**2 + 6 * t, 3 * t**2 - 4 * t + 1, 3 * t**2 - 2 * t)


def hermite_curve(t, p0, p1, m0=0.0, m1=0.0):
    """Eq. (9a): P(t) = H0 P0 + H1 P1 + H2 P0' + H3 P1'."""
    h0, h1, h2, h3 = hermite_basis(t)
    return h0 * p0 + h1 * p1 + h2 * m0 + h3 * m1


def hermite_pulse(t):
    """Eq. (9c): S(t) = -4t^3 + 6t^2 - 1, the Hermite curve from -1 to +1 with flat ends."""
    t = np.asarray(t, float)
    return -4.0 * t**3 + 6.0 * t**2 - 1.0


#: Pulse shapes on u in [0, 1]; the integer codes are those of the time-stepping kernel.
SHAPES = {
    "hermite": (0, hermite_pulse),
    "rectangular": (1, lambda u: np.ones_like(np.asarray(u, float))),
    "triangular": (2, lambda u: 1.0 - np.abs(2.0 * np.asarray(u, float) - 1.0)),
    "half_sine": (3, lambda u: np.sin(np.pi * np.asarray(u, float))),
    "hermite_flipped": (4, lambda u: -hermite_pulse(u)),
}


def pulse_shape(shape: str, u):
    """The dimensionless pulse ``shape`` at u in [0, 1] (zero outside)."""
    check_choice("shape", shape, SHAPES)
    u = np.asarray(u, float)
    inside = (u >= 0.0) & (u < 1.0)
    return np.where(inside, SHAPES[shape][1](np.clip(u, 0.0, 1.0)), 0.0)


def geometric_depth(ball_diameter: float, width: float) -> float:
    """Drop of a ball of radius r = D/2 into a flat gap of width L: r - sqrt(r^2 - L^2/4) [m]."""
    r = 0.5 * check_positive("ball_diameter", ball_diameter, " m")
    L = check_real("width", width, lo=0.0, hi=2.0 * r, lo_open=True, hi_open=True, unit=" m")
    return r - math.sqrt(r * r - 0.25 * L * L)


@dataclass(frozen=True)
class Defect:
    """A localized outer-race defect.

    ``position`` phi_d [rad], the leading edge measured from +X (the load direction) in the sense of
    the cage's rotation; ``width`` L [m] along the outer raceway; ``depth`` the pulse amplitude
    [m] (None: the geometric drop, see module docstring); ``shape`` one of :data:`SHAPES`.
    """

    position: float
    width: float
    depth: float | None = None
    shape: str = "hermite"

    def __post_init__(self):
        check_real("position", self.position, unit=" rad")
        check_positive("width", self.width, " m")
        if self.depth is not None:
            check_real("depth", self.depth, lo=0.0, unit=" m")
        check_choice("shape", self.shape, SHAPES)

    @classmethod
    def from_mm_deg(cls, width_mm: float, position_deg: float = 0.0, depth_um: float | None = None,
                    shape: str = "hermite") -> "Defect":
        """The units people type: width in mm, position in degrees, depth in micrometres."""
        return cls(position=math.radians(check_real("position_deg", position_deg, unit=" deg")),
                   width=check_positive("width_mm", width_mm, " mm") * 1e-3,
                   depth=None if depth_um is None else check_real("depth_um", depth_um, lo=0.0) * 1e-6,
                   shape=shape)

    def angular_width(self, bearing: Bearing) -> float:
        """Angle the defect spans around the bearing axis, L / R_o [rad]."""
        return self.width / bearing.outer_raceway_radius

    def amplitude(self, bearing: Bearing) -> float:
        """The depth in metres, the geometric drop when ``depth`` is None."""
        return geometric_depth(bearing.ball_diameter, self.width) if self.depth is None else self.depth

    def check_fits(self, bearing: Bearing) -> None:
        """Refuse a defect wider than the ball spacing: the paper's model has one ball in a defect."""
        spacing = bearing.ball_spacing * bearing.outer_raceway_radius
        if self.width >= spacing or self.width >= bearing.ball_diameter:
            limit = min(spacing, bearing.ball_diameter)
            raise ValueError(
                f"defect width = {self.width!r} m is out of range for bearing {bearing.name!r}: allowed "
                f"0 < width < {limit:.6g} m (the ball spacing on the outer raceway, {spacing:.6g} m, "
                f"and the ball diameter, {bearing.ball_diameter:.6g} m: the paper's model has one ball "
                "in a defect at a time and a ball that spans the gap)")

    def stay_instants(self, bearing: Bearing, cage_speed: float, dt: float) -> float:
        """Time steps a ball spends in the defect, (L/R_o) / (omega_c dt) (Eq. 9d's 23 for 1 mm)."""
        return self.angular_width(bearing) / (check_positive("cage_speed", cage_speed, " rad/s")
                                              * check_positive("dt", dt, " s"))

    def additional_deflection(self, bearing: Bearing, ball_angle) -> np.ndarray:
        """Delta [m] of Eq. (5b) for a ball at ``ball_angle`` [rad] (any array)."""
        rel = np.mod(np.asarray(ball_angle, float) - self.position, 2.0 * math.pi)
        return self.amplitude(bearing) * pulse_shape(self.shape, rel / self.angular_width(bearing))
