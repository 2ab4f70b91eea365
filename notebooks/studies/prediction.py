"""Notebook 17's protocol: one declared fit set, every other fault record predicted, with a band.

The fit set is :data:`FIT_SET`: the path record of :data:`~.comparison.SENSOR_FITS` (where the
record a rig's stored path is fitted on is named), the record its noise floor is read from
(:data:`NOISE`) and the check records of :data:`CHECKS`. Everything a rig does not publish is drawn
per ensemble member from :data:`RANGES` (each range with its source); each member's transfer path
is then fitted on the path record under that member's parameters (:func:`fit_members`), so that
every member agrees with that record's band power, and a member whose model of a faulty fit record
does not show the fault as the record does is set aside by the rule :data:`KEEP_FACTOR` (decided on
the fit set only). Every other fault record is predicted by the kept members (:func:`predict`); a
quantity's band is the 5-95 % range over them.

The load's direction enters by the bearing's symmetry: the model's load is along its +X axis and
its defect positions are angles from it, so a rig whose load points at the clock angle phi (from
6:00 towards 3:00) is the model with every outer-race defect at (clock angle - phi). The ball set's
phase against the defect is then shifted, which moves the impacts in time but not their size; a
rotating defect (inner race, ball) feels the direction only through the sensor. The sensor reads one
housing mode, driven by the bearing force's component along the mode's direction at the bearing
(``mode_axis``, a clock angle; :func:`~bearingmodel.measurement.housing_force`'s ``axis`` is its angle
from the load line).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pandas as pd

from bearingmodel.io.records import load_record, registry
from bearingmodel.measurement import (
    TransferPath,
    fit_transfer_path,
    housing_force,
    noise_density_of,
    sensor_dt,
    sensor_signal,
)
from bearingmodel.model.dynamics import Case, simulate
from bearingmodel.signal.spectra import envelope_spectrum, sidebands

from . import comparison as cmp

#: The records, beyond the path's, that decide which members are kept (:data:`KEEP_FACTOR`).
CHECKS = {"CWRU": ("cwru_144",), "MFPT": ()}

#: Where each data set's white noise floor is read (:func:`~bearingmodel.measurement.noise_density_of`):
#: (record, band [Hz] or None for the record's whole RMS, why). Notebook 17 prints the MFPT floor's
#: check against the fault-free baseline, which is neither fitted nor predicted.
NOISE = {
    "CWRU": (
        cmp.SENSOR_FITS["cwru_de"]["noise_record"],
        None,
        "the fault-free record's whole RMS, as the rig's stored path takes it (notebook 13): the fault "
        "records at 12 kHz leave no band above the path's 2-5.5 kHz to read a floor in",
    ),
    "MFPT": (
        cmp.SENSOR_FITS["mfpt_nice"]["record"],
        (20000.0, 24414.0),
        "the path record itself, from 20 kHz (twice the top of the path's band) to 24.4 kHz (half the "
        "lower of MFPT's two rates, so the band every MFPT record holds): that the fault adds nothing there "
        "is checked against the fault-free baseline at the same load and speed",
    ),
}

#: Every record a data set's model is fitted on: the transfer path's record (as
#: :data:`~.comparison.SENSOR_FITS` names it for the rig's stored path), the record its noise floor
#: is read from (:data:`NOISE`) and the :data:`CHECKS`. No other record enters a fit.
FIT_SET = {
    ds: {
        "path": cmp.SENSOR_FITS[rig]["record"],
        "noise": NOISE[ds][0],
        "noise_band": NOISE[ds][1],
        "check": CHECKS[ds],
    }
    for ds, rig in cmp.DATASET_RIG.items()
}


def fit_records(dataset: str) -> tuple[str, ...]:
    """Every record of ``dataset``'s fit set (:data:`FIT_SET`), each once (MFPT's path record also
    gives its noise floor)."""
    fit = FIT_SET[dataset]
    return tuple(dict.fromkeys((fit["path"], fit["noise"], *fit["check"])))


#: What the rigs do not publish, drawn per member: (law, low, high, source). ``log``: uniform in
#: the logarithm; ``lin``: uniform. SI units (N, m, deg, fraction of the ball spacing).
RANGES = {
    "CWRU": {
        "load": (
            "log",
            42.4,
            424.0,
            "CWRU publishes no radial load (its hp are motor torque): from a tenth of the paper's 424 N "
            "(about the drive-end share of a 2 hp motor's rotor weight, an estimate) to the paper's",
        ),
        "clearance": (
            "lin",
            -10e-6,
            20e-6,
            "SKF's normal (CN) radial internal clearance of a 6205 is 5-20 um before mounting; an "
            "interference fit takes up to some 15 um of it (assumption), down to a preload",
        ),
        "load_angle": (
            "lin",
            0.0,
            90.0,
            "CWRU's data tables and Smith & Randall (2015, section 4) put the load at 6:00 (0 deg, the "
            "shaft's weight; docs/data.md, CWRU quirk 3, which the other notebooks follow); one paragraph "
            "of CWRU's site calls 3:00 (90 deg) directly in the load zone: anywhere between",
        ),
        "mode_axis": (
            "lin",
            -90.0,
            90.0,
            "the direction (deg from 6:00, positive towards 3:00) in which the bearing's force drives the "
            "housing mode the 12:00 accelerometer reads: not published; the fit set's 3:00 record (144) "
            "shows its fault about as strongly as its 6:00 record (130), so it is not assumed vertical",
        ),
        "slip": ("lin", 0.01, 0.02, "Smith & Randall (2015) measure 1-2 % slip on the CWRU records"),
    },
    "MFPT": {
        "clearance": ("lin", -10e-6, 20e-6, "MFPT publishes no clearance: the range taken for the 6205 (assumption)"),
        "slip": ("lin", 0.01, 0.02, "the CWRU range (Smith & Randall 2015), MFPT publishes none"),
    },
}

#: The rule that keeps a member, decided on the fit set alone: its model of each faulty fit record
#: (the path's record and the ``check`` records of :data:`FIT_SET`), through the path fitted on the
#: first, must give that record's envelope line at the fault frequency within this factor. The
#: fit sets the band's power on one record; how much of it is periodic at the fault, and how the
#: fault's position changes it (the load's direction), it does not set.
KEEP_FACTOR = 2.0

#: What is known to be wrong with a record before any model is set beside it (docs/data.md).
CAVEATS = {
    **{f"cwru_{n}": "NTN bearing of unpublished geometry, the 6205 assumed (CWRU quirk 10)" for n in range(3001, 3009)},
    "cwru_236": "clipped in sections (CWRU quirk 5)",
    "cwru_237": "clipped in sections (CWRU quirk 5)",
    "cwru_158": "speed label off by about 1.4 % (CWRU quirk 6)",
    **{f"cwru_{n}": "almost no outer-race signature (CWRU quirk 9)" for n in (197, 198, 199, 200)},
}

#: The quantities predicted, with their units (``sideband_ratio``: inner-race records only).
QUANTITIES = {"rms": "m/s^2", "kurtosis": "", "env_line": "m/s^2", "env_line_2": "m/s^2", "sideband_ratio": ""}


def draw_members(dataset: str, n: int, seed: int = 0, ranges: dict | None = None) -> pd.DataFrame:
    """``n`` members' parameters for ``dataset``: a Latin hypercube over :data:`RANGES` (or
    ``ranges``, the same form; a range whose ends are equal pins its parameter), scipy.stats.qmc,
    seeded; one row per member, with the member's seed (its cases' slip and noise seeds are made
    from it and the record's name, :func:`member_case`)."""
    from scipy.stats import qmc

    ranges = RANGES[dataset] if ranges is None else ranges
    u = qmc.LatinHypercube(d=len(ranges), seed=seed).random(n)
    out = {"member": np.arange(n)}
    for j, (name, (law, lo, hi, _)) in enumerate(ranges.items()):
        out[name] = (
            np.exp(np.log(lo) + u[:, j] * (np.log(hi) - np.log(lo))) if law == "log" else lo + u[:, j] * (hi - lo)
        )
    out["seed"] = 1000 * (seed + 1) + np.arange(n)
    return pd.DataFrame(out)


