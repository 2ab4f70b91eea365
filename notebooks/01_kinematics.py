# %% [markdown]
# # 01 · Kinematics: cage speed and defect frequencies (paper Eqs. 1-3, Section 3.1)
#
# The ball set of a bearing with a fixed outer race turns at the cage speed
# $\omega_c = \tfrac12\omega_s(1 - D\cos\alpha/d_m)$ (Eq. 2), and every ball passes a point of the
# outer race $Z$ times per cage revolution: the ball-pass frequency of the outer race,
# BPFO $= Z\,\omega_c/2\pi$, is where an outer-race defect shows in the spectrum. This notebook
# computes the cage and ball speeds of Eqs. (1)-(3) and the characteristic frequencies FTF, BPFO,
# BPFI, BSF for the SKF 6205 of Table 1 at 2400 rpm, sets them beside the paper's rounded values
# (cage 100 rad/s, BPFO 144 Hz) and the multiples CWRU publishes for the same bearing, and shows
# how they scale with shaft speed.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=01_kinematics P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.
#
# The bearing and rig are rows of `bearingmodel/tables/bearings.csv` and `bearingmodel/tables/rigs.csv`.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1: SKF 6205, 2400 rpm
speeds_rpm_max = 3600.0  # upper end of the speed sweep [rpm]

# %%
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.io.records import registry
from bearingmodel.plotting import COLORS, save_figure, save_table, use_style

use_style()
rig = bm.load_rig(rig_name)
bearing = rig.bearing

# %% [markdown]
# ## 1. Speeds at the paper's operating point
#
# Eq. (3) of the paper multiplies the shaft speed $n_s$ in rpm into an angular velocity; here every
# speed is in rad/s, so $\omega_R = \tfrac12 (d_m/D)\,\omega_s\,(1-(D/d_m)^2)$.

# %%
# NBVAL_CHECK_OUTPUT
ws = rig.shaft_speed
f = bm.defect_frequencies(bearing, ws)
print(f"shaft speed        {rig.shaft_speed_rpm:.0f} rpm = {ws:.3f} rad/s = {f.shaft:.2f} Hz")
print(f"cage speed (Eq. 2) {bm.cage_speed(bearing, ws):.3f} rad/s   (paper: 100 rad/s)")
print(f"ball spin (Eq. 3)  {bm.ball_spin_speed(bearing, ws):.2f} rad/s")
print(f"FTF  {f.ftf:8.3f} Hz")
print(f"BPFO {f.bpfo:8.3f} Hz   (paper: 144 Hz, {100 * (144 / f.bpfo - 1):+.2f} %)")
print(f"BPFI {f.bpfi:8.3f} Hz")
print(f"BSF  {f.bsf:8.3f} Hz, 2xBSF {f.two_bsf:.3f} Hz")

# %% [markdown]
# ## 2. Orders against CWRU's published multiples
#
# CWRU's drive-end bearing is the same 6205 (9 balls, 7.94 mm on 39.04 mm). Its published defect
# frequencies, as multiples of the shaft speed, are an independent check of Eqs. (1)-(3).

# %%
# NBVAL_CHECK_OUTPUT
cwru = {"FTF": 0.39828, "BPFO": 3.5848, "BPFI": 5.4152, "2xBSF": 4.7135}
orders = f.orders()
table = pd.DataFrame(
    {"quantity": list(cwru), "model_order": [orders[k] for k in cwru], "cwru_published": list(cwru.values())}
)
table["difference_percent"] = 100 * (table.model_order / table.cwru_published - 1)
table["model_Hz_at_2400rpm"] = table.model_order * f.shaft
save_table(table, "kinematics_orders")
for row in table.itertuples():
    print(
        f"{row.quantity:6s} model {row.model_order:.5f}  CWRU {row.cwru_published:.5f}  "
        f"({row.difference_percent:+.3f} %)"
    )

