# %% [markdown]
# # 15 · Where the model is chaotic: a map of its sensitivity, and the two-defect peaks under ensembles
#
# Every result of this repository rebuilds to the bit, which hides a fact: in some regimes the
# model is chaotic, and a single run's amplitude is then one draw from a distribution. This
# notebook maps where that happens at the paper's rig, and reruns one study on a finer grid with
# ensembles: the separation sweep of two defects (notebook 08), whose peaks were single points on
# a 5° grid.
#
# 1. the check, on systems whose answer is known (`bearingmodel.analysis.chaos`);
# 2. the map: the largest Lyapunov exponent over defect size, position, load and clearance, for the
#    paper's K and the Hertz K, with the paper's studies marked;
# 3. the two-defect peaks, at 1° steps, each point the mean of an ensemble with its standard error.
#
# A separate notebook rather than a section of 04: the map runs over the studies of notebooks 05
# to 08, and the ensembles reuse their cases. The studies themselves check every run behind their
# numbers with the cheaper twin test (`sensitivity.check`, batched) and report a sensitive case as
# an ensemble mean with its spread (`sensitivity.checked_measures`); the claims table (notebook 10)
# says for each number which it is.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=15_sensitivity P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
width_mm = 1.0  # the defect of the position, load and clearance maps [mm]
sizes_mm = [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]
positions_deg = [0.0, 30.0, 60.0, 90.0]
loads_n = [212.0, 424.0, 636.0, 848.0]
clearances_um = [0.0, 10.0, 20.0, 40.0]
t_settle = 0.5  # settling before the Lyapunov estimate [s]
segment = 0.02  # Benettin's renormalisation interval [s] (about 3 ball passes)
n_segments = 30
separations_deg = list(range(30, 66))  # the fine sweep [deg], symmetric pairs about the load line
members = 6  # ensemble members per separation (initial displacement x0 (1 + 1e-9 k / n))
zoom_half_deg = 1.0  # then each peak at 0.1 deg steps, +- this [deg]
t_end = 2.0  # the sweep's simulated time [s], as notebook 08
t_discard = 1.0

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.plotting import COLORS, save_figure, save_table, use_style

use_style()
rig = bm.load_rig("kulkarni2014")
K = {"paper K": bm.PAPER_K, "Hertz K": bm.bearing_stiffness(rig.bearing)}

# %% [markdown]
# ## 1. The check on known systems
#
# The healthy rig has a periodic response that attracts its neighbours. They approach it at the
# linear rotor's decay rate C/(2M), so its largest exponent must be that rate, negative. The
# paper's 1.5 mm case scatters: runs whose initial displacement differs in its twelfth digit end at
# different levels (notebook 07 reports its ensemble). Ueda's
# Duffing oscillator and a damped linear oscillator are checked in `tests/test_sensitivity.py`:
# the first against its published exponent, the second against its closed form.

# %%
healthy = sv.lyapunov(rig, bm.Case(), t_settle=t_settle, segment=segment, n_segments=n_segments)
big = sv.lyapunov(
    rig, bm.Case(defects=(bm.Defect.from_mm_deg(1.5, 0.0),)), t_settle=t_settle, segment=segment, n_segments=n_segments
)

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"healthy rig: {healthy['rate']:.1f} +- {healthy['stderr']:.1f} 1/s ({healthy['verdict']}); "
    f"C/(2M) = {rig.damping / (2 * rig.mass):.1f} 1/s"
)
print(f"1.5 mm at 0 deg, paper K: {big['rate']:.1f} +- {big['stderr']:.1f} 1/s ({big['verdict']})")

