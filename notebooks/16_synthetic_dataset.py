# %% [markdown]
# # 16 · A labelled synthetic fault data set: what `make dataset` makes, on a sample of it
#
# Diagnosis methods are trained and tested on labelled signals, and measured ones are scarce: the
# CWRU benchmark has a few dozen records per fault location, each at one of four loads. The model
# can make as many as are wanted, each with its label known exactly. `make dataset` runs the design of
# `studies.dataset` (a few thousand cases by default; `CASES=` for more, `WORKERS=` for a Dask
# cluster) into a store: the sensor's acceleration as Zarr, per-case features and every label as
# Parquet, and a data card with the exact command, the package version and a checksum of the values.
#
# This notebook draws the same design at a smaller size, runs it the same way and looks at it:
#
# 1. the design: which labels, over which ranges, and why;
# 2. the sample run into a store, and its data card;
# 3. one signal per location, with its envelope spectrum and its fault lines marked;
# 4. whether the labels are in the signals: the envelope-line ratios of each location, and what a
#    fixed rule that nobody fitted makes of them.
#
# The labels come from the model: everything the model leaves out (one housing mode, notebook 17's
# distance from the measured levels, the chaotic cases of notebook 15) is in these signals too. A method that works here works on the model; the CWRU benchmark of
# notebook 14 says how far that carries.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=16_synthetic_dataset P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
n_cases = 256  # the sample: the design of make dataset drawn at this size
seed = 0  # the design's seed (make dataset's default)
chunk = 64  # cases per chunk of the store
trace_s = 0.25  # the length of signal drawn per example [s]
env_fmax = 600.0  # the envelope spectra's upper limit [Hz]

# %%
import shutil
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel import diagnosis
from bearingmodel.analysis import features, sweeps
from bearingmodel.plotting import COLORS, mark_harmonics, save_figure, save_table, save_text, use_style
from studies import dataset

use_style()
rig = bm.load_rig(dataset.RIG)

# %% [markdown]
# ## 1. The design
#
# Each case draws its labels independently: a location (a quarter of the cases each, in a shuffled
# order), then uniformly a defect width, a position and a speed, a slip seed of its own (from the
# design's seed and the case's number, so that data sets of other design seeds share no random
# stream), and a noise density log-uniformly around that of CWRU's fault-free record, so that the
# data hold signals buried in noise as well as clear ones. What CWRU's rig does not publish (the
# load, the clearance, the slip, the directions of the load and of the sensor's housing mode) and the
# transfer path each case takes from one of notebook 17's ensemble members, drawn uniformly among
# those its fit set keeps: the physics notebook 17 predicts CWRU's records with, the pit narrower
# than the ball's contact (`pit`, which notebook 17 chose after seeing results) among it. The ranges and their reasons, as the package states them,
# then the members' spread:

