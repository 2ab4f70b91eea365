"""Where a defect acts: the change of each ball's load while it is in a defect (notebooks 11, 12).

For one case of a run, at every kept sample: the ball angles of the case's speed profile (Eq. 1
with the run's cage angle), the additional deflection Delta_i of each ball from every defect of
the case (the kernel's arithmetic, :meth:`~bearingmodel.model.defects.Defect.additional_deflection`),
and the ball loads of Eq. (6a) from the run's x, y with and without it:

    dQ_i(t) = K <x cos th_i + y sin th_i - gamma - Delta_i>_+^(3/2) - K <x cos th_i + y sin th_i - gamma>_+^(3/2).

An *encounter* is a run of samples in which one ball has Delta != 0 (it is inside a defect); its
*impact* is the largest ``|dQ|`` during it. A ball outside the load zone carries no load; a defect that
only opens a gap (Delta >= 0) changes nothing there, while the pressing half of the paper's Hermite
pulse (Delta < 0) can bring an unloaded ball into contact. The table says which happened where.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .._checks import check_int
from .contact import ball_load_array
from .kinematics import CAGE, FRAMES, slip_deviations
from .results import case_parameters


def defect_impacts(result, case: int = 0) -> pd.DataFrame:
    """Tabulate every encounter of a ball with a defect of one case of a run.

    From the run's x and y, the ball angles and the defects' Delta at every kept sample (module
    docstring). Samples are those the run kept (``every``), so an encounter shorter than the sample
    spacing can be missed.

    Parameters
    ----------
    result : bearingmodel.model.results.Result
        A run of :func:`~bearingmodel.model.dynamics.simulate` that kept ``x`` and ``y``.
    case : int, default 0
        Index of the case in the run.

    Returns
    -------
    pandas.DataFrame
        One row per encounter, sorted by time, with the columns ``t_s`` (entry [s]), ``ball``,
        ``ball_angle_deg`` (the ball's angle from the load line +X at entry [deg], in (-180, 180]),
        ``impact_n`` (largest ``|dQ|`` [N] during the encounter) and ``pressed`` (whether Delta < 0
        anywhere in it).

    Raises
    ------
    ValueError
        If the result lacks x or y, or ``case`` is out of range.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.impacts import defect_impacts
    >>> r = bm.simulate(bm.load_rig(), bm.Case(defects=(bm.Defect.from_mm_deg(1.0),)), t_end=0.05, outputs=("x", "y"))
    >>> table = defect_impacts(r)
    >>> len(table), table["ball"].tolist()[:4], bool(table["pressed"].all())
    (8, [0, 8, 7, 6], True)
    >>> print(table["impact_n"].round(1).tolist()[1:4])
    [517.6, 462.5, 466.2]
    """
    if result.x is None or result.y is None:
        raise ValueError("result must keep x and y (simulate with outputs including 'x' and 'y')")
    k = check_int("case", case, lo=0, hi=len(result.cases) - 1)
    rig, c = result.rig, result.cases[k]
    b = rig.bearing
    p = case_parameters(rig, [c], result.info["stiffness"])
    K, gamma = float(p["stiffness"][0]), float(p["clearance"][0])
    t = result.t
    ang = result.info["speed_profiles"][k].angles(b, t)  # (4, T): fixed, shaft, spin, cage
    theta = ang[CAGE][:, None] + result.info["cage_angle"] + 2.0 * math.pi * np.arange(b.n_balls) / b.n_balls
    theta += slip_deviations(b, c.slip, c.seed, ang[CAGE]).T
    delta = np.zeros_like(theta)
    for d in c.defects:
        frame = ang[FRAMES[d.site.frame]]
        if d.site.on_ball:
            delta[:, d.ball] += d.additional_deflection(b, frame)
        else:
            delta += d.additional_deflection(b, theta, frame[:, None])
    free = result.x[k][:, None] * np.cos(theta) + result.y[k][:, None] * np.sin(theta) - gamma
    dq = ball_load_array(K, free - delta) - ball_load_array(K, free)
    rows = []
    for i in range(b.n_balls):
        inside = delta[:, i] != 0.0
        edges = np.flatnonzero(np.diff(np.concatenate(([0], inside.astype(np.int8), [0]))))
        for start, stop in zip(edges[::2], edges[1::2]):
            rows.append(
                {
                    "t_s": t[start],
                    "ball": i,
                    "ball_angle_deg": math.degrees(math.remainder(theta[start, i], 2.0 * math.pi)),
                    "impact_n": float(np.max(np.abs(dq[start:stop, i]))),
                    "pressed": bool(np.any(delta[start:stop, i] < 0.0)),
                }
            )
    return pd.DataFrame(rows, columns=["t_s", "ball", "ball_angle_deg", "impact_n", "pressed"]).sort_values(
        "t_s", ignore_index=True
    )
