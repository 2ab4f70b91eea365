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
unclear (``docs/model_notes.md``, "Hertz constant"). Both are offered: :data:`PAPER_K` and
:func:`bearing_stiffness`; the bearing table says which one a bearing uses (``Bearing.stiffness``).

:func:`ball_load` is the one ball-force law of the model (Eq. 6a), summed by :func:`ball_forces`
(Eqs. 5b, 6b-6d), compiled with numba: the statics (through :func:`ball_set` and
:func:`ball_loads`) and the time-stepping kernel call it. They are compiled as the rest of the kernel
is, with numba's ``error_model="numpy"`` (:mod:`bearingmodel.model.dynamics` says why; nothing here
divides, so it changes nothing in this module).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numba
import numpy as np
from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from .._checks import check_real

if TYPE_CHECKING:
    from .bearing import Bearing

#: Load-deflection exponent for ball (point) contact, Eq. (6a).
EXPONENT = 1.5

#: The paper's stated K for the 6205, "49582 N/mm", read as N/mm^1.5 and converted to N/m^1.5.
#: 1 N/mm^1.5 = 1000^1.5 N/m^1.5. The unit reading is a choice (``docs/model_notes.md``, "Hertz constant").
PAPER_K = 49582.0 * 1000.0**1.5


@dataclass(frozen=True)
class ContactGeometry:
    """Curvature sum [1/m] and curvature difference [-] of one ball-race contact (Harris ch. 2).

    Made by :func:`contact_geometry`.

    Parameters
    ----------
    curvature_sum : float
        Curvature sum sum_rho [1/m].
    curvature_difference : float
        Curvature difference F(rho) [-], in (0, 1).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> geo = bm.contact_geometry(bm.load_bearing(), "outer")
    >>> print(f"{geo.curvature_sum:.2f} 1/m, F = {geo.curvature_difference:.4f}")
    219.01 1/m, F = 0.9115
    """

    curvature_sum: float
    curvature_difference: float


