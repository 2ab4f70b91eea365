# %% [markdown]
# # 13 · From rotor displacement to the accelerometer: slip, a transfer path, noise, held against measurement in m/s²
#
# The paper's model answers in rotor displacement and acceleration; every measurement is an
# accelerometer on the bearing housing. Notebook 09 could only compare trends, each normalised to
# its first point. Here the model's signal is carried to the sensor, so that it can be set beside
# a measured record in the same units, and the distance between the two is measured:
#
# 1. **slip**: each ball wanders about its kinematic place by a fraction of the ball spacing
#    (`Case(slip=..., seed=...)`, `bearingmodel.model.kinematics.slip_deviations`);
# 2. **the chain** force on the housing → one housing mode → the sensor's rate and noise
#    (`bearingmodel.measurement`), step by step on CWRU record 130;
# 3. **the fit** of each rig's transfer path on *one* record (`tools/fit_transfer_path.py` writes it
#    into `bearingmodel/tables/rigs.csv`; this notebook reruns the fit and checks the stored numbers);
# 4. **model against measurement** for the records it was *not* fitted on: CWRU outer race in and
#    out of the load zone and larger, CWRU inner race, MFPT's load series;
# 5. **the distance**: `results/tables/x13_model_vs_measured.csv`, one row per record and quantity.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=13_sensor_signal P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
slip = 0.01  # each ball's wander [fraction of the ball spacing]: Smith & Randall (2015) measure 1-2 % on CWRU
slips_compared = [0.0, 0.01, 0.02]  # section 1
slip_demo_t_end = 4.0  # simulated time of the slip study [s] (3 s kept: 0.33 Hz bins)
t_end = 3.0  # simulated time of each record's model run [s]
t_discard = 1.0  # start-up transient dropped [s]
goal_factor = 3.0  # this notebook's goal: the predicted line and RMS within this factor of the measured
cwru_records = [
    "cwru_130",
    "cwru_131",
    "cwru_132",
    "cwru_133",
    "cwru_144",
    "cwru_156",
    "cwru_234",
    "cwru_105",
    "cwru_209",
]
cwru_shown = ["cwru_130", "cwru_132", "cwru_144", "cwru_156", "cwru_234", "cwru_105", "cwru_209"]
mfpt_records = ["mfpt_OuterRaceFault_1"] + [f"mfpt_OuterRaceFault_vload_{i}" for i in range(1, 8)]
mfpt_shown = [
    "mfpt_OuterRaceFault_1",
    "mfpt_OuterRaceFault_vload_1",
    "mfpt_OuterRaceFault_vload_4",
    "mfpt_OuterRaceFault_vload_7",
]
waveform_ms = 60.0  # length of the waveforms shown [ms]
env_fmax = 600.0  # envelope spectra shown up to [Hz]

# %%
import math

import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np
import pandas as pd
from scipy import signal as sps

import bearingmodel as bm
from bearingmodel import measurement as bs
from bearingmodel.analysis import chaos as sv
from bearingmodel.io import records as bmdata
from bearingmodel.model.kinematics import slip_deviations
from bearingmodel.plotting import COLORS, label_line, mark_harmonics, save_figure, save_table, save_text, use_style
from studies import comparison as cmp

use_style()
reg = bmdata.registry()
rigs = {ds: bm.load_rig(name) for ds, name in cmp.DATASET_RIG.items()}

# %% [markdown]
# ## 1. Slip: each ball wanders, the high harmonics smear, the envelope keeps the line
#
# A ball's angle is its kinematic one plus a deviation δᵢ(θ_c): a smooth random function of the
# cage angle (a cubic B-spline with knots one ball spacing apart and independent Gaussian
# coefficients, scaled so that its standard deviation is `slip` ball spacings; the docstring of
# `slip_deviations` has the construction and its sources). It has zero mean and does not drift, and
# each case draws it from its own seed. Two consequences of the definition: the interval between
# two impacts (two independent deviations) jitters by √2 · `slip`, which is what Smith & Randall's
# 1-2 % measures; and there is no *mean* slip, so the lines stay at the kinematic frequencies (the
# measured ones lie a fraction of a per cent off, notebook 09). Below: the wander of three balls,
# then what it does to the paper's outer-race case at its rig (the defect and the rig are printed).

# %%
paper = bm.load_rig("kulkarni2014")
b6205 = paper.bearing
theta_c = np.linspace(0.0, 40 * b6205.ball_spacing, 2001)
dev = slip_deviations(b6205, slip, 0, theta_c)
defect = bm.Defect.from_mm_deg(1.0, 0.0)
demo = bm.simulate(
    paper,
    [bm.Case(defects=(defect,), slip=s, seed=1, label=f"slip {s:g}") for s in slips_compared],
    t_end=slip_demo_t_end,
    outputs=("ax",),
).after(t_discard)
bpfo = demo.info["bpfo"]
orders = np.arange(1, 31)
harm = pd.DataFrame({"order": orders})
env_line = {}
for s, a in zip(slips_compared, demo.ax):
    spec = bm.amplitude_spectrum(a, demo.sample_rate)
    harm[f"raw_slip_{s:g}_m_s2"] = [spec.amplitude_at(k * bpfo, tolerance=2.0)[0] for k in orders]
    env = bm.envelope_spectrum(a, demo.sample_rate, band=(2000.0, 5500.0))
    env_line[s] = env.amplitude_at(bpfo, tolerance=2.0)
