"""Sensitivity to initial conditions: twin runs, the growth of their distance, a Lyapunov estimate.

A bit-for-bit reproducible run hides a fact: in some regimes the model is chaotic, and one run's
amplitude is one draw from a distribution. The check here runs *twins*: the same case from an
initial state perturbed by a tiny amount (or with the cage turned by a tiny angle), and follows
their distance in the state space,

    ``d(t) = sqrt( sum_k ((a_k(t) - b_k(t)) / s_k)^2 )``,

each component k divided by its scale s_k (displacements by the run's own spread, velocities by
that spread times omega_n), so that d is dimensionless and saturates near 1 when the twins are
on the attractor but uncorrelated.

* **Regular**: d(t) stays at the perturbation's scale or decays (a damped linear oscillator; a
  periodic response that attracts its neighbours).
* **Sensitive**: d(t) grows by :data:`~bearingmodel.analysis.chaos.SENSITIVE_GROWTH` or more within the run.

**Finite-time growth** (:func:`~bearingmodel.analysis.chaos.growth_rate`): the slope of ln d(t) over
the window where the twins have left the perturbation's scale (d >
:data:`~bearingmodel.analysis.chaos.WINDOW_LO` d0) and not yet saturated (d <
:data:`~bearingmodel.analysis.chaos.WINDOW_HI`). A rough rate: one pair grows only until it
saturates, and a start-up transient counts as growth.

**Lyapunov exponent** (:func:`~bearingmodel.analysis.chaos.benettin`,
:func:`~bearingmodel.analysis.chaos.lyapunov`): Benettin's method (Benettin et al. 1980, Meccanica
15, 9-20), a reference and a twin renormalised to the perturbation's length after every segment, the
model restarted from the state reached (segments a whole number of steps, the cage angle carried
on). Its standard error treats the segments as independent, which they are not: a lower bound. The
verdict (:func:`~bearingmodel.analysis.chaos.verdict`) is *sensitive* when the exponent lies more
than three such errors above zero, *regular* when more than three below, *marginal* otherwise. For
the periodically forced, damped rotor a regular orbit's exponents are -C/(2M) +- mu (the linearised
equation becomes a Hamiltonian Hill equation once exp(-C t / 2M) is taken out): -C/(2M) when its
linearisation is oscillatory (mu = 0), above it otherwise. Sensitivity to the initial state is not
the only way a response can depend on its start: two attractors can coexist (multistability), and a
perturbation small enough to stay in one basin does not find the other. Larger, varied starts do
(notebook 15).

Checked (tests/test_sensitivity.py) on Ueda's chaotic Duffing oscillator, ``x'' + 0.05 x' + x^3 =
7.5 cos t`` (Ueda 1979, J. Stat. Phys. 20, 181-196), whose largest Lyapunov exponent is 0.0999
(Sprott 2001, *Chaos and Time-Series Analysis*, Oxford, p. 429), and on a damped linear oscillator.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .._checks import check_positive, check_real
from ..model.dynamics import OUTPUTS, PAPER_DT, PAPER_X0, _check_cases, describe, simulate
from ..model.kinematics import ConstantSpeed, as_profile, cage_speed
from ..model.load_distribution import linearised_rotor
from ..model.results import Result, cases_from_dataset

#: Growth of the twins' distance, over the run, beyond which a case is sensitive.
SENSITIVE_GROWTH = 1e3
#: The growth window: from this many times the initial distance ...
WINDOW_LO = 10.0
#: ... to this (dimensionless) distance, a tenth of saturation.
WINDOW_HI = 0.1


def distance(a, b, scales) -> np.ndarray:
    """The twins' distance d(t) of the module docstring, each component divided by its scale.

    ``d(t) = sqrt(sum_k ((a_k(t) - b_k(t)) / s_k)^2)``.

    Parameters
    ----------
    a, b : array_like
        The two runs' states, shape (components, samples) (e.g. x, y [m], vx, vy [m/s]).
    scales : array_like
        The scale of each component, shape (components,) (units of the component).

    Returns
    -------
    numpy.ndarray
        The distance d(t), dimensionless, shape (samples,).

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.analysis.chaos import distance
    >>> a = np.array([[0.0, 1e-6], [0.0, 0.0]])
    >>> b = np.array([[0.0, 4e-6], [4e-3, 4e-3]])
    >>> print(distance(a, b, [1e-6, 1e-3]).tolist())
    [4.0, 5.0]
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    s = np.asarray(scales, float)[:, None]
    return np.sqrt(np.sum(((a - b) / s) ** 2, axis=0))


def _reference(d, d0):
    d = np.asarray(d, float)
    if d0 is not None:
        return check_positive("d0", d0)
    if not np.any(d > 0):
        raise ValueError("the twins never differ: d(t) = 0 throughout (is the perturbation below the rounding?)")
    return float(d[0]) if d[0] > 0 else float(d[d > 0][0])


