"""Equations of motion of the 2-DOF rotor and their time integration (paper Eqs. 5b, 6b, 10, 11).

    M x'' + C x' + sum_i K <x cos th_i + y sin th_i - (gamma + Delta_i)>_+^(3/2) cos th_i = W   (10)
    M y'' + C y' + sum_i K <x cos th_i + y sin th_i - (gamma + Delta_i)>_+^(3/2) sin th_i = 0   (11)

with the ball angles th_i(t) = theta_c(t) + 2 pi (i-1)/Z + theta_0, theta_c the cage angle of the
case's :class:`~bearingmodel.model.kinematics.SpeedProfile` (omega_c t at constant speed), <.>_+ the
positive part (a ball in the clearance carries no load) and Delta_i the additional deflection of
every defect the ball is in (Section 2.3, :mod:`bearingmodel.model.defects`). Initial conditions
x = y = 1e-6 m at rest (Section 3.1).

Four pieces with narrow seams: the speed profile gives the angles at every step (kinematics); each
defect's location says which of those angles carries it and what it does to a ball's gap
(defects); :func:`~bearingmodel.model.contact.ball_forces` is the contact law; the integrator below
steps the rotor. Integrators (``integrator=``):

* ``"semi-implicit"`` (default): symplectic Euler-Cromer, v_{k+1} = v_k + dt a(x_k, v_k, t_k), then
  x_{k+1} = x_k + dt v_{k+1}; first order, stable at the paper's step 1.745e-5 s. The paper says
  "Euler's method"; only this form of it is stable here (notebook 04).
* ``"forward"``: the literal explicit Euler, x_{k+1} = x_k + dt v_k, v_{k+1} = v_k + dt a_k. Its
  amplification per step exceeds 1 unless dt < 2 zeta / omega_n = C / k_lin; at the paper's step it
  grows without bound, and the run stops with :class:`IntegrationDiverged`.
* ``"rk4"``: classical fourth-order Runge-Kutta, the accurate reference at small steps.

One call integrates a batch of cases (loads, clearances, stiffnesses, speeds, slip, defect sets) at
once, in a compiled loop (numba) split over the cores: cases with the same speed profile share its
angles, cases without slip their ball angles' cosines and sines, cases with the same defects their
Deltas; everything else is computed case by case inside the same vectorised loops. A case gives
the same bits in any batch and on any number of threads.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections import namedtuple

import numba
import numpy as np

from .._checks import check_choice, check_int, check_positive, check_real
from ..constants import PAPER_DT, PAPER_X0
from .bearing import Rig
from .case import Case
from .contact import ball_forces, ball_forces_batch, ball_forces_cases
from .defects import SHAPES, shape_value
from .kinematics import (
    CAGE,
    ConstantSpeed,
    as_profile,
    ball_spin_speed,
    cage_speed,
    defect_frequencies,
    slip_coefficients,
)
from .load_distribution import linearised_rotor, static_equilibrium
from .results import OUTPUTS, Result, case_parameters

#: The integrators of :func:`~bearingmodel.model.dynamics.simulate` by name, with the kernel's code for each.
INTEGRATORS = {"semi-implicit": 0, "forward": 1, "rk4": 2}
#: Steps whose angles are tabulated at once: memory stays O(BLOCK) however long the run.
BLOCK = 65536


class IntegrationDiverged(RuntimeError):
    """The integration left the physical range: the step is too large for the integrator.

    Raised by :func:`simulate` when a case's ``|x|`` or ``|y|`` reaches a tenth of the ball diameter (or
    its velocity grows past the matching bound); the message names the step, the time, the case and
    the stable step estimated by :func:`stable_step`. A subclass of :class:`RuntimeError`.

    See Also
    --------
    bearingmodel.model.dynamics.stable_step : The estimated largest stable step.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> try:
    ...     bm.simulate(bm.load_rig(), t_end=0.05, dt=1e-4, integrator="forward")
    ... except bm.IntegrationDiverged as err:
    ...     print(str(err)[:60])
    'forward' integration diverged at step 102 (t = 0.0102 s) in
    """


# ----------------------------------------------------------------------------------------------
# The compiled kernel. Its functions are compiled with numba's error_model="numpy" (all but the
# one-case path, _integrate_one_by_one): a float division by a value known only at run time then
# follows IEEE 754 instead of first testing the divisor for zero to raise ZeroDivisionError. The
# test is a branch, and with it the loops over the cases of the step (_batch_steps) and of
# _lane_frames stay scalar (numba's inspect_asm shows which loops use packed-double AVX2
# instructions). The divisors
# are 2 pi, the ball spacing 2 pi / Z, Z, the mass, dt, a slot's width (positive: the unused slots,
# of zero width, are skipped before any division) and a group's widest width, so none is zero and
# every quotient is the bits it was. The floors use np.floor, a float, not
# math.floor, an integer converted back at every use (a float-int-float round trip in the chain of
# each floor; AVX2 has no packed conversion for it); the two agree on every finite value below 2^63
# in magnitude but -0.0 (np.floor keeps its sign, which the kernel only compares or adds to +0.0).
# No result changes: make figures rebuilds every figure and table byte for byte (the data card's
# hash of the source aside).
# The batch's step loop (_batch_steps) and the passes it calls are compiled without numba's reference
# counting (_nrt=False): they allocate nothing (numba refuses to compile an allocation there;
# _integrate_batch makes every array first and holds it), and with the counts each call of a pass,
# each namedtuple field and each slice paid an atomic increment and decrement, every step.
# Its inputs, grouped:
#   Angles   base (Z,) ball offsets, cbase, sbase (Z,) their cosines and sines; table (P, S, 4, steps):
#            the angles (rows fixed, shaft, spin, cage) of each of the run's P speed profiles at t
#            (S = 1), and for RK4 also at t + dt/2 and t + dt (S = 3); profile (B,): each case's row
#   Slip     on (B,): 1 for a case with slip; coef (N, Z, B): the B-spline coefficients a = sigma_c c
#            of its deviations (kinematics.slip_coefficients, zeros for a case without slip);
#            spacing: the ball spacing s [rad]; reach (B,): each case's largest |a|, a bound of |delta|
#   Rotor    mass M, damping C, limit of |x|, |y| beyond which the run has diverged
#   Cases    load W, stiffness K, clearance gamma: (B,)
#   Defects  one row per distinct defect set of the batch (cases with the same defects share a row):
#            (G, J) position, angular width, depth, shape code, frame row, ball (-1: a race defect;
#            a ball defect takes one slot per race contact); races (G,): how many of a set's slots
#            lie on a race (they come first); direction (G, J): +1 / -1, the sense in which balls run
#            through a race defect; group (B,): each case's row
#   Record   every, slot (where each of x, y, vx, vy, ax, ay goes, -1: not kept), out (kept, B, n_out)
#   Status   bad (B,) the step a case diverged at, stop (1,) set when any did
#
# The ball angles. A case without slip: theta_i = cage + base_i, its cosine and sine from libm (shared
# by every case of the same profile). A case with slip: theta_i = (cage + base_i) + delta_i, delta_i
# the B-spline of kinematics.slip_deviations, and its cosine and sine as the rotation of those of
# cage + base_i (themselves the rotation of the cage's by base_i) by delta_i, whose cosine and sine
# are their Taylor series to delta^8 and delta^9 (for |delta| <= SMALL_ANGLE; libm for a larger
# delta). Every case's arithmetic depends on that case alone, so a case gives the same
# bits in any batch, on any number of threads.
# ----------------------------------------------------------------------------------------------
Angles = namedtuple("Angles", "base cbase sbase table profile")
Slip = namedtuple("Slip", "on coef spacing reach")
Rotor = namedtuple("Rotor", "mass damping limit")
Cases = namedtuple("Cases", "load stiffness clearance")
Defects = namedtuple("Defects", "position width depth shape frame ball races direction group")
Record = namedtuple("Record", "every slot out")
Status = namedtuple("Status", "bad stop")
Angles.__doc__ = "The kernel's angles: ``base`` (Z,) the balls' offsets [rad], ``cbase``, ``sbase`` their cosines and sines, ``table`` (P, S, 4, steps) each speed profile's fixed, shaft, spin and cage angles [rad] at t (and, for RK4, at t + dt/2 and t + dt), ``profile`` (B,) each case's profile."
Slip.__doc__ = "The kernel's slip: ``on`` (B,) 1 for a case with slip, ``coef`` (N, Z, B) its B-spline coefficients [rad], ``spacing`` the ball spacing [rad], ``reach`` (B,) each case's largest absolute coefficient, which bounds its deviation [rad]."
Rotor.__doc__ = "The kernel's rotor: ``mass`` M [kg], ``damping`` C [N s/m] and ``limit`` [m], the ``|x|``, ``|y|`` beyond which a run has diverged."
Cases.__doc__ = (
    "The kernel's cases, each an array (B,): ``load`` W [N], ``stiffness`` K [N/m^1.5], ``clearance`` gamma [m]."
)
Defects.__doc__ = (
    "The kernel's defect sets, one row per distinct set (see the comment above their definition in the source)."
)
Record.__doc__ = "What the kernel keeps: ``every`` (keep each n-th step), ``slot`` (where each output goes, -1: not kept), ``out`` the kept samples."
Status.__doc__ = (
    "The kernel's status: ``bad`` (B,) the step a case diverged at (-1: none), ``stop`` (1,) set when any did."
)

_TWO_PI = 2.0 * math.pi
_INV_TWO_PI = 1.0 / _TWO_PI


#: Largest deviation delta [rad], in absolute value, whose cosine and sine the kernel takes from
#: their Taylor series (beyond it, libm's): 3.6 standard deviations of a ball's deviation at slip 0.02, 7 at slip 0.01.
SMALL_ANGLE = 0.05
# The Taylor coefficients (-1)^k / (2k + 1)! and (-1)^k / (2k)!: to delta^9 and delta^8 the next terms
# are below 1e-19 for |delta| <= SMALL_ANGLE; to r^17 and r^18 (_sincos) below an ulp for |r| <= pi/4.
_S1, _S2, _S3, _S4, _S5, _S6 = (
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362880.0,
    -1.0 / 39916800.0,
    1.0 / 6227020800.0,
)
_C1, _C2, _C3, _C4, _C5, _C6, _C7 = (
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40320.0,
    -1.0 / 3628800.0,
    1.0 / 479001600.0,
    -1.0 / 87178291200.0,
)
_S7, _S8 = -1.0 / 1307674368000.0, 1.0 / 355687428096000.0
_C8, _C9 = 1.0 / 20922789888000.0, -1.0 / 6402373705728000.0


def _pi_over_2_parts():
    """pi/2 as three doubles (Cody & Waite 1980): 33 significant bits, the next 33, the rest, from
    its decimal digits, so that k times either of the first two is exact for |k| < 2^20."""
    from fractions import Fraction

    half_pi = Fraction("1.57079632679489661923132169163975144209858469968755291048747229615390820314310449931401741267")
    c1 = Fraction(round(half_pi * 2**32), 2**32)
    c2 = Fraction(round((half_pi - c1) * 2**65), 2**65)
    return float(c1), float(c2), float(half_pi - c1 - c2)


_PIO2_1, _PIO2_2, _PIO2_3 = _pi_over_2_parts()
_TWO_OVER_PI = 2.0 / math.pi
#: Largest angle [rad], in absolute value, whose sine and cosine :func:`_sincos` computes itself
#: (fewer than 2^19 quarter turns).
SINCOS_LIMIT = 2.0**19 * math.pi / 2.0

#: Chunks of at least this many cases run case-innermost (vectorised over cases); smaller ones case
#: by case, where the state stays in registers. Both do the same arithmetic (tested to the bit).
BATCH_MIN = 8


@numba.njit(cache=True, error_model="numpy", inline="always")
def _has_ball_defect(df, g):
    """Whether defect set g holds a ball defect: its ball slots follow its race slots, and a set with
    fewer slots than the widest has unused ones there (ball -1), which add nothing to any gap."""
    R = df.races[g]
    return R < df.position.shape[1] and df.ball[g, R] >= 0


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _ball_defect_gaps(df, g, st, R, phis, bacc, gaps):
    """The ball defects of defect set g (slots R..J-1) on top of :func:`_gaps`.

    Each slot is one race contact of a ball defect (``_pack_defects`` gives a ball defect one slot
    for the outer race and one, half a spin turn on, for the inner): it rides on ball
    ``df.ball[g, j]`` and counts while phi_j = position + spin lies in [0, width) (modulo 2 pi).
    Their Deltas are summed per ball from 0.0 into ``bacc``, then added to the gaps: a ball's gap is
    (gamma + its race Deltas) + its ball Deltas. A call of its own, not inlined: inlined, its code
    keeps the compiler from vectorising :func:`_gaps`.
    """
    for i in range(bacc.shape[0]):
        bacc[i] = 0.0
    for j in range(R, df.position.shape[1]):
        w = df.width[g, j]
        rel = phis[j] - _TWO_PI * np.floor(phis[j] / _TWO_PI)
        if 0.0 < w and rel < w:  # (an unused slot, of zero width, is never inside)
            bacc[df.ball[g, j]] += df.depth[g, j] * shape_value(df.shape[g, j], rel / w)
    for i in range(bacc.shape[0]):
        gaps[st, i] += bacc[i]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _gaps(df, g, table, st, r, th, clearance, phis, gaps):
    """gaps[st, i] = gamma + the Deltas of every race defect of set g that ball i is in (Eq. 5b).

    Slot j stands at phi_j = position + table[st, frame, r] (also kept for the ball defects, see
    :func:`_ball_defect_gaps`). Ball i is in a race defect while direction (th_i - phi_j) lies in
    [0, width) (modulo 2 pi): direction -1 for a defect the balls run through backwards (inner ring).
    A set's race slots come first (``df.races[g]`` of them), its ball slots after; empty slots have
    zero width and depth, so no ball is ever inside them. The Deltas are summed from 0.0 in slot
    order and then added to gamma, so gamma = 0 gives the Deltas alone (the batched kernel's use).
    """
    J = df.position.shape[1]
    R = df.races[g]
    for j in range(J):
        phis[j] = df.position[g, j] + table[st, df.frame[g, j], r]
    for i in range(th.shape[1]):
        acc = 0.0
        for j in range(R):
            rel = df.direction[g, j] * (th[st, i] - phis[j])
            rel -= _TWO_PI * np.floor(rel / _TWO_PI)
            if rel < df.width[g, j]:
                acc += df.depth[g, j] * shape_value(df.shape[g, j], rel / df.width[g, j])
        gaps[st, i] = clearance + acc


@numba.njit(cache=True, error_model="numpy", inline="always")
def _accel(x, y, vx, vy, c, s, gaps, st, W, C, invM, K):
    """Eqs. (10)-(11) solved for the accelerations of one case at stage st."""
    fx, fy = ball_forces(x, y, c, s, K, gaps, st)
    return (W - C * vx - fx) * invM, (-C * vy - fy) * invM


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _angles(table, base, r, th, c, s):
    """The ball angles of every stage at step r, cage + base_i, their cosines and sines (libm), for
    the profile of ``table`` (S, 4, steps): those of every case of that profile without slip."""
    for st in range(table.shape[0]):
        cage = table[st, CAGE, r]
        for i in range(base.shape[0]):
            th[st, i] = cage + base[i]
            c[st, i] = math.cos(th[st, i])
            s[st, i] = math.sin(th[st, i])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _slip_frame(table, ang, spacing, r, pc, w):
    """What every slipping case of the profile of ``table`` shares at step r, stage by stage:
    pc[st, 0, i], pc[st, 1, i] the cosine and sine of cage + base_i as the rotation of the cage's
    (:func:`_sincos`) by base_i; w[st, :] the span m (as a float) and the four B-spline weights at the cage angle."""
    for st in range(table.shape[0]):
        cage = table[st, CAGE, r]
        sc, cc = _sincos(cage)
        for i in range(ang.base.shape[0]):
            pc[st, 0, i] = cc * ang.cbase[i] - sc * ang.sbase[i]
            pc[st, 1, i] = sc * ang.cbase[i] + cc * ang.sbase[i]
        u = cage / spacing
        m = np.floor(u)
        f = u - m
        g = 1.0 - f
        w[st, 0] = m
        w[st, 1] = g * g * g / 6.0
        w[st, 2] = (f * f * (3.0 * f - 6.0) + 4.0) / 6.0
        w[st, 3] = (((3.0 - 3.0 * f) * f + 3.0) * f + 1.0) / 6.0
        w[st, 4] = f * f * f / 6.0


@numba.njit(cache=True, error_model="numpy", inline="always")
def _sincos_poly(x):
    """(sin x, cos x) without libm, so that it vectorises, for |x| <= SINCOS_LIMIT: x = k pi/2 + r by
    Cody & Waite's three-part reduction (exact products for |k| < 2^20), the Taylor series of sin r
    to r^17 and of cos r to r^18 on |r| <= pi/4 (within two ulps of libm's), the quadrant by selects."""
    k = np.floor(x * _TWO_OVER_PI + 0.5)
    r = ((x - k * _PIO2_1) - k * _PIO2_2) - k * _PIO2_3
    z = r * r
    sp = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * (_S6 + z * (_S7 + z * _S8)))))))
    cp = 1.0 + z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * (_C6 + z * (_C7 + z * (_C8 + z * _C9))))))))
    q = k - 4.0 * np.floor(k * 0.25)
    odd = (q == 1.0) | (q == 3.0)
    s0 = cp if odd else sp
    c0 = sp if odd else cp
    return (-s0 if q >= 2.0 else s0), (-c0 if (q == 1.0) | (q == 2.0) else c0)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _sincos(x):
    """(sin x, cos x): :func:`_sincos_poly`, libm's beyond |x| = SINCOS_LIMIT."""
    if abs(x) > SINCOS_LIMIT:
        return math.sin(x), math.cos(x)
    return _sincos_poly(x)


