"""Sweeps at scale: chunks of cases on an executor or a Dask cluster, streamed to Zarr and Parquet.

:func:`~bearingmodel.analysis.sweeps.sweep` builds the cases of a grid and hands them to
:func:`~bearingmodel.analysis.sweeps.run`, which splits them into chunks of ``chunk`` cases
(hundreds per task: one task per case would drown a scheduler) and runs each chunk as one batched
:func:`~bearingmodel.model.dynamics.simulate` call:

* in this process (``executor=None``), with the kernel on every core;
* on any ``concurrent.futures.Executor``, or on a ``dask.distributed.Client`` (a local or a
  remote cluster), with the kernel on one thread per task (the cluster's workers are the parallelism).

The kernel's arithmetic does not depend on how cases are batched or on the number of threads
(tested to the bit), so every way gives the same values.

A **store** is a folder:

* ``sweep.json``: what was asked (the settings, the number of cases and chunks, the package's
  version) and a fingerprint of the grid; a rerun with another grid is refused before anything is
  written;
* ``signals.zarr``: the time series on (case, time), every case coordinate written with the
  template before the first chunk runs; each chunk then writes its own region, so memory stays
  bounded by a chunk whatever the number of cases;
* ``features/part-<chunk>.parquet``: the per-case features and labels
  (:mod:`bearingmodel.analysis.features`);
* ``done/chunk-<chunk>.json``: written when a chunk's signals and features are both in place, with
  the SHA-256 of every file the chunk wrote (its chunk file of each variable, its Parquet part).

A rerun computes only the chunks without their ``done`` record. A chunk killed half-way is
rewritten whole (its region and its part file are replaced, never appended), so an interrupted and
resumed store holds the same values as an uninterrupted one. Readable without this package:
``xarray.open_zarr(store / "signals.zarr")`` and ``pandas.read_parquet(store / "features")``.

**Integrity.** Damage after the fact (a flipped bit, a file cut short or deleted, a done record
lost or edited) is found and named, never read as data:

* every array of ``signals.zarr``, coordinates included, is written with zarr's ``crc32c`` codec
  after zstd, so any reader of the store (plain xarray too) fails on a changed chunk instead of
  decoding it;
* ``sweep.json`` holds the SHA-256 of every file of the template (metadata and coordinates), and
  each done record those of its chunk's files;
* :func:`~bearingmodel.analysis.sweeps.verify` hashes the files against those records and lists
  what differs or is missing by chunk, case range and file; :func:`~bearingmodel.analysis.sweeps.open_store`,
  :func:`~bearingmodel.analysis.sweeps.read_features` and :func:`~bearingmodel.analysis.sweeps.checksum`
  verify first and refuse a damaged store with that list (:class:`~bearingmodel.analysis.sweeps.StoreDamaged`);
* a rerun of the same sweep verifies the store and recomputes exactly the chunks that fail (with
  a warning naming them), so it ends with the values of an uninterrupted run. Damage to the
  template cannot be recomputed chunk by chunk: the rerun refuses it, naming the file.

Stores of an older layout (no hashes) are refused with a message saying so: they cannot be verified.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
import tempfile
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._checks import check_int, check_positive, check_real
from ..io.records import sha256
from ..measurement import TransferPath, acceleration_name, path_variables, sensor_dt, sensor_signal
from ..model.bearing import Rig
from ..model.dynamics import describe, simulate
from ..model.results import (
    CASE_AXES,
    DEFECT_AXES,
    OUTPUT_ATTRS,
    OUTPUTS,
    SIGNAL_AXES,
    label_axes_of,
    label_cases,
    sweep_cases,
)
from .features import case_features

#: Version of the store's layout; a store of another version is refused. Version 2 added the
#: checksums (the crc32c codec and the SHA-256 of every file in sweep.json and the done records).
STORE_VERSION = 2
#: The labels of a sweep whose cases each have their own transfer path (``sensor=`` a list:
#: :func:`~bearingmodel.measurement.path_variables`) and sensor axis (``sensor_axis=`` a list).
PATH_COORDS = ("resonance", "damping_ratio", "gain")
PER_CASE_COORDS = PATH_COORDS + ("sensor_axis",)
#: The names of a store's parts (module docstring).
SIGNALS, FEATURES, DONE, SPEC = "signals.zarr", "features", "done", "sweep.json"
#: Write the checksums (codec and hashes). Switched off only by ``make bench`` (f3), which measures
#: what they cost against a store written the same way without them; such a store verifies nothing.
_CHECKSUMS = True


@dataclass(frozen=True)
class Job:
    """What every chunk of a sweep shares: the rig, the run's settings and the sensor (picklable).

    Made by :meth:`~bearingmodel.analysis.sweeps.Job.make`, which checks the inputs; the fields are stored as they are.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig simulated.
    t_end : float
        The simulated time [s].
    t_discard : float, optional
        The start-up transient dropped [s] (default 0).
    simulate_kwargs : tuple, optional
        The further arguments of :func:`~bearingmodel.model.dynamics.simulate`, as sorted
        ``(name, value)`` pairs (hashable).
    sensor : bearingmodel.measurement.TransferPath, optional
        The transfer path to the accelerometer; None: the rotor's own outputs.
    fs : float, optional
        The sensor's sample rate [Hz], with ``sensor`` only.
    dict_axes : tuple of str, optional
        The axes given as ``{label: value}`` dicts (their numbers kept in ``<axis>_value``).
    label_axes : tuple of str, optional
        The axes whose index values are written as strings.
    dtype : str, optional
        The stored signals' type, ``"float64"`` (default) or ``"float32"``.
    sensor_axis : float or tuple of float, optional
        The angle [rad] from the load line of the direction in which the bearing force drives the
        sensor's mode (:func:`~bearingmodel.measurement.housing_force`'s ``axis``), one for every
        case or one per case (default 0: the load line), with ``sensor`` only.

    See Also
    --------
    bearingmodel.analysis.sweeps.sweep : Makes one and runs it.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job
    >>> job = Job.make(bm.load_rig("cwru_de"), t_end=0.05, sensor=True, fs=12000.0)
    >>> print(job.variables, job.kwargs["outputs"], f"{1 / job.kwargs['dt']:.0f}")
    ('acceleration', 'noise_rms') ('ax',) 60000
    """

    rig: Rig
    t_end: float
    t_discard: float = 0.0
    simulate_kwargs: tuple = ()
    sensor: TransferPath | None = None
    fs: float | None = None
    dict_axes: tuple = ()
    label_axes: tuple = ()
    dtype: str = "float64"
    sensor_axis: float | tuple = 0.0

    @property
    def kwargs(self) -> dict:
        """The arguments of every chunk's :func:`~bearingmodel.model.dynamics.simulate` call (a dict)."""
        return dict(self.simulate_kwargs)

    @classmethod
    def make(
        cls,
        rig,
        *,
        t_end,
        t_discard=0.0,
        simulate_kwargs=None,
        sensor=None,
        fs=None,
        dtype="float64",
        sensor_axis=0.0,
        **kw,
    ):
        """A Job with its inputs checked.

        ``sensor`` True means the rig's transfer path; with a sensor, ``fs`` is required, dt defaults to
        :func:`~bearingmodel.measurement.sensor_dt` (fs) and the accelerations are the only outputs
        kept (the sensor's input): ``ax``, and ``ay`` where a ``sensor_axis`` is off the load line.

        Parameters
        ----------
        rig : bearingmodel.model.bearing.Rig
            The rig simulated.
        t_end : float
            The simulated time [s].
        t_discard : float, optional
            The start-up transient dropped [s] (default 0).
        simulate_kwargs : dict, optional
            Further arguments of :func:`~bearingmodel.model.dynamics.simulate` (dt, outputs, every, ...).
        sensor : bearingmodel.measurement.TransferPath, list or bool, optional
            The transfer path to the accelerometer, True for the rig's, a list of one per case, None
            (default) for none.
        fs : float, optional
            The sensor's sample rate [Hz], required with ``sensor`` and refused without.
        dtype : str, optional
            The stored signals' type, ``"float64"`` (default) or ``"float32"``.
        sensor_axis : float or sequence of float, optional
            The direction [rad] from the load line in which the bearing force drives the sensor's
            mode, one value or one per case (a list), each in [-2 pi, 2 pi]; default 0 (the load line).
        **kw
            ``dict_axes`` and ``label_axes``, stored as given.

        Returns
        -------
        Job
            The job.

        Raises
        ------
        ValueError
            If ``sensor`` is True and the rig has none, ``sensor`` is not a transfer path, ``fs`` is
            missing with a sensor or given without one, ``outputs`` are asked with a sensor, a
            ``sensor_axis`` is out of range or given without a sensor, or ``dtype`` is not allowed.

        Examples
        --------
        >>> import bearingmodel as bm
        >>> from bearingmodel.analysis.sweeps import Job
        >>> job = Job.make(bm.load_rig(), t_end=0.05, simulate_kwargs={"outputs": ("x", "ax")})
        >>> print(job.kwargs, job.variables)
        {'outputs': ('x', 'ax')} ('x', 'ax')
        """

        kwargs = dict(simulate_kwargs or {})
        if sensor is True:
            sensor = rig.sensor
            if sensor is None:
                raise ValueError(
                    f"sensor=True: rig {rig.name!r} has no sensor transfer path (the rigs table's sensor_* columns)"
                )
        if sensor is not None and not isinstance(sensor, TransferPath):
            paths = tuple(sensor) if isinstance(sensor, (list, tuple)) else ()
            if not paths or not all(isinstance(p, TransferPath) for p in paths):
                raise ValueError(
                    "sensor must be a TransferPath, a list of them (one per case), True or None; "
                    f"got {type(sensor).__name__}" + (" of other items" if paths else "")
                )
            sensor = paths
        if sensor is not None:
            if fs is None:
                raise ValueError("sensor= needs fs, the sensor's sample rate [Hz]")
            fs = check_positive("fs", fs, " Hz")
            for p in (sensor,) if isinstance(sensor, TransferPath) else sensor:
                p.check_rate(fs, "fs")
            kwargs.setdefault("dt", sensor_dt(fs))
            if isinstance(sensor_axis, (list, tuple, np.ndarray)):
                sensor_axis = tuple(
                    check_real("sensor_axis", a, lo=-2.0 * np.pi, hi=2.0 * np.pi, unit=" rad") for a in sensor_axis
                )
                if isinstance(sensor, tuple) and len(sensor_axis) != len(sensor):
                    raise ValueError(
                        f"sensor_axis: {len(sensor_axis)} angles for {len(sensor)} transfer paths; give one per case"
                    )
            else:
                sensor_axis = check_real("sensor_axis", sensor_axis, lo=-2.0 * np.pi, hi=2.0 * np.pi, unit=" rad")
            needed = ("ax", "ay") if np.any(np.asarray(sensor_axis) != 0.0) else ("ax",)
            asked = kwargs.get("outputs", needed)
            if tuple((asked,) if isinstance(asked, str) else asked) != needed:
                raise ValueError(
                    f"simulate_kwargs outputs = {asked!r}: with sensor= the run keeps the accelerations "
                    f"{needed} only (the sensor's input); leave outputs out"
                )
            kwargs["outputs"] = needed
        elif fs is not None:
            raise ValueError("fs is the sensor's sample rate: give it with sensor=")
        elif np.any(np.asarray(sensor_axis) != 0.0):
            raise ValueError("sensor_axis is the direction the sensor's mode is driven in: give it with sensor=")
        else:
            sensor_axis = 0.0
        if dtype not in ("float64", "float32"):
            raise ValueError(f"dtype = {dtype!r}: allowed 'float64' or 'float32'")
        kwargs = tuple(sorted(kwargs.items()))
        return cls(rig, float(t_end), float(t_discard), kwargs, sensor, fs, dtype=dtype, sensor_axis=sensor_axis, **kw)

    def paths(self, start: int, n: int):
        """The transfer path of cases ``start`` .. ``start + n - 1``: the job's one, or their own (a list).

        Parameters
        ----------
        start : int
            The position of the first case in the sweep.
        n : int
            The number of cases.

        Returns
        -------
        TransferPath or list of TransferPath
            The shared path, or one per case.
        """
        return list(self.sensor[start : start + n]) if isinstance(self.sensor, tuple) else self.sensor

    def axes(self, start: int, n: int):
        """The sensor axis [rad] of the same cases (as :meth:`paths`): the job's one, or theirs (a list)."""
        return list(self.sensor_axis[start : start + n]) if isinstance(self.sensor_axis, tuple) else self.sensor_axis

    @property
    def variables(self) -> tuple:
        """The data variables of the sweep's Dataset and store (a tuple of names)."""
        if self.sensor is not None:
            return ("acceleration", "noise_rms")

        return tuple(o for o in OUTPUTS if o in tuple(self.kwargs.get("outputs", OUTPUTS)))


