# %% [markdown]
# # 11 · An inner-race defect (the paper's future work), checked against CWRU's inner-race records
#
# The paper models an outer-race defect and names other locations as future work (Section 5).
# Here the same model carries a defect on the inner raceway: the ring turns with the shaft, so the
# defect stands at omega_s t + position and a ball meets it at BPFI. Nothing else changes: the
# defect opens a gap in the ball's contact of Eq. (5b) while a ball is in it, and Eqs. (10)-(11)
# do the rest. In particular there is **no modulation term**: whatever shaft-rate modulation the
# response shows comes from the defect moving through the load zone, where the balls carry load,
# and out of it, where they do not.
#
# The defect is one small module (`bearingmodel/defects/inner.py`): its frame (the shaft), the
# sense in which balls cross it (backwards: the ring overtakes the cage), the radius its width is
# measured on (the inner raceway, R_i = (d_m - D)/2) and the drop of a ball into it. That drop
# takes both curvatures (section 1). The notebook follows 04-08: the pulse, the response and its
# spectra with the characteristic lines, the load-zone physics, position and size, then the
# measured CWRU inner-race records.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=11_inner_race P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # bearingmodel/tables/rigs.csv: the paper's rotor and 6205 at 424 N, 2400 rpm
width_mm = 1.0  # defect width along the inner raceway [mm]
position_deg = 0.0  # entry edge on the inner ring at t = 0 [deg from +X]
t_end = 3.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped [s]
band_hz = (2000.0, 5500.0)  # envelope band, the same for model and CWRU (as in notebook 09; docs/data.md)
clearances_um = [0.0, 5.0, 10.0, 20.0, 40.0, 80.0]  # load-zone study [um]
lz_t_kept = 4.0  # simulated time kept in the clearance study [s] (0.25 Hz bins)
turns_impacts = 40  # shaft turns followed encounter by encounter
out_of_zone_start_deg = 110.0  # the short zero-clearance check: defect position at t = 0 [deg]
out_of_zone_t = 7.5e-3  # and its length [s]
positions_deg = list(range(0, 360, 30))  # position study [deg]
widths_mm = [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]  # size study [mm]
record_t_kept = 10.0  # model time kept beside each record [s]: 0.1 Hz bins, as the 10 s records
clear_line_ratio = 20.0  # a line "clear" if it stands this many times above the median envelope level (as in 09)
records = [f"cwru_{n}" for n in (105, 106, 107, 108, 169, 170, 171, 172, 209, 210, 211, 212, 3001, 3002, 3003, 3004)]

# %%
import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

import bearingmodel as bm
from bearingmodel.analysis import chaos as sv
from bearingmodel.analysis.measures import amplitude_measures, cut_to_fast_length, measures_table
from bearingmodel.model.impacts import defect_impacts
from bearingmodel.plotting import (
    COLORS,
    envelope_pairs,
    label_line,
    mark_harmonics,
    mark_sidebands,
    plot_checked,
    pulse_and_response,
    save_figure,
    save_table,
    spectrum_and_envelope,
    use_style,
)
from studies.comparison import compare_with_records, envelope_rows, marked_lines

use_style()
rig = bm.load_rig(rig_name)


b = rig.bearing
f = bm.defect_frequencies(b, rig.shaft_speed)
defect = bm.Defect.from_mm_deg(width_mm, position_deg, location="inner")
eq = bm.static_equilibrium(b, rig.load)

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"{b.name} at {f.shaft:g} Hz: BPFI = {f.bpfi:.3f} Hz = {f.bpfi / f.shaft:.4f} f_s (CWRU: 5.4152), "
    f"BPFO = {f.bpfo:.3f} Hz, FTF = {f.ftf:.3f} Hz"
)
print(
    f"static load zone at {rig.load:g} N, {b.clearance * 1e6:g} um clearance: +-{math.degrees(eq.zone_half_angle):.1f} deg; "
    f"a ball crosses the {width_mm:g} mm defect in {defect.angular_width(b) / defect.site.relative_speed(b, rig.shaft_speed) * 1e3:.3f} ms "
    f"({defect.stay_instants(b, defect.site.relative_speed(b, rig.shaft_speed), bm.PAPER_DT):.1f} steps of {bm.PAPER_DT:g} s)"
)

