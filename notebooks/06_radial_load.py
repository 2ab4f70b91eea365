# %% [markdown]
# # 06 · Effect of the radial load (paper Figs. 12-13, Section 3.3)
#
# The paper loads the bearing from 212 N to 848 N with a 0.5 mm defect at 60° and reports "a
# significant increase in the amplitude level" with load (Figs. 12-13). This notebook sweeps the
# load in 20 N steps in one batched call, for the defective and the healthy bearing, shows the
# spectra at the paper's four loads (Fig. 12) and the amplitude against load (Fig. 13), with the
# defect's own contribution (defective minus healthy) beside the totals.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=06_radial_load P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1
width_mm = 0.5  # defect size of Section 3.3
position_deg = 60.0  # defect position of Section 3.3
load_min_n = 212.0  # Section 3.3 [N]
load_max_n = 848.0  # Section 3.3 [N]
load_step_n = 20.0  # sweep step (the paper used four loads) [N]
spectrum_loads_n = [212.0, 424.0, 636.0, 848.0]  # loads whose spectra Fig. 12 shows [N]
t_end = 2.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped [s]

# %%
import matplotlib.pyplot as plt
import numpy as np

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, measures_table
from bearingmodel.plotting import COLORS, plot_checked, save_figure, save_table, stacked_spectra, use_style

use_style()
rig = bm.load_rig(rig_name)
bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo
K_hertz = bm.bearing_stiffness(rig.bearing)

# %% [markdown]
# ## 1. One batched run: defective and healthy bearing at every load, both readings of K
#
# `bm.sweep` simulates the product of the loads and the two stiffnesses with the defect, and the
# healthy bearing at each of them (`healthy=True`); the cases are indexed by `stiffness`, `load`
# and `defective`, and selected by value below.

# %%
loads = np.unique(np.concatenate([np.arange(load_min_n, load_max_n + 1e-9, load_step_n), spectrum_loads_n]))
ds = bm.sweep(
    rig,
    t_end=t_end,
    t_discard=t_discard,
    defect=bm.Defect.from_mm_deg(width_mm, position_deg),
    healthy=True,
    stiffness={"paper": bm.PAPER_K, "hertz": K_hertz},
    load=loads,
    simulate_kwargs=dict(outputs=("x",)),
)
m = sv.checked_measures(rig, ds, lambda d: amplitude_measures(d, bpfo))
table = measures_table(
    m,
    [
        "defective",
        "stiffness",
        "stiffness_value",
        "load",
    ]
    + [c + s for c in ("x_rms_m", "x_bpfo_line_m", "x_2bpfo_line_m", "x_3bpfo_line_m") for s in ("", "_sd")]
    + ["sensitivity", "growth", "members"],
)
table = table.rename(columns={"stiffness_value": "stiffness_N_per_m1.5", "load": "load_N"})
save_table(table, "fig13_amplitude_vs_load")

# %% [markdown]
# ## 2. Spectra at the paper's loads (Fig. 12, paper K)

# %%
spec = bm.amplitude_spectrum(ds["x"].values, ds.attrs["sample_rate_Hz"], window="flattop")
rows = lambda defective: ds.sel(stiffness="paper", defective=defective).sel(load=spectrum_loads_n)["case_number"].values
fig, axes = stacked_spectra(
    spec.freq,
    spec.amplitude[rows(True)],
    [f"{w:g} N" for w in spectrum_loads_n],
    bpfo,
    baselines=spec.amplitude[rows(False)],
    xlabel="frequency [Hz]   (up: with the defect; down, grey: the healthy bearing at the same load)",
    title=f"Spectra of $x$, {width_mm:g} mm defect at {position_deg:g}°, {rig.shaft_speed_rpm:.0f} rpm, paper K, "
    "load on the right (Fig. 12)",
)
save_figure(fig, "fig12_spectra_by_load")
plt.show()

# %% [markdown]
# ## 3. Amplitude against load (Fig. 13)
#
# Total level (RMS of $x$) of the defective and the healthy bearing, and the defect's share,
# RMS(defective) − RMS(healthy). The peak near 792 N with the paper's K is a resonance: the
# rotor's linearised natural frequency rises with load (notebook 02 prints it at each load) and
# crosses 3xBPFO between 636 and 848 N, where the bearing's own varying compliance
# excites it, defect or not; the nonlinear contact moves the peak of the response a little higher.
# Near the peak the defect detunes the resonance (it changes the contacts' mean stiffness, and so
# moves the natural frequency off 3xBPFO), so its "share" swings negative. With the Hertz
# K the rotor is stiffer and its two sharp peaks (right panel) are other harmonics meeting it.
#
# Filled markers are runs the twin check finds regular (one run each). Open markers are the cases
# it finds sensitive (listed below the figure): each is the mean of its ensemble's members, with a
# bar of ± their SD where that is larger than the marker.

