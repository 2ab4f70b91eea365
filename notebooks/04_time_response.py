# %% [markdown]
# # 04 · Time response of a bearing with a 1 mm outer-race defect (paper Fig. 9, Section 3.1)
#
# Eqs. (10)-(11) move the rotor under the radial load $W$ against the nine Hertzian ball
# contacts; a ball inside the defect sees the clearance changed by the Hermite pulse
# $\Delta$ (Eq. 5b). This notebook integrates them for the paper's Table 1 (424 N, 2400 rpm) with a
# 1 mm defect at 0° (its entry edge on the load line), shows the time waveform beside the healthy
# bearing (Fig. 9), its spectrum with BPFO and its harmonics marked, and the rotor orbit. It then
# examines the integrator: the paper's "Euler's method" at its step of 1.745e-5 s, in its literal
# forward form and in the semi-implicit form the model uses, against an RK4 reference.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=04_time_response P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # paper Table 1
width_mm = 1.0  # defect size (Fig. 9)
position_deg = 0.0  # defect position: entry edge on the load line (Section 3.2)
t_end = 2.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped before spectra [s]
dt = 1.745e-5  # the paper's step (Section 3.1) [s]

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, line_name, measures_table
from bearingmodel.plotting import COLORS, mark_harmonics, save_figure, save_table, use_style

use_style()
rig = bm.load_rig(rig_name)
bearing = rig.bearing
freqs = bm.defect_frequencies(bearing, rig.shaft_speed)
bpfo = freqs.bpfo
K_hertz = bm.bearing_stiffness(bearing)
defect = bm.Defect.from_mm_deg(width_mm, position_deg)

# %% [markdown]
# ## 1. Healthy and defective bearing (one batched call)
#
# The same call integrates the healthy bearing, the defect, and two variants under the paper's
# ambiguities: the Hertz constant of Eqs. 7a-7c instead of the stated K, and the Hermite pulse
# with the opposite sign (unloading the ball at entry).

# %%
cases = [
    bm.Case(label="healthy"),
    bm.Case(defects=(defect,), label="defect"),
    bm.Case(
        defects=(bm.Defect.from_mm_deg(width_mm, position_deg, shape="hermite_flipped"),), label="defect, flipped sign"
    ),
    bm.Case(stiffness=K_hertz, label="healthy, Hertz K"),
    bm.Case(defects=(defect,), stiffness=K_hertz, label="defect, Hertz K"),
]
res = bm.simulate(rig, cases, t_end=t_end, dt=dt)
steady = res.after(t_discard)

# %% [markdown]
# The mean deflection settles on the static equilibrium of notebook 02: its value averaged over the
# cage angle is the healthy mean printed in section 2 (`tests/test_dynamics.py` checks the two
# agree to half a percent). The defect adds a burst each time a
# ball crosses it, every 1/BPFO (BPFO is printed in section 2).

# %%
fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True)
window = (steady.t >= t_discard) & (steady.t < t_discard + 5 / bpfo)
for i, color in ((0, COLORS["healthy"]), (1, COLORS["defect"])):
    axes[0].plot(
        (steady.t[window] - t_discard) * 1e3, steady.x[i, window] * 1e6, color=color, lw=1.0, label=cases[i].label
    )
    axes[1].plot((steady.t[window] - t_discard) * 1e3, steady.ax[i, window], color=color, lw=0.8, label=cases[i].label)
# A ball stands over the defect's centre whenever the cage has turned it there: the cage starts at
# angle 0 and turns at w_c, the balls are 2 pi / Z apart, so at t = (position mod 2 pi / Z) / w_c + k / BPFO.
w_c = bm.cage_speed(bearing, rig.shaft_speed)
first = (defect.position % bearing.ball_spacing) / w_c
passes = (
    first
    + np.arange(math.ceil((t_discard - first) * bpfo), math.floor((t_discard + 5 / bpfo - first) * bpfo) + 1) / bpfo
)
for tp in passes:
    for ax in axes:
        ax.axvline((tp - t_discard) * 1e3, color="0.55", lw=0.7, ls=":", zorder=0)