for s in slips_compared[1:]:
    harm[f"kept_slip_{s:g}"] = harm[f"raw_slip_{s:g}_m_s2"] / harm["raw_slip_0_m_s2"]
    harm[f"jitter_prediction_slip_{s:g}"] = np.exp(-0.5 * (2 * math.pi * orders * s) ** 2)
save_table(harm, "x13_slip_harmonics")

# %%
# NBVAL_CHECK_OUTPUT
bin_hz = 1.0 / (demo.t[-1] - demo.t[0])
print(
    f"{defect.width * 1e3:g} mm outer-race defect at {math.degrees(defect.position):g} deg, {paper.name} rig: "
    f"{paper.load:g} N, {paper.shaft_speed_rpm:.0f} rpm; interval jitter sqrt(2) x slip"
)
for s in slips_compared:
    a, f = env_line[s]
    print(f"slip {s:4.2f}: envelope line at BPFO {a:.3f} m/s^2 at {f:.2f} Hz (BPFO {bpfo:.2f} Hz, bin {bin_hz:.2f} Hz)")
for s in slips_compared[1:]:
    high = harm[harm.order > 10]
    print(
        f"slip {s:4.2f}: raw harmonics 11-30 x BPFO keep {100 * high[f'kept_slip_{s:g}'].median():.0f} % of their "
        f"height (median; 11-20: {100 * high[high.order <= 20][f'kept_slip_{s:g}'].median():.0f} %), "
        f"orders 1-5 keep {100 * harm[harm.order <= 5][f'kept_slip_{s:g}'].median():.0f} %"
    )

# %% [markdown]
# The smearing follows what a random jitter of the impact times predicts: with a standard deviation
# of `slip`/BPFO in time, harmonic k keeps about exp(−(2π k · slip)²/2) of its height (the dashed
# lines), down to the floor that the smeared power leaves in every bin (where the markers part from
# the dashed line). The envelope spectrum's line stays in its bin: demodulation keeps the impacts'
# rate.

# %%
fig, axes = plt.subplots(1, 2, figsize=(11.0, 3.8))
ax = axes[0]
for i, c in zip(range(3), ("C0", "C1", "C2")):
    ax.plot(theta_c / b6205.ball_spacing, 100 * dev[i] / b6205.ball_spacing, color=c, lw=1.0, label=f"ball {i + 1}")
ax.axhline(100 * slip, color="0.5", ls=":", lw=0.8)
ax.axhline(-100 * slip, color="0.5", ls=":", lw=0.8)
ax.set_xlabel("cage rotation [ball spacings]")
ax.set_ylabel("deviation from the kinematic place [% of a spacing]")
ax.set_title(f"each ball's wander, slip = {slip:g} (dotted: ± one standard deviation)", fontsize=9)
ax.legend(loc="upper right", ncol=3, fontsize=7)
ax.set_ylim(-4.5 * 100 * slip, 4.5 * 100 * slip)
ax = axes[1]
for s, c in zip(slips_compared, ("0.3", "C0", "C3")):
    ax.semilogy(orders, harm[f"raw_slip_{s:g}_m_s2"], "o-", ms=3, lw=0.8, color=c, label=f"slip {s:g}")
    if s > 0:
        ax.semilogy(orders, harm["raw_slip_0_m_s2"] * harm[f"jitter_prediction_slip_{s:g}"], "--", lw=0.8, color=c)
ax.axvline(10.5, color="0.6", lw=0.8, label="above: the high orders printed")
ax.set_xlabel("harmonic of BPFO [-]")
ax.set_ylabel("raw spectrum at k x BPFO [m/s²]")
ax.set_title(
    f"rotor acceleration, {defect.width * 1e3:g} mm outer-race defect, {paper.shaft_speed_rpm:.0f} rpm\n"
    "(dashed: no-slip height x jitter prediction)",
    fontsize=9,
)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4, fontsize=7)
fig.tight_layout()
save_figure(fig, "x13_slip")
plt.show()

# %% [markdown]
# ## 2. The chain, step by step, on CWRU record 130
#
# **(a) Force on the housing.** The balls' forces and the damper's end on the housing; by Eq. (10)
# their sum is W − M ẍ. The constant W goes on to the foundation, so the resonance is driven by
# −M ẍ along the load line, which is the sensor's axis at CWRU (accelerometer at 12:00, load zone
# at 6:00). **(b) One resonance** between that force and the accelerometer (`sensor.TransferPath`):
# the rig's stored form is a housing mode driven at the bearing and read there, m_r z̈ + c_r ż +
# k_r z = F_h with the sensor reading z̈, H(s) = g s²/(s² + 2ζω_r s + ω_r²), g = 1/m_r; section 3
# fits it, and the other form (a sensor on a sprung mass, as in Sawalhi & Randall's model) beside
# it. It is driven one way (the rotor does not feel the housing move), which keeps the paper's
# equations as they are and adds no state to the kernel; printed below is how far the housing
# moves against how far the contacts deflect and the rotor vibrates. **(c) The sensor's rate**: the
# model runs at a step whose rate is an integer multiple of the record's, at or below the paper's
# step (`sensor_dt`, printed below), and `scipy.signal.resample_poly` low-passes and decimates.
# **(d) Noise**: white, at the density of the rig's fault-free record spread over its band
# (`sensor.noise_density_of`).

