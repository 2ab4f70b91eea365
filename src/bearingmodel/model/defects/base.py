"""What a defect location must say: where a defect is, how wide it looks, how deep a ball drops.

A localized defect of width L (a spall, an EDM slot) lies on one of three surfaces. Each location is
one small class (:mod:`~bearingmodel.model.defects.outer`, :mod:`~bearingmodel.model.defects.inner`,
:mod:`~bearingmodel.model.defects.ball`) behind this interface, and the rest of the model asks
it only these things:

* ``frame``: the angle of the kinematics the defect turns with (``"fixed"`` in space, ``"shaft"``,
  ``"spin"`` of its ball; :data:`bearingmodel.model.kinematics.FRAMES`). The kernel places the defect at
  position + that angle at every step.
* ``on_ball``: whether the defect rides on one ball (and meets both races) or lies on a race (and
  meets every ball in turn).
* ``direction``: +1 if a ball runs through the defect in the sense of the cage's rotation, as seen
  in the defect's frame (outer race: the balls go round; ball: the contact runs over the ball as it
  spins), -1 if against it (inner race: the ring overtakes the balls, so in its frame they run
  backwards). The position is always the edge a ball enters by; the zone extends from it in the
  sense of ``direction``.
* :meth:`Location.radius`: the radius the width is measured on, so the defect spans L / radius [rad].
* :meth:`Location.contacts`: where on its path the defect meets a race and how deep the ball drops there,
  the default pulse amplitudes (one contact for a race defect, two for a ball's).
* :meth:`Location.width_limit`: the widest defect the one-ball-in-a-defect model can take.
* :meth:`Location.pit_ball` and ``pit_race``: the ball a round pit meets at rest and the contact it
  cuts, which set the pit's depth (:func:`pit_depth`).
* :meth:`Location.relative_speed` and :meth:`Location.characteristic_frequency`: how fast balls meet it and at which
  frequency (Eqs. 1-3).
"""

from __future__ import annotations

import functools
import math
from abc import ABC, abstractmethod

import numpy as np

from ..._checks import check_positive, check_real
from ..bearing import Bearing
from ..contact import contact_ellipse
from ..kinematics import FRAMES, DefectFrequencies


def chord_sag(radius: float, chord: float) -> float:
    """Depth of a circular arc below one of its chords: R - sqrt(R^2 - c^2/4) [m].

    Parameters
    ----------
    radius : float
        Radius R of the arc [m].
    chord : float
        Length c of the chord [m], at most 2 R.

    Returns
    -------
    float
        The sag [m].

    Examples
    --------
    >>> from bearingmodel.model.defects.base import chord_sag
    >>> round(chord_sag(3.97e-3, 1e-3) * 1e6, 2)
    31.61
    """
    return radius - math.sqrt(radius * radius - 0.25 * chord * chord)


