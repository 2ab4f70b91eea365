# %% [markdown]
# # 09 · Comparison with measured outer-race faults (CWRU, MFPT; paper Figs. 17-18, Section 4)
#
# The paper checks its model against its own rig (SKF 6205 at 2400 rpm, EDM outer-race defects),
# whose data are not public: it reports the measured BPFO within about 4 % of the theoretical one
# and a vibration that grows with the defect size (Figs. 17-18). We check the model against public
# measurements of seeded outer-race faults instead: CWRU's drive-end bearing is the paper's 6205,
# with EDM faults of 0.18, 0.36 and 0.53 mm at 6:00 (in the load zone), 3:00 and 12:00; MFPT's
# rig varies the radial load from 25 to 300 lbf on another bearing. For every record the model's
# BPFO (at the record's bearing and speed) is set against the line found in the envelope spectrum,
# and the trends with size, position and load are set beside the model's, with one amplitude
# measure for both: acceleration, as an accelerometer measures.
#
# Words of the data sets: **EDM** (electro-discharge machining) is how the seeded faults were cut;
# CWRU gives a fault's place on the outer ring as a clock position seen from the motor, **6:00**
# straight below the shaft (under the load, the model's 0°), **3:00** at 90°, **12:00** at the
# top; **0 hp** is the motor's load in horsepower (a torque, not a radial load). MFPT's **NICE
# bearing** is the name of its test rig's bearing. **line/median** is the height of the envelope
# line over the median of the envelope spectrum around it: the notebook calls a line clear above
# 20, a rough rule (notebook 14 grades the records properly).
#
# The records are read through `bearingmodel.io.records` (checksums verified; `BEARINGMODEL_DATA_MIRROR`
# names a local mirror, otherwise they are downloaded into `data/cache/`).

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=09_experimental_comparison P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
size_records = ["cwru_130", "cwru_197", "cwru_234"]  # 0.007, 0.014, 0.021 in at 6:00, 0 hp
position_records = ["cwru_130", "cwru_144", "cwru_156", "cwru_234", "cwru_246", "cwru_258"]  # 6, 3, 12 o'clock
load_records = [f"mfpt_OuterRaceFault_vload_{i}" for i in range(1, 8)]  # 25-300 lbf
model_defect_mm_mfpt = 1.0  # MFPT's fault size is not published: assumed [mm]
cwru_band_hz = (2000.0, 5500.0)  # envelope band, CWRU (that of the records' label check, docs/data.md)
mfpt_band_hz = (2000.0, 10000.0)  # envelope band, MFPT
t_end = 2.0  # simulated time of the model runs [s]
t_discard = 1.0  # start-up transient [s]
sensor_slip = 0.01  # slip of the model at the sensor (Figs. 17-18), as notebook 13's
sensor_t_end = 3.0  # and its run length [s], as notebook 13's

# %%
import math

import matplotlib.lines as mlines
import matplotlib.patches as mpatches
import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.io import records as bmdata
from bearingmodel.plotting import COLORS, mark_harmonics, save_figure, save_table, study_colors, use_style
from studies.comparison import model_sensor_signals

use_style()
LBF = 4.4482216  # N per lbf
reg = bmdata.registry()
records = {
    n: bmdata.load_record(n) for n in dict.fromkeys(["cwru_97"] + size_records + position_records + load_records)
}


def band_for(rec):
    return cwru_band_hz if rec.meta["dataset"] == "CWRU" else mfpt_band_hz


def bpfo_of(rec):
    return bm.defect_frequencies(bm.load_bearing(rec.meta["bearing"]), 2 * math.pi * rec.shaft_hz).bpfo


# %% [markdown]
# ## 1. The defect frequency: model against measurement
#
# The envelope spectrum (band-pass, Hilbert envelope; `bearingmodel.signal.spectra`) of each record; the
# largest line within ±7 % of the model's BPFO is taken as the measured one.

