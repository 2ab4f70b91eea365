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

from ._checks import check_positive, check_real
from .bearing import Bearing, Rig
from .contact import ball_forces, ball_loads, ball_set


@dataclass(frozen=True)
class LoadDistribution:
    """Static equilibrium for one ball-set position.

    ``x``, ``y`` ring displacement [m]; ``ball_angles`` [rad] and ``ball_loads`` Q_i [N];
    ``delta_r`` the displacement along the load [m]; ``delta_max`` = delta_r - gamma [m];
    ``epsilon`` the load-distribution factor of Eq. (4); ``q_max_eq4`` = K delta_max^(3/2) [N],
    Eq. (4)'s Q_max, the load a ball *on the load line* would carry; ``largest_ball_load`` the largest
    load an actual ball carries [N] (smaller unless a ball sits on the load line).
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
        return float(np.max(self.ball_loads))

    @property
    def zone_half_angle(self) -> float:
        """Half-angle psi_l [rad] of the load zone: Eq. (4)'s load vanishes at cos psi_l = 1 - 2 eps
        = gamma / delta_r (Harris ch. 7), about the ring's displacement (the load line when y = 0);
        pi/2 at zero clearance."""
        return float(np.arccos(np.clip(1.0 - 2.0 * self.epsilon, -1.0, 1.0)))

    def eq4_loads(self, psi) -> np.ndarray:
        """Q(psi) from Eq. (4) with this equilibrium's Q_max and eps (zero outside the load zone)."""
        base = 1.0 - (1.0 - np.cos(np.asarray(psi, float))) / (2.0 * self.epsilon)
        return self.q_max_eq4 * np.clip(base, 0.0, None) ** 1.5


def static_equilibrium(
    bearing: Bearing,
    load: float,
    stiffness: float | None = None,
    cage_angle: float = 0.0,
    clearance: float | None = None,
) -> LoadDistribution:
    """Solve the static equilibrium for radial ``load`` W [N] along +X and ``stiffness`` K [N/m^1.5].

    ``stiffness`` None takes the bearing's own K (:attr:`Bearing.load_deflection_constant`).
    ``cage_angle`` theta_0 places ball 1 (theta_i = theta_0 + 2 pi (i-1)/Z). The equilibrium is
    found by nested bracketing (x for the load balance, y for zero transverse force), which always
    converges because both force components are monotone in their own displacement.
    """
    W = check_positive("load", load, " N")
    K = bearing.load_deflection_constant if stiffness is None else check_positive("stiffness", stiffness, " N/m^1.5")
    gap = bearing.clearance if clearance is None else check_real("clearance", clearance, lo=0.0, unit=" m")
    theta0 = check_real("cage_angle", cage_angle, unit=" rad")
    Z = bearing.n_balls
    angles = theta0 + 2.0 * math.pi * np.arange(Z) / Z
    # Upper bound on the displacement: the load carried by one ball on the load line alone.
    span = gap + (W / K) ** (2.0 / 3.0) * 2.0 + 1e-12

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
    loaded balls (Eq. 6c differentiated). ``stiffness`` None: the bearing's own K.
    """
    K = bearing.load_deflection_constant if stiffness is None else stiffness
    eq = static_equilibrium(bearing, load, K, clearance=clearance)
    gap = bearing.clearance if clearance is None else clearance
    d = np.clip(eq.x * np.cos(eq.ball_angles) + eq.y * np.sin(eq.ball_angles) - gap, 0.0, None)
    return float(np.sum(1.5 * K * np.sqrt(d) * np.cos(eq.ball_angles) ** 2))


@dataclass(frozen=True)
class LinearisedRotor:
    """The rotor of Eqs. (10)-(11) linearised at its static equilibrium.

    ``k_lin`` [N/m] (:func:`linear_stiffness`), ``omega_n`` = sqrt(k_lin / M) [rad/s], ``zeta`` =
    C / (2 M omega_n) [-]; ``natural_frequency`` = omega_n / 2 pi [Hz].
    """

    k_lin: float
    omega_n: float
    zeta: float

    @property
    def natural_frequency(self) -> float:
        return self.omega_n / (2.0 * math.pi)


def linearised_rotor(
    rig: Rig, load: float | None = None, stiffness: float | None = None, clearance: float | None = None
) -> LinearisedRotor:
    """The rig's rotor linearised at ``load`` (default the rig's), ``stiffness`` (default the bearing's K)."""
    W = rig.load if load is None else load
    k = linear_stiffness(rig.bearing, W, stiffness, clearance=clearance)
    wn = math.sqrt(k / rig.mass)
    return LinearisedRotor(k_lin=k, omega_n=wn, zeta=rig.damping / (2.0 * rig.mass * wn))