def pit_load_loss(diameter: float, semi_major: float, semi_minor: float | None = None) -> float:
    """Share of a ball's Hertz load that stands on a round pit centred under the contact.

    A pit narrower than the contact ellipse does not let the ball drop: the ball stays held by the
    rest of the contact, on both sides of the pit across the track, and loses only the pressure the
    pit's area carried. At a fixed approach (before the contact redistributes its pressure, which
    makes the loss smaller) that share is the integral of the Hertz pressure
    p0 sqrt(1 - x^2/a^2 - y^2/b^2) (Johnson, *Contact Mechanics*, 1985, Section 4.2) over the
    pit's disc x^2 + y^2 < (d/2)^2, x across the track, y along it, divided by the load 2 pi a b p0/3.

    * ``semi_minor`` None: the pit is taken to span the contact along the track (d/2 >= b), so the
      disc becomes the strip ``|x| < d/2``, whose line load (1 - x^2/a^2) integrates in closed form to
      (3u - u^3)/2, u = d/(2a) <= 1 (1 beyond): linear in d for a small pit, where the groove's drop
      of :func:`geometric_depth` grows as d^2.
    * ``semi_minor`` = b: the disc itself, by one quadrature over x of the closed-form integral
      over y: for ``|x| < min(d/2, a)``, with B = b sqrt(1 - x^2/a^2) and Y = min(sqrt(d^2/4 - x^2), B),
      (1/b) int_{-Y}^{Y} sqrt(B^2 - y^2) dy = (Y sqrt(B^2 - Y^2) + B^2 asin(Y/B)) / b.

    Parameters
    ----------
    diameter : float
        The pit's diameter d [m], > 0.
    semi_major, semi_minor : float
        The contact's half-lengths a across the track and b along it [m], > 0
        (:func:`~bearingmodel.model.contact.contact_ellipse`).

    Returns
    -------
    float
        The share of the load lost [-], in (0, 1].

    Raises
    ------
    ValueError
        If a length is not > 0.

    Examples
    --------
    >>> from bearingmodel.model.defects.base import pit_load_loss
    >>> round(pit_load_loss(0.5e-3, 1e-3), 4), pit_load_loss(3e-3, 1e-3)
    (0.3672, 1.0)
    >>> round(pit_load_loss(0.5e-3, 1e-3, 0.1e-3), 4)
    0.3604
    """
    d = check_positive("diameter", diameter)
    a = check_positive("semi_major", semi_major)
    c = 0.5 * d
    if semi_minor is None:
        u = min(c / a, 1.0)
        return 0.5 * (3.0 * u - u**3)
    b = check_positive("semi_minor", semi_minor)
    if c >= max(a, b):  # the disc covers the whole contact
        return 1.0
    # The integrand has square-root ends: at the disc's edge, the ellipse's, and the kink where the
    # two bounds of y cross (:func:`_disc_meets_ellipse`). Split there, each piece x = mid + half
    # sin t, t in [-pi/2, pi/2], makes them smooth, so that Gauss-Legendre converges fast: 48 nodes
    # agree with an adaptive quadrature (scipy's quad to 1e-12) to within 1e-12 over d/a 0.01-3 and
    # b/a 0.001-2: 2e-14 on the grid of tests/test_contact.py, about 4e-13 at worst where the disc's
    # edge nearly meets the ellipse's with b close to a. A fixed rule rather than quad because the
    # data set draws a pit per case, each with its own depth (make bench (d), the pit's row).
    t, w = _half_circle_nodes()
    x_end = min(c, a)
    k = _disc_meets_ellipse(c, a, b)
    edges = [0.0, k, x_end] if 0.0 < k < x_end else [0.0, x_end]
    part = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        half = 0.5 * (hi - lo)
        x = (lo + half) + half * np.sin(t)
        B = b * np.sqrt(np.maximum(1.0 - (x / a) ** 2, 0.0))
        Y = np.minimum(np.sqrt(np.maximum(c * c - x * x, 0.0)), B)
        ratio = np.divide(Y, B, out=np.zeros_like(B), where=B > 0.0)
        over_y = (Y * np.sqrt(np.maximum(B * B - Y * Y, 0.0)) + B * B * np.arcsin(np.minimum(ratio, 1.0))) / b
        part += half * float(np.dot(w * np.cos(t), over_y))
    return min(2.0 * part / (2.0 * math.pi * a * b / 3.0), 1.0)


@functools.lru_cache(maxsize=1)
def _half_circle_nodes(n: int = 48):
    """Gauss-Legendre's n nodes and weights mapped onto [-pi/2, pi/2]."""
    t, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * math.pi * t, 0.5 * math.pi * w


