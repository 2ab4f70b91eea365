# %% [markdown]
# # 02 · Contact stiffness and load distribution (paper Eqs. 4, 6a, 7a-7c; Fig. 3)
#
# Each ball presses on the races with the Hertz law $F = K\delta^{3/2}$ (Eq. 6a). The constant $K$
# combines the inner and outer contacts in series (Eq. 7a); each follows from the curvature sum
# $\sum\rho$ and the dimensionless deflection $\delta^*$ of its contact ellipse (Eqs. 7b-7c). This
# notebook computes $K$ from the geometry with the complete elliptic integrals, shows how it depends
# on the groove conformity $f$ (not published for the 6205), sets it beside the paper's stated
# "K = 49582 N/mm", and computes the static load distribution over the nine balls with 20 µm
# clearance (Eq. 4, paper Fig. 3) for the paper's loads.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=02_stiffness P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1
conformity = 0.52  # groove radius / ball diameter, both races (assumed: not published)
loads_n = [212.0, 424.0, 636.0, 848.0]  # radial loads of the paper's Figs. 12-13 [N]

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.model.contact import contact_geometry, dimensionless_deflection, ellipticity
from bearingmodel.plotting import COLORS, save_figure, save_table, study_colors, use_style

use_style()
rig = bm.load_rig(rig_name)
bearing = rig.bearing.with_(conformity_inner=conformity, conformity_outer=conformity)

# %% [markdown]
# ## 1. The Hertz constant from the geometry (Eqs. 7a-7c)
#
# The paper's constant in Eqs. (7b)-(7c) is Harris's in English units (lb/in^1.5 with
# $\sum\rho$ in 1/in), labelled N/mm^1.5: a units slip. In SI the same Hertz law gives
# $K = 2.15\times10^5(\sum\rho)^{-1/2}(\delta^*)^{-3/2}$ N/mm^1.5 ($\sum\rho$ in 1/mm) for steel;
# the package computes it from $E$ and $\nu$ and checks it against this constant and against
# Hamrock-Brewe's closed forms (tests/test_contact.py).

# %%
# NBVAL_CHECK_OUTPUT
rows = []
for race in ("inner", "outer"):
    g = contact_geometry(bearing, race)
    rows.append(
        {
            "contact": race,
            "curvature_sum_per_m": g.curvature_sum,
            "curvature_difference": g.curvature_difference,
            "ellipticity": ellipticity(g.curvature_difference),
            "delta_star": dimensionless_deflection(g.curvature_difference),
            "K_N_per_m1.5": bm.race_stiffness(bearing, race),
        }
    )
hertz = pd.DataFrame(rows)
K_hertz = bm.bearing_stiffness(bearing)
save_table(hertz, "x02_hertz_constants")
for r in hertz.itertuples():
    print(
        f"{r.contact:5s}: sum rho {r.curvature_sum_per_m:6.1f} 1/m, F(rho) {r.curvature_difference:.4f}, "
        f"kappa {r.ellipticity:.3f}, delta* {r.delta_star:.4f}, K {r._6:.3e} N/m^1.5"
    )
print(f"combined (Eq. 7a), f = {conformity}: K = {K_hertz:.3e} N/m^1.5")
print(f"paper's 49582 read as N/mm^1.5: K = {bm.PAPER_K:.3e} N/m^1.5 ({K_hertz / bm.PAPER_K:.1f}x below Hertz)")

# %% [markdown]
# ## 2. K against the unknown groove conformity
#
# SKF does not publish the 6205's groove radii; deep-groove ball bearings have $f$ between about
# 0.515 and 0.53. Over that range $K$ changes by about 25 %, while the paper's stated value is
# about six times lower than any of them. Its units are unclear ("N/mm"); the model offers both,
# with the paper's value as the default for reproduction (Section 3), and the notebooks show
# where the choice changes a conclusion.

# %%
fs = np.linspace(0.505, 0.56, 56)
ks = np.array([bm.bearing_stiffness(bearing.with_(conformity_inner=f, conformity_outer=f)) for f in fs])
save_table(pd.DataFrame({"conformity": fs, "K_N_per_m1.5": ks}), "x02_stiffness_vs_conformity")