# %%
fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.8))
for ax, kname, title in (
    (axes[0], "paper", "paper K = 1.57e9 N/m$^{1.5}$"),
    (axes[1], "hertz", f"variant: Hertz K = {K_hertz / 1e9:.2f}e9 N/m$^{{1.5}}$"),
):
    d = m.sel(stiffness=kname, defective=True).sortby("load")  # a Dataset over load
    h = m.sel(stiffness=kname, defective=False).sortby("load")
    plot_checked(ax, d["load"], d, "x_rms_m", color=COLORS["defect"], label="defective bearing", scale=1e6)
    plot_checked(ax, h["load"], h, "x_rms_m", marker="s", color=COLORS["healthy"], label="healthy bearing", scale=1e6)
    for t, mk, c, who in ((d, "o", COLORS["defect"], "defective"), (h, "s", COLORS["healthy"], "healthy")):
        sens = t["sensitivity"].values == "sensitive"  # open markers: the ensemble means of sensitive cases
        if sens.any():
            ax.plot(
                t["load"].values[sens],
                t.x_rms_m.values[sens] * 1e6,
                mk,
                ls="none",
                ms=5,
                mfc="white",
                color=c,
                label=f"{who}, sensitive: mean of {int(t.members.values[sens].max())} members",
            )
    ax.plot(
        d["load"],
        (d.x_rms_m.values - h.x_rms_m.values) * 1e6,
        "^-",
        ms=3,
        color="C0",
        label="defect's share (difference)",
    )
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("radial load $W$ [N]")
    ax.set_ylabel("RMS of $x$ about its mean [µm]")
    ax.set_title(title, fontsize=9)
handles = {lab: h for ax in axes for h, lab in zip(*ax.get_legend_handles_labels())}  # both panels' entries, once
first = [lab for lab in handles if "sensitive" not in lab]  # first column: the lines; second: the open markers
labels = first + [lab for lab in handles if lab not in first]
fig.legend([handles[lab] for lab in labels], labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
fig.suptitle(f"Vibration level against radial load, {width_mm:g} mm defect at {position_deg:g}° (Fig. 13)", fontsize=10)
fig.tight_layout(rect=(0, 0.14, 1, 1))
save_figure(fig, "fig13_amplitude_vs_load")
plt.show()

# %%
fig, ax = plt.subplots(figsize=(6.8, 3.8))
for col, name, c in (
    ("x_bpfo_line_m", "BPFO", "C3"),
    ("x_2bpfo_line_m", "2×BPFO", "C0"),
    ("x_3bpfo_line_m", "3×BPFO", "C2"),
):
    d = m.sel(stiffness="paper", defective=True).sortby("load")
    h = m.sel(stiffness="paper", defective=False).sortby("load")
    ax.plot(d["load"], d[col] * 1e6, "o-", ms=3, color=c, label=f"line at {name}, defective")
    ax.plot(h["load"], h[col] * 1e6, ":", color=c, lw=1.0)
ax.set_xlabel("radial load $W$ [N]")
ax.set_ylabel("spectral line amplitude of $x$ [µm]")
ax.set_ylim(0, None)
ax.set_title(
    f"Variant: spectral lines against load, {width_mm:g} mm at {position_deg:g}°, {rig.shaft_speed_rpm:.0f} rpm, "
    "paper K\n(dotted: the healthy bearing's, in the colour of the same line)",
    fontsize=10,
)
ax.legend(loc="upper left")
save_figure(fig, "fig13_amplitude_vs_load_v2")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    sv.report(
        m,
        [
            f"{k} K, {w:g} N, {'defective' if d else 'healthy'}"
            for k, w, d in zip(m["stiffness"].values, m["load"].values, m["defective"].values)
        ],
    )
)
for kname in ("paper", "hertz"):
    d = m.sel(stiffness=kname, defective=True).sortby("load")
    h = m.sel(stiffness=kname, defective=False).sortby("load")
    print(f"{kname} K:")
    for w in spectrum_loads_n:
        dw, hw = d.sel(load=w), h.sel(load=w)
        print(
            f"  W = {w:3.0f} N: x rms defective {float(dw.x_rms_m) * 1e6:.3f} um, healthy {float(hw.x_rms_m) * 1e6:.3f} um, "
            f"BPFO line {float(dw.x_bpfo_line_m) * 1e6:.3f} um (healthy {float(hw.x_bpfo_line_m) * 1e6:.3f})"
        )
    share = (d.x_rms_m.values - h.x_rms_m.values) * 1e6
    print(
        f"  defect's share of the RMS over {load_min_n:g}-{load_max_n:g} N: {share.min():+.3f} to {share.max():+.3f} um; "
        f"largest total at {float(d['load'][int(np.argmax(d.x_rms_m.values))]):g} N"
    )
    print(
        f"  RMS of the defective bearing rises monotonically with load: {bool(np.all(np.diff(d.x_rms_m.values) > 0))}"
    )

# %% [markdown]
# ## Differences from the paper
#
# * **Partly reproduced.** The vibration level rises with load from 212 N to 792 N with the
#   paper's K, but the rise belongs mostly to the healthy bearing (varying compliance) and peaks at
#   the resonance where the natural frequency crosses 3xBPFO; above it the level falls again.
# * **The defect's own contribution is small.** A 0.5 mm defect at 60° has a geometric depth of
#   a few µm (notebook 03), and at 60° the ball carries little load; it changes the RMS by -0.568
#   to +0.268 µm, the extremes at the resonance, and little below it. The paper's "significant
#   increase" is not the defect's in this model.
# * **With the Hertz K** the resonance sits near 5xBPFO and the trend differs (right panel).
#
# ## Summary
#
# Load raises the level mostly through the bearing's varying compliance and the rotor resonance;
# the 0.5 mm defect at 60° adds little. A model whose natural frequency lies near a harmonic of
# BPFO shows load trends set by that resonance, which the paper does not discuss.
#
# ## References
# * C. S. Sunnersjö, J. Sound Vib. 58 (1978) 363-373 (varying compliance).
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., ch. 7 (load distribution).