# %%
cwru = rigs["CWRU"]
r130 = bmdata.load_record("cwru_130")
case130 = cmp.record_case("cwru_130", slip=slip, seed=cmp.record_seed("cwru_130"))
dt = bs.sensor_dt(r130.fs)
run130 = bm.simulate(cwru, case130, t_end=t_end, dt=dt, outputs=("x", "y", "ax"))
chain = bs.sensor_signal(run130, cwru.sensor, r130.fs, t_discard=t_discard)
kept = run130.after(t_discard)
force = bs.housing_force(kept)[0]
# the housing mode's displacement, run from the start as the signal is (then the transient dropped)
housing_disp = cwru.sensor.displacement(bs.housing_force(run130)[0], run130.sample_rate)[run130.t >= t_discard - 1e-9]
housing_disp = housing_disp - housing_disp.mean()
entry130 = reg["cwru_130"]
op130 = (
    f"{cwru.bearing.name} at {r130.shaft_hz * 60:.0f} rpm, {float(entry130['fault_diameter_in']) * 25.4:.2f} mm "
    f"{entry130['fault']} fault at {entry130['fault_position']}, {entry130['load']} hp"
)

# %%
# NBVAL_CHECK_OUTPUT
p = cwru.sensor
print(f"record 130: {op130}; the model's radial load {cwru.load:g} N (CWRU publishes none)")
print(
    f"CWRU path (bearingmodel/tables/rigs.csv): {p.kind} mode, resonance {p.frequency:.0f} Hz, damping ratio {p.damping:.3f}, "
    f"gain {p.gain:.3g} (m/s^2)/N (modal mass {1 / p.gain:.3g} kg), noise {p.noise_density:.3g} (m/s^2)/sqrt(Hz) = "
    f"{p.noise_density * math.sqrt(0.5 * r130.fs):.3g} m/s^2 RMS at {r130.fs:.0f} Hz"
)
print(
    f"model step {dt:.4g} s ({1 / dt:.0f} Hz = {round(1 / dt / r130.fs)} x the record's rate; the paper's step "
    f"{bm.PAPER_DT:.4g} s); MFPT's records: {bs.sensor_dt(48828.0):.4g} s"
)
x_dyn = kept.x[0] - kept.x[0].mean()
print(
    f"one-way coupling: the housing mode moves {1e9 * housing_disp.std():.2g} nm RMS ({1e9 * np.abs(housing_disp).max():.2g} nm "
    f"at most); the contacts deflect {1e6 * (kept.x[0].mean() - cwru.bearing.clearance):.3g} um (rotor off centre "
    f"{1e6 * kept.x[0].mean():.3g} um, clearance {1e6 * cwru.bearing.clearance:.3g} um); the rotor vibrates "
    f"{1e9 * x_dyn.std():.3g} nm RMS about that: the housing's motion is "
    f"{100 * housing_disp.std() / (kept.x[0].mean() - cwru.bearing.clearance):.2g} % of the deflection and "
    f"{100 * housing_disp.std() / x_dyn.std():.2g} % of the rotor's vibration"
)
print(
    f"RMS: force -M x'' {force.std():.3g} N, sensor without noise {chain.noiseless.values[0].std():.3g} m/s^2, "
    f"with noise {chain.acceleration.values[0].std():.3g} m/s^2; measured {r130.signal.std():.3g} m/s^2"
)

# %%
fig, axes = plt.subplots(2, 2, figsize=(11.0, 6.4))
n_show = int(waveform_ms * 1e-3 * r130.fs)
t_model = (kept.t - kept.t[0]) * 1e3
sel = t_model <= waveform_ms
axes[0, 0].plot(t_model[sel], force[sel], color=COLORS["model"], lw=0.6)
axes[0, 0].set_ylabel("force on the housing −M ẍ [N]")
axes[0, 0].set_title(f"(a) the bearing force along the load line (model, {kept.sample_rate / 1e3:.0f} kHz)", fontsize=9)
f_h = np.linspace(10.0, 0.5 * r130.fs, 2000)
axes[0, 1].semilogy(f_h, np.abs(p.frequency_response(f_h)), color="k", lw=1.0)
axes[0, 1].axvline(p.frequency, color="C3", ls="--", lw=0.8)
label_line(axes[0, 1], p.frequency, 0.25, f" f_r = {p.frequency:.0f} Hz, ζ = {p.damping:.3f}", "C3")
axes[0, 1].set_xlabel("frequency [Hz]")
axes[0, 1].set_ylabel("|H| [(m/s²)/N]")
axes[0, 1].set_title(f"(b) the {p.kind} housing mode, force to sensor acceleration", fontsize=9)
t_s = (chain.time.values - chain.time.values[0]) * 1e3
axes[1, 0].plot(t_s[:n_show], chain.noiseless.values[0][:n_show], color=COLORS["model"], lw=0.6)
axes[1, 0].set_ylabel("sensor acceleration [m/s²]")
axes[1, 0].set_title(f"(c) at the sensor, {r130.fs / 1e3:.0f} kHz, before noise", fontsize=9)
axes[1, 1].plot(
    t_s[:n_show], chain.acceleration.values[0][:n_show], color=COLORS["model"], lw=0.6, label="model + noise"
)
axes[1, 1].plot(
    t_s[:n_show], r130.signal[:n_show], color=COLORS["measured"], lw=0.6, alpha=0.8, label="measured (130.mat)"
)
axes[1, 1].set_ylabel("acceleration [m/s²]")
axes[1, 1].set_title("(d) with the noise of the normal record, beside the measurement", fontsize=9)
axes[1, 1].legend(loc="upper right", ncol=2, fontsize=7)
lim = 1.35 * max(np.abs(r130.signal[:n_show]).max(), np.abs(chain.acceleration.values[0][:n_show]).max())
axes[1, 1].set_ylim(-lim, lim)
for ax in (axes[0, 0], axes[1, 0], axes[1, 1]):
    ax.set_xlabel("time [ms]")