axes[0].set_ylabel("displacement $x$ [µm]")
axes[1].set_ylabel("acceleration $\\ddot x$ [m/s²]")
axes[1].set_xlabel(f"time after t = {t_discard:g} s [ms]   (dotted: a ball over the defect's centre)")
axes[0].legend(loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=2)
axes[0].set_title(
    f"Time waveform, {width_mm:g} mm defect at {position_deg:g}°, {rig.load:g} N, {rig.shaft_speed_rpm:.0f} rpm (Fig. 9)",
    loc="left",
    fontsize=10,
)
save_figure(fig, "fig09_time_waveform")
plt.show()
save_table(
    pd.DataFrame(
        {
            "t_s": steady.t[window],
            "x_healthy_m": steady.x[0, window],
            "x_defect_m": steady.x[1, window],
            "ax_healthy_m_s2": steady.ax[0, window],
            "ax_defect_m_s2": steady.ax[1, window],
        }
    ),
    "fig09_time_waveform",
)

# %% [markdown]
# ## 2. Spectrum: lines at BPFO and its harmonics
#
# Amplitude spectra of $x$ after the transient (flat-top window, so a line reads its amplitude;
# resolution 1 Hz). The healthy bearing already has a line at BPFO: with clearance the stiffness
# changes as balls pass the load zone (varying compliance, Sunnersjö 1978). The defect raises
# BPFO and, much more, the harmonic nearest the rotor's natural frequency (392 Hz with the paper's
# K, notebook 02): 3xBPFO.

# %%
spec = bm.amplitude_spectrum(steady.x, steady.sample_rate, window="flattop")
fig, ax = plt.subplots(figsize=(7.5, 4.0))
band = spec.freq <= 1000
for i, color in ((1, COLORS["defect"]), (0, COLORS["healthy"])):
    ax.plot(spec.freq[band], spec.amplitude[i, band] * 1e6, color=color, lw=1.0, label=cases[i].label)
ax.set_xlim(0, 1000)
ax.set_ylim(0, None)
mark_harmonics(ax, bpfo, n=6)
f_n = bm.linearised_rotor(rig, rig.load).natural_frequency
ax.axvline(f_n, color="C2", lw=1.0, ls=":", label=f"the rotor's natural frequency, {f_n:.0f} Hz")
ax.set_xlabel("frequency [Hz]")
ax.set_ylabel("amplitude of $x$ [µm]")
ax.set_title(
    f"Spectrum of the rotor displacement, {width_mm:g} mm defect at {position_deg:g}°, {rig.load:g} N, "
    f"{rig.shaft_speed_rpm:.0f} rpm, paper K",
    fontsize=10,
)
ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
save_figure(fig, "x04_spectrum")
plt.show()

# %% [markdown]
# Each case was also run beside two twins started a hair apart (`sensitivity.check`, notebook 15).
# A case whose twins drift apart a thousandfold is *sensitive*: its amplitudes below are the mean
# of an ensemble of 16 members, with the members' standard deviation in the table
# (`x04_harmonic_amplitudes.csv`); a regular case keeps its one run.


# %%
def amplitudes(r):
    """Lines at k x BPFO (k = 1..6), mean and RMS of x, RMS of ax: one row per case of r."""
    h = bm.amplitude_spectrum(r.x, r.sample_rate, window="flattop").harmonics(bpfo, n=6, tolerance=3.0)
    return pd.DataFrame(
        {
            **{line_name("x", k): h[:, k - 1] for k in range(1, 7)},
            "x_mean_m": r.x.mean(axis=1),
            "x_rms_m": r.x.std(axis=1),
            "ax_rms_m_s2": r.ax.std(axis=1),
        }
    )


