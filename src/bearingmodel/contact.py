"""Hertzian point contact of ball and races: the load-deflection constant K (paper Eqs. 6a, 7a-7c).

The paper writes K_i = 3.587e7 (sum rho_i)^(-1/2) (delta*_i)^(-3/2) "N/mm^1.5" (Eqs. 7b-7c). That
constant is Harris's in English units (lb/in^1.5 with sum rho in 1/in); the same law in SI follows
from Hertz theory with the elastic constants of the two bodies (Harris, *Rolling Bearing Analysis*,
ch. 6):

    delta = (delta*/2) * sum_rho^(1/3) * (3 Q eta / 2)^(2/3),  eta = (1-nu_I^2)/E_I + (1-nu_II^2)/E_II

so Q = K delta^(3/2) with K = (2/delta*)^(3/2) * (2/3) / (eta * sum_rho^(1/2)). For steel
(E = 207.5 GPa, nu = 0.3) this is K = 2.15e5 sum_rho^(-1/2) delta*^(-3/2) N/mm^1.5 (sum_rho in 1/mm),
Harris's SI constant. The dimensionless deflection delta* comes from the ellipticity kappa, found
from the curvature difference F(rho) with the complete elliptic integrals (no table lookup).

The paper also states "K = 49582 N/mm" for the 6205 (its Ref. 14). Read as N/mm^1.5 that is
1.568e9 N/m^1.5, about six times below the Hertz value at any plausible conformity; the units are
unclear (docs/model_notes.md, "Hertz constant"). Both are offered: ``PAPER_K`` and
:func:`bearing_stiffness`; the bearing table says which one a bearing uses (``Bearing.stiffness``).

:func:`ball_load` is the one ball-force law of the model (Eq. 6a), summed by :func:`ball_forces` (Eqs. 5b, 6b-6d), compiled with numba:
the statics (through :func:`ball_set` and :func:`ball_loads`) and the time-stepping kernel call it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from ._checks import check_real
from .bearing import Bearing

#: Load-deflection exponent for ball (point) contact, Eq. (6a).
EXPONENT = 1.5

#: The paper's stated K for the 6205, "49582 N/mm", read as N/mm^1.5 and converted to N/m^1.5.
#: 1 N/mm^1.5 = 1000^1.5 N/m^1.5. The unit reading is a choice (docs/model_notes.md, "Hertz constant").
PAPER_K = 49582.0 * 1000.0**1.5


@dataclass(frozen=True)
class ContactGeometry:
    """Curvature sum [1/m] and curvature difference [-] of one ball-race contact (Harris ch. 2)."""

    curvature_sum: float
    curvature_difference: float


def contact_geometry(bearing: Bearing, race: str) -> ContactGeometry:
    """Curvature sum and difference for ``race`` = "inner" or "outer" (contact angle alpha).

    With gamma' = D cos(alpha)/d_m and f = groove radius / D:
    inner: sum_rho = (4 - 1/f + 2 gamma'/(1 - gamma'))/D, F = (1/f + 2 gamma'/(1 - gamma'))/(D sum_rho);
    outer: sum_rho = (4 - 1/f - 2 gamma'/(1 + gamma'))/D, F = (1/f - 2 gamma'/(1 + gamma'))/(D sum_rho).
    """
    D = bearing.ball_diameter
    g = D * math.cos(bearing.contact_angle) / bearing.pitch_diameter
    if race == "inner":
        f, race_term = bearing.conformity_inner, 2.0 * g / (1.0 - g)
    elif race == "outer":
        f, race_term = bearing.conformity_outer, -2.0 * g / (1.0 + g)
    else:
        raise ValueError(f"race = {race!r} is not one of the allowed values ['inner', 'outer']")
    s = 4.0 - 1.0 / f + race_term
    return ContactGeometry(curvature_sum=s / D, curvature_difference=(1.0 / f + race_term) / s)


def _f_of_kappa(kappa: float) -> float:
    """F(rho) as a function of the ellipticity kappa = a/b (Harris Eq. 6.24)."""
    m = 1.0 - 1.0 / (kappa * kappa)
    E, K = ellipe(m), ellipk(m)
    return ((kappa * kappa + 1.0) * E - 2.0 * K) / ((kappa * kappa - 1.0) * E)


def ellipticity(curvature_difference: float) -> float:
    """Ellipticity kappa = a/b of the contact ellipse, solving F(kappa) = F(rho) by bracketing."""
    F = check_real("curvature_difference", curvature_difference, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    return brentq(lambda k: _f_of_kappa(k) - F, 1.0 + 1e-9, 1e3, xtol=1e-14, rtol=1e-15, maxiter=200)


def dimensionless_deflection(curvature_difference: float) -> float:
    """delta* = (2 K(m)/pi) [pi / (2 kappa^2 E(m))]^(1/3), m = 1 - 1/kappa^2 (Harris Eq. 6.43)."""
    kappa = ellipticity(curvature_difference)
    m = 1.0 - 1.0 / (kappa * kappa)
    return 2.0 * ellipk(m) / math.pi * (math.pi / (2.0 * kappa * kappa * ellipe(m))) ** (1.0 / 3.0)


def race_stiffness(bearing: Bearing, race: str) -> float:
    """K_i (Eq. 7b) or K_o (Eq. 7c) in N/m^1.5, from Hertz theory in SI (module docstring)."""
    geo = contact_geometry(bearing, race)
    dstar = dimensionless_deflection(geo.curvature_difference)
    eta = 2.0 * (1.0 - bearing.poisson_ratio**2) / bearing.youngs_modulus  # same material both sides
    return (2.0 / dstar) ** 1.5 * (2.0 / 3.0) / (eta * math.sqrt(geo.curvature_sum))


def combine_stiffness(k_inner: float, k_outer: float, n: float = EXPONENT) -> float:
    """Eq. (7a): the two contacts in series, K = [1 / ((1/K_i)^(1/n) + (1/K_o)^(1/n))]^n."""
    return (1.0 / ((1.0 / k_inner) ** (1.0 / n) + (1.0 / k_outer) ** (1.0 / n))) ** n


def bearing_stiffness(bearing: Bearing) -> float:
    """The combined ball load-deflection constant K [N/m^1.5] of Eqs. (7a)-(7c)."""
    return combine_stiffness(race_stiffness(bearing, "inner"), race_stiffness(bearing, "outer"))


@numba.njit(cache=True, inline="always")
def ball_load(K, d):
    """Eq. (6a) with the clearance's positive part: Q = K d^(3/2) for a deflection d > 0, else 0 [N]."""
    if d > 0.0:
        return K * d * math.sqrt(d)
    return 0.0


