# %% [markdown]
# # 14 · Diagnosis that closes the loop: the CWRU benchmark rerun, and the model's signals through the same pipeline
#
# A defect model is used to understand diagnosis and to test it. Smith & Randall (2015) ran three
# methods on every CWRU record and graded each one by eye: Y (diagnosable), P (partly), N (not).
# Their table is the field's reference. This notebook reruns that benchmark with a grading rule
# written down (`bearingmodel.diagnosis`) on every 12 kHz drive-end record in the data registry,
# sets the grades beside theirs record by record, adds a fourth method that reads the signal's
# cyclostationarity (the spectral coherence, which the field has turned to since), and then sends
# the model's own signals (notebook 13's chain: slip, housing resonance, noise) through the same
# pipeline, to see at what signal-to-noise ratio each method stops finding each fault.
#
# 1. the grading rule and its threshold, set on noise;
# 2. the fast kurtogram (Antoni 2007) of a few records;
# 3. the benchmark: every record through the four methods;
# 4. the grades beside Smith & Randall's, and every disagreement; (4b) the pre-whitenings beside
#    openConMo's; (4c) method 4, the spectral coherence, and what its choices change;
# 5. the model's signals: detection against the signal-to-noise ratio.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=14_diagnosis_benchmark P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
band_hz = (2000.0, 5500.0)  # method 1's fixed band at CWRU (the records' label check's, docs/data.md; notebooks 09-13)
speed_search = 0.05  # the shaft rate is estimated within +-5 % of the file's label
kurtogram_records = ["cwru_130", "cwru_105", "cwru_222"]  # one per location, each graded Y by some method
noise_records = 20  # Gaussian-noise records through the rule (section 1)
coherence_record = "cwru_3006"  # method 4's spectral coherence shown for this ball record (section 4c)
method4_windows = [128, 256, 512]  # method 4's STFT windows tried [samples at 12 kHz] (section 4c)
method4_levels = [3, 4, 5]  # the deepest levels of its tree of carrier bands tried
method4_prewhitenings = [
    "cepstral",
    "linear prediction",
    None,
]  # its pre-whitenings tried (the first with every window)
# openConMo's DRS in method 3's place (section 4b) on these records; None: every 12 kHz drive-end record
drs_records = None
loop_cases = {  # the model's faults sent through the pipeline: location, width [mm], position [deg]
    "outer 0.18 mm at 0 deg": ("outer", 0.1778, 0.0),
    "outer 0.18 mm at 90 deg": ("outer", 0.1778, 90.0),
    "outer 0.53 mm at 0 deg": ("outer", 0.5334, 0.0),
    "inner 0.18 mm": ("inner", 0.1778, 0.0),
    "inner 0.53 mm": ("inner", 0.5334, 0.0),
    "ball 0.18 mm": ("ball", 0.1778, 0.0),
    "ball 0.53 mm": ("ball", 0.5334, 0.0),
}
snr_db = [-30.0, -25.0, -20.0, -15.0, -10.0, -5.0, 0.0, 5.0]  # RMS of the fault signal over the noise's
noise_seeds = [0, 1, 2]  # noise draws per case and SNR
loop_slip = 0.01  # slip of the model's signals (notebook 13)
loop_t_end = 3.0  # simulated time [s] (the first second dropped: 2 s of signal, 60 shaft turns)

# %%
import math
import warnings

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Patch, Rectangle

import bearingmodel as bm
from bearingmodel import diagnosis as dg
from bearingmodel import measurement as bs
from bearingmodel.io import records as bmdata
from bearingmodel.plotting import save_figure, save_table, save_text, use_style
from studies import comparison as cmp

use_style()
reg = bmdata.registry()
sr = cmp.smith_randall_grades()
FS = 12000.0
records = [n for n, e in reg.items() if e["dataset"] == "CWRU"]


def load_12k(name):
    """The drive-end signal at 12 kHz (97.mat is sampled at 48 kHz, not 12: resampled; docs/data.md, CWRU quirks)."""
    rec = bmdata.load_record(name)
    return rec, cmp.at_rate(rec, FS)[0]


# %% [markdown]
# ## 1. The grading rule, and its threshold set on noise
#
# The rule is in the docstring of `bearingmodel.diagnosis` and is applied to each method's envelope
# spectrum. For every location the fundamental (BPFO, BPFI, 2 × BSF) is looked for within the slip
# tolerance of its kinematic frequency, the shaft's harmonics left out of its window. If it stands
# out, its 2nd and 3rd harmonics and its sidebands (f_s for the inner race, FTF for a ball) are
# looked for where that line puts them; without it the location has no feature from its
# harmonics. Where a ball's fundamental is not read, its cage line FTF is, in its own slip window:
# the cage carries the damaged ball in and out of the load zone once a turn. A *feature* is any of
# these standing `threshold` times above its local floor. **Y** needs the fundamental and at least
# one more feature, **P** the fundamental alone or a ball's cage line without it, **N** none. A
# line is explained once: the best location's family of lines is taken out before the next is
# graded, and a location read by its own fault line ranks before a ball read by its cage line.
# The threshold comes from the envelope spectrum of Gaussian noise, whose bins follow a Rayleigh
# distribution, P(A > t · median) = 2^(−t²). Below are the rate per bin this predicts and the one
# measured, and how often the whole rule finds a fault in pure noise, per method.
#
# **What the rule was tuned on.** The threshold is set on noise alone, with no record graded. The
# rest of the rule was shaped on runs on these records, with the benchmark's agreement in view;
# each of its parts answers a failure of a simpler rule, for a reason that does not depend on
# Smith & Randall's grades:
# * harmonics and sidebands are locked to the fundamental: looked for each in its own slip window,
#   they take CWRU's 11th and 16th shaft harmonics for BPFI's 2nd and 3rd on the normal record;
# * a line is explained once: otherwise an FTF-modulated outer race reads as a ball fault;
# * the floor is local: a narrow method-3 band has a sloping floor;
# * a location is opened only by its fundamental: harmonics looked for without one (in windows h
#   times as wide) pick up unrelated lines on the records, 3 × 2 × BSF in most ball records;
# * the cage line was added after looking at the 0.014 in ball records (185-188), most of which show
#   a clear line at FTF where the one at 2 × BSF stays near the threshold. Its physical reason (the
#   load zone's modulation of a ball's strikes, Randall & Antoni 2011, Fig. 1) and Smith & Randall's
#   "partly" for these records hold apart from our counts, but its effect on the ball counts below
#   is in-sample. The line is not specific to a ball: outer- and inner-race records show it too,
#   which is why it only grades P, only where no fault line is read, and ranks last. Its false rate
#   on noise is printed below; its floor is the median of few bins, so it can be higher than a
#   fundamental's.
#
# The agreement printed below is therefore that of a rule its authors saw perform; read it as such.

# %%
t = dg.THRESHOLD
rng = np.random.default_rng(0)
over = []
for _ in range(40):
    env = bm.envelope_spectrum(rng.standard_normal(120000), FS, band=band_hz)
    a = env.amplitude[(env.freq > 5) & (env.freq < 430)]
    over.append(np.mean(a > t * np.median(a)))