amps = sv.checked_measures(rig, steady, amplitudes)
amps.insert(0, "case", [c.label for c in cases])
save_table(amps, "x04_harmonic_amplitudes")

# %%
# NBVAL_CHECK_OUTPUT
print(f"BPFO = {bpfo:.2f} Hz; amplitudes of x at k x BPFO [um]:")
print(f"{'case':22s}" + "".join(f"{k}xBPFO".rjust(9) for k in range(1, 7)) + "   x rms [um]  x mean [um]")
for r in amps.to_dict("records"):
    print(
        f"{r['case']:22s}"
        + "".join(f"{r[line_name('x', k)] * 1e6:9.3f}" for k in range(1, 7))
        + f"{r['x_rms_m'] * 1e6:10.3f}{r['x_mean_m'] * 1e6:12.2f}"
        + (f"   sensitive: mean of {r['members']}" if r["members"] > 1 else "   regular")
    )
for r in amps[amps.members > 1].to_dict("records"):
    print(
        f"{r['case']}: members' SD "
        + ", ".join(f"{k}xBPFO {r[line_name('x', k) + '_sd'] * 1e6:.3f}" for k in range(1, 7))
        + f", x rms {r['x_rms_m_sd'] * 1e6:.3f} um"
    )

# %% [markdown]
# ## 3. Rotor orbit
#
# The centre of the inner ring moves mostly along the load (X); the defect at 0° drives it along X.

# %%
fig, ax = plt.subplots(figsize=(4.8, 4.4))
last = steady.t >= steady.t[-1] - 10 / bpfo
for i, color in ((0, COLORS["healthy"]), (1, COLORS["defect"])):
    ax.plot(steady.x[i, last] * 1e6, steady.y[i, last] * 1e6, color=color, lw=0.6, label=cases[i].label)
ax.set_xlabel("$x$ (along the load) [µm]")
ax.set_ylabel("$y$ [µm]")
ax.set_aspect("equal", adjustable="datalim")
ax.set_title(
    f"Orbit of the rotor centre over 10 ball passes\n{width_mm:g} mm defect at {position_deg:g}°, {rig.load:g} N, "
    f"{rig.shaft_speed_rpm:.0f} rpm, paper K",
    fontsize=9,
)
ax.legend(loc="upper left")
save_figure(fig, "x04_orbit")
plt.show()

# %% [markdown]
# ## 4. Variants under the paper's ambiguities (`fig09_time_waveform_v2`)
#
# With the Hertz constant of Eqs. 7a-7c (notebook 02) the rotor is six times
# stiffer, its natural frequency moves up (notebook 02 prints it), and the same pulse throws it off the
# balls: the response is an order of magnitude larger and no longer dominated by one harmonic. The
# sign of the pulse matters little with the paper's K (table above).

# %%
fig, axes = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True)
for ax, (i, j, name) in zip(
    axes, ((0, 1, "paper K = 1.57e9 N/m$^{1.5}$"), (3, 4, f"Hertz K = {K_hertz / 1e9:.2f}e9 N/m$^{{1.5}}$"))
):
    ax.plot(
        (steady.t[window] - t_discard) * 1e3,
        steady.x[i, window] * 1e6,
        color=COLORS["healthy"],
        lw=1.0,
        label="healthy",
    )
    ax.plot(
        (steady.t[window] - t_discard) * 1e3, steady.x[j, window] * 1e6, color=COLORS["defect"], lw=1.0, label="defect"
    )
    ax.set_ylabel("displacement $x$ [µm]")
    note = (
        f"sensitive: one of {int(amps.members[j])} ensemble members shown, their RMS "
        f"{amps.x_rms_m[j] * 1e6:.1f} ± {amps.x_rms_m_sd[j] * 1e6:.1f} µm (SD)"
        if amps.members[j] > 1
        else "regular: twins started a hair apart stay together"
    )
    ax.set_title(f"{name}; {note}", fontsize=9, loc="left")