def member_case(name: str, member, width: float | None = None, shape: str = "hermite") -> Case:
    """Record ``name``'s model case (:func:`~.comparison.record_case`) under ``member``'s parameters:
    its load, clearance and slip, a defect fixed in space (the outer race's) moved to its angle from
    the load (one that turns, with the shaft or its ball, meets every direction anyway), the defect's
    pulse ``shape`` (:data:`bearingmodel.SHAPES`; the paper's by default), and a seed of its own for
    each (record, member) pair: the record's (:func:`~.comparison.record_seed`) plus the member's, so
    that no two records of one member share their slip and noise draws."""
    base = cmp.record_case(name, width=width)
    angle = math.radians(float(member.get("load_angle", 0.0)))
    defects = tuple(
        replace(d, shape=shape, position=d.position - (angle if d.site.frame == "fixed" else 0.0)) for d in base.defects
    )
    load = float(member["load"]) if "load" in member else None
    return Case(
        load=base.load if base.load is not None else load,
        defects=defects,
        clearance=float(member["clearance"]),
        speed=base.speed,
        label=name,
        slip=float(member["slip"]),
        seed=(cmp.record_seed(name) + int(member["seed"])) % 2**32,
    )


def kept(members: pd.DataFrame, paths: list, table: pd.DataFrame):
    """The members :func:`fit_members`'s ``table`` keeps, with their paths: ``(members, paths)``."""
    keep = table.kept.to_numpy()
    return members[keep], [p for p, k in zip(paths, keep) if k]


