"""Bearing geometry, its stiffness, and the test rig (paper Table 1), loaded by name from ``data/``.

SI units inside (m, rad, N, kg, Pa). The tables in ``data/bearings.csv`` and ``data/rigs.csv`` use
the units people type (mm, um, deg, GPa, rpm, N/mm^1.5), named in their column headers; a user
models their own bearing with a row in their own file (README, "Add your own bearing"). A bearing
row needs only what has no sensible default (:data:`REQUIRED_BEARING_COLUMNS`); a blank or missing
optional column takes the :class:`Bearing` default, and a bad value is refused naming the file, the
row and the column.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path

from ._checks import check_int, check_positive, check_real
from .paths import DATA, display_path
from .sensor import TransferPath


@dataclass(frozen=True)
class Bearing:
    """A deep-groove ball bearing.

    Attributes (SI): ``ball_diameter`` D and ``pitch_diameter`` d_m [m]; ``n_balls`` Z;
    ``clearance`` gamma [m], the radial clearance of Eq. (5a) (the gap between the circle that
    circumscribes the balls and the outer race); ``contact_angle`` alpha [rad];
    ``conformity_inner``/``conformity_outer`` f = groove radius / D (needed by the Hertz constant,
    Eqs. 7b-7c; not published for the 6205); ``youngs_modulus`` E [Pa] and ``poisson_ratio`` nu of
    ball and races (same material); ``stiffness`` the ball load-deflection constant K [N/m^1.5] of
    Eq. (6a) the model uses for this bearing, or None for the Hertz value of Eqs. (7a)-(7c) from
    the geometry (:attr:`load_deflection_constant`).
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
    stiffness: float | None = None
    name: str = "custom"

    def __post_init__(self):
        D = check_positive("ball_diameter", self.ball_diameter, " m")
        dm = check_positive("pitch_diameter", self.pitch_diameter, " m")
        if D >= dm:
            raise ValueError(
                f"ball_diameter = {D!r} m must be smaller than pitch_diameter = {dm!r} m "
                "(allowed: 0 < ball_diameter < pitch_diameter)"
            )
        Z = check_int("n_balls", self.n_balls, lo=3, hi=100)
        # Balls must fit on the pitch circle: chord between neighbours >= D.
        if dm * math.sin(math.pi / Z) < D:
            raise ValueError(
                f"n_balls = {Z} balls of {D!r} m do not fit on a pitch circle of {dm!r} m "
                f"(allowed: n_balls <= {int(math.pi / math.asin(D / dm))})"
            )
        check_real("clearance", self.clearance, lo=0.0, hi=0.1 * D, unit=" m")
        check_real("contact_angle", self.contact_angle, lo=0.0, hi=math.pi / 2, hi_open=True, unit=" rad")
        for side in ("inner", "outer"):
            check_real(f"conformity_{side}", getattr(self, f"conformity_{side}"), lo=0.5, hi=1.0, lo_open=True)
        check_positive("youngs_modulus", self.youngs_modulus, " Pa")
        check_real("poisson_ratio", self.poisson_ratio, lo=0.0, hi=0.5, hi_open=True)
        if self.stiffness is not None:
            check_positive("stiffness", self.stiffness, " N/m^1.5")

    @cached_property
    def load_deflection_constant(self) -> float:
        """K [N/m^1.5]: ``stiffness`` if the bearing states one, else Hertz's Eqs. (7a)-(7c)."""
        if self.stiffness is not None:
            return float(self.stiffness)
        from .contact import bearing_stiffness

        return bearing_stiffness(self)

    @property
    def outer_raceway_radius(self) -> float:
        """Radius of the outer raceway at the ball contact, (d_m + D cos alpha)/2 [m]."""
        return 0.5 * (self.pitch_diameter + self.ball_diameter * math.cos(self.contact_angle))

    @property
    def inner_raceway_radius(self) -> float:
        """Radius of the inner raceway at the ball contact, (d_m - D cos alpha)/2 [m]."""
        return 0.5 * (self.pitch_diameter - self.ball_diameter * math.cos(self.contact_angle))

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
    omega_s [rad/s]; ``sensor`` the :class:`~bearingmodel.sensor.TransferPath` from the bearing
    force to the rig's accelerometer (None: the rig has no measured records to fit one on).
    """

    bearing: Bearing
    mass: float
    damping: float
    load: float
    shaft_speed: float
    name: str = "custom"
    sensor: object = None

    def __post_init__(self):
        if not isinstance(self.bearing, Bearing):
            raise ValueError(f"bearing must be a Bearing; got {type(self.bearing).__name__}")
        check_positive("mass", self.mass, " kg")
        check_real("damping", self.damping, lo=0.0, unit=" N s/m")
        check_real("load", self.load, lo=0.0, unit=" N")
        check_positive("shaft_speed", self.shaft_speed, " rad/s")
        if self.sensor is not None and not isinstance(self.sensor, TransferPath):
            raise ValueError(f"sensor must be a TransferPath or None; got {type(self.sensor).__name__}")

    @property
    def shaft_speed_rpm(self) -> float:
        return self.shaft_speed * 60.0 / (2.0 * math.pi)

    def with_(self, **changes) -> "Rig":
        return replace(self, **changes)


def rpm_to_rad_s(rpm: float) -> float:
    return check_positive("shaft speed", rpm, " rpm") * 2.0 * math.pi / 60.0


#: Columns a bearing row must fill: nothing sensible can stand in for them.
REQUIRED_BEARING_COLUMNS = ("name", "ball_diameter_mm", "pitch_diameter_mm", "n_balls", "radial_clearance_um")
#: Optional columns: (Bearing field, factor from the table's unit to SI). Blank or absent: the default.
OPTIONAL_BEARING_COLUMNS = {
    "contact_angle_deg": ("contact_angle", math.pi / 180.0),
    "conformity_inner": ("conformity_inner", 1.0),
    "conformity_outer": ("conformity_outer", 1.0),
    "youngs_modulus_gpa": ("youngs_modulus", 1e9),
    "poisson_ratio": ("poisson_ratio", 1.0),
    "stiffness_n_per_mm1.5": ("stiffness", 1000.0**1.5),
}
REQUIRED_RIG_COLUMNS = ("name", "bearing", "rotor_mass_kg", "damping_ns_per_m", "radial_load_n", "shaft_speed_rpm")
#: The transfer path to the rig's sensor (bearingmodel.sensor.TransferPath), all or none: resonance
#: frequency [Hz], damping ratio [-], gain [(m/s^2)/N = 1/kg], noise density [(m/s^2)/sqrt(Hz)]; the
#: optional sensor_kind column names the form of the resonance (driven or sprung; blank: driven).
SENSOR_COLUMNS = ("sensor_resonance_hz", "sensor_damping_ratio", "sensor_gain_per_kg", "sensor_noise_m_s2_per_rt_hz")


class _Table:
    """The rows of one CSV table by name, with errors that name the file, the row and the column."""

    def __init__(self, path: Path, required: tuple[str, ...], what: str):
        self.where = display_path(path)
        try:
            with open(path, newline="", encoding="utf-8") as fh:
                reader = csv.DictReader(fh)
                columns = reader.fieldnames or []
                rows = list(reader)
        except FileNotFoundError:
            raise ValueError(f"{what} table {self.where} does not exist") from None
        missing = [c for c in required if c not in columns]
        if missing:
            raise ValueError(
                f"{what} table {self.where} lacks the required column(s) {missing}; required: {list(required)}"
            )
        self.rows = {}
        for line, row in enumerate(rows, start=2):  # line 1 is the header
            row["_line"] = line
            self.rows[(row.get("name") or "").strip()] = row
        self.required = required

    def row(self, name: str, what: str) -> dict:
        if name not in self.rows:
            raise ValueError(f"{what} name = {name!r} is not in {self.where}; allowed: {sorted(self.rows)}")
        return self.rows[name]

    def number(self, row: dict, column: str, cast=float, required: bool = True):
        raw = (row.get(column) or "").strip()
        at = f"{self.where}, row {row['name']!r} (line {row['_line']}), column {column!r}"
        if not raw:
            if required:
                raise ValueError(f"{at} is empty: it is required (required columns: {list(self.required)})")
            return None
        try:
            value = float(raw)
        except ValueError:
            raise ValueError(f"{at}: {raw!r} is not a number") from None
        if cast is int:
            if not value.is_integer():
                raise ValueError(f"{at}: {raw!r} must be a whole number")
            return int(value)
        return value

    def build(self, row: dict, make, **values):
        """``make(**values)``; a refused value is reported with the table, the row and the line."""
        try:
            return make(**values)
        except ValueError as err:
            raise ValueError(f"{self.where}, row {row['name']!r} (line {row['_line']}): {err}") from None


def bearing_names(path: Path | None = None) -> list[str]:
    return list(_Table(path or DATA / "bearings.csv", REQUIRED_BEARING_COLUMNS, "bearing").rows)


def load_bearing(name: str = "SKF6205", path: Path | None = None) -> Bearing:
    """The bearing ``name`` from ``data/bearings.csv`` (or the user's ``path``), converted to SI."""
    table = _Table(path or DATA / "bearings.csv", REQUIRED_BEARING_COLUMNS, "bearing")
    r = table.row(name, "bearing")
    values = dict(
        ball_diameter=table.number(r, "ball_diameter_mm") * 1e-3,
        pitch_diameter=table.number(r, "pitch_diameter_mm") * 1e-3,
        n_balls=table.number(r, "n_balls", cast=int),
        clearance=table.number(r, "radial_clearance_um") * 1e-6,
        name=name,
    )
    for column, (field, factor) in OPTIONAL_BEARING_COLUMNS.items():
        v = table.number(r, column, required=False)
        if v is not None:
            values[field] = v * factor
    return table.build(r, Bearing, **values)


def load_rig(name: str = "kulkarni2014", path: Path | None = None, bearing_path: Path | None = None) -> Rig:
    """The rig ``name`` from ``data/rigs.csv`` (or ``path``), with its bearing, converted to SI.

    The rig's ``bearing`` column names a row of ``bearing_path`` (default ``data/bearings.csv``), so a
    user's rig can use a bearing from the user's own file.
    """
    table = _Table(path or DATA / "rigs.csv", REQUIRED_RIG_COLUMNS, "rig")
    r = table.row(name, "rig")
    bearing = load_bearing((r.get("bearing") or "").strip(), bearing_path)
    sensor = [table.number(r, c, required=False) for c in SENSOR_COLUMNS]
    if any(v is not None for v in sensor):
        if any(v is None for v in sensor):
            raise ValueError(
                f"{table.where}, row {name!r} (line {r['_line']}): the sensor columns {list(SENSOR_COLUMNS)} "
                "are filled all or none"
            )
        kind = (r.get("sensor_kind") or "").strip() or "driven"
        sensor = table.build(
            r, TransferPath, frequency=sensor[0], damping=sensor[1], gain=sensor[2], noise_density=sensor[3], kind=kind
        )
    else:
        sensor = None
    return table.build(
        r,
        Rig,
        bearing=bearing,
        mass=table.number(r, "rotor_mass_kg"),
        damping=table.number(r, "damping_ns_per_m"),
        load=table.number(r, "radial_load_n"),
        shaft_speed=rpm_to_rad_s(table.number(r, "shaft_speed_rpm")),
        name=name,
        sensor=sensor,
    )
