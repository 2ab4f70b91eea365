"""A labelled synthetic fault data set: the model's accelerometer signals at CWRU's rate, by the thousand.

``make dataset`` (``python -m studies.dataset``) and notebook 16. Every case is drawn from a
seeded design (:func:`design`): a fault location (none, outer race, inner race, rolling element,
a quarter each), its size (width) and position, the radial load, the shaft speed, the seed of the
balls' slip and the level of the sensor's noise. Each is simulated on the CWRU drive-end rig
(``cwru_de``: the paper's 6205 at CWRU's rotor and sensor path, ``bearingmodel/tables/rigs.csv``) through the
sensor chain of :mod:`bearingmodel.measurement` at 12 kHz, and written by
:func:`~bearingmodel.analysis.sweeps.sweep` to a store (:mod:`bearingmodel.analysis.sweeps`): the signals as Zarr,
the features and labels as Parquet, and a data card (:func:`data_card`) with the exact command,
the package version and the checksum of the values.
"""

from __future__ import annotations

import argparse
import math
import shlex
import sys
import time
from pathlib import Path

import numpy as np

from bearingmodel._checks import check_int
from bearingmodel.analysis import features as feats
from bearingmodel.analysis import sweeps
from bearingmodel.analysis.sweeps import sweep
from bearingmodel.model.bearing import load_rig, rpm_to_rad_s
from bearingmodel.model.defects import Defect
from bearingmodel.model.kinematics import defect_frequencies
from bearingmodel.model.load_distribution import static_equilibrium

#: The rig: the paper's SKF 6205 with CWRU's fitted sensor path (bearingmodel/tables/rigs.csv, notebook 13).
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
    "load": (200.0, 800.0, "N", "radial load: about half to twice the paper's 424 N (Table 1)"),
    "speed": (
        rpm_to_rad_s(1200.0),
        rpm_to_rad_s(1800.0),
        "rad/s",
        "shaft speed: 1200-1800 rpm, CWRU's 1730-1797 rpm and below",
    ),
    "noise_factor": (0.25, 4.0, "", "noise density as a multiple of CWRU's fault-free record's (log-uniform)"),
}
#: The balls' slip, standard deviation in ball spacings: the 1-2 % of real bearings (Randall & Antoni 2011).
SLIP = 0.01
DEFAULT_CASES = 4096


def design(n_cases: int, seed: int = 0, rig=None) -> dict:
    """The zipped sweep axes of ``n_cases`` cases drawn with ``seed`` (numpy PCG64): each location
    on a quarter of the cases (in a shuffled order), the other values uniformly in :data:`RANGES`,
    the noise density log-uniformly around the rig's, and the seed of the case's slip and noise
    streams ``seed`` x 2^32 + the case's number: data sets of other design seeds share no stream."""
    n = check_int("n_cases", n_cases, lo=4, hi=10_000_000)
    rig = load_rig(RIG) if rig is None else rig
    rng = np.random.Generator(np.random.PCG64(check_int("seed", seed, lo=0)))
    location = np.array(LOCATIONS)[rng.permutation(np.arange(n) % len(LOCATIONS))]
    draw = {k: rng.uniform(lo, hi, n) for k, (lo, hi, *_) in RANGES.items() if k != "noise_factor"}
    lo, hi = (math.log(v) for v in RANGES["noise_factor"][:2])
    noise = rig.sensor.noise_density * np.exp(rng.uniform(lo, hi, n))
    return {
        "location": location.tolist(),
        "width": draw["width"].tolist(),
        "position": draw["position"].tolist(),
        "load": draw["load"].tolist(),
        "speed": draw["speed"].tolist(),
        "slip": [SLIP] * n,
        "seed": [seed * 2**32 + i for i in range(n)],
        "noise_density": noise.tolist(),
    }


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
    return sweep(
        rig,
        t_end=t_end,
        t_discard=t_discard,
        defect=Defect(position=0.0, width=RANGES["width"][0]),
        zipped=True,
        sensor=True,
        fs=FS,
        executor=executor,
        store=store,
        chunk=chunk,
        progress=progress,
        dtype="float32",
        **design(n_cases, seed, rig),
    )


