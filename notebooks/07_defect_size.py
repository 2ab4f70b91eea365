# %% [markdown]
# # 07 · Effect of the defect size (paper Fig. 14, Section 3.4)
#
# The paper simulates 0.5, 1 and 1.5 mm defects at 424 N by changing the number of stay instants
# (Eq. 9d) and reports that "the amplitude level increases with the increase in defect size"
# (Fig. 14, Conclusion 2). This notebook sweeps the width from 0.1 to 1.6 mm in one batched call,
# with the defect at 0° (the load line, the reference position of Section 3.2; the paper does not
# restate it). Two depth laws are compared, because the paper gives none: the geometric drop of the
# ball into the defect (depth growing with the square of the width, the model's default) and a
# fixed depth, where only the duration of the pulse grows, as the paper's "the shape of the pulse
# remains same but the size varies" can also be read.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=07_defect_size P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1 (424 N)
position_deg = 0.0  # defect position (load line)
width_min_mm = 0.1  # sweep start [mm]
width_max_mm = 1.6  # sweep end [mm]
width_step_mm = 0.05  # sweep step [mm]
paper_widths_mm = [0.5, 1.0, 1.5]  # the sizes of Fig. 14 [mm]
fixed_depth_um = 31.6  # depth of the fixed-depth variant: the geometric drop of 1 mm [um]
t_end = 2.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped [s]

# %%
import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, measures_table
from bearingmodel.plotting import COLORS, SCATTER, plot_checked, save_figure, save_table, stacked_spectra, use_style

use_style()
rig = bm.load_rig(rig_name)
bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo

# %% [markdown]
# ## 1. One batched run: both depth laws at every width, and the healthy bearing
#
# The sweep's `depth` axis holds the two laws by name: `None` (the geometric drop, the model's
# default) and the fixed depth; the cases are indexed by `depth`, `width` and `defective`.

# %%
widths = np.unique(
    np.round(np.concatenate([np.arange(width_min_mm, width_max_mm + 1e-9, width_step_mm), paper_widths_mm]), 6)
)
ds = bm.sweep(
    rig,
    t_end=t_end,
    t_discard=t_discard,
    defect=bm.Defect.from_mm_deg(widths[0], position_deg),
    depth={"geometric": None, "fixed": fixed_depth_um * 1e-6},
    width=widths * 1e-3,
    healthy=True,
    simulate_kwargs=dict(outputs=("x", "ax")),
)
m = sv.checked_measures(rig, ds, lambda d: amplitude_measures(d, bpfo))
reported = ["x_rms_m", "x_bpfo_line_m", "x_2bpfo_line_m", "x_3bpfo_line_m"]
reported += ["ax_rms_m_s2", "ax_bpfo_line_m_s2", "ax_2bpfo_line_m_s2", "ax_3bpfo_line_m_s2"]
table = measures_table(
    m.sel(defective=True),
    ["depth", "width"] + [c + s for c in reported for s in ("", "_sd")] + ["sensitivity", "growth", "members"],
)
table = table.rename(columns={"depth": "depth_law", "width": "width_m"})
table["depth_m"] = ds.sel(defective=True)["defect_amplitude"].values[:, 0]
save_table(table, "fig14_amplitude_vs_size")
healthy = m.sel(defective=False).squeeze()
geometric = m.sel(defective=True, depth="geometric")  # Datasets over width [m]
fixed = m.sel(defective=True, depth="fixed")

# %% [markdown]
# ## 2. Spectra for the paper's three sizes (Fig. 14)
#
# One run each, from the paper's start. The largest size is chaotic (section 3): its panel is one
# member of an ensemble, a typical broadband spectrum whose line heights are one draw; its level is
# reported in section 4 as the ensemble's mean. The healthy bearing is drawn mirrored below each
# panel, on the panel's own scale.

# %%
spec = bm.amplitude_spectrum(ds["x"].values, ds.attrs["sample_rate_Hz"], window="flattop")
shown = (
    ds.sel(defective=True, depth="geometric")
    .sel(width=np.array(paper_widths_mm) * 1e-3, method="nearest")["case_number"]
    .values
)
i_healthy = int(ds.sel(defective=False)["case_number"].item())
g_table = table[table.depth_law == "geometric"].set_index("width_m")
geometric_rows = [g_table.iloc[int(np.argmin(np.abs(g_table.index - w * 1e-3)))] for w in paper_widths_mm]
fig, axes = stacked_spectra(
    spec.freq,
    spec.amplitude[shown],
    [
        f"{w:g} mm" + ("\n(sensitive:\none run)" if r.x_rms_m_sd > SCATTER * r.x_rms_m else "")
        for w, r in zip(paper_widths_mm, geometric_rows)
    ],
    bpfo,
    baselines=spec.amplitude[[i_healthy] * len(paper_widths_mm)],
    shared_y=False,
    panel_height=1.6,
    xlabel="frequency [Hz]   (up: with the defect; down, grey: the healthy bearing; each panel its own scale)",
    title=f"Spectra of $x$, defect at {position_deg:g}°, {rig.load:g} N, size on the right (Fig. 14)",
)
save_figure(fig, "fig14_spectra_by_size")
plt.show()