# %% [markdown]
# ## 1. The depth of the defect: a ball on a convex race
#
# A ball resting across a gap of chord L touches both edges. On the inner ring the edges lie at
# sqrt(R_i² - L²/4) from the ring's centre and the ball's centre a further sqrt(r² - L²/4) out,
# instead of R_i + r: it drops by the sum of the two sags, (r - sqrt(r² - L²/4)) + (R_i - sqrt(R_i² - L²/4))
# (the geometry of Sawalhi & Randall 2008 and Ahmadi et al. 2015; `bm.geometric_depth` with
# `race_radius=R_i`). On the concave outer ring the two sags subtract. The reproduction of the paper
# (notebook 03) took the outer race as flat, the ball's sag alone, and keeps it; the table shows what
# each choice gives. A defect on a ball (notebook 12) meets both races and drops by the same rules.

# %%
R_i, R_o = b.inner_raceway_radius, b.outer_raceway_radius
depths = pd.DataFrame(
    {
        "width_m": [w * 1e-3 for w in (0.5, 1.0, 1.5, 2.0)],
    }
)
depths["outer_flat_m"] = [bm.geometric_depth(b.ball_diameter, w) for w in depths.width_m]
depths["outer_curved_m"] = [bm.geometric_depth(b.ball_diameter, w, race_radius=-R_o) for w in depths.width_m]
depths["inner_m"] = [bm.geometric_depth(b.ball_diameter, w, race_radius=R_i) for w in depths.width_m]
depths["inner_default_m"] = [bm.Defect(0.0, w, location="inner").amplitude(b) for w in depths.width_m]
save_table(depths, "x11_geometric_depth")

# %%
# NBVAL_CHECK_OUTPUT
print(f"R_i = {R_i * 1e3:.3f} mm, R_o = {R_o * 1e3:.3f} mm, ball radius {b.ball_diameter / 2 * 1e3:.3f} mm")
for r in depths.itertuples():
    print(
        f"L = {r.width_m * 1e3:.1f} mm: outer race flat {r.outer_flat_m * 1e6:6.2f} um (used), with its curvature "
        f"{r.outer_curved_m * 1e6:6.2f} um ({100 * (r.outer_curved_m / r.outer_flat_m - 1):+.0f} %); inner race "
        f"{r.inner_m * 1e6:6.2f} um ({100 * (r.inner_m / r.outer_flat_m - 1):+.0f} % over the flat drop)"
    )
assert np.allclose(depths.inner_default_m, depths.inner_m, rtol=0, atol=0)

# %% [markdown]
# ## 2. The pulse on its own race, and what the rotor does with it
#
# Top: the additional deflection Delta of Eq. (5b) of every ball over two shaft turns (the paper's
# Hermite pulse: pressed by the depth at entry, unloaded by it at exit). A ball meets the defect
# every 1/BPFI; the shading marks the times the defect stands inside the static load zone (with the
# paper's stated K; the Hertz K of Eqs. 7a-7c makes the zone narrower, section 4 prints by how
# much). Bottom: the acceleration along the load, with the defect and without: each crossing in
# the zone starts a ringing of the rotor's own mode (its frequency is printed in section 3), and
# the Hermite pulse also kicks balls just outside the zone (section 4).

# %%
res = bm.simulate(rig, [bm.Case(label="healthy"), bm.Case(defects=(defect,), label="inner")], t_end=t_end)
# the two runs checked for sensitivity (twins a hair apart, notebook 15): is each one draw of many?
# (base=res: the runs just made are the twins' reference, not run again)
checked_runs = sv.check(rig, res.cases, t_end=t_end, t_settle=t_discard, base=res).rename(
    columns={"verdict": "sensitivity"}
)
save_table(checked_runs.assign(members=1), "x11_sensitivity")
steady = res.after(t_discard)
t = steady.t
theta_s = rig.shaft_speed * t
theta = bm.cage_speed(b, rig.shaft_speed) * t[:, None] + 2 * math.pi * np.arange(b.n_balls) / b.n_balls
show = t < t[0] + 2.0 / f.shaft
delta = np.array([defect.additional_deflection(b, theta[k], theta_s[k]) for k in np.flatnonzero(show)])
defect_angle = np.angle(np.exp(1j * (defect.position + theta_s[show])))
in_zone = np.abs(defect_angle) < eq.zone_half_angle

