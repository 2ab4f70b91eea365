# %% [markdown]
# # 08 · Two defects on the outer race (paper Fig. 15, Section 3.5)
#
# The paper adds a second 1 mm defect "at 180° to the existing defect" at 424 N and concludes that
# "the vibration amplitude is almost doubled in case of two defects 180° apart as compared to a
# single defect" (Fig. 15, Conclusion 2). This notebook runs that configuration beside the single
# defect, and then asks when two defects do double the vibration, by sweeping their separation
# in one batched call: the pair placed symmetrically about the load line, and the pair with one
# defect kept at 0°.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=08_two_defects P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1 (424 N)
width_mm = 1.0  # defect size of Section 3.5
first_deg = 0.0  # the existing defect (load line)
second_deg = 180.0  # the added defect (Section 3.5)
separation_step_deg = 5.0  # separation sweep step [deg]
t_end = 2.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped [s]

# %%
import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, measures_table
from bearingmodel.plotting import COLORS, mark_harmonics, save_figure, save_table, use_style

use_style()
rig = bm.load_rig(rig_name)
bpfo = bm.defect_frequencies(rig.bearing, rig.shaft_speed).bpfo
D = lambda deg: bm.Defect.from_mm_deg(width_mm, deg)

# %% [markdown]
# ## 1. The paper's configuration and the separation sweeps (one batched call)
#
# Pairs of defects are not a grid over one defect's fields, so the cases are written out and the
# Dataset of `to_xarray` is indexed by two coordinates added here, `configuration` and
# `separation_deg`.

# %%
seps = np.arange(separation_step_deg, 180.0 + 1e-9, separation_step_deg)
configs = [
    ("healthy", np.nan, ()),
    ("one", np.nan, (D(first_deg),)),
    ("paper pair", second_deg - first_deg, (D(first_deg), D(second_deg))),
]
configs += [("symmetric", s, (D(-s / 2), D(s / 2))) for s in seps]
configs += [("from 0", s, (D(first_deg), D(first_deg + s))) for s in seps]
res = bm.simulate(rig, [bm.Case(defects=d) for _, _, d in configs], t_end=t_end, outputs=("x",)).after(t_discard)
ds = res.to_xarray().assign_coords(
    configuration=("case", [c for c, _, _ in configs]), separation_deg=("case", [s for _, s, _ in configs])
)
ds = ds.set_xindex(["configuration", "separation_deg"])
m = sv.checked_measures(rig, ds, lambda d: amplitude_measures(d, bpfo))
cols = ["x_rms_m", "x_bpfo_line_m", "x_2bpfo_line_m", "x_3bpfo_line_m"]
save_table(
    measures_table(
        m,
        ["configuration", "separation_deg"]
        + [c + s for c in cols for s in ("", "_sd")]
        + ["sensitivity", "growth", "members"],
    ),
    "fig15_two_defects",
)
one = m.sel(configuration="one").squeeze()
pair = m.sel(configuration="paper pair").squeeze()

# %% [markdown]
# ## 2. Spectra: one defect and the paper's pair (Fig. 15)

# %%
spec = bm.amplitude_spectrum(ds["x"].values, ds.attrs["sample_rate_Hz"], window="flattop")
band = spec.freq <= 1000
row = lambda config: int(ds.sel(configuration=config)["case_number"].item())
fig, ax = plt.subplots(figsize=(7.5, 3.8))
ax.plot(
    spec.freq[band],
    spec.amplitude[row("one"), band] * 1e6,
    color=COLORS["defect"],
    lw=1.6,
    label=f"one defect at {first_deg:g}°",
)
ax.plot(
    spec.freq[band],
    spec.amplitude[row("paper pair"), band] * 1e6,
    color="C0",
    lw=0.9,
    ls="--",
    label=f"two defects, {first_deg:g}° and {second_deg:g}°",
)
ax.fill_between(
    spec.freq[band],
    -spec.amplitude[row("healthy"), band] * 1e6,
    0,
    color=COLORS["healthy"],
    lw=0,
    label="healthy (mirrored below)",
)
ax.axhline(0, color="k", lw=0.5)
ax.yaxis.set_major_formatter(mticker.FuncFormatter(lambda v, _: f"{abs(v):g}"))
ax.set_xlim(0, 1000)
top = 1.15 * float(spec.amplitude[row("one"), band].max()) * 1e6
ax.set_ylim(-1.6 * float(spec.amplitude[row("healthy"), band].max()) * 1e6, top)
mark_harmonics(ax, bpfo, n=6, fmax=1000)
ax.set_xlabel("frequency [Hz]")
ax.set_ylabel("amplitude of $x$ [µm]")
two_one = float(pair.x_rms_m / one.x_rms_m)
line_ratio = float(pair.x_bpfo_line_m / one.x_bpfo_line_m)
ax.set_title(
    f"Spectra of $x$, {width_mm:g} mm defects, {rig.load:g} N (Fig. 15): the two curves coincide,\n"
    f"two defects / one: RMS x{two_one:.3f}, line at BPFO x{line_ratio:.3f} (the paper: almost doubled)",
    fontsize=9,
    loc="left",
)
ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
save_figure(fig, "fig15_two_defects")
plt.show()