fig.suptitle(f"The chain from the bearing to the accelerometer: CWRU {op130}", fontsize=10)
fig.tight_layout()
save_figure(fig, "x13_chain")
plt.show()

# %% [markdown]
# ## 3. The transfer path, fitted on one record per rig
#
# |H(f)|² is estimated as the measured acceleration's power spectral density over the model
# force's, in the rig's analysis band (Welch's method; `bearingmodel.measurement.fit_transfer_path`
# has the bins and the smoothing). The resonance's f_r and ζ are the least-squares fit of its shape
# to that estimate on a linear scale, so that the bins that carry the power decide them; its gain
# makes the model's power in the band equal to the measured, since that power is what the RMS and
# the envelope are made of. Each rig is fitted on one record (`comparison.SENSOR_FITS`, printed
# below: CWRU's cleanest outer-race record and MFPT's first 270 lbf record); every other record is
# then *predicted*. `tools/fit_transfer_path.py` wrote the driven-mode fit into `bearingmodel/tables/rigs.csv`;
# it is rerun here and must give the stored numbers back. The sprung form is fitted the same way,
# to show what the choice of form changes (section 5).

# %%
fits = {}
for ds, rig in rigs.items():
    spec = cmp.SENSOR_FITS[rig.name]
    for kind in bs.KINDS:
        path, f_fit, h2 = cmp.fit_rig_sensor(
            rig.with_(sensor=None),
            spec["record"],
            spec["noise_record"],
            spec["band"],
            kind=kind,
            width=spec.get("width"),
        )
        fits[ds, kind] = (spec, path, f_fit, h2)

# %%
# NBVAL_CHECK_OUTPUT
for (ds, kind), (spec, path, _, _) in fits.items():
    stored = rigs[ds].sensor
    line = (
        f"{ds} {kind:6s}: fitted on {spec['record']} over {spec['band'][0]:g}-{spec['band'][1]:g} Hz: "
        f"f_r {path.frequency:.0f} Hz, zeta {path.damping:.3f}, gain {path.gain:.3g} (m/s^2)/N; noise from "
        f"{spec['noise_record']}: {path.noise_density:.3g} (m/s^2)/sqrt(Hz)"
    )
    if kind == stored.kind:
        same = all(
            math.isclose(a, b, rel_tol=1e-5)
            for a, b in zip(
                (path.frequency, path.damping, path.gain, path.noise_density),
                (stored.frequency, stored.damping, stored.gain, stored.noise_density),
            )
        )
        line += f"; bearingmodel/tables/rigs.csv {'agrees' if same else 'DIFFERS'}"
        assert same, "bearingmodel/tables/rigs.csv is stale: run tools/fit_transfer_path.py"
    print(line)

# %%
fig, axes = plt.subplots(1, 2, figsize=(11.0, 3.8))
for ax, ds in zip(axes, rigs):
    spec, _, f_fit, h2 = fits[ds, "driven"]
    ax.semilogy(f_fit, h2, color=COLORS["measured"], lw=1.0, label="measured PSD / model force PSD")
    curves = [h2]
    for kind, color, ls in (("driven", COLORS["model"], "-"), ("sprung", "C4", "--")):
        path = fits[ds, kind][1]
        h = np.abs(path.frequency_response(f_fit)) ** 2
        curves.append(h)
        label = f"{kind} mode |H|², {path.frequency:.0f} Hz" + (" (stored)" if kind == rigs[ds].sensor.kind else "")
        ax.semilogy(f_fit, h, color=color, lw=1.2, ls=ls, label=label)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|H|² [((m/s²)/N)²]")
    ax.set_title(f"{ds}: fitted on {spec['record'].split('_', 1)[1]}", fontsize=9)
    lo = min(float(c.min()) for c in curves)
    hi = max(float(c.max()) for c in curves)
    ax.set_ylim(lo / 3, hi * 300)
    ax.legend(loc="upper left", fontsize=7)
fig.tight_layout()
save_figure(fig, "x13_transfer_fit")
plt.show()

# %% [markdown]
# Read off the figure: the CWRU record rings over a broad band with several peaks, and one resonance
# takes its strongest part; on both sides the measured estimate falls faster than either form.
# MFPT's estimate rises across most of the band and has one clear peak near its top, where the fit
# sits: its power lies lower, where the model's force (of the assumed 1 mm defect) falls faster
# with frequency than the measured acceleration. Section 5 measures what one resonance costs.
#
# ## 4. Model and measurement side by side, in m/s²
#
# Every record's model case (`comparison.record_case`): its bearing and speed, its fault's
# location, diameter and clock position (6:00 = 0°, 3:00 = 90°, 12:00 = 180°), the rig's radial
# load where the record states none (CWRU, printed in section 2), MFPT's stated load and the
# assumed defect width (`comparison.MFPT_ASSUMED_WIDTH`) at 0°; slip as above, and each record's own
# seed (`comparison.record_seed`). The same measures for both signals, over the model's length of
# each record (`comparison.signal_measures`): RMS, kurtosis, the envelope spectrum's lines at the
# fault frequency and its double (within the slip's tolerance), and the centroid of the power
# spectrum over the band (where the ringing sits).


