"""Equations of motion of the 2-DOF rotor and their time integration (paper Eqs. 5b, 6b, 10, 11).

    M x'' + C x' + sum_i K <x cos th_i + y sin th_i - (gamma + Delta_i)>_+^(3/2) cos th_i = W   (10)
    M y'' + C y' + sum_i K <x cos th_i + y sin th_i - (gamma + Delta_i)>_+^(3/2) sin th_i = 0   (11)

with the ball angles th_i(t) = omega_c t + 2 pi (i-1)/Z + theta_0, <.>_+ the positive part (a ball
in the clearance carries no load) and Delta_i the additional deflection of every defect the ball is
in (Section 2.3, :mod:`bearingmodel.defects`). Initial conditions x = y = 1e-6 m at rest (Section 3.1).

Integrators (``integrator=``):

* ``"semi-implicit"`` (default): symplectic Euler-Cromer, v_{k+1} = v_k + dt a(x_k, v_k, t_k), then
  x_{k+1} = x_k + dt v_{k+1}; first order, stable at the paper's step 1.745e-5 s. The paper says
  "Euler's method"; only this form of it is stable here (notebook 04).
* ``"forward"``: the literal explicit Euler, x_{k+1} = x_k + dt v_k, v_{k+1} = v_k + dt a_k. Its
  amplification per step exceeds 1 unless dt < 2 zeta / omega_n = C / k_lin; at the paper's step it
  grows without bound, and the run stops with :class:`IntegrationDiverged`.
* ``"rk4"``: classical fourth-order Runge-Kutta, the accurate reference at small steps.

One call integrates a batch of cases (loads, clearances, stiffnesses, defect sets) at once: the
ball kinematics are shared, the per-case arithmetic runs in a compiled loop (numba).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba
import numpy as np

from .bearing import Rig
from .contact import PAPER_K
from .defects import SHAPES, Defect
from .kinematics import cage_speed, defect_frequencies
from .load_distribution import linear_stiffness
from ._checks import check_choice, check_int, check_positive, check_real

#: The paper's time step: 0.1 degree of cage rotation at omega_c = 100 rad/s (Section 3.1) [s].
PAPER_DT = 1.745e-5
#: Initial displacement of the rotor in X and Y (Section 3.1) [m].
PAPER_X0 = 1e-6

INTEGRATORS = {"semi-implicit": 0, "forward": 1, "rk4": 2}
OUTPUTS = ("x", "y", "vx", "vy", "ax", "ay")


class IntegrationDiverged(RuntimeError):
    """The integration left the physical range: the step is too large for the integrator."""


@dataclass(frozen=True)
class Case:
    """One simulated case. ``None`` fields take the rig's or the call's value.

    ``load`` W [N]; ``defects`` a tuple of :class:`~bearingmodel.defects.Defect`; ``clearance``
    gamma [m]; ``stiffness`` K [N/m^1.5].
    """

    load: float | None = None
    defects: tuple[Defect, ...] = ()
    clearance: float | None = None
    stiffness: float | None = None
    label: str = ""

    def __post_init__(self):
        if self.load is not None:
            check_real("load", self.load, lo=0.0, unit=" N")
        if self.clearance is not None:
            check_real("clearance", self.clearance, lo=0.0, unit=" m")
        if self.stiffness is not None:
            check_positive("stiffness", self.stiffness, " N/m^1.5")
        if isinstance(self.defects, Defect):
            object.__setattr__(self, "defects", (self.defects,))
        object.__setattr__(self, "defects", tuple(self.defects))
        for d in self.defects:
            if not isinstance(d, Defect):
                raise ValueError(f"defects must hold Defect objects; got {type(d).__name__}")


@dataclass(frozen=True)
class Result:
    """Time histories of a batch of cases: arrays of shape (cases, samples), SI units.

    Outputs not asked for (``outputs=``) are ``None``. ``t`` holds the sample times [s].
    """

    t: np.ndarray
    cases: tuple[Case, ...]
    dt: float
    integrator: str
    x: np.ndarray | None = None
    y: np.ndarray | None = None
    vx: np.ndarray | None = None
    vy: np.ndarray | None = None
    ax: np.ndarray | None = None
    ay: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @property
    def sample_rate(self) -> float:
        return 1.0 / (self.t[1] - self.t[0])

    def outputs(self) -> list[str]:
        return [k for k in OUTPUTS if getattr(self, k) is not None]

    def case(self, i: int) -> "Result":
        """The ``i``-th case alone (arrays of shape (1, samples))."""
        i = check_int("case index", i, lo=-len(self.cases), hi=len(self.cases) - 1) % len(self.cases)
        arrays = {k: getattr(self, k)[i:i + 1] for k in self.outputs()}
        return Result(t=self.t, cases=(self.cases[i],), dt=self.dt, integrator=self.integrator,
                      info=self.info, **arrays)

    def after(self, t_discard: float) -> "Result":
        """Drop the start-up transient: samples with t >= ``t_discard`` [s]."""
        t0 = check_real("t_discard", t_discard, lo=0.0, hi=float(self.t[-1]), hi_open=True, unit=" s")
        keep = self.t >= t0 - 1e-12 * max(1.0, t0)
        arrays = {k: getattr(self, k)[:, keep] for k in self.outputs()}
        return Result(t=self.t[keep], cases=self.cases, dt=self.dt, integrator=self.integrator,
                      info=self.info, **arrays)

    def to_dataframe(self):
        """Long table: one row per case and sample, columns case, label, t and the outputs."""
        import pandas as pd

        n, m = len(self.cases), len(self.t)
        data = {"case": np.repeat(np.arange(n), m),
                "label": np.repeat([c.label for c in self.cases], m),
                "t": np.tile(self.t, n)}
        for k in self.outputs():
            data[k] = getattr(self, k).ravel()
        return pd.DataFrame(data)


# ----------------------------------------------------------------------------------------------
# The compiled kernel
# ----------------------------------------------------------------------------------------------
_TWO_PI = 2.0 * math.pi


@numba.njit(cache=True, inline="always")
def _shape(code, u):
    if code == 0:
        return -4.0 * u * u * u + 6.0 * u * u - 1.0
    if code == 1:
        return 1.0
    if code == 2:
        return 1.0 - abs(2.0 * u - 1.0)
    if code == 3:
        return math.sin(math.pi * u)
    return 4.0 * u * u * u - 6.0 * u * u + 1.0


@numba.njit(cache=True, inline="always")
def _force(x, y, th, c, s, K, gap, dpos, dphi, damp, dshape):
    """Eqs. (6c)-(6d): total ball-contact force on the rotor (one case)."""
    fx = 0.0
    fy = 0.0
    for i in range(th.shape[0]):
        g = gap
        for j in range(dpos.shape[0]):
            rel = th[i] - dpos[j]
            rel -= _TWO_PI * math.floor(rel / _TWO_PI)
            if rel < dphi[j]:
                g += damp[j] * _shape(dshape[j], rel / dphi[j])
        d = x * c[i] + y * s[i] - g
        if d > 0.0:
            f = K * d * math.sqrt(d)
            fx += f * c[i]
            fy += f * s[i]
    return fx, fy


@numba.njit(cache=True, inline="always")
def _accel(x, y, vx, vy, th, c, s, W, C, invM, K, gap, dpos, dphi, damp, dshape):
    """Eqs. (10)-(11) solved for the accelerations of one case."""
    fx, fy = _force(x, y, th, c, s, K, gap, dpos, dphi, damp, dshape)
    return (W - C * vx - fx) * invM, (-C * vy - fy) * invM


@numba.njit(cache=True, inline="always")
def _angles(t, wc, base, th, c, s):
    for i in range(base.shape[0]):
        th[i] = wc * t + base[i]
        c[i] = math.cos(th[i])
        s[i] = math.sin(th[i])


@numba.njit(cache=True)
def _integrate_cases(lo, hi, method, n_steps, dt, wc, base, state, W, M, C, K, gap, dpos, dphi, damp,
                     dshape, every, slot, out, limit, bad, stop):
    """Integrate cases lo..hi-1 over n_steps; record every ``every``-th sample into ``out``.

    state: (B, 4) x, y, vx, vy, updated in place. out: (n_kept, B, n_out); slot[q] is the row of
    output q (x, y, vx, vy, ax, ay) in ``out``, or -1 if it is not kept. A case that leaves the
    physical range gets its step in bad[b] and sets stop[0], which ends every chunk at once.
    The ball kinematics are computed once per step for the whole chunk.
    """
    Z = base.shape[0]
    th = np.empty(Z)
    c = np.empty(Z)
    s = np.empty(Z)
    th2 = np.empty(Z)
    c2 = np.empty(Z)
    s2 = np.empty(Z)
    th3 = np.empty(Z)
    c3 = np.empty(Z)
    s3 = np.empty(Z)
    invM = 1.0 / M
    for k in range(n_steps + 1):
        if stop[0]:
            return
        t = k * dt
        _angles(t, wc, base, th, c, s)
        if method == 2:
            _angles(t + 0.5 * dt, wc, base, th2, c2, s2)
            _angles(t + dt, wc, base, th3, c3, s3)
        rec = k % every == 0
        j = k // every
        for b in range(lo, hi):
            x = state[b, 0]
            y = state[b, 1]
            vx = state[b, 2]
            vy = state[b, 3]
            Kb, gb, pb, wb, hb, sb = K[b], gap[b], dpos[b], dphi[b], damp[b], dshape[b]
            axk, ayk = _accel(x, y, vx, vy, th, c, s, W[b], C, invM, Kb, gb, pb, wb, hb, sb)
            if rec:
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
                h2 = 0.5 * dt
                vx2 = vx + h2 * axk
                vy2 = vy + h2 * ayk
                ax2, ay2 = _accel(x + h2 * vx, y + h2 * vy, vx2, vy2, th2, c2, s2, W[b], C, invM, Kb, gb, pb, wb, hb, sb)
                vx3 = vx + h2 * ax2
                vy3 = vy + h2 * ay2
                ax3, ay3 = _accel(x + h2 * vx2, y + h2 * vy2, vx3, vy3, th2, c2, s2, W[b], C, invM, Kb, gb, pb, wb, hb, sb)
                vx4 = vx + dt * ax3
                vy4 = vy + dt * ay3
                ax4, ay4 = _accel(x + dt * vx3, y + dt * vy3, vx4, vy4, th3, c3, s3, W[b], C, invM, Kb, gb, pb, wb, hb, sb)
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


@numba.njit(cache=True, parallel=True)
def _integrate(n_chunks, method, n_steps, dt, wc, base, state, W, M, C, K, gap, dpos, dphi, damp, dshape,
               every, slot, out, limit, bad, stop):
    """The cases split into ``n_chunks`` contiguous chunks, one per thread (numba prange).

    Every case's arithmetic is the same whatever the chunking, so the results do not depend on the
    number of threads or on how the cases are batched (tested to the bit).
    """
    B = state.shape[0]
    for chunk in numba.prange(n_chunks):
        _integrate_cases(chunk * B // n_chunks, (chunk + 1) * B // n_chunks, method, n_steps, dt, wc, base,
                         state, W, M, C, K, gap, dpos, dphi, damp, dshape, every, slot, out, limit, bad, stop)


# ----------------------------------------------------------------------------------------------
# The Python front
# ----------------------------------------------------------------------------------------------
def stable_step(rig: Rig, integrator: str, stiffness: float = PAPER_K, load: float | None = None,
                clearance: float | None = None) -> float:
    """Estimated largest stable step [s] of ``integrator`` on the rotor linearised at equilibrium.

    With omega_n = sqrt(k_lin/M) and zeta = C/(2 M omega_n): forward Euler needs
    dt < 2 zeta/omega_n (|1 + lambda dt| < 1), semi-implicit Euler dt < 2/omega_n, RK4
    dt < 2.78/omega_n (its stability limit on the imaginary axis). An estimate: the contact is
    stiffer than at equilibrium while a ball crosses a defect.
    """
    check_choice("integrator", integrator, INTEGRATORS)
    W = rig.load if load is None else load
    k = linear_stiffness(rig.bearing, max(W, 1e-3), stiffness, clearance=clearance)
    wn = math.sqrt(k / rig.mass)
    zeta = rig.damping / (2.0 * rig.mass * wn)
    return {"forward": 2.0 * zeta / wn, "semi-implicit": 2.0 / wn, "rk4": 2.78 / wn}[integrator]


def _pack_defects(rig, cases):
    n_def = max([len(c.defects) for c in cases] + [0])
    B = len(cases)
    shape = (B, max(n_def, 1))
    # unused slots: zero depth, and a nonzero angular width so the kernel never divides by zero
    dpos, dphi, damp = np.zeros(shape), np.ones(shape), np.zeros(shape)
    dshape = np.zeros(shape, dtype=np.int64)
    for b, case in enumerate(cases):
        for j, d in enumerate(case.defects):
            d.check_fits(rig.bearing)
            dpos[b, j] = d.position
            dphi[b, j] = d.angular_width(rig.bearing)
            damp[b, j] = d.amplitude(rig.bearing)
            dshape[b, j] = SHAPES[d.shape][0]
    return dpos, dphi, damp, dshape


def simulate(rig: Rig, cases=None, *, t_end: float, dt: float = PAPER_DT, integrator: str = "semi-implicit",
             stiffness: float = PAPER_K, cage_angle: float = 0.0, x0: float = PAPER_X0, y0: float = PAPER_X0,
             outputs=OUTPUTS, every: int = 1) -> Result:
    """Integrate Eqs. (10)-(11) for every case in ``cases`` over [0, ``t_end``] in one call.

    ``cases``: a :class:`Case`, a sequence of them, or None (one healthy case at the rig's load).
    ``stiffness``: K [N/m^1.5] for cases that do not set their own (default: the paper's stated
    value, :data:`~bearingmodel.contact.PAPER_K`). ``cage_angle`` theta_0 [rad]. ``outputs``: which
    of x, y, vx, vy, ax, ay to keep; ``every``: keep every k-th step. Memory is
    len(outputs) x cases x (steps/every + 1) x 8 bytes.

    Raises ValueError for bad input and :class:`IntegrationDiverged` (with the step, the time, the
    case and the estimated stable step) when the solution leaves the physical range.
    """
    if not isinstance(rig, Rig):
        raise ValueError(f"rig must be a Rig (see bearingmodel.load_rig); got {type(rig).__name__}")
    if cases is None:
        cases = (Case(),)
    elif isinstance(cases, Case):
        cases = (cases,)
    cases = tuple(cases)
    if not cases:
        raise ValueError("cases must be a Case or a non-empty sequence of Case objects; got an empty sequence")
    for c in cases:
        if not isinstance(c, Case):
            raise ValueError(f"cases must be a Case or a non-empty sequence of Case objects; got a {type(c).__name__}")
    check_choice("integrator", integrator, INTEGRATORS)
    dt = check_real("dt", dt, lo=0.0, hi=1e-3, lo_open=True, unit=" s")
    freqs = defect_frequencies(rig.bearing, rig.shaft_speed)
    t_end = check_real("t_end", t_end, lo=0.0, hi=3600.0, lo_open=True, unit=" s")
    if t_end < 1.0 / freqs.bpfo:
        raise ValueError(f"t_end = {t_end!r} s is shorter than one ball pass: allowed [1/BPFO = "
                         f"{1.0 / freqs.bpfo:.6g} s, 3600] s for this bearing and speed")
    if t_end < 2 * dt:
        raise ValueError(f"t_end = {t_end!r} s must cover at least two steps of dt = {dt!r} s")
    K0 = check_positive("stiffness", stiffness, " N/m^1.5")
    theta0 = check_real("cage_angle", cage_angle, unit=" rad")
    x0 = check_real("x0", x0, lo=-1e-3, hi=1e-3, unit=" m")
    y0 = check_real("y0", y0, lo=-1e-3, hi=1e-3, unit=" m")
    every = check_int("every", every, lo=1)
    if isinstance(outputs, str):
        outputs = (outputs,)
    outputs = tuple(outputs)
    for o in outputs:
        check_choice("outputs", o, OUTPUTS)
    if not outputs:
        raise ValueError(f"outputs must name at least one of {list(OUTPUTS)}")

    bearing = rig.bearing
    B = len(cases)
    W = np.array([rig.load if c.load is None else c.load for c in cases], float)
    K = np.array([K0 if c.stiffness is None else c.stiffness for c in cases], float)
    gap = np.array([bearing.clearance if c.clearance is None else c.clearance for c in cases], float)
    dpos, dphi, damp, dshape = _pack_defects(rig, cases)

    n_steps = int(round(t_end / dt))
    n_out = n_steps // every + 1
    kept = [o for o in OUTPUTS if o in outputs]
    slot = np.array([kept.index(o) if o in kept else -1 for o in OUTPUTS], dtype=np.int64)
    store = np.zeros((len(kept), B, n_out))
    state = np.empty((B, 4))
    state[:, 0], state[:, 1], state[:, 2:] = x0, y0, 0.0
    wc = cage_speed(bearing, rig.shaft_speed)
    base = theta0 + 2.0 * math.pi * np.arange(bearing.n_balls) / bearing.n_balls
    limit = 0.1 * bearing.ball_diameter
    bad_steps = np.full(B, -1, dtype=np.int64)
    stop = np.zeros(1, dtype=np.int64)
    n_chunks = min(B, numba.get_num_threads())
    _integrate(n_chunks, INTEGRATORS[integrator], n_steps, dt, wc, base, state, W, rig.mass, rig.damping,
               K, gap, dpos, dphi, damp, dshape, every, slot, store, limit, bad_steps, stop)
    if stop[0]:
        bad = int(np.argmin(np.where(bad_steps >= 0, bad_steps, n_steps + 1)))  # the earliest divergence
        step = int(bad_steps[bad])
        case = cases[bad]
        try:
            bound = stable_step(rig, integrator, float(K[bad]), load=float(W[bad]), clearance=float(gap[bad]))
            bound_text = f"the stable step estimated for {integrator!r} on the linearised rotor is {bound:.3g} s"
        except ValueError:
            bound_text = "no stable step could be estimated (no static equilibrium at zero load)"
        raise IntegrationDiverged(
            f"{integrator!r} integration diverged at step {step} (t = {step * dt:.6g} s) in case {bad} "
            f"(load {W[bad]:g} N{', ' + case.label if case.label else ''}): the rotor left |x|, |y| < "
            f"{limit:g} m. dt = {dt:g} s is too large: {bound_text}. Use integrator='semi-implicit' "
            "or a smaller dt.")
    arrays = {o: store[i] for i, o in enumerate(kept)}
    t = np.arange(n_out) * (every * dt)
    info = {"cage_speed": wc, "bpfo": freqs.bpfo, "n_steps": n_steps, "every": every}
    return Result(t=t, cases=cases, dt=dt, integrator=integrator, info=info, **arrays)