b6205 = bm.load_bearing("SKF6205")
f_noise = bm.defect_frequencies(b6205, 2 * math.pi * 29.95)
cage_in_noise = {}  # the cage line read in method 1's envelope of pure noise: (hits, records)
for seconds, count in ((10, 200), (2, 1000)):
    hits = 0
    for _ in range(count):
        g = dg.grade(bm.envelope_spectrum(rng.standard_normal(int(seconds * FS)), FS, band=band_hz), f_noise)
        hits += "FTF" in g["grades"]["ball"].features
    cage_in_noise[seconds] = (hits, count)
false_alarms = {m: 0 for m in dg.METHODS}
for k in range(noise_records):
    z = np.random.default_rng(1000 + k).standard_normal(120000)
    for m in dg.METHODS:
        false_alarms[m] += dg.diagnose(z, FS, b6205, 2 * math.pi * 29.95, method=m, band=band_hz).found is not None

# %%
# NBVAL_CHECK_OUTPUT
print(f"threshold {t:g}: per bin 2^-t^2 = {2 ** -(t * t):.2g}, measured on 40 noise records {np.mean(over):.2g}")
print(
    f"a fault found in pure noise ({noise_records} records of 10 s): "
    + ", ".join(f"method {m} {n}/{noise_records}" for m, n in false_alarms.items())
)
print(
    "the cage line read in method 1's envelope of pure noise: "
    + ", ".join(f"{h}/{c} records of {s} s" for s, (h, c) in cage_in_noise.items())
)

# %% [markdown]
# ## 2. The fast kurtogram of a few records
#
# Method 3 removes what linear prediction can predict from the signal (the shaft's and the
# machine's discrete lines) and then demodulates the band of the residual that has the largest
# spectral kurtosis. Below are the kurtograms of those residuals, one record per fault location. The
# white box is the band method 3 chose: the most impulsive band that is wide enough to hold the
# fault's third harmonic (`diagnosis.MIN_BAND_ORDERS` times the highest fault frequency). That
# floor on the bandwidth is this repository's, not Smith & Randall's; the narrower levels it rules
# out are dimmed.

# %%
fig, axes = plt.subplots(1, len(kurtogram_records), figsize=(12.0, 3.6), sharey=True)
reports = {}  # method 3's report of each record holds its kurtogram and the narrowest band it may choose
for n in kurtogram_records:
    rec, x = load_12k(n)
    reports[n] = rec, dg.diagnose(x, FS, bm.load_bearing(rec.meta["bearing"]), 2 * math.pi * rec.shaft_hz, method=3)
# one colour scale for the three, set by the bands method 3 may choose
vmax = max(
    float(sk.max())
    for _, r in reports.values()
    for nb, sk in zip(r.kurtogram["map"].bands, r.kurtogram["map"].sk)
    if FS / 2 / nb >= r.kurtogram["min_bandwidth_hz"]
)
for ax, n in zip(axes, kurtogram_records):
    rec, report = reports[n]
    kg = report.kurtogram["map"]
    for i, (nb, sk) in enumerate(zip(kg.bands, kg.sk)):
        edges = np.linspace(0.0, FS / 2, nb + 1)
        m = ax.pcolormesh(
            edges, [i, i + 1], sk[None, :], cmap="viridis", vmin=0.0, vmax=vmax, shading="flat"
        )  # above vmax: yellow
        if FS / 2 / nb < report.kurtogram["min_bandwidth_hz"]:  # too narrow for method 3: dimmed
            ax.add_patch(Rectangle((0, i), FS / 2, 1, color="w", alpha=0.55, lw=0))
    lo, hi = report.band_hz
    level_i = kg.levels.index(report.kurtogram["level"])
    ax.add_patch(Rectangle((lo, level_i), hi - lo, 1, fill=False, ec="w", lw=1.5))
    ax.set_title(
        f"{n.split('_')[1]}.mat, {rec.meta['fault']} (method 3 band {lo:.0f}-{hi:.0f} Hz, SK {report.kurtogram['kurtosis']:.2f})",
        fontsize=8,
    )
    ax.set_xlabel("frequency [Hz]")
    fig.colorbar(m, ax=ax, label="spectral kurtosis [-]", pad=0.02)
axes[0].set_yticks(
    np.arange(len(kg.levels)) + 0.5, [f"{lv:g} ({nb})" for lv, nb in zip(kg.levels, kg.bands)], fontsize=7
)
axes[0].set_ylabel("level (bands) [-]")
axes[0].invert_yaxis()
fig.suptitle(
    "Fast kurtograms of the linear-prediction residual, CWRU drive end at 12 kHz (one colour scale, set by the bands "
    "method 3 may choose; SK < 0 as 0; dimmed: too narrow for it)",
    fontsize=9,
)
fig.tight_layout()
save_figure(fig, "x14_kurtograms")
plt.show()

# %% [markdown]
# **The kurtogram beside the field's own code.** The kurtogram here is Antoni's filter bank, written
# from his paper (`bearingmodel.signal.kurtogram`); openConMo ports Antoni's own code (`openconmo`,
# a test-only dependency). Below, both on the raw signal of every 12 kHz drive-end record (not the
# residual): the best band of each, and whether it is the same, a neighbour in the tree
# (overlapping, at most two levels apart) or neither. `tests/test_kurtogram_reference.py` checks
# this table's verdicts and shows what the records marked "neither" differ by.

# %%
reference = cmp.kurtogram_beside_openconmo([n for n in records if reg[n]["fs_hz"] == "12000"], FS)
save_table(reference, "x14_kurtogram_reference")

# %%
# NBVAL_CHECK_OUTPUT
counts = reference["verdict"].value_counts()
print(
    f"best band beside openConMo's on {len(reference)} records: same {counts.get('same', 0)}, "
    f"neighbour {counts.get('neighbour', 0)}, neither {counts.get('neither', 0)} "
    f"({', '.join(reference.loc[reference['verdict'] == 'neither', 'record'])})"
)
near_nyquist = reference[reference["ours_lo_hz"] >= 0.95 * FS / 2]  # within 5 % of the Nyquist frequency
print(
    f"our best band within 5 % of fs/2 on {len(near_nyquist)} records ({', '.join(near_nyquist['record'])}); "
    f"openConMo's on {int((reference['openconmo_lo_hz'] >= 0.95 * FS / 2).sum())}"
)

# %% [markdown]
# ## 3. The benchmark: every 12 kHz drive-end record, four methods
#
# Each record is diagnosed at a shaft rate estimated from its own shaft harmonics, searched within
# `speed_search` of the file's label (`diagnosis.estimate_shaft_speed`). Some labels are off, 158.mat
# most of all: its header says 1773 rpm, but its shaft harmonics fit 29.95 Hz, 1797 rpm, as
# printed below (docs/data.md, CWRU quirks). The table `x14_benchmark.csv` has one row per record
# and method: the grade of the record's own fault location, the location the rule finds, the grade
# of every location, and Smith & Randall's grade for that method as transcribed (none for method 4,
# which they did not run).


# %%
def letters(g):
    """The letters of a transcribed grade ('Y1/Y2' -> {'Y'}); empty if none is given."""
    return {p[0] for p in str(g).split("/") if p and p != "nan"}


