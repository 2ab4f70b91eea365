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
# Parameters (papermill):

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
import pandas as pd

import bearingmodel as bm
from bearingmodel.figures import COLORS, save_figure, save_table, stacked_spectra, use_style
from bearingmodel.measures import amplitude_measures

use_style()
rig = bm.load_rig(rig_name)
bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo

# %% [markdown]
# ## 1. One batched run: both depth laws at every width, and the healthy bearing

# %%
widths = np.unique(np.round(np.concatenate([np.arange(width_min_mm, width_max_mm + 1e-9, width_step_mm),
                                            paper_widths_mm]), 6))
cases = [bm.Case(defects=(bm.Defect.from_mm_deg(w, position_deg),), label=f"geometric|{w:g}") for w in widths]
cases += [bm.Case(defects=(bm.Defect.from_mm_deg(w, position_deg, depth_um=fixed_depth_um),), label=f"fixed|{w:g}")
          for w in widths]
cases.append(bm.Case(label="healthy|0"))
res = bm.simulate(rig, cases, t_end=t_end, outputs=("x", "ax")).after(t_discard)
m = amplitude_measures(res, bpfo)
m[["depth_law", "width_mm"]] = m.label.str.split("|", expand=True)
m["width_mm"] = m.width_mm.astype(float)
m["depth_um"] = [c.defects[0].amplitude(rig.bearing) * 1e6 if c.defects else 0.0 for c in cases]
table = m.drop(columns="label")
save_table(table, "fig14_amplitude_vs_size")
healthy = table[table.depth_law == "healthy"].iloc[0]

# %% [markdown]
# ## 2. Spectra for the paper's three sizes (Fig. 14)

# %%
spec = bm.amplitude_spectrum(res.x, res.sample_rate, window="flattop")
labels = [c.label for c in cases]
fig, axes = stacked_spectra(spec.freq, spec.amplitude[[labels.index(f"geometric|{w:g}") for w in paper_widths_mm]],
                            [f"{w:g} mm" for w in paper_widths_mm], bpfo,
                            baselines=spec.amplitude[[-1] * len(paper_widths_mm)], shared_y=False, panel_height=1.6,
                            xlabel="frequency [Hz]   (grey: healthy bearing; each panel has its own scale)",
                            title=f"Spectra of $x$, defect at {position_deg:g}°, {rig.load:g} N, size on the right (Fig. 14)")
save_figure(fig, "fig14_spectra_by_size")
plt.show()

# %% [markdown]
# ## 3. Amplitude against size
#
# Above about 1.1 mm (geometric depth) the pulse is deeper than the rotor's static deflection
# into the loaded ball, and the rotor is thrown off the balls at every pass: the level jumps by an
# order of magnitude, hence the logarithmic axis.

# %%
fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.8))
for ax, col, ylabel in ((axes[0], "x_rms", "RMS of $x$ about its mean [µm]"),
                        (axes[1], "line_1", "line at BPFO in $x$ [µm]")):
    for law, color, name in (("geometric", COLORS["defect"], "depth = geometric drop"),
                             ("fixed", "C0", f"depth fixed at {fixed_depth_um:g} µm")):
        d = table[table.depth_law == law].sort_values("width_mm")
        ax.semilogy(d.width_mm, d[col] * 1e6, "o-", ms=3, color=color, label=name)
    ax.axhline(healthy[col] * 1e6, color=COLORS["healthy"], ls="--", label="healthy bearing")
    for w in paper_widths_mm:
        ax.axvline(w, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("defect width $L$ [mm]")
    ax.set_ylabel(ylabel)
    plain = mticker.FuncFormatter(lambda v, _: f"{v:g}")
    ax.yaxis.set_major_locator(mticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(plain)
    ax.yaxis.set_minor_formatter(mticker.NullFormatter())
axes[0].legend(loc="upper left")
fig.suptitle(f"Vibration against defect size, defect at {position_deg:g}°, {rig.load:g} N (Fig. 14; grey lines: the paper's sizes)",
             fontsize=10)
save_figure(fig, "fig14_amplitude_vs_size")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(f"healthy: x rms {healthy.x_rms * 1e6:.3f} um, BPFO line {healthy.line_1 * 1e6:.3f} um, ax rms {healthy.ax_rms:.2f} m/s^2")
for law in ("geometric", "fixed"):
    d = table[table.depth_law == law].set_index("width_mm")
    for w in paper_widths_mm:
        r = d.loc[w]
        print(f"{law:9s} depth, {w:.1f} mm (depth {r.depth_um:5.1f} um): x rms {r.x_rms * 1e6:7.3f} um, "
              f"BPFO line {r.line_1 * 1e6:7.3f} um, ax rms {r.ax_rms:7.2f} m/s^2")
    inc = np.all(np.diff(d.loc[paper_widths_mm].x_rms.values) > 0)
    mono = np.all(np.diff(d.sort_index().x_rms.values) >= 0)
    print(f"  {law}: RMS rises over the paper's sizes: {bool(inc)}; monotonic over the whole sweep: {bool(mono)}")

# %% [markdown]
# ## Differences from the paper
#
# * **Reproduced:** with either depth law the vibration level rises from 0.5 to 1 to 1.5 mm.
# * The rise is not gradual: with the geometric depth the RMS grows sevenfold from 0.5 to 1 mm
#   (0.29 to 2.0 µm) and tenfold again to 1.5 mm (20 µm), where the rotor loses contact at each
#   pass and the response turns irregular (the spike at 1.25 mm, the broadband 1.5 mm spectrum).
#   The paper's Fig. 14 shows a moderate rise. With a fixed depth only the pulse's duration grows,
#   and the rise is gentler (0.83, 2.0, 3.7 µm) and nearly monotonic.
# * The paper's sizes change the stay instants (Eq. 9d); here the width sets the pulse's angular
#   span directly, which is the same thing (notebook 03).
#
# ## Summary
#
# Larger defects give larger vibration, steeply so once the pulse depth exceeds the ball's
# static deflection. How steeply depends on the depth law, which the paper does not state.
#
# ## References
# * N. Sawalhi, R. B. Randall, Mech. Syst. Signal Process. 22 (2008) 1924-1951 (defect depth and the
#   ball's path through a localized fault).
