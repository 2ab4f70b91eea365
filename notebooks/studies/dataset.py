"""A labelled synthetic fault data set: the model's accelerometer signals at CWRU's rate, by the thousand.

``make dataset`` (``python -m studies.dataset``) and notebook 16. Every case is drawn from a
seeded design (:func:`design`): a fault location (none, outer race, inner race, rolling element,
a quarter each), its size (width) and position, the shaft speed, the level of the sensor's noise,
and one of notebook 17's ensemble members (:func:`members`): the CWRU drive-end rig's unpublished
load, clearance, slip, load direction and sensor direction as that notebook draws them, with the
transfer path fitted for that member on CWRU's path record, among the members its fit set keeps.
The defects take the pulse of a round pit narrower than the ball's contact (``pit``), as notebook
17 predicts CWRU with. Each case is simulated on the CWRU drive-end rig (``cwru_de``: the paper's
6205 at CWRU's rotor, ``bearingmodel/tables/rigs.csv``) through the sensor chain of
:mod:`bearingmodel.measurement` at 12 kHz, and written by :func:`~bearingmodel.analysis.sweeps.sweep`
to a store (:mod:`bearingmodel.analysis.sweeps`): the signals as Zarr, the features and labels as
Parquet, and a data card (:func:`data_card`) with the exact command, the package version, the
checksum of the values, what was fitted on which record and how far notebook 17's predictions of
CWRU's records are from the measured ones.
"""

from __future__ import annotations

import argparse
import math
import os
import shlex
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from bearingmodel._checks import check_int
from bearingmodel.analysis import features as feats
from bearingmodel.analysis import sweeps
from bearingmodel.analysis.sweeps import sweep
from bearingmodel.io.records import sha256
from bearingmodel.model.bearing import load_rig, rpm_to_rad_s
from bearingmodel.model.defects import Defect
from bearingmodel.model.kinematics import defect_frequencies
from bearingmodel.model.load_distribution import static_equilibrium
from bearingmodel.model.results import sweep_cases

from . import prediction
from .paths import RESULTS

#: The rig: the paper's SKF 6205 at CWRU's rotor (bearingmodel/tables/rigs.csv); its sensor path gives the
#: noise level the design scales, each case's path is its member's.
RIG = "cwru_de"
#: CWRU's 12 kHz drive-end records (shared/data/README.md).
FS = 12000.0
#: Simulated time per case and the start-up transient dropped [s]: 1 s of signal is kept (1 Hz bins,
#: a hundred outer-race impacts at the lowest speed). The rotor settles within 0.1 s (notebook 04's
#: transient); half a second is kept off for the slowest decays of the housing mode too.
T_END, T_DISCARD = 1.5, 0.5
LOCATIONS = ("none", "outer", "inner", "ball")
#: The ranges of the design, each drawn uniformly (noise: log-uniformly), with where they come from.
RANGES = {
    "width": (0.15e-3, 0.55e-3, "m", "defect width L: CWRU's seeded faults are 0.18, 0.36 and 0.53 mm (7-21 mils)"),
    "position": (0.0, 2.0 * math.pi, "rad", "leading edge of the defect, any angle (Defect.position's frame)"),
    "speed": (
        rpm_to_rad_s(1200.0),
        rpm_to_rad_s(1800.0),
        "rad/s",
        "shaft speed: 1200-1800 rpm, CWRU's 1730-1797 rpm and below",
    ),
    "noise_factor": (0.25, 4.0, "", "noise density as a multiple of CWRU's fault-free record's (log-uniform)"),
}
#: The pulse shape of every defect: a round pit narrower than the ball's contact and deeper than its
#: drop (CWRU's EDM pits are 0.28 mm deep, docs/data.md), notebook 17's for CWRU.
SHAPE = "pit"
#: The defect the design's location, width and position change (sweep's template).
TEMPLATE = Defect(position=0.0, width=RANGES["width"][0], shape=SHAPE)
#: Notebook 17's ensemble: every member's parameters, fitted path and whether the fit set keeps it.
MEMBERS_TABLE = "x17_members.csv"
#: Notebook 17's predictions of every other record, which the data card sums up.
PREDICTIONS_TABLE = "x17_predictions.csv"
#: What a case takes from its member (the members table's columns), with their meaning.
MEMBER_FIELDS = {
    "load": "radial load [N] (CWRU publishes none)",
    "clearance": "radial internal clearance [m] (negative: a preload)",
    "slip": "the balls' slip, standard deviation in ball spacings",
    "load_angle": "the load's clock angle from 6:00 [deg]",
    "mode_axis": "the clock angle from 6:00 in which the force drives the housing mode [deg]",
    "resonance_hz": "the transfer path's resonance [Hz], fitted on the path record",
    "damping_ratio": "the transfer path's damping ratio, fitted on the path record",
    "gain_per_kg": "the transfer path's gain [(m/s^2)/N], fitted on the path record",
}
DEFAULT_CASES = 4096