# %% [markdown]
# ## 2. The map
#
# One Lyapunov estimate per case (Benettin's method, `sensitivity.lyapunov`). The case settles
# first, then the twins are followed for `n_segments` renormalisation intervals. A case is
# *sensitive* when its exponent lies more than three standard errors above zero, *regular* when
# it lies more than three below, and *marginal* otherwise. The standard error treats correlated
# segments as independent, so it is a lower bound, and verdicts near zero are soft (the end of this
# section reruns the size map at half the step and with RK4). Each point
# starts from the paper's initial state, so it describes the attractor reached from there.
# Section 3 shows that this can matter. The paper's studies are marked where a map runs the
# paper's cases: defect sizes 0.5, 1.0 and 1.5 mm (its Fig. 14), positions 0-90° (Figs. 10-11,
# 1 mm), its clearance of 20 µm and its load of Table 1. The load map runs the 1 mm defect at 0°;
# the paper's load study (notebook 06) used 0.5 mm at 60°, which the map does not run.

# %%
grids = {
    "defect size [mm]": [(s, dict(defects=(bm.Defect.from_mm_deg(s, 0.0),))) for s in sizes_mm],
    "defect position [deg]": [(p, dict(defects=(bm.Defect.from_mm_deg(width_mm, p),))) for p in positions_deg],
    "radial load [N]": [(w, dict(load=w, defects=(bm.Defect.from_mm_deg(width_mm, 0.0),))) for w in loads_n],
    "clearance [µm]": [
        (c, dict(clearance=c * 1e-6, defects=(bm.Defect.from_mm_deg(width_mm, 0.0),))) for c in clearances_um
    ],
}
rows = []
for axis, points in grids.items():
    for kname, kval in K.items():
        for value, fields in points:
            r = sv.lyapunov(
                rig, bm.Case(**fields), t_settle=t_settle, segment=segment, n_segments=n_segments, stiffness=kval
            )
            rows.append(
                {
                    "axis": axis,
                    "value": value,
                    "stiffness": kname,
                    "lyapunov_1_s": r["rate"],
                    "stderr_1_s": r["stderr"],
                    "verdict": r["verdict"],
                }
            )
lyap = pd.DataFrame(rows)
save_table(lyap, "x15_lyapunov")

# %%
# NBVAL_CHECK_OUTPUT
for (axis, kname), g in lyap.groupby(["axis", "stiffness"], sort=False):
    sens = g[g.verdict == "sensitive"]
    marg = g[g.verdict == "marginal"]
    print(
        f"{axis:22s} {kname:8s}: sensitive at "
        + (", ".join(f"{v:g}" for v in sens.value) if len(sens) else "none")
        + ("; marginal at " + ", ".join(f"{v:g}" for v in marg.value) if len(marg) else "")
    )

# %%
paper_points = {
    "defect size [mm]": [0.5, 1.0, 1.5],
    "defect position [deg]": positions_deg,
    "radial load [N]": [rig.load],  # Table 1's load (the paper's load study is another defect, 0.5 mm at 60 deg)
    "clearance [µm]": [20.0],
}
fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.6), sharey=True)
axes = axes.ravel()
for ax, (axis, g) in zip(axes, lyap.groupby("axis", sort=False)):
    for (kname, h), c in zip(g.groupby("stiffness", sort=False), ("C0", "C3")):
        ax.errorbar(
            h.value, h.lyapunov_1_s, yerr=3 * h.stderr_1_s, marker="o", ms=4, capsize=2, color=c, lw=0.8, label=kname
        )
    ax.axhline(0.0, color="k", lw=0.8)
    ax.axhline(-rig.damping / (2 * rig.mass), color="0.5", lw=0.8, ls=":", label="−C/2M (a regular orbit)")
    for i, v in enumerate(paper_points[axis]):
        ax.axvline(v, color="0.85", lw=3, zorder=0, label="the paper's cases" if i == 0 else None)
    ax.set_xlabel(axis)
    ax.set_title(axis.split(" [")[0], fontsize=9)
axes[0].set_ylabel("largest Lyapunov exponent [1/s]")
fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=4, frameon=False)
axes[2].set_ylabel("largest Lyapunov exponent [1/s]")
fig.suptitle(
    f"Where the model is chaotic (exponent > 0), {rig.bearing.name}, {rig.shaft_speed_rpm:.0f} rpm; 1 mm at 0°, "
    f"{rig.load:g} N, {rig.bearing.clearance * 1e6:g} µm clearance unless varied\n"
    "(bars: 3 standard errors, a lower bound; −C/2M: the exponent of a regular orbit whose small perturbations oscillate)",
    fontsize=9,
)
fig.tight_layout(rect=(0, 0.05, 1, 1))
save_figure(fig, "x15_sensitivity_map")
plt.show()