def growth_rate(t, d, d0: float | None = None, lo: float = WINDOW_LO, hi: float = WINDOW_HI) -> dict:
    """The finite-time growth rate [1/s] of the twins' distance: the slope of ln d by least squares.

    The window is the first passage of d through ``lo d0 < d < hi``: the twins have left the
    perturbation's scale and not yet saturated. A rough rate: one pair grows only until it
    saturates, and a start-up transient counts as growth.

    Parameters
    ----------
    t : array_like
        The sample times [s].
    d : array_like
        The distance d(t) (:func:`~bearingmodel.analysis.chaos.distance`), dimensionless.
    d0 : float, optional
        The reference distance (default d(0), or its first non-zero value).
    lo : float, optional
        The window starts where d exceeds ``lo`` d0 (default :data:`~bearingmodel.analysis.chaos.WINDOW_LO`).
    hi : float, optional
        The window ends where d reaches ``hi`` (default :data:`~bearingmodel.analysis.chaos.WINDOW_HI`).

    Returns
    -------
    dict
        ``rate`` [1/s] (NaN if d never leaves ``lo d0``, no growth, or the window holds fewer than
        10 samples), ``window`` ``(t0, t1)`` [s] and ``growth`` = max d / d0.

    Raises
    ------
    ValueError
        If d is 0 throughout (and no ``d0`` is given).

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.analysis.chaos import growth_rate
    >>> t = np.linspace(0.0, 5.0, 501)
    >>> d = np.minimum(1e-6 * np.exp(4.0 * t), 1.0)  # grows at 4 /s, saturates at 1
    >>> g = growth_rate(t, d)
    >>> print(f"{g['rate']:.3f} {g['growth']:.3g}", [f"{w:.2f}" for w in g["window"]])
    4.000 1e+06 ['0.58', '2.87']
    """
    t, d = np.asarray(t, float), np.asarray(d, float)
    d0 = _reference(d, d0)
    start = np.flatnonzero(d > lo * d0)
    out = {"rate": math.nan, "window": (math.nan, math.nan), "growth": float(d.max() / d0)}
    if start.size == 0:
        return out
    i0 = int(start[0])
    above = np.flatnonzero(d[i0:] >= hi)
    i1 = i0 + int(above[0]) if above.size else d.size
    if i1 - i0 < 10:
        return out
    slope = np.polyfit(t[i0:i1], np.log(d[i0:i1]), 1)[0]
    out.update(rate=float(slope), window=(float(t[i0]), float(t[i1 - 1])))
    return out


def classify(d, d0: float | None = None) -> str:
    """``"sensitive"`` if the twins' distance grew by :data:`SENSITIVE_GROWTH` or more, else ``"regular"``.

    Parameters
    ----------
    d : array_like
        The distance d(t) (:func:`~bearingmodel.analysis.chaos.distance`), dimensionless.
    d0 : float, optional
        The reference distance (default d(0), or its first non-zero value).

    Returns
    -------
    str
        ``"sensitive"`` or ``"regular"``.

    Raises
    ------
    ValueError
        If d is 0 throughout (and no ``d0`` is given).

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.analysis.chaos import classify
    >>> t = np.linspace(0.0, 5.0, 501)
    >>> print(classify(1e-6 * np.exp(4.0 * t)), classify(1e-6 * np.exp(-t)))
    sensitive regular
    """
    d = np.asarray(d, float)
    return "sensitive" if d.max() / _reference(d, d0) >= SENSITIVE_GROWTH else "regular"


def _scales(rig, case, x, y, stiffness=None) -> np.ndarray:
    """The scales of :func:`distance` for x, y, vx, vy: the larger spread of ``x``, ``y`` (a settled
    stretch of the base run), and that times omega_n of the rotor linearised at the case's load and
    stiffness (the case's, else the call's ``stiffness``, else the bearing's)."""

    spread = max(float(np.std(x)), float(np.std(y)), 1e-12)
    load = max(rig.load if case.load is None else case.load, 1e-3)
    wn = linearised_rotor(rig, load, stiffness if case.stiffness is None else case.stiffness).omega_n
    return np.array([spread, spread, spread * wn, spread * wn])


def _twins(rig, cases, *, t_end, eps, t_settle, t_ref, simulate_kwargs, base=None):
    """The shared core of :func:`twin_runs` and :func:`check`: every case of ``cases`` and its
    state twin (x0 times 1 + ``eps``) in one batched call, the cage twins (the cage turned by
    ``eps`` rad) in a second; with ``base`` (the cases' own run, checked by
    :func:`~bearingmodel.analysis.chaos._base_mismatch`) only the twins are run. Returns the base
    Result and, per twin, d(t) of every case (rows) and
    its d0 = d(``t_ref``)."""

    eps = check_real("eps", eps, lo=0.0, hi=1e-3, lo_open=True)
    t_end = check_positive("t_end", t_end, " s")
    kw = dict(simulate_kwargs)
    x0_call = kw.pop("x0", PAPER_X0)
    theta0 = kw.pop("cage_angle", 0.0)
    outputs = ("x", "y", "vx", "vy")
    kw["outputs"] = outputs
    # each case's own start (its x0, else the call's), the twins' perturbed from it
    starts = [x0_call if c.x0 is None else c.x0 for c in cases]
    base_cases = [replace(c, x0=x) for c, x in zip(cases, starts)]
    # relative to the start; from a start at rest (x0 = 0), eps of the paper's start
    state_twins = [replace(c, x0=x * (1 + eps) if x else eps * PAPER_X0) for c, x in zip(cases, starts)]
    n = len(cases)
    if base is None:
        both = simulate(rig, base_cases + state_twins, t_end=t_end, cage_angle=theta0, **kw)
        base, j0 = both._subset(np.arange(n)), n
    else:  # the kernel does each case's arithmetic independently of the batch: the same base run
        both, j0 = simulate(rig, state_twins, t_end=t_end, cage_angle=theta0, **kw), 0
    cage = simulate(rig, base_cases, t_end=t_end, cage_angle=theta0 + eps, **kw)
    keep = base.t >= t_settle
    i_ref = int(np.searchsorted(base.t, t_ref))
    d = {"state": np.empty((n, base.t.size)), "cage": np.empty((n, base.t.size))}
    d0 = {"state": np.empty(n), "cage": np.empty(n)}
    for i, c in enumerate(base_cases):
        scales = _scales(rig, c, base.x[i][keep], base.y[i][keep], kw.get("stiffness"))
        a = np.stack([getattr(base, k)[i] for k in outputs])
        for name, run, j in (("state", both, j0 + i), ("cage", cage, i)):
            d[name][i] = distance(a, np.stack([getattr(run, k)[j] for k in outputs]), scales)
            d0[name][i] = d[name][i, i_ref]
            if not d0[name][i] > 0:
                raise ValueError(
                    f"the {name} twin of case {i} equals the base run at t_ref = {t_ref} s: eps = {eps!r} is below "
                    "the rounding"
                )
    return base, d, d0