def tables_dir() -> Path:
    """Where notebook 17's tables are read from: the results being written
    (``$BEARINGMODEL_RESULTS``: ``make figures`` runs notebook 17 before notebook 16 there) where they
    hold :data:`MEMBERS_TABLE`, else the clone's committed ``results/`` (``make quick``, a script)."""
    written = os.environ.get("BEARINGMODEL_RESULTS")
    if written and (Path(written) / "tables" / MEMBERS_TABLE).is_file():
        return Path(written) / "tables"
    return RESULTS / "tables"


def _members_table(path: Path) -> pd.DataFrame:
    """Notebook 17's whole members table at ``path`` (every dataset, kept or not), checked."""
    if not path.is_file():
        raise FileNotFoundError(
            f"{path}: notebook 17's ensemble members are not there; make figures (notebook 17) writes them"
        )
    t = pd.read_csv(path)
    missing = sorted({"member", "dataset", "kept", *MEMBER_FIELDS} - set(t.columns))
    if missing:
        raise ValueError(f"{path}: the members table lacks the columns {missing}")
    if t["kept"].dtype != bool:
        raise ValueError(f"{path}: the column 'kept' must be True or False on every row; got {t['kept'].unique()!r}")
    if not (t["dataset"].eq("CWRU") & t["kept"]).any():
        raise ValueError(f"{path}: no CWRU member is kept; the data set draws from the kept ones")
    return t


def _kept(table: pd.DataFrame) -> pd.DataFrame:
    """The kept CWRU members of a members table, one row each."""
    return table[(table["dataset"] == "CWRU") & table["kept"]].reset_index(drop=True)


def members(table=None) -> pd.DataFrame:
    """Notebook 17's CWRU ensemble members that its fit set keeps, one row each, from ``table``
    (default: :data:`MEMBERS_TABLE` in :func:`tables_dir`)."""
    return _kept(_members_table(tables_dir() / MEMBERS_TABLE if table is None else Path(table)))


def _predictions(tables: Path) -> pd.DataFrame:
    """Notebook 17's predicted CWRU rows of RMS and the envelope line, with each row's factor
    max(m/x, x/m) and band width (upper over lower end)."""
    path = tables / PREDICTIONS_TABLE
    if not path.is_file():
        raise FileNotFoundError(
            f"{path}: notebook 17's predictions are not there; make figures (notebook 17) writes them"
        )
    pred = pd.read_csv(path)
    pred = pred[(pred["dataset"] == "CWRU") & (pred["role"] == "predict") & pred["quantity"].isin(["rms", "env_line"])]
    return pred.assign(factor=np.maximum(pred["ratio"], 1.0 / pred["ratio"]), width=pred["band_hi"] / pred["band_lo"])


