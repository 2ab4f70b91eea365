# %% [markdown]
# # 05 · Effect of the defect's angular position (paper Figs. 10-11, Section 3.2)
#
# The paper moves a 1 mm defect around the outer race at 424 N and reports that the vibration is
# largest with the defect at 0°, "just below the load", and falls as the defect moves away
# (Figs. 10-11, Conclusion 2). This notebook sweeps the position all the way round in 5° steps in
# one batched call of Eqs. (10)-(11), shows the spectra at the paper's kind of positions (Fig. 10),
# and the amplitude against position (Fig. 11) under two definitions of "amplitude", which the
# paper does not define.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=05_defect_position P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1 (424 N, 2400 rpm)
width_mm = 1.0  # defect size of Section 3.2
step_deg = 5.0  # position sweep step (the paper used a few positions)
spectrum_positions_deg = [0.0, 30.0, 60.0, 90.0, 180.0]  # positions whose spectra Fig. 10 shows
t_end = 2.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped before every measure [s]

# %%
import matplotlib.pyplot as plt
import numpy as np

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, measures_table
from bearingmodel.plotting import COLORS, save_figure, save_table, stacked_spectra, use_style

use_style()
rig = bm.load_rig(rig_name)
bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo

# %% [markdown]
# ## 1. One batched run over all positions
#
# `bm.sweep` builds one case per position (72) plus the healthy bearing as the baseline, runs them
# in one call and returns an `xarray.Dataset` whose cases are indexed by the swept position and by
# `defective`, so the cells below select by value. The amplitude measures use the second simulated
# second, after the start-up transient has decayed.

# %%
positions = np.arange(0.0, 360.0, step_deg)
ds = bm.sweep(
    rig,
    t_end=t_end,
    t_discard=t_discard,
    defect=bm.Defect.from_mm_deg(width_mm, 0.0),
    position=np.radians(positions),
    healthy=True,
    simulate_kwargs=dict(outputs=("x",)),
)
m = sv.checked_measures(rig, ds, lambda d: amplitude_measures(d, bpfo))
defective, healthy = m.sel(defective=True), m.sel(defective=False).squeeze()  # over position; one case
cols = ["x_rms_m", "x_bpfo_line_m", "x_2bpfo_line_m", "x_3bpfo_line_m"]
table = measures_table(defective, [c + s for c in cols for s in ("", "_sd")] + ["sensitivity", "growth", "members"])
table.insert(0, "position_deg", positions)
save_table(table, "fig11_amplitude_vs_position")
spec = bm.amplitude_spectrum(ds["x"].values, ds.attrs["sample_rate_Hz"], window="flattop")

# %% [markdown]
# ## 2. Spectra for several positions (Fig. 10)

# %%
shown = [int(np.argmin(np.abs(positions - p))) for p in spectrum_positions_deg]  # cases 0..71: the positions
i_healthy = int(ds.sel(defective=False)["case_number"].item())
fig, axes = stacked_spectra(
    spec.freq,
    spec.amplitude[shown],
    [f"{positions[i]:g}°" for i in shown],
    bpfo,
    baselines=spec.amplitude[[i_healthy] * len(shown)],
    xlabel="frequency [Hz]   (up: with the defect; down, grey: the healthy bearing)",
    title=f"Spectra of $x$, {width_mm:g} mm defect at the position on the right, {rig.load:g} N, "
    f"{rig.shaft_speed_rpm:.0f} rpm (Fig. 10)",
)
save_figure(fig, "fig10_spectra_by_position")
plt.show()

# %% [markdown]
# ## 3. Amplitude against position (Fig. 11)
#
# **What "amplitude" means is a choice** (`bearingmodel.analysis.measures`). The primary measure here is the RMS of the rotor
# displacement $x$ about its mean, the overall vibration level, which does not depend on how the
# spectrum is windowed. The variant (`fig11_amplitude_vs_position_v2`) plots the spectral lines at
# BPFO, 2xBPFO and 3xBPFO. The two tell different stories: the RMS falls monotonically away from
# the load line, the BPFO line does not (the defect's BPFO component adds to the healthy bearing's
# varying-compliance line with a phase that turns with the position).

# %%
fig, ax = plt.subplots(figsize=(6.8, 3.8))
signed = np.where(positions > 180, positions - 360, positions)
order = np.argsort(signed)
ax.plot(
    signed[order],
    table.x_rms_m.values[order] * 1e6,
    "o-",
    ms=3,
    color=COLORS["defect"],
    label=f"{width_mm:g} mm defect",
)
ax.axhline(float(healthy.x_rms_m) * 1e6, color=COLORS["healthy"], ls="--", label="healthy bearing")
ax.set_xlim(-180, 180)
ax.set_xticks(range(-180, 181, 30))
ax.set_ylim(0, None)
ax.set_xlabel("defect position from the load line [deg]")
ax.set_ylabel("RMS of $x$ about its mean [µm]")
ax.set_title(
    f"Vibration level against defect position, {width_mm:g} mm, {rig.load:g} N, {rig.shaft_speed_rpm:.0f} rpm (Fig. 11)",
    fontsize=10,
)
ax.legend(loc="upper right")
save_figure(fig, "fig11_amplitude_vs_position")
plt.show()

