"""A defect on the outer race: fixed in space, met by every ball at BPFO (the paper's case)."""

from __future__ import annotations

import math

from ..bearing import Bearing
from ..kinematics import DefectFrequencies, cage_speed
from .base import Location, geometric_depth


class OuterRace(Location):
    """The outer race, stationary (Section 2.3): the paper's defect location.

    The width runs along the outer raceway, radius R_o = (d_m + D cos alpha)/2; position 0 is on
    the load line (+X, "just below the load"). No constructor parameters; the instance is
    ``LOCATIONS["outer"]`` (:data:`bearingmodel.model.defects.LOCATIONS`).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.defects import LOCATIONS
    >>> rig = bm.load_rig()
    >>> outer = LOCATIONS["outer"]
    >>> round(outer.characteristic_frequency(bm.defect_frequencies(rig.bearing, rig.shaft_speed)), 2)
    143.39
    >>> round(outer.relative_speed(rig.bearing, rig.shaft_speed), 3)  # the cage speed
    100.106
    """

    name = "outer"
    label = "outer race"
    frame = "fixed"
    line_name = "BPFO"
    modulation = None

    def radius(self, bearing: Bearing) -> float:
        """Radius of the outer raceway at the ball contact, R_o [m].

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        float
            The radius [m].
        """
        return bearing.outer_raceway_radius

    def pit_ball(self, equilibrium, centre: float, stiffness: float, clearance: float) -> tuple[float, float]:
        """The ball at the pit's centre psi, Eq. (6a) at the ring's static displacement:
        delta = x cos psi + y sin psi - gamma, Q = K delta^1.5 (both 0 outside the load zone).
        Parameters and returns: :meth:`Location.pit_ball <bearingmodel.model.defects.base.Location.pit_ball>`."""
        delta = max(equilibrium.x * math.cos(centre) + equilibrium.y * math.sin(centre) - clearance, 0.0)
        return stiffness * delta**1.5, delta

    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        """One contact, with the ball's drop into a gap on a flat race.

        The raceway is taken as flat across the defect (notebook 03's choice for the reproduction).
        Its concave curvature would lower the drop by R_o - sqrt(R_o^2 - L^2/4), 5.3 um (17 %) at
        1 mm on the 6205 (notebook 11 prints both).

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        width : float
            Width L of the defect [m].

        Returns
        -------
        tuple of tuple of float
            One (offset [rad], drop [m]) per contact.
        """
        return ((0.0, geometric_depth(bearing.ball_diameter, width)),)

    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        """Widest defect: the ball spacing on the outer raceway and the ball diameter.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        tuple of (float, str)
            The largest allowed width [m] and the reason in words.
        """
        spacing = bearing.ball_spacing * self.radius(bearing)
        return min(spacing, bearing.ball_diameter), (
            f"the ball spacing on the outer raceway, {spacing:.6g} m, and the ball diameter, "
            f"{bearing.ball_diameter:.6g} m: the paper's model has one ball in a defect at a time and a ball "
            "that spans the gap"
        )

    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        """Speed of the balls past the fixed outer race: the cage speed omega_c [rad/s].

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        shaft_speed : float
            Shaft speed omega_s [rad/s].

        Returns
        -------
        float
            The relative speed [rad/s].
        """
        return cage_speed(bearing, shaft_speed)

    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        """BPFO [Hz]: the frequency at which balls meet an outer-race defect.

        Parameters
        ----------
        freqs : bearingmodel.model.kinematics.DefectFrequencies
            The characteristic frequencies at the shaft speed.

        Returns
        -------
        float
            The frequency [Hz].
        """
        return freqs.bpfo