# %%
rows = []
for name, rec in records.items():
    bp = bpfo_of(rec)
    env = bm.envelope_spectrum(rec.signal, rec.fs, band=band_for(rec))
    a_env, f_env = env.amplitude_at(bp, tolerance=0.07 * bp)
    floor = np.median(env.amplitude[(env.freq > 5) & (env.freq < 4 * bp)])
    rows.append(
        {
            "record": name,
            "dataset": rec.meta["dataset"],
            "fault": rec.meta["fault"],
            "fault_size_m": float(rec.meta["fault_diameter_in"] or "nan") * 0.0254,
            "position": rec.meta["fault_position"],
            "motor_load_hp": float(rec.meta["load"]) if rec.meta["dataset"] == "CWRU" else np.nan,
            "radial_load_N": float(rec.meta["load"]) * LBF if rec.meta["dataset"] == "MFPT" else np.nan,
            "shaft_Hz": rec.shaft_hz,
            "bpfo_model_Hz": bp,
            "bpfo_measured_Hz": f_env,
            "difference_percent": 100 * (f_env / bp - 1),
            "env_line_m_s2": a_env,
            "env_line_to_median": a_env / floor,
            "acc_rms_m_s2": rec.signal.std(),
        }
    )
meas = pd.DataFrame(rows)

# %%
# NBVAL_CHECK_OUTPUT
for r in meas.itertuples():
    found = "BPFO line" if r.env_line_to_median > 20 else "no clear line"
    print(
        f"{r.record:28s} model {r.bpfo_model_Hz:6.2f} Hz, measured {r.bpfo_measured_Hz:6.2f} Hz "
        f"({r.difference_percent:+.2f} %), line/median {r.env_line_to_median:6.1f} ({found})"
    )
faulty = meas[(meas.fault == "outer race") & (meas.env_line_to_median > 20)]
print(
    f"records with a clear BPFO line: {len(faulty)} of {int((meas.fault == 'outer race').sum())} faulty; "
    f"|difference| {faulty.difference_percent.abs().min():.2f} to {faulty.difference_percent.abs().max():.2f} % "
    f"(the paper: about 4 %)"
)

# %% [markdown]
# ## 2. Measured waveforms and spectra for growing defect size (paper Figs. 17-18 analogues)
#
# CWRU drive-end records at 6:00 and 0 hp. The 0.014 in record (197) is one that Smith & Randall
# (2015) found undiagnosable: it shows almost no outer-race signature.

# %% [markdown]
# Beside each record (right column), the model's accelerometer signal at the same operating point,
# in the same units: the chain of notebook 13 (its slip and run length, the housing mode fitted on
# record 130 and stored in `bearingmodel/tables/rigs.csv`, the normal record's noise). Each panel has its own
# scale, and its RMS is written in it; the ratio of the two RMS, model over measured, is written
# beside each row (and printed below the figure). The model's signals for the two larger faults are
# far stronger than the measured ones, which the panels' own scales alone would hide (notebook 13
# compares the 0.53 mm record's measures one by one; 0.36 mm is only here).

# %%
# NBVAL_CHECK_OUTPUT
sizes_mm = {n: float(reg[n]["fault_diameter_in"]) * 25.4 for n in size_records}
sensor_model = model_sensor_signals(
    bm.load_rig("cwru_de"), size_records, 12000.0, slip=sensor_slip, t_end=sensor_t_end, t_discard=t_discard
)
model_acc = {n: sensor_model.acceleration.values[k] for k, n in enumerate(size_records)}
rms_ratio = {n: model_acc[n].std() / records[n].signal.std() for n in size_records}  # model / measured
fig, axes = plt.subplots(len(size_records), 2, figsize=(11.0, 1.6 * len(size_records) + 0.9), sharex=True)
for row, n, c in zip(axes, size_records, study_colors(len(size_records))):
    rec = records[n]
    k = int(0.1 * rec.fs)
    for ax, sig, who in ((row[0], rec.signal, "measured"), (row[1], model_acc[n], "model")):
        ax.plot(np.arange(k) / rec.fs * 1e3, sig[:k], color=c if who == "measured" else COLORS["model"], lw=0.6)
        ax.set_ylabel("acc. [m/s²]")
        ax.text(
            0.99, 0.95, f"{who}, RMS {sig.std():.3g} m/s²", transform=ax.transAxes, ha="right", va="top", fontsize=7
        )
    fit = "\n(fit record: the\npath is fitted on it)" if n == "cwru_130" else ""
    row[1].text(
        1.02,
        0.5,
        f"{sizes_mm[n]:.2f} mm ({n.split('_')[1]}.mat)\nRMS model / measured:\n{rms_ratio[n]:.3g}×{fit}",
        transform=row[1].transAxes,
        va="center",
        fontsize=8,
    )