# %%
def record_measures(ds, fs):
    """The measures of every case of a run at the sensor through ``ds``'s stored path, one row per
    case; an ensemble member carries its case's label (`sensitivity.ensemble`: "label member k")."""
    band = cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["band"]

    def measure(r):
        sig = bs.sensor_signal(r, rigs[ds].sensor, fs, t_discard=t_discard).acceleration.values
        names = [c.label.split(" member ")[0] for c in r.cases]
        return pd.DataFrame([cmp.signal_measures(x, fs, cmp.fault_line_hz(n), band) for x, n in zip(sig, names)])

    return measure


models = {}  # record -> {form of the resonance: the model's sensor signal}
checked = []  # each record's stored-path measures, checked for sensitivity (section 4's table)
for ds, names in (("CWRU", cwru_records), ("MFPT", mfpt_records)):
    groups = {}
    for n in names:  # the model runs at a multiple of each record's rate
        groups.setdefault(float(reg[n]["fs_hz"]), []).append(n)
    for fs, group in groups.items():
        width = cmp.MFPT_ASSUMED_WIDTH if ds == "MFPT" else None
        run = cmp.simulate_records(rigs[ds], group, fs, slip=slip, t_end=t_end, width=width)
        for kind in bs.KINDS:
            path = rigs[ds].sensor if kind == rigs[ds].sensor.kind else fits[ds, kind][1]
            sig = bs.sensor_signal(run, path, fs, t_discard=t_discard)
            for k, n in enumerate(group):
                models.setdefault(n, {})[kind] = sig.acceleration.values[k]
        m = sv.checked_measures(rigs[ds], run, record_measures(ds, fs), t_settle=t_discard)
        checked.append(m.assign(record=group))
measured = {n: bmdata.load_record(n) for n in cwru_records + mfpt_records}

rows = []
for n in cwru_records + mfpt_records:
    ds = reg[n]["dataset"]
    band = cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["band"]
    line = cmp.fault_line_hz(n)
    rec = measured[n]
    n_model = models[n]["driven"].size
    mea = cmp.signal_measures(rec.signal[:n_model], rec.fs, line, band)  # the same length as the model's
    role = "fit" if n == cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["record"] else "predict"
    for kind, sig in models[n].items():
        mod = cmp.signal_measures(sig, rec.fs, line, band)
        for q, unit in cmp.MEASURE_UNITS.items():
            rows.append(
                {
                    "record": n,
                    "dataset": ds,
                    "fault": reg[n]["fault"],
                    "role": role,
                    "path": kind,
                    "quantity": q,
                    "unit": unit,
                    "model": mod[q],
                    "measured": mea[q],
                    "ratio": mod[q] / mea[q],
                }
            )
both = pd.DataFrame(rows)
stored_kind = {ds: rig.sensor.kind for ds, rig in rigs.items()}
# the table of the stored paths of the rigs; the other form's rows in x13_path_forms
table = both[both.path == both.dataset.map(stored_kind)].drop(columns="path").reset_index(drop=True)

# %% [markdown]
# ### Is each model run one draw?
#
# Every record's model case is run beside two twins a hair apart (`sensitivity.check`, notebook
# 15). For a *sensitive* case one run is one draw of many: its measures in the table become the
# mean over 16 members started parts in 10⁹ apart (the same slip and noise draws, one batched call
# per record's rate), with the members' standard deviation (`model_sd`). The rigs' paths were
# fitted on one run of their fit record; where that record is sensitive, the members' spread of
# its own ratio, printed below, is how much the fit depends on the draw.

# %%
checked = pd.concat(checked, ignore_index=True)
ens = pd.concat(
    [
        checked[["record", "sensitivity", "members", q, q + "_sd"]]
        .rename(columns={q: "mean", q + "_sd": "model_sd"})
        .assign(quantity=q)
        for q in cmp.MEASURE_UNITS
    ],
    ignore_index=True,
)
columns = list(table.columns) + ["sensitivity", "single_run", "model_sd", "members", "ratio_sd"]
table = table.merge(ens, on=["record", "quantity"], how="left")
table["single_run"] = table.model  # the one run behind the signals shown
table["model"] = table["mean"]  # the ensemble's mean for a sensitive case, the run itself for a regular one
table["ratio"] = table.model / table.measured
table["ratio_sd"] = table.model_sd / table.measured
table = table[columns]
save_table(table, "x13_model_vs_measured")

# %%
# NBVAL_CHECK_OUTPUT
for ds, g in table.groupby("dataset", sort=False):
    s_rec = sorted(set(g.record[g.sensitivity == "sensitive"]))
    print(
        f"{ds}: {g.record.nunique() - len(s_rec)} of {g.record.nunique()} model cases regular"
        + (f"; sensitive (ensembles of {sv.MEMBERS}): " + ", ".join(r.split("_", 1)[1] for r in s_rec) if s_rec else "")
    )
for r in table[(table.members > 1) & (table.quantity == "env_line")].itertuples():
    print(
        f"  {r.record:28s} envelope line model/measured x{r.ratio:.3g} +- {r.ratio_sd:.2g} (members' SD; "
        f"the run shown: x{r.single_run / r.measured:.3g}){'  <- the fit record' if r.role == 'fit' else ''}"
    )