def axis_variable(angles) -> tuple:
    """The per-case sensor axes as a Dataset variable on ``case``: ``("case", values, attrs)``."""
    return ("case", np.asarray(angles, float), {"units": "rad", "long_name": "the sensor's axis from the load line"})


def chunk_bounds(n: int, chunk: int) -> list[tuple[int, int]]:
    """``(start, stop)`` of each chunk of ``chunk`` cases over ``n`` cases.

    Parameters
    ----------
    n : int
        The number of cases.
    chunk : int
        The number of cases per chunk (the last chunk may hold fewer).

    Returns
    -------
    list of tuple of int
        The bounds, in order.

    Examples
    --------
    >>> from bearingmodel.analysis.sweeps import chunk_bounds
    >>> chunk_bounds(5, 2)
    [(0, 2), (2, 4), (4, 5)]
    """
    return [(a, min(a + chunk, n)) for a in range(0, n, chunk)]


def compute_chunk(job: Job, cases, index, noise, start: int = 0, defect_slots: int | None = None):
    """The labelled Dataset of ``cases`` (one simulate call), positions ``start``.. in the sweep.

    Without a sensor, the run's outputs (the first ``t_discard`` dropped); with one, the sensor's
    signal (:func:`~bearingmodel.measurement.sensor_signal`); in either, only the job's
    :attr:`~bearingmodel.analysis.sweeps.Job.variables`, ``case_number`` counted from ``start`` and
    one coordinate per sweep axis (:func:`~bearingmodel.model.results.label_cases`). No index is
    set.

    Parameters
    ----------
    job : Job
        The sweep's shared settings.
    cases : sequence of bearingmodel.model.case.Case
        The chunk's cases.
    index : list of dict
        One index row ``{axis: label}`` per case.
    noise : array_like or None
        The noise density of each case [(m/s^2)/sqrt(Hz)], or None for the path's.
    start : int, optional
        The position of the first case in the sweep (default 0).
    defect_slots : int, optional
        The number of defect slots of the coordinates (default: as many as the cases need).

    Returns
    -------
    xarray.Dataset
        The chunk's signals and coordinates.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, compute_chunk
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0]})
    >>> ds = compute_chunk(Job.make(bm.load_rig(), t_end=0.05), cases, index, noise, start=10)
    >>> print(ds["case_number"].values.tolist(), ds["load"].values.tolist())
    [10, 11] [424.0, 636.0]
    """

    res = simulate(job.rig, cases, t_end=job.t_end, **job.kwargs)
    if job.sensor is None:
        ds = (res.after(job.t_discard) if job.t_discard else res).to_xarray(defect_slots)
    else:
        ds = sensor_signal(
            res,
            job.paths(start, len(cases)),
            job.fs,
            noise_density=noise,
            t_discard=job.t_discard,
            defect_slots=defect_slots,
            axis=job.axes(start, len(cases)),
        )
        if isinstance(job.sensor_axis, tuple):
            ds = ds.assign(sensor_axis=axis_variable(job.axes(start, len(cases))))
        ds["acceleration"].attrs["long_name"] = acceleration_name(job.sensor_axis)  # the sweep's, not the chunk's
        ds = ds.set_coords([v for v in PER_CASE_COORDS if v in ds.data_vars])  # a path per case: labels
    ds = ds.drop_vars([v for v in ds.data_vars if v not in job.variables])
    ds = ds.assign_coords(case_number=("case", start + np.arange(len(cases)), ds["case_number"].attrs))
    return label_cases(ds, index, job.dict_axes, job.label_axes)


