# %% [markdown]
# # 03 · The defect pulse: Hermite blending functions (paper Eqs. 8-9, Figs. 7-8)
#
# When a ball crosses an outer-race defect, its contact deflection of Eq. (5b) changes by the
# *additional deflection* $\Delta$. The paper shapes $\Delta$ with the cubic Hermite blend from
# $P_0=-1$ at the entry edge to $P_1=+1$ at the exit edge with flat ends,
# $S(t) = -4t^3 + 6t^2 - 1$ (Eq. 9c), and argues against the rectangular, triangular and half-sine
# pulses of earlier models. This notebook draws the four blending functions (Fig. 7), the pulse
# along the path of a ball against the normal race contact (Fig. 8), the other shapes beside it,
# and the number of time steps a ball stays in the defect against the defect size (Eq. 9d).

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=03_pulse_shape P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1
width_mm = 1.0  # defect width along the outer raceway (paper Section 2.3) [mm]
dt = 1.745e-5  # the paper's time step (Section 3.1) [s]

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.model.defects import hermite_basis
from bearingmodel.plotting import COLORS, save_figure, save_table, use_style

use_style()
rig = bm.load_rig(rig_name)
bearing = rig.bearing
wc = bm.cage_speed(bearing, rig.shaft_speed)

# %% [markdown]
# ## 1. The Hermite blending functions (Eqs. 8a-8d, Fig. 7)
#
# $H_0$ and $H_1$ weight the end points, $H_2$ and $H_3$ the end tangents; $H_0 + H_1 = 1$.

# %%
t = np.linspace(0, 1, 201)
H = hermite_basis(t)
save_table(pd.DataFrame({"t": t, "H0": H[0], "H1": H[1], "H2": H[2], "H3": H[3]}), "fig07_hermite_basis")
fig, ax = plt.subplots(figsize=(5.5, 3.6))
for h, name, c in zip(
    H, ("$H_0 = 2t^3-3t^2+1$", "$H_1 = -2t^3+3t^2$", "$H_2 = t^3-2t^2+t$", "$H_3 = t^3-t^2$"), ("C0", "C1", "C2", "C4")
):
    ax.plot(t, h, color=c, label=name)
ax.axhline(0, color="k", lw=0.6)
ax.set_xlabel("spline parameter $t$ [–]")
ax.set_ylabel("blending function value [–]")
ax.set_title("Cubic Hermite blending functions (Eqs. 8a-8d)")
ax.legend(loc="center right")
save_figure(fig, "fig07_hermite_basis")
plt.show()

# %% [markdown]
# ## 2. The pulse along a ball's path (Eq. 9c, Fig. 8)
#
# The defect spans the angle $L/R_o$ on the outer raceway ($R_o = (d_m + D)/2$). Its
# physical amplitude is not given in the paper; the model takes the drop of a ball of radius
# $r = D/2$ into a gap of width $L$, $r - \sqrt{r^2 - L^2/4}$ (printed below). Outside the
# defect $\Delta = 0$, the *normal race contact*. The dots are the values the paper's time grid
# samples (the cage turns by $\omega_c \Delta t$ per step).

# %%
# NBVAL_CHECK_OUTPUT
defect = bm.Defect.from_mm_deg(width_mm, 0.0)
phi = defect.angular_width(bearing)
h = defect.amplitude(bearing)
n_stay = defect.stay_instants(bearing, wc, dt)
print(
    f"defect {width_mm} mm: spans {math.degrees(phi):.3f} deg of the raceway, depth (geometric drop) {h * 1e6:.2f} um"
)
print(f"stay instants at dt = {dt} s: {n_stay:.2f} steps (paper Eq. 9d: 23, t step 1/23 = 0.043478)")
print(
    f"pulse duration: {phi / wc * 1e3:.3f} ms; one ball pass (1/BPFO): "
    f"{1e3 / bm.defect_frequencies(bearing, rig.shaft_speed).bpfo:.3f} ms"
)
r_o = (bearing.pitch_diameter + bearing.ball_diameter) / 2
print(
    f"outer raceway radius R_o = {r_o * 1e3:.2f} mm; 23 stay instants would need R_o = "
    f"{defect.width / (23 * wc * dt) * 1e3:.1f} mm, or {math.degrees(phi) / 23:.3f} deg of cage rotation per step "
    f"(the paper's step gives {math.degrees(wc * dt):.3f})"
)

# %%
ang = np.linspace(-0.6 * phi, 1.6 * phi, 800)
ang_grid = np.arange(-0.6 * phi, 1.6 * phi, wc * dt)
fig, ax = plt.subplots(figsize=(6.5, 3.6))
ax.plot(
    np.degrees(ang),
    defect.additional_deflection(bearing, ang) * 1e6,
    color=COLORS["defect"],
    label="defect pulse $\\Delta = h\\,S(u)$, Eq. 9c",
)
ax.plot(
    np.degrees(ang_grid),
    defect.additional_deflection(bearing, ang_grid) * 1e6,
    ".",
    color=COLORS["defect"],
    ms=3,
    label=f"sampled at the paper's step ({n_stay:.1f} per defect)",
)
ax.axhline(0, color=COLORS["healthy"], lw=2, alpha=0.6, zorder=0, label="normal race contact, $\\Delta = 0$")
ax.axvspan(0, math.degrees(phi), color="0.92", zorder=-1, label=f"the defect's arc, {math.degrees(phi):.3f}°")
ax.set_xlabel("ball angle from the defect's entry edge [deg]")
ax.set_ylabel("additional deflection $\\Delta$ [µm]")
ax.set_title(f"Simulated pulse of a {width_mm:g} mm outer-race defect (Fig. 8)")
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
save_figure(fig, "fig08_defect_pulse")
plt.show()
save_table(
    pd.DataFrame({"ball_angle_deg": np.degrees(ang), "delta_m": defect.additional_deflection(bearing, ang)}),
    "fig08_defect_pulse",
)