# %%
# NBVAL_CHECK_OUTPUT
ranges = pd.DataFrame(
    [(k, lo, hi, unit, why) for k, (lo, hi, unit, why) in dataset.RANGES.items()],
    columns=["drawn", "from", "to", "unit", "why"],
)
print(ranges.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
print(f"\nrig {dataset.RIG}, fs {dataset.FS:g} Hz, pulse shape {dataset.SHAPE!r}")
print(f"{dataset.T_END:g} s simulated per case, the first {dataset.T_DISCARD:g} s dropped")
print(f"CWRU's noise density: {rig.sensor.noise_density:.4g} (m/s^2)/sqrt(Hz)")
ensemble = dataset.members()
spread = ensemble[list(dataset.MEMBER_FIELDS)].quantile([0.05, 0.5, 0.95]).T
spread.columns = ["5 %", "median", "95 %"]
print(f"\nnotebook 17's kept CWRU members: {len(ensemble)}")
print(spread.to_string(float_format=lambda v: f"{v:.4g}"))

# %% [markdown]
# ## 2. The sample, run into a store
#
# `dataset.generate` is `bm.sweep` over the zipped design with one transfer path and sensor axis per
# case (`sensor=`, `sensor_axis=`) and `store=`: the store's template (every label of every case, no
# values) is written first, then each chunk of cases writes its own region of `signals.zarr` and its
# own Parquet part, then a record that it is done. Here it runs in this process into a temporary
# folder; `make dataset` runs the default size on a Dask LocalCluster into
# `build/dataset/synthetic`. The data card (`results/tables/x16_datacard.md`) is the one `make
# dataset` writes, for this sample; its command reproduces the checksum.

# %%
folder = Path(tempfile.mkdtemp(prefix="nb16-"))
store = folder / "sample"
ds = dataset.generate(store, n_cases, seed, chunk=chunk, progress=False)
table = sweeps.read_features(store)
command = f"python -m studies.dataset --out build/dataset/sample --cases {n_cases} --seed {seed} --chunk {chunk}"
card = dataset.data_card(store, command)
save_text(card, "x16_datacard.md")
save_table(table, "x16_features")

# %%
# NBVAL_CHECK_OUTPUT
print(f"{ds.sizes['case']} cases x {ds.sizes['time']} samples; chunks done: {len(sweeps.done_chunks(store))}")
print("cases per location:", table["location"].value_counts().reindex(list(dataset.LOCATIONS)).to_dict())
per_member = table.groupby("member").size()
print(
    f"ensemble members: {per_member.size} of {len(ensemble)}, {per_member.min()}-{per_member.max()} cases each "
    "(labelled `member`: group a train/test split on it to keep a member's cases on one side)"
)
print(command)
print(f"checksum of the values (bearingmodel.analysis.sweeps.checksum): {sweeps.checksum(store)}")

# %% [markdown]
# Read without this package: the store is plain Zarr and Parquet.

# %%
# NBVAL_CHECK_OUTPUT
import xarray as xr  # noqa: E402

plain = xr.open_zarr(store / "signals.zarr", consolidated=False)
parts = pd.read_parquet(store / "features")
print(plain["acceleration"].dims, plain["acceleration"].dtype, plain["acceleration"].attrs["units"])
print(f"{len(parts)} feature rows, {parts.shape[1]} columns")
print("labels:", [c for c in parts.columns if c in ds.coords or c in ("case", "noise_rms")])
print("features:", [c for c in parts.columns if c not in ds.coords and c not in ("case", "noise_rms")])

# %% [markdown]
# ## 3. One signal per location
#
# The first case of each location in the sample, except for the outer race: the first outer-race
# case whose defect lies in the static load zone at its load and clearance (section 4 shows why the
# others can be weaker). For each, the acceleration at the sensor and the envelope spectrum of the
# band where the impacts ring (`features.envelope_band`, 0.6-1.6 times the case's own path's
# resonance). Each location's fault frequency is marked with its harmonics: BPFO for the outer race,
# BPFI for the inner race, twice the ball-spin frequency (and its multiples) for a ball, at the
# case's own speed. The fault-free case's panel marks BPFO. Beside their fault lines, the inner-race
# and ball spectra carry lines at the shaft and cage frequencies, at which their defects pass through
# the load zone (the modulation seen in the traces).

# %%
# each location's line: (DefectFrequencies field, label, the harmonics marked, the feature's name)
line_of = {
    "none": ("bpfo", "BPFO", (1, 2, 3), "bpfo"),
    "outer": ("bpfo", "BPFO", (1, 2, 3), "bpfo"),
    "inner": ("bpfi", "BPFI", (1, 2, 3), "bpfi"),
    "ball": ("bsf", "BSF", (2, 4, 6), "2bsf"),
}


def from_load_deg(position):
    """The angle of a leading edge from the load direction, wrapped to (-180, 180] deg."""
    return np.degrees(np.angle(np.exp(1j * np.asarray(position, float))))


def zone_deg(load, clearance):
    """The static load zone's half-angle [deg] at ``load`` [N] and ``clearance`` [m] (Eq. 4,
    bearingmodel.static_equilibrium; 180 deg where a preload loads every ball)."""
    return np.degrees(bm.static_equilibrium(rig.bearing, float(load), clearance=float(clearance)).zone_half_angle)


table["from_load_deg"] = from_load_deg(table["position"])
table["zone_deg"] = [zone_deg(w, c) for w, c in zip(table["load"], table["clearance"])]
table["in_zone"] = np.abs(table["from_load_deg"]) < table["zone_deg"]
fs = float(ds.attrs["sample_rate_Hz"])


def band_of(case):
    """The envelope band of one case: 0.6-1.6 x its own path's resonance (features.envelope_band), as
    the features were computed."""
    return features.envelope_band(ds.attrs | {"resonance_Hz": float(case["resonance"])})


fig, axes = plt.subplots(len(dataset.LOCATIONS), 2, figsize=(7.2, 7.0), gridspec_kw={"width_ratios": [1.0, 1.3]})
picked = []
for row, loc in zip(axes, dataset.LOCATIONS):
    rows = table["location"] == loc
    if loc == "outer":
        rows &= table["in_zone"]
    i = int(table.loc[rows, "case"].iloc[0])
    case = ds.isel(case=i)
    x = case["acceleration"].values.astype(float)
    t = case["time"].values - case["time"].values[0]
    keep = t <= trace_s
    color = COLORS["healthy"] if loc == "none" else COLORS["defect"]
    row[0].plot(t[keep] * 1e3, x[keep], color=color, lw=0.5)
    row[0].set_ylabel("accel. [m/s²]")
    band = band_of(case)
    env = bm.envelope_spectrum(x, fs, band=band)
    sel = env.freq <= env_fmax
    row[1].plot(env.freq[sel], env.amplitude[sel], color=color, lw=0.7)
    name, label, orders, feature = line_of[loc]
    f0 = getattr(bm.defect_frequencies(rig.bearing, float(case["speed"])), name)
    # the first marked line named in full, the others by their multiple only (the lines lie close at low speed)
    mark_harmonics(row[1], f0, label=label, color=COLORS["reference"], fmax=env_fmax, orders=orders[:1])
    mark_harmonics(row[1], f0 * orders[0], label="", color=COLORS["reference"], fmax=env_fmax, orders=(2, 3))
    row[1].set_xlim(0, env_fmax)
    row[1].set_ylabel("envelope [m/s²]")
    width = float(case["defect_width"].values[0])
    where = f" at {from_load_deg(float(case['position'])):.0f}° from the load" if loc == "outer" else ""
    what = "no defect" if loc == "none" else f"{loc}, {width * 1e3:.2f} mm{where}"
    row[0].set_title(
        f"{what}; {float(case['load']):.0f} N, {float(case['speed']) * 30 / np.pi:.0f} rpm, "
        f"noise {float(case['noise_density']):.2g} (m/s²)/√Hz",
        loc="left",
        fontsize=8,
    )
    picked.append(
        {
            "location": loc,
            "case": i,
            "rms_m_s2": float(table.loc[i, "rms_m_s2"]),
            "kurtosis": float(table.loc[i, "kurtosis"]),
            "line": feature,
            "env_ratio": float(table.loc[i, f"env_ratio_{feature}"]),
            "band_hz": f"{band[0]:.0f}-{band[1]:.0f}",
        }
    )
axes[-1, 0].set_xlabel("time from the first kept sample [ms]")
axes[-1, 1].set_xlabel("frequency [Hz]")
fig.suptitle(f"Model signals at the CWRU sensor, {fs / 1e3:g} kHz: one case per fault location", fontsize=10)
fig.tight_layout()
save_figure(fig, "x16_examples")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(pd.DataFrame(picked).to_string(index=False, float_format=lambda v: f"{v:.3g}"))

# %% [markdown]
# ## 4. Are the labels in the signals?
#
# For each location, the envelope spectrum's line at each of the three fault frequencies over its
# median level (`env_ratio_*`, about one where there is no line), as boxes: the quartiles, the median
# (the line across), whiskers to the last point within one and a half box heights, the points beyond.
# A race defect raises its own ratio and leaves the others near one. A ball defect raises all three:
# its envelope is a comb of lines at the cage frequency around twice the ball-spin frequency, and
# BPFO is exactly the number of balls times the cage frequency, so it falls on a tooth of that
# comb (BPFI lies within the search window of another). The dashed line is the threshold the diagnosis
# methods of notebook 14 grade a line by (`diagnosis.THRESHOLD`, set for the CWRU benchmark, not for
# these data; printed below the figure).

# %%
ratios = [("bpfo", "BPFO"), ("bpfi", "BPFI"), ("2bsf", "2×BSF")]
fig, axes = plt.subplots(1, len(dataset.LOCATIONS), figsize=(7.2, 2.9), sharey=True)
for ax, loc in zip(axes, dataset.LOCATIONS):
    sub = table[table["location"] == loc]
    ax.boxplot(
        [sub[f"env_ratio_{k}"] for k, _ in ratios],
        tick_labels=[lab for _, lab in ratios],
        widths=0.6,
        flierprops={"markersize": 2},
    )
    ax.axhline(diagnosis.THRESHOLD, color=COLORS["reference"], lw=0.8, ls="--")
    ax.set_yscale("log")
    ax.set_title("no defect" if loc == "none" else f"{loc} defect", fontsize=9)
    ax.tick_params(axis="x", labelsize=7)
axes[0].set_ylabel("envelope line / median level")
axes[-1].annotate(
    "threshold",
    (1.0, diagnosis.THRESHOLD),
    xycoords=("axes fraction", "data"),
    xytext=(2, 2),
    textcoords="offset points",
    fontsize=7,
    ha="right",
    va="bottom",
)
fig.suptitle(f"Envelope-line ratios of the sample's {len(table)} cases, by fault location", fontsize=10)
fig.tight_layout()
save_figure(fig, "x16_ratios")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(f"threshold (diagnosis.THRESHOLD): {diagnosis.THRESHOLD:g}")
print(
    f"BPFO / FTF = {bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo / bm.defect_frequencies(rig.bearing, rig.shaft_speed).ftf:.6f}"
)

# %% [markdown]
# A rule with nothing fitted: a case is called by its largest ratio if that ratio reaches the
# threshold, else "none". Its confusion table (rows: the label, columns: the call) says how much of
# the label a plain envelope reading recovers; a method worth its name should beat it.

# %%
names = {"bpfo": "outer", "bpfi": "inner", "2bsf": "ball"}
r = table[[f"env_ratio_{k}" for k in names]].to_numpy()
call = np.where(r.max(axis=1) >= diagnosis.THRESHOLD, np.array(list(names.values()))[r.argmax(axis=1)], "none")
confusion = pd.crosstab(
    pd.Categorical(table["location"], dataset.LOCATIONS),
    pd.Categorical(call, dataset.LOCATIONS),
    rownames=["label"],
    colnames=["call"],
    dropna=False,
)
save_table(confusion.reset_index(), "x16_rule_confusion")

# %%
# NBVAL_CHECK_OUTPUT
print(confusion.to_string())
print(f"\ncalled right: {np.mean(call == table['location'].to_numpy()):.1%} of {len(table)} cases")
for loc in dataset.LOCATIONS:
    sub = table["location"] == loc
    print(f"  {loc:6s}: {np.mean(call[sub] == loc):.0%}")

# %% [markdown]
# Two of the misses are physics, not noise. An outer-race defect is fixed in space: outside the
# static load zone the balls pass it less loaded, held only by the rotor's motion, and strike less
# (the paper's Fig. 11, notebook 05), so its hits depend on where the design put it and on its
# member's load and clearance. Below, each outer-race case's BPFO ratio against the angle of its
# leading edge from the load direction, coloured by the half-angle of the static load zone at its
# member's load and clearance (Eq. 4; 180 deg where a preload loads every ball), the cases whose
# edge lies outside their zone as crosses. And a fault-free bearing is not silent: as the balls pass
# the load line its stiffness varies at BPFO (the varying compliance of the healthy spectra of
# notebooks 04 and 09), which the rule reads as an outer-race line where the noise is low. Both,
# counted:

# %%
outer = table[table["location"] == "outer"]
fig, ax = plt.subplots(figsize=(7.2, 3.0))
inner_pts, outer_pts = outer[outer["in_zone"]], outer[~outer["in_zone"]]
points = ax.scatter(
    inner_pts["from_load_deg"],
    inner_pts["env_ratio_bpfo"],
    c=inner_pts["zone_deg"],
    cmap="viridis",
    vmin=0.0,
    vmax=180.0,
    s=14,
    zorder=3,
    label="leading edge inside its load zone",
)
ax.scatter(
    outer_pts["from_load_deg"],
    outer_pts["env_ratio_bpfo"],
    marker="x",
    color="0.45",
    s=14,
    lw=0.8,
    zorder=3,
    label="outside it",
)
ax.axhline(diagnosis.THRESHOLD, color=COLORS["reference"], lw=0.8, ls="--")
ax.set_yscale("log")
ax.set_xlim(-180, 180)
ax.set_xticks(range(-180, 181, 45))
ax.set_xlabel("leading edge from the load direction [deg]")
ax.set_ylabel("BPFO envelope line / median")
fig.colorbar(points, ax=ax, label="load zone half-angle [deg]", pad=0.01)
ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.28), ncol=2, fontsize=7, frameon=False)
ax.set_title(
    f"Outer-race cases of the sample: the BPFO line against the defect's place ({len(outer)} cases)", fontsize=9
)
fig.tight_layout()
save_figure(fig, "x16_outer_position")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
hit = outer["env_ratio_bpfo"] >= diagnosis.THRESHOLD
inside = outer["in_zone"]
zone = outer["zone_deg"]
print(
    f"static load zone half-angle of the outer-race cases: {zone.min():.1f} to {zone.max():.1f} deg, "
    f"median {zone.median():.1f} deg; 180 deg (every ball loaded) on {np.mean(zone >= 179.999):.0%} of them"
)
print(
    f"outer race, leading edge inside the zone at its load: {hit[inside].mean():.0%} over the threshold of {inside.sum()}"
)
print(
    f"outer race, leading edge outside it:                  {hit[~inside].mean():.0%} over the threshold of {(~inside).sum()}"
)
none = table[table["location"] == "none"]
quiet = none["noise_density"] < np.median(none["noise_density"])
for name, sub in (("below", none[quiet]), ("above", none[~quiet])):
    print(
        f"no defect, noise {name} the median: BPFO ratio median {sub['env_ratio_bpfo'].median():.2f}, "
        f"{(sub['env_ratio_bpfo'] >= diagnosis.THRESHOLD).mean():.0%} over the threshold of {len(sub)}"
    )