@numba.njit(cache=True, error_model="numpy", inline="always")
def _slip_delta(coef, m, i, b, w1, w2, w3, w4):
    """delta_i of case b on span m (kinematics.slip_deviations' order of operations)."""
    return coef[m, i, b] * w1 + coef[m + 1, i, b] * w2 + coef[m + 2, i, b] * w3 + coef[m + 3, i, b] * w4


@numba.njit(cache=True, error_model="numpy", inline="always")
def _rotate_small(c0, s0, d):
    """cos and sin of (theta + d) from c0 = cos theta, s0 = sin theta and the Taylor series of d."""
    z = d * d
    sd = d * (1.0 + z * (_S1 + z * (_S2 + z * (_S3 + z * _S4))))
    cd = 1.0 + z * (_C1 + z * (_C2 + z * (_C3 + z * _C4)))
    return c0 * cd - s0 * sd, s0 * cd + c0 * sd


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _case_angles(table, ang, slp, b, r, pc, w, th, c, s):
    """The ball angles of case b (its own profile ``table``) at step r, every stage, into th, c, s
    (S, Z): with slip the rotation of :func:`_slip_frame` by delta; without, :func:`_angles`."""
    if slp.on[b] == 0:
        _angles(table, ang.base, r, th, c, s)
        return
    _slip_frame(table, ang, slp.spacing, r, pc, w)
    for st in range(table.shape[0]):
        cage = table[st, CAGE, r]
        m = int(w[st, 0])
        for i in range(ang.base.shape[0]):
            d = _slip_delta(slp.coef, m, i, b, w[st, 1], w[st, 2], w[st, 3], w[st, 4])
            th[st, i] = (cage + ang.base[i]) + d
            if abs(d) <= SMALL_ANGLE:
                c[st, i], s[st, i] = _rotate_small(pc[st, 0, i], pc[st, 1, i], d)
            else:
                c[st, i] = math.cos(th[st, i])
                s[st, i] = math.sin(th[st, i])