# %% [markdown]
# ## 3. The shapes the paper argues against
#
# Rectangular, triangular and half-sine pulses of the same depth, as earlier models used them
# (Patil et al. 2010, Tandon & Choudhury 1997): all unload the ball ($\Delta \ge 0$) throughout.
# The Hermite pulse instead *presses* the ball by the depth at entry ($S = -1$) and unloads it
# by the depth at exit ($S = +1$), with a jump at both edges: taken literally, Eq. (9c) with
# Eq. (5b)'s sign. What the sign changes in the response is shown in notebook 04. Beside them, not
# the paper's: the path of a ball of finite size over a gap deeper than its drop (`ball_path`,
# $(1 - |2u - 1|)^2$; Sawalhi & Randall 2008), which opens smoothly and turns where the ball meets the
# exit edge; notebook 17 predicts the CWRU records with it.

# %%
u = np.linspace(-0.25, 1.25, 601)
fig, ax = plt.subplots(figsize=(6.0, 3.6))
shown = {"hermite": "C3", "rectangular": "C0", "triangular": "C2", "half_sine": "C4", "ball_path": "C1"}
for shape, c in shown.items():
    ax.plot(
        u,
        bm.pulse_shape(shape, u),
        color=c,
        label=shape.replace("_", " ") if shape == "ball_path" else shape.replace("_", "-"),
        lw=2 if shape == "hermite" else 1.2,
        ls="--" if shape == "ball_path" else "-",
    )
ax.set_xlabel("position in the defect $u$ (0 = entry, 1 = exit) [–]")
ax.set_ylabel("pulse shape $\\Delta/h$ [–]")
ax.set_title("Defect pulse shapes of the same depth $h$")
ax.legend(loc="lower right")
save_figure(fig, "x03_pulse_shapes")
plt.show()

# %% [markdown]
# ## 4. Stay instants against defect size (Eq. 9d)
#
# The paper types in 23 stay instants for 1 mm and says they change linearly with size; here they
# are derived from the geometry and the step, $(L/R_o)/(\omega_c\,\Delta t)$. The raceway radius
# or the step that 23 would need is printed in section 2.

# %%
# NBVAL_CHECK_OUTPUT
sizes = np.linspace(0.25, 2.0, 36)
stay = pd.DataFrame(
    {
        "width_m": sizes * 1e-3,
        "stay_instants": [bm.Defect.from_mm_deg(s).stay_instants(bearing, wc, dt) for s in sizes],
        "depth_m": [bm.geometric_depth(bearing.ball_diameter, s * 1e-3) for s in sizes],
    }
)
save_table(stay, "x03_stay_instants")
for s in (0.5, 1.0, 1.5):
    d = bm.Defect.from_mm_deg(s)
    print(
        f"{s:.1f} mm: {d.stay_instants(bearing, wc, dt):5.2f} stay instants, depth {d.amplitude(bearing) * 1e6:5.2f} um"
    )

# %%
fig, ax = plt.subplots(figsize=(6.0, 3.6))
ax.plot(stay.width_m * 1e3, stay.stay_instants, color=COLORS["model"], label="derived, $(L/R_o)/(\\omega_c\\Delta t)$")
ax.plot([1.0], [23], "s", color=COLORS["defect"], label="paper, Eq. 9d (1 mm)")
ax.set_xlabel("defect width $L$ [mm]")
ax.set_ylabel("stay instants [time steps]")
ax2 = ax.twinx()
ax2.plot(stay.width_m * 1e3, stay.depth_m * 1e6, color="0.5", ls="--", label="geometric depth (right axis)")
ax2.set_ylabel("geometric depth $h$ [µm]")
ax2.grid(False)
ax2.spines["right"].set_visible(True)
lines = ax.get_legend_handles_labels()
lines2 = ax2.get_legend_handles_labels()
ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper left")
ax.set_title("Time steps a ball stays in the defect, and the defect depth")
ax.set_xlim(0, 2.05)
ax.set_ylim(0, None)
ax2.set_ylim(0, None)
save_figure(fig, "x03_stay_instants")
plt.show()

# %% [markdown]
# ## Differences from the paper
#
# * **Stay instants.** Derived: 24.37 for 1 mm at the paper's step, not 23.
# * **Amplitude.** The paper's pulse is dimensionless (±1). The model scales it by the geometric
#   drop of the ball into the defect (7.88, 31.61, 71.49 µm for 0.5, 1.0, 1.5 mm), so depth grows
#   with the square of the width; a fixed depth is a `Defect(depth=...)` away.
# * **Sign and edges.** Eq. (9c) is used literally inside Eq. (5b): the pulse jumps from 0 to
#   $-h$ at entry and from $+h$ back to 0 at exit.
# * **Where the zone starts.** A defect "at 0°" has its entry edge on the load line.
#
# ## Summary
#
# The Hermite pulse of a 1 mm defect lasts 0.425 ms (24.37 steps of the paper's grid), a small
# fraction of the ball-pass period, with a depth of 31.61 µm against the 20 µm clearance.
#
# ## References
# * M. S. Patil et al., Int. J. Mech. Sci. 52 (2010) 1193-1201 (half-sine pulse).
# * N. Tandon, A. Choudhury, J. Sound Vib. 205 (1997) 275-292 (rectangular, triangular, half-sine).
