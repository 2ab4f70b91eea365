"""Static load distribution over the balls with clearance (paper Eqs. 4, 5a, 6a).

The static equilibrium of the inner ring under a radial load W along +X solves

    sum_i K <x cos(theta_i) + y sin(theta_i) - gamma>_+^(3/2) (cos theta_i, sin theta_i) = (W, 0)

(Eqs. 6c-6d with Delta = 0 and no motion), <.>_+ the positive part: a ball outside the load zone
carries nothing. Eq. (4) describes the same distribution in closed form,
Q(psi) = Q_max [1 - (1 - cos psi)/(2 eps)]^(3/2). Written with Eq. (5a)'s radial clearance gamma and
the ring's radial displacement delta_r, the load-distribution factor is eps = (1 - gamma/delta_r)/2
and delta_max = delta_r - gamma is the largest ball deflection. The paper prints
eps = (1 - gamma/(2 delta_max))/2, which is Harris's form with gamma the *diametral* clearance and
delta_max the ring displacement; with Eq. (5a)'s gamma the form above is the consistent one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .._checks import check_positive, check_real
from .bearing import Bearing, Rig
from .contact import ball_forces, ball_loads, ball_set


@dataclass(frozen=True)
class LoadDistribution:
    """Static equilibrium of the inner ring for one ball-set position.

    Made by :func:`static_equilibrium`. Eq. (4)'s Q_max is the load a ball *on the load line* would
    carry; :attr:`largest_ball_load`, the largest load an actual ball carries, is smaller unless a
    ball sits on the load line.

    Parameters
    ----------
    x, y : float
        Displacement of the ring [m].
    ball_angles : numpy.ndarray
        Ball angles theta_i [rad], shape (Z,).
    ball_loads : numpy.ndarray
        Ball loads Q_i [N], shape (Z,).
    delta_r : float
        Displacement of the ring along the load [m], hypot(x, y).
    delta_max : float
        Largest ball deflection, delta_r - gamma [m].
    epsilon : float
        Load-distribution factor eps of Eq. (4) [-], (1 - gamma / delta_r) / 2.
    q_max_eq4 : float
        Eq. (4)'s Q_max = K delta_max^(3/2) [N].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> eq = bm.static_equilibrium(bm.load_bearing(), 424.0)
    >>> print(f"delta_r {eq.delta_r * 1e6:.2f} um, eps {eq.epsilon:.4f}, Q_max {eq.q_max_eq4:.1f} N")
    delta_r 49.11 um, eps 0.2964, Q_max 246.3 N
    >>> print(eq.ball_loads.round(1))
    [246.3 116.    0.    0.    0.    0.    0.    0.  116. ]
    """

    x: float
    y: float
    ball_angles: np.ndarray
    ball_loads: np.ndarray
    delta_r: float
    delta_max: float
    epsilon: float
    q_max_eq4: float

    @property
    def largest_ball_load(self) -> float:
        """The largest load an actual ball carries [N]."""
        return float(np.max(self.ball_loads))

    @property
    def zone_half_angle(self) -> float:
        """Half-angle psi_l [rad] of the load zone, about the ring's displacement.

        Eq. (4)'s load vanishes at cos psi_l = 1 - 2 eps = gamma / delta_r (Harris ch. 7); the zone
        is centred on the ring's displacement (the load line when y = 0); pi/2 at zero clearance.
        """
        return float(np.arccos(np.clip(1.0 - 2.0 * self.epsilon, -1.0, 1.0)))

    def eq4_loads(self, psi) -> np.ndarray:
        """Ball load Q(psi) of Eq. (4) with this equilibrium's Q_max and eps.

        Q(psi) = Q_max [1 - (1 - cos psi)/(2 eps)]^(3/2), zero outside the load zone.

        Parameters
        ----------
        psi : array_like
            Angle from the load line [rad].

        Returns
        -------
        numpy.ndarray
            Q [N], the shape of ``psi``.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> eq = bm.static_equilibrium(bm.load_bearing(), 424.0)
        >>> print(eq.eq4_loads([0.0, 0.5, 1.5]).round(1))
        [246.3 174.1   0. ]
        """
        base = 1.0 - (1.0 - np.cos(np.asarray(psi, float))) / (2.0 * self.epsilon)
        return self.q_max_eq4 * np.clip(base, 0.0, None) ** 1.5


#: The most negative clearance (the largest preload) a case may carry [m]: an interference fit
#: takes at most some 10-20 um from a small bearing's clearance; the bound lies well beyond it.
MIN_CLEARANCE = -50e-6


def static_equilibrium(
    bearing: Bearing,
    load: float,
    stiffness: float | None = None,
    cage_angle: float = 0.0,
    clearance: float | None = None,
) -> LoadDistribution:
    """Solve the static equilibrium of the inner ring under a radial load along +X.

    The ball loads of Eq. (6a) balance the load W (Eqs. 6c-6d with Delta = 0 and no motion; module
    docstring). The equilibrium is found by nested bracketing (x for the load balance, y for zero
    transverse force), which always converges because both force components are monotone in their
    own displacement.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (Z, its clearance and K by default).
    load : float
        Radial load W [N] along +X, > 0.
    stiffness : float or None, default None
        Load-deflection constant K [N/m^1.5]; None: the bearing's own
        (:attr:`~bearingmodel.model.bearing.Bearing.load_deflection_constant`).
    cage_angle : float, default 0.0
        Angle theta_0 [rad] of ball 1 (theta_i = theta_0 + 2 pi (i-1)/Z); 0 puts it on the load
        line.
    clearance : float or None, default None
        Radial clearance gamma [m], >= -50e-6 (negative: a preload,
        :class:`~bearingmodel.model.case.Case`); None: the bearing's.

    Returns
    -------
    LoadDistribution
        The ring's displacement, the ball loads and the quantities of Eq. (4).

    Raises
    ------
    ValueError
        If ``load`` or ``stiffness`` is not positive, or ``clearance`` is below -50e-6 m.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> b = bm.load_bearing()
    >>> eq = bm.static_equilibrium(b, 424.0)
    >>> print(f"x = {eq.x * 1e6:.3f} um, largest ball load {eq.largest_ball_load:.1f} N")
    x = 49.113 um, largest ball load 246.3 N
    >>> eq0 = bm.static_equilibrium(b, 424.0, clearance=0.0)
    >>> print(f"load zone half-angle {eq0.zone_half_angle:.4f} rad")
    load zone half-angle 1.5708 rad
    """
    W = check_positive("load", load, " N")
    K = bearing.load_deflection_constant if stiffness is None else check_positive("stiffness", stiffness, " N/m^1.5")
    gap = bearing.clearance if clearance is None else check_real("clearance", clearance, lo=MIN_CLEARANCE, unit=" m")
    theta0 = check_real("cage_angle", cage_angle, unit=" rad")
    Z = bearing.n_balls
    angles = theta0 + 2.0 * math.pi * np.arange(Z) / Z
    # Upper bound on the displacement: the load carried by one ball on the load line alone (a
    # preload, gap < 0, only shortens it).
    span = abs(gap) + (W / K) ** (2.0 / 3.0) * 2.0 + 1e-12

    c, s, g = ball_set(angles, gap)  # once: brentq calls the force hundreds of times

    def y_for(x):
        f = lambda y: ball_forces(x, y, c, s, K, g, 0)[1]
        lo, hi = -span, span
        flo, fhi = f(lo), f(hi)
        if flo == 0.0 and fhi == 0.0:
            return 0.0
        return brentq(f, lo, hi, xtol=1e-18, rtol=1e-15, maxiter=500)

    def fx_residual(x):
        return ball_forces(x, y_for(x), c, s, K, g, 0)[0] - W

    x = brentq(fx_residual, 0.0, 2.0 * span, xtol=1e-18, rtol=1e-15, maxiter=500)
    y = y_for(x)
    q = np.empty(Z)
    ball_loads(x, y, c, s, K, g, q)
    delta_r = math.hypot(x, y)
    delta_max = delta_r - gap
    return LoadDistribution(
        x=x,
        y=y,
        ball_angles=angles,
        ball_loads=q,
        delta_r=delta_r,
        delta_max=delta_max,
        epsilon=0.5 * (1.0 - gap / delta_r),
        q_max_eq4=K * delta_max**1.5,
    )


def linear_stiffness(
    bearing: Bearing, load: float, stiffness: float | None = None, clearance: float | None = None
) -> float:
    """Tangent radial stiffness dF_x/dx [N/m] at the static equilibrium (ball 1 on the load line).

    d/dx of sum_i K delta_i^(3/2) cos theta_i = sum_i (3/2) K delta_i^(1/2) cos^2 theta_i over the
    loaded balls (Eq. 6c differentiated), at :func:`static_equilibrium`.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing.
    load : float
        Radial load W [N], > 0.
    stiffness : float or None, default None
        K [N/m^1.5]; None: the bearing's own.
    clearance : float or None, default None
        gamma [m]; None: the bearing's.

    Returns
    -------
    float
        k_lin [N/m].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> print(f"{bm.linear_stiffness(bm.load_bearing(), 424.0):.4e} N/m")
    2.4277e+07 N/m
    """
    K = bearing.load_deflection_constant if stiffness is None else stiffness
    eq = static_equilibrium(bearing, load, K, clearance=clearance)
    gap = bearing.clearance if clearance is None else clearance
    d = np.clip(eq.x * np.cos(eq.ball_angles) + eq.y * np.sin(eq.ball_angles) - gap, 0.0, None)
    return float(np.sum(1.5 * K * np.sqrt(d) * np.cos(eq.ball_angles) ** 2))


@dataclass(frozen=True)
class LinearisedRotor:
    """The rotor of Eqs. (10)-(11) linearised at its static equilibrium.

    Made by :func:`linearised_rotor`.

    Parameters
    ----------
    k_lin : float
        Tangent radial stiffness [N/m] (:func:`linear_stiffness`).
    omega_n : float
        Natural angular frequency sqrt(k_lin / M) [rad/s].
    zeta : float
        Damping ratio C / (2 M omega_n) [-].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> lin = bm.linearised_rotor(bm.load_rig())
    >>> print(f"{lin.natural_frequency:.1f} Hz, zeta = {lin.zeta:.4f}")
    392.1 Hz, zeta = 0.0101
    """

    k_lin: float
    omega_n: float
    zeta: float

    @property
    def natural_frequency(self) -> float:
        """Natural frequency omega_n / 2 pi [Hz]."""
        return self.omega_n / (2.0 * math.pi)


def linearised_rotor(
    rig: Rig, load: float | None = None, stiffness: float | None = None, clearance: float | None = None
) -> LinearisedRotor:
    """Linearise the rig's rotor at its static equilibrium.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig (mass M, damping C, bearing).
    load : float or None, default None
        Radial load W [N]; None: the rig's.
    stiffness : float or None, default None
        K [N/m^1.5]; None: the bearing's own.
    clearance : float or None, default None
        gamma [m]; None: the bearing's.

    Returns
    -------
    LinearisedRotor
        k_lin [N/m], omega_n [rad/s] and zeta [-].

    See Also
    --------
    bearingmodel.model.dynamics.stable_step : The integrators' step limits from it.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> lin = bm.linearised_rotor(bm.load_rig())
    >>> print(f"k_lin {lin.k_lin:.4e} N/m, omega_n {lin.omega_n:.1f} rad/s")
    k_lin 2.4277e+07 N/m, omega_n 2463.6 rad/s
    """
    W = rig.load if load is None else load
    k = linear_stiffness(rig.bearing, W, stiffness, clearance=clearance)
    wn = math.sqrt(k / rig.mass)
    return LinearisedRotor(k_lin=k, omega_n=wn, zeta=rig.damping / (2.0 * rig.mass * wn))