fig, ax = plt.subplots(figsize=(6.0, 3.8))
ax.plot(fs, ks / 1e9, color=COLORS["model"], label="Hertz value of Eqs. 7a-7c (a variant in the model)")
ax.axhline(
    bm.PAPER_K / 1e9,
    color=COLORS["defect"],
    ls="--",
    label="paper's stated K, 49582 read as N/mm$^{1.5}$ (the model's default)",
)
ax.axvspan(0.515, 0.53, color="0.88", zorder=0, label="usual deep-groove range")
ax.axvline(conformity, color="k", lw=0.8, ls=":")
ax.annotate(
    f"f = {conformity:g}\n(assumed)",
    (conformity, 0.3),
    xycoords=("data", "axes fraction"),
    xytext=(-3, 0),
    textcoords="offset points",
    ha="right",
    va="center",
    fontsize=8,
)
# the ratio that decides the claims verdict on K, drawn between the two values at the assumed f
ax.annotate(
    "",
    (conformity, K_hertz / 1e9),
    xytext=(conformity, bm.PAPER_K / 1e9),
    arrowprops=dict(arrowstyle="<->", color="k", lw=0.8, shrinkA=0, shrinkB=0),
)
ax.annotate(
    f"at f = {conformity:g}:\nHertz K / paper K\n= {K_hertz / bm.PAPER_K:.1f}",
    (conformity, 0.5 * (K_hertz + bm.PAPER_K) / 1e9),
    xytext=(4, 0),
    textcoords="offset points",
    ha="left",
    va="center",
    fontsize=8,
)
ax.set_xlabel("groove conformity $f = r_{groove}/D$ (both races) [–]")
ax.set_ylabel("load-deflection constant $K$ [10$^9$ N/m$^{1.5}$]")
ax.set_title("Hertz constant of the SKF 6205 against groove conformity")
ax.set_ylim(0, None)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=1)
save_figure(fig, "x02_stiffness_vs_conformity")
plt.show()

# %% [markdown]
# ## 3. Load distribution over the balls with clearance (Eq. 4, paper Fig. 3)
#
# The static equilibrium balances $\sum_i K\langle x\cos\theta_i - \gamma\rangle_+^{3/2}\cos\theta_i = W$
# with ball 1 on the load line. Eq. (4) describes the same distribution in closed form with the
# load-distribution factor $\varepsilon$; with Eq. (5a)'s radial clearance $\gamma$ it is
# $\varepsilon = \tfrac12(1-\gamma/\delta_r)$, $\delta_r$ the ring's displacement (the paper prints
# $\gamma/2\delta_{max}$, Harris's form with the *diametral* clearance). With clearance only the
# balls near the load line carry load, and fewer of them with the stiffer Hertz constant.

# %%
psi = np.linspace(-math.pi, math.pi, 721)
colors = study_colors(len(loads_n))
records = []
fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8), sharey=True)
for ax, (name, K) in zip(
    axes,
    (
        ("paper K = 1.57e9 N/m$^{1.5}$", bm.PAPER_K),
        (f"Hertz K = {K_hertz / 1e9:.2f}e9 N/m$^{{1.5}}$ (f = {conformity})", K_hertz),
    ),
):
    for W, c in zip(loads_n, colors):
        eq = bm.static_equilibrium(bearing, W, K)
        ang = np.degrees((eq.ball_angles + math.pi) % (2 * math.pi) - math.pi)
        order = np.argsort(ang)
        ax.plot(np.degrees(psi), eq.eq4_loads(psi), color=c, lw=1.0)
        ax.plot(ang[order], eq.ball_loads[order], "o", color=c, ms=4, label=f"W = {W:.0f} N")
        for a, q in zip(ang, eq.ball_loads):
            records.append(
                {
                    "stiffness": "paper" if K == bm.PAPER_K else "hertz",
                    "load_N": W,
                    "ball_angle_deg": a,
                    "ball_load_N": q,
                    "epsilon": eq.epsilon,
                    "delta_r_m": eq.delta_r,
                    "q_max_eq4_N": eq.q_max_eq4,
                    "largest_ball_load_N": eq.largest_ball_load,
                }
            )
    ax.set_title(name, fontsize=9)
    ax.set_xlabel("ball angle $\\psi$ from the load line [deg]")
    ax.set_xlim(-180, 180)
    ax.set_xticks(range(-180, 181, 60))
axes[0].set_ylabel("ball load $Q$ [N]")
axes[0].legend(loc="upper left")
fig.suptitle("Load distribution, 20 µm clearance: balls (dots) and Eq. 4 (lines)", fontsize=10)
save_figure(fig, "fig03_load_distribution")
plt.show()
dist = pd.DataFrame(records)
save_table(dist, "fig03_load_distribution")

# %% [markdown]
# The loaded balls, Eq. (4)'s $Q_{max}$ (`q_max_eq4`: the load of a ball on the load line, which
# ball 1 is here, so it is also the largest ball load), $\varepsilon$ and the ring displacement for
# each load:

# %%
# NBVAL_CHECK_OUTPUT
summary = (
    dist[dist.ball_load_N > 0]
    .groupby(["stiffness", "load_N"])
    .agg(
        loaded_balls=("ball_load_N", "size"),
        q_max_N=("q_max_eq4_N", "first"),
        epsilon=("epsilon", "first"),
        delta_r_m=("delta_r_m", "first"),
    )
    .reset_index()
)
for r in summary.itertuples():
    print(
        f"{r.stiffness:5s} K, W = {r.load_N:3.0f} N: {r.loaded_balls} balls loaded, Q_max {r.q_max_N:6.1f} N "
        f"({r.q_max_N * bearing.n_balls / r.load_N:.2f} W/Z), eps {r.epsilon:.3f}, delta_r {r.delta_r_m * 1e6:.2f} um"
    )
eq0 = bm.static_equilibrium(bearing.with_(clearance=0.0), 424.0, bm.PAPER_K)
print(f"zero clearance, 424 N: Q_max = {eq0.q_max_eq4:.1f} N = {eq0.q_max_eq4 * 9 / 424:.3f} W/Z (Stribeck: 4.37 W/Z)")

# %% [markdown]
# ## 4. Natural frequency of the rotor on its balls
#
# Linearised about the static equilibrium, the rotor of mass $M$ on the tangent stiffness
# $k = \partial F_x/\partial x$ has the natural frequency $\sqrt{k/M}/2\pi$. It decides which
# harmonics of BPFO the response amplifies, and it depends strongly on the choice of $K$.

# %%
# NBVAL_CHECK_OUTPUT
f_bpfo = bm.defect_frequencies(bearing, rig.shaft_speed).bpfo
fn_rows = []
for W in loads_n:
    for name, K in (("paper", bm.PAPER_K), ("hertz", K_hertz)):
        lin = bm.linearised_rotor(
            rig.with_(bearing=bearing), load=W, stiffness=K
        )  # k_lin, omega_n = sqrt(k_lin/M), zeta = C/(2 M omega_n)
        fn_rows.append(
            {
                "load_N": W,
                "stiffness": name,
                "k_lin_N_per_m": lin.k_lin,
                "fn_Hz": lin.natural_frequency,
                "fn_over_bpfo": lin.natural_frequency / f_bpfo,
                "damping_ratio": lin.zeta,
            }
        )
fn_table = pd.DataFrame(fn_rows)
save_table(fn_table, "x02_natural_frequency")
for r in fn_table.itertuples():
    print(
        f"W = {r.load_N:3.0f} N, {r.stiffness:5s} K: k = {r.k_lin_N_per_m:.3e} N/m, f_n = {r.fn_Hz:5.0f} Hz "
        f"= {r.fn_over_bpfo:.2f} BPFO, zeta = {r.damping_ratio:.4f}"
    )

# %% [markdown]
# ## Differences from the paper
#
# * **Units of K.** The paper states K = 49582 "N/mm" for the 6205 and prints Harris's
#   English-unit constant with SI labels in Eqs. (7b)-(7c). Eqs. (7a)-(7c) evaluated in SI give
#   9.282e+09 N/m^1.5 at f = 0.52 (section 1), six times the paper's value read as N/mm^1.5 (1.568e+09). The
#   reproduction notebooks use the paper's value (what its results were computed with, as far as
#   we can tell) and show the Hertz value as a variant where it changes a conclusion.
# * **Eq. 4's load-distribution factor** is printed with $\gamma/2\delta_{max}$; with the radial
#   clearance of Eq. (5a) the consistent form is $\tfrac12(1-\gamma/\delta_r)$ (checked: Eq. 4 then
#   reproduces the ball loads of the direct equilibrium to rounding, `tests/test_load_distribution.py`).
#
# ## Summary
#
# At 424 N and 20 µm clearance only three balls carry load (Q_max 246 N with the paper's K,
# 328 N with the Hertz K), against 4.385 W/Z = 207 N without clearance (Stribeck: 4.37 W/Z). The
# rotor's natural frequency at 424 N is 392 Hz with the paper's K (2.73 BPFO) and 696 Hz with the
# Hertz K (4.86 BPFO): the choice of K moves the resonance from near 3xBPFO to near 5xBPFO.
#
# ## References
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., chs. 2, 6, 7.
# * B. J. Hamrock, D. E. Brewe, "Simplified solution for stresses and deformations", ASME J. Lubr.
#   Technol. 105 (1983) 171-177.