rows = []
for n in records:
    e = reg[n]
    rec, x = load_12k(n)
    bearing = bm.load_bearing(e["bearing"])
    est = cmp.shaft_rate(x, FS, rec, speed_search)
    true = cmp.FAULT_LOCATION.get(e["fault"])  # None: the normal record
    for m in dg.METHODS:
        r = dg.diagnose(x, FS, bearing, 2 * math.pi * est, method=m, band=band_hz)
        theirs = sr.loc[n, f"method_{m}"] if n in sr.index and f"method_{m}" in sr else ""
        theirs = "" if pd.isna(theirs) else str(theirs)
        ours = r.grade_of(true) if true else ""
        rows.append(
            {
                "record": n,
                "fault": e["fault"],
                "size_in": e["fault_diameter_in"],
                "position": e["fault_position"],
                "load_hp": e["load"],
                "bearing": e["bearing"],
                "method": m,
                "grade": ours,
                "found_location": r.found or "none",
                "smith_randall_grade": theirs,
                "agree": (ours in letters(theirs)) if (theirs and ours) else None,
                "found_true_location": (r.found == true) if true else (r.found is None),
                "shaft_hz_label": rec.shaft_hz,
                "shaft_hz_estimated": est,
                "band_lo_hz": r.band_hz[0],
                "band_hi_hz": r.band_hz[1],
                "fundamental_to_median": r.grades[true].fundamental_ratio if true else math.nan,
                "features": "; ".join(f"{k} {v:.1f}" for k, v in r.grades[true].features.items()) if true else "",
                **{f"grade_{loc}": g.grade for loc, g in r.grades.items()},
            }
        )
bench = pd.DataFrame(rows)
save_table(bench, "x14_benchmark")

# %%
# NBVAL_CHECK_OUTPUT
speeds = bench[bench.method == 1].assign(off_pct=lambda d: 100 * (d.shaft_hz_estimated / d.shaft_hz_label - 1))
worst = speeds.loc[speeds.off_pct.abs().idxmax()]
print(
    f"{len(records)} records x {len(dg.METHODS)} methods; estimated shaft rate vs label: median "
    f"{speeds.off_pct.abs().median():.2f} %, largest {worst.off_pct:+.2f} % ({worst.record}: label "
    f"{worst.shaft_hz_label:.2f} Hz, harmonics {worst.shaft_hz_estimated:.2f} Hz)"
)
r158 = speeds.set_index("record").loc["cwru_158"]
print(f"cwru_158: label {r158.shaft_hz_label * 60:.0f} rpm, harmonics {r158.shaft_hz_estimated * 60:.0f} rpm")
normal = bench[bench.fault == "none"]
print(
    "normal record 97, location found per method: "
    + ", ".join(f"{r.method}: {r.found_location}" for r in normal.itertuples())
)

# %% [markdown]
# ## 4. The grades beside Smith & Randall's
#
# Agreement counts the records where Smith & Randall give a grade for that method (methods 1-3). A grade agrees
# when its letter is the same; their clarity digits 1/2 are not compared. Where two sources
# transcribe different grades (for example 156: Y1/Y2), either letter counts. The figure shows
# every record: our grade, with theirs after the slash, on blue where the two agree, on hatched
# orange where they do not, on grey where they give no grade for that method (colours that
# colour-blind readers tell apart, and the hatching besides).

# %%
graded = bench[bench.agree.notna()].copy()
graded["agree"] = graded.agree.astype(bool)
agreement = (
    graded.groupby(["fault", "method"])
    .agg(records=("agree", "size"), agree=("agree", "sum"))
    .assign(percent=lambda d: 100 * d.agree / d.records)
    .reset_index()
)
per_method = graded.groupby("method").agg(records=("agree", "size"), agree=("agree", "sum")).reset_index()
per_method["percent"] = 100 * per_method.agree / per_method.records
save_table(agreement, "x14_agreement")
# the README's copy (make readme splices it in; a test keeps the two in step): the methods they graded
theirs_methods = [m for m in dg.METHODS if f"method_{m}" in sr]
md = ["| fault | " + " | ".join(f"method {m}" for m in theirs_methods) + " |", "|---|" + "---|" * len(theirs_methods)]
cell = lambda d: f"{int(d.agree)}/{int(d.records)} ({d.percent:.0f} %)"  # noqa: E731
for fault, g in agreement.groupby("fault", sort=False):
    g = g.set_index("method")
    md.append(f"| {fault} | " + " | ".join(cell(g.loc[m]) if m in g.index else "-" for m in theirs_methods) + " |")
pm = per_method.set_index("method")
md.append("| all graded | " + " | ".join(cell(pm.loc[m]) for m in theirs_methods) + " |")
save_text("\n".join(md) + "\n", "x14_agreement.md")

# %%
# NBVAL_CHECK_OUTPUT
for r in per_method.itertuples():
    print(f"method {r.method} ({dg.METHODS[r.method]}): {r.agree}/{r.records} records agree ({r.percent:.0f} %)")
print(agreement.to_string(index=False, float_format=lambda v: f"{v:.0f}"))
located = (
    bench[bench.fault != "none"]
    .groupby(["fault", "method"])
    .agg(records=("found_true_location", "size"), right=("found_true_location", "sum"))
    .reset_index()
)
print("the location the rule finds is the record's own (per fault type and method):")
print(located.to_string(index=False))
wrong = bench[(bench.fault != "none") & ~bench.found_true_location.astype(bool)]
print(
    "found another location: "
    + ", ".join(f"{r.record.split('_')[1]}/m{r.method}->{r.found_location}" for r in wrong.itertuples())
)
y_outer = bench[(bench.method == 1) & (bench.fault == "outer race") & bench.smith_randall_grade.str.startswith("Y")]
missed = y_outer[y_outer.found_location != "outer"]
print(
    f"outer-race records Smith & Randall grade Y by method 1: {len(y_outer)}; found the outer race: "
    f"{len(y_outer) - len(missed)}" + (f"; missed: {', '.join(missed.record)}" if len(missed) else "")
)

# %% [markdown]
# **The blind protocol** other benchmarks score a method by leaves the grades aside: of the records
# Smith & Randall grade diagnosable (Y, either clarity, in their overall column), the share whose
# true location is the one the method ranks first (`found_location`), and, on the fault-free
# records, how many the method names a location on (false alarms), per method
# (`results/tables/x14_blind.csv`).

# %%
overall = bench.record.map(sr["overall"]).fillna("")
blind_rows = []
for m, g in bench.assign(overall=overall).groupby("method"):
    y = g[g.overall.str.startswith("Y")]
    healthy = g[g.fault == "none"]
    row = {"method": m, "diagnosable_records": len(y), "ranked_first": int(y.found_true_location.sum())}
    row["share_ranked_first"] = row["ranked_first"] / len(y)
    for fault, f in y.groupby("fault", sort=False):
        row[f"ranked_first_{fault.split()[0]}"] = f"{int(f.found_true_location.sum())}/{len(f)}"
    row["fault_free_records"] = len(healthy)
    row["false_alarms"] = int((healthy.found_location != "none").sum())
    blind_rows.append(row)
blind = pd.DataFrame(blind_rows)
save_table(blind, "x14_blind")
# NBVAL_CHECK_OUTPUT
print(blind.to_string(index=False, float_format=lambda v: f"{v:.3f}"))

# %%
order = {"outer race": 0, "inner race": 1, "ball": 2, "none": 3}