def design(n_cases: int, seed: int = 0, rig=None, ensemble=None) -> dict:
    """The design of ``n_cases`` cases drawn with ``seed`` (numpy PCG64): each location on a quarter
    of the cases (in a shuffled order), the other values uniformly in :data:`RANGES`, the noise
    density log-uniformly around the rig's, a member of ``ensemble`` (default :func:`members`) for
    each case, uniformly, and the seed of the case's slip and noise streams ``seed`` x 2^32 + the
    case's number: data sets of other design seeds share no stream.

    Returns ``{"axes": the zipped sweep axes, "member": each case's member number, "sensor":
    its transfer path, "sensor_axis": its sensor's direction from the load line [rad]}``. The
    member's load direction enters through the sensor's direction only: ``position`` is the
    defect's angle from the load, wherever the load points (studies.prediction's module docstring)."""
    n = check_int("n_cases", n_cases, lo=4, hi=10_000_000)
    rig = load_rig(RIG) if rig is None else rig
    ensemble = members() if ensemble is None else ensemble
    rng = np.random.Generator(np.random.PCG64(check_int("seed", seed, lo=0)))
    location = np.array(LOCATIONS)[rng.permutation(np.arange(n) % len(LOCATIONS))]
    draw = {k: rng.uniform(lo, hi, n) for k, (lo, hi, *_) in RANGES.items() if k != "noise_factor"}
    lo, hi = (math.log(v) for v in RANGES["noise_factor"][:2])
    noise = rig.sensor.noise_density * np.exp(rng.uniform(lo, hi, n))
    pick = ensemble.iloc[rng.integers(len(ensemble), size=n)].reset_index(drop=True)
    return {
        "axes": {
            "location": location.tolist(),
            "width": draw["width"].tolist(),
            "position": draw["position"].tolist(),
            "load": pick["load"].tolist(),
            "clearance": pick["clearance"].tolist(),
            "speed": draw["speed"].tolist(),
            "slip": pick["slip"].tolist(),
            "seed": [seed * 2**32 + i for i in range(n)],
            "noise_density": noise.tolist(),
        },
        "member": pick["member"].to_numpy(),
        "sensor": [prediction.member_path(m) for _, m in pick.iterrows()],
        "sensor_axis": [prediction.sensor_axis(m) for _, m in pick.iterrows()],
    }


def cases(n_cases: int, seed: int = 0, rig=None, ensemble=None) -> tuple:
    """The cases :func:`generate` simulates for :func:`design`'s draw (the same arguments), without
    their sensor paths: what ``make bench`` times as the data set's mix."""
    return sweep_cases(design(n_cases, seed, rig, ensemble)["axes"], TEMPLATE, zipped=True, sensor=True)[0]


def generate(
    store,
    n_cases: int = DEFAULT_CASES,
    seed: int = 0,
    *,
    executor=None,
    chunk: int = 256,
    progress=None,
    t_end: float = T_END,
    t_discard: float = T_DISCARD,
):
    """Run the design of ``n_cases`` cases into ``store`` (resuming one left unfinished) and return
    the store's Dataset. The signals are stored as float32 (7 significant digits, far below the
    noise); the features are computed from the float64 signals."""
    rig = load_rig(RIG)
    drawn = design(n_cases, seed, rig)
    return sweep(
        rig,
        t_end=t_end,
        t_discard=t_discard,
        defect=TEMPLATE,
        zipped=True,
        sensor=drawn["sensor"],
        sensor_axis=drawn["sensor_axis"],
        fs=FS,
        executor=executor,
        store=store,
        chunk=chunk,
        progress=progress,
        dtype="float32",
        labels={"member": drawn["member"].tolist()},
        **drawn["axes"],
    )


