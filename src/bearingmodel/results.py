"""Simulated time histories as labelled data: :class:`Result`, its xarray form, and parameter sweeps.

:meth:`Result.to_xarray` gives an :class:`xarray.Dataset` with dimensions ``(case, time)`` and, per
defect slot, ``(case, defect)``; every case parameter is a coordinate (``case_number`` is the
case's row in the run, for arrays computed from the outputs, such as spectra), every coordinate and output
carries its SI unit in ``attrs["units"]``. :func:`sweep` builds the cases of a full (or zipped) grid
of parameters, simulates them in one call and indexes ``case`` by the swept values, so a study
selects by value (``ds.sel(load=636.0)``) instead of parsing labels.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace

import numpy as np

from ._checks import check_int, check_real

OUTPUTS = ("x", "y", "vx", "vy", "ax", "ay")


def unit_suffix(units: str) -> str:
    """A unit as the tables write it in a column name: m -> m, m/s^2 -> m_s2, N/m^1.5 -> N_m1.5."""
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
#: Coordinates of the cases and of their defects: name -> (units, description).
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
DEFECT_COORDS = {
    "defect_location": ("", "outer, inner or ball ('' for an empty slot)"),
    "defect_position": ("rad", "leading edge of the defect (NaN for an empty slot)"),
    "defect_width": ("m", "width L along the surface"),
    "defect_depth": ("m", "depth as given (NaN: the geometric drop)"),
    "defect_amplitude": ("m", "pulse amplitude used: the depth, or the geometric drop"),
    "defect_shape": ("", "pulse shape"),
    "defect_ball": ("", "ball carrying a rolling-element defect (-1 otherwise)"),
}


def case_parameters(rig, cases, stiffness: float) -> dict:
    """Load W [N], clearance gamma [m] and stiffness K [N/m^1.5] of every case: the case's own value,
    else the rig's (load, the bearing's clearance) or ``stiffness`` (the call's or the bearing's K).
    The one place a case's None is resolved, for the solver and for the labelled results."""
    return {
        "load": np.array([rig.load if c.load is None else c.load for c in cases], float),
        "clearance": np.array([rig.bearing.clearance if c.clearance is None else c.clearance for c in cases], float),
        "stiffness": np.array([stiffness if c.stiffness is None else c.stiffness for c in cases], float),
    }


@dataclass(frozen=True)
class Result:
    """Time histories of a batch of cases: arrays of shape (cases, samples), SI units.

    Outputs not asked for (``outputs=``) are ``None``. ``t`` holds the sample times [s]; ``rig`` the
    rig simulated (its values stand in for a case's ``None`` fields).
    """

    t: np.ndarray
    cases: tuple
    dt: float
    integrator: str
    rig: object = None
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
        """The ``i``-th case alone (arrays of shape (1, samples))."""
        i = check_int("case index", i, lo=-len(self.cases), hi=len(self.cases) - 1) % len(self.cases)
        return self._subset(slice(i, i + 1))

    def after(self, t_discard: float) -> "Result":
        """Drop the start-up transient: samples with t >= ``t_discard`` [s]."""
        t0 = check_real("t_discard", t_discard, lo=0.0, hi=float(self.t[-1]), hi_open=True, unit=" s")
        keep = self.t >= t0 - 1e-12 * max(1.0, t0)
        return self._subset(slice(None), t=self.t[keep], keep=keep)

    def to_dataframe(self):
        """Long table: one row per case and sample, columns case, label, t and the outputs."""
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
        """The resolved parameters of every case (the rig's or the call's value where a case says None)."""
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
        """An :class:`xarray.Dataset`: outputs on (case, time), case parameters as coordinates, SI units.

        ``defect_slots``: the length of the ``defect`` dimension (default: the most defects of a case,
        at least one; a sweep run in chunks gives every chunk the sweep's)."""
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
    """The :class:`~bearingmodel.dynamics.Case` objects a Dataset of :meth:`Result.to_xarray` describes.

    Every parameter is written out (a case's ``None`` comes back as the value it stood for). Only
    constant speeds can be rebuilt; other profiles are refused by name.
    """
    from .defects import Defect
    from .dynamics import Case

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
#: Sweep axes that set a field of the case, and those that set a field of the defect template
#: (``location="none"``: no defect), and those of the sensor's signal (with ``sensor=``).
CASE_AXES = ("load", "clearance", "stiffness", "speed", "slip", "seed")
DEFECT_AXES = ("position", "width", "depth", "shape", "location", "ball")
SIGNAL_AXES = ("noise_density",)


