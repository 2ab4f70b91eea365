"""Bearing geometry, its stiffness, and the test rig (paper Table 1), loaded by name from the packaged tables.

SI units inside (m, rad, N, kg, Pa). The tables ``bearingmodel/tables/bearings.csv`` and
``bearingmodel/tables/rigs.csv`` (found through :func:`bearingmodel.io.tables.table_path`) use the
units people type (mm, um, deg, GPa, rpm, N/mm^1.5), named in their column headers; a user models
their own bearing with a row in their own file (docs/usage.md, "Add your own bearing"). A bearing row needs
only what has no sensible default (:data:`REQUIRED_BEARING_COLUMNS`); a blank or missing optional
column takes the :class:`Bearing` default, and a bad value is refused naming the file, the row and
the column.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path

from .._checks import check_int, check_positive, check_real
from ..io.tables import display_path, table_path
from ..measurement import TransferPath
from .contact import bearing_stiffness


@dataclass(frozen=True)
class Bearing:
    """A deep-groove ball bearing: geometry, clearance, material and ball stiffness (paper Table 1).

    Every value is in SI units; the constructor checks each one and refuses a value out of range,
    naming it and the allowed range. The defaults that are not the paper's are assumptions: the
    groove conformities are not published for the 6205, and the elastic constants are those of
    bearing steel (Harris, *Rolling Bearing Analysis*). The packaged tables give the bearings used
    in the reproduction (:func:`load_bearing`).

    Parameters
    ----------
    ball_diameter : float
        Ball diameter D [m], smaller than ``pitch_diameter``.
    pitch_diameter : float
        Pitch diameter d_m [m].
    n_balls : int
        Number of balls Z, 3 to 100; they must fit on the pitch circle (the chord between two
        neighbours at least D).
    clearance : float, default 0.0
        Radial clearance gamma [m] of Eq. (5a), the gap between the circle that circumscribes the
        balls and the outer race; at most 0.1 D.
    contact_angle : float, default 0.0
        Contact angle alpha [rad], in [0, pi/2).
    conformity_inner, conformity_outer : float, default 0.52
        Groove conformity f = groove radius / D [-] of each race, in (0.5, 1]; needed by the Hertz
        constant (Eqs. 7b-7c), not published for the 6205.
    youngs_modulus : float, default 207.5e9
        Young's modulus E [Pa] of ball and races (the same material).
    poisson_ratio : float, default 0.3
        Poisson's ratio nu [-] of ball and races, in [0, 0.5).
    stiffness : float or None, default None
        Ball load-deflection constant K [N/m^1.5] of Eq. (6a) the model uses for this bearing;
        None takes the Hertz value of Eqs. (7a)-(7c) from the geometry
        (:attr:`load_deflection_constant`).
    name : str, default "custom"
        Name of the bearing (the row name in a bearing table).

    Raises
    ------
    ValueError
        If a value is out of range or the balls do not fit on the pitch circle.

    See Also
    --------
    bearingmodel.model.bearing.load_bearing : A bearing from a table, by name.
    bearingmodel.model.contact.bearing_stiffness : The Hertz value of K.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> b = bm.Bearing(ball_diameter=7.94e-3, pitch_diameter=39.04e-3, n_balls=9, clearance=20e-6)
    >>> print(f"{b.outer_raceway_radius * 1e3:.3f} mm, {b.inner_raceway_radius * 1e3:.3f} mm")
    23.490 mm, 15.550 mm
    >>> print(f"K = {b.load_deflection_constant:.3e} N/m^1.5")
    K = 9.282e+09 N/m^1.5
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
        """Ball load-deflection constant K [N/m^1.5] of Eq. (6a) the model uses.

        ``stiffness`` if the bearing states one, else the Hertz value of Eqs. (7a)-(7c)
        (:func:`~bearingmodel.model.contact.bearing_stiffness`), computed once.
        """
        if self.stiffness is not None:
            return float(self.stiffness)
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
        """Return a copy with some fields changed, validated again.

        Parameters
        ----------
        **changes
            New values of fields, by name (SI units, as in the constructor).

        Returns
        -------
        Bearing
            The changed copy.

        Raises
        ------
        ValueError
            If a new value is out of range.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> b = bm.load_bearing().with_(clearance=0.0)
        >>> b.clearance, b.name
        (0.0, 'SKF6205')
        """
        return replace(self, **changes)


@dataclass(frozen=True)
class Rig:
    """The rotor of the paper's 2-DOF model (Eqs. 10-11) and its operating point.

    The rig's values stand in for every field a :class:`~bearingmodel.model.case.Case` leaves as
    None. The constructor checks every value and refuses one out of range, naming it.

    Parameters
    ----------
    bearing : Bearing
        The bearing that carries the rotor.
    mass : float
        Rotor mass M [kg].
    damping : float
        Viscous damping C [N s/m], >= 0.
    load : float
        Radial load W [N] along +X, >= 0.
    shaft_speed : float
        Shaft speed omega_s [rad/s], > 0.
    name : str, default "custom"
        Name of the rig (the row name in a rig table).
    sensor : bearingmodel.measurement.TransferPath or None, default None
        The transfer path from the bearing force to the rig's accelerometer; None: the rig has no
        measured records to fit one on.

    Raises
    ------
    ValueError
        If a value is out of range or of the wrong type.

    See Also
    --------
    bearingmodel.model.bearing.load_rig : A rig from a table, by name.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.Rig(bm.load_bearing(), mass=4.0, damping=200.0, load=424.0, shaft_speed=bm.rpm_to_rad_s(2400))
    >>> print(f"{rig.shaft_speed:.2f} rad/s = {rig.shaft_speed_rpm:.0f} rpm")
    251.33 rad/s = 2400 rpm
    """

    bearing: Bearing
    mass: float
    damping: float
    load: float
    shaft_speed: float
    name: str = "custom"
    sensor: TransferPath | None = None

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
        """Shaft speed in revolutions per minute [rpm]."""
        return self.shaft_speed * 60.0 / (2.0 * math.pi)

    def with_(self, **changes) -> "Rig":
        """Return a copy with some fields changed, validated again.

        Parameters
        ----------
        **changes
            New values of fields, by name (SI units, as in the constructor).

        Returns
        -------
        Rig
            The changed copy.

        Raises
        ------
        ValueError
            If a new value is out of range.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> bm.load_rig().with_(load=636.0).load
        636.0
        """
        return replace(self, **changes)


