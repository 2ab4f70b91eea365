"""A defect on the outer race: fixed in space, met by every ball at BPFO (the paper's case)."""

from __future__ import annotations

from ..bearing import Bearing
from ..kinematics import DefectFrequencies, cage_speed
from .base import Location, geometric_depth


class OuterRace(Location):
    """Outer race, stationary (Section 2.3). The width runs along the outer raceway, radius
    R_o = (d_m + D cos alpha)/2; position 0 is on the load line (+X, "just below the load")."""

    name = "outer"
    label = "outer race"
    frame = "fixed"
    line_name = "BPFO"
    modulation = None

    def radius(self, bearing: Bearing) -> float:
        return bearing.outer_raceway_radius

    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        """One contact; the raceway is taken as flat across the defect (notebook 03's choice for the
        reproduction). Its concave curvature would lower the drop by R_o - sqrt(R_o^2 - L^2/4),
        5.3 um (17 %) at 1 mm on the 6205 (notebook 11 prints both)."""
        return ((0.0, geometric_depth(bearing.ball_diameter, width)),)

    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        spacing = bearing.ball_spacing * self.radius(bearing)
        return min(spacing, bearing.ball_diameter), (
            f"the ball spacing on the outer raceway, {spacing:.6g} m, and the ball diameter, "
            f"{bearing.ball_diameter:.6g} m: the paper's model has one ball in a defect at a time and a ball "
            "that spans the gap"
        )

    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        return cage_speed(bearing, shaft_speed)

    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        return freqs.bpfo
