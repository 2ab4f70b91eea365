"""The pulse shapes of a defect (paper Section 2.3, Eqs. 8a-9d): one table for numpy and the kernel.

Each shape is a function S(u) on u in [0, 1), the position of the ball inside the defect (0 at
entry, 1 at exit); the additional deflection of Eq. (5b) is Delta = depth * S(u). The shapes are
written once, in :func:`shape_value` (compiled with numba); the time-stepping kernel calls it
directly and :func:`pulse_shape` is the same function vectorised for numpy arrays.

* ``hermite`` (the paper's): S(u) = -4u^3 + 6u^2 - 1 (Eq. 9c), the cubic Hermite blend of
  P0 = -1 at entry and P1 = +1 at exit with zero end tangents (Eq. 9a).
* ``rectangular``: 1; ``triangular``: ``1 - |2u - 1|``; ``half_sine``: sin(pi u), the shapes the paper
  argues against (Section 2.3, after Patil et al. 2010 and Tandon & Choudhury 1997).
* ``hermite_flipped``: -S(u), the same blend from +1 to -1: the ball is unloaded at entry ("loss of
  contact", Section 2.3's narrative) and pressed at exit. The sign variant of notebook 04.
* ``ball_path``: ``(1 - |2u - 1|)^2``, the path of a ball of finite size over a gap deeper than its
  drop (an EDM slot, a spall), not the paper's. The ball rolls in pivoting on the entry edge, its
  centre sinking by r - sqrt(r^2 - s^2) ~ s^2 / (2 r) after a run s, until it meets the exit edge
  halfway, and climbs out pivoting on that edge (Sawalhi & Randall 2008, MSSP 22, 1924-1951;
  Moazen-Ahmadi & Howard 2016, JSV 366: the finite size of the ball sets the path): the gap opens
  smoothly (zero slope at entry and exit), the path turns abruptly where the ball strikes the exit
  edge, and the ball is never pressed. The parabola stands for the circle to a relative error
  of about w^2 / (16 r^2) at most (0.11 % for a 0.53 mm slot under a 7.94 mm ball). On a curved
  race the path is still a parabola to second order and only its depth changes; the depth is the
  location's geometric drop (:func:`~bearingmodel.model.defects.base.geometric_depth`: the outer
  race taken as flat, which puts the drop of a 0.53 mm gap some 20 % above the concave race's, the
  inner race's convexity included). The picture is two-dimensional: a slot across the whole track,
  or a pit wider than the ball's contact; a round pit narrower than the contact ellipse holds the
  ball on both sides, which ``ball_path`` does not describe.
* ``pit``: ``2 sqrt(u (1 - u))``, a round pit narrower across the track than the ball's contact
  ellipse (CWRU's EDM pits; not the paper's). The ball does not drop: it stays held by the contact
  on both sides of the pit and loses the Hertz pressure the pit's area carried
  (:func:`~bearingmodel.model.defects.base.pit_load_loss`). As the contact's centre crosses the pit,
  the chord of the disc under it is 2 sqrt(c^2 - y^2) = 2 c S(u), and for a pit small against the
  contact's length across the track the share lost grows as that chord (the strip's
  (3w - w^3)/2 to first order in w), so S(u) is the share relative to the centre's. Its depth is
  the drop that takes that share off the ball's load at its deflection
  (:func:`~bearingmodel.model.defects.base.pit_depth`, given by ``simulate`` from each case's static
  equilibrium: the ball at an outer-race pit, the most loaded ball for a pit that turns). Left out:
  the contact's own length along the track, comparable to the smallest pit's diameter, which makes
  the real course longer and smoother; the cubic term of the strip's share (3 % of it at w = 0.3,
  9 % at 0.5, 16 % at 0.65); the share's nonlinear map to the drop away from the centre; the
  load a turning pit meets away from the load line; the inner race's own contact for a ball's pit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..._checks import check_choice

#: Shape name -> the integer code :func:`~bearingmodel.model.defects.pulses.shape_value` and the kernel use. The order is fixed.
SHAPES = {
    "hermite": 0,
    "rectangular": 1,
    "triangular": 2,
    "half_sine": 3,
    "hermite_flipped": 4,
    "ball_path": 5,
    "pit": 6,
}


@numba.njit(cache=True, error_model="numpy", inline="always")
def shape_value(code, u):
    """S(u) of shape ``code`` at u in [0, 1): the one definition of every shape.

    Compiled with numba (inlined into the kernel); the module docstring gives the shapes.

    Parameters
    ----------
    code : int
        The shape's code in :data:`SHAPES`.
    u : float
        Place of the ball in the defect [-], 0 at entry, 1 at exit.

    Returns
    -------
    float
        S(u) [-].

    Examples
    --------
    >>> from bearingmodel.model.defects.pulses import SHAPES, shape_value
    >>> shape_value(SHAPES["hermite"], 0.0), shape_value(SHAPES["triangular"], 0.25)
    (-1.0, 0.5)
    """
    if code == 0:
        return -4.0 * u * u * u + 6.0 * u * u - 1.0
    if code == 1:
        return 1.0
    if code == 2:
        return 1.0 - abs(2.0 * u - 1.0)
    if code == 3:
        return math.sin(math.pi * u)
    if code == 4:
        return 4.0 * u * u * u - 6.0 * u * u + 1.0
    if code == 6:
        return 2.0 * math.sqrt(max(u * (1.0 - u), 0.0))
    v = 1.0 - abs(2.0 * u - 1.0)
    return v * v


@numba.vectorize(["float64(int64, float64)"], cache=True)
def _shape_ufunc(code, u):
    return shape_value(code, u)


def pulse_shape(shape: str, u):
    """The dimensionless pulse ``shape`` at u (zero outside [0, 1)), the kernel's arithmetic.

    :func:`shape_value` vectorised for numpy arrays.

    Parameters
    ----------
    shape : str
        One of :data:`SHAPES`.
    u : array_like
        Place of the ball in the defect [-].

    Returns
    -------
    numpy.ndarray
        S(u) [-], the shape of ``u``; 0 outside [0, 1).

    Raises
    ------
    ValueError
        If ``shape`` is not one of :data:`SHAPES`.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> print(bm.pulse_shape("hermite", [-0.1, 0.0, 0.5, 0.999, 1.0]).round(3))
    [ 0. -1.  0.  1.  0.]
    """
    check_choice("shape", shape, SHAPES)
    u = np.asarray(u, float)
    inside = (u >= 0.0) & (u < 1.0)
    return np.where(inside, _shape_ufunc(SHAPES[shape], np.clip(u, 0.0, 1.0)), 0.0)


def hermite_basis(t):
    """The four cubic Hermite blending functions (Eqs. 8a-8d).

    Parameters
    ----------
    t : array_like
        Curve parameter [-], in [0, 1].

    Returns
    -------
    tuple of numpy.ndarray
        (H0, H1, H2, H3) at ``t``: 2t^3 - 3t^2 + 1, -2t^3 + 3t^2, t^3 - 2t^2 + t and t^3 - t^2.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> [float(h) for h in bm.hermite_basis(0.5)]
    [0.5, 0.5, 0.125, -0.125]
    """
    t = np.asarray(t, float)
    return (2 * t**3 - 3 * t**2 + 1, -2 * t**3 + 3 * t**2, t**3 - 2 * t**2 + t, t**3 - t**2)


def hermite_basis_derivative(t):
    """Slopes of the four Hermite blending functions (the coefficients of Eq. 9b).

    Parameters
    ----------
    t : array_like
        Curve parameter [-], in [0, 1].

    Returns
    -------
    tuple of numpy.ndarray
        (H0', H1', H2', H3') at ``t``.

    Examples
    --------
    >>> from bearingmodel.model.defects.pulses import hermite_basis_derivative
    >>> [float(h) for h in hermite_basis_derivative(0.5)]
    [-1.5, 1.5, -0.25, -0.25]
    """
    t = np.asarray(t, float)
    return (6 * t**2 - 6 * t, -6 * t**2 + 6 * t, 3 * t**2 - 4 * t + 1, 3 * t**2 - 2 * t)


def hermite_curve(t, p0, p1, m0=0.0, m1=0.0):
    """Cubic Hermite curve, Eq. (9a): P(t) = H0 P0 + H1 P1 + H2 P0' + H3 P1'.

    Parameters
    ----------
    t : array_like
        Curve parameter [-], in [0, 1].
    p0, p1 : float
        Values at t = 0 and t = 1.
    m0, m1 : float, default 0.0
        Tangents P0' and P1' at t = 0 and t = 1.

    Returns
    -------
    numpy.ndarray
        P(t), the shape of ``t``.

    Examples
    --------
    >>> from bearingmodel.model.defects.pulses import hermite_curve
    >>> print(hermite_curve([0.0, 0.5, 1.0], -1.0, 1.0))
    [-1.  0.  1.]
    """
    h0, h1, h2, h3 = hermite_basis(t)
    return h0 * p0 + h1 * p1 + h2 * m0 + h3 * m1


def hermite_pulse(t):
    """The paper's pulse, Eq. (9c): S(t) = -4t^3 + 6t^2 - 1 on the closed interval [0, 1].

    The ``hermite`` shape (:func:`hermite_curve` from P0 = -1 to P1 = +1 with zero end tangents),
    not cut off at t = 1.

    Parameters
    ----------
    t : array_like
        Curve parameter [-].

    Returns
    -------
    numpy.ndarray
        S(t) [-], the shape of ``t``.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> print(bm.hermite_pulse([0.0, 0.5, 1.0]))
    [-1.  0.  1.]
    """
    return _shape_ufunc(SHAPES["hermite"], np.asarray(t, float))