# %% [markdown]
# ## 3. Is each point one draw? Twin runs, ensembles, other starts
#
# Every case of the sweep was run beside two twins (`bearingmodel.analysis.chaos.check`, notebook 15):
# one started from x0 (1 + 1e-9), one with the cage turned by 1e-9 rad. A case is *sensitive* when
# their distance grows a thousandfold over the run. For a sensitive case every measure above is the
# mean of an ensemble of members started parts in 10⁹ apart (one batched call), reported with the
# members' standard deviation; a regular case keeps its one run. Twins find chaos, not a second
# response that coexists with the first: for that, the geometric-depth sweep is rerun from
# initial displacements of 0 to 20 µm (the paper's start is 1 µm).

# %%
starts_um = [0.0, 0.5, 2.0, 5.0, 10.0, 20.0]
g_cases = [bm.Case(defects=(bm.Defect.from_mm_deg(w, position_deg),), x0=x * 1e-6) for w in widths for x in starts_um]
other = bm.simulate(rig, g_cases, t_end=t_end, outputs=("x",)).after(t_discard)
others = measures_table(amplitude_measures(other, bpfo), ["x_rms_m", "x_bpfo_line_m"]).assign(
    width_m=[c.defects[0].width for c in g_cases], x0_m=[c.x0 for c in g_cases]
)
save_table(others, "x07_other_starts")

# %%
# NBVAL_CHECK_OUTPUT
for law in ("geometric", "fixed"):
    t = table[table.depth_law == law]
    sens = t[t.sensitivity == "sensitive"]
    print(
        f"{law:9s} depth: {len(t) - len(sens)} of {len(t)} widths regular; sensitive at "
        + (", ".join(f"{w * 1e3:.2f}" for w in sens.width_m) + " mm" if len(sens) else "none")
        + (f" ({int(sens.members.iloc[0])} members each)" if len(sens) else "")
    )
    for r in sens.itertuples():
        note = (
            "" if r.x_rms_m_sd > SCATTER * r.x_rms_m else " (the twins drift apart slowly; the members agree: one run)"
        )
        print(
            f"  {r.width_m * 1e3:.2f} mm: x rms {r.x_rms_m * 1e6:.2f} +- {r.x_rms_m_sd * 1e6:.2f} um (members' SD){note}"
        )
g = table[table.depth_law == "geometric"].set_index("width_m")
spread = others.groupby("width_m").x_rms_m.agg(["min", "max"])
regular = g.index[(g.sensitivity == "regular").to_numpy()]  # at a sensitive width the starts scatter anyway
spread = spread[np.isin(spread.index, regular)]
multi = spread[spread["max"] > 1.5 * spread["min"]]
print(
    "geometric depth, regular widths whose starts reach responses more than 1.5x apart: "
    + ", ".join(f"{w * 1e3:.2f} mm ({lo * 1e6:.2f} to {hi * 1e6:.2f} um)" for w, lo, hi in multi.itertuples())
)

# %% [markdown]
# ## 4. Amplitude against size
#
# Once the geometric depth exceeds the static deflection of the most loaded ball (printed below:
# from about 1 mm), the ball on the load line is unloaded completely while it crosses the defect.
# Past that width the response is not always unique. At some widths two responses coexist, and
# which one a run settles on depends on its start (grey dots: other starts, section 3; the widths
# are printed there). That is the
# spike at 1.25 mm: the paper's start lands on the stronger of two responses there. The largest
# widths are sensitive (open markers: ensemble means, bars ± the members' standard deviation). The
# level spans two decades, hence the logarithmic axis.

# %%
fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.2))
for ax, col, ylabel in (
    (axes[0], "x_rms_m", "RMS of $x$ about its mean [µm]"),
    (axes[1], "x_bpfo_line_m", "line at BPFO in $x$ [µm]"),
):
    ax.semilogy(
        others.width_m * 1e3, others[col] * 1e6, ".", ms=3, color="0.6", zorder=1, label="geometric, other starts"
    )
    for law, color, name in (
        ("geometric", COLORS["defect"], "depth = geometric drop"),
        ("fixed", "C0", f"depth fixed at {fixed_depth_um:g} µm"),
    ):
        d = table[table.depth_law == law]
        plot_checked(ax, d.width_m * 1e3, d, col, color=color, label=name, log=True, scale=1e6)
    ax.axhline(float(healthy[col]) * 1e6, color=COLORS["healthy"], ls="--", label="healthy bearing")
    for w in paper_widths_mm:
        ax.axvline(w, color="0.85", lw=0.8, zorder=0)
    ax.set_xlabel("defect width $L$ [mm]   (grey lines: the paper's sizes)")
    ax.set_ylabel(ylabel)
    lo = min(float(healthy[col]), float(table[col].min()), float(others[col].min()))
    hi = max(float(table[col].max()), float(others[col].max()))
    ax.set_ylim(lo / 1.6 * 1e6, hi * 1.6 * 1e6)
    ax.yaxis.set_major_locator(mticker.LogLocator(subs=(1.0, 2.0, 3.0, 5.0), numticks=30))
    ax.yaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(mticker.NullFormatter())