# %% [markdown]
# The two spectra coincide: with 20 µm clearance the static load zone at 424 N spans ±66°, and a
# defect is felt out to ±90° (notebook 05), and a defect at 180° is struck by balls that carry no load. In this model a
# second defect diametrically opposite the load changes nothing.
#
# ## 3. When do two defects double the vibration?

# %%
fig, ax = plt.subplots(figsize=(7.5, 4.6))
for config, color, name in (
    ("symmetric", "C0", "pair at ±s/2 about the load line"),
    ("from 0", "C2", "one at 0°, one at s"),
):
    d = m.sel(configuration=config)  # a Dataset over separation_deg
    ax.plot(d["separation_deg"], d.x_rms_m / float(one.x_rms_m), "o-", ms=3, color=color, label=name)
ax.axhline(1, color=COLORS["defect"], lw=0.8, label="one defect at 0°")
ax.axhline(2, color="k", lw=0.8, ls="--", label="double")
strong = m.sel(configuration="symmetric")
strong = strong.where(strong.x_rms_m / float(one.x_rms_m) > 2.0, drop=True)
ax.plot(
    strong["separation_deg"],
    strong.x_rms_m / float(one.x_rms_m),
    "o",
    ms=9,
    mfc="none",
    color="C1",
    label="second response (notebook 15)",
)
ax.plot(
    [second_deg - first_deg],
    [float(pair.x_rms_m / one.x_rms_m)],
    "s",
    color="k",
    ms=7,
    mfc="none",
    label="paper's pair (0°, 180°)",
)
spacing = 360 / rig.bearing.n_balls
for k in range(1, 5):
    ax.axvline(k * spacing, color="0.8", lw=0.8, zorder=0)
ax.set_xlabel("separation $s$ of the two defects [deg]   (grey: multiples of the ball spacing, 40°)")
ax.set_ylabel("RMS of $x$, relative to one defect [–]")
ax.set_xlim(0, 182)
ax.set_ylim(0, None)
ax.set_title(f"Two {width_mm:g} mm defects against their separation, {rig.load:g} N")
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.17), ncol=3, fontsize=8, frameon=False)
fig.tight_layout()
save_figure(fig, "x08_separation_sweep")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(sv.report(m))
x1, l1 = float(one.x_rms_m), float(one.x_bpfo_line_m)
x2, l2 = float(pair.x_rms_m), float(pair.x_bpfo_line_m)
print(f"one defect at {first_deg:g} deg: x rms {x1 * 1e6:.3f} um, BPFO line {l1 * 1e6:.3f} um")
print(
    f"pair at {first_deg:g} and {second_deg:g} deg: x rms {x2 * 1e6:.3f} um (ratio {x2 / x1:.3f}), "
    f"BPFO line {l2 * 1e6:.3f} um (ratio {l2 / l1:.3f})"
)
for prefix in ("symmetric", "from 0"):
    r = m.sel(configuration=prefix).x_rms_m.values / x1
    i = int(np.argmax(r))
    near = lambda s0, r=r: " ".join(
        f"{r[np.isclose(seps, s0 + k)][0]:.2f}" for k in (-separation_step_deg, separation_step_deg)
    )
    print(f"{prefix:9s}: ratios beside 40 deg {near(40)}, beside 55 deg {near(55)}")
    print(
        f"{prefix:9s}: largest ratio {r[i]:.2f} at s = {seps[i]:g} deg; ratio at s = 40 deg {r[np.isclose(seps, 40)][0]:.2f}; "
        f"ratio >= 1.8 for s in {', '.join(f'{s:g}' for s in seps[r >= 1.8]) or 'none'} deg"
    )

# %% [markdown]
# ## Differences from the paper
#
# * **Not reproduced:** two defects 180° apart give the same vibration as one (ratio 1.000); the
#   paper reports "almost doubled". A defect at 180° lies outside the load zone of a radially
#   loaded bearing with clearance, where the balls carry no load. The paper's doubling would need
#   both defects loaded: a load zone of 360° (no clearance and a preload, or a rotating load),
#   which its model with 20 µm clearance does not have.
# * Two defects inside the load zone can add up, and far beyond double: placed symmetrically
#   about the load line 40° apart (one ball spacing, so two loaded balls strike them at the same
#   instant) or 55° apart, the level is eight times that of one defect, because the coinciding
#   pulses throw the rotor off the balls. The neighbouring separations, 5° away, give 0.71-1.05.
#   Notebook 15 sweeps them at finer steps and from other starts: the strong response is a second
#   one that coexists with the ordinary one, reached from the paper's start at these separations
#   and from few other starts, isolated points rather than windows (circled in the figure). With one defect kept at 0° the
#   ratio stays at or below 1.70 and never reaches double.
#
# ## Summary
#
# Whether two defects double the vibration depends on both being inside the load zone and on how
# their separation compares with the ball spacing; 180° apart, the second defect is silent.
#
# ## References
# * V. N. Patel, N. Tandon, R. K. Pandey, J. Tribol. 132 (2010) 041101 (single and multiple race defects).