def contact_geometry(bearing: Bearing, race: str) -> ContactGeometry:
    """Curvature sum and difference of the ball's contact with one race (contact angle alpha).

    With gamma' = D cos(alpha)/d_m and f = groove radius / D:

    * inner: sum_rho = (4 - 1/f + 2 gamma'/(1 - gamma'))/D, F = (1/f + 2 gamma'/(1 - gamma'))/(D sum_rho);
    * outer: sum_rho = (4 - 1/f - 2 gamma'/(1 + gamma'))/D, F = (1/f - 2 gamma'/(1 + gamma'))/(D sum_rho).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha, the conformities).
    race : {"inner", "outer"}
        The race in contact with the ball.

    Returns
    -------
    ContactGeometry
        sum_rho [1/m] and F(rho) [-].

    Raises
    ------
    ValueError
        If ``race`` is neither "inner" nor "outer".

    Examples
    --------
    >>> import bearingmodel as bm
    >>> geo = bm.contact_geometry(bm.load_bearing(), "inner")
    >>> print(f"{geo.curvature_sum:.2f} 1/m, F = {geo.curvature_difference:.4f}")
    325.89 1/m, F = 0.9405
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
    """Ellipticity kappa = a/b of the contact ellipse, solving F(kappa) = F(rho) by bracketing.

    F(kappa) is Harris's Eq. (6.24) with the complete elliptic integrals (no table lookup); the
    root is bracketed in (1, 1000].

    Parameters
    ----------
    curvature_difference : float
        F(rho) [-], in (0, 1) (:func:`contact_geometry`).

    Returns
    -------
    float
        kappa [-], > 1.

    Raises
    ------
    ValueError
        If ``curvature_difference`` is not in (0, 1).

    Examples
    --------
    >>> from bearingmodel.model.contact import ellipticity
    >>> round(ellipticity(0.9405433307205535), 3)
    9.341
    """
    F = check_real("curvature_difference", curvature_difference, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    return brentq(lambda k: _f_of_kappa(k) - F, 1.0 + 1e-9, 1e3, xtol=1e-14, rtol=1e-15, maxiter=200)


def dimensionless_deflection(curvature_difference: float) -> float:
    """Dimensionless contact deflection delta* (Harris Eq. 6.43).

    delta* = (2 K(m)/pi) [pi / (2 kappa^2 E(m))]^(1/3), m = 1 - 1/kappa^2, with kappa from
    :func:`ellipticity` and K, E the complete elliptic integrals of the first and second kind.

    Parameters
    ----------
    curvature_difference : float
        F(rho) [-], in (0, 1).

    Returns
    -------
    float
        delta* [-].

    Raises
    ------
    ValueError
        If ``curvature_difference`` is not in (0, 1).

    Examples
    --------
    >>> from bearingmodel.model.contact import dimensionless_deflection
    >>> round(float(dimensionless_deflection(0.9405433307205535)), 4)
    0.6018
    """
    kappa = ellipticity(curvature_difference)
    m = 1.0 - 1.0 / (kappa * kappa)
    return 2.0 * ellipk(m) / math.pi * (math.pi / (2.0 * kappa * kappa * ellipe(m))) ** (1.0 / 3.0)


def race_stiffness(bearing: Bearing, race: str) -> float:
    """Load-deflection constant of one race contact, K_i (Eq. 7b) or K_o (Eq. 7c) [N/m^1.5].

    From Hertz theory in SI (module docstring): K = (2/delta*)^(3/2) (2/3) / (eta sum_rho^(1/2)),
    eta = 2 (1 - nu^2) / E for ball and race of the same material.

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha, the conformities, E, nu).
    race : {"inner", "outer"}
        The race.

    Returns
    -------
    float
        K_i or K_o [N/m^1.5].

    Raises
    ------
    ValueError
        If ``race`` is neither "inner" nor "outer".

    See Also
    --------
    bearingmodel.model.contact.bearing_stiffness : The two in series.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> b = bm.load_bearing()
    >>> print(f"{bm.race_stiffness(b, 'inner'):.4e} {bm.race_stiffness(b, 'outer'):.4e}")
    2.5509e+10 2.7032e+10
    """
    geo = contact_geometry(bearing, race)
    dstar = dimensionless_deflection(geo.curvature_difference)
    eta = 2.0 * (1.0 - bearing.poisson_ratio**2) / bearing.youngs_modulus  # same material both sides
    return (2.0 / dstar) ** 1.5 * (2.0 / 3.0) / (eta * math.sqrt(geo.curvature_sum))


@dataclass(frozen=True)
class ContactEllipse:
    """The Hertz contact of one ball with one race under a load Q (:func:`contact_ellipse`).

    Parameters
    ----------
    semi_major : float
        a [m]: the axial half-length, across the track, in the groove's cross-section.
    semi_minor : float
        b [m]: the half-length along the rolling direction.
    deflection : float
        delta [m]: the contact's approach, as :func:`race_stiffness`'s Q = K delta^(3/2) gives it.
    max_pressure : float
        p0 = 3 Q / (2 pi a b) [Pa], the pressure at the centre; p = p0 sqrt(1 - x^2/a^2 - y^2/b^2).
    """

    semi_major: float
    semi_minor: float
    deflection: float
    max_pressure: float


def contact_ellipse(bearing: Bearing, race: str, load: float) -> ContactEllipse:
    """The Hertz contact ellipse of a ball pressed on one race with the load Q [N].

    Hertz theory as in Harris, *Rolling Bearing Analysis*, ch. 6, beside the deflection of
    :func:`dimensionless_deflection`: with c = (3 Q eta / (2 sum_rho))^(1/3),

        a = a* c,  a* = (2 kappa^2 E(m) / pi)^(1/3);   b = b* c,  b* = (2 E(m) / (pi kappa))^(1/3),

    kappa = a/b from :func:`ellipticity`, m = 1 - 1/kappa^2, E the complete elliptic integral of the
    second kind, and delta = (delta*/2) sum_rho^(1/3) (3 Q eta / 2)^(2/3) as in the module docstring.
    For a 6205 at 100-250 N the outer-race contact is 1.2-1.6 mm long across the track (2a) and
    a seventh of that along it: wider than CWRU's 0.18 mm pit, so that pit cannot take the whole
    contact away (:func:`~bearingmodel.model.defects.base.pit_load_loss`).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha, the conformities, E, nu).
    race : {"inner", "outer"}
        The race.
    load : float
        The ball's load Q [N], > 0.

    Returns
    -------
    ContactEllipse
        a, b, delta and p0.

    Raises
    ------
    ValueError
        If ``race`` is neither "inner" nor "outer", or ``load`` is not > 0.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import contact_ellipse
    >>> e = contact_ellipse(bm.load_bearing(), "outer", 200.0)
    >>> print(f"a {e.semi_major * 1e3:.3f} mm, b {e.semi_minor * 1e3:.3f} mm, delta {e.deflection * 1e6:.2f} um")
    a 0.746 mm, b 0.103 mm, delta 3.80 um
    """
    Q = check_real("load", load, lo=0.0, lo_open=True)
    geo = contact_geometry(bearing, race)
    kappa = ellipticity(geo.curvature_difference)
    E = ellipe(1.0 - 1.0 / (kappa * kappa))
    eta = 2.0 * (1.0 - bearing.poisson_ratio**2) / bearing.youngs_modulus  # same material both sides
    c = (3.0 * Q * eta / (2.0 * geo.curvature_sum)) ** (1.0 / 3.0)
    a = (2.0 * kappa * kappa * E / math.pi) ** (1.0 / 3.0) * c
    b = (2.0 * E / (math.pi * kappa)) ** (1.0 / 3.0) * c
    dstar = dimensionless_deflection(geo.curvature_difference)
    delta = 0.5 * dstar * geo.curvature_sum ** (1.0 / 3.0) * (1.5 * Q * eta) ** (2.0 / 3.0)
    return ContactEllipse(float(a), float(b), float(delta), float(3.0 * Q / (2.0 * math.pi * a * b)))


def combine_stiffness(k_inner: float, k_outer: float, n: float = EXPONENT) -> float:
    """Combine the two race contacts in series, Eq. (7a).

    K = [1 / ((1/K_i)^(1/n) + (1/K_o)^(1/n))]^n.

    Parameters
    ----------
    k_inner : float
        K_i [N/m^1.5].
    k_outer : float
        K_o [N/m^1.5].
    n : float, default 1.5
        Load-deflection exponent (:data:`EXPONENT`, ball contact).

    Returns
    -------
    float
        K [N/m^1.5].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> print(f"{bm.combine_stiffness(1e10, 1e10):.4e}")
    3.5355e+09
    """
    return (1.0 / ((1.0 / k_inner) ** (1.0 / n) + (1.0 / k_outer) ** (1.0 / n))) ** n


def bearing_stiffness(bearing: Bearing) -> float:
    """The combined ball load-deflection constant K [N/m^1.5] of Eqs. (7a)-(7c), from Hertz theory.

    :func:`race_stiffness` of both races combined by :func:`combine_stiffness`. For the 6205 this
    is about six times the paper's stated value (:data:`PAPER_K`, module docstring).

    Parameters
    ----------
    bearing : bearingmodel.model.bearing.Bearing
        The bearing (D, d_m, alpha, the conformities, E, nu).

    Returns
    -------
    float
        K [N/m^1.5].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> b = bm.load_bearing()
    >>> print(f"{bm.bearing_stiffness(b):.4e} N/m^1.5, {bm.bearing_stiffness(b) / bm.PAPER_K:.2f} x PAPER_K")
    9.2817e+09 N/m^1.5, 5.92 x PAPER_K
    """
    return combine_stiffness(race_stiffness(bearing, "inner"), race_stiffness(bearing, "outer"))


@numba.njit(cache=True, error_model="numpy", inline="always")
def ball_load(K, d):
    """Load of one ball, Eq. (6a) with the positive part: Q = K d^(3/2) for d > 0, else 0 [N].

    Compiled with numba (inlined into its callers); a ball in the clearance (d <= 0) carries
    nothing.

    Parameters
    ----------
    K : float
        Load-deflection constant [N/m^1.5].
    d : float
        Deflection of the ball [m] (its compression less the clearance).

    Returns
    -------
    float
        Q [N].

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_load
    >>> round(ball_load(bm.PAPER_K, 1e-5), 3), ball_load(bm.PAPER_K, -1e-6)
    (49.582, 0.0)
    """
    if d > 0.0:
        return K * d * math.sqrt(d)
    return 0.0


@numba.vectorize(cache=True)
def ball_load_array(K, d):
    """:func:`ball_load` element by element over numpy arrays.

    The same compiled law as a numpy ufunc (compiled on first use, not at import).

    Parameters
    ----------
    K : array_like
        Load-deflection constant [N/m^1.5].
    d : array_like
        Deflections [m], broadcast against ``K``.

    Returns
    -------
    numpy.ndarray
        Q [N].

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_load_array
    >>> print(ball_load_array(bm.PAPER_K, np.array([-1e-6, 0.0, 1e-5])).round(3))
    [ 0.     0.    49.582]
    """
    return ball_load(K, d)


@numba.njit(cache=True, error_model="numpy", inline="always")
def ball_forces(x, y, c, s, K, gaps, row):
    """Resultant of the ball loads on the inner ring, Eqs. (5b), (6b)-(6d).

    Ball i at angle theta_i (``c[row, i]``, ``s[row, i]`` its cosine and sine) is compressed by
    delta_i = x cos theta_i + y sin theta_i - gap_i, where ``gaps[row, i]`` is the clearance plus any
    defect's additional deflection, and carries :func:`ball_load` (nothing in the clearance).
    The arrays are 2-D so that the kernel can keep one row per Runge-Kutta stage. Compiled with
    numba.

    Parameters
    ----------
    x, y : float
        Displacement of the inner ring [m].
    c, s : numpy.ndarray
        cos theta_i and sin theta_i [-], shape (rows, Z).
    K : float
        Load-deflection constant [N/m^1.5].
    gaps : numpy.ndarray
        gamma + Delta_i [m] of every ball, shape (rows, Z).
    row : int
        The row of ``c``, ``s`` and ``gaps`` to use.

    Returns
    -------
    tuple of float
        (sum Q_i cos theta_i, sum Q_i sin theta_i) [N].

    See Also
    --------
    bearingmodel.model.contact.ball_set : The one-row arrays for a ball set.

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_set
    >>> b = bm.load_bearing()
    >>> c, s, g = ball_set(2 * np.pi * np.arange(9) / 9, b.clearance)
    >>> fx, fy = bm.ball_forces(4.9113e-5, 0.0, c, s, b.load_deflection_constant, g, 0)
    >>> round(fx, 1), round(fy, 6)
    (424.0, 0.0)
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


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def ball_forces_batch(x, y, c, s, K, gaps, row, fx, fy):
    """:func:`ball_forces` for a batch of n cases at once, case innermost (the kernel's layout).

    For every case the same arithmetic in the same order as :func:`ball_forces` (a ball in the
    clearance adds a load of +0.0, which changes no sum), so the results agree to the bit; the loop
    over cases has no branch the compiler cannot turn into a select, so it vectorises. Compiled with
    numba; the forces are written into ``fx`` and ``fy``.

    Parameters
    ----------
    x, y : numpy.ndarray
        Displacement of every case [m], shape (n,).
    c, s : numpy.ndarray
        cos theta_i and sin theta_i [-], shape (stages, Z).
    K : numpy.ndarray
        Load-deflection constant of every case [N/m^1.5], shape (n,).
    gaps : numpy.ndarray
        gamma + Delta_i [m], shape (stages, Z, n).
    row : int
        The stage to use.
    fx, fy : numpy.ndarray
        Output: the resultants [N], shape (n,), overwritten.

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_forces_batch, ball_set
    >>> b = bm.load_bearing()
    >>> c, s, g = ball_set(2 * np.pi * np.arange(9) / 9, b.clearance)
    >>> x, y, K = np.array([4.9113e-5, 3e-5]), np.zeros(2), np.full(2, b.load_deflection_constant)
    >>> fx, fy = np.empty(2), np.empty(2)
    >>> ball_forces_batch(x, y, c, s, K, np.repeat(g[:, :, None], 2, axis=2), 0, fx, fy)
    >>> print(fx.round(1))
    [424.   61.9]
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


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def ball_forces_cases(x, y, c, s, K, gaps, row, fx, fy, live=None):
    """:func:`ball_forces_batch` for cases whose balls stand at their own angles (slip, speeds).

    The same arithmetic, case by case, as :func:`ball_forces`, with ``c`` and ``s`` of every case:
    shape (stages, Z, n). Compiled with numba; the forces are written into ``fx`` and ``fy``.

    Parameters
    ----------
    x, y : numpy.ndarray
        Displacement of every case [m], shape (n,).
    c, s : numpy.ndarray
        cos theta_i and sin theta_i of every case [-], shape (stages, Z, n).
    K : numpy.ndarray
        Load-deflection constant of every case [N/m^1.5], shape (n,).
    gaps : numpy.ndarray
        gamma + Delta_i [m], shape (stages, Z, n).
    row : int
        The stage to use.
    fx, fy : numpy.ndarray
        Output: the resultants [N], shape (n,), overwritten.
    live : numpy.ndarray of bool, optional
        Shape (Z,): False for a ball that no case can press against the race (its gap ``gaps`` is
        then +inf, its load +0.0): it is skipped, which leaves every sum as it would have been.
        Default: every ball is computed.

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_forces_cases, ball_set
    >>> b = bm.load_bearing()
    >>> c, s, g = ball_set(2 * np.pi * np.arange(9) / 9, b.clearance)
    >>> x, y, K = np.array([4.9113e-5, 3e-5]), np.zeros(2), np.full(2, b.load_deflection_constant)
    >>> fx, fy = np.empty(2), np.empty(2)
    >>> two = lambda a: np.repeat(a[:, :, None], 2, axis=2)
    >>> ball_forces_cases(x, y, two(c), two(s), K, two(g), 0, fx, fy)
    >>> print(fx.round(1))
    [424.   61.9]
    """
    n = x.shape[0]
    for b in range(n):
        fx[b] = 0.0
        fy[b] = 0.0
    for i in range(c.shape[1]):
        if live is not None and not live[i]:
            continue
        ci = c[row, i]
        si = s[row, i]
        g = gaps[row, i]
        for b in range(n):
            f = ball_load(K[b], x[b] * ci[b] + y[b] * si[b] - g[b])
            fx[b] += f * ci[b]
            fy[b] += f * si[b]


@numba.njit(cache=True, error_model="numpy")
def ball_loads(x, y, c, s, K, gaps, q):
    """Load Q_i [N] of every ball of row 0 (:func:`ball_load` of its deflection), written into ``q``.

    Compiled with numba.

    Parameters
    ----------
    x, y : float
        Displacement of the inner ring [m].
    c, s : numpy.ndarray
        cos theta_i and sin theta_i [-], shape (rows, Z); row 0 is used.
    K : float
        Load-deflection constant [N/m^1.5].
    gaps : numpy.ndarray
        gamma + Delta_i [m], shape (rows, Z).
    q : numpy.ndarray
        Output: Q_i [N], shape (Z,), overwritten.

    Examples
    --------
    >>> import numpy as np
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.contact import ball_loads, ball_set
    >>> b = bm.load_bearing()
    >>> c, s, g = ball_set(2 * np.pi * np.arange(9) / 9, b.clearance)
    >>> q = np.empty(9)
    >>> ball_loads(4.9113e-5, 0.0, c, s, b.load_deflection_constant, g, q)
    >>> print(q.round(1))
    [246.3 116.    0.    0.    0.    0.    0.    0.  116. ]
    """
    for i in range(c.shape[1]):
        q[i] = ball_load(K, x * c[0, i] + y * s[0, i] - gaps[0, i])


def ball_set(angles, gaps):
    """Cosine, sine and gap of every ball as the one-row arrays :func:`ball_forces` takes.

    Computed once for a fixed ball set, so that a solver that evaluates the forces many times does
    not recompute them.

    Parameters
    ----------
    angles : array_like
        Ball angles theta_i [rad], shape (Z,).
    gaps : float or array_like
        Gap of every ball [m] (the clearance, plus any additional deflection), broadcast to (Z,).

    Returns
    -------
    c, s, gaps : numpy.ndarray
        cos theta_i, sin theta_i [-] and the gaps [m], each of shape (1, Z).

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.model.contact import ball_set
    >>> c, s, g = ball_set(np.array([0.0, np.pi / 2]), 2e-5)
    >>> c.shape, g.tolist()
    ((1, 2), [[2e-05, 2e-05]])
    """
    a = np.asarray(angles, float)
    return np.cos(a)[None], np.sin(a)[None], np.broadcast_to(np.asarray(gaps, float), a.shape).reshape(1, -1).copy()
