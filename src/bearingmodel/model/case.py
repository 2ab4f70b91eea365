"""One simulated case: the load, defects, clearance, stiffness, speed and slip a run varies.

A :class:`Case` overrides the rig's values for one member of a batch;
:func:`~bearingmodel.model.dynamics.simulate` integrates many at once.
"""

from __future__ import annotations

from dataclasses import dataclass

from .._checks import check_int, check_positive, check_real
from .defects import Defect
from .kinematics import MAX_SLIP, SpeedProfile
from .load_distribution import MIN_CLEARANCE


@dataclass(frozen=True)
class Case:
    """One simulated case: what one member of a batch changes from the rig.

    ``None`` fields take the rig's (or the bearing's, or the :func:`~bearingmodel.model.dynamics.simulate`
    call's) value. The constructor checks every value, refusing one out of range by name.

    Parameters
    ----------
    load : float or None, default None
        Radial load W [N], >= 0; None: the rig's.
    defects : tuple of Defect, default ()
        The case's defects (:class:`~bearingmodel.model.defects.Defect`); a single defect is taken
        as a tuple of one. Empty: a healthy bearing.
    clearance : float or None, default None
        Radial clearance gamma [m], >= -50e-6; None: the bearing's. A negative value is a preload
        (a mounted interference): at the centred ring every ball is pressed by -gamma (Eq. 5a
        with gamma < 0), so the load zone spans the whole race (Harris & Kotzalas 2007, the
        load distribution of a bearing with negative clearance). The bound lies beyond what the fit
        of a small bearing takes from its clearance.
    stiffness : float or None, default None
        Load-deflection constant K [N/m^1.5], > 0; None: the call's (by default the bearing's).
    speed : float or SpeedProfile or None, default None
        A shaft speed [rad/s] or a :class:`~bearingmodel.model.kinematics.SpeedProfile`; None: the
        call's (by default the rig's constant shaft speed).
    label : str, default ""
        A name for the case, kept in the results.
    slip : float, default 0.0
        Standard deviation of each ball's random wander about its kinematic position, as a fraction
        of the ball spacing, in [0, 0.1]: 0 rolls without slip (the paper's model); 0.01-0.02 is
        typical (:func:`~bearingmodel.model.kinematics.slip_deviations`).
    seed : int, default 0
        Seed of the slip's random stream, >= 0 (the same seed, the same wander).
    x0, y0 : float or None, default None
        The case's own initial displacement [m], in [-1e-3, 1e-3]; None: the call's. An ensemble of
        perturbed starts thus runs in one batch (:func:`~bearingmodel.analysis.chaos.ensemble`).

    Raises
    ------
    ValueError
        If a value is out of range or ``defects`` holds something that is not a Defect.

    See Also
    --------
    bearingmodel.model.dynamics.simulate : Integrate a batch of cases.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> case = bm.Case(load=636.0, defects=bm.Defect.from_mm_deg(1.0), label="1 mm at 636 N")
    >>> len(case.defects), case.defects[0].width, case.clearance is None
    (1, 0.001, True)
    >>> r = bm.simulate(bm.load_rig(), [bm.Case(), case], t_end=0.02)
    >>> print(r.x.shape, [c.label for c in r.cases])
    (2, 1147) ['', '1 mm at 636 N']
    """

    load: float | None = None
    defects: tuple[Defect, ...] = ()
    clearance: float | None = None
    stiffness: float | None = None
    speed: float | SpeedProfile | None = None
    label: str = ""
    slip: float = 0.0
    seed: int = 0
    x0: float | None = None
    y0: float | None = None

    def __post_init__(self):
        if self.load is not None:
            check_real("load", self.load, lo=0.0, unit=" N")
        if self.clearance is not None:
            check_real("clearance", self.clearance, lo=MIN_CLEARANCE, unit=" m")
        if self.stiffness is not None:
            check_positive("stiffness", self.stiffness, " N/m^1.5")
        if self.speed is not None and not isinstance(self.speed, SpeedProfile):
            check_positive("speed", self.speed, " rad/s")
        object.__setattr__(
            self, "slip", check_real("slip", self.slip, lo=0.0, hi=MAX_SLIP, unit=" (fraction of the ball spacing)")
        )
        object.__setattr__(self, "seed", check_int("seed", self.seed, lo=0))
        for name in ("x0", "y0"):
            if getattr(self, name) is not None:
                check_real(name, getattr(self, name), lo=-1e-3, hi=1e-3, unit=" m")
        if isinstance(self.defects, Defect):
            object.__setattr__(self, "defects", (self.defects,))
        object.__setattr__(self, "defects", tuple(self.defects))
        for d in self.defects:
            if not isinstance(d, Defect):
                raise ValueError(f"defects must hold Defect objects; got {type(d).__name__}")
