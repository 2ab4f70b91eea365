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

One call integrates a batch of cases (loads, clearances, stiffnesses, speeds, defect sets) at once:
cases with the same speed profile share the ball kinematics, the per-case arithmetic runs in a
compiled loop (numba) split over the cores.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba
import numpy as np

from .._checks import check_choice, check_int, check_positive, check_real
from ..constants import PAPER_DT, PAPER_X0
from .bearing import Rig
from .case import Case
from .contact import ball_forces, ball_forces_batch
from .defects import SHAPES, shape_value
from .kinematics import CAGE, as_profile, cage_speed, defect_frequencies, slip_deviations
from .load_distribution import linearised_rotor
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
# The compiled kernel. Its inputs, grouped:
#   Angles   base (Z,) ball offsets; table (S, 4, steps): the angles of the speed profile (rows fixed,
#            shaft, spin, cage) at t (S = 1), and for RK4 also at t + dt/2 and t + dt (S = 3)
#   Rotor    mass M, damping C, limit of |x|, |y| beyond which the run has diverged
#   Cases    load W, stiffness K, clearance gamma: (B,)
#   Defects  one row per distinct defect set of the batch (cases with the same defects share a row):
#            (G, J) position, angular width, depth, shape code, frame row, ball (-1: a race defect;
#            a ball defect takes one slot per race contact); races (G,): how many of a set's slots
#            lie on a race (they come first); direction (G, J): +1 / -1, the sense in which balls run
#            through a race defect; group (B,): each case's row
#   Record   every, slot (where each of x, y, vx, vy, ax, ay goes, -1: not kept), out (kept, B, n_out)
#   Status   bad (B,) the step a case diverged at, stop (1,) set when any did
# ----------------------------------------------------------------------------------------------
Angles = namedtuple("Angles", "base table")
Rotor = namedtuple("Rotor", "mass damping limit")
Cases = namedtuple("Cases", "load stiffness clearance")
Defects = namedtuple("Defects", "position width depth shape frame ball races direction group")
Record = namedtuple("Record", "every slot out")
Status = namedtuple("Status", "bad stop")
Angles.__doc__ = "The kernel's angles: ``base`` (Z,) the balls' offsets [rad] and ``table`` (S, 4, steps) the speed profile's fixed, shaft, spin and cage angles [rad] at t (and, for RK4, at t + dt/2 and t + dt)."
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


#: Chunks of at least this many cases run case-innermost (vectorised over cases); smaller ones case
#: by case, where the state stays in registers. Both do the same arithmetic (tested to the bit).
BATCH_MIN = 8


@numba.njit(cache=True)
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
        rel = phis[j] - _TWO_PI * math.floor(phis[j] / _TWO_PI)
        if rel < w:
            bacc[df.ball[g, j]] += df.depth[g, j] * shape_value(df.shape[g, j], rel / w)
    for i in range(bacc.shape[0]):
        gaps[st, i] += bacc[i]


@numba.njit(cache=True, inline="always")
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
            rel -= _TWO_PI * math.floor(rel / _TWO_PI)
            if rel < df.width[g, j]:
                acc += df.depth[g, j] * shape_value(df.shape[g, j], rel / df.width[g, j])
        gaps[st, i] = clearance + acc


@numba.njit(cache=True, inline="always")
def _accel(x, y, vx, vy, c, s, gaps, st, W, C, invM, K):
    """Eqs. (10)-(11) solved for the accelerations of one case at stage st."""
    fx, fy = ball_forces(x, y, c, s, K, gaps, st)
    return (W - C * vx - fx) * invM, (-C * vy - fy) * invM


@numba.njit(cache=True)
def _angles(table, base, r, th, c, s):
    """The ball angles of every stage at step r, their cosines and sines (shared by all cases).

    A table with more than 4 rows carries each ball's slip deviation in rows 4.. (added to its
    kinematic angle); without slip the table has 4 rows and the angles are those of the paper.
    """
    slip = table.shape[1] > CAGE + 1
    for st in range(table.shape[0]):
        cage = table[st, CAGE, r]
        for i in range(base.shape[0]):
            th[st, i] = cage + base[i]
            if slip:
                th[st, i] += table[st, CAGE + 1 + i, r]
            c[st, i] = math.cos(th[st, i])
            s[st, i] = math.sin(th[st, i])


