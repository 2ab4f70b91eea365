"""Localized defects (paper Section 2.3, Eqs. 8a-9d) at any of three locations.

A :class:`Defect` is a location (``"outer"``, the paper's and the default; ``"inner"``; ``"ball"``),
a position, a width, a depth and a pulse shape. While a ball is inside it (u = relative angle /
angular width in [0, 1)), the ball's contact deflection of Eq. (5b) loses the *additional
deflection* Delta = depth * shape(u); outside, Delta = 0.

Each location is one module (:mod:`.outer`, :mod:`.inner`, :mod:`.ball`) behind the interface of
:mod:`.base`; the pulse shapes are one table (:mod:`.pulses`) shared with the compiled kernel.

Choices where the paper is silent (shown in notebook 03):

* **Amplitude.** ``depth=None`` takes the geometric drop of the ball into a gap of width L
  (:func:`geometric_depth`): r - sqrt(r^2 - L^2/4) with r = D/2 on the outer race, taken as flat
  there; plus the inner raceway's own sag on the convex inner race (for an inner-race defect, and
  for a ball defect where it meets the inner race).
* **Sign.** Delta adds to the clearance (Eq. 5b), so Delta > 0 unloads the ball. With Eq. (9c) the
  ball is pressed by ``depth`` at entry (S = -1) and unloaded by ``depth`` at exit (S = +1), taken
  literally, as in the compiled speed references of the bench.
* **Where the zone starts.** ``position`` is the edge a ball enters by; the zone extends L/radius
  from it in the sense the balls run through it (``Location.direction``: with the cage's rotation on
  the outer race and the ball, against it on the inner ring). On the outer race, position 0 is on
  the load line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import check_choice, check_int, check_positive, check_real
from ..bearing import Bearing
from .ball import RollingElement
from .base import Location, geometric_depth
from .inner import InnerRace
from .outer import OuterRace
from .pulses import (
    SHAPES,
    hermite_basis,
    hermite_basis_derivative,
    hermite_curve,
    hermite_pulse,
    pulse_shape,
    shape_value,
)

#: The defect locations by name, each an instance of its :class:`~.base.Location`.
LOCATIONS: dict[str, Location] = {loc.name: loc for loc in (OuterRace(), InnerRace(), RollingElement())}


@dataclass(frozen=True)
class Defect:
    """A localized defect.

    ``position`` [rad]: the leading edge, measured in the sense of the cage's rotation: from +X (the
    load direction) on the outer race; from +X at shaft angle 0 on the inner ring; from the outer
    contact at spin angle 0 on the ball. ``width`` L [m] along the surface; ``depth`` the pulse
    amplitude [m] (None: the location's geometric drop); ``shape`` one of :data:`SHAPES`;
    ``location`` one of :data:`LOCATIONS`; ``ball`` the index of the ball that carries a
    ``"ball"`` defect (0 = the ball at the cage angle; ignored for race defects).
    """

    position: float
    width: float
    depth: float | None = None
    shape: str = "hermite"
    location: str = "outer"
    ball: int = 0

    def __post_init__(self):
        check_real("position", self.position, unit=" rad")
        check_positive("width", self.width, " m")
        if self.depth is not None:
            check_real("depth", self.depth, lo=0.0, unit=" m")
        check_choice("shape", self.shape, SHAPES)
        check_choice("location", self.location, LOCATIONS)
        object.__setattr__(self, "ball", check_int("ball", self.ball, lo=0))

    @classmethod
    def from_mm_deg(
        cls,
        width_mm: float,
        position_deg: float = 0.0,
        depth_um: float | None = None,
        shape: str = "hermite",
        location: str = "outer",
        ball: int = 0,
    ) -> "Defect":
        """The units people type: width in mm, position in degrees, depth in micrometres."""
        return cls(
            position=math.radians(check_real("position_deg", position_deg, unit=" deg")),
            width=check_positive("width_mm", width_mm, " mm") * 1e-3,
            depth=None if depth_um is None else check_real("depth_um", depth_um, lo=0.0) * 1e-6,
            shape=shape,
            location=location,
            ball=ball,
        )

    @property
    def site(self) -> Location:
        """The :class:`~.base.Location` object of this defect."""
        return LOCATIONS[self.location]

    def angular_width(self, bearing: Bearing) -> float:
        """Angle the defect spans, L / radius of its surface [rad]."""
        return self.width / self.site.radius(bearing)

    def contacts(self, bearing: Bearing) -> tuple[tuple[float, float], ...]:
        """(offset [rad], depth [m]) of each race contact (:meth:`~.base.Location.contacts`): the
        location's geometric drops, or ``depth`` at every contact when it is given."""
        found = self.site.contacts(bearing, self.width)
        return found if self.depth is None else tuple((offset, self.depth) for offset, _ in found)

    def amplitude(self, bearing: Bearing) -> float:
        """The depth in metres at the first contact (the only one of a race defect, the outer
        race's for a ball defect); the location's geometric drop when ``depth`` is None."""
        return self.contacts(bearing)[0][1]

    def check_fits(self, bearing: Bearing) -> None:
        """Refuse a defect the model cannot take: too wide, or on a ball the bearing does not have."""
        limit, why = self.site.width_limit(bearing)
        if self.width >= limit:
            raise ValueError(
                f"defect width = {self.width!r} m is out of range for bearing {bearing.name!r} "
                f"({self.site.label} defect): allowed 0 < width < {limit:.6g} m ({why})"
            )
        if self.site.on_ball and self.ball >= bearing.n_balls:
            raise ValueError(
                f"defect ball = {self.ball} is out of range for bearing {bearing.name!r}: allowed "
                f"0 <= ball <= {bearing.n_balls - 1}"
            )

    def stay_instants(self, bearing: Bearing, speed: float, dt: float) -> float:
        """Time steps a ball spends in the defect, (L/radius) / (speed dt) (Eq. 9d's 23 for 1 mm).

        ``speed`` [rad/s]: the balls' angular speed relative to the defect's frame, the cage speed
        for an outer-race defect (:meth:`~.base.Location.relative_speed`).
        """
        return self.angular_width(bearing) / (check_positive("speed", speed, " rad/s") * check_positive("dt", dt, " s"))

    def additional_deflection(self, bearing: Bearing, angle, frame_angle: float = 0.0) -> np.ndarray:
        """Delta [m] of Eq. (5b) at ``angle`` [rad] (any array), the kernel's arithmetic.

        For a race defect ``angle`` is the ball's angle and the defect stands at position +
        ``frame_angle`` (0 for the outer race, the shaft angle for the inner). For a ball defect
        ``angle`` is the spin angle of its ball, and the contact with either race counts.
        """
        a = np.asarray(angle, float)
        phi = self.angular_width(bearing)
        total = np.zeros_like(a)
        for offset, depth in self.contacts(bearing):
            if self.site.on_ball:
                rel = a + (self.position - offset + frame_angle)
            else:
                rel = self.site.direction * (a - (self.position - offset + frame_angle))
            total = total + depth * pulse_shape(self.shape, np.mod(rel, 2.0 * math.pi) / phi)
        return total


__all__ = [
    "Defect",
    "LOCATIONS",
    "Location",
    "SHAPES",
    "geometric_depth",
    "hermite_basis",
    "hermite_basis_derivative",
    "hermite_curve",
    "hermite_pulse",
    "pulse_shape",
    "shape_value",
]