# %%
shutil.rmtree(folder)

# %% [markdown]
# ## Summary
#
# * `make dataset` writes the design's cases (a few thousand by default) as Zarr signals and Parquet
#   features with every label, and a data card with its command and the checksum of its values; this
#   notebook's sample is the same design at a smaller size, and its card (`results/tables/x16_datacard.md`)
#   reproduces with the command it prints.
# * The store is resumable and refuses another grid (`bearingmodel.analysis.sweeps`, tested in
#   `tests/test_scale.py`); `make bench` prints its throughput and memory in process and on a cluster.
# * Every case runs the physics notebook 17 predicts CWRU with: one of its kept ensemble members
#   (load, clearance, slip, the load's and the sensor's directions, the transfer path fitted on record
#   130) and the pit narrower than the ball's contact. The data card's "Fitted on measured records" says
#   which record fitted what and how far notebook 17's predictions of CWRU's other records are from
#   the measured levels: the signals' levels carry those factors.
# * The confusion table above is what a fixed envelope rule makes of the labels; the printed rates
#   are the model's, not a measurement's.
#
# ## References
#
# * Kulkarni, P. G. & Sahasrabudhe, A. D. (2014). A dynamic model of ball bearing for simulating
#   localized defects on outer race using cubic hermite spline. *J. Mech. Sci. Technol.* 28(9), 3433-3442.
# * Randall, R. B. & Antoni, J. (2011). Rolling element bearing diagnostics: a tutorial. *MSSP* 25, 485-520.
# * Smith, W. A. & Randall, R. B. (2015). Rolling element bearing diagnostics using the Case Western
#   Reserve University data: a benchmark study. *MSSP* 64-65, 100-131.
# * CWRU Bearing Data Center, 12 kHz drive-end records (`bearingmodel/tables/records.csv`; docs/data.md).