def twin_runs(
    rig, case, *, t_end: float, eps: float = 1e-9, t_settle: float = 0.0, t_ref: float = 0.01, **simulate_kwargs
) -> dict:
    """Run ``case`` of ``rig`` and its twins, and follow their distance.

    The twins: the initial displacement x0 times (1 + ``eps``) (from a start at rest, ``eps`` times
    the paper's start), and the cage turned by ``eps`` rad. The base run and its state twin run in
    one batched call, the cage twin in another. Scales: x, y by the base run's spread after
    ``t_settle``, vx, vy by that spread times omega_n of the rotor linearised at the case's load.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    case : bearingmodel.model.case.Case
        The case.
    t_end : float
        The simulated time [s].
    eps : float, optional
        The relative perturbation of x0, and the cage twin's angle [rad], in (0, 1e-3] (default 1e-9).
    t_settle : float, optional
        Where the base run's spread is taken from [s] (default 0).
    t_ref : float, optional
        The time of the reference distance d0 = d(``t_ref``) [s] (default 0.01): the cage twin
        starts from the same state, so its distance is 0 until the first ball moves.
    **simulate_kwargs
        Further arguments of :func:`~bearingmodel.model.dynamics.simulate` (dt, x0, cage_angle, ...).

    Returns
    -------
    dict
        Per twin, ``"state"`` and ``"cage"``: ``t`` the time [s], ``d`` d(t), ``d0``, ``verdict``
        (:func:`~bearingmodel.analysis.chaos.classify` of d after ``t_ref``) and the
        :func:`~bearingmodel.analysis.chaos.growth_rate` entries ``rate`` [1/s], ``window`` [s] and
        ``growth``.

    Raises
    ------
    ValueError
        If ``eps`` is out of range, or a twin equals the base run at ``t_ref`` (``eps`` below the
        rounding).

    See Also
    --------
    bearingmodel.analysis.chaos.check : The same check for many cases.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import twin_runs
    >>> twins = twin_runs(bm.load_rig(), bm.Case(), t_end=0.05)
    >>> print(twins["state"]["verdict"], twins["cage"]["verdict"], f"{twins['state']['growth']:.3g}")
    regular regular 1.26
    """
    base, d, d0 = _twins(
        rig, [case], t_end=t_end, eps=eps, t_settle=t_settle, t_ref=t_ref, simulate_kwargs=simulate_kwargs
    )
    return {
        name: {
            "t": base.t,
            "d": d[name][0],
            "d0": float(d0[name][0]),
            "verdict": classify(d[name][0][base.t >= t_ref], d0[name][0]),  # as check: growth after t_ref
            **growth_rate(base.t, d[name][0], d0[name][0]),
        }
        for name in ("state", "cage")
    }


#: Cases whose twins :func:`check` runs in one pair of calls: it keeps four outputs of three runs
#: of each over the whole run (at the paper's step, 2 s: about 11 MB a case), so a study of a
#: hundred cases runs in chunks.
CHECK_CHUNK = 32


def _base_mismatch(base, rig, cases, t_end, simulate_kwargs) -> str | None:
    """Why ``base`` is not the run :func:`check` would make of ``cases`` (None if it is): its rig,
    cases, sample times, step, integrator and settings must be those of
    ``simulate(rig, cases, t_end=t_end, **simulate_kwargs)``, with x, y, vx, vy kept."""

    if not isinstance(base, Result):
        return f"base must be a Result of simulate; got {type(base).__name__}"
    missing = [o for o in ("x", "y", "vx", "vy") if getattr(base, o) is None]
    if missing:
        return f"base lacks the outputs {missing} the twins are compared on"
    kw = {k: v for k, v in simulate_kwargs.items() if k != "outputs"}
    would = describe(rig, list(cases), t_end=t_end, **kw)
    try:
        checks = {
            "rig": base.rig == rig,
            "cases": tuple(base.cases) == tuple(would.cases),
            "t": np.array_equal(base.t, would.t),
            "dt": base.dt == would.dt,
            "integrator": base.integrator == would.integrator,
            **{f"info[{k!r}]": bool(base.info.get(k) == v) for k, v in would.info.items()},
        }
    except (ValueError, TypeError) as e:  # settings that do not compare (arrays inside): not reused
        return f"base's settings cannot be compared with the call's ({e})"
    bad = [k for k, ok in checks.items() if not ok]
    return f"base was not run with the call's settings: {', '.join(bad)} differ" if bad else None