fig.legend(*axes[0].get_legend_handles_labels(), loc="upper right", ncol=2)
axes[1].set_xlabel(f"time after t = {t_discard:g} s [ms]")
fig.suptitle(f"Fig. 9 under the two readings of K ({width_mm:g} mm at {position_deg:g}°, {rig.load:g} N)", fontsize=10)
save_figure(fig, "fig09_time_waveform_v2")
plt.show()

# %% [markdown]
# ## 5. The integrator: which "Euler's method"?
#
# Linearised about the static equilibrium, the rotor is a damped oscillator with
# $\omega_n = \sqrt{k/M}$ and $\zeta = C/2M\omega_n$. Per step, forward Euler multiplies the
# amplitude by $|1 + \lambda\Delta t| = \sqrt{1 - 2\zeta\omega_n\Delta t + \omega_n^2\Delta t^2}$,
# which exceeds 1 unless $\Delta t < 2\zeta/\omega_n = C/k$; semi-implicit (symplectic) Euler
# is stable up to $\Delta t < 2/\omega_n$. The paper's step is above the first bound and far below
# the second.

# %%
# NBVAL_CHECK_OUTPUT
lin = bm.linearised_rotor(rig)  # at the rig's load, with the bearing's K (the paper's)
wn, zeta = lin.omega_n, lin.zeta
lam = complex(-zeta * wn, wn * math.sqrt(1 - zeta**2))
growth_fe = abs(1 + lam * dt)
print(f"linearised rotor (paper K, 424 N): f_n = {wn / 2 / math.pi:.0f} Hz, zeta = {zeta:.4f}")
print(
    f"forward Euler: amplification per step at dt = {dt:g} s is {growth_fe:.5f} "
    f"(physical decay per step {math.exp(-zeta * wn * dt):.5f}); x{growth_fe ** round(1 / dt):.2e} per simulated second"
)
for name in ("forward", "semi-implicit", "rk4"):
    print(
        f"stable step, {name:13s}: {bm.stable_step(rig, name):.3g} s ({bm.stable_step(rig, name) / dt:.2f} x the paper's step)"
    )
try:
    bm.simulate(rig, bm.Case(defects=(defect,)), t_end=1.0, dt=dt, integrator="forward")
except bm.IntegrationDiverged as err:
    print("forward Euler at the paper's step:", err)

# %% [markdown]
# The literal forward Euler stops with an error before it overflows; no figure is drawn from a
# diverged run. Semi-implicit Euler converges to the RK4 reference at first order as the step
# shrinks (healthy bearing). With the defect, the pulse's jumps at the edges make every fixed-step
# method first order at best, and the error falls only on average; at the paper's step the error
# over 20 ms is 7.71e-03 of the displacement (8.70e-03 with the defect; printed below).

# %%
T = 0.02
ref = {
    lab: bm.simulate(rig, c, t_end=T, dt=1.25e-7, integrator="rk4", outputs="x").x[0]
    for lab, c in (("healthy", bm.Case()), ("defect", bm.Case(defects=(defect,))))
}
dts = np.array([8e-6, 4e-6, 2e-6, 1e-6, 5e-7])
dts = np.append(dts, dt)
conv = []
for lab, c in (("healthy", bm.Case()), ("defect", bm.Case(defects=(defect,)))):
    for h in sorted(dts):
        r = bm.simulate(rig, c, t_end=T, dt=h, outputs="x")
        # compare on the reference's grid at the samples both have: the end point
        conv.append(
            {
                "case": lab,
                "dt_s": h,
                "error_end_m": abs(r.x[0, -1] - ref[lab][-1]),
                "relative_error_end": abs(r.x[0, -1] - ref[lab][-1]) / abs(ref[lab][-1]),
            }
        )
conv = pd.DataFrame(conv)
save_table(conv, "x04_convergence")

fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8))
h = np.logspace(-7, -4, 200)


def euler_map(s, semi_implicit):
    """One step of (semi-implicit or forward) Euler on x'' = -wn^2 x - 2 zeta wn x', as a matrix on (x, v)."""
    a, b = -(wn**2) * s, 1 - 2 * zeta * wn * s
    if semi_implicit:  # v first, then x with the new v
        return np.array([[1 + a * s, s * b], [a, b]])
    return np.array([[1.0, s], [a, b]])


for name, color in (("forward", "C3"), ("semi-implicit", "C0")):
    g = np.array([max(abs(np.linalg.eigvals(euler_map(s, name == "semi-implicit")))) for s in h])
    axes[0].semilogx(h, g, color=color, label=name)
axes[0].axhline(1, color="k", lw=0.8)
axes[0].semilogx(h, np.exp(-zeta * wn * h), color="0.5", lw=0.8, ls="--", label="the exact decay per step")
axes[0].axvline(dt, color="k", lw=0.8, ls=":")
axes[0].annotate("paper's step", (dt, 1.004), xytext=(4, 0), textcoords="offset points", fontsize=8)
axes[0].set_ylim(0.99, 1.006)
axes[0].set_xlabel("time step $\\Delta t$ [s]")
axes[0].set_ylabel("amplitude factor per step [–]")
axes[0].set_title("Linearised rotor (paper K, 424 N)", fontsize=9)
axes[0].legend(loc="lower left")
for lab, color in (("healthy", COLORS["healthy"]), ("defect", COLORS["defect"])):
    sub = conv[conv.case == lab]
    axes[1].loglog(sub.dt_s, sub.relative_error_end, "o-", color=color, label=f"semi-implicit Euler, {lab}")
guide = np.array([5e-7, dt])
axes[1].loglog(
    guide,
    conv[conv.case == "healthy"].sort_values("dt_s").relative_error_end.iloc[0] * guide / guide[0],
    "k--",
    lw=0.8,
    label="slope 1 (first order)",
)
axes[1].axvline(dt, color="k", lw=0.8, ls=":")
axes[1].set_xlabel("time step $\\Delta t$ [s]")
axes[1].set_ylabel("relative error of $x$ at 20 ms vs RK4 [–]")
axes[1].set_title("Convergence to a reference run (RK4 at a step of 1.25e-7 s)", fontsize=9)
axes[1].legend(loc="upper left")
save_figure(fig, "x04_integrators")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for r in conv[np.isclose(conv.dt_s, dt)].itertuples():
    print(f"semi-implicit Euler at the paper's step, {r.case}: relative error at 20 ms {r.relative_error_end:.2e}")
hv = conv[conv.case == "healthy"].sort_values("dt_s")
orders = np.log2(hv.error_end_m.values[1:] / hv.error_end_m.values[:-1]) / np.log2(
    hv.dt_s.values[1:] / hv.dt_s.values[:-1]
)
print("observed orders (healthy):", " ".join(f"{o:.2f}" for o in orders))

# %% [markdown]
# ## 6. What the pulse shape changes, and whether the paper's step resolves it
#
# The paper argues for the Hermite pulse against the rectangular, triangular and half-sine ones.
# The same 1 mm defect at 0° with each shape (same depth), at the paper's step and at a quarter of
# it: a 1 mm defect is crossed in only 24 steps (`docs/model_notes.md`), so the step must be shown adequate.
# The Hermite pulse is the most step-sensitive (its jumps of ±h at the edges), by about 2 % in RMS.

# %%
shape_cases = [
    bm.Case(defects=(bm.Defect.from_mm_deg(width_mm, position_deg, shape=sh),), label=sh)
    for sh in ("hermite", "hermite_flipped", "half_sine", "triangular", "rectangular")
]
shape_rows = []
for h in (dt, dt / 4):
    r = bm.simulate(rig, shape_cases, t_end=t_end, dt=h, outputs=("x",)).after(t_discard)
    mm = measures_table(amplitude_measures(r, bpfo), ["label", "x_rms_m", "x_bpfo_line_m", "x_3bpfo_line_m"])
    shape_rows.append(mm.rename(columns={"label": "shape"}).assign(dt_s=h))