def size_label(inches):
    """A fault diameter as CWRU gives it, in inches (a string; empty for the normal record), in mm."""
    return f"{float(inches) * cmp.INCH * 1e3:.2f} mm ({inches} in)" if str(inches).strip() else ""


# colour-blind-safe: blue agree, orange (hatched) disagree, grey no grade of theirs
AGREE, DISAGREE, NO_GRADE = "#9ecae1", "#fdb863", "0.88"
recs = sorted(records, key=lambda n: (order[reg[n]["fault"]], int(n.split("_")[1])))
half = (len(recs) + 1) // 2
fig, axes = plt.subplots(1, 2, figsize=(12.0, 0.22 * half + 1.7))
for ax, part in zip(axes, (recs[:half], recs[half:])):
    for i, n in enumerate(part):
        for m in dg.METHODS:
            r = bench[(bench.record == n) & (bench.method == m)].iloc[0]
            if r.fault == "none":  # the normal record: right if nothing is found
                color = AGREE if r.found_location == "none" else DISAGREE
            else:
                color = NO_GRADE if r.agree is None else (AGREE if r.agree else DISAGREE)
            ax.add_patch(Rectangle((m - 0.5, i - 0.5), 1, 1, fc=color, ec="w"))
            if color == DISAGREE:
                ax.add_patch(Rectangle((m - 0.5, i - 0.5), 1, 1, fill=False, hatch="////", ec="#e08214", lw=0))
            text = (r.grade or r.found_location) + (f" / {r.smith_randall_grade}" if r.smith_randall_grade else "")
            if r.fault != "none" and r.found_location != cmp.FAULT_LOCATION[r.fault]:
                text += f"  → {r.found_location}"  # the location the rule found is another
            if m == 3 and not r.smith_randall_grade and n in sr.index and not pd.isna(sr.loc[n, "overall"]):
                text += f"  (all: {sr.loc[n, 'overall']})"
            # the text on a box of the cell's colour, clear of the hatching
            box = dict(boxstyle="square,pad=0.15", fc=color, lw=0) if color == DISAGREE else None
            ax.text(m, i, text, ha="center", va="center", fontsize=7.5, bbox=box)
    ax.set_xlim(0.5, len(dg.METHODS) + 0.5)
    ax.set_ylim(len(part) - 0.5, -0.5)
    ax.set_xticks(
        list(dg.METHODS),
        ["method 1\nenvelope", "method 2\nCPW", "method 3\nLP + SK", "method 4\nCPW + IES"],
        fontsize=7.5,
    )
    ax.set_yticks(
        range(len(part)),
        [
            f"{n.split('_')[1]}  {reg[n]['fault'].replace(' race', '')} {size_label(reg[n]['fault_diameter_in'])} {reg[n]['fault_position']}".strip()
            for n in part
        ],
        fontsize=7.5,
    )
    ax.tick_params(length=0)
    ax.grid(False)
    for s in ax.spines.values():
        s.set_visible(False)
fig.suptitle(
    "Grade of the record's own fault: ours / Smith & Randall 2015 (as transcribed);\n"
    "→ the location the rule found where it is another; (all:) their grade over all methods; the normal record: the location found",
    fontsize=9,
)
fig.legend(
    handles=[
        Patch(fc=AGREE, label="the two agree (normal record: nothing found)"),
        Patch(fc=DISAGREE, hatch="////", ec="#e08214", lw=0, label="they disagree"),
        Patch(fc=NO_GRADE, label="no grade of theirs for that method (none for method 4)"),
    ],
    loc="lower center",
    ncol=3,
    fontsize=8,
    frameon=False,
)
fig.tight_layout(rect=(0, 0.03, 1, 1))
save_figure(fig, "x14_grades")
plt.show()

# %% [markdown]
# **Every disagreement**, with the features the rule found. Each feature is printed with its
# line-to-median ratio. Smith & Randall's grade is listed for comparison.

# %%
# NBVAL_CHECK_OUTPUT
for r in graded[~graded.agree].itertuples():
    print(
        f"{r.record:9s} {r.fault:10s} {r.size_in:5s} {r.position:5s} method {r.method}: ours {r.grade}, theirs "
        f"{r.smith_randall_grade:5s} | fundamental/median {r.fundamental_to_median:5.1f} | features: {r.features or '-'}"
    )

# %% [markdown]
# Read from the list above, the disagreements fall into five groups:
#
# * **Y where they say P or N**: the 0.014 in outer-race records 197-199 with method 1, and 198 and
#   199 with method 3. The fundamental passes the threshold and its harmonics stand well above
#   their floors, so the rule grades Y. Smith & Randall, grading by eye, asked for the classic
#   picture of harmonics that stand clearly above everything else. These records are the
#   benchmark's well-known hard group (Smith & Randall, Tables 5 and B2; docs/data.md, CWRU quirks).
# * **171 by method 1**: every feature stands far above the threshold, yet the transcription says
#   P1. This is the one disagreement the rule cannot account for. The transcribed grade should be
#   checked against the paper's Table B2.
# * **Ball records graded P by their cage line where they say N** (the 0.007 in records and some
#   0.014 in ones; 121 by method 3, where they say Y): the line at FTF stands out, the one at 2 × BSF
#   does not. On the 0.007 in records the outer race's own lines rank first, so the location found
#   is still the outer race. The cage line thus costs agreement where Smith & Randall grade a ball
#   record N and gains it where they grade it P (the 0.014 in records); it names the ball more often
#   either way (the location table below).
# * **A ball record (0.014 in) graded N where they say P**: neither 2 × BSF nor the cage line
#   passes the threshold (the fundamental stands just below it, which a threshold set on noise
#   keeps).
# * **Ball records (0.021 in) that we grade P where they say Y**: the fundamental alone passes. Their
#   Y for these records rests on sideband families that the rule's single pair does not find. A
#   rule that reads sideband families as a whole could be more sensitive, and it would have to be
#   set on noise too.
#
# The location table above is the sterner test. For inner- and outer-race records the location
# found is nearly always the record's own. For ball records it is so on about half (the count is
# in the table): the 0.014 in and 0.028 in records read as ball, mostly by the cage line on the
# 0.014 in ones (in-sample: the cage line was added after looking at them, section 1), while
# 118-121 show outer-race lines or nothing and 223-225 mostly inner-race lines. This is the
# known difficulty of ball faults (Smith & Randall; docs/data.md), and the agreement on grades alone would
# hide it. The NTN records 3001-3008 are read with the 6205's frequencies (their geometry is not
# published) and have no per-method grade of Smith & Randall's; their overall grade is shown in the
# figure.
#
# ## 4b. The pre-whitening beside openConMo's
#
# Methods 2 and 3 whiten the signal before the envelope: method 2 by cepstrum prewhitening, method 3
# by the residual of a linear predictor, where Smith & Randall's method 3 uses the discrete/random
# separation (DRS). openConMo (`openconmo` 0.0.6, whose examples include Smith & Randall's
# benchmark) implements both. Below, each of openConMo's pre-whitenings is put where ours stands and
# everything after it is ours (the kurtogram, the envelope, the rule:
# `comparison.benchmark_beside_openconmo`), on the same samples, so that a difference is the
# pre-whitening's. Both on every 12 kHz drive-end record (DRS costs over a second per record in
# openConMo's code, `make bench` (h); `drs_records` can name fewer). First, what each leaves of a
# stationary sine in white noise
# (`comparison.drs_on_a_sine`): a separator that works leaves the noise.

