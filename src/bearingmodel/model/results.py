"""Simulated time histories as labelled data: :class:`~bearingmodel.model.results.Result`, its xarray form, sweeps.

:meth:`Result.to_xarray` gives an ``xarray.Dataset`` with dimensions ``(case, time)`` and, per
defect slot, ``(case, defect)``; every case parameter is a coordinate (``case_number`` is the
case's row in the run, for arrays computed from the outputs, such as spectra), every coordinate and output
carries its SI unit in ``attrs["units"]``. :func:`~bearingmodel.analysis.sweeps.sweep` builds the
cases of a full (or zipped) grid of parameters (:func:`grid`, :func:`sweep_cases`), simulates them in
one call and indexes ``case`` by the swept values (:func:`label_cases`), so a study selects by value
(``ds.sel(load=636.0)``) instead of parsing labels.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace

import numpy as np

from .._checks import check_int, check_real
from .bearing import Rig
from .case import Case
from .defects import LOCATIONS, Defect

#: The outputs a run can keep (x, y [m]; vx, vy [m/s]; ax, ay [m/s^2]), in the kernel's order.
OUTPUTS = ("x", "y", "vx", "vy", "ax", "ay")


def unit_suffix(units: str) -> str:
    """Write a unit as the tables write it in a column name: m -> m, m/s^2 -> m_s2, N/m^1.5 -> N_m1.5.

    Parameters
    ----------
    units : str
        A unit as the coordinates carry it (``attrs["units"]``).

    Returns
    -------
    str
        The unit with "/" replaced by "_" and "^" dropped.

    Examples
    --------
    >>> from bearingmodel.model.results import unit_suffix
    >>> unit_suffix("m/s^2"), unit_suffix("N/m^1.5")
    ('m_s2', 'N_m1.5')
    """
    return units.replace("/", "_").replace("^", "")


#: Outputs of a run: name -> (SI units, description).
OUTPUT_ATTRS = {
    "x": ("m", "displacement of the rotor along the load (X)"),
    "y": ("m", "displacement of the rotor across the load (Y)"),
    "vx": ("m/s", "velocity along X"),
    "vy": ("m/s", "velocity along Y"),
    "ax": ("m/s^2", "acceleration along X"),
    "ay": ("m/s^2", "acceleration along Y"),
}
#: Coordinates of the cases (dimension case): name -> (units, description).
CASE_COORDS = {
    "label": ("", "the case's label"),
    "load": ("N", "radial load W along +X"),
    "clearance": ("m", "radial clearance gamma (Eq. 5a)"),
    "stiffness": ("N/m^1.5", "ball load-deflection constant K (Eq. 6a)"),
    "speed": ("rad/s", "mean shaft speed over the run"),
    "speed_profile": ("", "kind of speed profile (constant, ramp, sinusoidal, tachometer)"),
    "n_defects": ("", "number of defects of the case"),
    "slip": ("", "standard deviation of each ball's wander about its kinematic position, in ball spacings"),
    "seed": ("", "seed of the slip's random stream"),
    "x0": ("m", "the case's own initial displacement along X (only when a case sets one)"),
    "y0": ("m", "the case's own initial displacement along Y (only when a case sets one)"),
}
#: Coordinates of the defect slots (dimensions case, defect): name -> (units, description).
DEFECT_COORDS = {
    "defect_location": ("", "outer, inner or ball ('' for an empty slot)"),
    "defect_position": ("rad", "leading edge of the defect (NaN for an empty slot)"),
    "defect_width": ("m", "width L along the surface"),
    "defect_depth": ("m", "depth as given (NaN: the geometric drop; a pit's, from the case's static equilibrium)"),
    "defect_amplitude": ("m", "pulse amplitude used: the depth, or the geometric drop"),
    "defect_shape": ("", "pulse shape"),
    "defect_ball": ("", "ball carrying a rolling-element defect (-1 otherwise)"),
}


def case_parameters(rig, cases, stiffness: float) -> dict:
    """Resolve the load W [N], clearance gamma [m] and stiffness K [N/m^1.5] of every case.

    Each is the case's own value, else the rig's (load, the bearing's clearance) or ``stiffness``
    (the call's or the bearing's K). The one place a case's None is resolved, for the solver and
    for the labelled results.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig whose values stand in for None.
    cases : sequence of Case
        The cases.
    stiffness : float
        K [N/m^1.5] for cases that do not set their own.

    Returns
    -------
    dict of str to numpy.ndarray
        ``"load"`` [N], ``"clearance"`` [m] and ``"stiffness"`` [N/m^1.5], one value per case.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.results import case_parameters
    >>> rig = bm.load_rig()
    >>> p = case_parameters(rig, [bm.Case(), bm.Case(load=600.0)], rig.bearing.load_deflection_constant)
    >>> p["load"].tolist(), (p["clearance"] * 1e6).round(3).tolist()
    ([424.0, 600.0], [20.0, 20.0])
    """
    return {
        "load": np.array([rig.load if c.load is None else c.load for c in cases], float),
        "clearance": np.array([rig.bearing.clearance if c.clearance is None else c.clearance for c in cases], float),
        "stiffness": np.array([stiffness if c.stiffness is None else c.stiffness for c in cases], float),
    }


@dataclass(frozen=True)
class Result:
    """Time histories of a batch of cases: arrays of shape (cases, samples), SI units.

    Made by :func:`~bearingmodel.model.dynamics.simulate`. Outputs not asked for (``outputs=``) are
    ``None``.

    Parameters
    ----------
    t : numpy.ndarray
        Sample times [s], shape (samples,).
    cases : tuple of Case
        The cases, in the order of the arrays' first axis.
    dt : float
        Time step of the integration [s].
    integrator : str
        The integrator used.
    rig : bearingmodel.model.bearing.Rig or None, default None
        The rig simulated (its values stand in for a case's ``None`` fields).
    x, y : numpy.ndarray or None, default None
        Displacement of the rotor along and across the load [m].
    vx, vy : numpy.ndarray or None, default None
        Velocity [m/s].
    ax, ay : numpy.ndarray or None, default None
        Acceleration [m/s^2].
    info : dict, default {}
        The rest of the run's settings (steps, ``every``, initial state, stiffness, speed profiles,
        and the cage speed and BPFO of a run at one constant speed).

    Examples
    --------
    >>> import bearingmodel as bm
    >>> r = bm.simulate(bm.load_rig(), [bm.Case(), bm.Case(load=600.0, label="heavy")], t_end=0.01)
    >>> r.x.shape, round(float(r.sample_rate), 1), r.outputs()
    ((2, 574), 57306.6, ['x', 'y', 'vx', 'vy', 'ax', 'ay'])
    """

    t: np.ndarray
    cases: tuple
    dt: float
    integrator: str
    rig: Rig | None = None
    x: np.ndarray | None = None
    y: np.ndarray | None = None
    vx: np.ndarray | None = None
    vy: np.ndarray | None = None
    ax: np.ndarray | None = None
    ay: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @property
    def sample_rate(self) -> float:
        """Sample rate of the kept samples [Hz]."""
        return 1.0 / (self.t[1] - self.t[0])

    def outputs(self) -> list[str]:
        """Return the names of the outputs kept (those that are not None).

        Returns
        -------
        list of str
            Among "x", "y", "vx", "vy", "ax", "ay", in that order.
        """
        return [k for k in OUTPUTS if getattr(self, k) is not None]

    def _subset(self, rows, t=None, keep=slice(None)):
        arrays = {k: getattr(self, k)[rows][:, keep] for k in self.outputs()}
        info = dict(self.info)
        if "speed_profiles" in info:
            info["speed_profiles"] = tuple(np.asarray(info["speed_profiles"], dtype=object)[rows])
        return Result(
            t=self.t if t is None else t,
            cases=tuple(np.asarray(self.cases, dtype=object)[rows]),
            dt=self.dt,
            integrator=self.integrator,
            rig=self.rig,
            info=info,
            **arrays,
        )

    def case(self, i: int) -> "Result":
        """Return the ``i``-th case alone.

        Parameters
        ----------
        i : int
            Index of the case; negative counts from the end.

        Returns
        -------
        Result
            Arrays of shape (1, samples).

        Raises
        ------
        ValueError
            If ``i`` is out of range.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> r = bm.simulate(bm.load_rig(), [bm.Case(), bm.Case(load=600.0, label="heavy")], t_end=0.01)
        >>> one = r.case(-1)
        >>> one.x.shape, one.cases[0].label
        ((1, 574), 'heavy')
        """
        i = check_int("case index", i, lo=-len(self.cases), hi=len(self.cases) - 1) % len(self.cases)
        return self._subset(slice(i, i + 1))

    def after(self, t_discard: float) -> "Result":
        """Drop the start-up transient: keep the samples with t >= ``t_discard``.

        Parameters
        ----------
        t_discard : float
            Start of the kept samples [s], in [0, last sample time).

        Returns
        -------
        Result
            The later samples of every case.

        Raises
        ------
        ValueError
            If ``t_discard`` is out of range.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> r = bm.simulate(bm.load_rig(), t_end=0.05)
        >>> late = r.after(0.04)
        >>> late.x.shape, round(float(late.t[0]), 5)
        ((1, 573), 0.04001)
        """
        t0 = check_real("t_discard", t_discard, lo=0.0, hi=float(self.t[-1]), hi_open=True, unit=" s")
        keep = self.t >= t0 - 1e-12 * max(1.0, t0)
        return self._subset(slice(None), t=self.t[keep], keep=keep)

    def to_dataframe(self):
        """Return a long table: one row per case and sample.

        Returns
        -------
        pandas.DataFrame
            Columns ``case`` (the case's position), ``label``, ``t`` [s] and the kept outputs (SI).

        Examples
        --------
        >>> import bearingmodel as bm
        >>> df = bm.simulate(bm.load_rig(), [bm.Case(), bm.Case(load=600.0)], t_end=0.01).to_dataframe()
        >>> df.shape, list(df.columns)
        ((1148, 9), ['case', 'label', 't', 'x', 'y', 'vx', 'vy', 'ax', 'ay'])
        """
        import pandas as pd

        n, m = len(self.cases), len(self.t)
        data = {
            "case": np.repeat(np.arange(n), m),
            "label": np.repeat([c.label for c in self.cases], m),
            "t": np.tile(self.t, n),
        }
        for k in self.outputs():
            data[k] = getattr(self, k).ravel()
        return pd.DataFrame(data)

    def case_values(self) -> dict:
        """Return the resolved parameters of every case (the rig's or the call's value where a case says None).

        Returns
        -------
        dict of str to list or numpy.ndarray
            One value per case for ``label``, ``load`` [N], ``clearance`` [m], ``stiffness``
            [N/m^1.5], ``speed`` (the mean over the run) [rad/s], ``speed_profile``, ``n_defects``,
            ``slip`` and ``seed``; ``x0`` and ``y0`` [m] when a case sets its own.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> r = bm.simulate(bm.load_rig(), [bm.Case(), bm.Case(load=600.0)], t_end=0.01)
        >>> r.case_values()["load"].tolist()
        [424.0, 600.0]
        """
        rig = self.rig
        profiles = self.info.get("speed_profiles") or (None,) * len(self.cases)
        K0 = self.info.get("stiffness", rig.bearing.load_deflection_constant)
        t_end = float(self.t[-1]) if self.t[-1] > 0 else self.dt
        return {
            "label": [c.label for c in self.cases],
            **case_parameters(rig, self.cases, K0),
            "speed": [float(rig.shaft_speed) if p is None else p.mean_speed(t_end) for p in profiles],
            "speed_profile": ["constant" if p is None else p.kind for p in profiles],
            "n_defects": [len(c.defects) for c in self.cases],
            "slip": [c.slip for c in self.cases],
            "seed": [c.seed for c in self.cases],
        } | (
            {
                "x0": [float(self.info.get("x0", 0.0)) if c.x0 is None else c.x0 for c in self.cases],
                "y0": [float(self.info.get("y0", 0.0)) if c.y0 is None else c.y0 for c in self.cases],
            }
            if any(c.x0 is not None or c.y0 is not None for c in self.cases)
            else {}
        )

    def to_xarray(self, defect_slots: int | None = None):
        """Return an ``xarray.Dataset``: outputs on (case, time), case parameters as coordinates, SI units.

        Every coordinate and output carries its unit in ``attrs["units"]`` (:data:`OUTPUT_ATTRS`,
        :data:`CASE_COORDS`, :data:`DEFECT_COORDS`); the defects are on (case, defect), an empty
        slot holding NaN or "".

        Parameters
        ----------
        defect_slots : int or None, default None
            Length of the ``defect`` dimension, at least the most defects of a case; None: that
            number, at least one (a sweep run in chunks gives every chunk the sweep's).

        Returns
        -------
        xarray.Dataset
            The outputs, the case and defect coordinates, and the run's settings in ``attrs``.

        Raises
        ------
        ValueError
            If the result has no rig, or ``defect_slots`` is too small.

        See Also
        --------
        bearingmodel.model.results.cases_from_dataset : The cases back from the Dataset.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> r = bm.simulate(bm.load_rig(), [bm.Case(), bm.Case(load=600.0)], t_end=0.01)
        >>> ds = r.to_xarray(defect_slots=2)
        >>> dict(ds.sizes), ds["x"].attrs["units"], ds["load"].values.tolist()
        ({'case': 2, 'time': 574, 'defect': 2}, 'm', [424.0, 600.0])
        """
        import xarray as xr

        if self.rig is None:
            raise ValueError("to_xarray needs the rig of the run (Result.rig is None)")
        bearing = self.rig.bearing
        values = self.case_values()
        n_def = max([len(c.defects) for c in self.cases] + [1])
        if defect_slots is not None:
            n_def = check_int("defect_slots", defect_slots, lo=n_def)
        B = len(self.cases)
        dvals = {
            "defect_location": np.full((B, n_def), "", dtype=object),
            "defect_position": np.full((B, n_def), np.nan),
            "defect_width": np.full((B, n_def), np.nan),
            "defect_depth": np.full((B, n_def), np.nan),
            "defect_amplitude": np.full((B, n_def), np.nan),
            "defect_shape": np.full((B, n_def), "", dtype=object),
            "defect_ball": np.full((B, n_def), -1, dtype=np.int64),
        }
        for b, c in enumerate(self.cases):
            for j, d in enumerate(c.defects):
                dvals["defect_location"][b, j] = d.location
                dvals["defect_position"][b, j] = d.position
                dvals["defect_width"][b, j] = d.width
                dvals["defect_depth"][b, j] = np.nan if d.depth is None else d.depth
                dvals["defect_amplitude"][b, j] = d.amplitude(bearing)
                dvals["defect_shape"][b, j] = d.shape
                dvals["defect_ball"][b, j] = d.ball if d.site.on_ball else -1
        coords = {
            "time": ("time", self.t, {"units": "s", "long_name": "time"}),
            "case_number": ("case", np.arange(B), {"units": "", "long_name": "position of the case in the run"}),
        }
        for k, v in values.items():
            units, desc = CASE_COORDS[k]
            arr = np.array(v, dtype=object if k in ("label", "speed_profile") else None)
            coords[k] = ("case", arr.astype(str) if arr.dtype == object else arr, {"units": units, "long_name": desc})
        for k, v in dvals.items():
            units, desc = DEFECT_COORDS[k]
            coords[k] = (
                ("case", "defect"),
                v.astype(str) if v.dtype == object else v,
                {"units": units, "long_name": desc},
            )
        data = {
            k: (("case", "time"), getattr(self, k), {"units": OUTPUT_ATTRS[k][0], "long_name": OUTPUT_ATTRS[k][1]})
            for k in self.outputs()
        }
        attrs = {
            "dt": self.dt,
            "dt_units": "s",
            "sample_rate_Hz": self.sample_rate,
            "integrator": self.integrator,
            "rig": self.rig.name,
            "bearing": bearing.name,
            "mass_kg": self.rig.mass,
            "damping_N_s_per_m": self.rig.damping,
            "cage_angle_rad": float(self.info.get("cage_angle", 0.0)),
            "x0_m": float(self.info.get("x0", 1e-6)),
            "y0_m": float(self.info.get("y0", 1e-6)),
            "every": int(self.info.get("every", 1)),
            "vx0_m_s": float(self.info.get("v0", (0.0, 0.0))[0]),
            "vy0_m_s": float(self.info.get("v0", (0.0, 0.0))[1]),
            "source": "bearingmodel: Kulkarni & Sahasrabudhe (2014) Eqs. 10-11",
        }
        return xr.Dataset(data, coords=coords, attrs=attrs)


def cases_from_dataset(ds) -> tuple:
    """Rebuild the :class:`~bearingmodel.model.case.Case` objects a Dataset of :meth:`~bearingmodel.model.results.Result.to_xarray` describes.

    Every parameter is written out (a case's ``None`` comes back as the value it stood for). Only
    constant speeds can be rebuilt; other profiles are refused by name. A swept axis that moved a
    coordinate's numbers to ``<axis>_value`` (:func:`label_cases`) is read from there.

    Parameters
    ----------
    ds : xarray.Dataset
        A Dataset of :meth:`Result.to_xarray` (or of a sweep).

    Returns
    -------
    tuple of Case
        One case per entry of the ``case`` dimension.

    Raises
    ------
    ValueError
        If a case has a speed profile other than a constant speed.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> r = bm.simulate(bm.load_rig(), bm.Case(defects=(bm.Defect.from_mm_deg(1.0),)), t_end=0.01, outputs="x")
    >>> (case,) = bm.cases_from_dataset(r.to_xarray())
    >>> case.load, case.defects[0].width, round(case.speed, 3)
    (424.0, 0.001, 251.327)
    """
    out = []
    for b in range(ds.sizes["case"]):
        kind = str(ds["speed_profile"].values[b])
        if kind != "constant":
            raise ValueError(
                f"case {b} has a {kind!r} speed profile: only constant speeds can be rebuilt from a "
                "Dataset (keep the profile object to rerun it)"
            )
        defects = []
        for j in range(int(ds.n_defects.values[b])):
            depth = float(ds.defect_depth.values[b, j])
            loc = str(ds.defect_location.values[b, j])
            defects.append(
                Defect(
                    position=float(ds.defect_position.values[b, j]),
                    width=float(ds.defect_width.values[b, j]),
                    depth=None if math.isnan(depth) else depth,
                    shape=str(ds.defect_shape.values[b, j]),
                    location=loc,
                    ball=max(int(ds.defect_ball.values[b, j]), 0),
                )
            )
        value = lambda k, b=b: float(ds[f"{k}_value" if f"{k}_value" in ds.coords else k].values[b])
        out.append(
            Case(
                load=value("load"),
                defects=tuple(defects),
                clearance=value("clearance"),
                stiffness=value("stiffness"),
                speed=value("speed"),
                label=str(ds["label"].values[b]),
                slip=value("slip") if "slip" in ds.coords or "slip_value" in ds.coords else 0.0,
                seed=int(ds["seed"].values[b]) if "seed" in ds.coords else 0,
                x0=float(ds["x0"].values[b]) if "x0" in ds.coords else None,
                y0=float(ds["y0"].values[b]) if "y0" in ds.coords else None,
            )
        )
    return tuple(out)


#: Units of every sweep axis, from the coordinates they set (defect_position -> position, ...).
AXIS_UNITS = (
    {k: u for k, (u, _) in CASE_COORDS.items()}
    | {k[len("defect_") :]: u for k, (u, _) in DEFECT_COORDS.items()}
    | {"noise_density": "(m/s^2)/sqrt(Hz)"}  # the sensor's noise (sweep with sensor=)
)
#: Sweep axes that set a field of the case.
CASE_AXES = ("load", "clearance", "stiffness", "speed", "slip", "seed")
#: Sweep axes that set a field of the defect template (``location="none"``: no defect).
DEFECT_AXES = ("position", "width", "depth", "shape", "location", "ball")
#: Sweep axes of the sensor's signal (with ``sensor=``).
SIGNAL_AXES = ("noise_density",)


def grid(axes: dict, zipped: bool = False) -> list[dict]:
    """Combine the values of sweep axes: the full product, or element by element if ``zipped``.

    Parameters
    ----------
    axes : dict
        ``{name: values}``; a dict of values (``{label: value}``) puts the labels in the index and
        the values in the cases.
    zipped : bool, default False
        Pair the axes element by element (they must have the same length) instead of taking their
        product.

    Returns
    -------
    list of dict
        One ``{name: (index value, value)}`` per combination, the first axis varying slowest.

    Raises
    ------
    ValueError
        If an axis has no values, or zipped axes differ in length.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> [{k: v for k, (_, v) in c.items()} for c in bm.grid({"load": [300.0, 600.0], "clearance": [0.0, 2e-5]})]
    [{'load': 300.0, 'clearance': 0.0}, {'load': 300.0, 'clearance': 2e-05}, {'load': 600.0, 'clearance': 0.0}, {'load': 600.0, 'clearance': 2e-05}]
    >>> len(bm.grid({"load": [300.0, 600.0], "clearance": [0.0, 2e-5]}, zipped=True))
    2
    >>> bm.grid({"load": {"low": 300.0, "high": 600.0}})
    [{'load': ('low', 300.0)}, {'load': ('high', 600.0)}]
    """
    items = []
    for name, vals in axes.items():
        pairs = (
            list(vals.items()) if isinstance(vals, dict) else [(v, v) for v in np.asarray(vals, dtype=object).tolist()]
        )
        if not pairs:
            raise ValueError(f"sweep axis {name!r} has no values")
        items.append((name, pairs))
    if zipped:
        n = {len(p) for _, p in items}
        if len(n) > 1:
            raise ValueError(
                f"zipped sweep axes must have the same length; got { {name: len(p) for name, p in items} }"
            )
        combos = zip(*(p for _, p in items))
    else:
        combos = itertools.product(*(p for _, p in items))
    return [{name: pair for (name, _), pair in zip(items, combo)} for combo in combos]


def sweep_cases(axes: dict, defect=None, zipped: bool = False, healthy: bool = False, sensor: bool = False):
    """Build the cases of a sweep over ``axes`` and one index row per case.

    The cases of :func:`~bearingmodel.analysis.sweeps.sweep`. A ``location`` of ``"none"`` makes a
    case without defect; its defect axes are indexed as missing (NaN, "none"), and a fault-free case
    that another combination already gave is not repeated.

    Parameters
    ----------
    axes : dict
        ``{name: values}`` (as in :func:`grid`); the names among :data:`CASE_AXES`,
        :data:`DEFECT_AXES` and, with ``sensor``, :data:`SIGNAL_AXES`.
    defect : Defect or None, default None
        The defect template the defect axes change (required with a defect axis).
    zipped : bool, default False
        Pair the axes element by element instead of taking their product.
    healthy : bool, default False
        Add the fault-free case of every combination of the non-defect axes, with an index column
        ``defective``.
    sensor : bool, default False
        Allow the axes of the sensor's signal (``noise_density`` [(m/s^2)/sqrt(Hz)]).

    Returns
    -------
    cases : tuple of Case
        The cases, in the order of :func:`grid` (the healthy ones last).
    index : list of dict
        One ``{axis: index value}`` row per case.
    noise : numpy.ndarray or None
        The noise density of every case, or None without a ``noise_density`` axis.

    Raises
    ------
    ValueError
        If an axis is unknown or empty, a defect axis has no template, a location is not one of
        the defect locations or "none" (or "none" comes with ``healthy``), or a noise density is
        negative.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"location": ["outer", "none"], "width": [1e-3, 2e-3]}, defect=bm.Defect(0.0, 1e-3))
    >>> len(cases), index, noise
    (3, [{'location': 'outer', 'width': 0.001}, {'location': 'outer', 'width': 0.002}, {'location': 'none', 'width': nan}], None)
    """
    allowed = CASE_AXES + DEFECT_AXES + (SIGNAL_AXES if sensor else ())
    unknown = [k for k in axes if k not in allowed]
    if unknown:
        extra = f" ({list(SIGNAL_AXES)} need sensor=)" if any(k in SIGNAL_AXES for k in unknown) else ""
        raise ValueError(f"sweep axes {unknown} are not allowed; allowed: {list(allowed)}{extra}")
    if not axes:
        raise ValueError(f"sweep needs at least one axis; allowed: {list(allowed)}")
    if defect is not None and not isinstance(defect, Defect):
        raise ValueError(f"defect must be a Defect template or None; got {type(defect).__name__}")
    if defect is None and any(k in DEFECT_AXES for k in axes):
        raise ValueError(
            f"sweep axes {[k for k in axes if k in DEFECT_AXES]} change the defect: give a defect template"
        )
    combos = grid(axes, zipped)
    if "location" in axes:
        allowed_loc = [*LOCATIONS, "none"]
        for v in {c["location"][1] for c in combos}:
            if v not in allowed_loc:
                raise ValueError(f"sweep axis location = {v!r} is not a location: allowed {allowed_loc}")
        if healthy and any(c["location"][1] == "none" for c in combos):
            raise ValueError("location 'none' and healthy=True both add the fault-free cases: use one of them")
    if "noise_density" in axes:
        for c in combos:
            check_real("noise_density", c["noise_density"][1], lo=0.0, unit=" (m/s^2)/sqrt(Hz)")
    cases, index, noise, seen_none = [], [], [], set()
    for combo in combos:
        case_fields = {k: v for k, (_, v) in combo.items() if k in CASE_AXES}
        defect_fields = {k: v for k, (_, v) in combo.items() if k in DEFECT_AXES}
        none = defect_fields.get("location") == "none"
        row = {
            k: (_missing(lab) if none and k in DEFECT_AXES and k != "location" else lab)
            for k, (lab, _) in combo.items()
        }
        if none:  # the same fault-free case whatever the defect axes say: once
            key = repr(sorted(row.items(), key=lambda kv: kv[0]))
            if key in seen_none:
                continue
            seen_none.add(key)
        defects = (replace(defect, **defect_fields),) if defect is not None and not none else ()
        cases.append(Case(defects=defects, **case_fields))
        index.append(row | ({"defective": not none} if healthy else {}))
        noise.append(combo["noise_density"][1] if "noise_density" in combo else None)
    if healthy:
        seen = {}
        for combo in combos:
            key = tuple((k, combo[k][0]) for k in combo if k not in DEFECT_AXES)
            if key not in seen:
                seen[key] = {k: v for k, (_, v) in combo.items() if k in CASE_AXES}
                cases.append(Case(**seen[key]))
                index.append(
                    {k: (_missing(combo[k][0]) if k in DEFECT_AXES else combo[k][0]) for k in combo}
                    | {"defective": False}
                )
                noise.append(combo["noise_density"][1] if "noise_density" in combo else None)
    return tuple(cases), index, (None if "noise_density" not in axes else np.array(noise, float))


def label_cases(ds, index: list, dict_axes=(), label_axes=()):
    """Add one coordinate per sweep axis to a Dataset, from the index rows.

    An axis in ``dict_axes`` keeps its numbers in ``<axis>_value``, an axis in ``label_axes`` is
    written as strings (labels carry no unit; their numbers keep theirs). No index is set
    (:func:`~bearingmodel.analysis.sweeps.sweep` sets it).

    Parameters
    ----------
    ds : xarray.Dataset
        A Dataset of :meth:`Result.to_xarray`.
    index : list of dict
        The index rows of :func:`sweep_cases`, one per case.
    dict_axes : sequence of str, default ()
        Axes given as ``{label: value}``.
    label_axes : sequence of str, default ()
        Axes written as strings (:func:`label_axes_of`).

    Returns
    -------
    xarray.Dataset
        ``ds`` with a coordinate ``swept <axis>`` on ``case`` per axis.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.model.results import label_axes_of, label_cases, sweep_cases
    >>> cases, index, _ = sweep_cases({"load": {"low": 300.0, "high": 600.0}})
    >>> ds = bm.simulate(bm.load_rig(), cases, t_end=0.01, outputs="x").to_xarray()
    >>> ds = label_cases(ds, index, dict_axes=("load",), label_axes=label_axes_of(index))
    >>> ds["load"].values.tolist(), ds["load_value"].values.tolist()
    (['low', 'high'], [300.0, 600.0])
    """
    for k in index[0]:
        if (k in dict_axes or k in label_axes) and k in ds.coords:  # labels in the index, the numbers beside them
            ds = ds.rename_vars({k: f"{k}_value"})
        col = [row[k] for row in index]
        labels = k in label_axes
        if labels:
            col = [str(v) for v in col]
        units = "" if labels else AXIS_UNITS.get(k, "")  # labels carry none; their numbers keep them
        kind = "swept" if k in CASE_AXES + DEFECT_AXES + SIGNAL_AXES + ("defective",) else "label"  # sweep's labels=
        ds = ds.assign_coords({k: ("case", np.array(col), {"units": units, "long_name": f"{kind} {k}"})})
    return ds


def label_axes_of(index: list) -> tuple:
    """Find the axes whose index values are written as strings.

    Those with any value that is not a number (a string, a speed profile: its repr), and always
    ``shape`` and ``location``.

    Parameters
    ----------
    index : list of dict
        The index rows of :func:`sweep_cases`.

    Returns
    -------
    tuple of str
        The axes, in the order of the rows' keys.

    Examples
    --------
    >>> from bearingmodel.model.results import label_axes_of
    >>> label_axes_of([{"load": "low", "width": 1e-3}, {"load": "high", "width": 2e-3}])
    ('load',)
    """
    number = (int, float, bool, np.integer, np.floating, np.bool_)
    return tuple(
        k for k in index[0] if k in ("shape", "location") or any(not isinstance(row[k], number) for row in index)
    )


def _missing(label):
    """The index value of a healthy case on a defect axis: NaN for numbers, 'none' for labels."""
    return "none" if isinstance(label, str) else np.nan
