"""What a defect location must say: where a defect is, how wide it looks, how deep a ball drops.

A localized defect of width L (a spall, an EDM slot) lies on one of three surfaces. Each location is
one small class (outer.py, inner.py, ball.py) behind this interface, and the rest of the model asks
it only these things:

* ``frame``: the angle of the kinematics the defect turns with (``"fixed"`` in space, ``"shaft"``,
  ``"spin"`` of its ball; :data:`bearingmodel.kinematics.FRAMES`). The kernel places the defect at
  position + that angle at every step.
* ``on_ball``: whether the defect rides on one ball (and meets both races) or lies on a race (and
  meets every ball in turn).
* ``direction``: +1 if a ball runs through the defect in the sense of the cage's rotation, as seen
  in the defect's frame (outer race: the balls go round; ball: the contact runs over the ball as it
  spins), -1 if against it (inner race: the ring overtakes the balls, so in its frame they run
  backwards). The position is always the edge a ball enters by; the zone extends from it in the
  sense of ``direction``.
* :meth:`radius`: the radius the width is measured on, so the defect spans L / radius [rad].
* :meth:`contacts`: where on its path the defect meets a race and how deep the ball drops there,
  the default pulse amplitudes (one contact for a race defect, two for a ball's).
* :meth:`width_limit`: the widest defect the one-ball-in-a-defect model can take.
* :meth:`relative_speed` and :meth:`characteristic_frequency`: how fast balls meet it and at which
  frequency (Eqs. 1-3).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod

from .._checks import check_positive, check_real
from ..bearing import Bearing
from ..kinematics import FRAMES, DefectFrequencies


def chord_sag(radius: float, chord: float) -> float:
    """Depth of a circular arc of ``radius`` below a chord of length ``chord``: R - sqrt(R^2 - c^2/4) [m]."""
    return radius - math.sqrt(radius * radius - 0.25 * chord * chord)


def geometric_depth(ball_diameter: float, width: float, race_radius: float = math.inf) -> float:
    """Drop of a ball of diameter D into a defect of width L [m] on a race of radius R (chord L).

    Flat race (``race_radius`` = inf, the default): r - sqrt(r^2 - L^2/4), r = D/2, the scale chosen
    for the paper's outer race (notebook 03; the paper gives the pulse amplitude only as "+-1"):
    7.9, 31.6 and 71.5 um for 0.5, 1.0 and 1.5 mm on a 7.94 mm ball.

    Convex race (``race_radius`` = R > 0, the inner raceway): the ball rests on both edges of the
    gap, at (+-L/2, sqrt(R^2 - L^2/4)) from the ring's centre, so its centre sits at
    sqrt(R^2 - L^2/4) + sqrt(r^2 - L^2/4) instead of R + r: the drop is the sum of the two sags,
    (r - sqrt(r^2 - L^2/4)) + (R - sqrt(R^2 - L^2/4)). A concave race (the outer raceway, R < 0
    here) gives their difference. Geometry as in Sawalhi & Randall, MSSP 22 (2008) 1924 and Ahmadi
    et al., MSSP 52-53 (2015) 309; the same holds for a gap on the ball meeting a race, with the
    roles of the two surfaces exchanged.
    """
    D = check_positive("ball_diameter", ball_diameter, " m")
    r = 0.5 * D
    L = check_real("width", width, lo=0.0, hi=D, lo_open=True, hi_open=True, unit=" m")
    drop = chord_sag(r, L)
    if math.isinf(race_radius):
        return drop
    R = check_real("race_radius", race_radius, unit=" m")
    if abs(R) <= 0.5 * L:
        raise ValueError(f"race_radius = {R!r} m is out of range: allowed |race_radius| > width/2 = {0.5 * L:.6g} m")
    return drop + math.copysign(chord_sag(abs(R), L), R)


class Location(ABC):
    """One defect location. Subclasses set ``name``, ``label``, ``frame``, ``on_ball``, ``direction``,
    ``line_name`` (the name of its line: BPFO, BPFI, 2xBSF), ``modulation`` (the attribute of
    :class:`~bearingmodel.kinematics.DefectFrequencies` its line's sidebands are spaced by, as the
    defect or the loaded ball passes through the load zone: ``"shaft"``, ``"ftf"``, or None for a
    defect fixed in the load zone) and the methods below."""

    name: str = ""
    label: str = ""  # in words, for messages: "outer race", "inner race", "rolling-element"
    line_name: str = ""
    modulation: str | None = None
    frame: str = "fixed"
    on_ball: bool = False
    direction: float = 1.0

    @property
    def frame_code(self) -> int:
        return FRAMES[self.frame]

    @abstractmethod
    def radius(self, bearing: Bearing) -> float:
        """The radius [m] the defect's width is measured on."""

    @abstractmethod
    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        """(offset [rad], drop [m]) of each race contact the defect meets: it meets one while
        position + frame angle - offset, in the sense of ``direction``, lies in [0, L/radius), and
        the ball drops by ``drop`` there (the default pulse amplitude, :func:`geometric_depth`)."""

    @abstractmethod
    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        """(largest allowed width [m], the reason in words)."""

    @abstractmethod
    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        """Angular speed [rad/s] of the balls relative to the defect's frame."""

    @abstractmethod
    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        """The frequency [Hz] at which balls meet the defect (BPFO, BPFI or 2 x BSF)."""