def template(job: Job, cases, index, defect_slots: int, chunk: int):
    """The sweep's Dataset without its values.

    Every coordinate of every case, the time axis and the attributes a chunk will have, from
    :func:`~bearingmodel.model.dynamics.describe` (nothing integrated; with a sensor, those of one
    silent case run through the same chain), and the variables as lazy dask zeros in chunks of
    ``chunk`` cases (nothing allocated). Strings are stored as variable-length: Zarr 3 has a
    specification for those, not for fixed-width ones.

    Parameters
    ----------
    job : Job
        The sweep's shared settings.
    cases : sequence of bearingmodel.model.case.Case
        Every case of the sweep.
    index : list of dict
        One index row ``{axis: label}`` per case.
    defect_slots : int
        The number of defect slots of the coordinates.
    chunk : int
        The number of cases per chunk.

    Returns
    -------
    xarray.Dataset
        The template, dask-backed.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, template
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0, 848.0]})
    >>> tmpl = template(Job.make(bm.load_rig(), t_end=0.05), cases, index, 1, chunk=2)
    >>> print(dict(tmpl.sizes), tmpl["x"].data.chunks[0])
    {'case': 3, 'time': 2866, 'defect': 1} (2, 1)
    """
    from dataclasses import replace

    import dask.array as da
    import xarray as xr

    desc = describe(job.rig, cases, t_end=job.t_end, **job.kwargs)
    if job.sensor is None:
        coords = (desc.after(job.t_discard) if job.t_discard else desc).to_xarray(defect_slots)
        attrs, time = coords.attrs, coords["time"]
        var_attrs = {v: {"units": OUTPUT_ATTRS[v][0], "long_name": OUTPUT_ATTRS[v][1]} for v in job.variables}
    else:  # the sensor's time axis and attributes: those of one silent case through the same chain
        probe = replace(desc.case(0), ax=np.zeros((1, len(desc.t))))
        shared = isinstance(job.sensor, TransferPath)
        probe = sensor_signal(
            probe, job.sensor if shared else job.paths(0, 1), job.fs, noise_density=0.0, t_discard=job.t_discard
        )
        coords = desc.to_xarray(defect_slots).drop_vars("time")
        if not shared:  # each case's path, as the chunks label them
            coords = coords.assign_coords(path_variables(job.sensor))
        if isinstance(job.sensor_axis, tuple):
            coords = coords.assign_coords(sensor_axis=axis_variable(job.sensor_axis))
        attrs, time = probe.attrs, probe["time"]
        var_attrs = {v: probe[v].attrs for v in job.variables}
        var_attrs["acceleration"] = var_attrs["acceleration"] | {"long_name": acceleration_name(job.sensor_axis)}
    coords = label_cases(coords, index, job.dict_axes, job.label_axes)
    B, n_t = len(cases), len(time)
    data = {
        v: (
            ("case", "time"),
            da.zeros((B, n_t), chunks=(chunk, n_t), dtype=job.dtype),
            var_attrs[v],
        )
        if v != "noise_rms"
        else ("case", da.zeros(B, chunks=chunk, dtype="float64"), var_attrs[v])
        for v in job.variables
    }
    out = xr.Dataset(data, coords=dict(coords.coords) | {"time": time}, attrs=dict(attrs))
    # strings as variable-length: Zarr 3 has a specification for those, not for fixed-width ones
    return out.assign_coords({k: v.astype(object) for k, v in out.coords.items() if v.dtype.kind == "U"})


def source_hash() -> str:
    """SHA-256 of the package's source: code that differs, another store.

    Every ``*.py`` file and packaged table of the installed ``bearingmodel`` package, in sorted order,
    each as its path relative to the package, a NUL byte and its bytes.

    Returns
    -------
    str
        The hexadecimal digest.

    Examples
    --------
    >>> from bearingmodel.analysis.sweeps import source_hash
    >>> len(source_hash())
    64
    """
    h = hashlib.sha256()
    root = Path(__file__).resolve().parents[1]  # the bearingmodel package
    for path in sorted([*root.rglob("*.py"), *root.glob("tables/*.csv")]):
        h.update(path.relative_to(root).as_posix().encode() + b"\0" + path.read_bytes())
    return h.hexdigest()


def fingerprint(job: Job, cases, index, noise, chunk: int) -> str:
    """A hash of everything that makes a store's values.

    The store's layout version, the chunking, :func:`~bearingmodel.analysis.sweeps.source_hash`, the
    job, and case by case its position, the case, its index row and its noise density (no string of
    every case at once); floats are written in full (numpy's ``floatmode="unique"``).

    Parameters
    ----------
    job : Job
        The sweep's shared settings.
    cases : sequence of bearingmodel.model.case.Case
        Every case of the sweep.
    index : list of dict
        One index row ``{axis: label}`` per case.
    noise : array_like or None
        The noise density of each case [(m/s^2)/sqrt(Hz)], or None.
    chunk : int
        The number of cases per chunk.

    Returns
    -------
    str
        The SHA-256 hexadecimal digest.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, fingerprint
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0]})
    >>> job = Job.make(bm.load_rig(), t_end=0.05)
    >>> fingerprint(job, cases, index, noise, 256) == fingerprint(job, cases, index, noise, 1)
    False
    """
    h = hashlib.sha256(f"{STORE_VERSION}|{chunk}|{source_hash()}|".encode())
    with np.printoptions(threshold=sys.maxsize, floatmode="unique"):
        h.update(repr(job).encode())
        for k, (case, row) in enumerate(zip(cases, index)):  # case by case: no string of every case at once
            h.update(f"|{k}|{case!r}|{row!r}|{None if noise is None else repr(float(noise[k]))}".encode())
    return h.hexdigest()


