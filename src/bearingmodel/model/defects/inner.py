"""A defect on the inner race: it turns with the shaft, and the balls meet it at BPFI.

Its position is measured on the inner ring from +X at shaft angle 0; at time t it stands at
position + theta_s(t). The ring turns faster than the cage, so in the ring's frame the balls run
backwards (``direction = -1``): a ball enters by the edge at ``position`` and leaves by the one at
position - L/R_i. The width runs along the inner raceway, radius R_i = (d_m - D cos alpha)/2, and
the ball drops into it by the sags of both convex surfaces (:func:`.base.geometric_depth` with
R = R_i): 31.6 + 8.0 = 39.7 um for 1 mm on the 6205. Because the ring carries the defect through
the load zone once per shaft turn, the impacts are modulated at the shaft frequency (Randall &
Antoni, MSSP 25 (2011) 485); here that follows from the ball loads of Eqs. 10-11, with no
modulation term (notebook 11 shows it).
"""

from __future__ import annotations

from ..bearing import Bearing
from ..kinematics import DefectFrequencies, cage_speed
from .base import Location, geometric_depth


class InnerRace(Location):
    """The inner race: turns with the shaft, met by the balls at BPFI (module docstring).

    No constructor parameters; the instance is ``LOCATIONS["inner"]``
    (:data:`bearingmodel.model.defects.LOCATIONS`).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.defects import LOCATIONS
    >>> rig = bm.load_rig()
    >>> inner = LOCATIONS["inner"]
    >>> round(inner.characteristic_frequency(bm.defect_frequencies(rig.bearing, rig.shaft_speed)), 2)
    216.61
    >>> [(round(offset, 1), round(drop * 1e6, 1)) for offset, drop in inner.contacts(rig.bearing, 1e-3)]
    [(0.0, 39.7)]
    """

    name = "inner"
    pit_race = "inner"
    label = "inner race"
    line_name = "BPFI"
    modulation = "shaft"
    frame = "shaft"
    direction = -1.0

    def radius(self, bearing: Bearing) -> float:
        """Radius of the inner raceway at the ball contact, R_i = (d_m - D cos alpha)/2 [m].

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        float
            The radius [m].
        """
        return bearing.inner_raceway_radius

    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        """One contact, with the ball's drop into a gap on the convex inner raceway.

        The drop is the sum of the sags of both convex surfaces
        (:func:`~bearingmodel.model.defects.base.geometric_depth` with R = R_i).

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
        return ((0.0, geometric_depth(bearing.ball_diameter, width, race_radius=self.radius(bearing))),)

    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        """Widest defect: the ball spacing on the inner raceway and the ball diameter.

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
            f"the ball spacing on the inner raceway, {spacing:.6g} m, and the ball diameter, "
            f"{bearing.ball_diameter:.6g} m: one ball in a defect at a time, and a ball that spans the gap"
        )

    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        """Speed of the ring past the balls, omega_s - omega_c [rad/s].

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
        return shaft_speed - cage_speed(bearing, shaft_speed)

    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        """BPFI [Hz]: the frequency at which balls meet an inner-race defect.

        Parameters
        ----------
        freqs : bearingmodel.model.kinematics.DefectFrequencies
            The characteristic frequencies at the shaft speed.

        Returns
        -------
        float
            The frequency [Hz].
        """
        return freqs.bpfi
