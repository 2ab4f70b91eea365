"""Localized defects (paper Section 2.3, Eqs. 8a-9d) at any of three locations.

A :class:`Defect` is a location (``"outer"``, the paper's and the default; ``"inner"``; ``"ball"``),
a position, a width, a depth and a pulse shape. While a ball is inside it (u = relative angle /
angular width in [0, 1)), the ball's contact deflection of Eq. (5b) loses the *additional
deflection* Delta = depth * shape(u); outside, Delta = 0.

Each location is one module (:mod:`~bearingmodel.model.defects.outer`,
:mod:`~bearingmodel.model.defects.inner`, :mod:`~bearingmodel.model.defects.ball`) behind the
interface of :mod:`~bearingmodel.model.defects.base`; the pulse shapes are one table
(:mod:`~bearingmodel.model.defects.pulses`) shared with the compiled kernel.

Choices where the paper is silent (shown in notebook 03):

* **Amplitude.** ``depth=None`` takes the geometric drop of the ball into a gap of width L
  (:func:`~bearingmodel.model.defects.base.geometric_depth`): r - sqrt(r^2 - L^2/4) with r = D/2
  on the outer race, taken as flat there; plus the inner raceway's own sag on the convex inner race (for an inner-race defect, and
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
from dataclasses import dataclass, replace

import numpy as np

from ..._checks import check_choice, check_int, check_positive, check_real
from ..bearing import Bearing
from .ball import RollingElement
from .base import Location, geometric_depth, pit_depth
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

#: The defect locations by name, each an instance of its :class:`~bearingmodel.model.defects.base.Location`.
LOCATIONS: dict[str, Location] = {loc.name: loc for loc in (OuterRace(), InnerRace(), RollingElement())}


@dataclass(frozen=True)
class Defect:
    """A localized defect (paper Section 2.3): location, position, width, depth and pulse shape.

    While a ball is inside it, the ball's contact deflection of Eq. (5b) loses the additional
    deflection Delta = depth * shape(u), u the ball's place in the defect, from 0 at entry to 1 at
    exit (module docstring: the choices of amplitude, sign and start where the paper is silent).
    The constructor checks every value; whether the defect fits a bearing is checked against the
    bearing (:meth:`check_fits`).

    Parameters
    ----------
    position : float
        The leading edge [rad] (the edge a ball enters by), measured in the sense of the cage's
        rotation: from +X (the load direction) on the outer race; from +X at shaft angle 0 on the
        inner ring; from the outer contact at spin angle 0 on the ball.
    width : float
        Width L [m] along the surface, > 0.
    depth : float or None, default None
        Pulse amplitude [m], >= 0; None: the location's geometric drop
        (:func:`~bearingmodel.model.defects.base.geometric_depth`).
    shape : str, default "hermite"
        Pulse shape, one of :data:`~bearingmodel.model.defects.pulses.SHAPES` (the paper's
        Hermite pulse, Eq. 9c, by default).
    location : {"outer", "inner", "ball"}, default "outer"
        Where the defect is (:data:`LOCATIONS`): the outer race (the paper's), the inner race or a
        rolling element.
    ball : int, default 0
        Index of the ball that carries a ``"ball"`` defect (0 = the ball at the cage angle);
        ignored for race defects.

    Raises
    ------
    ValueError
        If a value is out of range or not one of the allowed names.

    See Also
    --------
    bearingmodel.model.defects.Defect.from_mm_deg : The same in mm, degrees and um.

    Examples
    --------
    >>> import math
    >>> import bearingmodel as bm
    >>> b = bm.load_bearing()
    >>> d = bm.Defect(position=math.radians(10.0), width=1e-3)
    >>> print(f"{d.amplitude(b) * 1e6:.1f} um over {math.degrees(d.angular_width(b)):.3f} deg")
    31.6 um over 2.439 deg
    >>> print(f"{bm.Defect(0.0, 1e-3, location='inner').amplitude(b) * 1e6:.1f} um")
    39.7 um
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
        """Make a defect from the units people type: width in mm, position in degrees, depth in um.

        Parameters
        ----------
        width_mm : float
            Width L [mm], > 0.
        position_deg : float, default 0.0
            Leading edge [deg] (as ``position`` of the class).
        depth_um : float or None, default None
            Pulse amplitude [um], >= 0; None: the geometric drop.
        shape : str, default "hermite"
            Pulse shape, one of :data:`~bearingmodel.model.defects.pulses.SHAPES`.
        location : {"outer", "inner", "ball"}, default "outer"
            Where the defect is.
        ball : int, default 0
            The ball of a ``"ball"`` defect.

        Returns
        -------
        Defect
            The defect, in SI units.

        Raises
        ------
        ValueError
            If a value is out of range.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> d = bm.Defect.from_mm_deg(1.0, position_deg=180.0, depth_um=10.0)
        >>> print(d.width, round(d.position, 6), f"{d.depth:.3g}")
        0.001 3.141593 1e-05
        """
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
        """The :class:`~bearingmodel.model.defects.base.Location` object of this defect."""
        return LOCATIONS[self.location]

    def angular_width(self, bearing: Bearing) -> float:
        """Angle the defect spans, L / radius of its surface [rad].

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing (the radius of the defect's surface).

        Returns
        -------
        float
            The angular width [rad].

        Examples
        --------
        >>> import bearingmodel as bm
        >>> round(bm.Defect(0.0, 1e-3).angular_width(bm.load_bearing()), 5)
        0.04257
        """
        return self.width / self.site.radius(bearing)

    def centre(self, bearing: Bearing) -> float:
        """The defect's centre [rad]: its leading edge ``position`` plus half its angular width, in
        the direction the balls run through it (:attr:`site`'s ``direction``).

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing (the radius of the defect's surface).

        Returns
        -------
        float
            The centre's angle [rad], in :attr:`position`'s frame.

        Examples
        --------
        A 1 mm defect at 0.1 rad: the outer race's balls run through it forwards, the inner race's
        (of smaller radius, so a wider angle) backwards.

        >>> import bearingmodel as bm
        >>> b = bm.load_bearing()
        >>> [round(bm.Defect(0.1, 1e-3, location=loc).centre(b), 5) for loc in ("outer", "inner")]
        [0.12129, 0.06785]
        """
        return self.position + 0.5 * self.site.direction * self.angular_width(bearing)

    def contacts(self, bearing: Bearing) -> tuple[tuple[float, float], ...]:
        """Offset and depth of each race contact the defect meets.

        The location's geometric drops (:meth:`~bearingmodel.model.defects.base.Location.contacts`),
        or ``depth`` at every contact when it is given.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        tuple of tuple of float
            One (offset [rad], depth [m]) per contact: one for a race defect, two for a ball's.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> contacts = bm.Defect(0.0, 1e-3, location="ball").contacts(bm.load_bearing())
        >>> [(round(offset, 4), round(depth * 1e6, 1)) for offset, depth in contacts]
        [(0.0, 31.6), (3.1416, 39.7)]
        """
        if self.shape == "pit" and self.depth is None:
            raise ValueError(
                "a defect of shape 'pit' without a depth has none until a case's load gives it one: "
                "bearingmodel.simulate gives it from the case's static equilibrium (Defect.with_pit_depth)"
            )
        found = self.site.contacts(bearing, self.width)
        return found if self.depth is None else tuple((offset, self.depth) for offset, _ in found)

    def with_pit_depth(self, bearing: Bearing, ball_load: float, deflection: float) -> "Defect":
        """This defect with its ``pit`` depth for a ball of load Q and deflection delta; itself otherwise.

        A defect of shape ``pit`` whose depth is None takes
        :func:`~bearingmodel.model.defects.base.pit_depth` of its width (the pit's diameter) on its
        race (a ball's pit: on the outer race, for both its contacts), or 0 where the ball carries no
        load; any other defect, or a pit whose depth is given, is returned as it is.
        :func:`~bearingmodel.simulate` calls it with the ball each pit meets at the case's static
        equilibrium: at an outer-race pit's centre, the ball there; for a pit that turns, the most
        loaded ball (Eq. 4's Q_max and delta_max).

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        ball_load : float
            Q [N], >= 0.
        deflection : float
            delta [m], >= 0 (0: an unloaded ball, depth 0).

        Returns
        -------
        Defect
            The defect with its depth.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> d = bm.Defect.from_mm_deg(0.1778, 0.0, shape="pit").with_pit_depth(bm.load_bearing(), 86.6, 14.5e-6)
        >>> round(d.depth * 1e6, 2)
        2.11
        """
        if self.shape != "pit" or self.depth is not None:
            return self
        check_real("ball_load", ball_load, lo=0.0, unit=" N")
        check_real("deflection", deflection, lo=0.0, unit=" m")
        if ball_load == 0.0 or deflection == 0.0:
            return replace(self, depth=0.0)
        return replace(self, depth=pit_depth(bearing, self.site.pit_race, self.width, ball_load, deflection))

    def amplitude(self, bearing: Bearing) -> float:
        """Depth [m] at the first contact: the pulse amplitude the results report.

        The first contact is the only one of a race defect, the outer race's for a ball defect; the
        depth is the location's geometric drop when ``depth`` is None.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        float
            The amplitude [m].

        Examples
        --------
        >>> import bearingmodel as bm
        >>> round(bm.Defect(0.0, 1e-3).amplitude(bm.load_bearing()) * 1e6, 2)
        31.61
        """
        return self.contacts(bearing)[0][1]

    def check_fits(self, bearing: Bearing) -> None:
        """Refuse a defect the model cannot take: too wide, or on a ball the bearing does not have.

        The widest defect is the location's
        :meth:`~bearingmodel.model.defects.base.Location.width_limit`.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Raises
        ------
        ValueError
            If the defect is too wide, or its ball index is not one of the bearing's balls.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> try:
        ...     bm.Defect(0.0, width=9e-3).check_fits(bm.load_bearing())
        ... except ValueError as err:
        ...     print(str(err)[:54])
        defect width = 0.009 m is out of range for bearing 'SK
        """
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

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        speed : float
            The balls' angular speed relative to the defect's frame [rad/s], > 0: the cage speed
            for an outer-race defect
            (:meth:`~bearingmodel.model.defects.base.Location.relative_speed`).
        dt : float
            Time step [s], > 0.

        Returns
        -------
        float
            The number of steps (not rounded).

        Raises
        ------
        ValueError
            If ``speed`` or ``dt`` is not positive.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> rig = bm.load_rig()
        >>> d = bm.Defect.from_mm_deg(1.0)
        >>> round(d.stay_instants(rig.bearing, bm.cage_speed(rig.bearing, rig.shaft_speed), bm.PAPER_DT), 1)
        24.4
        """
        return self.angular_width(bearing) / (check_positive("speed", speed, " rad/s") * check_positive("dt", dt, " s"))

    def additional_deflection(self, bearing: Bearing, angle, frame_angle: float = 0.0) -> np.ndarray:
        """Additional deflection Delta [m] of Eq. (5b) at ``angle``, the kernel's arithmetic.

        For a race defect ``angle`` is the ball's angle and the defect stands at position +
        ``frame_angle`` (0 for the outer race, the shaft angle for the inner). For a ball defect
        ``angle`` is the spin angle of its ball, and the contact with either race counts.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        angle : array_like
            Ball angle (race defect) or spin angle of its ball (ball defect) [rad], any shape.
        frame_angle : float or array_like, default 0.0
            Angle of the defect's frame [rad] (0 for the outer race, the shaft angle for the inner
            race), broadcast against ``angle``.

        Returns
        -------
        numpy.ndarray
            Delta [m], the shape of ``angle``; 0 outside the defect.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> d = bm.Defect(0.0, 1e-3)
        >>> print((d.additional_deflection(bm.load_bearing(), [-0.01, 0.0, 0.02, 0.04]) * 1e6).round(2))
        [  0.   -31.61  -2.86  30.95]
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