# (Python's error model here: the one-case path is scalar, so the zero tests block nothing, and with
# them it ran 2-6 % faster than with numba's numpy model, same-process rounds of make bench (a).)
@numba.njit(cache=True)
def _integrate_one_by_one(lo, hi, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over the steps k0..k1-1, case by case within each step (small chunks).

    Records sample k, then steps if k < n_steps. state: (B, 4) x, y, vx, vy, updated in place. A
    case that leaves the physical range gets its step in status.bad[b] and sets status.stop[0],
    which ends every chunk at once. The ball angles are computed once per step when every case
    shares one profile and none slips, else case by case (:func:`_case_angles`).
    """
    base = ang.base
    Z = base.shape[0]
    S = ang.table.shape[1]
    shared = ang.table.shape[0] == 1
    for b in range(lo, hi):
        shared = shared and slp.on[b] == 0
    th = np.empty((S, Z))
    c = np.empty((S, Z))
    s = np.empty((S, Z))
    pc = np.empty((S, 2, Z))
    w = np.empty((S, 5))
    gaps = np.empty((S, Z))
    bacc = np.empty(Z)
    J = df.position.shape[1]
    phis = np.empty(J)
    invM = 1.0 / rotor.mass
    C = rotor.damping
    limit = rotor.limit
    slot = rec.slot
    out = rec.out
    every = rec.every
    W, K, gap = cs.load, cs.stiffness, cs.clearance
    bad, stop = status.bad, status.stop
    # whether each case's set holds a ball defect, tested once per case and not in the step loop,
    # where it slowed this path (make bench (a) times it against the plain loop)
    has_ball = np.empty(hi - lo, dtype=np.bool_)
    for b in range(lo, hi):
        has_ball[b - lo] = _has_ball_defect(df, df.group[b])
    for k in range(k0, k1):
        if stop[0]:
            return
        r = k - k0
        if shared:
            _angles(ang.table[0], base, r, th, c, s)
        record = k % every == 0
        j = k // every
        for b in range(lo, hi):
            table = ang.table[ang.profile[b]]
            if not shared:
                _case_angles(table, ang, slp, b, r, pc, w, th, c, s)
            x = state[b, 0]
            y = state[b, 1]
            vx = state[b, 2]
            vy = state[b, 3]
            Wb = W[b]
            Kb = K[b]
            gb = gap[b]
            g = df.group[b]
            R = df.races[g]
            _gaps(df, g, table, 0, r, th, gb, phis, gaps)
            ball = has_ball[b - lo]
            if ball:
                _ball_defect_gaps(df, g, 0, R, phis, bacc, gaps)
            axk, ayk = _accel(x, y, vx, vy, c, s, gaps, 0, Wb, C, invM, Kb)
            if record:
                if slot[0] >= 0:
                    out[slot[0], b, j] = x
                if slot[1] >= 0:
                    out[slot[1], b, j] = y
                if slot[2] >= 0:
                    out[slot[2], b, j] = vx
                if slot[3] >= 0:
                    out[slot[3], b, j] = vy
                if slot[4] >= 0:
                    out[slot[4], b, j] = axk
                if slot[5] >= 0:
                    out[slot[5], b, j] = ayk
            if k == n_steps:
                continue
            if method == 0:
                vx += dt * axk
                vy += dt * ayk
                x += dt * vx
                y += dt * vy
            elif method == 1:
                x += dt * vx
                y += dt * vy
                vx += dt * axk
                vy += dt * ayk
            else:
                for st in (1, 2):
                    _gaps(df, g, table, st, r, th, gb, phis, gaps)
                    if ball:
                        _ball_defect_gaps(df, g, st, R, phis, bacc, gaps)
                h2 = 0.5 * dt
                vx2 = vx + h2 * axk
                vy2 = vy + h2 * ayk
                ax2, ay2 = _accel(x + h2 * vx, y + h2 * vy, vx2, vy2, c, s, gaps, 1, Wb, C, invM, Kb)
                vx3 = vx + h2 * ax2
                vy3 = vy + h2 * ay2
                ax3, ay3 = _accel(x + h2 * vx2, y + h2 * vy2, vx3, vy3, c, s, gaps, 1, Wb, C, invM, Kb)
                vx4 = vx + dt * ax3
                vy4 = vy + dt * ay3
                ax4, ay4 = _accel(x + dt * vx3, y + dt * vy3, vx4, vy4, c, s, gaps, 2, Wb, C, invM, Kb)
                x += dt / 6.0 * (vx + 2.0 * vx2 + 2.0 * vx3 + vx4)
                y += dt / 6.0 * (vy + 2.0 * vy2 + 2.0 * vy3 + vy4)
                vx += dt / 6.0 * (axk + 2.0 * ax2 + 2.0 * ax3 + ax4)
                vy += dt / 6.0 * (ayk + 2.0 * ay2 + 2.0 * ay3 + ay4)
            if not (abs(x) < limit and abs(y) < limit and abs(vx) < 1e3 * limit / dt):
                bad[b] = k + 1
                stop[0] = 1
                return
            state[b, 0] = x
            state[b, 1] = y
            state[b, 2] = vx
            state[b, 3] = vy


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _accelerations(W, C, invM, vx, vy, fx, fy, ax, ay):
    """Eqs. (10)-(11) solved for the accelerations of every case of a batch: (W - C v - F) / M."""
    for b in range(W.shape[0]):
        ax[b] = (W[b] - C * vx[b] - fx[b]) * invM
        ay[b] = (-C * vy[b] - fy[b]) * invM


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _batch_gaps(df, g, table, st, r, th, phis, dr, bacc, scratch, clearance, G):
    """G[st, i, b] = (gamma_b + race Deltas) + ball Deltas for every case b of a chunk whose cases
    all have defect set g and the shared ball angles th: the Deltas computed once (:func:`_gaps`
    with gamma = 0, then :func:`_ball_defect_gaps` on zeros) and spread over the cases."""
    J = df.position.shape[1]
    Z = G.shape[1]
    n = G.shape[2]
    _gaps(df, g, table, st, r, th, 0.0, phis, scratch)  # the race Deltas alone
    for i in range(Z):
        dr[i] = scratch[st, i]
        bacc[i] = 0.0
    if df.races[g] < J:  # leaves the ball Deltas in bacc
        _ball_defect_gaps(df, g, st, df.races[g], phis, bacc, scratch)
    for i in range(Z):
        dr_i = dr[i]
        db_i = bacc[i]
        for b in range(n):
            G[st, i, b] = (clearance[b] + dr_i) + db_i


@numba.njit(cache=True, error_model="numpy")
def _case_slots(df, grp):
    """The race slots of each case of a chunk, case innermost: (R, n) position, width, depth, shape,
    frame, direction (R the most race slots of any case; a case's unused ones of zero width)."""
    n = grp.shape[0]
    R = 0
    for b in range(n):
        R = max(R, df.races[grp[b]])
    pos, wid, dep, dirn = np.zeros((R, n)), np.zeros((R, n)), np.zeros((R, n)), np.ones((R, n))
    code, frame = np.zeros((R, n), dtype=np.int64), np.zeros((R, n), dtype=np.int64)
    for b in range(n):
        g = grp[b]
        for j in range(df.races[g]):
            pos[j, b] = df.position[g, j]
            wid[j, b] = df.width[g, j]
            dep[j, b] = df.depth[g, j]
            code[j, b] = df.shape[g, j]
            frame[j, b] = df.frame[g, j]
            dirn[j, b] = df.direction[g, j]
    return pos, wid, dep, code, frame, dirn


@numba.njit(cache=True, error_model="numpy")
def _slot_windows(slots):
    """The race slots of a chunk of one profile, sorted for :func:`_window_gaps`: slot by slot, the
    cases grouped by (frame, direction) and ordered by their position modulo 2 pi. Returns the
    cases and their keys (in that order) and per group: slot, frame, direction, start, stop, and the
    widest width."""
    pos, wid, dep, code, frame, dirn = slots
    R, n = pos.shape
    lanes = np.empty(R * n, dtype=np.int64)
    keys = np.empty(R * n)
    groups = np.empty((R * 8, 7))  # slot, frame, direction, start, stop, widest, the same slot for every case
    count = 0
    ng = 0
    for j in range(R):
        for f in range(4):
            for dsign in (1.0, -1.0):
                start = count
                widest = 0.0
                for b in range(n):
                    if wid[j, b] > 0.0 and frame[j, b] == f and dirn[j, b] == dsign:
                        lanes[count] = b
                        keys[count] = pos[j, b] - _TWO_PI * np.floor(pos[j, b] / _TWO_PI)
                        widest = max(widest, wid[j, b])
                        count += 1
                if count > start:
                    order = np.argsort(keys[start:count])
                    lanes[start:count] = lanes[start:count][order]
                    keys[start:count] = keys[start:count][order]
                    groups[ng, 0], groups[ng, 1], groups[ng, 2] = j, f, dsign
                    groups[ng, 3], groups[ng, 4], groups[ng, 5] = start, count, widest
                    same = count - start == n
                    b0 = lanes[start]
                    for c in range(start, count):
                        b = lanes[c]
                        same = same and pos[j, b] == pos[j, b0] and wid[j, b] == wid[j, b0]
                        same = same and dep[j, b] == dep[j, b0] and code[j, b] == code[j, b0]
                    groups[ng, 6] = 1.0 if same else 0.0
                    ng += 1
    return lanes[:count], keys[:count], groups[:ng]


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _window_gaps(
    df,
    grp,
    ball_lanes,
    slots,
    windows,
    ang,
    prof,
    one,
    p0,
    st,
    r,
    live,
    near,
    shared,
    th,
    TH,
    reach,
    clearance,
    accZ,
    held,
    phis,
    bacc,
    scratch,
    G,
):
    """G[st, i, b] for cases with their own defect sets or ball angles, without testing every case
    against every ball: the arithmetic of :func:`_gaps` and :func:`_ball_defect_gaps`.

    The balls stand one spacing apart, so each case's race slot can hold only the one or two balls
    whose window (nominal angle +- ``reach``, the widest width of its group and a margin of rounding)
    contains the slot's position: found for each case from its position by one division, then
    tested with the arithmetic of :func:`_gaps`, slot after slot. Every other ball of that case has
    no Delta from the slot, which is what the full test would find. A slot every case shares (one
    profile) is tested once per ball on its nominal angle (``near``, :func:`_near_slots`), then for
    every case at once. A ball that no case can press against the race (``live[i]`` False,
    :func:`_live_balls`) gets G = +inf: its load is then +0.0, as it would have been. Ball angles:
    ``th`` shared, or each case's TH; each case's profile ``prof`` (``one``: all p0); groups of
    cases by slot, frame and direction (:func:`_slot_windows`); accZ (Z, n) zeros, left zero."""
    pos, wid, dep, code, frame, dirn = slots
    lanes, keys, groups = windows
    Z = G.shape[1]
    n = G.shape[2]
    J = df.position.shape[1]
    spacing = _TWO_PI / Z
    inv_spacing = Z / _TWO_PI
    th0 = ang.table[p0, st, CAGE, r] + ang.base[0]
    for q in range(groups.shape[0]):
        j, f, dsign = int(groups[q, 0]), int(groups[q, 1]), groups[q, 2]
        start, stop, widest = int(groups[q, 3]), int(groups[q, 4]), groups[q, 5]
        offset = ang.table[p0, st, f, r]
        eps = 1e-9 + 1e-13 * (abs(th0) + abs(offset))  # rad: far above the rounding of these angles
        # ball 0 holds a slot of position p if (theta - phi) mod 2 pi < width (p in (centre - width,
        # centre], centre = theta_0 - the frame's angle) or, for a reversed direction, (phi - theta)
        # mod 2 pi < width (p in [centre, centre + width)): the window starts at a0 = centre - back
        back = reach + widest + eps if dsign > 0.0 else reach + eps
        a0 = th0 - offset - back
        span = widest + 2.0 * (reach + eps)
        if one and groups[q, 6] != 0.0 and not shared:  # one slot for every case: once per ball, then all cases
            for i in range(Z):
                if not (live[i] and near[j, i]):
                    continue
                b0 = lanes[start]
                phi = pos[j, b0] + ang.table[p0, st, frame[j, b0], r]
                inside = 0
                for b in range(n):
                    v = dsign * (TH[st, i, b] - phi)
                    v -= _TWO_PI * np.floor(v / _TWO_PI)
                    held[b] = v
                    inside += 1 if v < widest else 0
                if inside:
                    for b in range(n):
                        if held[b] < widest:
                            accZ[i, b] += dep[j, b0] * shape_value(code[j, b0], held[b] / widest)
            continue
        if span < spacing:  # at most one ball per case: u = (position - a0) mod 2 pi, ball floor(u / spacing)
            ks = keys[start:stop]
            hs = held[start:stop]
            count = 0  # the candidates, counted without a branch (it vectorises; divisions by products)
            for c in range(ks.shape[0]):
                if one:
                    u = ks[c] - a0
                else:  # each case's own profile
                    pb = prof[lanes[start + c]]
                    tb = ang.table[pb, st, CAGE, r] + ang.base[0]
                    ob = ang.table[pb, st, f, r]
                    u = ks[c] - (tb - ob - (back + 1e-13 * (abs(tb) + abs(ob))))
                u -= _TWO_PI * np.floor(u * _INV_TWO_PI)
                w = u - spacing * np.floor(u * inv_spacing)
                hs[c] = u if w <= span else -1.0
                count += 1 if w <= span else 0
            if count == 0:
                continue
        else:  # windows that overlap: every ball of every case of the group
            for c in range(start, stop):
                held[c] = -2.0
        for c in range(start, stop):
            if held[c] == -1.0:
                continue
            b = lanes[c]
            first = 0 if held[c] == -2.0 else int(np.floor(held[c] * inv_spacing))
            last = Z - 1 if held[c] == -2.0 else first
            for ii in range(first, last + 1):
                i = ii % Z
                if not live[i]:
                    continue
                phi = pos[j, b] + ang.table[prof[b], st, frame[j, b], r]
                t = th[st, i] if shared else TH[st, i, b]
                v = dirn[j, b] * (t - phi)
                v -= _TWO_PI * np.floor(v / _TWO_PI)
                if v < wid[j, b]:
                    accZ[i, b] += dep[j, b] * shape_value(code[j, b], v / wid[j, b])
    for i in range(Z):  # (accZ is left at zero for the next call)
        if live[i]:
            for b in range(n):
                G[st, i, b] = clearance[b] + accZ[i, b]
                accZ[i, b] = 0.0
        else:
            for b in range(n):
                G[st, i, b] = math.inf
    for b in ball_lanes:  # the ball defects, case by case: _ball_defect_gaps' sums, added to their balls only
        g = grp[b]
        table = ang.table[prof[b]]
        R = df.races[g]
        for j in range(R, J):
            bacc[df.ball[g, j]] = 0.0
        for j in range(R, J):
            phi = df.position[g, j] + table[st, df.frame[g, j], r]
            w = df.width[g, j]
            rel = phi - _TWO_PI * np.floor(phi / _TWO_PI)
            if 0.0 < w and rel < w:  # (an unused slot, of zero width, is never inside)
                bacc[df.ball[g, j]] += df.depth[g, j] * shape_value(df.shape[g, j], rel / w)
        for j in range(R, J):  # (a ball's sum added once: the first of its slots adds it, and clears it)
            i = df.ball[g, j]
            G[st, i, b] += bacc[i]
            bacc[i] = 0.0


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _near_slots(common, slots, th_nom, st, r, ang, prof0, reach, near):
    """near[j, i] for stage st: False only where slot j is the same for every case (``common[j]``)
    and ball i's nominal angle th_nom[i] is farther from it than every case's deviation ``reach``."""
    pos, wid, dep, code, frame, dirn = slots
    for j in range(pos.shape[0]):
        if not common[j]:
            for i in range(near.shape[1]):
                near[j, i] = True
            continue
        phi = pos[j, 0] + ang.table[prof0, st, frame[j, 0], r]
        for i in range(near.shape[1]):
            v = dirn[j, 0] * (th_nom[i] - phi)
            v -= _TWO_PI * np.floor(v / _TWO_PI)
            near[j, i] = v < wid[j, 0] + reach or v > _TWO_PI - reach


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _live_balls(x, y, e, dep, near, one, c_nom, s_nom, LF, cbase, sbase, st, ei, live):
    """live[i]: whether any case of the chunk can press ball i against the race at this step.

    Ball i of case b is pressed only if x cos theta + y sin theta > G. G >= gamma minus the depths
    of the defects that can reach it (the race slots ``near`` it, every ball-defect slot), and the
    ball lies within |delta| <= dmax of its nominal angle; so x c_nom + y s_nom + e_b + sum_near
    |depth| <= 0, with e_b = r_b dmax_b - gamma_b + (ball-defect depths) + margin (``e``, made per
    step by the caller; the margin covers every rounding by orders of magnitude), rules it out for
    that case. Nominal angles: of the one profile (``one``: c_nom, s_nom), else each case's cage (LF)
    turned by base_i.
    """
    n = x.shape[0]
    for i in range(live.shape[0]):
        first = True  # ei = e plus the near slots' depths; e itself while no slot is near
        for j in range(dep.shape[0]):
            if near[j, i]:
                src = e if first else ei
                for b in range(n):
                    ei[b] = src[b] + abs(dep[j, b])
                first = False
        eb = e if first else ei
        count = 0
        if one:
            c0 = c_nom[i]
            s0 = s_nom[i]
            for b in range(n):
                count += 1 if x[b] * c0 + y[b] * s0 + eb[b] > 0.0 else 0
        else:
            cb = cbase[i]
            sb = sbase[i]
            for b in range(n):
                c0 = LF[st, 2, b] * cb - LF[st, 1, b] * sb
                s0 = LF[st, 1, b] * cb + LF[st, 2, b] * sb
                count += 1 if x[b] * c0 + y[b] * s0 + eb[b] > 0.0 else 0
        live[i] = count > 0


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _lane_frames(ang, spacing, prof, st, r, LF):
    """Each case's cage angle at stage st and step r, its sine and cosine (:func:`_sincos`) and its
    B-spline span and weights (:func:`_slip_frame`'s arithmetic), case innermost: LF (S, 8, n)."""
    n = prof.shape[0]
    big = 0
    for b in range(n):  # the cages gathered first: with the gather in it, the loop below does not vectorise
        LF[st, 0, b] = ang.table[prof[b], st, CAGE, r]
    for b in range(n):
        cage = LF[st, 0, b]
        sc, cc = _sincos_poly(cage)
        u = cage / spacing
        m = np.floor(u)
        f = u - m
        g = 1.0 - f
        LF[st, 1, b] = sc
        LF[st, 2, b] = cc
        LF[st, 3, b] = m
        LF[st, 4, b] = g * g * g / 6.0
        LF[st, 5, b] = (f * f * (3.0 * f - 6.0) + 4.0) / 6.0
        LF[st, 6, b] = (((3.0 - 3.0 * f) * f + 3.0) * f + 1.0) / 6.0
        LF[st, 7, b] = f * f * f / 6.0
        big += 1 if abs(cage) > SINCOS_LIMIT else 0
    if big:
        for b in range(n):
            if abs(LF[st, 0, b]) > SINCOS_LIMIT:
                LF[st, 1, b] = math.sin(LF[st, 0, b])
                LF[st, 2, b] = math.cos(LF[st, 0, b])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _span_coefficients(coef, on, lo, st, LF, m_span, span):
    """span[st, q, i, b] = coef[m_b + q, i, lo + b], each case's four B-spline coefficients on its
    current span m_b (LF), copied case innermost when the span changes (every few hundred steps),
    so that the loops over cases read them in order; zeros for a case without slip."""
    n = m_span.shape[1]
    for b in range(n):
        m = int(LF[st, 3, b]) if on[lo + b] != 0 else 0
        if m != m_span[st, b]:
            m_span[st, b] = m
            for q in range(4):
                for i in range(coef.shape[1]):
                    span[st, q, i, b] = coef[m + q, i, lo + b]


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _angles_live(table, base, r, st, live, th, c, s):
    """:func:`_angles` at one stage for the live balls only."""
    cage = table[st, CAGE, r]
    for i in range(base.shape[0]):
        if live[i]:
            th[st, i] = cage + base[i]
            c[st, i] = math.cos(th[st, i])
            s[st, i] = math.sin(th[st, i])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _large_slip(D, st, i, TH, CC, SS):
    """The cosine and sine from libm for the cases whose |delta| exceeds SMALL_ANGLE (counted first,
    without a branch, so that the loop vectorises)."""
    n = D.shape[0]
    big = 0
    for b in range(n):
        big += 1 if abs(D[b]) > SMALL_ANGLE else 0
    if big:
        for b in range(n):
            if abs(D[b]) > SMALL_ANGLE:
                CC[st, i, b] = math.cos(TH[st, i, b])
                SS[st, i, b] = math.sin(TH[st, i, b])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _batch_angles(
    ang, slp, lo, st, r, live, one, hasA, uq, loc, thA, cA, sA, pcB, wB, LF, span, all_slip, small, D, TH, CC, SS
):
    """Every case's ball angles at stage st and step r for the live balls, case innermost: TH, CC,
    SS (S, Z, n); the arithmetic of :func:`_case_angles`.

    Without slip a case takes its profile's :func:`_angles` (thA, cA, sA, made per profile); with
    slip the Taylor rotation by delta of its cage turned by base_i: with one profile (``one``) from
    :func:`_slip_frame` (pcB, wB), else from each case's :func:`_lane_frames` (LF) and the
    coefficients of its span (``span``, :func:`_span_coefficients`). Then libm for the few cases
    whose |delta| exceeds SMALL_ANGLE, unless ``small``: the chunk's slip reach bounds every |delta|
    below it, so there are none to look for.
    """
    Z = ang.base.shape[0]
    n = D.shape[0]
    on = slp.on
    coef = slp.coef
    for q in range(uq.shape[0]):
        if hasA[q]:
            _angles_live(ang.table[uq[q]], ang.base, r, st, live, thA[q], cA[q], sA[q])
    for i in range(Z):
        if not live[i]:
            continue
        if one:  # one profile: its values are scalars of the loop over cases
            cage = ang.table[uq[0], st, CAGE, r]
            m = int(wB[0, st, 0])
            w1, w2, w3, w4 = wB[0, st, 1], wB[0, st, 2], wB[0, st, 3], wB[0, st, 4]
            th0 = cage + ang.base[i]
            c0, s0 = pcB[0, st, 0, i], pcB[0, st, 1, i]
            ta, ca, sa = thA[0, st, i], cA[0, st, i], sA[0, st, i]
            if all_slip:
                a0, a1, a2, a3 = coef[m, i, lo:], coef[m + 1, i, lo:], coef[m + 2, i, lo:], coef[m + 3, i, lo:]
                if small:  # the loop below without the test for libm's cases (and D, which only it reads)
                    for b in range(n):
                        d = a0[b] * w1 + a1[b] * w2 + a2[b] * w3 + a3[b] * w4
                        cb, sb = _rotate_small(c0, s0, d)
                        TH[st, i, b] = th0 + d
                        CC[st, i, b] = cb
                        SS[st, i, b] = sb
                    continue
                big = 0
                for b in range(n):
                    d = a0[b] * w1 + a1[b] * w2 + a2[b] * w3 + a3[b] * w4
                    cb, sb = _rotate_small(c0, s0, d)
                    D[b] = d
                    TH[st, i, b] = th0 + d
                    CC[st, i, b] = cb
                    SS[st, i, b] = sb
                    big += 1 if abs(d) > SMALL_ANGLE else 0
                if big:
                    _large_slip(D, st, i, TH, CC, SS)
                continue
            for b in range(n):
                d = _slip_delta(coef, m, i, lo + b, w1, w2, w3, w4)
                cb, sb = _rotate_small(c0, s0, d)
                slipping = on[lo + b] != 0
                D[b] = d if slipping else 0.0
                TH[st, i, b] = th0 + d if slipping else ta
                CC[st, i, b] = cb if slipping else ca
                SS[st, i, b] = sb if slipping else sa
        else:  # several profiles: each case's own cage (LF) and span's coefficients (span), no branch
            cbi = ang.cbase[i]
            sbi = ang.sbase[i]
            bi = ang.base[i]
            k0, k1, k2, k3 = span[st, 0, i], span[st, 1, i], span[st, 2, i], span[st, 3, i]
            if all_slip:
                for b in range(n):
                    c0 = LF[st, 2, b] * cbi - LF[st, 1, b] * sbi
                    s0 = LF[st, 1, b] * cbi + LF[st, 2, b] * sbi
                    d = k0[b] * LF[st, 4, b] + k1[b] * LF[st, 5, b] + k2[b] * LF[st, 6, b] + k3[b] * LF[st, 7, b]
                    cb, sb = _rotate_small(c0, s0, d)
                    D[b] = d
                    TH[st, i, b] = (LF[st, 0, b] + bi) + d
                    CC[st, i, b] = cb
                    SS[st, i, b] = sb
            else:
                for b in range(n):
                    q = loc[b]
                    slipping = on[lo + b] != 0
                    c0 = LF[st, 2, b] * cbi - LF[st, 1, b] * sbi
                    s0 = LF[st, 1, b] * cbi + LF[st, 2, b] * sbi
                    d = k0[b] * LF[st, 4, b] + k1[b] * LF[st, 5, b] + k2[b] * LF[st, 6, b] + k3[b] * LF[st, 7, b]
                    cb, sb = _rotate_small(c0, s0, d)
                    D[b] = d if slipping else 0.0
                    TH[st, i, b] = (LF[st, 0, b] + bi) + d if slipping else thA[q, st, i]
                    CC[st, i, b] = cb if slipping else cA[q, st, i]
                    SS[st, i, b] = sb if slipping else sA[q, st, i]
        if not small:
            _large_slip(D, st, i, TH, CC, SS)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _rk_stage(h, x, y, vx, vy, vx_prev, vy_prev, ax_prev, ay_prev, xs, ys, vx_new, vy_new):
    """One Runge-Kutta stage's state for every case: position x + h v_prev, velocity v + h a_prev."""
    for b in range(x.shape[0]):
        vx_new[b] = vx[b] + h * ax_prev[b]
        vy_new[b] = vy[b] + h * ay_prev[b]
        xs[b] = x[b] + h * vx_prev[b]
        ys[b] = y[b] + h * vy_prev[b]


#: Samples a chunk gathers per case before writing them out: one output row per case is far
#: from the next (a run's length apart), so writing sample by sample touches a memory page per
#: case and step; a tile of samples is written as one contiguous piece per case.
TILE = 32


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _flush(out, slot, lo, j0, count, tile):
    """out[slot[q], lo + b, j0 : j0 + count] = tile[q, b, :count] for every kept output q."""
    for q in range(6):
        row = slot[q]
        if row >= 0:
            for b in range(tile.shape[1]):
                for t in range(count):
                    out[row, lo + b, j0 + t] = tile[q, b, t]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _case_deltas(
    shared, one, p0, st, r, df, grp, ang, prof, th, TH, live, near, reach, gap, window, phis, bacc, scratch, G
):
    """G at stage st case by case: :func:`_window_gaps`, whose fixed inputs ``window`` holds
    (ball_lanes, slots, windows, accZ, held)."""
    ball_lanes, slots, windows, accZ, held = window
    _window_gaps(
        df,
        grp,
        ball_lanes,
        slots,
        windows,
        ang,
        prof,
        one,
        p0,
        st,
        r,
        live[st],
        near[st],
        shared,
        th,
        TH,
        reach,
        gap,
        accZ,
        held,
        phis,
        bacc,
        scratch,
        G,
    )


@numba.njit(cache=True, error_model="numpy", inline="always")
def _forces(shared_angles, x, y, c, s, CC, SS, K, G, st, fx, fy, live):
    if shared_angles:
        ball_forces_batch(x, y, c, s, K, G, st, fx, fy)
    else:
        ball_forces_cases(x, y, CC, SS, K, G, st, fx, fy, live[st])


@numba.njit(cache=True, error_model="numpy")
def _chunk_profiles(prof, P):
    """The distinct profiles of a chunk in order of first use (uq) and each case's place in it (loc)."""
    n = prof.shape[0]
    where = np.full(P, -1, dtype=np.int64)
    loc = np.empty(n, dtype=np.int64)
    count = 0
    for b in range(n):
        if where[prof[b]] < 0:
            where[prof[b]] = count
            count += 1
        loc[b] = where[prof[b]]
    uq = np.empty(count, dtype=np.int64)
    for p in range(P):
        if where[p] >= 0:
            uq[where[p]] = p
    return uq, loc


@numba.njit(cache=True, error_model="numpy")
def _integrate_batch(lo, hi, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over the steps k0..k1-1, case innermost (:func:`_integrate_one_by_one`'s work).

    Each step runs in passes over the chunk: the ball angles (once for the chunk when its cases
    share one profile and none slips, else case by case, :func:`_batch_angles`), the Delta of each
    ball (once when the cases also share their defects, else case by case, :func:`_window_gaps`), the
    contact forces of every case (:func:`~bearingmodel.model.contact.ball_forces_batch` or
    :func:`~bearingmodel.model.contact.ball_forces_cases`, vectorised over cases), the
    accelerations, the update. Every case's arithmetic is that of :func:`_integrate_one_by_one`.
    This function makes the chunk's arrays; :func:`_batch_steps` runs the steps.
    """
    base = ang.base
    Z = base.shape[0]
    S = ang.table.shape[1]
    n = hi - lo
    prof = ang.profile[lo:hi].copy()
    uq, loc = _chunk_profiles(prof, ang.table.shape[0])
    nq = uq.shape[0]
    hasA = np.zeros(nq, dtype=np.bool_)
    hasB = np.zeros(nq, dtype=np.bool_)
    for b in range(n):
        if slp.on[lo + b] != 0:
            hasB[loc[b]] = True
        else:
            hasA[loc[b]] = True
    shared_angles = nq == 1 and not hasB[0]
    th = np.empty((S, Z))
    c = np.empty((S, Z))
    s = np.empty((S, Z))
    G = np.empty((S, Z, n))
    scratch = np.empty((S, Z))
    dr = np.empty(Z)
    bacc = np.empty(Z)
    grp = df.group[lo:hi].copy()
    one_set = True  # every case of the chunk has the same defects
    for b in range(n):
        one_set = one_set and grp[b] == grp[0]
    shared_gaps = one_set and shared_angles
    phis = np.empty(df.position.shape[1])
    # the per-case passes' arrays (empty when the chunk shares its angles and gaps)
    na = 0 if shared_angles else n
    ng = 0 if shared_gaps else n
    TH = np.empty((S, Z, ng))
    CC, SS = np.empty((S, Z, na)), np.empty((S, Z, na))
    thA, cA, sA = np.empty((nq, S, Z)), np.empty((nq, S, Z)), np.empty((nq, S, Z))
    pcB, wB = np.zeros((nq, S, 2, Z)), np.zeros((nq, S, 5))
    D = np.empty(na)
    one = nq == 1
    LF = np.zeros((S, 8, 0 if one else n))
    span = np.zeros((S, 4, Z, 0 if one else n))
    m_span = np.full((S, 0 if one else n), -1, dtype=np.int64)
    all_slip = not hasA.any()
    CC[:] = 0.0  # a ball no case can press keeps finite values here (its load is +0.0 whatever they are)
    SS[:] = 0.0
    slots = _case_slots(df, grp if not shared_gaps else grp[:0])
    R = slots[0].shape[0]
    rel = np.empty(max(ng, R * ng))  # (the window pass keeps one value per race slot of each case here)
    accZ = np.zeros((Z, ng))
    has_ball = np.zeros(n, dtype=np.bool_)  # (the data set's mix: 16 of 64 cases)
    for b in range(n):
        has_ball[b] = _has_ball_defect(df, grp[b])
    ball_lanes = np.flatnonzero(has_ball)
    # What rules a ball out (:func:`_live_balls`, semi-implicit and forward Euler only: their one
    # stage sees the state of the step): each case's largest slip deviation and its lowest gap.
    # (with shared angles, or a profile per case, the test costs more than it saves)
    skip = method != 2 and one and not shared_angles
    live = np.ones((S, Z), dtype=np.bool_)
    near = np.ones((S, R, Z), dtype=np.bool_)
    dmax = slp.reach[lo:hi].copy()
    balldep, e, ei = np.zeros(n), np.empty(n), np.empty(n)
    reach = 0.0
    for b in range(n):
        for j in range(df.races[grp[b]], df.position.shape[1]):
            balldep[b] += abs(df.depth[grp[b], j])
        reach = max(reach, dmax[b])
    slack = balldep.copy()  # every depth of a case: the scale of its margin
    for b in range(n):
        for j in range(R):
            slack[b] += abs(slots[2][j, b])
    # every |delta| of the chunk within SMALL_ANGLE: a case's delta is a B-spline of its coefficients,
    # weights >= 0 summing to 1, so |delta| <= its reach (largest |coefficient|) times 1 + a few ulps
    small = reach * (1.0 + 1e-12) <= SMALL_ANGLE
    reach += 1e-9  # rad: far above the rounding of an angle of a few thousand radians
    common = np.zeros(R, dtype=np.bool_)  # race slot j the same for every case (and one profile)
    if one and ng > 0:
        pos_, wid_, dep_, code_, frame_, dirn_ = slots
        for j in range(R):
            same = True
            for b in range(n):
                same = same and pos_[j, b] == pos_[j, 0] and wid_[j, b] == wid_[j, 0] and dep_[j, b] == dep_[j, 0]
                same = (
                    same and code_[j, b] == code_[j, 0] and frame_[j, b] == frame_[j, 0] and dirn_[j, b] == dirn_[j, 0]
                )
            common[j] = same
    th_nom = np.empty(Z)
    windows = _slot_windows(slots)
    window = (ball_lanes, slots, windows, accZ, rel)
    W = cs.load[lo:hi].copy()
    K = cs.stiffness[lo:hi].copy()
    gap = cs.clearance[lo:hi].copy()
    x = state[lo:hi, 0].copy()
    y = state[lo:hi, 1].copy()
    vx = state[lo:hi, 2].copy()
    vy = state[lo:hi, 3].copy()
    fx, fy, ax, ay = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    m = n if method == 2 else 0  # the Runge-Kutta stages
    xs, ys = np.empty(m), np.empty(m)
    ax2, ay2, ax3, ay3, ax4, ay4 = np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    vx2, vy2, vx3, vy3, vx4, vy4 = np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    tile = np.empty((6, n, TILE))
    _batch_steps(
        lo,
        method,
        k0,
        k1,
        n_steps,
        dt,
        ang,
        slp,
        rotor,
        df,
        rec,
        state,
        status,
        (shared_angles, shared_gaps, one, skip, all_slip, small, reach),
        (prof, uq, loc, hasA, grp, slots, window, common, dmax, balldep, slack, W, K, gap),
        (th, c, s, G, scratch, dr, bacc, phis, th_nom, e, ei, live, near),
        (TH, CC, SS, thA, cA, sA, pcB, wB, D, LF, span, m_span),
        (x, y, vx, vy, fx, fy, ax, ay, tile),
        (xs, ys, ax2, ay2, ax3, ay3, ax4, ay4, vx2, vy2, vx3, vy3, vx4, vy4),
    )


# Without reference counting: see the comment block above Angles.
@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _batch_steps(
    lo, method, k0, k1, n_steps, dt, ang, slp, rotor, df, rec, state, status, flags, chunk, work, lanes, motion, rk
):
    """The step loop of :func:`_integrate_batch` over the steps k0..k1-1, with the chunk's arrays
    it made: its flags and fixed arrays (``flags``, ``chunk``), the passes' work arrays (``work``,
    ``lanes``), the rotor's state and forces (``motion``) and the Runge-Kutta stages (``rk``)."""
    shared_angles, shared_gaps, one, skip, all_slip, small, reach = flags
    prof, uq, loc, hasA, grp, slots, window, common, dmax, balldep, slack, W, K, gap = chunk
    th, c, s, G, scratch, dr, bacc, phis, th_nom, e, ei, live, near = work
    TH, CC, SS, thA, cA, sA, pcB, wB, D, LF, span, m_span = lanes
    x, y, vx, vy, fx, fy, ax, ay, tile = motion
    xs, ys, ax2, ay2, ax3, ay3, ax4, ay4, vx2, vy2, vx3, vy3, vx4, vy4 = rk
    base = ang.base
    Z = base.shape[0]
    S = ang.table.shape[1]
    n = x.shape[0]
    table0 = ang.table[uq[0]]
    invM = 1.0 / rotor.mass
    C = rotor.damping
    limit = rotor.limit
    slot = rec.slot
    out = rec.out
    every = rec.every
    bad, stop = status.bad, status.stop
    v_limit = 1e3 * limit / dt
    n_tile = 0
    j0 = 0
    for k in range(k0, k1):
        if stop[0]:
            return
        r = k - k0
        if shared_angles:
            _angles(table0, base, r, th, c, s)
        elif one:
            _slip_frame(table0, ang, slp.spacing, r, pcB[0], wB[0])
        else:
            for st in range(S):
                _lane_frames(ang, slp.spacing, prof, st, r, LF)
        if not shared_gaps:
            for st in range(S):
                if one:  # which shared race slots each ball can reach (else: every slot)
                    cage = ang.table[uq[0], st, CAGE, r]
                    for i in range(Z):
                        th_nom[i] = cage + base[i]
                    _near_slots(common, slots, th_nom, st, r, ang, uq[0], reach, near[st])
                if skip:
                    for b in range(n):
                        rb = math.sqrt(x[b] * x[b] + y[b] * y[b])
                        e[b] = rb * dmax[b] - gap[b] + balldep[b] + 1e-9 * (rb + abs(gap[b]) + slack[b])
                    if shared_angles:
                        c_nom, s_nom = c[st], s[st]
                    else:
                        c_nom, s_nom = pcB[0, st, 0], pcB[0, st, 1]
                    _live_balls(
                        x,
                        y,
                        e,
                        slots[2],
                        near[st],
                        shared_angles or one,
                        c_nom,
                        s_nom,
                        LF,
                        ang.cbase,
                        ang.sbase,
                        st,
                        ei,
                        live[st],
                    )
                if not shared_angles:
                    if not one:
                        _span_coefficients(slp.coef, slp.on, lo, st, LF, m_span, span)
                    _batch_angles(
                        ang,
                        slp,
                        lo,
                        st,
                        r,
                        live[st],
                        one,
                        hasA,
                        uq,
                        loc,
                        thA,
                        cA,
                        sA,
                        pcB,
                        wB,
                        LF,
                        span,
                        all_slip,
                        small,
                        D,
                        TH,
                        CC,
                        SS,
                    )
        if shared_gaps:
            _batch_gaps(df, grp[0], table0, 0, r, th, phis, dr, bacc, scratch, gap, G)
        else:
            _case_deltas(
                shared_angles,
                one,
                uq[0],
                0,
                r,
                df,
                grp,
                ang,
                prof,
                th,
                TH,
                live,
                near,
                reach,
                gap,
                window,
                phis,
                bacc,
                scratch,
                G,
            )
        if shared_angles:
            ball_forces_batch(x, y, c, s, K, G, 0, fx, fy)
        else:
            ball_forces_cases(x, y, CC, SS, K, G, 0, fx, fy, live[0])
        _accelerations(W, C, invM, vx, vy, fx, fy, ax, ay)
        if k % every == 0:
            if n_tile == 0:
                j0 = k // every
            vals = (x, y, vx, vy, ax, ay)
            for q in range(6):
                if slot[q] >= 0:
                    v = vals[q]
                    for b in range(n):
                        tile[q, b, n_tile] = v[b]
            n_tile += 1
            if n_tile == TILE:
                _flush(out, slot, lo, j0, n_tile, tile)
                n_tile = 0
        if k == n_steps:
            continue
        if method == 0:
            for b in range(n):
                vx[b] += dt * ax[b]
                vy[b] += dt * ay[b]
                x[b] += dt * vx[b]
                y[b] += dt * vy[b]
        elif method == 1:
            for b in range(n):
                x[b] += dt * vx[b]
                y[b] += dt * vy[b]
                vx[b] += dt * ax[b]
                vy[b] += dt * ay[b]
        else:
            for st in (1, 2):
                if shared_gaps:
                    _batch_gaps(df, grp[0], table0, st, r, th, phis, dr, bacc, scratch, gap, G)
                else:
                    _case_deltas(
                        shared_angles,
                        one,
                        uq[0],
                        st,
                        r,
                        df,
                        grp,
                        ang,
                        prof,
                        th,
                        TH,
                        live,
                        near,
                        reach,
                        gap,
                        window,
                        phis,
                        bacc,
                        scratch,
                        G,
                    )
            h2 = 0.5 * dt
            _rk_stage(h2, x, y, vx, vy, vx, vy, ax, ay, xs, ys, vx2, vy2)
            _forces(shared_angles, xs, ys, c, s, CC, SS, K, G, 1, fx, fy, live)
            _accelerations(W, C, invM, vx2, vy2, fx, fy, ax2, ay2)
            _rk_stage(h2, x, y, vx, vy, vx2, vy2, ax2, ay2, xs, ys, vx3, vy3)
            _forces(shared_angles, xs, ys, c, s, CC, SS, K, G, 1, fx, fy, live)
            _accelerations(W, C, invM, vx3, vy3, fx, fy, ax3, ay3)
            _rk_stage(dt, x, y, vx, vy, vx3, vy3, ax3, ay3, xs, ys, vx4, vy4)
            _forces(shared_angles, xs, ys, c, s, CC, SS, K, G, 2, fx, fy, live)
            _accelerations(W, C, invM, vx4, vy4, fx, fy, ax4, ay4)
            for b in range(n):
                x[b] += dt / 6.0 * (vx[b] + 2.0 * vx2[b] + 2.0 * vx3[b] + vx4[b])
                y[b] += dt / 6.0 * (vy[b] + 2.0 * vy2[b] + 2.0 * vy3[b] + vy4[b])
                vx[b] += dt / 6.0 * (ax[b] + 2.0 * ax2[b] + 2.0 * ax3[b] + ax4[b])
                vy[b] += dt / 6.0 * (ay[b] + 2.0 * ay2[b] + 2.0 * ay3[b] + ay4[b])
        n_out = 0  # counted without a branch, so that the loop vectorises; found one by one if any
        for b in range(n):
            n_out += 0 if (abs(x[b]) < limit) & (abs(y[b]) < limit) & (abs(vx[b]) < v_limit) else 1
        if n_out:
            for b in range(n):
                if not (abs(x[b]) < limit and abs(y[b]) < limit and abs(vx[b]) < v_limit):
                    bad[lo + b] = k + 1
            stop[0] = 1
            return  # the run is over: simulate raises IntegrationDiverged, the state is not used again
    _flush(out, slot, lo, j0, n_tile, tile)
    for b in range(n):
        state[lo + b, 0] = x[b]
        state[lo + b, 1] = y[b]
        state[lo + b, 2] = vx[b]
        state[lo + b, 3] = vy[b]


@numba.njit(cache=True, error_model="numpy", nogil=True)
def _integrate_cases(lo, hi, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over steps k0..k1-1: case innermost for chunks of BATCH_MIN cases or more."""
    if hi - lo >= BATCH_MIN:
        _integrate_batch(lo, hi, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status)
    else:
        _integrate_one_by_one(lo, hi, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status)


@numba.njit(cache=True, error_model="numpy", parallel=True)
def _integrate(n_chunks, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status):
    """The cases split into ``n_chunks`` contiguous chunks, one per thread (numba prange).

    Every case's arithmetic is the same whatever the chunking, so the results do not depend on the
    number of threads or on how the cases are batched (tested to the bit).
    """
    B = state.shape[0]
    for chunk in numba.prange(n_chunks):
        _integrate_cases(
            chunk * B // n_chunks,
            (chunk + 1) * B // n_chunks,
            method,
            k0,
            k1,
            n_steps,
            dt,
            ang,
            slp,
            rotor,
            cs,
            df,
            rec,
            state,
            status,
        )


# ----------------------------------------------------------------------------------------------
# The Python front
# ----------------------------------------------------------------------------------------------
def stable_step(
    rig: Rig, integrator: str, stiffness: float | None = None, load: float | None = None, clearance: float | None = None
) -> float:
    """Estimate the largest stable step [s] of an integrator on the rotor linearised at equilibrium.

    With omega_n = sqrt(k_lin/M) and zeta = C/(2 M omega_n)
    (:func:`~bearingmodel.model.load_distribution.linearised_rotor`): forward Euler needs
    dt < 2 zeta/omega_n (``|1 + lambda dt| < 1``), semi-implicit Euler dt < 2/omega_n, RK4
    dt < 2.78/omega_n (its stability limit on the imaginary axis). An estimate: the contact is
    stiffer than at equilibrium while a ball crosses a defect.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig (mass, damping, bearing).
    integrator : {"semi-implicit", "forward", "rk4"}
        The integrator (:data:`INTEGRATORS`).
    stiffness : float or None, default None
        K [N/m^1.5]; None: the bearing's own.
    load : float or None, default None
        Radial load W [N] of the equilibrium; None: the rig's (at least 1e-3 N is used).
    clearance : float or None, default None
        gamma [m]; None: the bearing's.

    Returns
    -------
    float
        The estimated largest stable step [s].

    Raises
    ------
    ValueError
        If ``integrator`` is not one of :data:`INTEGRATORS`.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> {i: f"{bm.stable_step(rig, i):.3g} s" for i in bm.INTEGRATORS}
    {'semi-implicit': '0.000812 s', 'forward': '8.24e-06 s', 'rk4': '0.00113 s'}
    >>> bm.stable_step(rig, "forward") < bm.PAPER_DT  # the paper's step is too large for it
    True
    """
    check_choice("integrator", integrator, INTEGRATORS)
    W = rig.load if load is None else load
    lin = linearised_rotor(rig, max(W, 1e-3), stiffness, clearance=clearance)
    wn, zeta = lin.omega_n, lin.zeta
    return {"forward": 2.0 * zeta / wn, "semi-implicit": 2.0 / wn, "rk4": 2.78 / wn}[integrator]


def _pack_defects(bearing, cases):
    """The (B, J) arrays of the kernel: race defects first (one slot each, in the case's order), then
    one slot per race contact of each ball defect (:meth:`~bearingmodel.model.defects.Defect.contacts`)."""
    slots = []
    for case in cases:
        row = []
        for d in [d for d in case.defects if not d.site.on_ball] + [d for d in case.defects if d.site.on_ball]:
            d.check_fits(bearing)
            for offset, depth in d.contacts(bearing):
                row.append((d, d.position - offset, depth))
        slots.append(row)
    keys, group = {}, np.empty(len(cases), dtype=np.int64)
    for b, row in enumerate(slots):
        key = tuple(
            (
                position,
                d.angular_width(bearing),
                h,
                SHAPES[d.shape],
                d.site.frame_code,
                d.ball if d.site.on_ball else -1,
                d.site.direction,
            )
            for d, position, h in row
        ) + (sum(not d.site.on_ball for d, _, _ in row),)
        group[b] = keys.setdefault(key, len(keys))
    sets = list(keys)
    shape = (len(sets), max([len(row) for row in slots] + [1]))
    # unused slots: zero width and depth; the kernel tests a slot's width before it divides by it,
    # and the race loops visit only slots of positive width (Defect refuses a width of zero)
    pos, width, depth = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    code, frame, ball = (
        np.zeros(shape, dtype=np.int64),
        np.zeros(shape, dtype=np.int64),
        np.full(shape, -1, dtype=np.int64),
    )
    direction = np.ones(shape)
    races = np.array([key[-1] for key in sets], dtype=np.int64)
    for g, key in enumerate(sets):
        for j, (position, w, h, c, f, i, sense) in enumerate(key[:-1]):
            pos[g, j], width[g, j], depth[g, j] = position, w, h
            code[g, j], frame[g, j], ball[g, j], direction[g, j] = c, f, i, sense
    return Defects(pos, width, depth, code, frame, ball, races, direction, group)


def _check_cases(cases):
    if cases is None:
        return (Case(),)
    if isinstance(cases, Case):
        return (cases,)
    cases = tuple(cases)
    if not cases:
        raise ValueError("cases must be a Case or a non-empty sequence of Case objects; got an empty sequence")
    for c in cases:
        if not isinstance(c, Case):
            raise ValueError(f"cases must be a Case or a non-empty sequence of Case objects; got a {type(c).__name__}")
    return cases


#: Bytes the speed profiles' angle table may take per block: with many profiles the block is shorter
#: (the table is refilled in place block after block, so that its memory stays in the caches' reach).
TABLE_BYTES = 4 * 2**20


def _slip_inputs(bearing, cases, profiles, t_last):
    """The kernel's Slip: each slipping case's B-spline coefficients covering its cage angles up to
    ``t_last`` (kinematics.slip_coefficients), case innermost; zeros for the others."""
    Z = bearing.n_balls
    on = np.array([1 if c.slip else 0 for c in cases], dtype=np.int64)
    rows = {}
    for b, (c, p) in enumerate(zip(cases, profiles)):
        if c.slip:
            cage_max = float(p.angles(bearing, np.array([t_last]))[CAGE, 0])
            rows[b] = slip_coefficients(bearing, c.slip, c.seed, cage_max)
    N = max([a.shape[0] for a in rows.values()] + [4])
    coef = np.zeros((N, Z, len(cases)))
    for b, a in rows.items():
        coef[: a.shape[0], :, b] = a
    # the cage angles each slipping case's coefficients cover (inf: no slip, nothing to cover)
    cover = np.full(len(cases), np.inf)
    for b, a in rows.items():
        cover[b] = (a.shape[0] - 3) * bearing.ball_spacing
    return Slip(on, coef, float(bearing.ball_spacing), np.abs(coef).max(axis=(0, 1))), cover


def _run(rig, cases, profiles, K0, method, n_steps, dt, theta0, x0, y0, v0, every, slot, n_kept, n_out, limit):
    """Integrate every case in one batch; returns (out, bad steps, case arrays).

    The distinct speed profiles' angles are tabulated block by block (each profile once, whatever
    the number of its cases; memory O(TABLE_BYTES)); slip enters as each case's coefficients.
    """
    bearing = rig.bearing
    B = len(cases)
    p = case_parameters(rig, cases, K0)
    cs = Cases(p["load"], p["stiffness"], p["clearance"])
    df = _pack_defects(bearing, cases)
    rec = Record(every, slot, np.zeros((n_kept, B, n_out)))
    state = np.empty((B, 4))
    state[:, 0] = [x0 if c.x0 is None else c.x0 for c in cases]
    state[:, 1] = [y0 if c.y0 is None else c.y0 for c in cases]
    state[:, 2], state[:, 3] = v0
    base = theta0 + 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls
    cbase, sbase = np.cos(base), np.sin(base)
    index = {}
    profile = np.array([index.setdefault(pr, len(index)) for pr in profiles], dtype=np.int64)
    unique = list(index)
    S = 3 if method == INTEGRATORS["rk4"] else 1
    slp, cover = _slip_inputs(bearing, cases, profiles, (n_steps + 1) * dt)
    status = Status(np.full(B, -1, dtype=np.int64), np.zeros(1, dtype=np.int64))
    rotor = Rotor(float(rig.mass), float(rig.damping), limit)
    n_chunks = min(B, numba.get_num_threads())
    block = int(min(BLOCK, max(1024, TABLE_BYTES // (len(unique) * S * 4 * 8))))
    table = None
    rates = None  # with several profiles, all constant: the speeds of each angle (fixed, shaft, spin, cage)
    if len(unique) > 1 and all(type(pr) is ConstantSpeed for pr in unique):
        w = [pr.speed_value for pr in unique]
        rates = np.array([[0.0, v, ball_spin_speed(bearing, v), cage_speed(bearing, v)] for v in w])
    for k0 in range(0, n_steps + 1, block):
        k1 = min(k0 + block, n_steps + 1)
        t = np.arange(k0, k1) * dt
        times = (t, t + 0.5 * dt, t + dt) if S == 3 else (t,)
        if table is None or table.shape[3] != k1 - k0:
            table = np.empty((len(unique), S, 4, k1 - k0))
        if rates is not None:  # constant speeds, all at once: each angle its speed times t, as ConstantSpeed.angles
            np.multiply(rates[:, None, :, None], np.stack(times)[None, :, None, :], out=table)
        else:
            for q, pr in enumerate(unique):
                for st, tt in enumerate(times):
                    table[q, st] = pr.angles(bearing, tt)
        beyond = np.flatnonzero(table[:, :, CAGE].max(axis=(1, 2))[profile] >= cover)
        if beyond.size:  # a profile whose cage ran beyond the spans drawn for it
            raise RuntimeError(f"case {beyond[0]}: its cage angle leaves the span its slip deviations cover")
        ang = Angles(base, cbase, sbase, table, profile)
        if n_chunks == 1:  # the same arithmetic without the threading layer (safe from several Python threads)
            _integrate_cases(0, B, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status)
        else:
            _integrate(n_chunks, method, k0, k1, n_steps, dt, ang, slp, rotor, cs, df, rec, state, status)
        if status.stop[0]:
            break
    return rec.out, status.bad, cs


@functools.lru_cache(maxsize=4096)
def _equilibrium(bearing, load, stiffness, clearance):
    """The static equilibrium of one case's load, K and clearance (None without a load)."""
    return static_equilibrium(bearing, load, stiffness=stiffness, clearance=clearance) if load > 0.0 else None


def _pit_ball(bearing, defect, eq, K, clearance):
    """(Q, delta) of the ball a pit meets at the case's static equilibrium ``eq``: its location's
    :meth:`~bearingmodel.model.defects.base.Location.pit_ball` at the pit's centre. Without a load
    (``eq`` None), every ball at -gamma."""
    if eq is None:
        delta = max(-clearance, 0.0)
        return K * delta**1.5, delta
    return defect.site.pit_ball(eq, defect.centre(bearing), K, clearance)


def _with_pit_depths(rig, cases, K0):
    """The cases with the depth of each ``pit`` defect that has none
    (:meth:`~bearingmodel.model.defects.Defect.with_pit_depth`), for the ball it meets at the case's
    static equilibrium (:func:`_pit_ball`; its load, stiffness and clearance as the kernel takes them)."""
    if not any(d.shape == "pit" and d.depth is None for c in cases for d in c.defects):
        return cases
    p = case_parameters(rig, cases, K0)
    bearing = rig.bearing
    out = []
    for b, c in enumerate(cases):
        if any(d.shape == "pit" and d.depth is None for d in c.defects):
            load, K, gamma = float(p["load"][b]), float(p["stiffness"][b]), float(p["clearance"][b])
            eq = _equilibrium(bearing, load, K, gamma)
            c = dataclasses.replace(
                c, defects=tuple(d.with_pit_depth(bearing, *_pit_ball(bearing, d, eq, K, gamma)) for d in c.defects)
            )
        out.append(c)
    return tuple(out)


def _prepare(rig, cases, t_end, dt, integrator, stiffness, speed, cage_angle, x0, y0, v0, outputs, every):
    """Every input of :func:`simulate` checked, and what the run is: (cases, integrator, dt, outputs
    kept, info, sample times); ``info`` holds the rest of the settings, as the Result carries them."""
    if not isinstance(rig, Rig):
        raise ValueError(f"rig must be a Rig (see bearingmodel.load_rig); got {type(rig).__name__}")
    cases = _check_cases(cases)
    check_choice("integrator", integrator, INTEGRATORS)
    dt = check_real("dt", dt, lo=0.0, hi=1e-3, lo_open=True, unit=" s")
    t_end = check_real("t_end", t_end, lo=0.0, hi=3600.0, lo_open=True, unit=" s")
    if t_end < 2 * dt:
        raise ValueError(f"t_end = {t_end!r} s must cover at least two steps of dt = {dt!r} s")
    bearing = rig.bearing
    K0 = bearing.load_deflection_constant if stiffness is None else check_positive("stiffness", stiffness, " N/m^1.5")
    cases = _with_pit_depths(rig, cases, K0)
    default_speed = as_profile(rig.shaft_speed if speed is None else speed)
    profiles = [default_speed if c.speed is None else as_profile(c.speed) for c in cases]
    for p in dict.fromkeys(profiles):
        p.check_covers(t_end)
        cage_turn = p.angles(bearing, np.array([t_end]))[CAGE, 0]
        if cage_turn < bearing.ball_spacing:
            ws = p.mean_speed(t_end)
            raise ValueError(
                f"t_end = {t_end!r} s is shorter than one ball pass: the cage turns "
                f"{math.degrees(cage_turn):.3g} deg, less than the ball spacing "
                f"{math.degrees(bearing.ball_spacing):.3g} deg (allowed t_end >= 1/BPFO = "
                f"{1.0 / defect_frequencies(bearing, ws).bpfo:.6g} s at the mean speed, up to 3600 s)"
            )
    theta0 = check_real("cage_angle", cage_angle, unit=" rad")
    x0 = check_real("x0", x0, lo=-1e-3, hi=1e-3, unit=" m")
    y0 = check_real("y0", y0, lo=-1e-3, hi=1e-3, unit=" m")
    if len(v0) != 2:
        raise ValueError(f"v0 must be (vx0, vy0) [m/s]; got {v0!r}")
    v0 = tuple(check_real(n, v, lo=-10.0, hi=10.0, unit=" m/s") for n, v in zip(("vx0", "vy0"), v0))
    every = check_int("every", every, lo=1)
    if isinstance(outputs, str):
        outputs = (outputs,)
    outputs = tuple(outputs)
    for o in outputs:
        check_choice("outputs", o, OUTPUTS)
    if not outputs:
        raise ValueError(f"outputs must name at least one of {list(OUTPUTS)}")
    n_steps = int(round(t_end / dt))
    n_out = n_steps // every + 1
    info = {
        "n_steps": n_steps,
        "every": every,
        "cage_angle": theta0,
        "x0": x0,
        "y0": y0,
        "v0": v0,
        "stiffness": K0,
        "speed_profiles": tuple(profiles),
    }
    if len(set(profiles)) == 1 and profiles[0].kind == "constant":
        info.update(
            cage_speed=cage_speed(bearing, profiles[0].speed_value),
            bpfo=defect_frequencies(bearing, profiles[0].speed_value).bpfo,
        )
    kept = tuple(o for o in OUTPUTS if o in outputs)
    return cases, integrator, dt, kept, info, np.arange(n_out) * (every * dt)


def describe(rig: Rig, cases=None, **kwargs) -> Result:
    """Describe a run without integrating it: the :class:`~bearingmodel.model.results.Result` without outputs.

    The :class:`~bearingmodel.model.results.Result` that :func:`simulate` with the same arguments
    returns, with all its outputs None: its sample times, cases and settings, every input checked
    as :func:`simulate` checks it. Its ``to_xarray()`` gives the cases' coordinates (used to lay out
    a store before a sweep is run, :mod:`bearingmodel.analysis.sweeps`).

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    cases : Case or sequence of Case or None, default None
        As in :func:`simulate`.
    **kwargs
        The keyword arguments of :func:`simulate` (``t_end`` is required).

    Returns
    -------
    bearingmodel.model.results.Result
        Sample times, cases, settings; no outputs.

    Raises
    ------
    ValueError
        For any input :func:`simulate` would refuse, including a defect that does not fit the
        bearing.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.dynamics import describe
    >>> plan = describe(bm.load_rig(), [bm.Case(load=300.0), bm.Case(load=600.0)], t_end=0.05)
    >>> plan.x is None, plan.t.shape, plan.to_xarray()["load"].values.tolist()
    (True, (2866,), [300.0, 600.0])
    """
    import inspect

    args = inspect.signature(simulate).bind(rig, cases, **kwargs)  # simulate's signature, its defaults
    args.apply_defaults()
    cases, integrator, dt, _, info, t = _prepare(**args.arguments)
    for c in cases:
        for d in c.defects:
            d.check_fits(rig.bearing)
    return Result(t=t, cases=cases, dt=dt, integrator=integrator, rig=rig, info=info)


def simulate(
    rig: Rig,
    cases=None,
    *,
    t_end: float,
    dt: float = PAPER_DT,
    integrator: str = "semi-implicit",
    stiffness: float | None = None,
    speed=None,
    cage_angle: float = 0.0,
    x0: float = PAPER_X0,
    y0: float = PAPER_X0,
    v0: tuple = (0.0, 0.0),
    outputs=OUTPUTS,
    every: int = 1,
) -> Result:
    """Integrate Eqs. (10)-(11) for every case in ``cases`` over [0, ``t_end``] in one call.

    Cases with the same speed profile (and slip stream) share the ball kinematics; the per-case
    arithmetic runs in a compiled loop (numba) split over the cores, and the results do not depend
    on the number of threads or on how the cases are batched. Memory is
    len(outputs) x cases x (steps/every + 1) x 8 bytes.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig: mass, damping, bearing, and the load and speed of cases that do not set their own.
    cases : Case or sequence of Case or None, default None
        The cases (:class:`~bearingmodel.model.case.Case`); None: one healthy case at the rig's load.
    t_end : float
        End of the run [s], in (0, 3600], covering at least two steps and one ball pass (the cage
        turns by at least the ball spacing).
    dt : float, default PAPER_DT
        Time step [s], in (0, 1e-3]; the paper's 1.745e-5 s (0.1 degree of cage rotation at
        omega_c = 100 rad/s, Section 3.1) by default.
    integrator : {"semi-implicit", "forward", "rk4"}, default "semi-implicit"
        The integrator (module docstring): symplectic Euler-Cromer, the literal explicit Euler
        (unstable at the paper's step), or classical fourth-order Runge-Kutta.
    stiffness : float or None, default None
        K [N/m^1.5] for cases that do not set their own; None: the bearing's own
        (:attr:`~bearingmodel.model.bearing.Bearing.load_deflection_constant`: the paper's stated
        value for the paper's 6205, the Hertz value for a bearing that states none).
    speed : float or SpeedProfile or None, default None
        A shaft speed [rad/s] or :class:`~bearingmodel.model.kinematics.SpeedProfile` for cases
        that do not set their own; None: the rig's constant ``shaft_speed``.
    cage_angle : float, default 0.0
        theta_0 [rad], the angle of ball 1 at t = 0.
    x0, y0 : float, default PAPER_X0
        Initial displacement [m], in [-1e-3, 1e-3]; the paper's 1 um (Section 3.1).
    v0 : tuple of float, default (0.0, 0.0)
        Initial velocity (vx0, vy0) [m/s]; at rest, as in the paper.
    outputs : str or sequence of str, default ("x", "y", "vx", "vy", "ax", "ay")
        Which of x, y [m], vx, vy [m/s] and ax, ay [m/s^2] to keep; the others are None in the
        result.
    every : int, default 1
        Keep every k-th step (>= 1).

    Returns
    -------
    bearingmodel.model.results.Result
        The kept outputs of every case, shape (cases, steps // every + 1), SI units.

    Raises
    ------
    ValueError
        For bad input (the message names the parameter and the allowed range), or a defect that
        does not fit the bearing.
    IntegrationDiverged
        When the solution leaves the physical range; the message gives the step, the time, the case
        and the estimated stable step.

    See Also
    --------
    bearingmodel.model.dynamics.describe : The same run described, not integrated.
    bearingmodel.analysis.sweeps.sweep : Grids of cases, simulated and labelled.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> cases = [bm.Case(label="healthy"), bm.Case(defects=(bm.Defect.from_mm_deg(1.0),), label="1 mm")]
    >>> r = bm.simulate(rig, cases, t_end=0.05, outputs=("x", "ay"), every=2)
    >>> r.outputs(), r.x.shape, r.vx is None
    (['x', 'ay'], (2, 1433), True)
    >>> print((r.x[:, -1] * 1e6).round(3))
    [52.085 38.872]
    """
    cases, integrator, dt, kept, info, t = _prepare(
        rig, cases, t_end, dt, integrator, stiffness, speed, cage_angle, x0, y0, v0, outputs, every
    )
    K0, theta0, x0, y0, v0, every = (info[k] for k in ("stiffness", "cage_angle", "x0", "y0", "v0", "every"))
    bearing = rig.bearing
    profiles = info["speed_profiles"]
    n_steps, n_out = info["n_steps"], len(t)
    slot = np.array([kept.index(o) if o in kept else -1 for o in OUTPUTS], dtype=np.int64)
    limit = 0.1 * bearing.ball_diameter
    method = INTEGRATORS[integrator]
    # One batch: cases with the same speed profile share its angles, each case its own slip and defects.
    store, bad, cs = _run(
        rig, cases, profiles, K0, method, n_steps, dt, theta0, x0, y0, v0, every, slot, len(kept), n_out, limit
    )
    if np.any(bad >= 0):
        _diverged(rig, cases, list(range(len(cases))), bad, cs, integrator, dt, limit, n_steps)
    arrays = {o: store[i] for i, o in enumerate(kept)}
    return Result(t=t, cases=cases, dt=dt, integrator=integrator, rig=rig, info=info, **arrays)


def _diverged(rig, cases, idx, bad_steps, cs, integrator, dt, limit, n_steps):
    bad = int(np.argmin(np.where(bad_steps >= 0, bad_steps, n_steps + 1)))  # the earliest divergence
    step = int(bad_steps[bad])
    case = cases[bad]
    W, K, gap = float(cs.load[bad]), float(cs.stiffness[bad]), float(cs.clearance[bad])
    try:
        bound = stable_step(rig, integrator, K, load=W, clearance=gap)
        bound_text = f"the stable step estimated for {integrator!r} on the linearised rotor is {bound:.3g} s"
    except ValueError:
        bound_text = "no stable step could be estimated (no static equilibrium at zero load)"
    raise IntegrationDiverged(
        f"{integrator!r} integration diverged at step {step} (t = {step * dt:.6g} s) in case {idx[bad]} "
        f"(load {W:g} N{', ' + case.label if case.label else ''}): the rotor left |x|, |y| < "
        f"{limit:g} m. dt = {dt:g} s is too large: {bound_text}. Use integrator='semi-implicit' "
        "or a smaller dt."
    )