# %%
twelve_k = [n for n in records if reg[n]["fs_hz"] == "12000"]
beside = cmp.benchmark_beside_openconmo(
    twelve_k, FS, speed_search=speed_search, drs_names=twelve_k if drs_records is None else drs_records
)
save_table(beside, "x14_openconmo_benchmark")
sine = cmp.drs_on_a_sine(FS)

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"a sine in white noise (RMS {sine['input_rms']:.3g}, the noise's {sine['noise_rms']:g}): what is left by our "
    f"linear predictor {sine['lp_residual_rms']:.3g}, by openConMo's DRS {sine['drs_residual_rms']:.3g}"
)
m2, m3 = beside[beside.method == 2], beside[beside.method == 3]
n_samples = np.array([int(reg[r]["samples"]) for r in m2.record])
bins = m2.prewhitened_difference.to_numpy() * np.sqrt(n_samples - 1)  # in units of one zero-frequency bin
print(
    f"method 2, cepstrum prewhitening, {len(m2)} records: the two whitened signals (each scaled to unit RMS) differ by "
    f"{', '.join(f'{v:.3g}' for v in sorted(set(np.round(bins, 3))))} zero-frequency bins (counts "
    f"{', '.join(str(int((np.round(bins) == k).sum())) for k in (0, 1, 2))} for 0, 1, 2); the same location found on "
    f"{int(m2.same_found.sum())}, the same grade of the record's own location on {int((m2.ours_grade == m2.openconmo_grade).sum())}"
)
ntn = m3.record.str.startswith("cwru_300")
own = m3.fault.map(cmp.FAULT_LOCATION)
print(
    f"method 3, openConMo's DRS in the linear predictor's place, {len(m3)} records ({int(ntn.sum())} of them NTN, read "
    f"with the 6205's frequencies): the same location found on {int(m3.same_found.sum())}, the same grade of the "
    f"record's own location on {int((m3.ours_grade == m3.openconmo_grade).sum())}; the record's own location found: "
    f"ours {int((m3.ours_found == own).sum())}, with openConMo's DRS {int((m3.openconmo_found == own).sum())}"
)
differ = m3[(m3.ours_found != m3.openconmo_found) | (m3.ours_grade != m3.openconmo_grade)]
print(
    f"the records where the two differ in the location found or the grade ({len(differ)}; every record in x14_openconmo_benchmark.csv):"
)
for r in differ.itertuples():
    loc = cmp.FAULT_LOCATION[r.fault]
    print(
        f"  {r.record.split('_')[1]:>4s} {r.fault:10s}: LP residual finds {r.ours_found:5s}, {loc} {r.ours_grade} (line "
        f"x{r.ours_line_ratio:.3g} the median, {r.ours_band_lo_hz:.0f}-{r.ours_band_hi_hz:.0f} Hz); openConMo's DRS finds "
        f"{r.openconmo_found:5s}, {loc} {r.openconmo_grade} (x{r.openconmo_line_ratio:.3g}, "
        f"{r.openconmo_band_lo_hz:.0f}-{r.openconmo_band_hi_hz:.0f} Hz)"
    )

# %% [markdown]
# The cepstrum prewhitening is the same operation in both codes: the spectrum's magnitude set to a
# constant (ours: one; openConMo's: the geometric mean of the magnitudes, the same after scaling),
# its phase kept. They differ only in the zero-frequency bin, by the whole numbers of bins printed:
# after the mean is removed that bin holds only rounding, which openConMo always sets to the constant
# and ours only where it is not exactly zero, so one carries a constant offset of one bin, 1/√(N−1)
# of the whitened signal's RMS for N samples, or two where the two bins have opposite signs
# (`tests/test_kurtogram_reference.py` holds every record to it). The envelope's band-pass removes
# it, and every grade of method 2 is the same.
#
# openConMo 0.0.6's DRS, run as its benchmark method runs it, does not separate: it leaves more of a
# stationary sine than there was (printed above), where our linear predictor leaves the noise. So
# the method-3 rows compare our residual with what openConMo's routine makes, not with DRS as Smith
# & Randall use it; where the two agree on the records, the kurtogram and the rule after the
# whitening carry it.
#
# ## 4c. Method 4: the spectral coherence, and what its choices change
#
# A bearing's impacts repeat at the fault frequency, but not exactly: the balls slip. Its signal is
# then *cyclostationary*: the energy of the carriers the impacts ring is modulated at the fault
# frequency. The spectral coherence |γ(α, f)| measures that modulation at cyclic frequency α in
# carrier f, from 0 to 1 whatever the carrier's level (`bearingmodel.signal.cyclostationary`, the
# fast estimator of Antoni, Xin & Hamzaoui 2017, checked against closed forms and a direct
# estimator in `tests/test_cyclostationary.py`). Its mean over a band of carriers, the improved
# envelope spectrum (IES), is read by the same rule as the envelope spectra of methods 1-3. Method 4
# (`diagnosis.coherence_envelope`) prewhitens the record as method 2 does (shaft and gear lines are
# periodic and have a coherence of their own at the differences of their frequencies), grades the
# IES of every band of a dyadic tree of carriers, and keeps the band in which the rule reads a
# fault clearest: the IESFOgram's choice (Mauricio et al. 2020), with the rule as its measure.
#
# Below: the coherence of one ball record and the IES of the band method 4 kept.

# %%
from bearingmodel.signal.cyclostationary import spectral_coherence