for ax in axes[-1]:
    ax.set_xlabel("time [ms]")
axes[0, 0].set_title("measured drive-end acceleration", fontsize=9, loc="left")
axes[0, 1].set_title("model at the sensor (notebook 13's chain)", fontsize=9, loc="left")
fig.suptitle(
    f"CWRU 6205, outer-race EDM faults at 6:00, 0 hp, {records[size_records[0]].shaft_hz * 60:.0f} rpm "
    "(the paper's rig: 2400 rpm) (cf. Fig. 17)\neach panel on its own scale; on the right: the ratio of the RMS, "
    "model / measured",
    fontsize=10,
)
fig.tight_layout(rect=(0, 0, 0.86, 1))
save_figure(fig, "fig17_measured_waveforms")
plt.show()
for n in size_records:
    print(
        f"{n}: RMS model {model_acc[n].std():.3g} m/s^2, measured {records[n].signal.std():.3g} m/s^2, "
        f"model / measured {rms_ratio[n]:.3g}"
    )

fig, axes = plt.subplots(len(size_records), 2, figsize=(11.0, 1.6 * len(size_records) + 0.9), sharex=True)
for row, n, c in zip(axes, size_records, study_colors(len(size_records))):
    rec = records[n]
    for ax, sig, who in ((row[0], rec.signal, "measured"), (row[1], model_acc[n], "model")):
        env = bm.envelope_spectrum(sig, rec.fs, band=band_for(rec))
        sel = env.freq <= 600
        ax.plot(env.freq[sel], env.amplitude[sel], color=c if who == "measured" else COLORS["model"], lw=0.8)
        ax.set_xlim(0, 600)
        ax.set_ylim(0, 1.3 * env.amplitude[sel].max())
        mark_harmonics(ax, rec.shaft_hz, n=1, fmax=600, label="$f_s$", color=COLORS["shaft"])
        for k in range(2, 7):  # the shaft's harmonics, unlabelled (green, as f_s)
            ax.axvline(k * rec.shaft_hz, color=COLORS["shaft"], lw=0.8, ls="--", alpha=0.7, zorder=0)
        mark_harmonics(ax, bpfo_of(rec), n=5, fmax=600)
        ax.set_ylabel("env. [m/s²]")
    row[1].text(1.02, 0.5, f"{sizes_mm[n]:.2f} mm", transform=row[1].transAxes, va="center", fontsize=8)
for ax in axes[-1]:
    ax.set_xlabel(f"frequency [Hz]   (envelope, {cwru_band_hz[0]:g}-{cwru_band_hz[1]:g} Hz band; own scales)")
axes[0, 0].set_title("measured", fontsize=9)
axes[0, 1].set_title("model at the sensor", fontsize=9)
fig.suptitle(
    f"Envelope spectra for growing defect size, CWRU, 6:00, 0 hp, {records[size_records[0]].shaft_hz * 60:.0f} rpm; "
    "red: BPFO and harmonics, green: the shaft rate f_s and its first multiples (cf. Fig. 18)",
    fontsize=10,
)
fig.tight_layout(rect=(0, 0, 0.94, 1))
save_figure(fig, "fig18_measured_spectra_by_size")
plt.show()

# %% [markdown]
# ## 3. The model at the tests' geometry and speed
#
# **CWRU**: the paper's rotor (4 kg, 200 N s/m, 20 µm clearance, K as stated) with the CWRU
# bearing (the same 6205) at the record's shaft speed. CWRU's "load" is motor torque; the radial
# load on the bearing is not published (Smith & Randall: in theory only the shaft's weight, at
# 6:00), so the model keeps the paper's 424 N and only *trends* are compared. Fault sizes are the
# EDM diameters along the raceway, depth the geometric drop; 6:00 (the load zone) is the model's
# 0°, 3:00 is 90°, 12:00 is 180°. **MFPT**: the NICE bearing (8 balls) at 25 Hz under each
# record's load, a 1 mm defect at 0° (size and position are not published), rotor as the paper's
# (not published either). Its ball stiffness is the NICE bearing's own Hertz K (Eqs. 7a-7c with the
# assumed conformity 0.52), as for any bearing that states no K. The 6205 paper's K is run beside
# it, and what the choice changes is printed below.
#
# The same measures for model and measurement, from the acceleration along the load: its RMS, and
# the line at BPFO in its envelope spectrum (same band as the measurement's).