def check(
    rig,
    cases,
    *,
    t_end: float,
    eps: float = 1e-9,
    t_settle: float = 0.0,
    t_ref: float = 0.01,
    base=None,
    **simulate_kwargs,
):
    """The twin check of :func:`~bearingmodel.analysis.chaos.twin_runs` for many cases at once.

    Per chunk of :data:`~bearingmodel.analysis.chaos.CHECK_CHUNK` cases, the cases and their state
    twins run in one batched call, the cage twins in another (the kernel does each case's arithmetic
    independently of the batch, so each verdict is the one
    :func:`~bearingmodel.analysis.chaos.twin_runs` gives). A case is *sensitive* if either twin grew
    by :data:`~bearingmodel.analysis.chaos.SENSITIVE_GROWTH` or more after ``t_ref``, else
    *regular*.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    cases : sequence of bearingmodel.model.case.Case or xarray.Dataset
        The cases, or a Dataset of :func:`~bearingmodel.analysis.sweeps.sweep` (its cases rebuilt).
    t_end : float
        The simulated time [s].
    eps : float, optional
        The relative perturbation of x0, and the cage twin's angle [rad] (default 1e-9).
    t_settle : float, optional
        Where each base run's spread is taken from [s] (default 0).
    t_ref : float, optional
        The time of the reference distance [s] (default 0.01).
    base : bearingmodel.model.results.Result, optional
        The result of ``simulate(rig, cases, t_end=t_end, **simulate_kwargs)`` already at hand (with
        x, y, vx, vy): then only the twins are run, a third less work, and the verdicts are the same
        to the bit.
    **simulate_kwargs
        Further arguments of :func:`~bearingmodel.model.dynamics.simulate`.

    Returns
    -------
    pandas.DataFrame
        One row per case, in order: ``label``, ``growth_state`` and ``growth_cage`` (max d / d0 of
        each twin) and ``verdict``.

    Raises
    ------
    ValueError
        For a ``base`` of other settings (naming them), or as :func:`~bearingmodel.analysis.chaos.twin_runs`.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import check
    >>> cases = [bm.Case(load=424.0, label="a"), bm.Case(load=636.0, label="b")]
    >>> table = check(bm.load_rig(), cases, t_end=0.05)
    >>> print(table["label"].tolist(), table["verdict"].tolist())
    ['a', 'b'] ['regular', 'regular']
    """
    import pandas as pd

    if hasattr(cases, "data_vars"):
        cases = cases_from_dataset(cases)
    cases = list(_check_cases(cases))
    if base is not None:
        why = _base_mismatch(base, rig, cases, t_end, simulate_kwargs)
        if why:
            raise ValueError(why)
    g = {"state": [], "cage": []}
    for k in range(0, len(cases), CHECK_CHUNK):  # memory: the twins' states of a chunk at a time
        rows = np.arange(k, min(k + CHECK_CHUNK, len(cases)))
        run, d, d0 = _twins(
            rig,
            cases[k : k + CHECK_CHUNK],
            t_end=t_end,
            eps=eps,
            t_settle=t_settle,
            t_ref=t_ref,
            simulate_kwargs=simulate_kwargs,
            base=None if base is None else base._subset(rows),
        )
        for name in g:
            g[name].append(d[name][:, run.t >= t_ref].max(axis=1) / d0[name])
    g = {name: np.concatenate(v) for name, v in g.items()}
    # classify's rule, for all cases at once: either twin grew by SENSITIVE_GROWTH after t_ref
    verdicts = np.where(np.maximum(g["state"], g["cage"]) >= SENSITIVE_GROWTH, "sensitive", "regular")
    return pd.DataFrame(
        {"label": [c.label for c in cases], "growth_state": g["state"], "growth_cage": g["cage"], "verdict": verdicts}
    )


def benettin(advance, state, perturbation, segment: float, n_segments: int, scales) -> dict:
    """The largest Lyapunov exponent [1/s] by Benettin's method (Benettin et al. 1980 [1]_).

    A reference trajectory and a twin ``perturbation`` away (in the ``scales`` of
    :func:`~bearingmodel.analysis.chaos.distance`) are advanced ``segment`` at a time, and the twin
    brought back to the perturbation's length along its new direction after each segment; the
    exponent is the mean of ``ln(d_k / d_0) / segment``.

    Parameters
    ----------
    advance : callable
        ``advance(state, k) -> state``: the state after segment ``k`` (k its index, from 0).
    state : array_like
        The reference's initial state.
    perturbation : array_like
        The twin's initial offset from it, non-zero.
    segment : float
        The time one call of ``advance`` covers [s].
    n_segments : int
        The number of segments.
    scales : array_like
        The scale of each component of the state.

    Returns
    -------
    dict
        ``rate`` the exponent [1/s], ``stderr`` its standard error over the segments [1/s] (they are
        correlated: a lower bound) and ``rates`` the per-segment rates [1/s].

    Raises
    ------
    ValueError
        If ``perturbation`` is zero or the twins meet (the perturbation is below the rounding).

    References
    ----------
    .. [1] G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, "Lyapunov characteristic exponents
       for smooth dynamical systems and for Hamiltonian systems; a method for computing all of them",
       Meccanica 15 (1980) 9-20.

    Examples
    --------
    A linear map that doubles one direction and halves the other, every 0.5 s: the largest
    exponent is ln 2 / 0.5.

    >>> import numpy as np
    >>> from bearingmodel.analysis.chaos import benettin
    >>> A = np.array([[2.0, 0.0], [0.0, 0.5]])
    >>> out = benettin(lambda s, k: A @ s, [1.0, 1.0], [1e-6, 1e-6], 0.5, 20, [1.0, 1.0])
    >>> print(f"{out['rate']:.4f} {out['rates'][-1]:.4f} {np.log(2) / 0.5:.4f}")
    1.3516 1.3863 1.3863
    """
    s = np.asarray(scales, float)
    ref = np.asarray(state, float)
    twin = ref + np.asarray(perturbation, float)
    d0 = float(np.sqrt(np.sum(((twin - ref) / s) ** 2)))
    if not d0 > 0:
        raise ValueError("perturbation must be non-zero")
    rates = []
    for k in range(n_segments):
        ref_next, twin_next = advance(ref, k), advance(twin, k)
        d = float(np.sqrt(np.sum(((twin_next - ref_next) / s) ** 2)))
        if not d > 0:
            raise ValueError(f"the twins met in segment {k}: the perturbation is below the rounding")
        rates.append(math.log(d / d0) / segment)
        ref, twin = ref_next, ref_next + (twin_next - ref_next) * (d0 / d)
    rates = np.array(rates)
    return {"rate": float(rates.mean()), "stderr": float(rates.std(ddof=1) / math.sqrt(rates.size)), "rates": rates}


