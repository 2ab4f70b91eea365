"""A defect on a rolling element: it turns with its ball's spin and is carried round by the cage.

The defect sits on ball ``ball`` (0 .. Z-1, ball 0 at the cage angle theta_0) at ``position``
[rad] on the ball's great circle, measured so that spin angle + position = 0 faces the outer race.
It meets the outer race when that angle is in [0, L/r) and the inner race half a spin turn later
(in [pi, pi + L/r)), r = D/2: two impacts per spin turn, lines at 2 x BSF (Harris ch. 8;
Randall & Antoni 2011). Each adds Delta to that ball's gap: the ball's two contacts lie on one
line, in series, so a gap at either one adds to the clearance of that ball in Eq. (5b).

Depth at each contact (:func:`.base.geometric_depth`, the gap on the ball with the race's surface
dipping into it): against the outer race the race is taken as flat, as for an outer-race defect
(31.6 um for 1 mm); against the convex inner race the two sags add (39.7 um). Left out: the
ball's spin axis is taken as fixed (a real ball's axis wanders, so the defect may roll out of the
contact track, Smith & Randall 2015 §6.4), there is no slip, and the ball's own mass and the cage
are not modelled (the ball stays at its cage position).
"""

from __future__ import annotations

import math

from ..bearing import Bearing
from ..kinematics import DefectFrequencies, ball_spin_speed
from .base import Location, geometric_depth


class RollingElement(Location):
    name = "ball"
    label = "rolling-element"
    line_name = "2xBSF"
    modulation = "ftf"
    frame = "spin"
    on_ball = True

    def radius(self, bearing: Bearing) -> float:
        return 0.5 * bearing.ball_diameter

    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        D = bearing.ball_diameter
        return (
            (0.0, geometric_depth(D, width)),
            (math.pi, geometric_depth(D, width, race_radius=bearing.inner_raceway_radius)),
        )

    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        half = 0.5 * math.pi * bearing.ball_diameter
        return min(half, bearing.ball_diameter), (
            f"half the ball's circumference, {half:.6g} m (the outer and inner contacts must not overlap), "
            f"and the ball diameter, {bearing.ball_diameter:.6g} m"
        )

    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        return ball_spin_speed(bearing, shaft_speed)

    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        return freqs.two_bsf