# %%
cwru_rig = bm.load_rig("kulkarni2014").with_(shaft_speed=2 * math.pi * records["cwru_130"].shaft_hz)
pos_deg = {"6:00": 0.0, "3:00": 90.0, "12:00": 180.0}
cwru_names = list(dict.fromkeys(size_records + position_records))
cwru_cases = [bm.Case(label="healthy")] + [
    bm.Case(
        defects=(bm.Defect.from_mm_deg(float(reg[n]["fault_diameter_in"]) * 25.4, pos_deg[reg[n]["fault_position"]]),),
        label=n,
    )
    for n in cwru_names
]
mfpt_rig = bm.load_rig("mfpt_nice")
mfpt_cases = [
    bm.Case(load=float(reg[n]["load"]) * LBF, defects=(bm.Defect.from_mm_deg(model_defect_mm_mfpt, 0.0),), label=n)
    for n in load_records
]


def model_measures(rig, cases, band, stiffness=None):
    """RMS of ax and its envelope line at BPFO for every case, checked for sensitivity: a sensitive
    case's measures are the mean of an ensemble (notebook 15), with their standard deviation."""
    kw = dict(outputs=("ax",), stiffness=stiffness)
    res = bm.simulate(rig, cases, t_end=t_end, **kw).after(t_discard)
    bp = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo

    def measure(r):
        line, _ = bm.envelope_spectrum(r.ax, r.sample_rate, band=band).amplitude_at(bp, tolerance=3.0)
        return pd.DataFrame({"model_acc_rms_m_s2": r.ax.std(axis=1), "model_env_line_m_s2": line})

    m = sv.checked_measures(rig, res, measure)
    m = m.rename(columns={"sensitivity": "model_sensitivity", "members": "model_members", "growth": "model_growth"})
    return m.drop(columns=[c for c in m.columns if c.endswith("_se")]).assign(record=[c.label for c in cases])


model = pd.concat(
    [model_measures(cwru_rig, cwru_cases, cwru_band_hz), model_measures(mfpt_rig, mfpt_cases, mfpt_band_hz)]
)
mfpt_paper_k = model_measures(mfpt_rig, mfpt_cases, mfpt_band_hz, stiffness=bm.PAPER_K)
table = meas.merge(model, on="record", how="left")

# %% [markdown]
# ## 4. Trends: size, position, load
#
# The figure sets the measured trends beside the model's: compare the slopes, not the levels. The
# model's acceleration is the rotor's, not the accelerometer's (notebook 13 carries it to the
# sensor and compares levels there, as figs. 17-18 do). One encoding holds in all three panels:
# the colour says who (measured or model), the marker and the line say the quantity (circles on
# solid lines: the envelope line at BPFO; squares on dashed lines: the RMS). In the position panel,
# filled circles on solid lines are the 0.18 mm faults, open circles on dotted lines the 0.53 mm
# ones, each drawn a little to the side of its position so that neither hides the other: at 3:00
# and 12:00 the model's two sizes give the same value, the healthy bearing's. Bars: ± SD of the
# model's ensembles, where a case is sensitive.

# %%
TRENDS = {
    "size": size_records,
    "position 0.18 mm": position_records[:3],
    "position 0.53 mm": position_records[3:],
    "load": load_records,
}
trend = {key: table.set_index("record").loc[names] for key, names in TRENDS.items()}
load_n = np.array([float(reg[n]["load"]) for n in load_records]) * LBF


def plot_trend(ax, x, t, with_rms=True, filled=True):
    """Measured and model envelope lines at BPFO (circles, solid lines) and RMS (squares, dashed) of
    the acceleration in m/s^2, coloured by who; ``filled=False`` draws open circles on dotted lines
    (the position panel's second size). The model's bars: +- the SD of its ensemble where a case is
    sensitive (none where it is regular)."""
    for who, color, env, rms in (
        ("measured", COLORS["measured"], "env_line_m_s2", "acc_rms_m_s2"),
        ("model", COLORS["model"], "model_env_line_m_s2", "model_acc_rms_m_s2"),
    ):
        ax.errorbar(
            x,
            t[env],
            yerr=t[env + "_sd"] if who == "model" else None,
            fmt="o" + ("-" if filled else ":"),
            mfc=color if filled else "white",
            capsize=2,
            color=color,
        )
        if with_rms:
            ax.errorbar(
                x,
                t[rms],
                yerr=t[rms + "_sd"] if who == "model" else None,
                fmt="s--",
                capsize=2,
                color=color,
            )
    ax.set_yscale("log")