def verdict(rate: float, stderr: float) -> str:
    """``"sensitive"`` (rate > 3 stderr), ``"regular"`` (rate < -3 stderr) or ``"marginal"``.

    Parameters
    ----------
    rate : float
        A Lyapunov exponent [1/s].
    stderr : float
        Its standard error [1/s].

    Returns
    -------
    str
        The verdict.

    Examples
    --------
    >>> from bearingmodel.analysis.chaos import verdict
    >>> print(verdict(5.0, 1.0), verdict(-5.0, 1.0), verdict(1.0, 1.0))
    sensitive regular marginal
    """
    if rate - 3 * stderr > 0:
        return "sensitive"
    return "regular" if rate + 3 * stderr < 0 else "marginal"


#: Segments left out of the exponent's mean while the twin turns into the growing direction.
ALIGN_SEGMENTS = 3


def lyapunov(
    rig, case, *, t_settle: float, segment: float, n_segments: int, eps: float = 1e-6, **simulate_kwargs
) -> dict:
    """:func:`~bearingmodel.analysis.chaos.benettin` on the bearing model, after ``t_settle`` [s] of settling.

    Each segment is a :func:`~bearingmodel.model.dynamics.simulate` call from the state reached,
    with the cage angle carried on (the balls continue where they were); ``t_settle`` and
    ``segment`` are rounded to whole numbers of steps (``segment`` at least 2), so that each
    restart's cage angle is the state's own. Only cases whose ball angles are the cage's alone can
    be restarted that way: constant speed, no slip, healthy or outer-race defects (a defect that
    turns with the shaft or a ball would need those angles carried too). The perturbation: ``eps``
    times the settled spread of x (over the second half of the settling), along x; scales as in
    :func:`~bearingmodel.analysis.chaos.twin_runs`. The first
    :data:`~bearingmodel.analysis.chaos.ALIGN_SEGMENTS` segments, while the twin turns into the
    growing direction, are left out of the exponent's mean.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    case : bearingmodel.model.case.Case
        The case: constant speed, no slip, no defects other than outer-race ones.
    t_settle : float
        The settling time before the first segment [s].
    segment : float
        The length of a segment [s].
    n_segments : int
        The number of segments, more than ``ALIGN_SEGMENTS + 2``.
    eps : float, optional
        The perturbation, relative to the settled spread of x (default 1e-6).
    **simulate_kwargs
        Further arguments of :func:`~bearingmodel.model.dynamics.simulate` (dt, cage_angle, ...).

    Returns
    -------
    dict
        The entries of :func:`~bearingmodel.analysis.chaos.benettin` (``rate`` and ``stderr`` [1/s]
        over the segments kept, ``rates`` of all), ``segment`` [s], ``scales`` and ``verdict``
        (:func:`~bearingmodel.analysis.chaos.verdict`).

    Raises
    ------
    ValueError
        For a case that cannot be restarted (use :func:`~bearingmodel.analysis.chaos.twin_runs`), or too few segments.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import lyapunov
    >>> out = lyapunov(bm.load_rig(), bm.Case(), t_settle=0.02, segment=0.01, n_segments=6)
    >>> print(out["verdict"], out["rates"].size, f"{out['segment'] * 1e3:.4f}")
    regular 6 9.9989
    >>> print(f"{out['rate']:.1f}")  # -C/(2M) = -25 /s for a regular orbit, or above it
    -18.4
    """

    profile = as_profile(rig.shaft_speed if case.speed is None else case.speed)
    if not isinstance(profile, ConstantSpeed) or case.slip or any(d.location != "outer" for d in case.defects):
        raise ValueError(
            "lyapunov restarts the model segment by segment and carries only the cage angle on: it needs a "
            "constant speed, no slip and outer-race defects (or none); use twin_runs for other cases"
        )

    theta0 = simulate_kwargs.pop("cage_angle", 0.0)
    dt = simulate_kwargs.get("dt", PAPER_DT)
    # whole numbers of steps, so that each restart's cage angle is the state's own
    t_settle = round(t_settle / dt) * dt
    segment = max(2, round(segment / dt)) * dt
    settle = simulate(rig, case, t_end=t_settle, cage_angle=theta0, outputs=("x", "y", "vx", "vy"), **simulate_kwargs)
    case = replace(case, x0=None, y0=None)  # the restarts set the state; a case's own start would override it
    tail = settle.t >= 0.5 * t_settle
    scales = _scales(rig, case, settle.x[0][tail], settle.y[0][tail], simulate_kwargs.get("stiffness"))
    wc = cage_speed(rig.bearing, profile.speed_value)

    def advance(state, k):
        t0 = t_settle + k * segment
        r = simulate(
            rig,
            case,
            t_end=segment,
            cage_angle=theta0 + wc * t0,
            x0=float(state[0]),
            y0=float(state[1]),
            v0=(float(state[2]), float(state[3])),
            outputs=("x", "y", "vx", "vy"),
            **simulate_kwargs,
        )
        return np.array([r.x[0, -1], r.y[0, -1], r.vx[0, -1], r.vy[0, -1]])

    state = np.array([settle.x[0, -1], settle.y[0, -1], settle.vx[0, -1], settle.vy[0, -1]])
    if n_segments <= ALIGN_SEGMENTS + 2:
        raise ValueError(f"n_segments = {n_segments} is too few: allowed > {ALIGN_SEGMENTS + 2}")
    out = benettin(advance, state, np.array([eps * scales[0], 0.0, 0.0, 0.0]), segment, n_segments, scales)
    kept = out["rates"][ALIGN_SEGMENTS:]
    out.update(
        rate=float(kept.mean()), stderr=float(kept.std(ddof=1) / math.sqrt(kept.size)), segment=segment, scales=scales
    )
    out["verdict"] = verdict(out["rate"], out["stderr"])
    return out