def pit_depth(bearing: Bearing, race: str, diameter: float, ball_load: float, deflection: float) -> float:
    """The drop [m] that takes off a ball the share of its load a round pit takes (shape ``pit``).

    Eq. (6a)'s ball at deflection delta carrying Q = K delta^(3/2) loses the share L of its load
    when its deflection falls by Delta = delta (1 - (1 - L)^(2/3)), since K (delta - Delta)^(3/2) =
    (1 - L) Q. L is :func:`pit_load_loss` of the pit's disc on the Hertz contact ellipse of the ball
    under Q on ``race`` (:func:`~bearingmodel.model.contact.contact_ellipse`): the contact's size
    is Hertz's even where the model's K is not, and delta is the model's.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (its Hertz contact geometry).
    race : {"inner", "outer"}
        The race whose contact the pit cuts (a ball's pit: :meth:`~bearingmodel.model.defects.Defect.with_pit_depth`
        takes the outer race's for both its contacts).
    diameter : float
        The pit's diameter d [m], > 0.
    ball_load : float
        The ball's load Q [N], > 0.
    deflection : float
        The ball's contact deflection delta in the model [m], > 0.

    Returns
    -------
    float
        Delta [m], in (0, delta].

    Raises
    ------
    ValueError
        If a value is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.defects.base import pit_depth
    >>> round(pit_depth(bm.load_bearing(), "outer", 0.1778e-3, 86.6, 14.5e-6) * 1e6, 2)
    2.11
    """
    check_positive("ball_load", ball_load, " N")
    check_positive("deflection", deflection, " m")
    ell = contact_ellipse(bearing, race, ball_load)
    share = pit_load_loss(diameter, ell.semi_major, ell.semi_minor)
    return deflection * (1.0 - (1.0 - share) ** (2.0 / 3.0))


def _disc_meets_ellipse(c: float, a: float, b: float) -> float:
    """abs(x) where the circle x^2 + y^2 = c^2 crosses the ellipse x^2/a^2 + y^2/b^2 = 1 (nan if not)."""
    if a == b:
        return math.nan
    x2 = (c * c - b * b) / (1.0 - (b / a) ** 2)
    return math.sqrt(x2) if 0.0 < x2 < a * a else math.nan