fig, axes = pulse_and_response(
    (t[show] - t[0]) * 1e3,
    delta,
    in_zone,
    steady.ax[0][show],
    steady.ax[1][show],
    delta_label="Δ of the balls [µm]",
    defect_label="inner-race defect",
    title=f"Inner-race defect {width_mm:g} mm, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm): the pulses every 1/BPFI\n"
    f"(shaded: defect inside the static load zone, ±{math.degrees(eq.zone_half_angle):.0f}°)",
    xlabel=f"time after {t_discard:g} s [ms]   (one shaft turn = {1e3 / f.shaft:g} ms)",
)
save_figure(fig, "x11_defect_pulse")
pulse_table = pd.DataFrame({"t_s": t[show], "defect_in_zone": in_zone})
for i in range(b.n_balls):
    pulse_table[f"delta_ball{i}_m"] = delta[:, i]
pulse_table["ax_healthy_m_s2"] = steady.ax[0][show]
pulse_table["ax_defect_m_s2"] = steady.ax[1][show]
save_table(pulse_table, "x11_defect_pulse")
plt.show()

# %% [markdown]
# ## 3. Spectrum and envelope spectrum: BPFI and its sidebands at the shaft rate
#
# In the spectrum (top) the healthy bearing's lines (grey) sit at multiples of BPFO = Z x FTF: the
# ball set's stiffness varies as the balls pass the load line (varying compliance, Sunnersjö 1978).
# The hump of the defective bearing's spectrum is the rotor's own mode on its contacts (frequency
# printed below), which every impact excites. The envelope spectrum (bottom) of the band the
# CWRU records are read in shows BPFI, its sidebands BPFI ± k f_s and the shaft rate itself.

# %%
n_fft = bm.fast_length(steady.t.size)  # cut to a length that FFTs fast (a few per cent shorter)
spec = bm.amplitude_spectrum(steady.ax[:, :n_fft], steady.sample_rate, window="hann")
env = bm.envelope_spectrum(steady.ax[:, :n_fft], steady.sample_rate, band=band_hz)
env_one = bm.Spectrum(env.freq, env.amplitude[1], env.window)
line = bm.find_line(env_one, f.bpfi, 0.5 * f.shaft)
lo, hi = bm.sidebands(env_one, line.freq, f.shaft, 0.2 * f.shaft)
shaft_line = bm.find_line(env_one, f.shaft, 0.2 * f.shaft)

fig, axes = spectrum_and_envelope(spec, env, defect_label="inner-race defect", band=band_hz, env_fmax=700.0)
mark_harmonics(axes[0], f.bpfi, n=5, label="BPFI", fmax=1200)
mark_sidebands(axes[0], f.bpfi, f.shaft, n=2, top=0.8)
mark_harmonics(axes[1], f.bpfi, n=3, label="BPFI", fmax=700)
mark_sidebands(axes[1], f.bpfi, f.shaft, n=2, top=0.8)
mark_harmonics(axes[1], f.shaft, n=2, label="$f_s$", color=COLORS["shaft"], fmax=90)
fig.suptitle(
    "Spectrum (top) and envelope spectrum (bottom) of the acceleration, inner-race defect\n"
    f"{width_mm:g} mm wide, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm)",
    fontsize=10,
)
fig.subplots_adjust(top=0.84)
save_figure(fig, "x11_spectra")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"the rotor's mode on the linearised contacts at {rig.load:g} N: "
    f"{bm.linearised_rotor(rig, rig.load).omega_n / (2 * math.pi):.0f} Hz"
)
print(
    f"envelope: line at {line.freq:.2f} Hz (BPFI {f.bpfi:.2f} Hz, bin {env.resolution:.2f} Hz), {line.to_floor:.0f}x the median level; "
    f"sidebands at {lo.freq:.2f} and {hi.freq:.2f} Hz (spacing {(hi.freq - lo.freq) / 2:.2f} Hz, f_s = {f.shaft:g} Hz), "
    f"(lower + upper)/line = {(lo.amplitude + hi.amplitude) / line.amplitude:.2f}; line at f_s: {shaft_line.freq:.2f} Hz, "
    f"{shaft_line.amplitude / line.amplitude:.2f} of the BPFI line"
)
assert abs(line.freq - f.bpfi) <= env.resolution and abs((hi.freq - lo.freq) / 2 - f.shaft) <= env.resolution
save_table(
    pd.DataFrame(
        [
            {
                "bpfi_hz": f.bpfi,
                "shaft_hz": f.shaft,
                "resolution_hz": env.resolution,
                "line_hz": line.freq,
                "line_to_median": line.to_floor,
                "sideband_lower_hz": lo.freq,
                "sideband_upper_hz": hi.freq,
                "sideband_ratio": (lo.amplitude + hi.amplitude) / line.amplitude,
                "shaft_line_hz": shaft_line.freq,
                "shaft_line_to_bpfi_line": shaft_line.amplitude / line.amplitude,
            }
        ]
    ),
    "x11_envelope_lines",
)