def ensemble(case, n: int, eps: float = 1e-9, x0: float | None = None) -> list:
    """``n`` members of ``case`` whose initial displacement is ``x0 (1 + eps k/n)``, k = 0..n-1.

    Member 0 is the case itself (relabelled). From a start at rest (x0 = 0), member k starts at k/n
    of ``eps`` times the paper's start. The members run in one batch: for a sensitive case, every
    amplitude is reported as the members' mean with their standard deviation (and the standard
    error of the mean).

    Parameters
    ----------
    case : bearingmodel.model.case.Case
        The case.
    n : int
        The number of members, at least 2.
    eps : float, optional
        The largest relative perturbation, in (0, 1e-3] (default 1e-9).
    x0 : float, optional
        The start of a case without its own x0 [m] (default: the paper's,
        :data:`bearingmodel.constants.PAPER_X0`).

    Returns
    -------
    list of bearingmodel.model.case.Case
        The members, labelled ``"<label> member <k>"``.

    Raises
    ------
    ValueError
        If ``n < 2`` or ``eps`` is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import ensemble
    >>> members = ensemble(bm.Case(label="c"), 4, eps=1e-3)
    >>> print([m.label for m in members], [f"{m.x0 * 1e6:.5f}" for m in members])
    ['c member 0', 'c member 1', 'c member 2', 'c member 3'] ['1.00000', '1.00025', '1.00050', '1.00075']
    """

    n = int(n)
    if n < 2:
        raise ValueError(f"an ensemble needs n >= 2 members; got {n}")
    eps = check_real("eps", eps, lo=0.0, hi=1e-3, lo_open=True)
    base = (PAPER_X0 if x0 is None else x0) if case.x0 is None else case.x0
    # from a start at rest (x0 = 0): k/n of eps times the paper's start
    starts = [base * (1.0 + eps * k / n) if base else PAPER_X0 * eps * k / n for k in range(n)]
    return [replace(case, x0=x, label=f"{case.label} member {k}".strip()) for k, x in enumerate(starts)]


def ensemble_stats(values) -> dict:
    """Mean, standard deviation and standard error of the mean of an ensemble's values.

    Parameters
    ----------
    values : array_like
        The members' values.

    Returns
    -------
    dict
        ``mean``, ``std`` (with ddof=1), ``stderr`` = std / sqrt(n), in the values' units, and ``n``.

    Examples
    --------
    >>> from bearingmodel.analysis.chaos import ensemble_stats
    >>> s = ensemble_stats([1.0, 2.0, 3.0, 4.0])
    >>> print(f"{s['mean']:.2f} {s['std']:.3f} {s['stderr']:.3f}", s["n"])
    2.50 1.291 0.645 4
    """
    v = np.asarray(values, float)
    sd = float(v.std(ddof=1))
    return {"mean": float(v.mean()), "std": sd, "stderr": sd / math.sqrt(v.size), "n": int(v.size)}


#: Ensemble members per sensitive case, by default: the standard error is then a quarter of the
#: members' spread.
MEMBERS = 16