# %%
def signal_panels(names, title, stem):
    """Per record: waveform, power spectrum and envelope spectrum of measurement and model, overlaid."""
    fig, axes = plt.subplots(len(names), 3, figsize=(12.0, 1.75 * len(names) + 0.9), squeeze=False)
    for row, n in zip(axes, names):
        rec, mod = measured[n], models[n][rigs[reg[n]["dataset"]].sensor.kind]
        ds = reg[n]["dataset"]
        band = cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["band"]
        line = cmp.fault_line_hz(n)
        k = int(waveform_ms * 1e-3 * rec.fs)
        t = np.arange(k) / rec.fs * 1e3
        row[0].plot(t, mod[:k], color=COLORS["model"], lw=0.5, label="model")
        row[0].plot(t, rec.signal[:k], color=COLORS["measured"], lw=0.5, alpha=0.8, label="measured")
        row[0].set_ylabel("acc. [m/s²]")
        for sig, c in ((mod, COLORS["model"]), (rec.signal, COLORS["measured"])):
            f, pxx = sps.welch(sig, rec.fs, nperseg=int(rec.fs / 25))
            sel = f <= min(0.5 * rec.fs, 2.2 * band[1])
            row[1].semilogy(f[sel], pxx[sel], color=c, lw=0.6)
        row[1].axvspan(*band, color="0.9", zorder=0)
        row[1].set_ylabel("PSD [(m/s²)²/Hz]")
        top = 0.0
        for sig, c, a in ((mod, COLORS["model"], 1.0), (rec.signal[: mod.size], COLORS["measured"], 0.85)):
            env = bm.envelope_spectrum(sig, rec.fs, band=band)
            sel = env.freq <= env_fmax
            row[2].plot(env.freq[sel], env.amplitude[sel], color=c, lw=0.7, alpha=a)
            top = max(top, float(env.amplitude[sel].max()))
        row[2].set_ylim(0, 1.25 * top)
        mark_harmonics(
            row[2], line, n=1, fmax=env_fmax, label=bm.LOCATIONS[cmp.FAULT_LOCATION[reg[n]["fault"]]].line_name
        )
        for j in (2, 3):
            row[2].axvline(j * line, color=COLORS["bpfo"], lw=0.8, ls="--", alpha=0.7, zorder=0)
        row[2].set_xlim(0, env_fmax)
        row[2].set_ylabel("env. [m/s²]")
        t_row = table[table.record == n].set_index("quantity")
        role = t_row.role.iloc[0]
        row[2].text(
            1.02,
            0.5,
            f"{n.split('_', 1)[1]} ({role})\n{reg[n]['fault']}"
            + (f", {float(reg[n]['fault_diameter_in']) * 25.4:.2f} mm" if reg[n]["fault_diameter_in"] else "")
            + (f" @{reg[n]['fault_position']}" if reg[n]["fault_position"] else "")
            + (
                f"\n{float(reg[n]['load']) * cmp.LBF:.0f} N ({reg[n]['load']} lbf)"
                if ds == "MFPT"
                else f"\n{rec.shaft_hz * 60:.0f} rpm"
            )
            + f"\nRMS {t_row.loc['rms', 'measured']:.2f} / {t_row.loc['rms', 'model']:.2f}"
            + f"\nkurt. {t_row.loc['kurtosis', 'measured']:.1f} / {t_row.loc['kurtosis', 'model']:.1f}"
            + f"\nline {t_row.loc['env_line', 'measured']:.2g} / {t_row.loc['env_line', 'model']:.2g}"
            + ("\n(model: mean of 16;\ncurves: one run)" if t_row.members.iloc[0] > 1 else ""),
            transform=row[2].transAxes,
            va="center",
            fontsize=7,
        )
    axes[0, 0].set_title(f"waveform, first {waveform_ms:g} ms", fontsize=9)
    axes[0, 1].set_title("power spectrum (grey: band)", fontsize=9)
    axes[0, 2].set_title("envelope spectrum (dashed: 1-3 x fault line)", fontsize=9)
    axes[-1, 0].set_xlabel("time [ms]")
    axes[-1, 1].set_xlabel("frequency [Hz]")
    axes[-1, 2].set_xlabel("frequency [Hz]")
    fig.suptitle(
        title + "   (text: measured / model over the model's length of the record; RMS and line in m/s²)", fontsize=10
    )
    fig.tight_layout(rect=(0, 0, 0.9, 1))
    save_figure(fig, stem)
    plt.show()


signal_panels(
    cwru_shown,
    f"CWRU 6205 drive end, {measured[cwru_shown[0]].fs / 1e3:.0f} kHz: measured (orange) and model (blue) in m/s²",
    "x13_cwru_signals",
)

# %%
signal_panels(
    mfpt_shown,
    f"MFPT NICE bearing, shaft {measured[mfpt_shown[0]].shaft_hz:g} Hz: measured (orange) and model (blue) in m/s²",
    "x13_mfpt_signals",
)

# %% [markdown]
# ## 5. The distance, measured
#
# `ratio` is model over measured. For the records the paths were *not* fitted on (`role` =
# predict): the median and the worst ratio of each quantity (worst: the farthest from 1 on a log
# scale), how many lie within the goal's factor, and the goal itself (`goal_factor`), the envelope line and
# the RMS of CWRU 131-133 (the fit record's fault at the other motor loads: a near test, the others
# are the far ones). Two quantities are weak tests: any two band centroids inside CWRU's band lie
# within its edges' ratio of each other, and a model signal that is only noise has a kurtosis of 3.

# %%
goal_records = ["cwru_131", "cwru_132", "cwru_133"]