def grid(axes: dict, zipped: bool = False) -> list[dict]:
    """The combinations of ``axes`` ({name: values}): the full product, or element by element if ``zipped``.

    A dict of values ({label: value}) puts the labels in the index and the values in the cases.
    Returns one {name: (index value, value)} per combination, the first axis varying slowest.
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
    """The cases of a sweep over ``axes`` (see :func:`sweep`) and one index row per case.

    Returns (cases, index rows {axis: label}, noise densities per case or None). A ``location`` of
    ``"none"`` makes a case without defect; its defect axes are indexed as missing (NaN, "none"),
    and a fault-free case that another combination already gave is not repeated.
    """
    from .defects import LOCATIONS, Defect
    from .dynamics import Case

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
    """``ds`` (a Dataset of :meth:`Result.to_xarray`) with one coordinate per sweep axis, from the
    index rows; an axis in ``dict_axes`` keeps its numbers in ``<axis>_value``, an axis in
    ``label_axes`` is written as strings. No index is set (:func:`sweep` sets it)."""
    for k in index[0]:
        if (k in dict_axes or k in label_axes) and k in ds.coords:  # labels in the index, the numbers beside them
            ds = ds.rename_vars({k: f"{k}_value"})
        col = [row[k] for row in index]
        labels = k in label_axes
        if labels:
            col = [str(v) for v in col]
        units = "" if labels else AXIS_UNITS.get(k, "")  # labels carry none; their numbers keep them
        ds = ds.assign_coords({k: ("case", np.array(col), {"units": units, "long_name": f"swept {k}"})})
    return ds


def label_axes_of(index: list) -> tuple:
    """The axes whose index values are written as strings: those with any value that is not a
    number (a string, a speed profile: its repr)."""
    number = (int, float, bool, np.integer, np.floating, np.bool_)
    return tuple(
        k for k in index[0] if k in ("shape", "location") or any(not isinstance(row[k], number) for row in index)
    )


def sweep(
    rig,
    *,
    t_end: float,
    defect=None,
    zipped: bool = False,
    healthy: bool = False,
    t_discard: float = 0.0,
    simulate_kwargs=None,
    sensor=None,
    fs: float | None = None,
    executor=None,
    store=None,
    chunk: int = 256,
    progress=None,
    dtype: str = "float64",
    **axes,
):
    """Simulate a grid of parameters and return the labelled :class:`xarray.Dataset`.

    ``axes``: case parameters (:data:`CASE_AXES`: load [N], clearance [m], stiffness [N/m^1.5],
    speed [rad/s or SpeedProfile], slip [ball spacings], seed) and fields of the ``defect`` template (:data:`DEFECT_AXES`,
    in the Defect's SI units; ``location="none"`` for a case without defect), each a sequence of values or a {label: value} dict. The full product
    is simulated (element by element with ``zipped=True``). ``healthy=True`` adds one healthy case
    for each combination of the case axes and a ``defective`` index level. ``case`` is indexed by
    the swept axes (a pandas MultiIndex), so ``ds.sel(load=636.0, defective=True)`` selects by value;
    an axis given as a dict indexes its labels and keeps the numbers in ``<axis>_value``. (Read a
    coordinate as ``ds["load"]``: ``ds.load`` is the Dataset's own load method.)
    ``t_discard`` [s]: the start-up transient dropped (:meth:`Result.after`). ``simulate_kwargs`` go
    to :func:`~bearingmodel.dynamics.simulate` (dt, outputs, every, ...).

    ``sensor``: a :class:`~bearingmodel.sensor.TransferPath` (or True for the rig's): the Dataset is
    the accelerometer's signal at ``fs`` [Hz] (:func:`~bearingmodel.sensor.sensor_signal`; dt
    defaults to :func:`~bearingmodel.sensor.sensor_dt` (fs)), and ``noise_density`` may be an axis.

    At scale (:mod:`bearingmodel.scale`): ``executor`` (None: in this process; a
    ``concurrent.futures.Executor``; a ``dask.distributed.Client``) runs the cases in chunks of
    ``chunk``; ``store`` (a folder) receives the time series as Zarr and the per-case features and
    labels as Parquet as they are computed, records the chunks done, and resumes a run left unfinished.
    ``progress``: a progress bar and a summary line (default: when the terminal shows them).
    ``dtype``: of the stored signals, "float64" or "float32" (the in-memory Dataset is float64).
    """
    from . import scale

    cases, index, noise = sweep_cases(axes, defect, zipped, healthy, sensor=sensor is not None)
    job = scale.Job.make(
        rig,
        t_end=t_end,
        t_discard=t_discard,
        simulate_kwargs=simulate_kwargs,
        sensor=sensor,
        fs=fs,
        dtype=dtype,
        dict_axes=tuple(k for k in axes if isinstance(axes[k], dict)),
        label_axes=label_axes_of(index),
    )
    return scale.run(job, cases, index, noise, executor=executor, store=store, chunk=chunk, progress=progress)


def _missing(label):
    """The index value of a healthy case on a defect axis: NaN for numbers, 'none' for labels."""
    return "none" if isinstance(label, str) else np.nan