def _atomic_write(path: Path, write) -> None:
    """``write(tmp)`` to a hidden file beside ``path``, then rename it into place (readers never see
    half a file; pyarrow and zarr skip names starting with '.')."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _encoding(ds) -> dict:
    """Every variable of the store through zstd (zarr's default) and then zarr's crc32c codec, which
    checks each chunk when it is read: a changed chunk fails to decode in any reader."""
    from zarr.codecs import Crc32cCodec, ZstdCodec

    codecs = (ZstdCodec(level=0), Crc32cCodec()) if _CHECKSUMS else (ZstdCodec(level=0),)
    return {name: {"compressors": codecs} for name in ds.variables}


def _chunk_files(store: Path, k: int, variables) -> list[str]:
    """The files of chunk ``k`` of every variable (paths relative to the store): the sweep's chunk
    ``k`` is chunk ``k`` along ``case`` of each array (the template's chunking)."""
    import itertools

    import zarr

    files = []
    for v in variables:
        arr = zarr.open_array(store / SIGNALS / v, mode="r")
        for key in itertools.product((k,), *(range(n) for n in arr.cdata_shape[1:])):
            files.append(f"{SIGNALS}/{v}/{arr.metadata.encode_chunk_key(key)}")
    return files


def _spec(job, cases, index, noise, chunk, fp) -> dict:
    from importlib.metadata import version

    return {
        "format": "bearingmodel sweep store",
        "store_version": STORE_VERSION,
        "fingerprint": fp,
        "cases": len(cases),
        "chunk": chunk,
        "chunks": len(chunk_bounds(len(cases), chunk)),
        "index": list(index[0]),
        "variables": list(job.variables),
        "package_version": version("bearingmodel"),
        "source_sha256": source_hash(),
        "rig": job.rig.name,
        "t_end_s": job.t_end,
        "t_discard_s": job.t_discard,
        "simulate": {k: repr(v) for k, v in job.kwargs.items()},
        "sensor": repr(job.sensor)
        if isinstance(job.sensor, TransferPath) or job.sensor is None
        else f"a path per case ({len(job.sensor)}): the coordinates {', '.join(PATH_COORDS)}",
        "sensor_axis_rad": job.sensor_axis
        if not isinstance(job.sensor_axis, tuple)
        else f"one per case ({len(job.sensor_axis)}): the coordinate sensor_axis",
        "fs_Hz": job.fs,
        "dtype": job.dtype,
    }


def create_or_check(store, job: Job, cases, index, noise, chunk: int) -> Path:
    """Lay out a new store (the template, no values), or check that an existing one is this sweep's.

    The new store is written in a hidden folder and renamed into place: a store is whole or absent.
    An existing empty folder is replaced by the new store.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.
    job : Job
        The sweep's shared settings.
    cases : sequence of bearingmodel.model.case.Case
        Every case of the sweep.
    index : list of dict
        One index row ``{axis: label}`` per case.
    noise : array_like or None
        The noise density of each case [(m/s^2)/sqrt(Hz)], or None.
    chunk : int
        The number of cases per chunk.

    Returns
    -------
    pathlib.Path
        The store.

    Raises
    ------
    ValueError
        Touching nothing, for a store of another sweep (another
        :func:`~bearingmodel.analysis.sweeps.fingerprint`) or a folder that is no store.

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, create_or_check, done_chunks
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0]})
    >>> job = Job.make(bm.load_rig(), t_end=0.05)
    >>> tmp = Path(tempfile.mkdtemp())
    >>> store = create_or_check(tmp / "store", job, cases, index, noise, 1)
    >>> print(sorted(p.name for p in store.iterdir()), done_chunks(store))
    ['done', 'features', 'signals.zarr', 'sweep.json'] set()
    >>> create_or_check(tmp / "store", job, cases[:1], index[:1], noise, 1)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: store = ... holds another sweep (2 cases in chunks of 1, ...
    >>> shutil.rmtree(tmp)
    """

    store = Path(store)
    fp = fingerprint(job, cases, index, noise, chunk)
    if store.exists():
        spec_path = store / SPEC
        if not spec_path.is_file():
            if store.is_dir() and not any(store.iterdir()):
                store.rmdir()
            else:
                raise ValueError(f"store = {store}: exists and is not a sweep store (no {SPEC}); give a new folder")
        else:
            spec = _read_spec(store)  # a store of another layout version is refused as such
            if spec.get("fingerprint") != fp:
                raise ValueError(
                    f"store = {store} holds another sweep ({spec.get('cases')} cases in chunks of "
                    f"{spec.get('chunk')}, rig {spec.get('rig')!r}, t_end {spec.get('t_end_s')} s, package "
                    f"{spec.get('package_version')}): its grid, settings or chunking differ from this one's. "
                    "Nothing was written; give another store, or delete that one to replace it"
                )
            return store
    n_slots = max([len(c.defects) for c in cases] + [1])
    tmpl = template(job, cases, index, n_slots, chunk)
    store.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{store.name}.", dir=store.parent))
    try:
        tmpl.to_zarr(
            tmp / SIGNALS,
            compute=False,
            mode="w-",
            consolidated=False,
            encoding=_encoding(tmpl),
            write_empty_chunks=True,
        )
        (tmp / FEATURES).mkdir()
        (tmp / DONE).mkdir()
        spec = _spec(job, cases, index, noise, chunk, fp)
        spec["template_sha256"] = {
            f.relative_to(tmp).as_posix(): sha256(f)
            for f in sorted((tmp / SIGNALS).rglob("*"))
            if f.is_file() and _CHECKSUMS
        }
        (tmp / SPEC).write_text(json.dumps(spec, indent=1) + "\n")
        os.rename(tmp, store)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return store


def done_chunks(store) -> set:
    """The chunks of a store whose signals and features are complete.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.

    Returns
    -------
    set of int
        The numbers of the chunks with a ``done`` record.

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import done_chunks, sweep
    >>> tmp = Path(tempfile.mkdtemp())
    >>> ds = sweep(bm.load_rig(), t_end=0.05, load=[424.0, 636.0], store=tmp / "store", chunk=1, progress=False)
    >>> done_chunks(tmp / "store")
    {0, 1}
    >>> shutil.rmtree(tmp)
    """
    return {int(p.stem.split("-")[1]) for p in (Path(store) / DONE).glob("chunk-*.json")}


def _one_thread():
    """The kernel on one thread in this (worker) thread; returns the count to restore."""
    import numba

    n = numba.get_num_threads()
    numba.set_num_threads(1)
    return n


def run_chunk(job: Job, k: int, start: int, cases, index, noise, defect_slots: int, store=None, one_thread=True):
    """Chunk ``k`` (cases ``start``.. of the sweep): computed, and with ``store`` written.

    With a store, the chunk's signals are written to its region of ``signals.zarr``, its features
    (:func:`~bearingmodel.analysis.features.case_features`) to their part file, then its ``done``
    record (each file written to a hidden name and renamed into place).

    Parameters
    ----------
    job : Job
        The sweep's shared settings.
    k : int
        The chunk's number.
    start : int
        The position of its first case in the sweep.
    cases : sequence of bearingmodel.model.case.Case
        The chunk's cases.
    index : list of dict
        One index row ``{axis: label}`` per case.
    noise : array_like or None
        The noise density of each case [(m/s^2)/sqrt(Hz)], or None.
    defect_slots : int
        The number of defect slots of the coordinates.
    store : pathlib.Path, optional
        The store, laid out by :func:`~bearingmodel.analysis.sweeps.create_or_check`; None: only compute.
    one_thread : bool, optional
        Run the kernel on one thread (default True: a worker of an executor); the thread count is
        restored afterwards.

    Returns
    -------
    xarray.Dataset or dict
        The chunk's Dataset (no store), or its ``done`` record (store): ``chunk``, ``cases``
        ``[start, stop]``, ``seconds`` and ``sha256``, the digest of each file it wrote (paths
        relative to the store).

    Raises
    ------
    RuntimeError
        If the chunk's time axis differs from the store's template.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, run_chunk
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0]})
    >>> ds = run_chunk(Job.make(bm.load_rig(), t_end=0.05), 0, 0, cases, index, noise, 1)
    >>> print(dict(ds.sizes))
    {'case': 2, 'time': 2866, 'defect': 1}
    """
    import numba

    t0 = time.perf_counter()
    restore = _one_thread() if one_thread else None
    try:
        ds = compute_chunk(job, cases, index, noise, start, defect_slots)
    finally:
        if restore is not None:
            numba.set_num_threads(restore)
    if store is None:
        return ds

    store = Path(store)
    feats = case_features(ds, job.rig)
    expected = np.asarray(_store_time(store))
    if ds.sizes["time"] != expected.size or not np.array_equal(ds["time"].values, expected):
        raise RuntimeError(f"chunk {k}: its time axis differs from the store's template ({store})")
    part = ds.reset_coords(drop=True).drop_vars("time")
    for v in part.data_vars:
        part[v].attrs = {}
        part[v].encoding = {}
    part.to_zarr(
        store / SIGNALS,
        region={"case": slice(start, start + len(cases))},
        consolidated=False,
        write_empty_chunks=True,  # a chunk of fill values is a file too: a missing file is damage
    )
    feature_file = f"{FEATURES}/part-{k:06d}.parquet"
    _atomic_write(store / feature_file, lambda tmp: feats.to_parquet(tmp, index=False))
    files = [*_chunk_files(store, k, job.variables), feature_file]
    seconds = time.perf_counter() - t0
    record = {
        "chunk": k,
        "cases": [start, start + len(cases)],
        "seconds": round(seconds, 3),
        "sha256": {f: sha256(store / f) for f in files} if _CHECKSUMS else {},
    }
    _atomic_write(store / DONE / f"chunk-{k:06d}.json", lambda tmp: Path(tmp).write_text(json.dumps(record)))
    return record


def _store_time(store: Path):
    """The time axis of a store's template."""
    import zarr

    return zarr.open_array(store / SIGNALS / "time", mode="r")[:]


def _is_dask(executor) -> bool:
    return type(executor).__module__.split(".")[0] == "distributed"


def _show_progress(progress) -> bool:
    return sys.stderr.isatty() if progress is None else bool(progress)


def run(job: Job, cases, index, noise, *, executor=None, store=None, chunk: int = 256, progress=None):
    """Run the sweep's ``cases``: the Dataset, indexed by the swept axes.

    Without ``executor`` and ``store``, one batched call with everything in memory. Otherwise in
    chunks of ``chunk`` cases (:func:`~bearingmodel.analysis.sweeps.chunk_bounds`), in this process
    or on the executor (a Dask client's tasks get keys of this run's own and 3 retries); with a
    store, only the chunks not yet done are run, and the Dataset is read back from it
    (:func:`~bearingmodel.analysis.sweeps.open_store`).

    Parameters
    ----------
    job : Job
        The sweep's shared settings.
    cases : sequence of bearingmodel.model.case.Case
        Every case of the sweep.
    index : list of dict
        One index row ``{axis: label}`` per case.
    noise : array_like or None
        The noise density of each case [(m/s^2)/sqrt(Hz)], or None.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Where the chunks run (default None: in this process).
    store : str or pathlib.Path, optional
        The store's folder (made absolute: the workers of a cluster may run in other folders, on a
        shared filesystem).
    chunk : int, optional
        The number of cases per chunk, 1 to 1 000 000 (default 256).
    progress : bool, optional
        Show a progress bar and a summary line on stderr (default: when stderr is a terminal).

    Returns
    -------
    xarray.Dataset
        ``case`` indexed by the swept axes; from the store (lazily, dask-backed) when ``store`` is
        given.

    Raises
    ------
    ValueError
        If ``chunk`` is out of range, ``executor`` has no ``submit``, or the store belongs to another
        sweep.

    See Also
    --------
    bearingmodel.analysis.sweeps.sweep : Builds the cases of a grid and runs them here.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import Job, run
    >>> from bearingmodel.model.results import sweep_cases
    >>> cases, index, noise = sweep_cases({"load": [424.0, 636.0, 848.0]})
    >>> job = Job.make(bm.load_rig(), t_end=0.05)
    >>> with ThreadPoolExecutor(2) as pool:
    ...     ds = run(job, cases, index, noise, executor=pool, chunk=2, progress=False)
    >>> print(ds["load"].values.tolist(), f"{float(ds['x'].sel(load=636.0).isel(time=-1)) * 1e6:.3f}")
    [424.0, 636.0, 848.0] 47.264
    """
    import xarray as xr

    chunk = check_int("chunk", chunk, lo=1, hi=1_000_000)
    names = list(index[0])
    if executor is None and store is None:  # one batched call, everything in memory
        return compute_chunk(job, cases, index, noise).set_xindex(names)
    if executor is not None and not hasattr(executor, "submit"):
        raise ValueError(
            f"executor must be None, a concurrent.futures.Executor or a dask.distributed.Client; got {type(executor).__name__}"
        )
    bounds = chunk_bounds(len(cases), chunk)
    n_slots = max([len(c.defects) for c in cases] + [1])
    if store is not None:  # absolute: the workers of a cluster may run in other folders (a shared filesystem)
        store = create_or_check(Path(store).resolve(), job, cases, index, noise, chunk)
        todo = _to_run(store)
    else:
        todo = list(range(len(bounds)))

    def args(k):
        a, b = bounds[k]
        return (job, k, a, cases[a:b], index[a:b], None if noise is None else noise[a:b], n_slots, store)

    show = _show_progress(progress)
    t0 = time.perf_counter()
    results = {}
    bar = None
    if show:
        from tqdm import tqdm  # the terminal's bar (tqdm.auto would want ipywidgets in a notebook)

        bar = tqdm(total=len(bounds), initial=len(bounds) - len(todo), unit="chunk", desc="sweep", file=sys.stderr)
    if executor is None:
        for k in todo:
            results[k] = run_chunk(*args(k), one_thread=False)
            if bar is not None:
                bar.update(1)
    else:
        if _is_dask(executor):
            import uuid

            from distributed import as_completed

            run_id = uuid.uuid4().hex[:12]  # a key of this run's own: never a stale result of another
            futures = {
                executor.submit(run_chunk, *args(k), key=f"bearing-sweep-{run_id}-{k}", retries=3): k for k in todo
            }
        else:
            from concurrent.futures import as_completed

            futures = {executor.submit(run_chunk, *args(k)): k for k in todo}
        try:
            for fut in as_completed(futures):
                results[futures[fut]] = fut.result()
                if bar is not None:
                    bar.update(1)
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise
    if bar is not None:
        bar.close()
    seconds = time.perf_counter() - t0
    if show:
        n_run = sum(bounds[k][1] - bounds[k][0] for k in todo)
        print(
            f"sweep: {len(cases)} cases in {len(bounds)} chunks ({len(todo)} run now, {len(bounds) - len(todo)} "
            f"already in the store) in {seconds:.1f} s: {n_run * job.t_end / max(seconds, 1e-9):.3g} case x "
            "simulated s per s",
            file=sys.stderr,
        )
    if store is None:
        return xr.concat([results[k] for k in range(len(bounds))], dim="case").set_xindex(names)
    return open_store(store)


@dataclass(frozen=True)
class Damage:
    """One thing wrong with a store, as :func:`~bearingmodel.analysis.sweeps.verify` finds it.

    Parameters
    ----------
    chunk : int or None
        The chunk's number; None for the template (the arrays' metadata and coordinates).
    cases : tuple of int or None
        The chunk's cases ``(start, stop)``, stop excluded; None for the template.
    file : str
        The file, relative to the store.
    kind : str
        ``"not done"`` (no done record: the chunk has not finished), ``"missing"`` (a file its
        record lists is gone), ``"changed"`` (its SHA-256 differs from the record's) or
        ``"unreadable"`` (a done record that is no valid record of this chunk).
    """

    chunk: int | None
    cases: tuple | None
    file: str
    kind: str

    _WHAT = {
        "not done": "no done record: the chunk is not done",
        "missing": "missing",
        "changed": "changed since it was written (its SHA-256 differs from the one recorded)",
        "unreadable": "not a valid done record of this chunk",
    }

    def __str__(self) -> str:
        if self.chunk is None:
            where = "template"
        else:
            a, b = self.cases
            where = f"chunk {self.chunk} (case {a})" if b - a == 1 else f"chunk {self.chunk} (cases {a}-{b - 1})"
        return f"{where}: {self.file}: {self._WHAT[self.kind]}"


class StoreDamaged(ValueError):
    """A store whose files are not what was written (:func:`~bearingmodel.analysis.sweeps.verify`).

    ``damage`` holds the :class:`~bearingmodel.analysis.sweeps.Damage` found; the message lists it.
    """

    def __init__(self, store, damage, advice: str):
        self.store, self.damage = Path(store), list(damage)
        lines = "\n".join(f"  {d}" for d in self.damage[:20])
        more = f"\n  ... and {len(self.damage) - 20} more" if len(self.damage) > 20 else ""
        super().__init__(f"store = {store}: {len(self.damage)} damaged file(s):\n{lines}{more}\n{advice}")


def verify(store) -> list:
    """Check every file of a store against the SHA-256 recorded when it was written.

    The template's files against ``sweep.json``; chunk by chunk, its done record (present, valid and
    of this chunk) and each file it lists (present, same digest). Every file is read once.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.

    Returns
    -------
    list of Damage
        What is wrong, template first and then by chunk; empty for a whole, complete store. A chunk
        still to run (no done record) is listed as ``"not done"``.

    Raises
    ------
    ValueError
        If the folder is no store or has another layout version.

    See Also
    --------
    bearingmodel.analysis.sweeps.sweep : Rerun with the same arguments, it recomputes the damaged chunks.

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import verify, sweep
    >>> tmp = Path(tempfile.mkdtemp())
    >>> _ = sweep(bm.load_rig(), t_end=0.05, load=[424.0, 636.0], store=tmp / "s", chunk=1, progress=False)
    >>> verify(tmp / "s")
    []
    >>> (tmp / "s" / "features" / "part-000001.parquet").unlink()
    >>> for d in verify(tmp / "s"):
    ...     print(d)
    chunk 1 (case 1): features/part-000001.parquet: missing
    >>> shutil.rmtree(tmp)
    """
    store = Path(store)
    spec = _read_spec(store)
    damage = []

    def check(chunk, cases, recorded: dict):
        for name, digest in recorded.items():
            path = store / name
            if not path.is_file():
                damage.append(Damage(chunk, cases, name, "missing"))
            elif sha256(path) != digest:
                damage.append(Damage(chunk, cases, name, "changed"))

    check(None, None, spec["template_sha256"])
    for k, (a, b) in enumerate(chunk_bounds(spec["cases"], spec["chunk"])):
        name = f"{DONE}/chunk-{k:06d}.json"
        if not (store / name).is_file():
            damage.append(Damage(k, (a, b), name, "not done"))
            continue
        try:
            record = json.loads((store / name).read_text())
            valid = record["chunk"] == k and record["cases"] == [a, b] and isinstance(record["sha256"], dict)
        except (ValueError, KeyError, TypeError):
            valid = False
        if not valid:
            damage.append(Damage(k, (a, b), name, "unreadable"))
            continue
        check(k, (a, b), record["sha256"])
    return damage


_REPAIR = "Rerun the same sweep to recompute the damaged chunks (bearingmodel.analysis.sweeps.verify lists them)"
_REBUILD = (
    "The template (the arrays' metadata or coordinates) cannot be recomputed chunk by chunk: delete the "
    "store and rerun the sweep"
)


def _complete_spec(store: Path, partial: bool = False) -> dict:
    """The store's settings, after verifying it (:func:`verify`) and checking that every chunk is
    done (unless ``partial``)."""
    spec = _read_spec(store)
    damage = verify(store)
    bad = [d for d in damage if d.kind != "not done"]
    if bad:
        raise StoreDamaged(store, bad, _REPAIR if all(d.chunk is not None for d in bad) else _REBUILD)
    missing = len(damage) - len(bad)
    if missing and not partial:
        raise ValueError(
            f"store = {store}: {missing} of {spec['chunks']} chunks are not done; rerun the same sweep to "
            "complete it (read_features(store, partial=True) reads the cases done so far)"
        )
    return spec


def _to_run(store: Path) -> list:
    """The chunks a (re)run computes: those not done and those that fail verification; the done
    records of the damaged ones removed first, so that they read as not done until they are rewritten."""
    damage = verify(store)
    template = [d for d in damage if d.chunk is None]
    if template:
        raise StoreDamaged(store, template, _REBUILD + "; nothing was computed")
    bad = [d for d in damage if d.kind != "not done"]
    if bad:
        warnings.warn(
            f"store = {store}: recomputing {len({d.chunk for d in bad})} damaged chunk(s):\n"
            + "\n".join(f"  {d}" for d in bad),
            stacklevel=3,
        )
        for k in sorted({d.chunk for d in bad}):
            (store / DONE / f"chunk-{k:06d}.json").unlink(missing_ok=True)
    return sorted({d.chunk for d in damage})


def open_store(store):
    """The signals of a store as a lazily loaded (dask-backed) Dataset.

    ``case`` is indexed by the swept axes, as the Dataset of :func:`~bearingmodel.analysis.sweeps.sweep`.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.

    Returns
    -------
    xarray.Dataset
        The signals and coordinates.

    Raises
    ------
    ValueError
        If the folder is no store, has another layout version, or has chunks not yet done (rerun
        the sweep to complete it).
    StoreDamaged
        If a file fails :func:`~bearingmodel.analysis.sweeps.verify` (a ValueError too).

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import open_store, sweep
    >>> tmp = Path(tempfile.mkdtemp())
    >>> _ = sweep(bm.load_rig(), t_end=0.05, load=[424.0, 636.0], store=tmp / "store", progress=False)
    >>> ds = open_store(tmp / "store")
    >>> print(sorted(ds.data_vars), ds["load"].values.tolist())
    ['ax', 'ay', 'vx', 'vy', 'x', 'y'] [424.0, 636.0]
    >>> shutil.rmtree(tmp)
    """
    import xarray as xr

    store = Path(store)
    spec = _complete_spec(store)
    ds = xr.open_zarr(store / SIGNALS, consolidated=False)
    return ds.set_xindex(spec["index"])


def read_features(store, partial: bool = False):
    """The features and labels of every case of a store (a pandas DataFrame), ordered by case.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.
    partial : bool, optional
        Read the cases done so far of a store with chunks not yet done (default False: refuse it).

    Returns
    -------
    pandas.DataFrame
        One row per case: its labels and the features of
        :func:`~bearingmodel.analysis.features.case_features`.

    Raises
    ------
    ValueError
        If the folder is no store, has chunks not yet done (unless ``partial``), or none done.
    StoreDamaged
        If a file of a chunk done fails :func:`~bearingmodel.analysis.sweeps.verify` (a ValueError too).

    Examples
    --------
    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import read_features, sweep
    >>> tmp = Path(tempfile.mkdtemp())
    >>> _ = sweep(bm.load_rig(), t_end=0.05, load=[424.0, 636.0], store=tmp / "store", progress=False)
    >>> table = read_features(tmp / "store")
    >>> print(table["case"].tolist(), table["load"].tolist(), "rms_m_s2" in table)
    [0, 1] [424.0, 636.0] True
    >>> shutil.rmtree(tmp)
    """
    store = Path(store)
    _complete_spec(store, partial)
    return _features(store)


def _features(store: Path):
    """The features of the chunks done, ordered by case (the store verified by the caller)."""
    import pandas as pd

    parts = [store / FEATURES / f"part-{k:06d}.parquet" for k in sorted(done_chunks(store))]
    if not parts:
        raise ValueError(f"store = {store}: no chunk is done yet")
    table = pd.concat([pd.read_parquet(p) for p in parts], ignore_index=True)
    return table.sort_values("case", kind="stable").reset_index(drop=True)


def _read_spec(store: Path) -> dict:
    path = store / SPEC
    if not path.is_file():
        raise ValueError(f"store = {store}: not a sweep store (no {SPEC})")
    try:
        spec = json.loads(path.read_text())
    except ValueError as err:
        raise ValueError(
            f"store = {store}: {SPEC} is not valid JSON ({err}); delete the store and rerun the sweep"
        ) from None
    version = spec.get("store_version") if isinstance(spec, dict) else None
    if version != STORE_VERSION:
        why = (
            "written before stores carried checksums, so it cannot be verified and is not trusted"
            if isinstance(version, int) and version < 2
            else "not this package's layout"
        )
        raise ValueError(
            f"store = {store}: layout version {version}, {why}; this package reads version {STORE_VERSION}. "
            "Delete it and rerun the sweep to rebuild it (its files stay readable with xarray.open_zarr and "
            "pandas.read_parquet, unchecked)"
        )
    return spec


def checksum(store) -> str:
    """SHA-256 of a store's values, independent of compression and of which chunks ran where.

    Every variable and coordinate of the signals, in name order: its name, dtype (one name for
    strings, whatever holds them) and shape, then its bytes in C order, read a chunk of cases at a
    time (strings NUL-separated); then the features table as CSV.

    Parameters
    ----------
    store : str or pathlib.Path
        The store's folder.

    Returns
    -------
    str
        The hexadecimal digest.

    Raises
    ------
    ValueError
        If the folder is no store or has chunks not yet done.
    StoreDamaged
        If a file fails :func:`~bearingmodel.analysis.sweeps.verify` (a ValueError too).

    Examples
    --------
    Two stores of one sweep, one in one chunk and one in two, hold the same values:

    >>> import shutil, tempfile
    >>> from pathlib import Path
    >>> import bearingmodel as bm
    >>> from bearingmodel.analysis.sweeps import checksum, sweep
    >>> tmp = Path(tempfile.mkdtemp())
    >>> for name, chunk in (("a", 2), ("b", 1)):
    ...     _ = sweep(bm.load_rig(), t_end=0.05, load=[424.0, 636.0], store=tmp / name, chunk=chunk, progress=False)
    >>> checksum(tmp / "a") == checksum(tmp / "b")
    True
    >>> shutil.rmtree(tmp)
    """
    import xarray as xr

    store = Path(store)
    spec = _complete_spec(store)
    ds = xr.open_zarr(store / SIGNALS, consolidated=False)
    h = hashlib.sha256()
    for name in sorted(ds.variables):
        var = ds[name].variable
        kind = "str" if var.dtype.kind in "OTU" else str(var.dtype)  # one name for strings, whatever holds them
        h.update(f"{name}|{kind}|{var.shape}|".encode())
        step = spec["chunk"] if var.dims[:1] == ("case",) else max(var.shape[:1] or (1,))
        for a in range(0, max(var.shape[:1] or (1,)), step):
            v = np.asarray(var[a : a + step].values if var.ndim else var.values)
            if v.dtype.kind in "OTU":
                h.update("\x00".join(str(e) for e in v.ravel()).encode() + b"\x00")
            else:
                h.update(np.ascontiguousarray(v).tobytes())
    h.update(_features(store).to_csv(index=False).encode())
    return h.hexdigest()


#: Names a label of :func:`sweep`'s ``labels`` cannot take: the axes, the variables and coordinates
#: a sweep's Dataset has (a case's resolved parameters, its defects', its path's, the signals) and the
#: index's own; with :data:`RESERVED_PREFIXES`, the features' columns too.
RESERVED_LABELS = (
    CASE_AXES
    + DEFECT_AXES
    + SIGNAL_AXES
    + PER_CASE_COORDS
    + OUTPUTS
    + ("case", "time", "defect", "defective", "case_number", "n_defects", "speed_profile", "label")
    + ("acceleration", "acceleration_g", "noiseless", "noise_rms", "kurtosis", "crest_factor")
)
#: The starts and the end of the other names a label cannot take: the defects' coordinates, the
#: features' lines and RMS (:mod:`~bearingmodel.analysis.features`), a dict axis's numbers.
RESERVED_PREFIXES, RESERVED_SUFFIX = ("defect_", "line_", "env_", "rms_"), "_value"


def with_labels(index: list, labels) -> list:
    """The index rows of a sweep's cases with the further per-case ``labels`` added.

    Parameters
    ----------
    index : list of dict
        One index row per case (:func:`~bearingmodel.model.results.sweep_cases`, in its order: the
        grid's, the healthy cases last).
    labels : dict or None
        ``{name: one value per case}``: numbers (finite) or strings, not both in one label, that the
        simulation does not use (an ensemble member's number, a group to split on), in the order of
        the cases; a sequence, a numpy array or a pandas Series. numpy values are stored as Python's.

    Returns
    -------
    list of dict
        The rows, each with the labels after the axes.

    Raises
    ------
    ValueError
        If ``labels`` is not a dict; a name is not an identifier, is reserved (:data:`RESERVED_LABELS`)
        or starts or ends as one (:data:`RESERVED_PREFIXES`, ``_value``); or a label has not one value
        per case, or a value that is not a finite number or a string, or both.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.analysis.sweeps import with_labels
    >>> with_labels([{"load": 300.0}, {"load": 600.0}], {"member": np.array([4, 7])})
    [{'load': 300.0, 'member': 4}, {'load': 600.0, 'member': 7}]
    """
    if labels is None:
        return index
    if not isinstance(labels, dict):
        raise ValueError(f"labels must be a dict of {{name: one value per case}}; got {type(labels).__name__}")
    allowed = (int, float, bool, str, np.integer, np.floating, np.bool_, np.str_)
    columns = {}
    for name, values in labels.items():
        if (
            not isinstance(name, str)
            or not name.isidentifier()
            or name in RESERVED_LABELS
            or name.startswith(RESERVED_PREFIXES)
            or name.endswith(RESERVED_SUFFIX)
        ):
            raise ValueError(
                f"labels: the name {name!r} is not allowed: an identifier that is not an axis, a variable or "
                f"a coordinate of the sweep ({', '.join(RESERVED_LABELS)}), nor starts with "
                f"{', '.join(RESERVED_PREFIXES)} or ends with {RESERVED_SUFFIX}"
            )
        sized = hasattr(values, "__len__") and not isinstance(values, (str, bytes, dict))
        if not sized or len(values) != len(index):
            got = f"a {type(values).__name__}, not a sequence" if not sized else f"{len(values)} values"
            raise ValueError(f"labels[{name!r}]: {got} for {len(index)} cases; give one per case")
        col = [v.item() if isinstance(v, np.generic) else v for v in list(values)]  # a fingerprint of Python's
        if not all(isinstance(v, allowed) for v in col):
            raise ValueError(f"labels[{name!r}]: every value must be a number or a string")
        strings = [isinstance(v, str) for v in col]
        if any(strings) and not all(strings):
            raise ValueError(f"labels[{name!r}]: numbers and strings mixed; give one kind")
        if not any(strings) and not np.all(np.isfinite(np.asarray(col, dtype=float))):
            raise ValueError(
                f"labels[{name!r}]: NaN or infinite values (a group of them would be dropped); give finite ones"
            )
        columns[name] = col
    return [row | {k: v[i] for k, v in columns.items()} for i, row in enumerate(index)]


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
    sensor_axis=0.0,
    labels=None,
    **axes,
):
    """Simulate a grid of parameters and return the labelled ``xarray.Dataset``.

    ``axes`` are case parameters (:data:`~bearingmodel.model.results.CASE_AXES`: load [N], clearance
    [m], stiffness [N/m^1.5], speed [rad/s or SpeedProfile], slip [ball spacings], seed) and fields of
    the ``defect`` template (``DEFECT_AXES`` of :mod:`bearingmodel.model.results`, in the Defect's SI
    units; ``location="none"`` for a case without defect), each a sequence of values or a
    ``{label: value}`` dict. The full product is simulated (element by element with
    ``zipped=True``). ``case`` is indexed by the swept axes (a pandas MultiIndex), so
    ``ds.sel(load=636.0, defective=True)`` selects by value; an axis given as a dict indexes its
    labels and keeps the numbers in ``<axis>_value``. (Read a coordinate as ``ds["load"]``:
    ``ds.load`` is the Dataset's own load method.)

    With ``sensor`` the Dataset is the accelerometer's signal at ``fs``
    (:func:`~bearingmodel.measurement.sensor_signal`; dt defaults to
    :func:`~bearingmodel.measurement.sensor_dt` (fs)), ``noise_density`` may be an axis, and
    ``sensor_axis`` turns the direction in which the bearing force drives the sensor's mode.

    At scale (module docstring): ``executor`` runs the cases in chunks of ``chunk``; ``store``
    receives the time series as Zarr and the per-case features and labels as Parquet as they are
    computed, records the chunks done, and resumes a run left unfinished.

    Parameters
    ----------
    rig : bearingmodel.model.bearing.Rig
        The rig (``bearingmodel.load_rig``).
    t_end : float
        The simulated time [s].
    defect : bearingmodel.model.defects.Defect, optional
        The template whose fields the defect axes vary.
    zipped : bool, optional
        Sweep the axes element by element instead of their full product (default False).
    healthy : bool, optional
        Add one healthy case for each combination of the case axes and a ``defective`` index level
        (default False).
    t_discard : float, optional
        The start-up transient dropped [s] (:meth:`~bearingmodel.model.results.Result.after`;
        default 0).
    simulate_kwargs : dict, optional
        Further arguments of :func:`~bearingmodel.model.dynamics.simulate` (dt, outputs, every, ...).
    sensor : bearingmodel.measurement.TransferPath, list or bool, optional
        The transfer path to the accelerometer, True for the rig's, or a list of one path per case
        (in the order of the cases; labelled by the coordinates ``resonance`` [Hz], ``damping_ratio``
        and ``gain`` [1/kg]); default None: the rotor's own outputs.
    fs : float, optional
        The sensor's sample rate [Hz], with ``sensor``.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Where the chunks run (default None: in this process).
    store : str or pathlib.Path, optional
        The store's folder (default None: in memory).
    chunk : int, optional
        The number of cases per chunk (default 256).
    progress : bool, optional
        A progress bar and a summary line (default: when the terminal shows them).
    dtype : str, optional
        The stored signals' type, ``"float64"`` (default) or ``"float32"`` (the in-memory Dataset is
        float64).
    sensor_axis : float or list of float, optional
        With ``sensor``: the angle [rad] from the load line of the direction in which the bearing
        force drives the sensor's mode (:func:`~bearingmodel.measurement.housing_force`), one value or
        a list of one per case (labelled by the coordinate ``sensor_axis``); default 0, the load line.
    labels : dict, optional
        Further labels of the cases that the simulation does not use, ``{name: one number or string
        per case}`` in the order of the cases (the grid's, with ``healthy`` the healthy cases last:
        ``sweep_cases(...)[1]`` of :mod:`bearingmodel.model.results` lists them), an ensemble
        member's number or a group to split on;
        coordinates on ``case`` and levels of its index like the axes', feature columns in the store,
        part of the store's fingerprint (:func:`~bearingmodel.analysis.sweeps.with_labels`).
    **axes
        The swept axes: each a sequence of values or a ``{label: value}`` dict.

    Returns
    -------
    xarray.Dataset
        The signals on (case, time), ``case`` indexed by the swept axes; dask-backed from the store
        when ``store`` is given.

    Raises
    ------
    ValueError
        For an axis that is not allowed, no axis, a store of another sweep, or settings refused by
        :meth:`~bearingmodel.analysis.sweeps.Job.make` or :func:`~bearingmodel.model.dynamics.simulate`.

    See Also
    --------
    bearingmodel.analysis.sweeps.run : Runs the cases, in chunks and into a store.
    bearingmodel.analysis.sweeps.read_features : The per-case features of a store.

    Examples
    --------
    >>> import bearingmodel as bm
    >>> ds = bm.sweep(bm.load_rig(), t_end=0.05, load={"light": 424.0, "heavy": 636.0})
    >>> print(dict(ds.sizes), ds["load"].values.tolist(), ds["load_value"].values.tolist())
    {'case': 2, 'time': 2866, 'defect': 1} ['light', 'heavy'] [424.0, 636.0]
    >>> x = ds["x"].sel(load="heavy").isel(time=-1)
    >>> print(f"{float(x) * 1e6:.3f}")
    47.264
    """
    cases, index, noise = sweep_cases(axes, defect, zipped, healthy, sensor=sensor is not None)
    index = with_labels(index, labels)
    if isinstance(sensor, (list, tuple)) and len(sensor) != len(cases):
        raise ValueError(f"sensor: a list of {len(sensor)} transfer paths for {len(cases)} cases; give one per case")
    if isinstance(sensor_axis, (list, tuple, np.ndarray)) and len(sensor_axis) != len(cases):
        raise ValueError(f"sensor_axis: a list of {len(sensor_axis)} angles for {len(cases)} cases; give one per case")
    job = Job.make(
        rig,
        t_end=t_end,
        t_discard=t_discard,
        simulate_kwargs=simulate_kwargs,
        sensor=sensor,
        fs=fs,
        dtype=dtype,
        sensor_axis=sensor_axis,
        dict_axes=tuple(k for k in axes if isinstance(axes[k], dict)),
        label_axes=label_axes_of(index),
    )
    return run(job, cases, index, noise, executor=executor, store=store, chunk=chunk, progress=progress)