handles, labels = axes[0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
fig.suptitle(f"Vibration against defect size, defect at {position_deg:g}°, {rig.load:g} N (Fig. 14)", fontsize=10)
fig.tight_layout(rect=(0, 0.11, 1, 1))
save_figure(fig, "fig14_amplitude_vs_size")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"healthy: x rms {float(healthy.x_rms_m) * 1e6:.3f} um, BPFO line {float(healthy.x_bpfo_line_m) * 1e6:.3f} um, "
    f"ax rms {float(healthy.ax_rms_m_s2):.2f} m/s^2"
)
for law in ("geometric", "fixed"):
    d = table[table.depth_law == law].set_index("width_m")
    for w in paper_widths_mm:
        r = d.iloc[int(np.argmin(np.abs(d.index - w * 1e-3)))]
        pm = f" +- {r.x_rms_m_sd * 1e6:.3f} (mean of {r.members})" if r.members > 1 else " (regular)"
        print(
            f"{law:9s} depth, {w:.1f} mm (depth {r.depth_m * 1e6:5.1f} um): x rms {r.x_rms_m * 1e6:7.3f}{pm} um, "
            f"BPFO line {r.x_bpfo_line_m * 1e6:7.3f} um, ax rms {r.ax_rms_m_s2:7.2f} m/s^2"
        )
    paper_rms = [d.x_rms_m.values[int(np.argmin(np.abs(d.index - w * 1e-3)))] for w in paper_widths_mm]
    inc = np.all(np.diff(paper_rms) > 0)
    mono = np.all(np.diff(d.sort_index().x_rms_m.values) >= 0)
    print(f"  {law}: RMS rises over the paper's sizes: {bool(inc)}; monotonic over the whole sweep: {bool(mono)}")
eq = bm.static_equilibrium(rig.bearing, rig.load)
w_eq = next(
    w for w in np.linspace(0.1e-3, 2e-3, 1901) if bm.geometric_depth(rig.bearing.ball_diameter, w) >= eq.delta_max
)
print(
    f"static deflection of the ball on the load line {eq.delta_max * 1e6:.1f} um at {rig.load:g} N: "
    f"the geometric depth reaches it at {w_eq * 1e3:.2f} mm"
)
g = table[table.depth_law == "geometric"].sort_values("width_m")
jump = g.x_rms_m.values[1:] / g.x_rms_m.values[:-1]
print(
    "geometric depth, widths where the RMS changes more than twofold from the previous width: "
    + ", ".join(f"{w * 1e3:.2f} mm (x{j:.1f})" for w, j in zip(g.width_m.values[1:], jump) if j > 2 or j < 0.5)
)

# %% [markdown]
# ## Differences from the paper
#
# * **Reproduced:** with either depth law the vibration level rises from 0.5 to 1 to 1.5 mm.
# * The rise is not gradual (the levels are printed above). With the geometric depth the RMS grows
#   several times from 0.5 to 1 mm and by an order of magnitude again to 1.5 mm. Once the depth
#   exceeds the static deflection of the loaded ball, the ball loses contact inside the defect and
#   the response is no longer unique: two responses coexist at some widths (the spike at 1.25 mm is
#   the paper's start landing on the stronger one), and the largest widths, 1.5 mm among them, are
#   chaotic, so their levels are ensemble means with a spread. The paper's Fig. 14 shows a moderate
#   rise. With a fixed depth only the pulse's duration grows, and the rise is gentler and nearly
#   monotonic.
# * The paper's sizes change the stay instants (Eq. 9d); here the width sets the pulse's angular
#   span directly, which is the same thing (notebook 03).
#
# ## Summary
#
# Larger defects give larger vibration, steeply so once the pulse depth exceeds the ball's
# static deflection. How steeply depends on the depth law, which the paper does not state. Past
# that width one run is one draw: the model is multistable and, for the largest defects, chaotic.
#
# ## References
# * N. Sawalhi, R. B. Randall, Mech. Syst. Signal Process. 22 (2008) 1924-1951 (defect depth and the
#   ball's path through a localized fault).