# %% [markdown]
# ## 4. The load zone makes the modulation
#
# **Where the defect acts.** `bearingmodel.model.impacts.defect_impacts` follows every encounter of a ball with the
# defect and the change dQ it makes to that ball's load (Eq. 6a from the run's x, y, with and
# without Delta). Over many shaft turns the defect meets balls at every angle; a ball outside the
# load zone carries no load, so a defect that only opens a gap (Delta >= 0: `half_sine`,
# `rectangular`) cannot change it. The paper's Hermite pulse also *presses* the ball, by the full
# depth at entry (Delta = -depth, Eq. 9c taken literally, notebook 03); that half reaches every
# ball whose gap is smaller than the depth, out to cos psi = (gamma - depth)/delta_r in the static
# equilibrium. Both are run for `turns_impacts` shaft turns after the transient.
#
# **A check to the bit.** With zero clearance the static zone is exactly the loaded half (±90°). A
# defect that stays between `out_of_zone_start_deg` and the angle printed below during a short run
# is crossed by unloaded balls only: with a gap-only pulse the response is the healthy one to the
# bit; with the Hermite pulse it is not.
#
# **The narrower the zone, the deeper the modulation.** The clearance narrows the static zone
# (±90° at zero clearance, ±66° at the paper's 20 µm). The modulation index of the envelope,
# m = (A(BPFI - f_s) + A(BPFI + f_s)) / A(BPFI), sums both sidebands: 100 % sinusoidal amplitude
# modulation gives m = 1, an on/off gate of shrinking duty tends to m = 2. It is read for every
# clearance and both pulses in one batched run.

# %%
pulses = {"hermite": "Hermite (paper, pressing then opening)", "half_sine": "half-sine (gap only)"}
impact_runs = bm.simulate(
    rig,
    [bm.Case(defects=(bm.Defect.from_mm_deg(width_mm, position_deg, location="inner", shape=sh),)) for sh in pulses],
    t_end=t_discard + turns_impacts / f.shaft,
    outputs=("x", "y"),
).after(t_discard)
impacts = pd.concat([defect_impacts(impact_runs, k).assign(shape=sh) for k, sh in enumerate(pulses)], ignore_index=True)
save_table(impacts, "x11_impacts")
h_inner = defect.amplitude(b)
reach = math.degrees(math.acos(max(-1.0, (b.clearance - h_inner) / eq.delta_r)))
eq_hertz = bm.static_equilibrium(b, rig.load, stiffness=bm.bearing_stiffness(b))

# %%
# NBVAL_CHECK_OUTPUT
for sh in pulses:
    got = impacts[impacts["shape"] == sh]
    hit = got[got.impact_n > 0]
    print(
        f"{sh:9s}: {len(got)} encounters in {turns_impacts:g} turns, {len(hit)} change a ball's load, all within "
        f"+-{hit.ball_angle_deg.abs().max():.1f} deg of the load line; largest change {hit.impact_n.max():.3g} N"
    )
print(
    f"static zone +-{math.degrees(eq.zone_half_angle):.1f} deg (K = {b.load_deflection_constant:.3g} N/m^1.5, the paper's); "
    f"the Hermite pulse's static reach +-{reach:.1f} deg (depth {h_inner * 1e6:.2f} um, delta_r {eq.delta_r * 1e6:.2f} um); "
    f"with the Hertz K ({bm.bearing_stiffness(b):.3g} N/m^1.5) the static zone would be +-{math.degrees(eq_hertz.zone_half_angle):.1f} deg"
)

# %%
out_cases = [bm.Case(clearance=0.0)] + [
    bm.Case(
        clearance=0.0,
        defects=(bm.Defect.from_mm_deg(width_mm, out_of_zone_start_deg, location="inner", shape=s),),
        label=s,
    )
    for s in ("half_sine", "rectangular", "hermite")
]
out = bm.simulate(rig, out_cases, t_end=out_of_zone_t, outputs=("x", "y"))
crossings = defect_impacts(out, 1)
swept = out_of_zone_start_deg + math.degrees(rig.shaft_speed * out_of_zone_t)
in_zone_swing = np.abs(steady.x[1] - steady.x[1].mean()).max()

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"defect swept from {out_of_zone_start_deg:g} to {swept:.0f} deg in {out_of_zone_t * 1e3:g} ms, zero clearance (zone +-90 deg): "
    f"{len(crossings)} crossings by balls at {', '.join(f'{v:.0f}' for v in crossings.ball_angle_deg)} deg"
)
for k, c in enumerate(out_cases[1:], start=1):
    diff = np.abs(out.x[k] - out.x[0]).max()
    note = (
        "identical to the bit"
        if diff == 0
        else f"differs: {diff / in_zone_swing:.2g} of the swing an in-zone defect makes"
    )
    print(f"  {c.label:12s} max |x - x_healthy| = {diff:.3g} m ({note})")