#: What each label means (the data card's first table); units from the store's attributes.
LABELS = {
    "case": "the case's number in the data set (its row in signals.zarr)",
    "label": "a case's own label (empty here: the labels are the other fields)",
    "location": "fault location: none, outer (race), inner (race), ball (rolling element)",
    "width": "defect width L along the surface (NaN for none)",
    "position": "the defect's leading edge (NaN for none): outer race, from the load direction in the "
    "sense of the cage's rotation; inner race, on the ring from the load direction at shaft angle 0 (t = 0, "
    "before the dropped start); ball, on the ball from its outer contact at spin angle 0",
    "load": "radial load W along the sensor's axis",
    "speed": "shaft speed (constant; in Hz: speed / 2 pi)",
    "slip": "standard deviation of each ball's wander about its kinematic position, in ball spacings "
    "(a smooth zero-mean wander that does not drift: a seeded cubic B-spline, knots one spacing apart)",
    "seed": "seed of the slip's and of the noise's random streams: design seed x 2^32 + case",
    "noise_density": "spectral density of the sensor's white noise",
    "noise_rms": "RMS of the noise added, noise_density x sqrt(fs / 2)",
}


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
    band = feats.envelope_band(ds)
    rig = load_rig(spec["rig"])
    b = rig.bearing
    orders = defect_frequencies(b, 2.0 * math.pi).orders()
    zone = [math.degrees(static_equilibrium(b, w).zone_half_angle) for w in RANGES["load"][:2]]
    lines = [
        "# Data card: synthetic rolling-bearing fault signals (bearingmodel)",
        "",
        f"{spec['cases']} cases, {ds.sizes['time']} samples each at {fs:g} Hz "
        f"(from t = {float(ds['time'].values[0]):g} s to {float(ds['time'].values[-1]):g} s of the run, both "
        "ends included), the sensor's acceleration in m/s^2. Cases per location: "
        + ", ".join(f"{k} {v}" for k, v in counts.items())
        + ".",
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
        "Also, as coordinates and columns: the resolved case parameters (`clearance` [m], `stiffness` "
        "[N/m^1.5], `speed_profile`, `n_defects`) and the defect's (`defect_location`, `defect_position` [rad], "
        "`defect_width` [m], `defect_depth` [m, NaN: the geometric drop], `defect_amplitude` [m], `defect_shape`, "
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
        f"`env_ratio_<f>`, the line in the envelope spectrum of the band {band[0]:.0f}-{band[1]:.0f} Hz "
        "(0.6-1.6 x the sensor's resonance, at most 0.45 x the rate) and its ratio to the median level "
        "from 5 Hz to 4 f.",
        "",
        "## Read before use",
        "",
        "* An outer-race defect is fixed in space, and its position is drawn over the whole circle. Outside "
        f"the load zone (a static half-angle of {zone[0]:.0f} deg at {RANGES['load'][0]:.0f} N to {zone[1]:.0f} deg "
        f"at {RANGES['load'][1]:.0f} N either side of the load direction, bearingmodel.static_equilibrium) the balls "
        "pass it nearly unloaded and it leaves little or no trace: filter on `position` for a set of visible "
        "outer-race faults (notebook 16 plots the ratio against the angle). Inner-race and ball defects turn "
        "through the load zone every shaft or cage turn.",
        "* A ball defect's envelope is a comb at the cage frequency around 2xBSF; BPFO is exactly "
        f"{b.n_balls} x FTF, so it raises the BPFO (and near-lying BPFI) ratios too: a method that reads one "
        "line at a time will find several.",
        "* A fault-free bearing is not silent: its stiffness varies at BPFO as the balls pass the load "
        "line (varying compliance), a BPFO line that shows where the noise is low.",
        "* The levels are the model's through one fitted housing mode (notebook 13), not a measurement's; "
        "some cases of this model are chaotic (notebook 15): a signal is one run, not an ensemble mean.",
        "* Not in the data: other channels (CWRU also records fan end and base), a tachometer, shaft "
        "unbalance, misalignment or electrical lines, speed changes, more than one defect per case, "
        "non-white noise. A ball defect stays on the ball's contact track (the ball spins about a fixed "
        "axis), which makes it far easier to find than most of CWRU's ball faults (notebook 12).",
        "",
        "## How it was generated",
        "",
        f"* Model: Kulkarni & Sahasrabudhe (2014), Eqs. 10-11, with the outer, inner and rolling-element "
        f"defects of bearingmodel.model.defects; rig `{spec['rig']}` (bearingmodel/tables/rigs.csv); semi-implicit Euler at "
        f"dt = {ds.attrs['dt']:.6g} s; {spec['t_end_s']:g} s simulated per case, the first "
        f"{spec['t_discard_s']:g} s dropped.",
        f"* Sensor: force -M x'' through one driven housing mode ({ds.attrs['resonance_Hz']:g} Hz, damping "
        f"ratio {ds.attrs['damping_ratio']:g}, gain {ds.attrs['gain_per_kg']:g} (m/s^2)/N, fitted on CWRU record "
        "130), resampled to the rate by scipy.signal.resample_poly, white noise seeded by the case.",
        "* Design (studies.dataset.design; uniform unless said):",
    ]
    for k, (lo, hi, unit, why) in RANGES.items():
        lines.append(f"  * `{k}` {lo:.4g} to {hi:.4g} {unit}: {why}")
    lines += [
        f"  * `slip` {SLIP:g} ball spacings for every case; `seed` = design seed x 2^32 + `case`.",
        "",
        "## Reproduce",
        "",
        "```",
        command,
        "```",
        "",
        f"* package: bearingmodel {spec['package_version']}, source SHA-256 `{spec['source_sha256']}`",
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