rec_c, x_c = load_12k(coherence_record)
row_c = bench[(bench.record == coherence_record) & (bench.method == 4)].iloc[0]
freqs_c = bm.defect_frequencies(
    bm.load_bearing(reg[coherence_record]["bearing"]), 2 * math.pi * row_c.shaft_hz_estimated
)
report_c = dg.diagnose(
    x_c, FS, bm.load_bearing(reg[coherence_record]["bearing"]), 2 * math.pi * row_c.shaft_hz_estimated, method=4
)
top_c = 4.0 * max(freqs_c.bpfo, freqs_c.bpfi, freqs_c.two_bsf)
sc = spectral_coherence(dg.cepstral_prewhitening(x_c), FS, alpha_max=top_c, nperseg=report_c.carrier_band["nperseg"])
fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(10.0, 7.0), height_ratios=(1.3, 1.0), sharex=True, layout="constrained")
# for the screen: each column the largest of `pool` neighbouring cyclic bins, so that a line one bin
# wide is not lost between pixels (the map has thousands of cyclic bins)
keep = np.flatnonzero(sc.alpha > 5.0)
pool = int(np.ceil(keep.size / 1500))
keep = keep[: keep.size // pool * pool].reshape(-1, pool)
with np.errstate(all="ignore"), warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN groups: no carrier pair, masked below
    pooled = np.nanmax(sc.coherence[keep], axis=1)
grid = np.ma.masked_invalid(pooled)  # masked (white): no carrier pair, f - alpha/2 below 0 or f + alpha/2 above fs/2
alpha_grid = np.broadcast_to(sc.alpha[keep[:, 0]][:, None], grid.shape)
cmap = plt.get_cmap("viridis").with_extremes(bad="w")
clip = np.percentile(grid.compressed(), 99.9)
im = ax0.pcolormesh(alpha_grid, sc.carriers()[keep[:, 0]] / 1e3, grid, shading="nearest", cmap=cmap, vmax=clip)
lo_c, hi_c = report_c.band_hz
ax0.axhspan(lo_c / 1e3, hi_c / 1e3, fill=False, ec="w", lw=1.2)
ax0.set_ylabel("carrier f [kHz]")
ax0.grid(False)
ax0.set_ylim(0.0, FS / 2e3)
fig.colorbar(
    im,
    cax=ax0.inset_axes((1.01, 0.0, 0.015, 1.0)),
    label=f"|γ| [-], largest of {pool} cyclic bins (top: 99.9th percentile)",
)
ax1.plot(report_c.envelope.freq, report_c.envelope.amplitude, color="k", lw=0.6)
marks = {"BPFO": (freqs_c.bpfo, "C0"), "BPFI": (freqs_c.bpfi, "C1"), "2 × BSF": (freqs_c.two_bsf, "C3")}
for label, (f0, c) in marks.items():
    for h in (1, 2, 3):
        ax1.axvline(h * f0, color=c, ls="--", lw=0.9, alpha=0.8, label=f"{label} × 1-3" if h == 1 else None)
for h in range(1, 6):  # the cage's: a ball is loaded once per cage turn, the source of 2 x BSF's sidebands
    ax1.axvline(h * freqs_c.ftf, color="C4", ls="-.", lw=0.8, label="FTF × 1-5 (cage)" if h == 1 else None)
for h in range(1, int(top_c / freqs_c.shaft) + 1):  # the shaft's harmonics, which the rule leaves out
    ax1.axvline(h * freqs_c.shaft, color="0.6", ls=":", lw=0.7, label="shaft harmonics" if h == 1 else None)
ax1.set_xlim(5.0, top_c)
ax1.set_ylim(0, 1.15 * np.nanmax(report_c.envelope.amplitude[report_c.envelope.freq > 5.0]))
ax1.set_xlabel("cyclic frequency α [Hz]")
ax1.set_ylabel("IES: mean |γ| over the band [-]\n(its floor: the estimate's bias on noise)")
ax1.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
fig.suptitle(
    f"{coherence_record.split('_')[1]}.mat ({reg[coherence_record]['fault']}, {reg[coherence_record]['fault_diameter_in']} in): "
    f"spectral coherence of the prewhitened record; white box: the carrier band method 4 kept "
    f"({lo_c:.0f}-{hi_c:.0f} Hz); white: no carrier pair",
    fontsize=9,
)
save_figure(fig, "x14_coherence")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"{coherence_record}: method 4 kept {lo_c:.0f}-{hi_c:.0f} Hz (level {report_c.carrier_band['level']} of "
    f"{report_c.carrier_band['bands']} bands), found {report_c.found}; 2 x BSF line/median "
    f"{report_c.grades['ball'].fundamental_ratio:.1f}, features: "
    + ", ".join(f"{k} {v:.1f}" for k, v in report_c.grades["ball"].features.items())
)

# %% [markdown]
# Method 4 grades the IES of every band of its tree and keeps the best: a search over several
# spectra, so that its chance of a false feature per diagnosis is not the rule's per-spectrum design
# rate of section 1. The evidence against false alarms is what this notebook measures: the noise
# records of section 1 and the fault-free record. Each ball record's location, by method:

# %%
# NBVAL_CHECK_OUTPUT
ball_by_method = bench[bench.fault == "ball"].pivot(index="record", columns="method", values="found_location")
ball_by_method.columns = [f"method {m}" for m in ball_by_method.columns]
ball_by_method.insert(0, "size_in", [reg[n]["fault_diameter_in"] for n in ball_by_method.index])
print(ball_by_method.to_string())

# %% [markdown]
# **What the choices change.** Method 4 has three choices the papers leave open: the STFT window
# (the carriers' resolution), how deep the tree of carrier bands goes (how narrow a band may be
# kept), and the pre-whitening. Its defaults (`diagnosis.IES_WINDOW`, `diagnosis.IES_LEVELS`,
# cepstral prewhitening) were chosen on these same records, among the choices below, by a rule
# printed with the table: no wrong location on the outer- and inner-race records and no alarm on
# the fault-free record; then the ball named most often; then the fewest ball records given another
# location (a wrong location misleads more than none); then the first in the table (which decides
# between windows that tie: the window's physical reason in `diagnosis.IES_WINDOW` came after). The
# other pre-whitenings were tried with the first window only. The method-4 rows above, the blind
# table's among them, are therefore not a blind test; the table shows how far each choice moves
# them (`results/tables/x14_method4_variants.csv`).

# %%
variant_rows = []
for n in records:
    e = reg[n]
    _, x = load_12k(n)
    est = bench[(bench.record == n) & (bench.method == 4)].shaft_hz_estimated.iloc[0]
    freqs_n = bm.defect_frequencies(bm.load_bearing(e["bearing"]), 2 * math.pi * est)
    for v in cmp.method4_variants(
        x, FS, freqs_n, windows=method4_windows, levels=method4_levels, prewhitenings=method4_prewhitenings
    ):
        variant_rows.append({"record": n, "fault": e["fault"], **v})
variants = pd.DataFrame(variant_rows)
variants["found"] = variants.found.fillna("none")
true_loc = variants.fault.map(cmp.FAULT_LOCATION).fillna("none")
variants["right"] = variants.found == true_loc
race = variants.fault.isin(["outer race", "inner race"])
summary_v = (
    variants.assign(
        ball_right=(variants.fault == "ball") & variants.right,
        ball_other=(variants.fault == "ball") & ~variants.right & (variants.found != "none"),
        race_right=race & variants.right,
        race_wrong=race & ~variants.right & (variants.found != "none"),
        alarm=(variants.fault == "none") & (variants.found != "none"),
    )
    .groupby(["prewhitening", "window_samples", "levels"], sort=False)[
        ["ball_right", "ball_other", "race_right", "race_wrong", "alarm"]
    ]
    .sum()
    .reset_index()
)
summary_v["default"] = (
    (summary_v.prewhitening == "cepstral")
    & (summary_v.window_samples == round(dg.IES_WINDOW * FS))
    & (summary_v.levels == dg.IES_LEVELS)
)
save_table(summary_v, "x14_method4_variants")
faults_4 = bench[bench.method == 4].fault
n_ball, n_race = int((faults_4 == "ball").sum()), int(faults_4.isin(["outer race", "inner race"]).sum())
# NBVAL_CHECK_OUTPUT
print(
    f"method 4's choices on the {len(records)} records: the ball named on ball_right of {n_ball} ball records "
    f"(ball_other: another location), race_right / race_wrong of {n_race} outer- and inner-race records, "
    "alarm: the fault-free record"
)
print(summary_v.to_string(index=False))
ok = summary_v[(summary_v.race_wrong == 0) & (summary_v.alarm == 0)]
pick = ok.sort_values(["ball_right", "ball_other"], ascending=[False, True], kind="stable").iloc[0]
print(
    f"the rule's choice: {pick.prewhitening}, window {pick.window_samples} samples, levels {pick.levels}; "
    f"the package's defaults {'are' if pick.default else 'are NOT'} that choice"
)