fig, axes = plt.subplots(1, 3, figsize=(11.0, 4.4))
plot_trend(axes[0], [sizes_mm[n] for n in size_records], trend["size"])
axes[0].set_xlabel(f"fault diameter [mm]\n(CWRU, 6:00, 0 hp, {records[size_records[0]].shaft_hz * 60:.0f} rpm)")
axes[0].set_ylabel("acceleration [m/s²]\n(model: the rotor's, not at the sensor)")
axes[0].set_title("defect size", fontsize=9)
# the two sizes drawn to either side of each position: the model's equal values at 3:00 and 12:00 both show
for key, filled, dx in (("position 0.18 mm", True, -6.0), ("position 0.53 mm", False, 6.0)):
    plot_trend(axes[1], [0 + dx, 90 + dx, 180 + dx], trend[key], with_rms=False, filled=filled)
axes[1].set_xticks([0, 90, 180], ["6:00\n(load zone)", "3:00", "12:00"])
axes[1].set_xlim(-25, 205)
axes[1].set_xlabel("fault position\n(clock, seen from the motor)")
axes[1].set_ylabel("envelope line at BPFO [m/s²]\n(model: the rotor's, not at the sensor)")
axes[1].set_title("defect position (CWRU, 0 hp)", fontsize=9)
plot_trend(axes[2], load_n, trend["load"])
axes[2].set_xlabel("radial load [N]\n(MFPT, shaft 25 Hz; 25-300 lbf)")
axes[2].set_ylabel("acceleration [m/s²]\n(model: the rotor's, not at the sensor)")
axes[2].set_title("radial load", fontsize=9)
for ax in axes:
    lo, hi = ax.get_ylim()
    # labels at 1-2-5 where an axis spans up to three decades, at the decades only where it spans more
    subs = (1.0, 2.0, 5.0) if math.log10(hi / lo) <= 3 else (1.0,)
    ax.yaxis.set_major_locator(mticker.LogLocator(subs=subs, numticks=30))
    ax.yaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(mticker.NullFormatter())
handles = [
    mpatches.Patch(color=COLORS["measured"], label="measured (CWRU, MFPT)"),
    mpatches.Patch(color=COLORS["model"], label="model"),
    mlines.Line2D([], [], marker="o", ls="-", color="0.3", label="envelope line at BPFO"),
    mlines.Line2D([], [], marker="s", ls="--", color="0.3", label="RMS"),
    mlines.Line2D([], [], marker="o", ls="-", color="0.3", label="position panel: 0.18 mm"),
    mlines.Line2D([], [], marker="o", ls=":", mfc="white", color="0.3", label="position panel: 0.53 mm"),
]
fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
fig.suptitle("Trends with defect size, position and load, measured and model: compare slopes, not levels", fontsize=10)
fig.subplots_adjust(wspace=0.5, bottom=0.3, top=0.88)
save_figure(fig, "x09_trends")
plt.show()


# %%
def direction(values, flat=0.01):
    """rising / falling / mixed; steps within 1 % of the first value count as flat (no change)."""
    v = np.asarray(values, float)
    d = np.diff(v)
    d = np.where(np.abs(d) <= flat * abs(v[0]), 0.0, np.sign(d))
    if np.all(d >= 0) and np.any(d > 0):
        return "rising"
    if np.all(d <= 0) and np.any(d < 0):
        return "falling"
    return "flat" if np.all(d == 0) else "mixed"


verdicts = {key: (direction(t.env_line_m_s2), direction(t.model_env_line_m_s2)) for key, t in trend.items()}
table["trends"] = [
    "; ".join(
        f"{key}: measured {m}, model {p}, {'agree' if m == p else 'disagree'}"
        for key, (m, p) in verdicts.items()
        if r in TRENDS[key]
    )
    for r in table.record
]
save_table(table, "x09_experimental_comparison")