_PATH_RECORD = prediction.FIT_SET["CWRU"]["path"]
#: What each label means (the data card's first table); units from the store's attributes.
LABELS = {
    "case": "the case's number in the data set (its row in signals.zarr)",
    "label": "a case's own label (empty here: the labels are the other fields)",
    "location": "fault location: none, outer (race), inner (race), ball (rolling element)",
    "width": "defect width L along the surface (NaN for none)",
    "position": "the defect's leading edge (NaN for none): outer race, from the load direction in the "
    "sense of the cage's rotation; inner race, on the ring from the load direction at shaft angle 0 (t = 0, "
    "before the dropped start); ball, on the ball from its outer contact at spin angle 0",
    "load": "radial load W, along the model's x axis (the case's member's)",
    "clearance": "radial internal clearance, negative for a preload (the case's member's)",
    "speed": "shaft speed (constant; in Hz: speed / 2 pi)",
    "slip": "standard deviation of each ball's wander about its kinematic position, in ball spacings "
    "(a smooth zero-mean wander that does not drift: a seeded cubic B-spline, knots one spacing apart; "
    "the case's member's)",
    "seed": "seed of the slip's and of the noise's random streams: design seed x 2^32 + case",
    "noise_density": "spectral density of the sensor's white noise",
    "noise_rms": "RMS of the noise added, noise_density x sqrt(fs / 2)",
    "resonance": f"the transfer path's resonance (the case's member's, fitted on {_PATH_RECORD})",
    "damping_ratio": f"the transfer path's damping ratio (the case's member's, fitted on {_PATH_RECORD})",
    "gain": f"the transfer path's gain, (m/s^2)/N (the case's member's, fitted on {_PATH_RECORD})",
    "sensor_axis": "the direction, from the load line, in which the bearing force drives the sensor's "
    "housing mode (the case's member's mode_axis - load_angle)",
    "member": f"the case's member of notebook 17's CWRU ensemble (the `member` column of {MEMBERS_TABLE}'s CWRU rows): the cases "
    "of one member share its load, clearance, slip, sensor axis and transfer path; group on it to keep a "
    "member's cases on one side of a train/test split",
}


def _fit_lines(ensemble: pd.DataFrame, pred: pd.DataFrame, noise_density: float) -> list:
    """The data card's account of what was fitted on which record (``ensemble``: notebook 17's whole
    members table; ``noise_density``: the rig's, of the noise record), and how far notebook 17's
    predictions of CWRU's other records (``pred``, :func:`_predictions`) are from the measured ones."""
    cwru = ensemble[ensemble["dataset"] == "CWRU"]
    kept = _kept(ensemble)
    fit = prediction.FIT_SET["CWRU"]
    lines = [
        "## Fitted on measured records (notebook 17)",
        "",
        f"Each case takes one of the {len(kept)} members of notebook 17's CWRU ensemble that its fit set keeps "
        f"(of {len(cwru)} drawn): the unpublished parameters drawn over studies.prediction.RANGES, the transfer "
        f"path fitted for each member on record {fit['path']} (its band power), the noise level of record "
        f"{fit['noise']} ({noise_density:.4g} (m/s^2)/sqrt(Hz), which the design scales by "
        "`noise_factor`), and a member kept where its model of the fit set's faulty records "
        f"({', '.join((fit['path'], *fit['check']))}) gives their envelope line within "
        f"x{prediction.KEEP_FACTOR:g}. No other measured record enters. Over the kept members (5 %, 50 %, 95 %):",
        "",
        "| parameter | 5 % | median | 95 % | meaning |",
        "|---|---|---|---|---|",
    ]
    for k, meaning in MEMBER_FIELDS.items():
        q = kept[k].quantile([0.05, 0.5, 0.95]).to_numpy()
        lines.append(f"| `{k}` | {q[0]:.4g} | {q[1]:.4g} | {q[2]:.4g} | {meaning} |")
    caveated = sorted(set(pred["record"]) & set(prediction.CAVEATS))
    lines += [
        "",
        "How far these signals are from measured ones: notebook 17 runs the same members on every other CWRU "
        f"drive-end record (its `{PREDICTIONS_TABLE}`). Per fault location, the medians over those "
        "records of the model over the measured value, of the factor max(m/x, x/m), of the 90 % band's width "
        "(its upper over its lower end), and the share of records whose measured value lies in the band. As "
        f"notebook 17's targets count them, every predicted record is in, the {len(caveated)} with a caveat "
        "(studies.prediction.CAVEATS: the NTN bearings of unpublished geometry, clipped records, records "
        "without an outer-race signature) among them:",
        "",
        "| fault | quantity | records | model / measured | factor | band width | inside the band |",
        "|---|---|---|---|---|---|---|",
    ]
    for (fault, quantity), g in pred.groupby(["fault", "quantity"]):
        lines.append(
            f"| {fault} | {quantity} | {len(g)} | {g['ratio'].median():.3g} | {g['factor'].median():.3g} | "
            f"{g['width'].median():.3g} | {g['inside_band'].astype(bool).mean():.0%} |"
        )
    lines += [
        "",
        "A level in this data set is the model's and carries these factors; notebook 17 shows them record by "
        "record, over size, position and load, and says what the model still cannot do.",
        "",
    ]
    return lines