# %% [markdown]
# Read from the tables: the pre-whitening matters most. Without it, or with the linear predictor's
# residual, the lines of the machine keep a coherence of their own, and method 4 names a location
# on the fault-free record and wrong locations on race records; the cepstral prewhitening removes
# them. Among windows and depths the ball count moves by a record or three, and none of them names
# the ball on more records than the best of methods 1-3 (the location table of section 4). By record
# (the table before): method 4 names the ball on a 0.021 in record that methods 1-3 give the inner
# race, and misses a 0.014 in record that methods 1 and 2 name; on the smallest faults it mostly
# names nothing where method 1 names the outer race, a miss where it gives a wrong location. Reading
# the coherence, not the energy, does not by itself separate these ball faults from the records'
# other lines: what gains ball records, for every method, is the cage line of the rule, on the
# 0.014 in records it was shaped on (section 1).
#
# ## 4d. The cage line on a sensor and a rig it was not shaped on
#
# The rule's cage line was added after looking at the drive-end records above. The same records'
# fan-end accelerometer (another sensor on the same faults, the rule's method 1 band its default
# one) and MFPT's records (another rig, its outer-race faults and fault-free record) were not
# looked at for it. The cage line adds nothing where a fault line is read, so the calls it makes
# are exactly the balls named by their cage line alone: on race or fault-free records each such
# call is a false one.

# %%
cage = cmp.cage_line_elsewhere(FS, speed_search)
cage_table = (
    cage.assign(right=cage.found == cage.fault.map(cmp.FAULT_LOCATION).fillna("none"))
    .groupby(["sensor", "fault", "method"], sort=False)
    .agg(records=("record", "size"), right=("right", "sum"), ball_by_cage_line_alone=("by_cage_line_alone", "sum"))
    .reset_index()
)
save_table(cage_table, "x14_cage_line")
false_cage = cage[cage.by_cage_line_alone & (cage.fault != "ball")]
# NBVAL_CHECK_OUTPUT
print(cage_table.to_string(index=False))
print(
    f"race or fault-free records named ball by the cage line alone: {len(false_cage)} of "
    f"{int((cage.fault != 'ball').sum())} diagnoses; ball records so named: "
    + (", ".join(sorted(f"{r.record} (m{r.method})" for r in cage[cage.by_cage_line_alone].itertuples())) or "none")
)
print(
    "the fault-free records' locations found, by the whole rule: "
    + "; ".join(f"{r.sensor} {r.record} m{r.method}: {r.found}" for r in cage[cage.fault == "none"].itertuples())
)

# %% [markdown]
# Read from the table: on the fan-end sensor and on MFPT's rig the cage line names no race or
# fault-free record a ball, and it names the ball on ball records only (the list above; where the
# whole rule names a location on a fault-free record, it is by another location's own lines); the
# fan-end channel's ball records it names are the 0.014 in ones, as on the drive end. This is a
# check of the cage line's false calls on data it was not shaped on, not a blind test of its hits:
# the faults are the same as the drive end's.
#
# ## 5. Closing the loop: the model's faults through the same pipeline
#
# The model's signal at the accelerometer comes from notebook 13's chain: the CWRU rig, its stored
# housing resonance, slip. Here the noise is not the rig's. It is set at a given signal-to-noise
# ratio (RMS of the noiseless signal over the noise's) and drawn several times per ratio. Each
# signal is diagnosed by the four methods at the shaft rate of the case. A detection counts when
# the location found is the case's own. The SNR at which a method stops finding a fault is the
# lowest SNR at which it still finds it in at least half of the draws.

# %%
cwru_rig = bm.load_rig("cwru_de")
bearing = cwru_rig.bearing
dt = bs.sensor_dt(FS)
cases = [
    bm.Case(
        defects=(bm.Defect(position=math.radians(pos), width=w * 1e-3, location=loc),),
        slip=loop_slip,
        seed=k,
        label=name,
    )
    for k, (name, (loc, w, pos)) in enumerate(loop_cases.items())
]
run = bm.simulate(cwru_rig, cases, t_end=loop_t_end, dt=dt, outputs=("ax",))
clean = bs.sensor_signal(run, cwru_rig.sensor, FS, noise_density=0.0, t_discard=1.0)
loop = []
for k, (name, (loc, w, pos)) in enumerate(loop_cases.items()):
    x0 = clean.noiseless.values[k]
    rms = float(np.sqrt(np.mean((x0 - x0.mean()) ** 2)))
    for snr in snr_db:
        for seed in noise_seeds:
            x = x0 + bs.noise(1000 * k + seed, x0.size, rms / 10 ** (snr / 20))
            for m in dg.METHODS:
                r = dg.diagnose(x, FS, bearing, cwru_rig.shaft_speed, method=m, band=band_hz)
                loop.append(
                    {
                        "case": name,
                        "location": loc,
                        "width_m": w * 1e-3,
                        "position_deg": pos,
                        "snr_db": snr,
                        "noise_seed": seed,
                        "method": m,
                        "found_location": r.found or "none",
                        "grade": r.grade_of(loc),
                        "detected": r.found == loc,
                    }
                )
loop = pd.DataFrame(loop)
save_table(loop, "x14_detection")
rate = loop.groupby(["case", "method", "snr_db"], sort=False).detected.mean().rename("detected_fraction").reset_index()


def limit(g):
    ok = g[g.detected_fraction >= 0.5].snr_db
    return ok.min() if len(ok) else math.nan


limits = (
    rate.groupby(["case", "method"], sort=False)
    .apply(limit, include_groups=False)
    .rename("lowest_snr_db")
    .reset_index()
)
save_table(limits, "x14_detection_limits")

# %%
# NBVAL_CHECK_OUTPUT
table = limits.pivot(index="case", columns="method", values="lowest_snr_db").loc[list(loop_cases)]
table.columns = [f"method {m}" for m in table.columns]
print("lowest SNR [dB] at which each method still finds the fault in at least half the draws (NaN: never):")
print(table.to_string(float_format=lambda v: f"{v:.0f}"))
# each draw's noise is scaled, not drawn again, from one SNR to the next: a noise that alone reads as
# a fault reads so at every SNR below the fault's own limit. Each draw's noise alone, diagnosed:
alone = []
for k, name in enumerate(loop_cases):
    for seed in noise_seeds:
        z = bs.noise(1000 * k + seed, clean.noiseless.shape[1], 1.0)
        for m in dg.METHODS:
            r = dg.diagnose(z, FS, bearing, cwru_rig.shaft_speed, method=m, band=band_hz)
            if r.found is not None:
                feats = ", ".join(f"{k} {v:.1f}" for k, v in r.grades[r.found].features.items())
                alone.append(f"{name}, draw {seed}, method {m}: {r.found} ({feats})")
n_alone = len(loop_cases) * len(noise_seeds) * len(dg.METHODS)
print(f"the draws' noise alone found a fault in {len(alone)} of {n_alone} diagnoses: " + ("; ".join(alone) or "none"))