# %%
lz = bm.sweep(
    rig,
    t_end=t_discard + lz_t_kept,
    t_discard=t_discard,
    defect=defect,
    shape=list(pulses),
    clearance=np.array(clearances_um) * 1e-6,
    simulate_kwargs=dict(outputs=("ax",)),
)


def modulation(d):
    """The envelope's line at BPFI and the modulation index m = (lower + upper sideband) / line."""
    n = bm.fast_length(d.sizes["time"])
    env = bm.envelope_spectrum(d["ax"].values[:, :n], d.attrs["sample_rate_Hz"], band=band_hz)
    at = lambda fr: env.amplitude_at(fr, tolerance=env.resolution)[0]  # noqa: E731
    carrier = at(f.bpfi)
    return pd.DataFrame(
        {"env_bpfi_line_m_s2": carrier, "modulation_index": (at(f.bpfi - f.shaft) + at(f.bpfi + f.shaft)) / carrier}
    )


# each case checked for sensitivity; a sensitive one reports its ensemble's mean (notebook 15)
lz_m = sv.checked_measures(rig, lz, modulation)
zone = {c: math.degrees(bm.static_equilibrium(b, rig.load, clearance=c * 1e-6).zone_half_angle) for c in clearances_um}
lz_table = pd.concat(
    [
        pd.DataFrame(
            {
                "shape": lz["shape"].values,
                "clearance_m": lz["clearance"].values,
                "zone_half_angle_deg": [zone[round(c * 1e6, 9)] for c in lz["clearance"].values],
            }
        ),
        lz_m.drop(columns=[c for c in lz_m.columns if c.endswith("_se")]),
    ],
    axis=1,
)
save_table(lz_table, "x11_load_zone")

fig, axes = plt.subplots(1, 2, figsize=(11.0, 4.6))
for (sh, name), color, marker in zip(pulses.items(), (COLORS["defect"], "C0"), ("o", "s")):
    got = impacts[(impacts["shape"] == sh) & (impacts.impact_n > 0)]
    axes[0].semilogy(got.ball_angle_deg, got.impact_n, marker, ms=3, color=color, alpha=0.7, label=name)
    t = lz_table[lz_table["shape"] == sh]
    axes[1].errorbar(
        t.clearance_m * 1e6,
        t.modulation_index,
        yerr=t.modulation_index_sd,
        fmt=marker + "-",
        capsize=2,
        color=color,
        label=f"$m$, {name}",
    )
for sign in (-1, 1):
    axes[0].axvline(sign * math.degrees(eq.zone_half_angle), color=COLORS["shaft"], ls="--", lw=1)
    axes[0].axvline(sign * reach, color=COLORS["defect"], ls=":", lw=1)