def rpm_to_rad_s(rpm: float) -> float:
    """Convert a shaft speed from revolutions per minute to rad/s.

    Parameters
    ----------
    rpm : float
        Shaft speed [rpm], > 0.

    Returns
    -------
    float
        The same speed [rad/s], ``rpm * 2 pi / 60``.

    Raises
    ------
    ValueError
        If ``rpm`` is not a positive number.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> round(bm.rpm_to_rad_s(2400), 4)
    251.3274
    """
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
#: Columns a rig row must fill (``bearing`` names a row of the bearing table).
REQUIRED_RIG_COLUMNS = ("name", "bearing", "rotor_mass_kg", "damping_ns_per_m", "radial_load_n", "shaft_speed_rpm")
#: The transfer path to the rig's sensor (bearingmodel.measurement.TransferPath), all or none: resonance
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
    """List the bearings of a bearing table, in the order of its rows.

    Parameters
    ----------
    path : pathlib.Path or None, default None
        A bearing table of the user's (the columns of :data:`REQUIRED_BEARING_COLUMNS` and any of
        :data:`OPTIONAL_BEARING_COLUMNS`); None: the packaged ``bearingmodel/tables/bearings.csv``.

    Returns
    -------
    list of str
        The names in the table's ``name`` column.

    Raises
    ------
    ValueError
        If the table does not exist or lacks a required column.

    See Also
    --------
    bearingmodel.model.bearing.load_bearing : One of them, in SI units.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> bm.bearing_names()
    ['SKF6205', 'MFPT_NICE', 'SKF6203']
    """
    return list(_Table(path or table_path("bearings.csv"), REQUIRED_BEARING_COLUMNS, "bearing").rows)


def load_bearing(name: str = "SKF6205", path: Path | None = None) -> Bearing:
    """Load a bearing from a bearing table by name, converted to SI units.

    The table gives lengths in mm (the clearance in um), the contact angle in degrees, Young's
    modulus in GPa and the stiffness in N/mm^1.5; a blank or missing optional column takes the
    :class:`Bearing` default.

    Parameters
    ----------
    name : str, default "SKF6205"
        Row of the table: the paper's SKF 6205 by default.
    path : pathlib.Path or None, default None
        A bearing table of the user's; None: the packaged ``bearingmodel/tables/bearings.csv``.

    Returns
    -------
    Bearing
        The bearing, in SI units.

    Raises
    ------
    ValueError
        If the table does not exist, lacks a required column, has no row ``name``, or holds a value
        that is empty (where required), not a number, or out of range; the message names the
        file, the row and the column.

    See Also
    --------
    bearingmodel.model.bearing.bearing_names : The names a table holds.
    bearingmodel.model.bearing.load_rig : A rig with its bearing.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> b = bm.load_bearing("SKF6205")
    >>> print(b.n_balls, f"{b.ball_diameter * 1e3:.2f} mm", f"{b.clearance * 1e6:.0f} um")
    9 7.94 mm 20 um
    >>> print(f"K = {b.load_deflection_constant:.4e} N/m^1.5")
    K = 1.5679e+09 N/m^1.5
    """
    table = _Table(path or table_path("bearings.csv"), REQUIRED_BEARING_COLUMNS, "bearing")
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
    """Load a rig from a rig table by name, with its bearing, converted to SI units.

    The rig's ``bearing`` column names a row of ``bearing_path``, so a user's rig can use a bearing
    from the user's own file. The sensor columns (:data:`SENSOR_COLUMNS`) are filled all or none: all
    give the rig a :class:`~bearingmodel.measurement.TransferPath`, none leave ``sensor`` None.

    Parameters
    ----------
    name : str, default "kulkarni2014"
        Row of the rig table: the paper's rig (Table 1 and Section 3.1) by default.
    path : pathlib.Path or None, default None
        A rig table of the user's; None: the packaged ``bearingmodel/tables/rigs.csv``.
    bearing_path : pathlib.Path or None, default None
        The bearing table the rig's bearing is read from; None: the packaged
        ``bearingmodel/tables/bearings.csv``.

    Returns
    -------
    Rig
        The rig, in SI units (the shaft speed converted from rpm to rad/s).

    Raises
    ------
    ValueError
        If a table does not exist, lacks a required column, has no such row, holds a bad value, or
        fills only some of the sensor columns; the message names the file, the row and the column.

    See Also
    --------
    bearingmodel.model.bearing.load_bearing : A bearing alone.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> rig = bm.load_rig()
    >>> print(rig.bearing.name, rig.mass, rig.damping, rig.load, f"{rig.shaft_speed_rpm:.0f} rpm")
    SKF6205 4.0 200.0 424.0 2400 rpm
    >>> rig.sensor is None
    True
    """
    table = _Table(path or table_path("rigs.csv"), REQUIRED_RIG_COLUMNS, "rig")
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