# %% [markdown]
# ### Do the verdicts depend on the integrator?
#
# A verdict near zero is soft, and the step and the integrator are choices of this model, not of
# the bearing. The size map with the paper's K is rerun at half the paper's step and with RK4 at
# the paper's step; the table `x15_robustness.csv` has every exponent.

# %%
variants = {"semi-implicit, dt": {}, "semi-implicit, dt/2": {"dt": bm.PAPER_DT / 2}, "rk4, dt": {"integrator": "rk4"}}
rob = []
for vname, kw in variants.items():
    for s in sizes_mm:
        r = sv.lyapunov(
            rig,
            bm.Case(defects=(bm.Defect.from_mm_deg(s, 0.0),)),
            t_settle=t_settle,
            segment=segment,
            n_segments=n_segments,
            **kw,
        )
        rob.append(
            {
                "variant": vname,
                "size_mm": s,
                "lyapunov_1_s": r["rate"],
                "stderr_1_s": r["stderr"],
                "verdict": r["verdict"],
            }
        )
rob = pd.DataFrame(rob)
save_table(rob, "x15_robustness")

# %%
# NBVAL_CHECK_OUTPUT
wide = rob.pivot(index="size_mm", columns="variant", values="verdict")[list(variants)]
print(wide.to_string())
same = (wide.nunique(axis=1) == 1).sum()
print(f"paper K, size map: {same} of {len(wide)} sizes get the same verdict from all three integrations")

# %% [markdown]
# The 1.5 mm case, which the claims table reports as an ensemble mean, is sensitive under all three
# integrations. Where a verdict changes (printed above), the case sits near the edge of the chaotic
# range, and a study there should report ensembles whatever its integrator says.

# %% [markdown]
# ## 3. The two-defect peaks, at 1° with ensembles
#
# Notebook 08 found that two 1 mm defects placed symmetrically about the load line raise the RMS
# of x well above that of one defect at a few separations, and those peaks were single runs on a 5°
# grid. Here each separation from 30° to 65° is run `members` times from initial displacements that
# differ by parts in 10⁹, all in one batched call. Each point is the ensemble's mean RMS relative
# to one defect's (itself an ensemble), with its standard error. If a peak survives as a mean with
# a small error, it is not chaos. If the members scatter, the single run was a draw.

# %%
D = lambda deg: bm.Defect.from_mm_deg(width_mm, deg)  # noqa: E731
cases, keys = [], []
for k, c in enumerate(sv.ensemble(bm.Case(defects=(D(0.0),)), members)):
    cases.append(c)
    keys.append(("one", math.nan, k))
for s in separations_deg:
    for k, c in enumerate(sv.ensemble(bm.Case(defects=(D(-s / 2), D(s / 2))), members)):
        cases.append(c)
        keys.append(("symmetric", float(s), k))
run = bm.simulate(rig, cases, t_end=t_end, outputs=("x",)).after(t_discard)
rms = run.x.std(axis=1)
sweep = pd.DataFrame(keys, columns=["configuration", "separation_deg", "member"]).assign(x_rms_m=rms)
one = sv.ensemble_stats(sweep[sweep.configuration == "one"].x_rms_m)
rows = []
for s, g in sweep[sweep.configuration == "symmetric"].groupby("separation_deg"):
    st = sv.ensemble_stats(g.x_rms_m / one["mean"])
    rows.append(
        {
            "separation_deg": s,
            "rms_ratio_mean": st["mean"],
            "rms_ratio_std": st["std"],
            "rms_ratio_stderr": st["stderr"],
            "members": st["n"],
        }
    )
fine = pd.DataFrame(rows)
save_table(sweep, "x15_separation_members")
save_table(fine, "x15_separation_fine")