label_line(axes[0], math.degrees(eq.zone_half_angle), 0.98, "static zone", COLORS["shaft"])
label_line(axes[0], reach, 0.9, "Hermite reach", COLORS["defect"])
axes[0].set_xlim(-180, 180)
axes[0].set_xticks(range(-180, 181, 60))
axes[0].set_xlabel("angle of the ball at the encounter, from the load line [deg]")
axes[0].set_ylabel("change of that ball's load |dQ| [N]")
axes[0].set_title(f"where the defect acts ({turns_impacts:g} shaft turns, {b.clearance * 1e6:g} µm)", fontsize=9)
axes[0].set_ylim(0.1, 3 * impacts.impact_n.max())
axes[0].legend(loc="upper center", bbox_to_anchor=(0.5, -0.17), ncol=2)
axes[1].set_xlabel("radial clearance γ [µm]")
axes[1].set_ylabel("modulation index $m$ [–]")
axes[1].set_ylim(0, 2.1)
axes[1].axhline(2.0, color="0.6", lw=0.8, ls=":")
ax2 = axes[1].twinx()
ax2.plot(clearances_um, list(zone.values()), "^--", color=COLORS["shaft"], label="static zone half-angle ψ$_l$")
ax2.set_ylabel("load zone half-angle ψ$_l$ [deg]", color=COLORS["shaft"])
ax2.spines["right"].set_visible(True)
ax2.grid(False)
h1, l1 = axes[1].get_legend_handles_labels()
h2, l2 = ax2.get_legend_handles_labels()
axes[1].legend(h1 + h2, l1 + l2, loc="upper center", bbox_to_anchor=(0.5, -0.17), ncol=2)
axes[1].set_title("shaft-rate modulation against clearance", fontsize=9)
fig.subplots_adjust(wspace=0.45, bottom=0.3, right=0.9)
save_figure(fig, "x11_load_zone")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for sh in pulses:
    t = lz_table[lz_table["shape"] == sh]
    print(
        f"{sh:9s}: m = "
        + ", ".join(
            f"{m:.2f}" + (f" +- {sd:.2f} (sensitive, mean of {n})" if n > 1 else "")
            for m, sd, n in zip(t.modulation_index, t.modulation_index_sd, t.members)
        )
        + f" at {', '.join(f'{c * 1e6:g}' for c in t.clearance_m)} um (zones "
        + ", ".join(f"{z:.0f}" for z in t.zone_half_angle_deg)
        + f" deg); rises at every step: {bool(np.all(np.diff(t.modulation_index) > 0))}; "
        f"last/first {t.modulation_index.iloc[-1] / t.modulation_index.iloc[0]:.2f}"
    )

# %% [markdown]
# ## 5. Position and size, batched
#
# The position is where the defect stands at t = 0; the ring carries it through every angle, so
# after the transient the position changes the phase of the response, not its level (a check).
# The size study runs the widths of 07 on the inner ring (depth: the inner race's geometric drop,
# which grows as L²): the RMS grows steadily; the line at BPFI in the acceleration grows and then
# falls again at the largest widths (printed below), where the response turns irregular and its
# energy leaves the BPFI line, as for the outer race in 07.

# %%
pos_ds = bm.sweep(
    rig,
    t_end=t_end,
    t_discard=t_discard,
    defect=defect,
    position=np.radians(positions_deg),
    simulate_kwargs=dict(outputs=("x", "ax")),
)
size_ds = bm.sweep(
    rig,
    t_end=t_end,
    t_discard=t_discard,
    defect=defect,
    width=np.array(widths_mm) * 1e-3,
    healthy=True,
    simulate_kwargs=dict(outputs=("x", "ax")),
)


def checked(d):
    """The amplitude measures of sweep ``d``, each case checked for sensitivity (a sensitive case:
    the mean of an ensemble, notebook 15)."""
    return sv.checked_measures(rig, d, lambda e: amplitude_measures(cut_to_fast_length(e), f.bpfi, name="bpfi"))


pos_m = checked(pos_ds)
size_m = checked(size_ds)
cols = ["x_rms_m", "x_bpfi_line_m", "ax_rms_m_s2", "ax_bpfi_line_m_s2"]
cols += [c + "_sd" for c in cols] + ["sensitivity", "members"]
pos_table = measures_table(pos_m, ["position"] + cols).rename(columns={"position": "position_rad"})
pos_table.insert(0, "position_deg", positions_deg)
size_table = measures_table(size_m.sel(defective=True), ["width"] + cols).rename(columns={"width": "width_m"})
size_table["depth_m"] = size_ds.sel(defective=True)["defect_amplitude"].values[:, 0]
save_table(pos_table, "x11_amplitude_vs_position")
save_table(size_table, "x11_amplitude_vs_size")
healthy_m = size_m.sel(defective=False).squeeze()

fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.2))
for ax, x, tab in ((axes[0], pos_table.position_deg, pos_table), (axes[1], size_table.width_m * 1e3, size_table)):
    plot_checked(ax, x, tab, "ax_rms_m_s2", color=COLORS["defect"], label="RMS of $a_x$", log=True)
    plot_checked(ax, x, tab, "ax_bpfi_line_m_s2", marker="s", color="C0", label="line at BPFI in $a_x$", log=True)