# %% [markdown]
# ## 3. Frequencies against shaft speed
#
# All characteristic frequencies are proportional to the shaft speed (no slip is modelled). The
# figure marks the paper's 2400 rpm and the CWRU records' speeds (shaded); its top axis gives the
# shaft frequency $f_s$ in Hz.

# %%
rpm = np.linspace(0.0, speeds_rpm_max, 73)[1:]
rows = [bm.defect_frequencies(bearing, bm.rpm_to_rad_s(n)) for n in rpm]
sweep = pd.DataFrame(
    {
        "speed_rpm": rpm,
        "shaft_Hz": [r.shaft for r in rows],
        "ftf_Hz": [r.ftf for r in rows],
        "bpfo_Hz": [r.bpfo for r in rows],
        "bpfi_Hz": [r.bpfi for r in rows],
        "two_bsf_Hz": [r.two_bsf for r in rows],
    }
)
save_table(sweep, "x01_frequencies_vs_speed")

fig, ax = plt.subplots(figsize=(6.5, 4.6))
for col, label, color in (
    ("bpfi_Hz", "BPFI", "C0"),
    ("two_bsf_Hz", "2×BSF", "C4"),
    ("bpfo_Hz", "BPFO", COLORS["bpfo"]),
    ("shaft_Hz", "shaft", COLORS["shaft"]),
    ("ftf_Hz", "FTF (cage)", "C1"),
):
    ax.plot(sweep.speed_rpm, sweep[col], label=label, color=color)
ax.axvline(rig.shaft_speed_rpm, color="k", lw=0.8, ls=":")
ax.annotate(
    f"the paper's {rig.shaft_speed_rpm:.0f} rpm = {f.shaft:.0f} Hz",
    (rig.shaft_speed_rpm, 1.0),
    xycoords=("data", "axes fraction"),
    xytext=(-3, -3),
    textcoords="offset points",
    ha="right",
    va="top",
    fontsize=8,
)
ax.annotate(
    f"BPFO {f.bpfo:.1f} Hz by Eqs. 1-3\n  (the paper: 144 Hz)\n"
    f"cage {bm.cage_speed(bearing, ws):.1f} rad/s by Eq. 2\n  (the paper: 100 rad/s)",
    (rig.shaft_speed_rpm, f.bpfo),
    xytext=(4, -8),
    textcoords="offset points",
    va="top",
    fontsize=8,
)
cwru_rpm = [float(r["shaft_rpm"]) for r in registry().values() if r["dataset"] == "CWRU" and r["shaft_rpm"]]
ax.axvspan(min(cwru_rpm), max(cwru_rpm), color="0.85", zorder=0, label="CWRU records")
ax.set_xlabel("shaft speed $n_s$ [rpm]")
top = ax.secondary_xaxis("top", functions=(lambda n: n / 60.0, lambda fs: 60.0 * fs))  # rpm -> Hz
top.set_xlabel("shaft frequency $f_s$ [Hz]")
ax.set_ylabel("frequency [Hz]")
ax.set_title(f"Characteristic frequencies, {bearing.name} (Eqs. 1-3)")
ax.set_xlim(0, speeds_rpm_max)
ax.set_ylim(0, None)
ax.legend(loc="upper left")
save_figure(fig, "x01_frequencies_vs_speed")
plt.show()

# %% [markdown]
# ## Differences from the paper
#
# * The paper rounds the cage speed to 100 rad/s and BPFO to 144 Hz; Eqs. (1)-(3) give
#   the values printed in section 1 (BPFO a little lower than 144 Hz, by the percentage printed
#   there). The model uses the computed values everywhere.
# * Eq. (3) mixes rpm and rad/s; consistent units are used here.
#
# ## Summary
#
# The kinematics of Eqs. (1)-(3) reproduce CWRU's published multiples for the same bearing to
# four significant figures. The frequencies at the paper's 2400 rpm are printed in section 1.
#
# ## References
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., ch. 8 (bearing kinematics).
# * CWRU Bearing Data Center, bearing specifications of the 6205-2RS JEM.