def ensemble_measures(rig, cases, measure, *, members: int = MEMBERS, eps: float = 1e-9, t_discard: float = 0.0, **kw):
    """The ensemble statistics of a measure for each of ``cases``.

    :func:`~bearingmodel.analysis.chaos.ensemble` members of every case, all in one batched
    :func:`~bearingmodel.model.dynamics.simulate` call, the first ``t_discard`` dropped.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    cases : sequence of bearingmodel.model.case.Case
        The cases.
    measure : callable
        ``measure(result)``: a pandas DataFrame with one row per case of the result and one column
        per measure.
    members : int, optional
        The members per case (default :data:`~bearingmodel.analysis.chaos.MEMBERS`).
    eps : float, optional
        The largest relative perturbation of x0 (default 1e-9).
    t_discard : float, optional
        The start-up time dropped before measuring [s] (default 0).
    **kw
        Arguments of :func:`~bearingmodel.model.dynamics.simulate` (t_end, outputs, x0, ...); a
        ``x0`` is the start the members of a case without its own spread about.

    Returns
    -------
    pandas.DataFrame
        One row per case, in order: for each measure column c, ``c`` (the members' mean), ``c_sd``
        (their standard deviation) and ``c_se`` (the standard error of the mean), and ``members``;
        empty if there are no cases.

    Raises
    ------
    ValueError
        If ``measure`` does not return one row per run.

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import ensemble_measures
    >>> def peak(result):
    ...     return pd.DataFrame({"x_max_um": 1e6 * np.max(result.x, axis=1)})
    >>> table = ensemble_measures(bm.load_rig(), [bm.Case()], peak, members=3, t_end=0.05, outputs=("x",))
    >>> print(list(table.columns), f"{table['x_max_um'][0]:.3f}")
    ['x_max_um', 'x_max_um_sd', 'x_max_um_se', 'members'] 81.426
    """
    import pandas as pd

    cases = list(cases)
    if not cases:
        return pd.DataFrame()
    x0 = kw.pop("x0", None)  # the call's start: the members of a case without its own start spread about it
    runs = [m for c in cases for m in ensemble(c, members, eps=eps, x0=x0)]
    res = simulate(rig, runs, **kw)
    values = measure(res.after(t_discard) if t_discard else res).reset_index(drop=True)
    if len(values) != len(runs):
        raise ValueError(f"measure returned {len(values)} rows for {len(runs)} runs: one row per case is required")
    group = np.repeat(np.arange(len(cases)), members)
    g = values.groupby(group)
    sd = g.std(ddof=1)
    out = pd.concat([g.mean(), sd.add_suffix("_sd"), (sd / math.sqrt(members)).add_suffix("_se")], axis=1)
    out = out[[c + s for c in values.columns for s in ("", "_sd", "_se")]]
    return out.assign(members=members).reset_index(drop=True)


def _run_settings(data) -> tuple[float, float, dict]:
    """t_end, t_discard and the simulate keywords (dt, integrator, outputs, cage angle, initial
    state, the call's stiffness) that a Result or a Dataset of it was made with, read from it."""

    if isinstance(data, Result):
        t, info = data.t, data.info
        kw = dict(dt=data.dt, integrator=data.integrator, outputs=tuple(data.outputs()))
        kw.update(cage_angle=info.get("cage_angle", 0.0), stiffness=info.get("stiffness"), every=info.get("every", 1))
        kw.update({k: info[k] for k in ("x0", "y0", "v0") if k in info})
    else:
        t, a = data["time"].values, data.attrs
        kw = dict(dt=a["dt"], integrator=a["integrator"], outputs=tuple(o for o in OUTPUTS if o in data.data_vars))
        kw.update(cage_angle=a.get("cage_angle_rad", 0.0), every=a.get("every", 1))
        kw.update({k: a[k + "_m"] for k in ("x0", "y0") if k + "_m" in a})
        if "vx0_m_s" in a:
            kw["v0"] = (a["vx0_m_s"], a["vy0_m_s"])
    if kw.get("stiffness") is None:
        kw.pop("stiffness", None)
    every = int(kw.pop("every"))
    if every != 1:
        raise ValueError(
            f"the data keep every {every}-th step, so their last sample is not the run's end: give t_end=, "
            "t_discard= and simulate_kwargs= (with every=) explicitly"
        )
    return float(t[-1]), float(t[0]), kw