axes[0].set_xlabel("defect position on the inner ring at t = 0 [deg]")
axes[0].set_ylabel("acceleration [m/s²]")
axes[0].set_ylim(1e-3, 3e3)  # the scale of the size panel
axes[0].set_xticks(range(0, 361, 60))
axes[0].set_title(f"position ({width_mm:g} mm wide; the ring carries it round)", fontsize=9)
axes[1].axhline(float(healthy_m["ax_rms_m_s2"]), color=COLORS["healthy"], ls="--", label="healthy, RMS")
axes[1].set_xlabel("defect width $L$ on the inner raceway [mm]")
axes[1].set_ylabel("acceleration [m/s²]")
axes[1].set_ylim(1e-3, 3e3)
fig.legend(*axes[1].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=8, frameon=False)
axes[1].set_title(f"size (at {position_deg:g}°)", fontsize=9)
fig.suptitle(
    f"Inner-race defect: vibration against position and size, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm)",
    fontsize=10,
)
fig.subplots_adjust(wspace=0.3, top=0.86, bottom=0.25)
save_figure(fig, "x11_position_and_size")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
spread = pos_table.ax_rms_m_s2.max() / pos_table.ax_rms_m_s2.min() - 1
print(
    f"position: RMS of a_x {pos_table.ax_rms_m_s2.min():.3g} to {pos_table.ax_rms_m_s2.max():.3g} m/s^2 "
    f"({100 * spread:.1f} % spread over {len(positions_deg)} positions)"
)
print(
    "size: RMS of a_x "
    + ", ".join(f"{w * 1e3:g} mm {v:.3g}" for w, v in zip(size_table.width_m, size_table.ax_rms_m_s2))
    + f" m/s^2 (healthy {float(healthy_m['ax_rms_m_s2']):.3g})"
)
top = size_table.loc[size_table.ax_bpfi_line_m_s2.idxmax()]
print(
    f"line at BPFI in a_x largest at {top.width_m * 1e3:g} mm ({top.ax_bpfi_line_m_s2:.3g} m/s^2); at "
    f"{size_table.width_m.iloc[-1] * 1e3:g} mm {size_table.ax_bpfi_line_m_s2.iloc[-1]:.3g} m/s^2"
)

# %% [markdown]
# ## 6. Against measurement: CWRU's inner-race records
#
# For each record (12 kHz, drive end): the model's BPFI at the record's speed (the 6205's
# kinematics, Eqs. 1-3), the largest line of the record's envelope spectrum within ±f_s/2 of it
# (a window that cannot reach the sidebands), its ratio to the median envelope level, and the
# first sidebands, looked for within ±0.2 f_s of the found line ± f_s. A record is called
# diagnosable here if its line stands at least `clear_line_ratio` times above the median inside its
# window (the rough rule of notebook 09: a fixed band and a threshold, much weaker than Smith &
# Randall's methods, whose grades are printed beside it). The model runs at every record's speed with a defect of
# the record's EDM diameter on the inner raceway (depth: its geometric drop), at the paper's 424 N:
# CWRU's radial load is not published (its "hp" are motor torque, Smith & Randall 2015, §4), so
# only the kinematics and the sideband ratio are set side by side, not amplitudes. The model's run
# is as long as a record, so both spectra have 0.1 Hz bins. One more limit of the comparison: the
# geometric drop takes the defect as a groove across the whole contact, while CWRU's faults are
# round EDM pits of the diameters above; a ball whose contact is wider than the pit drops less.
#
# Records 3001-3004 (0.028 in) were made on **NTN** bearings whose geometry CWRU does not publish;
# the 6205's kinematics are assumed for them, and their files store no speed (the nominal one is
# used). A mismatch there says nothing about the model.

# %%
table, recs, envelopes = compare_with_records(
    rig, records, "inner", band_hz, clear_line_ratio, t_discard + record_t_kept, t_discard
)
record_bin = 1.0 / min(r.duration for r in recs.values())  # the coarsest record's bin [Hz]
save_table(table, "x11_inner_race_records")

# %%
# NBVAL_CHECK_OUTPUT
for r in table.itertuples():
    print(
        f"{r.record:9s} {r.fault_size_m * 1e3:4.2f} mm {r.motor_load_hp:.0f} hp  BPFI model {r.model_hz:6.2f} Hz, "
        f"measured {r.measured_hz:6.2f} Hz ({r.error_pct:+5.2f} %), line/median {r.line_to_median:5.0f} "
        f"({'clear' if r.diagnosable else 'no clear line'}; S&R {r.smith_randall_2015}); sideband spacing "
        f"{r.sideband_spacing_measured_hz:5.2f} Hz (f_s {r.shaft_hz:5.2f}), ratio measured {r.sideband_ratio_measured:4.2f}, "
        f"model {r.sideband_ratio_model:4.2f}"
    )
