"""Bearing geometry and the test rig (paper Table 1), loaded by name from ``data/``.

SI units inside (m, rad, N, kg, Pa). The tables in ``data/bearings.csv`` and ``data/rigs.csv`` use
the units people type (mm, um, deg, GPa, rpm), named in their column headers; a user adds a row to
model their own bearing without touching code.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from pathlib import Path

from ._checks import check_int, check_positive, check_real
from .paths import DATA


@dataclass(frozen=True)
class Bearing:
    """A deep-groove ball bearing.

    Attributes (SI): ``ball_diameter`` D and ``pitch_diameter`` d_m [m]; ``n_balls`` Z;
    ``clearance`` gamma [m], the radial clearance of Eq. (5a) (the gap between the circle that
    circumscribes the balls and the outer race); ``contact_angle`` alpha [rad];
    ``conformity_inner``/``conformity_outer`` f = groove radius / D (needed by the Hertz constant,
    Eqs. 7b-7c; not published for the 6205); ``youngs_modulus`` E [Pa] and ``poisson_ratio`` nu of
    ball and races (same material).
    """

    ball_diameter: float
    pitch_diameter: float
    n_balls: int
    clearance: float = 0.0
    contact_angle: float = 0.0
    conformity_inner: float = 0.52
    conformity_outer: float = 0.52
    youngs_modulus: float = 207.5e9
    poisson_ratio: float = 0.3
    name: str = "custom"

    def __post_init__(self):
        D = check_positive("ball_diameter", self.ball_diameter, " m")
        dm = check_positive("pitch_diameter", self.pitch_diameter, " m")
        if D >= dm:
            raise ValueError(f"ball_diameter = {D!r} m must be smaller than pitch_diameter = {dm!r} m "
                             "(allowed: 0 < ball_diameter < pitch_diameter)")
        Z = check_int("n_balls", self.n_balls, lo=3, hi=100)
        # Balls must fit on the pitch circle: chord between neighbours >= D.
        if dm * math.sin(math.pi / Z) < D:
            raise ValueError(f"n_balls = {Z} balls of {D!r} m do not fit on a pitch circle of {dm!r} m "
                             f"(allowed: n_balls <= {int(math.pi / math.asin(D / dm))})")
        check_real("clearance", self.clearance, lo=0.0, hi=0.1 * D, unit=" m")
        check_real("contact_angle", self.contact_angle, lo=0.0, hi=math.pi / 2, hi_open=True, unit=" rad")
        for side in ("inner", "outer"):
            check_real(f"conformity_{side}", getattr(self, f"conformity_{side}"), lo=0.5, hi=1.0, lo_open=True)
        check_positive("youngs_modulus", self.youngs_modulus, " Pa")
        check_real("poisson_ratio", self.poisson_ratio, lo=0.0, hi=0.5, hi_open=True)

    @property
    def outer_raceway_radius(self) -> float:
        """Radius of the outer raceway at the ball contact, (d_m + D cos alpha)/2 [m]."""
        return 0.5 * (self.pitch_diameter + self.ball_diameter * math.cos(self.contact_angle))

    @property
    def ball_spacing(self) -> float:
        """Angle between neighbouring balls, 2 pi / Z [rad]."""
        return 2.0 * math.pi / self.n_balls

    def with_(self, **changes) -> "Bearing":
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)


@dataclass(frozen=True)
class Rig:
    """The rotor of the paper's 2-DOF model (Eqs. 10-11) and its operating point.

    ``mass`` M [kg], ``damping`` C [N s/m], ``load`` W [N] (radial, along +X), ``shaft_speed``
    omega_s [rad/s].
    """

    bearing: Bearing
    mass: float
    damping: float
    load: float
    shaft_speed: float
    name: str = "custom"

    def __post_init__(self):
        if not isinstance(self.bearing, Bearing):
            raise ValueError(f"bearing must be a Bearing; got {type(self.bearing).__name__}")
        check_positive("mass", self.mass, " kg")
        check_real("damping", self.damping, lo=0.0, unit=" N s/m")
        check_real("load", self.load, lo=0.0, unit=" N")
        check_positive("shaft_speed", self.shaft_speed, " rad/s")

    @property
    def shaft_speed_rpm(self) -> float:
        return self.shaft_speed * 60.0 / (2.0 * math.pi)

    def with_(self, **changes) -> "Rig":
        return replace(self, **changes)


def rpm_to_rad_s(rpm: float) -> float:
    return check_positive("shaft speed", rpm, " rpm") * 2.0 * math.pi / 60.0


def _read_table(path: Path) -> dict[str, dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as fh:
        return {row["name"]: row for row in csv.DictReader(fh)}


def bearing_names(path: Path | None = None) -> list[str]:
    return list(_read_table(path or DATA / "bearings.csv"))


def load_bearing(name: str = "SKF6205", path: Path | None = None) -> Bearing:
    """The bearing ``name`` from ``data/bearings.csv`` (or ``path``), converted to SI."""
    table = _read_table(path or DATA / "bearings.csv")
    if name not in table:
        raise ValueError(f"bearing name = {name!r} is not in {path or DATA / 'bearings.csv'}; "
                         f"allowed: {sorted(table)}")
    r = table[name]
    return Bearing(
        ball_diameter=float(r["ball_diameter_mm"]) * 1e-3,
        pitch_diameter=float(r["pitch_diameter_mm"]) * 1e-3,
        n_balls=int(r["n_balls"]),
        clearance=float(r["radial_clearance_um"]) * 1e-6,
        contact_angle=math.radians(float(r["contact_angle_deg"])),
        conformity_inner=float(r["conformity_inner"]),
        conformity_outer=float(r["conformity_outer"]),
        youngs_modulus=float(r["youngs_modulus_gpa"]) * 1e9,
        poisson_ratio=float(r["poisson_ratio"]),
        name=name,
    )


def load_rig(name: str = "kulkarni2014", path: Path | None = None) -> Rig:
    """The rig ``name`` from ``data/rigs.csv`` (or ``path``), with its bearing, converted to SI."""
    table = _read_table(path or DATA / "rigs.csv")
    if name not in table:
        raise ValueError(f"rig name = {name!r} is not in {path or DATA / 'rigs.csv'}; allowed: {sorted(table)}")
    r = table[name]
    return Rig(
        bearing=load_bearing(r["bearing"]),
        mass=float(r["rotor_mass_kg"]),
        damping=float(r["damping_ns_per_m"]),
        load=float(r["radial_load_n"]),
        shaft_speed=rpm_to_rad_s(float(r["shaft_speed_rpm"])),
        name=name,
    )