def geometric_depth(ball_diameter: float, width: float, race_radius: float = math.inf) -> float:
    """Drop [m] of a ball of diameter D into a defect of width L on a race of radius R (chord L).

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

    Parameters
    ----------
    ball_diameter : float
        Ball diameter D [m], > 0.
    width : float
        Width L of the defect [m], in (0, D).
    race_radius : float, default math.inf
        Radius R of the race across the defect [m]: inf for a flat race, > 0 for a convex one (the
        inner raceway), < 0 for a concave one (the outer raceway); ``|R|`` > L/2.

    Returns
    -------
    float
        The drop [m], the default pulse amplitude.

    Raises
    ------
    ValueError
        If a value is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> [round(bm.geometric_depth(7.94e-3, w) * 1e6, 1) for w in (0.5e-3, 1.0e-3, 1.5e-3)]
    [7.9, 31.6, 71.5]
    >>> round(bm.geometric_depth(7.94e-3, 1e-3, race_radius=15.55e-3) * 1e6, 1)
    39.7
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
    """One defect location: the interface every location implements (module docstring).

    An abstract base class without constructor parameters; subclasses set the attributes below and
    implement the methods. The instances are in :data:`bearingmodel.model.defects.LOCATIONS`.

    Attributes
    ----------
    name : str
        The location's name, as ``Defect.location`` gives it (``"outer"``, ``"inner"``,
        ``"ball"``).
    label : str
        The location in words, for messages: "outer race", "inner race", "rolling-element".
    line_name : str
        The name of its line: BPFO, BPFI, 2xBSF.
    modulation : str or None
        The attribute of :class:`~bearingmodel.model.kinematics.DefectFrequencies` its line's
        sidebands are spaced by, as the defect or the loaded ball passes through the load zone:
        ``"shaft"``, ``"ftf"``, or None for a defect fixed in the load zone.
    modulation_line : bool
        Whether the line at the modulation rate itself is one of the location's features in an
        envelope spectrum: for a ball, the cage rate FTF at which its defect is carried in and out of
        the load zone (the shaft rate, an inner race's modulation, is the machine's own line).
    frame : str
        The key of :data:`~bearingmodel.model.kinematics.FRAMES` the defect turns with.
    on_ball : bool
        Whether the defect rides on one ball.
    direction : float
        +1 or -1: the sense in which balls run through the defect, in its frame.
    pit_race : str
        The race whose Hertz contact a pit here cuts (:func:`pit_depth`): a race's pit its own; a
        ball's pit meets both races and takes the outer race's contact for both.

    Examples
    --------
    >>> from bearingmodel.model.defects import LOCATIONS
    >>> [(loc.name, loc.line_name, loc.frame, loc.direction) for loc in LOCATIONS.values()]
    [('outer', 'BPFO', 'fixed', 1.0), ('inner', 'BPFI', 'shaft', -1.0), ('ball', '2xBSF', 'spin', 1.0)]
    """

    name: str = ""
    label: str = ""  # in words, for messages: "outer race", "inner race", "rolling-element"
    line_name: str = ""
    modulation: str | None = None
    modulation_line: bool = False
    frame: str = "fixed"
    on_ball: bool = False
    direction: float = 1.0
    pit_race: str = "outer"

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if cls.modulation_line and cls.modulation is None:  # the line is read at the modulation's rate
            raise TypeError(f"{cls.__name__}: modulation_line = True needs a modulation (None here)")

    @property
    def frame_code(self) -> int:
        """Row of the kernel's angle table the defect turns with (:data:`~bearingmodel.model.kinematics.FRAMES`)."""
        return FRAMES[self.frame]

    @abstractmethod
    def radius(self, bearing: Bearing) -> float:
        """The radius [m] the defect's width is measured on.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        float
            The radius [m]; the defect spans L / radius [rad].
        """

    @abstractmethod
    def contacts(self, bearing: Bearing, width: float) -> tuple[tuple[float, float], ...]:
        """Offset and drop of each race contact the defect meets.

        The defect meets a contact while position + frame angle - offset, in the sense of
        ``direction``, lies in [0, L/radius), and the ball drops by ``drop`` there (the default
        pulse amplitude, :func:`geometric_depth`).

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

    def pit_ball(self, equilibrium, centre: float, stiffness: float, clearance: float) -> tuple[float, float]:
        """The load Q [N] and deflection delta [m] of the ball a pit meets at rest, which sets its depth.

        By default, for a pit that turns (inner race, ball): the most loaded ball, Eq. (4)'s Q_max
        and delta_max, which the pit meets each time it passes the load line. A location fixed in
        space (the outer race) overrides it with the ball at the pit's centre.

        Parameters
        ----------
        equilibrium : bearingmodel.model.load_distribution.StaticEquilibrium
            The case's static equilibrium (its load, stiffness and clearance).
        centre : float
            The pit's centre [rad]: its position plus half its angular width in ``direction``.
        stiffness : float
            The case's load-deflection constant K [N/m^1.5].
        clearance : float
            The case's radial clearance gamma [m] (negative: a preload).

        Returns
        -------
        tuple of float
            (Q, delta), both >= 0.
        """
        return equilibrium.q_max_eq4, equilibrium.delta_max

    @abstractmethod
    def width_limit(self, bearing: Bearing) -> tuple[float, str]:
        """The widest defect the one-ball-in-a-defect model can take.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.

        Returns
        -------
        tuple of (float, str)
            The largest allowed width [m] and the reason in words.
        """

    @abstractmethod
    def relative_speed(self, bearing: Bearing, shaft_speed: float) -> float:
        """Angular speed [rad/s] of the balls relative to the defect's frame.

        Parameters
        ----------
        bearing : bearingmodel.model.bearing.Bearing
            The bearing.
        shaft_speed : float
            Shaft speed omega_s [rad/s].

        Returns
        -------
        float
            The relative speed [rad/s] (Eqs. 2-3).
        """

    @abstractmethod
    def characteristic_frequency(self, freqs: DefectFrequencies) -> float:
        """The frequency [Hz] at which balls meet the defect (BPFO, BPFI or 2 x BSF).

        Parameters
        ----------
        freqs : bearingmodel.model.kinematics.DefectFrequencies
            The characteristic frequencies at the shaft speed.

        Returns
        -------
        float
            The frequency [Hz].
        """