fig, ax = plt.subplots(figsize=(6.8, 3.8))
for col, name, c in (
    ("x_bpfo_line_m", "BPFO", "C3"),
    ("x_2bpfo_line_m", "2×BPFO", "C0"),
    ("x_3bpfo_line_m", "3×BPFO", "C2"),
):
    ax.plot(signed[order], table[col].values[order] * 1e6, "o-", ms=3, color=c, label=f"line at {name}")
    ax.axhline(float(healthy[col]) * 1e6, color=c, ls=":", lw=0.8)
ax.set_xlim(-180, 180)
ax.set_xticks(range(-180, 181, 30))
ax.set_ylim(0, None)
ax.set_xlabel("defect position from the load line [deg]")
ax.set_ylabel("spectral line amplitude of $x$ [µm]")
ax.set_title(
    f"Variant: spectral lines against defect position, {width_mm:g} mm, {rig.load:g} N, "
    f"{rig.shaft_speed_rpm:.0f} rpm\n(dotted: the healthy bearing's, in the colour of the same line)",
    fontsize=10,
)
ax.legend(loc="upper right")
save_figure(fig, "fig11_amplitude_vs_position_v2")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    sv.report(
        m, [f"{p:g} deg" if d else "healthy" for p, d in zip(np.degrees(m["position"].values), m["defective"].values)]
    )
)
um = table.assign(**{c[:-2] + "_um": table[c] * 1e6 for c in table.columns if c.endswith("_m")})  # for printing
print(f"healthy: x rms {float(healthy.x_rms_m) * 1e6:.3f} um, BPFO line {float(healthy.x_bpfo_line_m) * 1e6:.3f} um")
for p in (0, 15, 30, 45, 60, 75, 90, 180):  # or the nearest position of the sweep
    r = um.iloc[int(np.argmin(np.abs(um.position_deg - p)))]
    print(
        f"defect at {r.position_deg:3.0f} deg: x rms {r.x_rms_um:.3f} um, lines BPFO {r.x_bpfo_line_um:.3f}, "
        f"2xBPFO {r.x_2bpfo_line_um:.3f}, 3xBPFO {r.x_3bpfo_line_um:.3f} um"
    )
eq = bm.static_equilibrium(rig.bearing, rig.load)
print(
    f"static load zone (balls loaded where cos psi > gamma/delta_r): +-{np.degrees(np.arccos(rig.bearing.clearance / eq.delta_r)):.0f} deg"
)
signed_pos = np.where(table.position_deg > 180, table.position_deg - 360, table.position_deg)
felt = np.abs(signed_pos[um.x_rms_um.values > 1.01 * float(healthy.x_rms_m) * 1e6])
print(f"the defect changes the RMS by more than 1 % for positions within +-{felt.max():g} deg")
i_max = int(um.x_rms_um.idxmax())
print(f"largest RMS: {um.x_rms_um[i_max]:.3f} um with the entry edge at {um.position_deg[i_max]:g} deg")
after = um[(um.position_deg >= um.position_deg[i_max]) & (um.position_deg <= 90)].x_rms_um.values
before = um[(um.position_deg >= 270)].x_rms_um.values
print(
    "RMS falls monotonically from its maximum to 90 deg and from 355 to 270 deg:",
    bool(np.all(np.diff(after) <= 0) and np.all(np.diff(before) >= 0)),
)
bp_first = um[(um.position_deg <= 90)].x_bpfo_line_um.values
print("BPFO line falls monotonically from 0 to 90 deg:", bool(np.all(np.diff(bp_first) <= 0)))

# %% [markdown]
# ## Differences from the paper
#
# * **Reproduced, for the overall level:** the RMS of the displacement is largest with the defect
#   on the load line (2.017 µm with its entry edge at 5°, 2.005 µm at 0°: eight times the healthy
#   0.254 µm) and falls monotonically away from it on both sides.
# * **Not reproduced, for the BPFO line:** its amplitude is not largest at 0° alone and not
#   monotonic (0.772 µm at 0°, 0.371 at 15°, 0.687 at 45°, 0.130 at 60°); with the paper's K the
#   largest line is 3xBPFO at every position in the load zone (notebook 04).
# * **Outside the load zone** the defect changes nothing: the response equals the healthy
#   bearing's. At 424 N and 20 µm clearance the static load zone spans ±66°; the rotor's motion
#   and the pulse (which presses the ball at entry) extend the defect's reach to ±90° (RMS changed
#   by more than 1 %, printed above). The paper's Fig. 11 shows a gradual fall; with clearance the
#   model gives a load zone with an edge.
# * Positions are those of the defect's entry edge (notebook 03).
#
# ## Summary
#
# The defect shows only inside the load zone; there the vibration level falls from its maximum on
# the load line to the healthy level near ±90°. Which spectral line carries the change depends on
# the rotor's resonance, not on the position.
#
# ## References
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., ch. 7 (load zone with clearance).
# * C. S. Sunnersjö, J. Sound Vib. 58 (1978) 363-373 (varying compliance, the healthy BPFO line).