# %%
# NBVAL_CHECK_OUTPUT
# a spread at the rounding's level is printed as such: its digits depend on the order of the sums
spread = (
    f"{one['std'] * 1e6:.2g} um" if one["std"] >= 1e-9 * one["mean"] else "below 1e-9 of it (they agree to rounding)"
)
print(f"one defect: RMS {one['mean'] * 1e6:.3f} um, spread over {one['n']} members {spread}")
top = fine.sort_values("rms_ratio_mean", ascending=False).head(4)
for r in top.itertuples():
    print(
        f"separation {r.separation_deg:4.0f} deg: ratio {r.rms_ratio_mean:.2f} +- {r.rms_ratio_stderr:.2f} "
        f"(members spread {r.rms_ratio_std:.2f})"
    )
noisy = fine[fine.rms_ratio_std > 0.1 * fine.rms_ratio_mean]
print(
    "separations whose members scatter by more than 10 % of their mean: "
    + (", ".join(f"{s:.0f}" for s in noisy.separation_deg) if len(noisy) else "none")
)

# %% [markdown]
# The members do not scatter: the peaks are not chaos. They are a single grid step wide, though, so
# each peak is now swept at 0.1° steps, one run per separation, since the members agree.

# %%
peaks = fine.sort_values("rms_ratio_mean", ascending=False).head(2).separation_deg.sort_values().tolist()
zoom_seps = [round(p + d, 1) for p in peaks for d in np.arange(-zoom_half_deg, zoom_half_deg + 1e-9, 0.1)]
zrun = bm.simulate(rig, [bm.Case(defects=(D(-z / 2), D(z / 2))) for z in zoom_seps], t_end=t_end, outputs=("x",))
zoom = pd.DataFrame({"separation_deg": zoom_seps, "rms_ratio": zrun.after(t_discard).x.std(axis=1) / one["mean"]})
save_table(zoom, "x15_separation_zoom")

# %%
# NBVAL_CHECK_OUTPUT
for p in peaks:
    z = zoom[(zoom.separation_deg - p).abs() <= zoom_half_deg + 1e-9]
    above = z[z.rms_ratio > 2.0]
    print(
        f"peak near {p:.0f} deg: highest ratio {z.rms_ratio.max():.2f} at {z.separation_deg[z.rms_ratio.idxmax()]:.1f} deg; "
        f"above double at {', '.join(f'{v:.1f}' for v in above.separation_deg)} deg (of {len(z)} steps)"
        if len(above)
        else f"peak near {p:.0f} deg: nowhere above double at 0.1 deg steps (highest {z.rms_ratio.max():.2f})"
    )

# %% [markdown]
# At 0.1° steps the strong response comes and goes from one step to the next: isolated points, not
# a window. Perturbations of parts in 10⁹ test only for chaos. Two responses that coexist, each
# with its own basin of attraction, are found by starts that differ more. The same separations are
# run from initial displacements of 0 to 20 µm, with the cage turned by 0 or 0.05°.

# %%
multi_seps = zoom.separation_deg[(zoom.rms_ratio > 4.0)].tolist()
multi_seps = sorted(set(multi_seps + [round(p - 0.1, 1) for p in peaks]))
starts = [0.0, 0.5e-6, 1e-6, 2e-6, 5e-6, 10e-6, 20e-6]
rows = []
for turn in (0.0, math.radians(0.05)):
    cs = [bm.Case(defects=(D(-z / 2), D(z / 2)), x0=x) for z in multi_seps for x in starts]
    r = bm.simulate(rig, cs, t_end=t_end, outputs=("x",), cage_angle=turn).after(t_discard)
    for c, v in zip(cs, r.x.std(axis=1) / one["mean"]):
        rows.append(
            {
                "separation_deg": round(2 * c.defects[1].position * 180 / math.pi, 1),
                "x0_m": c.x0,
                "cage_turn_deg": math.degrees(turn),
                "rms_ratio": v,
            }
        )
multi = pd.DataFrame(rows)
save_table(multi, "x15_separation_starts")

# %%
# NBVAL_CHECK_OUTPUT
for s_deg, g in multi.groupby("separation_deg"):
    strong = g.rms_ratio > 4.0
    print(
        f"separation {s_deg:4.1f} deg: {int(strong.sum())} of {len(g)} starts reach the strong response "
        f"(ratios {g.rms_ratio.min():.2f} to {g.rms_ratio.max():.2f})"
    )