@numba.vectorize(cache=True)
def ball_load_array(K, d):
    """:func:`ball_load` element by element over numpy arrays (the same compiled law; compiled on
    first use, not at import)."""
    return ball_load(K, d)


@numba.njit(cache=True, inline="always")
def ball_forces(x, y, c, s, K, gaps, row):
    """Eqs. (5b), (6b)-(6d): the resultant of the ball loads on the inner ring.

    Ball i at angle theta_i (``c[row, i]``, ``s[row, i]`` its cosine and sine) is compressed by
    delta_i = x cos theta_i + y sin theta_i - gap_i, where ``gaps[row, i]`` is the clearance plus any
    defect's additional deflection, and carries :func:`ball_load` (nothing in the clearance).
    Returns (sum Q_i cos theta_i, sum Q_i sin theta_i). The arrays are 2-D so that the kernel can
    keep one row per Runge-Kutta stage.
    """
    fx = 0.0
    fy = 0.0
    for i in range(c.shape[1]):
        d = x * c[row, i] + y * s[row, i] - gaps[row, i]
        if d > 0.0:
            f = ball_load(K, d)
            fx += f * c[row, i]
            fy += f * s[row, i]
    return fx, fy


@numba.njit(cache=True)
def ball_forces_batch(x, y, c, s, K, gaps, row, fx, fy):
    """:func:`ball_forces` for a batch of n cases at once, case innermost (the kernel's layout).

    ``x``, ``y``, ``K``, ``fx``, ``fy``: (n,) arrays; ``gaps``: (stages, Z, n), ``c``, ``s``:
    (stages, Z). For every case the same arithmetic in the same order as :func:`ball_forces` (a ball
    in the clearance adds a load of +0.0, which changes no sum), so the results agree to the bit; the
    loop over cases has no branch the compiler cannot turn into a select, so it vectorises.
    """
    n = x.shape[0]
    for b in range(n):
        fx[b] = 0.0
        fy[b] = 0.0
    for i in range(c.shape[1]):
        ci = c[row, i]
        si = s[row, i]
        g = gaps[row, i]
        for b in range(n):
            f = ball_load(K[b], x[b] * ci + y[b] * si - g[b])
            fx[b] += f * ci
            fy[b] += f * si


@numba.njit(cache=True)
def ball_loads(x, y, c, s, K, gaps, q):
    """The load Q_i of every ball of row 0 (:func:`ball_load` of its deflection) into ``q``."""
    for i in range(c.shape[1]):
        q[i] = ball_load(K, x * c[0, i] + y * s[0, i] - gaps[0, i])


def ball_set(angles, gaps):
    """cos, sin and gap of every ball as the one-row arrays :func:`ball_forces` takes (computed once)."""
    a = np.asarray(angles, float)
    return np.cos(a)[None], np.sin(a)[None], np.broadcast_to(np.asarray(gaps, float), a.shape).reshape(1, -1).copy()