def summarise(rows):
    pred = rows[rows.role == "predict"].copy()
    pred["log_distance"] = np.abs(np.log(pred.ratio))
    out = []
    for (ds, q), g in pred.groupby(["dataset", "quantity"], sort=False):
        worst = g.loc[g.log_distance.idxmax()]
        out.append(
            {
                "dataset": ds,
                "quantity": q,
                "records": len(g),
                "median_ratio": float(np.median(g.ratio)),
                "worst_ratio": float(worst.ratio),
                "worst_record": worst.record,
                "within_goal_factor": int((g.log_distance <= math.log(goal_factor)).sum()),
            }
        )
    return pd.DataFrame(out), pred


summary, pred = summarise(table)
save_table(summary, "x13_summary")
# the README's copy (make readme splices it in; a test keeps the two in step)
QUANTITY_NAMES = {
    "rms": "RMS",
    "kurtosis": "kurtosis",
    "env_line": "envelope line at the fault frequency",
    "env_line_2": "envelope line at twice it",
    "resonance_hz": "centroid of the band's power",
}
by_q = summary.set_index(["quantity", "dataset"])
md = ["| quantity | CWRU median | CWRU worst | MFPT median | MFPT worst |", "|---|---|---|---|---|"]
for q, label in QUANTITY_NAMES.items():
    cells = []
    for ds in ("CWRU", "MFPT"):
        r = by_q.loc[(q, ds)]
        worst = r.worst_record.split("_", 1)[1].replace("OuterRaceFault_", "")
        cells += [f"{r.median_ratio:.3g}", f"{r.worst_ratio:.3g} ({worst})"]
    md.append(f"| {label} | " + " | ".join(cells) + " |")
for ds, g in pred.groupby("dataset", sort=False):
    ens_g = g[g.members > 1]
    if len(ens_g):
        md.append(
            f"\n{ds}: {ens_g.record.nunique()} of {g.record.nunique()} predicted cases are sensitive; their ratios are "
            f"means of {int(ens_g.members.max())} ensemble members, whose SD is at most "
            f"{100 * float((ens_g.ratio_sd / ens_g.ratio).max()):.0f} % of the mean."
        )
save_text("\n".join(md) + "\n", "x13_summary.md")
forms = pd.concat([summarise(both[both.path == kind])[0].assign(path=kind) for kind in bs.KINDS], ignore_index=True)
save_table(forms, "x13_path_forms")

# %%
# NBVAL_CHECK_OUTPUT
band_edges = {ds: cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["band"] for ds in rigs}
print("band-centroid ratios cannot exceed: " + ", ".join(f"{ds} {b[1] / b[0]:.3g}" for ds, b in band_edges.items()))
for r in summary.itertuples():
    print(
        f"{r.dataset} {r.quantity:12s} ({r.records} predicted): median ratio {r.median_ratio:8.3g}, worst "
        f"{r.worst_ratio:8.3g} ({r.worst_record}), within x{goal_factor:g}: {r.within_goal_factor}/{r.records}"
    )
goal = pred[pred.record.isin(goal_records) & pred.quantity.isin(["env_line", "rms"])]
print(
    f"goal (CWRU 131-133, envelope line and RMS within x{goal_factor:g}): "
    + ", ".join(f"{r.record.split('_')[1]} {r.quantity} {r.ratio:.2f}" for r in goal.itertuples())
    + f" -> {'met' if (goal.log_distance <= math.log(goal_factor)).all() else 'NOT met'}"
)
by = pred.set_index(["record", "quantity"]).ratio
for label, names in (
    ("out of the load zone (144 at 3:00, 156 at 12:00)", ["cwru_144", "cwru_156"]),
    ("the larger faults (234 outer, 209 inner race, 0.53 mm)", ["cwru_234", "cwru_209"]),
    ("the 0.18 mm inner race (105)", ["cwru_105"]),
):
    print(
        f"{label}: "
        + "; ".join(
            f"{n.split('_')[1]} RMS x{by[n, 'rms']:.2g}, line x{by[n, 'env_line']:.2g}, kurtosis x{by[n, 'kurtosis']:.2g}"
            for n in names
        )
    )

# %%
# NBVAL_CHECK_OUTPUT
print(
    "what the form of the resonance changes (median model/measured ratio of the predicted records; "
    "one run each, also where the summary above uses ensembles):"
)
pivot = forms.pivot_table(index=["dataset", "quantity"], columns="path", values="median_ratio", sort=False)
print(pivot.to_string(float_format=lambda v: f"{v:.3g}"))


# %%
def record_label(n, ds):
    """A record's tick label from the records table: number, fault, size, position, load."""
    e = reg[n]
    lines = [n.split("_", 1)[1].replace("OuterRaceFault_vload_", "vload ").replace("OuterRaceFault_", "OR ")]
    if n == cmp.SENSOR_FITS[cmp.DATASET_RIG[ds]]["record"]:
        lines[0] += " (fit)"
    lines.append(e["fault"].replace(" race", ""))
    lines += [f"{e['fault_diameter_in']} in"] if e["fault_diameter_in"] else []
    lines += [e["fault_position"]] if e["fault_position"] else []
    lines.append(f"{e['load']} {e['load_unit'].split()[0]}")
    return "\n".join(lines)