def sensor_axis(member) -> float:
    """The angle [rad] from the load line of the direction in which the bearing force drives the
    housing mode the sensor reads (:func:`~bearingmodel.measurement.housing_force`'s ``axis``):
    ``mode_axis - load_angle``, both clock angles from 6:00 (0 where not drawn)."""
    return math.radians(float(member.get("mode_axis", 0.0)) - float(member.get("load_angle", 0.0)))


def member_path(member) -> TransferPath:
    """The transfer path :func:`fit_members` fitted for ``member``, from its table's row (columns
    ``resonance_hz``, ``damping_ratio``, ``gain_per_kg``), without noise."""
    return TransferPath(
        frequency=float(member["resonance_hz"]),
        damping=float(member["damping_ratio"]),
        gain=float(member["gain_per_kg"]),
    )


def _run(rig, names, members, fs, t_end, width, shape):
    cases = [member_case(n, m, width, shape) for n in names for _, m in members.iterrows()]
    outputs = ("ax", "ay") if {"load_angle", "mode_axis"} & set(members) else ("ax",)
    return simulate(rig, cases, t_end=t_end, dt=sensor_dt(fs), outputs=outputs)


def fit_members(rig, dataset: str, members: pd.DataFrame, *, t_end=1.5, t_discard=0.5, width=None, shape="hermite"):
    """Each member's transfer path fitted on ``dataset``'s path record under its parameters, and
    which members :data:`KEEP_FACTOR` keeps.

    The path's form and band are those of :data:`~.comparison.SENSOR_FITS`; the records are read
    through :func:`bearingmodel.io.records.load_record`, and only those of :func:`fit_records`. The
    defects take the pulse ``shape`` (:func:`member_case`); :func:`predict` must be given the same.
    Returns ``(paths, table, fit_rows)``: one :class:`~bearingmodel.measurement.TransferPath` per
    member; one row per member with its parameters, its fitted path, its model of each faulty fit
    record (``env_line_<record>``, ``factor_<record>``) and ``kept``; and, as :func:`predict` gives
    them, the members' measures of the faulty fit records.
    """
    spec = cmp.SENSOR_FITS[cmp.DATASET_RIG[dataset]]
    fit = FIT_SET[dataset]
    rec, quiet = load_record(fit["path"]), load_record(fit["noise"])
    density = noise_density_of(quiet.signal, quiet.fs, band=fit["noise_band"])
    faulty = (fit["path"], *fit["check"])
    rates = {float(registry()[n]["fs_hz"]) for n in faulty}
    if rates != {rec.fs}:
        raise ValueError(
            f"{dataset}'s faulty fit records {faulty} must share the path record's rate; got {sorted(rates)} Hz"
        )
    run = _run(rig.with_(sensor=None), faulty, members, rec.fs, t_end, width, shape)  # the path record's first
    k = len(members)
    force = housing_force(run.after(t_discard), [sensor_axis(m) for _, m in members.iterrows()] * len(faulty))[:k]
    paths = []
    for f in force:
        path, _, _ = fit_transfer_path(f, run.sample_rate, rec.signal, rec.fs, spec["band"], kind=spec["kind"])
        paths.append(path.with_(noise_density=density))
    table = members.assign(
        resonance_hz=[p.frequency for p in paths],
        damping_ratio=[p.damping for p in paths],
        gain_per_kg=[p.gain for p in paths],
    )
    model = _measure_run(run, faulty, members, paths, rec.fs, t_discard, spec["band"])
    measured = measured_rows(faulty, model.attrs["samples"]).set_index("record")
    kept = np.ones(k, bool)
    for n in faulty:
        got = model[model.record == n].set_index("member").env_line.reindex(members.member).to_numpy()
        ref = float(measured.loc[n, "env_line"])
        factor = np.maximum(got / ref, ref / got)
        table[f"env_line_{n}"] = got
        table[f"factor_{n}"] = factor
        kept &= factor <= KEEP_FACTOR
    table["kept"] = kept
    return paths, table, model