@numba.njit(cache=True)
def _integrate_one_by_one(lo, hi, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over the steps k0..k1-1, case by case within each step (small chunks).

    Records sample k, then steps if k < n_steps. state: (B, 4) x, y, vx, vy, updated in place. A
    case that leaves the physical range gets its step in status.bad[b] and sets status.stop[0],
    which ends every chunk at once.
    """
    base = ang.base
    table = ang.table
    Z = base.shape[0]
    S = table.shape[0]
    th = np.empty((S, Z))
    c = np.empty((S, Z))
    s = np.empty((S, Z))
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
    for k in range(k0, k1):
        if stop[0]:
            return
        r = k - k0
        _angles(table, base, r, th, c, s)
        record = k % every == 0
        j = k // every
        for b in range(lo, hi):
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
            if R < J:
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
                    if R < J:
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


@numba.njit(cache=True)
def _accelerations(W, C, invM, vx, vy, fx, fy, ax, ay):
    """Eqs. (10)-(11) solved for the accelerations of every case of a batch: (W - C v - F) / M."""
    for b in range(W.shape[0]):
        ax[b] = (W[b] - C * vx[b] - fx[b]) * invM
        ay[b] = (-C * vy[b] - fy[b]) * invM


@numba.njit(cache=True)
def _batch_gaps(df, one_set, grp, table, st, r, th, phis, dr, bacc, scratch, clearance, G):
    """G[st, i, b] = (gamma_b + race Deltas) + ball Deltas for every case b of the chunk.

    When every case of the chunk has the same defects (``one_set``), the Deltas are computed once
    (:func:`_gaps` with gamma = 0, then :func:`_ball_defect_gaps` on zeros) and spread over the
    cases; otherwise case by case, as :func:`_integrate_one_by_one` does.
    """
    J = df.position.shape[1]
    Z = G.shape[1]
    n = G.shape[2]
    if one_set:
        g = grp[0]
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
    else:
        for b in range(n):
            g = grp[b]
            _gaps(df, g, table, st, r, th, clearance[b], phis, scratch)
            if df.races[g] < J:
                _ball_defect_gaps(df, g, st, df.races[g], phis, bacc, scratch)
            for i in range(Z):
                G[st, i, b] = scratch[st, i]


@numba.njit(cache=True)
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


@numba.njit(cache=True)
def _flush(out, slot, lo, j0, count, tile):
    """out[slot[q], lo + b, j0 : j0 + count] = tile[q, b, :count] for every kept output q."""
    for q in range(6):
        row = slot[q]
        if row >= 0:
            for b in range(tile.shape[1]):
                for t in range(count):
                    out[row, lo + b, j0 + t] = tile[q, b, t]


@numba.njit(cache=True)
def _integrate_batch(lo, hi, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over the steps k0..k1-1, case innermost (:func:`_integrate_one_by_one`'s work).

    Each step runs in passes over the chunk: the Delta of each distinct defect set (they depend on
    time, not on the state: cases with the same defects share them), the contact forces of every
    case (:func:`~bearingmodel.model.contact.ball_forces_batch`, vectorised over cases), the accelerations,
    the update. Every case's arithmetic is that of :func:`_integrate_one_by_one`.
    """
    base = ang.base
    table = ang.table
    Z = base.shape[0]
    S = table.shape[0]
    n = hi - lo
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
    phis = np.empty(df.position.shape[1])
    invM = 1.0 / rotor.mass
    C = rotor.damping
    limit = rotor.limit
    slot = rec.slot
    out = rec.out
    every = rec.every
    bad, stop = status.bad, status.stop
    v_limit = 1e3 * limit / dt
    tile = np.empty((6, hi - lo, TILE))
    n_tile = 0
    j0 = 0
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
    for k in range(k0, k1):
        if stop[0]:
            return
        r = k - k0
        _angles(table, base, r, th, c, s)
        _batch_gaps(df, one_set, grp, table, 0, r, th, phis, dr, bacc, scratch, gap, G)
        ball_forces_batch(x, y, c, s, K, G, 0, fx, fy)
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
                _batch_gaps(df, one_set, grp, table, st, r, th, phis, dr, bacc, scratch, gap, G)
            h2 = 0.5 * dt
            _rk_stage(h2, x, y, vx, vy, vx, vy, ax, ay, xs, ys, vx2, vy2)
            ball_forces_batch(xs, ys, c, s, K, G, 1, fx, fy)
            _accelerations(W, C, invM, vx2, vy2, fx, fy, ax2, ay2)
            _rk_stage(h2, x, y, vx, vy, vx2, vy2, ax2, ay2, xs, ys, vx3, vy3)
            ball_forces_batch(xs, ys, c, s, K, G, 1, fx, fy)
            _accelerations(W, C, invM, vx3, vy3, fx, fy, ax3, ay3)
            _rk_stage(dt, x, y, vx, vy, vx3, vy3, ax3, ay3, xs, ys, vx4, vy4)
            ball_forces_batch(xs, ys, c, s, K, G, 2, fx, fy)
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


@numba.njit(cache=True, nogil=True)
def _integrate_cases(lo, hi, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status):
    """Cases lo..hi-1 over steps k0..k1-1: case innermost for chunks of BATCH_MIN cases or more."""
    if hi - lo >= BATCH_MIN:
        _integrate_batch(lo, hi, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status)
    else:
        _integrate_one_by_one(lo, hi, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status)


@numba.njit(cache=True, parallel=True)
def _integrate(n_chunks, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status):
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
    # unused slots: zero width (no ball is ever inside, so nothing divides by it) and zero depth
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


def _angle_table(bearing, profile, slip, seed, t):
    """The kernel's angle table at the times ``t``: (4, T) without slip, (4 + Z, T) with it."""
    table = profile.angles(bearing, t)
    if slip == 0.0:
        return table
    return np.concatenate([table, slip_deviations(bearing, slip, seed, table[CAGE])])


def _run_group(
    rig, cases, profile, slip, seed, K0, method, n_steps, dt, theta0, x0, y0, v0, every, slot, n_kept, n_out, limit
):
    """Integrate the ``cases`` that share one speed profile and one slip; returns (out, bad steps, case arrays)."""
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
    status = Status(np.full(B, -1, dtype=np.int64), np.zeros(1, dtype=np.int64))
    rotor = Rotor(float(rig.mass), float(rig.damping), limit)
    n_chunks = min(B, numba.get_num_threads())
    for k0 in range(0, n_steps + 1, BLOCK):
        k1 = min(k0 + BLOCK, n_steps + 1)
        t = np.arange(k0, k1) * dt
        if method == INTEGRATORS["rk4"]:
            table = np.stack([_angle_table(bearing, profile, slip, seed, tt) for tt in (t, t + 0.5 * dt, t + dt)])
        else:
            table = _angle_table(bearing, profile, slip, seed, t)[None]
        ang = Angles(base, table)
        if n_chunks == 1:  # the same arithmetic without the threading layer (safe from several Python threads)
            _integrate_cases(0, B, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status)
        else:
            _integrate(n_chunks, method, k0, k1, n_steps, dt, ang, rotor, cs, df, rec, state, status)
        if status.stop[0]:
            break
    return rec.out, status.bad, cs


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
    # Cases with the same speed profile share the ball angles; with slip each seed has its own.
    groups = {}
    for i, (p, c) in enumerate(zip(profiles, cases)):
        groups.setdefault((p, c.slip, c.seed if c.slip else 0), []).append(i)
    store = None
    for (p, slip, seed), idx in groups.items():
        sub = [cases[i] for i in idx]
        out, bad, cs = _run_group(
            rig, sub, p, slip, seed, K0, method, n_steps, dt, theta0, x0, y0, v0, every, slot, len(kept), n_out, limit
        )
        if np.any(bad >= 0):
            _diverged(rig, sub, idx, bad, cs, integrator, dt, limit, n_steps)
        if len(groups) == 1:
            store = out
        else:
            if store is None:
                store = np.zeros((len(kept), len(cases), n_out))
            store[:, idx] = out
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