fig, axes = plt.subplots(
    1, 2, figsize=(12.0, 5.6), gridspec_kw={"width_ratios": [1.2 * len(cwru_records), len(mfpt_records)]}
)
markers = {"rms": "o", "kurtosis": "s", "env_line": "^", "env_line_2": "v", "resonance_hz": "D"}
names_q = {
    "rms": "RMS",
    "kurtosis": "kurtosis",
    "env_line": "envelope line",
    "env_line_2": "2nd envelope line",
    "resonance_hz": "band centroid",
}
for ax, (ds, names) in zip(axes, (("CWRU", cwru_records), ("MFPT", mfpt_records))):
    ax.axhspan(1 / goal_factor, goal_factor, color="C2", alpha=0.12, zorder=0, label=f"within x{goal_factor:g}")
    ax.axhline(1.0, color="0.4", lw=0.8)
    for j, (q, mk) in enumerate(markers.items()):
        g = table[(table.dataset == ds) & (table.quantity == q)].set_index("record").loc[names]
        x = np.arange(len(names)) + (j - 2) * 0.12
        ens = g.members.to_numpy() > 1  # ensemble means (sensitive cases): open markers with the members' SD
        ax.semilogy(x[~ens], g.ratio[~ens], mk, ms=5, ls="none", label=names_q[q], color=f"C{j}")
        ax.errorbar(
            x[ens],
            g.ratio[ens],
            yerr=g.ratio_sd[ens],
            fmt=mk,
            ms=5,
            mfc="white",
            capsize=2,
            color=f"C{j}",
            label=f"{names_q[q]}, ensemble mean ± SD" if ens.any() else None,
        )
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(mticker.LogLocator(numticks=30))
    ax.set_xticks(np.arange(len(names)), [record_label(n, ds) for n in names], fontsize=7, rotation=0)
    ax.set_ylabel("model / measured [-]")
    ax.set_title(
        f"{ds}: model over measurement, record by record"
        + (
            "\n(every MFPT case is sensitive: open markers are means of 16 members;\n"
            "outer-race faults, size and position not published)"
            if ds == "MFPT"
            else "\n(record, fault, size, clock position, motor load)"
        ),
        fontsize=9,
    )
fig.legend(*axes[1].get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=7, frameon=False)
fig.tight_layout(rect=(0, 0.12, 1, 1))
save_figure(fig, "x13_ratios")
plt.show()

# %% [markdown]
# ## Summary
#
# * **Slip** (section 1) smears the raw spectrum's high harmonics of BPFO as a random jitter of the
#   impacts predicts and leaves the envelope line in its bin (numbers printed there); zero slip is
#   the model of the earlier notebooks to the bit (`tests/test_sensor.py`).
# * **The chain** (section 2) adds no state to the paper's equations: the force on the housing is
#   −M ẍ, one resonance turns it into the sensor's acceleration, `resample_poly` brings it to the
#   record's rate, the normal record's noise is added. Driving the housing one way is an
#   approximation whose size section 2 prints: the housing mode moves a small fraction of the
#   contacts' deflection and a few per cent of the rotor's own vibration about it, so feeding it
#   back (a coupled model, which would change the paper's equations) would change the impacts
#   little.
# * **The fit** (section 3) is one resonance per rig on one record, shaped by the peak and scaled by
#   the band's power. Both forms fit the peak alike; they differ away from it, the driven mode
#   passing the high frequencies, the sprung one the low (section 5's last table: the RMS and the
#   kurtosis move most, the envelope lines little). The rigs keep the driven mode: CWRU's sensor is
#   magnet-mounted on the housing the force drives.
# * **The distance** (section 5, `x13_model_vs_measured.csv`), read from the printouts and
#   `x13_ratios`: on CWRU's 0.18 mm records at 6:00 (131-133, the fit record's fault at the other
#   motor loads) the level, the envelope lines and the ringing band carry over, and the goal
#   (`goal_factor`) is met; but that is a near test. The far ones fail, each in a way the model explains:
#   out of the load zone (144, 156) the model's defect is unloaded and its signal is mostly the
#   noise's, while the records show clear BPFO lines (Smith & Randall's moving load zone and
#   looseness); the 0.53 mm faults (234 outer, 209 inner race) come out one to two orders of
#   magnitude too strong, the model's response growing with the defect's size far faster than
#   CWRU's (notebook 09, 197 in `fig17`, shows the same at 0.014 in); the 0.18 mm inner race (105)
#   has the right level and line but a far too impulsive signal. On MFPT the RMS and the lines come
#   within the goal's factor on most records with the energy-matched gain, though the defect size is
#   assumed and the RMS is largely the baseline's noise level (its density is the fault-free
#   record's). Kurtosis goes both ways.
#
# ## References
# * P. G. Kulkarni, A. D. Sahasrabudhe, "A dynamic model of ball bearing for simulating localized defects
#   on outer race using cubic hermite spline", J. Mech. Sci. Technol. (2014), the paper
#   reproduced here (Eq. 10).
# * N. Sawalhi, R. B. Randall, Mech. Syst. Signal Process. 22 (2008) 1924-1951 and 2003-2019
#   (the housing's resonator; slip as a random jitter of the ball positions).
# * W. A. Smith, R. B. Randall, Mech. Syst. Signal Process. 64-65 (2015) 100-131 (CWRU benchmark; 1-2 % slip).
# * J. Antoni, R. B. Randall, J. Vib. Acoust. 125 (2003) 282-289 (jitter of bearing impacts, cyclostationarity).
# * CWRU Bearing Data Center; MFPT Society fault data (see `bearingmodel/tables/records.csv` and docs/data.md).