def measures(x, fs: float, name: str, band) -> dict:
    """:func:`~.comparison.signal_measures` of one signal for record ``name`` and, for an inner-race
    record, the sideband ratio (lower + upper envelope line at the line -+ the shaft rate) / line."""
    x = np.asarray(x, float)
    line_hz = cmp.fault_line_hz(name)
    env = envelope_spectrum(x, fs, band=band)
    out = cmp.signal_measures(x, fs, line_hz, band, env=env)
    entry = registry()[name]
    if entry["fault"] == "inner race":
        fr = float(entry["shaft_rpm"]) / 60.0
        line = env.amplitude_at(line_hz, tolerance=0.02 * line_hz)
        lo, hi = sidebands(env, line[1], fr, 0.2 * fr)
        out["sideband_ratio"] = (lo.amplitude + hi.amplitude) / line[0]
    return out


def _measure_run(run, names, members, paths, fs, t_discard, band) -> pd.DataFrame:
    """:func:`measures` of every case of ``run`` (the cases of :func:`_run`: ``names`` x ``members``)
    through its member's path: one row per (record, member); the signals' length in ``attrs["samples"]``."""
    k = len(members)
    axes = [sensor_axis(m) for _, m in members.iterrows()]
    x = sensor_signal(
        run, list(paths) * len(names), fs, t_discard=t_discard, axis=axes * len(names)
    ).acceleration.values
    rows = [
        {"record": n, "member": int(member)} | measures(x[j * k + m], fs, n, band)
        for j, n in enumerate(names)
        for m, member in enumerate(members.member)
    ]
    out = pd.DataFrame(rows)
    out.attrs["samples"] = {n: x.shape[1] for n in names}
    return out


def predict(rig, dataset, names, members, paths, *, t_end=1.5, t_discard=0.5, width=None, shape="hermite", chunk=4):
    """Every record of ``names`` run by every member (its parameters, its path, its noise, the
    defects' pulse ``shape`` the paths were fitted with): one row per (record, member) with
    :func:`measures` of the model's sensor signal; ``chunk`` records per batch (memory: records x
    members x samples). A record of the fit set is refused. The model signals' lengths are in
    ``attrs["samples"]``."""
    inside = sorted(set(names) & set(fit_records(dataset)))
    if inside:
        raise ValueError(f"records {inside} are in {dataset}'s fit set (FIT_SET): they are fitted, not predicted")
    band = cmp.SENSOR_FITS[cmp.DATASET_RIG[dataset]]["band"]
    reg = registry()
    by_rate = {}
    for n in names:
        by_rate.setdefault(float(reg[n]["fs_hz"]), []).append(n)
    parts = []
    for fs, group in by_rate.items():
        for i in range(0, len(group), chunk):
            part = group[i : i + chunk]
            run = _run(rig.with_(sensor=None), part, members, fs, t_end, width, shape)
            parts.append(_measure_run(run, part, members, paths, fs, t_discard, band))
    out = pd.concat(parts, ignore_index=True)
    out.attrs["samples"] = {n: v for p in parts for n, v in p.attrs["samples"].items()}
    return out


def measured_segments(name: str, n: int) -> pd.DataFrame:
    """:func:`measures` of record ``name`` over each of its consecutive segments of ``n`` samples (the
    model's length), one row per segment; the first is what a prediction is set beside."""
    rec = load_record(name)
    band = cmp.SENSOR_FITS[cmp.DATASET_RIG[registry()[name]["dataset"]]]["band"]
    return pd.DataFrame(
        [measures(rec.signal[i : i + n], rec.fs, name, band) for i in range(0, rec.signal.size - n + 1, n)]
    )


def measured_rows(names, n_samples: dict) -> pd.DataFrame:
    """:func:`measures` of each measured record over the model's length (``n_samples[name]``): the
    first segment of :func:`measured_segments`."""
    reg = registry()
    rows = []
    for n in names:
        rec = load_record(n)
        spec = cmp.SENSOR_FITS[cmp.DATASET_RIG[reg[n]["dataset"]]]
        rows.append({"record": n} | measures(rec.signal[: n_samples[n]], rec.fs, n, spec["band"]))
    return pd.DataFrame(rows)