def data_card(store, command: str) -> str:
    """The data card of a finished store (Markdown): what each field means and its unit, how it was
    generated, the exact command, the package's version and the checksum of the values."""
    import json

    store = Path(store)
    spec = json.loads((store / sweeps.SPEC).read_text())
    ds = sweeps.open_store(store)
    table = sweeps.read_features(store)
    counts = table["location"].value_counts().reindex(list(LOCATIONS), fill_value=0)
    fs = float(ds.attrs["sample_rate_Hz"])
    resonance = ds["resonance"].values  # each case's envelope band (features.envelope_band), its lowest and highest
    band = [
        feats.envelope_band(ds.attrs | {"resonance_Hz": float(f)})[k]
        for k, f in enumerate((resonance.min(), resonance.max()))
    ]
    rig = load_rig(spec["rig"])
    b = rig.bearing
    orders = defect_frequencies(b, 2.0 * math.pi).orders()
    tables = tables_dir()
    table17 = _members_table(tables / MEMBERS_TABLE)
    ensemble = _kept(table17)
    pred = _predictions(tables)
    factors = (
        pred.groupby(["fault", "quantity"])["factor"].median().groupby("fault").agg(["min", "max"]).sort_values("min")
    )
    gains = ensemble["gain_per_kg"]
    zone = np.degrees(
        [static_equilibrium(b, m.load, clearance=m.clearance).zone_half_angle for m in ensemble.itertuples()]
    )
    lines = [
        "# Data card: synthetic rolling-bearing fault signals (bearingmodel)",
        "",
        f"{spec['cases']} cases, {ds.sizes['time']} samples each at {fs:g} Hz "
        f"(from t = {float(ds['time'].values[0]):g} s to {float(ds['time'].values[-1]):g} s of the run, both "
        "ends included), the sensor's acceleration in m/s^2. Cases per location: "
        + ", ".join(f"{k} {v}" for k, v in counts.items())
        + ". The levels are the model's: on CWRU's records notebook 17 finds them off by the factors of "
        'the section "Fitted on measured records" (median factors of the RMS and the envelope line: '
        + ", ".join(f"{f} x{r['min']:.3g}-{r['max']:.3g}" for f, r in factors.iterrows())
        + f"); the members' transfer gains span a factor of {gains.max() / gains.min():.0f} "
        f"({gains.min():.3g} to {gains.max():.3g} (m/s^2)/N), so keep a member's cases (`member`) on one "
        "side of a split.",
        "",
        "## Files",
        "",
        "* `signals.zarr`: `acceleration` [m/s^2] on (case, time), float32, and `noise_rms` [m/s^2] on case; "
        "every label below as a coordinate. Read with `xarray.open_zarr(path, consolidated=False)`.",
        "* `features/`: one row per case, the labels and the features (Parquet). Read with `pandas.read_parquet(path)`.",
        "* `sweep.json`: the settings; `done/`: one record per chunk of cases computed.",
        "",
        "## Labels",
        "",
        "| field | unit | meaning |",
        "|---|---|---|",
    ]
    for k, meaning in LABELS.items():
        unit = ds[k].attrs.get("units", "") if k in ds.variables else ""
        lines.append(f"| `{k}` | {unit or '-'} | {meaning} |")
    lines += [
        "",
        "Also, as coordinates and columns: the resolved case parameters (`stiffness` "
        "[N/m^1.5], `speed_profile`, `n_defects`) and the defect's (`defect_location`, `defect_position` [rad], "
        "`defect_width` [m], `defect_depth` [m, NaN: the geometric drop; a pit's from the case's static equilibrium], `defect_amplitude` [m], `defect_shape`, "
        "`defect_ball`).",
        "",
        f"Bearing {b.name}: {b.n_balls} balls of {b.ball_diameter * 1e3:.2f} mm on a {b.pitch_diameter * 1e3:.2f} mm "
        "pitch circle, contact angle 0. Fault frequencies as multiples of the shaft frequency (speed / 2 pi): "
        + ", ".join(f"{k} {v:.4f}" for k, v in orders.items())
        + ".",
        "",
        "## Features (features/, one row per case)",
        "",
        f"From the float64 signal before storage (`bearingmodel.analysis.features`; line values are amplitudes, "
        f"peak, in m/s^2): `rms_m_s2`, `kurtosis`, "
        f"`crest_factor`; `line_<f>_<k>_m_s2`, the line at k x f (k = 1..{feats.N_HARMONICS}) of the flat-top spectrum "
        f"within +-{feats.SLIP:.0%} for f = BPFO, BPFI, 2xBSF at the case's speed; `env_line_<f>_m_s2` and "
        f"`env_ratio_<f>`, the line in the envelope spectrum of the band 0.6-1.6 x the case's `resonance` "
        f"(at most 0.45 x the rate; {band[0]:.0f}-{band[1]:.0f} Hz "
        "over the cases) and its ratio to the median level "
        "from 5 Hz to 4 f.",
        "",
        "## Read before use",
        "",
        "* An outer-race defect is fixed in space, and its position is drawn over the whole circle. Outside "
        f"the static load zone (a half-angle of {zone.min():.0f} to {zone.max():.0f} deg either side of the load "
        f"direction over the members' loads and clearances, median over the members {np.median(zone):.0f} deg, "
        "bearingmodel.static_equilibrium; 180 deg where a preload loads every ball) the balls pass it less loaded and strike "
        "less, so how visible an outer-race fault is depends on its `position` together with the case's "
        "`load` and `clearance` (notebook 16 plots the ratio against the angle, the cases outside their zone "
        "marked). Inner-race and ball defects turn through the load zone every shaft or cage turn.",
        "* A ball defect's envelope is a comb at the cage frequency around 2xBSF; BPFO is exactly "
        f"{b.n_balls} x FTF, so it raises the BPFO (and near-lying BPFI) ratios too: a method that reads one "
        "line at a time will find several.",
        "* A fault-free bearing is not silent: its stiffness varies at BPFO as the balls pass the load "
        "line (varying compliance), a BPFO line that shows where the noise is low.",
        "* The levels are the model's through one housing mode fitted on one record, not a measurement's "
        "(next section: how far they are from CWRU's other records); some cases of this model are chaotic "
        "(notebook 15): a signal is one run, not an ensemble mean.",
        "* Not in the data: other channels (CWRU also records fan end and base), a tachometer, shaft "
        "unbalance, misalignment or electrical lines, speed changes, more than one defect per case, "
        "non-white noise. A ball defect stays on the ball's contact track (the ball spins about a fixed "
        "axis), which makes it far easier to find than most of CWRU's ball faults (notebook 12).",
        "",
        "## How it was generated",
        "",
        f"* Model: Kulkarni & Sahasrabudhe (2014), Eqs. 10-11, with the outer, inner and rolling-element "
        f"defects of bearingmodel.model.defects, each with the pulse shape `{SHAPE}` (a round pit narrower than "
        f"the ball's contact, its depth from each case's static equilibrium; notebook 17 chose it for CWRU after "
        f"seeing it lower the large faults' lines); rig `{spec['rig']}` (bearingmodel/tables/rigs.csv); semi-implicit Euler at "
        f"dt = {ds.attrs['dt']:.6g} s; {spec['t_end_s']:g} s simulated per case, the first "
        f"{spec['t_discard_s']:g} s dropped.",
        "* Sensor: the bearing force along `sensor_axis`, -M (x'' cos + y'' sin), through the case's member's "
        "driven housing mode (`resonance`, `damping_ratio`, `gain`), resampled to the rate by "
        "scipy.signal.resample_poly, white noise seeded by the case.",
        "* Design (studies.dataset.design; uniform unless said):",
    ]
    for k, (lo, hi, unit, why) in RANGES.items():
        lines.append(f"  * `{k}` {lo:.4g} to {hi:.4g} {unit}: {why}")
    lines += [
        f"  * a member of notebook 17's kept CWRU ensemble per case, uniformly (`{MEMBERS_TABLE}`; next "
        "section): `load`, `clearance`, `slip`, `sensor_axis` and the path's coordinates are its; `seed` = "
        "design seed x 2^32 + `case`.",
        "",
        *_fit_lines(table17, pred, rig.sensor.noise_density),
        "## Reproduce",
        "",
        "```",
        command,
        "```",
        "",
        f"* package: bearingmodel {spec['package_version']}, source SHA-256 `{spec['source_sha256']}`",
        f"* notebook 17's members, `{MEMBERS_TABLE}`: SHA-256 `{sha256(tables / MEMBERS_TABLE)}`",
        "* the checksum holds in the reference environment (environment.lock: CPython 3.11, Linux "
        "x86_64); other platforms may round differently in the last digits",
        f"* checksum of the values (bearingmodel.analysis.sweeps.checksum): `{sweeps.checksum(store)}`",
        f"* store layout version {spec['store_version']}: every file's SHA-256 recorded as written; "
        "`bearingmodel.analysis.sweeps.verify(store)` lists any file changed or missing since (a copy "
        "received from elsewhere is checked with it), and rerunning the command recomputes those chunks",
        "",
    ]
    return "\n".join(lines)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description="Make the labelled synthetic fault data set (studies.dataset).")
    ap.add_argument("--out", required=True, help="the store's folder (resumed if it holds this same data set)")
    ap.add_argument("--cases", type=int, default=DEFAULT_CASES, help=f"number of cases (default {DEFAULT_CASES})")
    ap.add_argument("--seed", type=int, default=0, help="seed of the design (default 0)")
    ap.add_argument("--chunk", type=int, default=256, help="cases per task (default 256)")
    ap.add_argument(
        "--workers", type=int, default=0, help="Dask LocalCluster workers, one kernel thread each (0: in process)"
    )
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (instead of --workers)")
    args = ap.parse_args(argv)
    command = "python -m studies.dataset " + shlex.join(
        ["--out", args.out, "--cases", str(args.cases), "--seed", str(args.seed), "--chunk", str(args.chunk)]
    )
    t0 = time.perf_counter()
    client = cluster = None
    if args.scheduler or args.workers:
        from distributed import Client, LocalCluster

        if args.scheduler:
            client = Client(args.scheduler)
        else:
            cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None)
            client = Client(cluster)
        print(f"dataset: Dask client {client}", file=sys.stderr)
    try:
        generate(args.out, args.cases, args.seed, executor=client, chunk=args.chunk, progress=True)
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    card = data_card(args.out, command)
    (Path(args.out) / "DATACARD.md").write_text(card)
    print(card)
    print(f"dataset: {args.out} in {time.perf_counter() - t0:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