shapes = pd.concat(shape_rows, ignore_index=True)[["shape", "dt_s", "x_rms_m", "x_bpfo_line_m", "x_3bpfo_line_m"]]
save_table(shapes, "x04_pulse_shapes_response")

fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6))
names = [c.label for c in shape_cases]
xpos = np.arange(len(names))
for ax, col, ylabel in (
    (axes[0], "x_rms_m", "RMS of $x$ about its mean [µm]"),
    (axes[1], "x_bpfo_line_m", "line at BPFO in $x$ [µm]"),
):
    for k, (h, color, name) in enumerate(
        ((dt, COLORS["defect"], f"dt = {dt:g} s (paper)"), (dt / 4, COLORS["model"], f"dt/4 = {dt / 4:.4g} s"))
    ):
        vals = shapes[np.isclose(shapes.dt_s, h)].set_index("shape").loc[names, col] * 1e6
        ax.bar(xpos + (k - 0.5) * 0.38, vals, width=0.38, color=color, label=name)
    ax.set_xticks(
        xpos,
        [
            n.replace("hermite_flipped", "Hermite, flipped").replace("hermite", "Hermite").replace("_", "-")
            for n in names
        ],
        rotation=25,
        ha="right",
    )
    ax.set_ylabel(ylabel)
axes[0].axhline(
    amps.set_index("case").loc["healthy", "x_rms_m"] * 1e6, color=COLORS["healthy"], ls="--", label="healthy"
)
axes[0].legend(loc="upper left")
fig.suptitle(
    f"Response to a {width_mm:g} mm defect at {position_deg:g}° with each pulse shape, {rig.load:g} N", fontsize=10
)
save_figure(fig, "x04_pulse_shapes_response")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
wide = shapes.pivot(index="shape", columns="dt_s", values="x_rms_m").loc[names] * 1e6
for name, row in wide.iterrows():
    coarse, fine = row[dt], row[dt / 4]
    print(
        f"{name:16s}: x rms {coarse:.3f} um at the paper's step, {fine:.3f} um at dt/4 ({100 * (coarse / fine - 1):+.1f} %)"
    )

# %% [markdown]
# ## Differences from the paper
#
# * **Euler's method.** The literal forward Euler is unstable at the paper's step for this rotor
#   (its bound is C/k ≈ 8e-6 s); the model integrates with semi-implicit Euler, which is what
#   the paper's method must have been to give bounded results.
# * **Dominant harmonics.** The paper reports dominant peaks at BPFO and 2xBPFO. With its stated
#   K the rotor resonates near 3xBPFO and the largest line is 3xBPFO (table above): *not
#   reproduced*. BPFO and 2xBPFO are present and raised by the defect.
# * **K.** With the Hertz K the response to the same pulse is violent (the rotor leaves the
#   balls); see `fig09_time_waveform_v2`.
# * **Pulse shape.** The shape changes the level by a factor of two at the same depth (rectangular
#   4.0 µm RMS against Hermite 2.0 µm, section 6); the paper compares the shapes only in words.
#
# ## Summary
#
# A 1 mm defect at 0° under 424 N adds a burst at every ball pass; the spectrum shows BPFO and its
# harmonics, with the healthy bearing's varying-compliance line at BPFO as the baseline. The
# paper's step is stable only with the semi-implicit form of Euler's method.
#
# ## References
# * C. S. Sunnersjö, J. Sound Vib. 58 (1978) 363-373 (varying compliance).
# * E. Hairer, C. Lubich, G. Wanner, *Geometric Numerical Integration*, 2nd ed. (symplectic Euler).