# %%
# NBVAL_CHECK_OUTPUT
for key, group in trend.items():
    m, p = verdicts[key]
    print(
        f"{key}: envelope line at BPFO, measured "
        + " ".join(f"{v:.3g}" for v in group.env_line_m_s2)
        + " m/s^2, model "
        + " ".join(
            f"{v:.3g}" + (f"+-{sd:.2g}" if n > 1 else "")
            for v, sd, n in zip(group.model_env_line_m_s2, group.model_env_line_m_s2_sd, group.model_members)
        )
        + f" m/s^2; trend measured {m}, "
        f"model {p}; last/first measured {group.env_line_m_s2.iloc[-1] / group.env_line_m_s2.iloc[0]:.3g}, "
        f"model {group.model_env_line_m_s2.iloc[-1] / group.model_env_line_m_s2.iloc[0]:.3g}"
    )
alt = mfpt_paper_k.set_index("record").loc[load_records].model_env_line_m_s2
K_nice = mfpt_rig.bearing.load_deflection_constant
print(
    f"MFPT model with the NICE bearing's Hertz K = {K_nice:.3g} N/m^1.5 (used above): last/first "
    f"{trend['load'].model_env_line_m_s2.iloc[-1] / trend['load'].model_env_line_m_s2.iloc[0]:.3g}; with the 6205 paper's "
    f"K = {bm.PAPER_K:.3g} N/m^1.5: last/first {alt.iloc[-1] / alt.iloc[0]:.3g}, trend {direction(alt)}"
)

# %% [markdown]
# ## Differences between model and measurement
#
# * **Defect frequency: agrees.** Where a record shows a clear BPFO line, it lies within 0.21-1.39 %
#   of the model's kinematic BPFO (CWRU about +0.3 %, MFPT about -1 %: slip), closer than the
#   paper's 4 %. Records 97 (healthy) and 197 (0.014 in, undiagnosable per Smith & Randall 2015)
#   show no clear line.
# * **Size: disagrees.** The model's level rises with the fault size; the CWRU records do not
#   (0.18 mm strong, 0.36 mm almost silent, 0.53 mm strong). Smith & Randall found the 0.014 in
#   records undiagnosable and concluded that the assembly (looseness, refitting) influences the
#   CWRU signals more than the fault size does; the paper's own rig showed a rise.
# * **Position: partly.** Measured, the line is largest at 6:00 for both sizes, and falls from
#   6:00 to 3:00 to 12:00 for 0.18 mm, as the model's does; but the faults at 3:00 and 12:00 still
#   show BPFO clearly (and the 0.53 mm fault is stronger at 12:00 than at 3:00), while in the model
#   a fault outside the load zone is silent (its envelope line is that of the healthy bearing). CWRU's load zone is set by the
#   shaft's weight only and seems to move (looseness, Smith & Randall); the model's 424 N load zone
#   is sharp.
# * **Load (MFPT): partly.** The measured line grows with load overall (4.92x from the lightest to
#   the heaviest load) with two reversals; the model's grows 2.14x with the NICE bearing's own
#   Hertz K. These model cases are chaotic: each value is an ensemble mean, and the last step of
#   the model's trend lies within its members' spread. With the 6205 paper's K in place of the NICE
#   bearing's own, it grows steadily (2.71x): the choice of K
#   changes the shape of the trend, not its size. MFPT's fault size, position, rotor mass and damping are not
#   published, so the model's numbers rest on assumed values (1 mm at 0°, the paper's rotor).
# * **Amplitudes in m/s².** The model is a rotor on Hertzian contacts; an accelerometer on a
#   housing sees structural resonances in the kHz range. The lines above compare the rotor's own
#   acceleration with the measurement, trends only; figs. 17-18 carry the model's signal to the
#   sensor through notebook 13's fitted transfer path, where the levels can be compared.
#
# ## Summary
#
# The model's kinematics hold on real bearings: every record with a clear outer-race signature
# shows its line within 1.39 % of the model's BPFO. Its amplitude trends hold only in part: the
# measured signals depend on the rig (transfer path, looseness, how the load zone is set) more
# than on the fault size, and faults outside the model's load zone are not silent on the rigs.
#
# ## References
# * W. A. Smith, R. B. Randall, Mech. Syst. Signal Process. 64-65 (2015) 100-131 (the CWRU benchmark).
# * CWRU Bearing Data Center, seeded fault test data; MFPT Society, bearing fault data (E. Bechhoefer).