def checked_measures(
    rig,
    data,
    measure,
    *,
    t_end: float | None = None,
    t_discard: float | None = None,
    t_settle: float | None = None,
    members: int = MEMBERS,
    eps: float = 1e-9,
    simulate_kwargs=None,
):
    """The measures of a study, each checked for sensitivity.

    Every case is :func:`~bearingmodel.analysis.chaos.check`-ed (twins after ``t_settle``); for a
    sensitive case every numeric measure is replaced by the mean of ``members`` ensemble members
    (one batched call for all of them, :func:`~bearingmodel.analysis.chaos.ensemble_measures`).
    ``t_end``, ``t_discard`` and ``simulate_kwargs`` default to what ``data`` records of its run
    (its last and first sample, dt, integrator, outputs, cage angle, initial state).

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig.
    data : xarray.Dataset or bearingmodel.model.results.Result
        A Dataset of :func:`~bearingmodel.analysis.sweeps.sweep` or a Result of
        :func:`~bearingmodel.model.dynamics.simulate` (run with ``t_end`` and ``simulate_kwargs``, the
        first ``t_discard`` dropped).
    measure : callable
        ``measure(data)``: its measures, one per case, as an ``xarray.Dataset`` over ``case``
        (:func:`~bearingmodel.analysis.measures.amplitude_measures`, say) or a pandas DataFrame with
        one row per case.
    t_end : float, optional
        The simulated time [s].
    t_discard : float, optional
        The start-up time dropped [s].
    t_settle : float, optional
        Where the twins' scales are taken from [s] (default ``t_discard``).
    members : int, optional
        The ensemble members of a sensitive case (default :data:`~bearingmodel.analysis.chaos.MEMBERS`).
    eps : float, optional
        The relative perturbation of the twins and members (default 1e-9).
    simulate_kwargs : dict, optional
        The arguments of :func:`~bearingmodel.model.dynamics.simulate` the data were made with.

    Returns
    -------
    pandas.DataFrame or xarray.Dataset
        The measures (of the type ``measure`` returns) with, beside each numeric measure v, ``v_sd``
        (the members' standard deviation; 0 for a regular case, one run) and ``v_se`` (the standard
        error of the mean), and per case ``sensitivity`` (the verdict), ``growth`` (the twins' larger
        growth) and ``members`` (1 for a regular case).

    Raises
    ------
    ValueError
        If ``data`` keeps every k-th step (k > 1) and the settings are not given, or as
        :func:`~bearingmodel.analysis.chaos.check`.

    See Also
    --------
    bearingmodel.analysis.chaos.report : One line on what it found.

    Examples
    --------
    >>> import numpy as np
    >>> import pandas as pd
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.chaos import checked_measures, report
    >>> rig = bm.load_rig()
    >>> result = bm.simulate(rig, [bm.Case(load=424.0), bm.Case(load=636.0)], t_end=0.05)
    >>> def peak(r):
    ...     return pd.DataFrame({"x_max_um": 1e6 * np.max(r.x, axis=1)})
    >>> table = checked_measures(rig, result, peak)
    >>> print(table["sensitivity"].tolist(), table["members"].tolist())
    ['regular', 'regular'] [1, 1]
    >>> print(report(table))
    twin check: 2 of 2 runs regular (one run each)
    """
    import pandas as pd

    end, start, recorded = _run_settings(data) if None in (t_end, t_discard, simulate_kwargs) else (None, None, {})
    t_end = end if t_end is None else t_end
    t_discard = start if t_discard is None else t_discard
    kw = dict(recorded if simulate_kwargs is None else simulate_kwargs)
    is_result = isinstance(data, Result)
    cases = list(data.cases) if is_result else list(cases_from_dataset(data))
    if is_result and "speed_profiles" in data.info:  # a call-level speed: each case carries its own
        cases = [c if c.speed is not None else replace(c, speed=p) for c, p in zip(cases, data.info["speed_profiles"])]
    m = measure(data)
    frame = isinstance(m, pd.DataFrame)
    names = list(m.columns) if frame else [v for v in m.data_vars if m[v].dims == ("case",)]
    numeric = [v for v in names if np.issubdtype(np.asarray(m[v]).dtype, np.number)]
    chk = check(
        rig,
        cases,
        t_end=t_end,
        eps=eps,
        t_settle=t_discard if t_settle is None else t_settle,
        **{k: v for k, v in kw.items() if k not in ("outputs", "every")},
    )
    sens = np.flatnonzero(chk["verdict"].to_numpy() == "sensitive")

    def member_measure(r):
        v = measure(r if is_result else r.to_xarray())
        return (v if frame else v[numeric].to_dataframe())[numeric].reset_index(drop=True)

    ens = ensemble_measures(
        rig,
        [cases[i] for i in sens],
        member_measure,
        members=members,
        eps=eps,
        t_discard=t_discard,
        t_end=t_end,
        **kw,
    )
    n = len(cases)
    columns = {}
    for v in numeric:
        mean, sd, se = np.asarray(m[v], float).copy(), np.zeros(n), np.zeros(n)
        if len(sens):
            mean[sens], sd[sens], se[sens] = ens[v].values, ens[v + "_sd"].values, ens[v + "_se"].values
        columns[v] = (mean, sd, se)
    members_n = np.ones(n, dtype=int)
    members_n[sens] = members
    verdicts = chk["verdict"].to_numpy().astype(str)
    growth = np.maximum(chk["growth_state"].to_numpy(), chk["growth_cage"].to_numpy())
    if frame:
        out = m.reset_index(drop=True).copy()
        for v, (mean, sd, se) in columns.items():
            out[v], out[v + "_sd"], out[v + "_se"] = mean, sd, se
        return out.assign(sensitivity=verdicts, growth=growth, members=members_n)
    out = m.copy()
    for v, (mean, sd, se) in columns.items():
        attrs = dict(m[v].attrs)
        out[v] = ("case", mean, attrs)
        out[v + "_sd"] = ("case", sd, attrs | {"long_name": f"ensemble standard deviation of {v}"})
        out[v + "_se"] = ("case", se, attrs | {"long_name": f"standard error of the ensemble mean of {v}"})
    out["members"] = ("case", members_n, {"long_name": "ensemble members behind each measure (1: one run, regular)"})
    out["sensitivity"] = ("case", verdicts, {"long_name": "twin-run verdict (bearingmodel.analysis.chaos.check)"})
    out["growth"] = ("case", growth, {"long_name": "growth of the twins' distance over the run (max d / d0)"})
    out.attrs.update(sensitive_growth=SENSITIVE_GROWTH, eps=eps)
    return out


def report(measures, labels=None) -> str:
    """One line on what :func:`~bearingmodel.analysis.chaos.checked_measures` found.

    How many runs were checked regular, and which were sensitive (by ``labels``) and reported as
    ensemble means.

    Parameters
    ----------
    measures : pandas.DataFrame or xarray.Dataset
        The output of :func:`~bearingmodel.analysis.chaos.checked_measures` (its ``sensitivity`` and ``members``).
    labels : sequence, optional
        One label per case (default: their index).

    Returns
    -------
    str
        The line.

    Examples
    --------
    >>> import pandas as pd
    >>> from bearingmodel.analysis.chaos import report
    >>> table = pd.DataFrame({"sensitivity": ["regular", "sensitive", "regular"], "members": [1, 16, 1]})
    >>> print(report(table, labels=["a", "b", "c"]))
    twin check: 2 of 3 runs regular (one run each); 1 sensitive, reported as the mean of 16 members: b
    """
    verdicts = np.asarray(measures["sensitivity"]).astype(str)
    members = np.asarray(measures["members"])
    labels = [str(i) for i in range(verdicts.size)] if labels is None else [str(v) for v in labels]
    sens = np.flatnonzero(verdicts == "sensitive")
    text = f"twin check: {verdicts.size - sens.size} of {verdicts.size} runs regular (one run each)"
    if sens.size:
        text += f"; {sens.size} sensitive, reported as the mean of {int(members[sens].max())} members: " + ", ".join(
            labels[i] for i in sens
        )
    return text