skf = table[table.geometry_published]
print(
    f"SKF records: |BPFI error| {skf.error_pct.abs().min():.2f} to {skf.error_pct.abs().max():.2f} % "
    f"(all within 1 %: {bool((skf.error_pct.abs() < 1).all())}); clear lines {int(skf.diagnosable.sum())} of {len(skf)}; "
    f"sideband spacing within one bin ({record_bin:.3f} Hz) of f_s: "
    f"{int((abs(skf.sideband_spacing_measured_hz - skf.shaft_hz) <= record_bin).sum())} of {len(skf)}"
)
assert (skf.error_pct.abs() < 1).all(), "the model's BPFI must lie within 1 % of every SKF inner-race record's line"

# %%
zero_hp = [n for n in records if recs[n].meta["load"] == "0"]
pairs = envelope_rows(table, envelopes, zero_hp)
fig, axes = envelope_pairs(
    pairs,
    (
        f"measured (CWRU, drive end, 0 hp; envelope of {band_hz[0]:g}-{band_hz[1]:g} Hz)",
        f"model at the record's speed and fault size ({rig.load:g} N assumed)",
    ),
)
fig.suptitle("Inner-race faults: envelope spectra, BPFI ± k·$f_s$ marked", fontsize=10)
save_figure(fig, "x11_cwru_envelopes")
save_table(marked_lines(pairs, (1, 2, 3), "BPFI", "fs"), "x11_cwru_envelopes")
plt.show()

# %% [markdown]
# ## Summary
#
# * The defect on the inner ring needs no modulation term: the envelope of the model's response has
#   its line at BPFI (within a bin of Eqs. 1-3), sidebands at BPFI ± f_s and a line at f_s, all from
#   the defect moving in and out of the load zone (sections 3-4).
# * Where the defect acts is set by the pulse. A gap-only pulse changes balls' loads only in the
#   dynamic load zone, a few degrees wider than the static one, and a pure gap outside the zone
#   leaves the rotor as the healthy one to the bit. The paper's Hermite pulse presses the ball by
#   the full depth at entry and so reaches balls well outside the zone, out to about its static
#   reach (section 4 prints both angles). The numbers of this notebook use the Hermite pulse, the
#   paper's stated intention for the inner race (its Conclusion 5); the gap-only pulse is the
#   alternative a user can pick (`shape="half_sine"`).
# * The modulation index rises with the clearance for both pulses, but very differently: strongly
#   for the Hermite pulse, whose pressing half acts round most of the bearing at small clearance,
#   and only slightly (and not at every step) for the gap-only pulse, which is near the on/off
#   limit of m = 2 at every clearance (section 4). The expectation that the modulation deepens as
#   the zone narrows holds, but its size here is mostly the pulse's doing.
# * On CWRU's SKF inner-race records the measured line lies within the percentages printed in
#   section 6 of the model's BPFI, and the sideband spacing equals the shaft speed within a bin. The
#   ratio of the sidebands to the line differs between model and records: the model's load zone is
#   set by an assumed 424 N, CWRU's by a load that is not published (and, for 169-172, by the
#   looseness Smith & Randall describe), so it is reported, not fitted.
# * The NTN records 3001-3004 show no clear line near the 6205's BPFI, and Smith & Randall found
#   them undiagnosable; with their geometry unknown nothing more can be said about the model there.
# * Checked in `tests/test_inner_and_ball.py` rather than here: the lines of a second bearing (the
#   6203, at its own multiples), a defect of zero depth equal to the healthy bearing to the bit at
#   every location, and defects of all three locations in one case and in mixed batches
#   (`tests/test_locations.py`; notebook 12 runs such a case).
#
# ## References
# * P. G. Kulkarni, A. D. Sahasrabudhe, "A dynamic model of ball bearing for simulating localized defects
#   on outer race using cubic hermite spline", J. Mech. Sci. Technol. (2014), the paper
#   reproduced here (Section 5: future work).
# * N. Sawalhi, R. B. Randall, Mech. Syst. Signal Process. 22 (2008) 1924-1951 (defect geometry).
# * A. M. Ahmadi, D. Petersen, C. Howard, Mech. Syst. Signal Process. 52-53 (2015) 309-326.
# * R. B. Randall, J. Antoni, Mech. Syst. Signal Process. 25 (2011) 485-520 (envelope analysis).
# * W. A. Smith, R. B. Randall, Mech. Syst. Signal Process. 64-65 (2015) 100-131 (the CWRU benchmark).
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., ch. 7 (load zone with clearance).