# %%
locs = ["outer", "inner", "ball"]
fig, axes = plt.subplots(1, 3, figsize=(12.0, 4.0), sharey=True)
styles = {1: ("C0", "o"), 2: ("C1", "s"), 3: ("C2", "^"), 4: ("C3", "D")}
for ax, loc in zip(axes, locs):
    names = [n for n, (lc, _, _) in loop_cases.items() if lc == loc]
    for n, ls in zip(names, ("-", "--", ":")):
        for m, (c, mk) in styles.items():
            g = rate[(rate.case == n) & (rate.method == m)]
            shift = 0.5 * (m - 2.5)  # methods side by side: 0.5 dB apart, so that equal curves do not hide each other
            ax.plot(g.snr_db + shift, g.detected_fraction, ls=ls, marker=mk, ms=4, color=c)
        ax.plot([], [], ls=ls, color="k", label=n)  # the line style of the case
    ax.axhline(0.5, color="0.6", lw=2.0, alpha=0.4, zorder=0)
    ax.set_xlabel("signal-to-noise ratio [dB] (methods 0.5 dB apart)")
    ax.set_title(f"{loc} {'race ' if loc != 'ball' else ''}faults of the model", fontsize=9)
    ax.set_ylim(-0.05, 1.05)
    ax.legend(loc="upper left", fontsize=7, handlelength=2.5)  # above the low SNRs, where every case is missed
axes[0].set_ylabel(f"fraction of {len(noise_seeds)} noise draws found [-]")
fig.legend(
    [plt.Line2D([], [], color=c, marker=mk, ls="-") for c, mk in styles.values()],
    [f"method {m}: {dg.METHODS[m]}" for m in styles],
    loc="lower center",
    ncol=2,
    fontsize=8,
)
fig.suptitle(
    f"Detection of the model's faults at the CWRU sensor (slip {loop_slip:g}, {cwru_rig.shaft_speed_rpm:.0f} rpm) "
    "against the noise; grey: half the draws",
    fontsize=10,
)
fig.tight_layout(rect=(0, 0.12, 1, 1))
save_figure(fig, "x14_detection")
plt.show()

# %% [markdown]
# ## Summary
#
# * **The benchmark, rerun with a written rule.** Every 12 kHz drive-end record goes through the
#   three methods (section 3). The agreement with Smith & Randall's grades, per method and per
#   fault type, is printed in section 4, and so is every disagreement. Their transcription is
#   second-hand (`data/smith_randall_2015_de_grades.csv`; the mirror's file names each source),
#   and their grading was by eye, so neither side is ground truth. The rule finds the outer race in
#   every record that they grade Y by method 1 (also a test, `tests/test_data.py`), finds nothing in
#   the 10 s noise records of section 1 or in the normal record (section 3), and finds the ball on
#   about half the ball records, another location or nothing on the rest (section 4). The rule's
#   cage line, added after looking at the 0.014 in ball records, gains those records for every
#   method; those counts are in-sample. It moves the agreement with Smith & Randall's grades on
#   ball records down where they grade these records N and up where they grade them P.
# * **Speed from the signal.** Searched within a few per cent of each label, the estimated shaft
#   rates lie close to the labels, except 158.mat, whose harmonics say it ran at 1797 rpm, not the
#   1773 rpm of its label (section 3). Over a wide range the estimator can take a fault's own comb or
#   a multiple of the shaft rate for the shaft's, so `diagnose` asks for a range to refine in.
# * **The methods** are close to, but not the same as, Smith & Randall's. Method 1's fixed band is
#   the one of a rough check of the records' labels (docs/data.md), not one tuned on this benchmark.
#   The envelope is its modulus, where they use the squared envelope.
#   Method 3's discrete/random separation is a linear predictor, and its kurtogram band has a lower
#   bound on its width that is this repository's.
# * **The fast kurtogram** is Antoni's filter bank on his 1/3-binary tree, written from his paper. It
#   finds the band of a resonance rung by impulses in noise, reads zero on Gaussian noise but in the
#   mirrored edge bands of the first splits (as Antoni's own code does), does not see the record's
#   ends, and does not change when a signal is scaled or offset (`tests/test_diagnosis.py`). Beside
#   openConMo's port of Antoni's code it gives the same best band on most records and a neighbour on
#   most of the rest (section 2's table; the others are explained in `tests/test_kurtogram_reference.py`).
#   Where its best band lies within 5 % of fs/2 (section 2), the band the anti-aliasing filter
#   attenuates still holds the impacts (SK does not depend on a band's level), and openConMo's best
#   band lies there too.
# * **Closing the loop.** The detection limits of section 5 say how far below the noise each method
#   still finds each of the model's faults. They are for 2 s signals (60 shaft turns), not the
#   records' 10 s, so they are conservative against the benchmark's records. Read from the table:
#   the model's faults in the load zone are found well below the noise by methods 1 and 3. The
#   outer-race defect at 90°, outside the zone, needs more signal. Where a ball curve starts above
#   zero at the lowest SNRs, one draw's noise carries a cage line of its own, a false feature
#   (printed under the table: each draw's noise diagnosed alone, with the feature it showed). A
#   draw's noise is scaled, not drawn again, between SNRs, so its false feature repeats across
#   them; the limits, which need half the draws, do not rest on it. Methods 2 and 4, both
#   prewhitened by the cepstrum, find the model's ball faults only above the noise (method 2) or
#   not at all at these SNRs (method 4). The prewhitening flattens the spectrum, so the one
#   resonance that carries the model's impacts weighs no more than the noise elsewhere.
# * **Method 4, the spectral coherence** (section 4c), finds no location in pure noise or on the
#   fault-free record and never the wrong one on an outer- or inner-race record, but it misses more
#   race records than methods 1 and 3 (the location table of section 4 gives the counts,
#   `x14_method4_variants.csv` how its choices move them). Its
#   defaults were chosen on these records, and it grades several bands and keeps the best, so that
#   its lead on the ball records Smith & Randall grade diagnosable (the blind table) is measured on
#   the records it was tuned on; over all ball records it names the ball as often as method 2, which
#   reads the same prewhitened signal's envelope. The claim that cyclostationary tools find the CWRU
#   ball faults that envelope analysis misses is not borne out here, by this estimator read with
#   this rule.
#
# ## References
# * W. A. Smith, R. B. Randall, Mech. Syst. Signal Process. 64-65 (2015) 100-131 (the CWRU benchmark).
# * J. Antoni, Mech. Syst. Signal Process. 21 (2007) 108-124 (the fast kurtogram).
# * J. Antoni, J. Sound Vib. 304 (2007) 497-529 (cyclic spectral analysis of bearing signals).
# * J. Antoni, G. Xin, N. Hamzaoui, Mech. Syst. Signal Process. 92 (2017) 248-277 (the fast spectral correlation).
# * A. Mauricio, W. A. Smith, R. B. Randall, J. Antoni, K. Gryllias, Mech. Syst. Signal Process. 144 (2020)
#   106891 (the IESFOgram).
# * openConMo (`openconmo` 0.0.6 on PyPI): a Python port of Antoni's fast kurtogram code, the reference of section 2.
# * R. B. Randall, J. Antoni, Mech. Syst. Signal Process. 25 (2011) 485-520 (tutorial; linear prediction; a ball fault modulated at the cage rate, Fig. 1).
# * P. Borghesani, P. Pennacchi, R. B. Randall, N. Sawalhi, R. Ricci, Mech. Syst. Signal Process. 36 (2013)
#   370-384 (cepstral prewhitening).
# * CWRU Bearing Data Center (see `bearingmodel/tables/records.csv` and docs/data.md).