# %%
fig, ax = plt.subplots(figsize=(7.5, 4.7))
g = sweep[sweep.configuration == "symmetric"]
ax.plot(g.separation_deg, g.x_rms_m / one["mean"], ".", color="0.6", ms=3, label=f"members ({members} per step)")
ax.errorbar(
    fine.separation_deg,
    fine.rms_ratio_mean,
    yerr=fine.rms_ratio_stderr,
    marker="o",
    ms=3,
    capsize=2,
    color="C0",
    label="ensemble mean ± s.e.",
)
ax.axhline(1.0, color=COLORS["defect"], lw=0.8, label="one defect at 0°")
ax.axhline(2.0, color="k", lw=0.8, ls="--", label="double")
spacing = 360 / rig.bearing.n_balls
ax.axvline(spacing, color="0.8", lw=0.8, zorder=0)
for i, p in enumerate(peaks):
    z = zoom[(zoom.separation_deg - p).abs() <= zoom_half_deg + 1e-9]
    ax.plot(z.separation_deg, z.rms_ratio, "^", color="C2", ms=3, label="0.1° steps at the peaks" if i == 0 else None)
ax.plot(
    multi.separation_deg,
    multi.rms_ratio,
    "x",
    color="C1",
    ms=5,
    label=f"other starts (x0 {min(starts) * 1e6:g}-{max(starts) * 1e6:g} µm,\ncage turned 0 or 0.05°)",
)
ax.set_xlabel("separation s of two defects at ±s/2 about the load line [deg]   (grey: the ball spacing)")
ax.set_ylabel("RMS of x relative to one defect [–]")
ax.set_title(
    f"Two {width_mm:g} mm defects at 1° steps (ensembles from the paper's start), paper K, {rig.load:g} N, "
    f"{rig.shaft_speed_rpm:.0f} rpm;\nat the peaks, most other starts stay on the ordinary response",
    fontsize=9,
)
ax.set_ylim(0, None)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.17), ncol=3, fontsize=8, frameon=False)
fig.tight_layout()
save_figure(fig, "x15_separation_fine")
plt.show()

# %% [markdown]
# ## Summary
#
# * **The check** works on the systems with known answers. The healthy rig decays at the rotor's
#   own rate (section 1), Ueda's Duffing oscillator gives its published exponent, and a damped
#   linear oscillator gives its closed form (`tests/test_sensitivity.py`).
# * **The map** (section 2, `x15_lyapunov.csv`) names the sensitive and the marginal cases per study
#   and stiffness; how many of the size map's verdicts survive a halved step and RK4 is printed at
#   its end.
#   A number from a sensitive case is one draw; the studies (notebooks 04-13) report such numbers
#   as ensemble means with their spread, and the claims table's column `sensitivity` says which
#   numbers those are.
# * **The two-defect peaks** (section 3): the members of every ensemble agree, so the peaks of
#   notebook 08 are not chaos. They are a second, much stronger response that coexists with the
#   ordinary one: at the printed separations some starts reach it and others do not, and at 0.1°
#   steps it comes and goes from one step to the next. The factor of eight of notebook 08 holds for
#   the paper's initial state at those separations only. It is a property of that start's basin, not
#   of the geometry, and a study that reports it should report the fraction of starts that reach it.
#
# ## References
# * G. Benettin, L. Galgani, A. Giorgilli, J.-M. Strelcyn, Meccanica 15 (1980) 9-20 (Lyapunov exponents).
# * Y. Ueda, J. Stat. Phys. 20 (1979) 181-196; J. C. Sprott, *Chaos and Time-Series Analysis* (Oxford, 2001), p. 429.
# * P. G. Kulkarni, A. D. Sahasrabudhe, "A dynamic model of ball bearing for simulating localized defects
#   on outer race using cubic hermite spline", J. Mech. Sci. Technol. (2014), the paper
#   reproduced here (Sections 3.4-3.5).
