# %% [markdown]
# # 12 · A rolling-element defect (the paper's future work), checked against CWRU's ball records
#
# The third location: a defect on one ball. The ball spins about its own axis at omega_b
# relative to the cage and is carried round by the cage at omega_c, so the defect meets the outer
# race once per spin turn and the inner race half a turn later: impacts at 2 x BSF (CWRU's
# "rolling element" multiple 4.7135 f_s is 2 x BSF). Which ball carries it is a parameter; that
# ball goes round with the cage, so the impacts grow and fade at the cage frequency FTF as it
# passes through the load zone, and the envelope shows sidebands at 2 x BSF ± FTF. As for the inner
# race (notebook 11), nothing imposes that modulation: it comes from Eqs. (10)-(11).
#
# **How each contact is modelled** (`bearingmodel/defects/ball.py`). The ball's two contacts, with
# the outer and the inner race, lie on one radial line, in series; the contact law of Eq. (6b)
# acts on the ball's total deflection. While the defect faces a race, it opens a gap Delta in the
# ball's deflection of Eq. (5b), with the pulse shape of the race defects (the paper's Hermite
# pulse by default). The gap's depth is the geometric drop of that race into the defect
# (`bm.geometric_depth`): against the convex inner race the two sags add; against the outer race
# the race is taken as flat. The drop of a gap of chord L between a ball and the outer race is the
# same whether the gap is on the ball or on the race (the two sags enter symmetrically), so a ball
# defect meets the outer race with the same depth as an outer-race defect of its width; the
# reproduction takes the outer race as flat (notebook 03), and so does this. With its curvature
# both would drop 17 % less (notebook 11, section 1). **Left out:** the ball's spin axis
# is fixed (on a real ball it wanders, and the defect may leave the contact track for a while:
# one reason Smith & Randall 2015 found many ball records undiagnosable); no slip of the ball or
# the cage; no mass or inertia of the ball itself (it is where the cage puts it); no cage contact.

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=12_rolling_element P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.

# %% tags=["parameters"]
rig_name = "kulkarni2014"  # bearingmodel/tables/rigs.csv: the paper's rotor and 6205 at 424 N, 2400 rpm
width_mm = 1.0  # defect width along the ball's great circle [mm]
position_deg = 0.0  # angle on the ball facing the outer race at t = 0 [deg]
ball = 0  # the ball that carries the defect (0: the ball at the cage angle, on the load line at t = 0)
t_end = 3.0  # simulated time [s]
t_discard = 1.0  # start-up transient dropped [s]
band_hz = (2000.0, 5500.0)  # envelope band, the same for model and CWRU (as in notebooks 09, 11; docs/data.md)
positions_deg = list(range(0, 360, 30))  # position on the ball [deg]
widths_mm = [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0]  # size study [mm]
record_t_kept = 10.0  # model time kept beside each record [s]: 0.1 Hz bins, as the 10 s records
turns_impacts = 3  # cage turns followed encounter by encounter
clear_line_ratio = 20.0  # a line "clear" if it stands this many times above the median envelope level (as in 09, 11)
records = [f"cwru_{n}" for n in (118, 119, 120, 121, 185, 186, 187, 188, 222, 223, 224, 225, 3005, 3006, 3007, 3008)]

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
defect = bm.Defect.from_mm_deg(width_mm, position_deg, location="ball", ball=ball)
eq = bm.static_equilibrium(b, rig.load)
w_spin = defect.site.relative_speed(b, rig.shaft_speed)

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"{b.name} at {f.shaft:g} Hz: BSF = {f.bsf:.3f} Hz, 2 x BSF = {f.two_bsf:.3f} Hz = {f.two_bsf / f.shaft:.4f} f_s "
    f"(CWRU: 4.7135), FTF = {f.ftf:.3f} Hz = {f.ftf / f.shaft:.5f} f_s (CWRU: 0.39828)"
)
(off_o, h_o), (off_i, h_i) = defect.contacts(b)
print(
    f"{width_mm:g} mm on the ball spans {math.degrees(defect.angular_width(b)):.2f} deg of it; depth against the outer race "
    f"{h_o * 1e6:.2f} um, against the inner {h_i * 1e6:.2f} um (half a spin turn later); each contact lasts "
    f"{defect.angular_width(b) / w_spin * 1e3:.3f} ms ({defect.stay_instants(b, w_spin, bm.PAPER_DT):.1f} steps)"
)

# %% [markdown]
# ## 1. The pulse on its ball, and what the rotor does with it
#
# Top: Delta of the ball that carries the defect over one cage turn (1/FTF): a pulse every
# 1/(2 BSF), alternately at the outer and the inner race, the inner one deeper. The shading marks
# the times that ball is inside the static load zone. Bottom: the acceleration along the load.

# %%
res = bm.simulate(rig, [bm.Case(label="healthy"), bm.Case(defects=(defect,), label="ball")], t_end=t_end)
# the two runs checked for sensitivity (twins a hair apart, notebook 15): is each one draw of many?
# (base=res: the runs just made are the twins' reference, not run again)
checked_runs = sv.check(rig, res.cases, t_end=t_end, t_settle=t_discard, base=res).rename(
    columns={"verdict": "sensitivity"}
)
save_table(checked_runs.assign(members=1), "x12_sensitivity")
steady = res.after(t_discard)
t = steady.t
spin = w_spin * t
ball_angle = bm.cage_speed(b, rig.shaft_speed) * t + 2 * math.pi * ball / b.n_balls
show = t < t[0] + 1.0 / f.ftf
delta = defect.additional_deflection(b, spin[show])
in_zone = np.abs(np.angle(np.exp(1j * ball_angle[show]))) < eq.zone_half_angle

fig, axes = pulse_and_response(
    (t[show] - t[0]) * 1e3,
    delta,
    in_zone,
    steady.ax[0][show],
    steady.ax[1][show],
    delta_label=f"Δ of ball {ball} [µm]",
    defect_label="ball defect",
    title=f"Ball defect {width_mm:g} mm, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm): pulses every 1/(2·BSF), outer and inner race in turn\n"
    f"(shaded: its ball inside the static load zone, ±{math.degrees(eq.zone_half_angle):.0f}°)",
    xlabel=f"time after {t_discard:g} s [ms]   (one cage turn = {1e3 / f.ftf:.1f} ms)",
    lw=0.6,
)
save_figure(fig, "x12_defect_pulse")
save_table(
    pd.DataFrame(
        {
            "t_s": t[show],
            "ball_in_zone": in_zone,
            "delta_m": delta,
            "ax_healthy_m_s2": steady.ax[0][show],
            "ax_defect_m_s2": steady.ax[1][show],
        }
    ),
    "x12_defect_pulse",
)
plt.show()

# %% [markdown]
# ## 2. Spectrum and envelope spectrum: 2 x BSF and its sidebands at the cage frequency
#
# As in notebook 11, the healthy lines (grey) are the varying compliance at multiples of BPFO and
# the hump is the rotor's own mode, which every impact excites; it rings on after the defect's ball
# has left the load zone (section 1, bottom).

# %%
n_fft = bm.fast_length(steady.t.size)  # cut to a length that FFTs fast (a few per cent shorter)
spec = bm.amplitude_spectrum(steady.ax[:, :n_fft], steady.sample_rate, window="hann")
env = bm.envelope_spectrum(steady.ax[:, :n_fft], steady.sample_rate, band=band_hz)
found = bm.read_line_and_sidebands(
    bm.Spectrum(env.freq, env.amplitude[1], env.window), f.two_bsf, f.ftf, clear_line_ratio
)
ftf_line = bm.find_line(bm.Spectrum(env.freq, env.amplitude[1], env.window), f.ftf, 0.2 * f.ftf)

fig, axes = spectrum_and_envelope(spec, env, defect_label="ball defect", band=band_hz, env_fmax=600.0)
mark_harmonics(axes[0], f.bsf, label="BSF", fmax=1200, orders=(2, 4, 6, 8, 10, 12))
mark_sidebands(axes[0], f.two_bsf, f.ftf, n=2, label="FTF", top=0.8)
mark_harmonics(axes[1], f.bsf, label="BSF", fmax=600, orders=(2, 4, 6))
mark_sidebands(axes[1], f.two_bsf, f.ftf, n=2, label="FTF", top=0.8)
mark_harmonics(axes[1], f.ftf, n=1, label="FTF", color=COLORS["shaft"], fmax=40)
fig.suptitle(
    "Spectrum (top) and envelope spectrum (bottom) of the acceleration, ball defect\n"
    f"{width_mm:g} mm wide on ball {ball}, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm)",
    fontsize=10,
)
fig.subplots_adjust(top=0.84)
save_figure(fig, "x12_spectra")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(
    f"envelope: line at {found['line_hz']:.2f} Hz (2 x BSF {f.two_bsf:.2f} Hz, bin {env.resolution:.2f} Hz), "
    f"{found['line_to_median']:.0f}x the median level; sidebands at {found['lower_hz']:.2f} and {found['upper_hz']:.2f} Hz "
    f"(spacing {found['spacing_hz']:.2f} Hz, FTF {f.ftf:.2f} Hz), (lower + upper)/line = {found['sideband_ratio']:.2f}; "
    f"line at FTF: {ftf_line.freq:.2f} Hz, {ftf_line.to_floor:.0f}x the median level"
)
assert abs(found["line_hz"] - f.two_bsf) <= env.resolution and abs(found["spacing_hz"] - f.ftf) <= env.resolution
save_table(
    pd.DataFrame(
        [
            {
                "two_bsf_hz": f.two_bsf,
                "ftf_hz": f.ftf,
                "resolution_hz": env.resolution,
                **{k: v for k, v in found.items() if k != "clear"},
                "ftf_line_hz": ftf_line.freq,
                "ftf_line_to_median": ftf_line.to_floor,
            }
        ]
    ),
    "x12_envelope_lines",
)

# %% [markdown]
# ## 3. Position on the ball, which ball, and size, batched
#
# The position on the ball and the ball's index only set the phases of the spin and of the cage
# at t = 0; after the transient the level should not depend on them (a check). The size study runs
# the widths of 07 on the ball: the RMS grows with the depth (as L²); the line at 2 x BSF grows and
# then falls at the largest widths, where the response turns irregular (printed below), and the
# pressing half of the Hermite pulse, as deep as the defect, makes the RMS jump at the largest one.

# %%
pos_ds, ball_ds = (
    bm.sweep(rig, t_end=t_end, t_discard=t_discard, defect=defect, simulate_kwargs=dict(outputs=("x", "ax")), **axis)
    for axis in ({"position": np.radians(positions_deg)}, {"ball": list(range(b.n_balls))})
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
    return sv.checked_measures(rig, d, lambda e: amplitude_measures(cut_to_fast_length(e), f.two_bsf, name="2bsf"))


cols = ["x_rms_m", "x_2bsf_line_m", "ax_rms_m_s2", "ax_2bsf_line_m_s2"]
cols += [c + "_sd" for c in cols] + ["sensitivity", "members"]
pos_table = measures_table(checked(pos_ds), ["position"] + cols)
pos_table = pos_table.rename(columns={"position": "position_rad"})
pos_table.insert(0, "position_deg", positions_deg)
ball_table = measures_table(checked(ball_ds), ["ball"] + cols)
size_m = checked(size_ds)
size_table = measures_table(size_m.sel(defective=True), ["width"] + cols).rename(columns={"width": "width_m"})
size_table["depth_outer_m"] = [bm.Defect(0.0, w, location="ball").contacts(b)[0][1] for w in size_table.width_m]
size_table["depth_inner_m"] = [bm.Defect(0.0, w, location="ball").contacts(b)[1][1] for w in size_table.width_m]
save_table(pos_table, "x12_amplitude_vs_position")
save_table(ball_table, "x12_amplitude_vs_ball")
save_table(size_table, "x12_amplitude_vs_size")
healthy_m = size_m.sel(defective=False).squeeze()

fig, axes = plt.subplots(1, 3, figsize=(11.5, 4.2), sharey=True)
for ax, x, tab, xlabel in (
    (axes[0], pos_table.position_deg, pos_table, "defect position on the ball at t = 0 [deg]"),
    (axes[1], ball_table.ball, ball_table, "ball carrying the defect [index]"),
    (axes[2], size_table.width_m * 1e3, size_table, "defect width $L$ on the ball [mm]"),
):
    plot_checked(ax, x, tab, "ax_rms_m_s2", color=COLORS["defect"], label="RMS of $a_x$", log=True)
    plot_checked(ax, x, tab, "ax_2bsf_line_m_s2", marker="s", color="C0", label="line at 2×BSF in $a_x$", log=True)
    ax.set_xlabel(xlabel)
axes[2].axhline(float(healthy_m["ax_rms_m_s2"]), color=COLORS["healthy"], ls="--", label="healthy, RMS")
axes[0].set_xticks(range(0, 361, 90))
axes[0].set_ylabel("acceleration [m/s²]")
axes[0].set_ylim(1e-4, 1e3)
fig.legend(*axes[2].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=8, frameon=False)
axes[0].set_title(f"position ({width_mm:g} mm wide, on ball {ball})", fontsize=9)
axes[1].set_title(f"ball ({width_mm:g} mm wide, at {position_deg:g}°)", fontsize=9)
axes[2].set_title(f"size (on ball {ball}, at {position_deg:g}°)", fontsize=9)
fig.suptitle(
    f"Ball defect: vibration against position, ball and size, {rig.load:g} N, {f.shaft:g} Hz ({f.shaft * 60:g} rpm)",
    fontsize=10,
)
fig.subplots_adjust(wspace=0.12, top=0.84, bottom=0.25)
save_figure(fig, "x12_position_ball_and_size")
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for name, tab in (("position on the ball", pos_table), ("ball index", ball_table)):
    v = tab.ax_rms_m_s2
    print(f"{name}: RMS of a_x {v.min():.3g} to {v.max():.3g} m/s^2 ({100 * (v.max() / v.min() - 1):.1f} % spread)")
print(
    "size: RMS of a_x "
    + ", ".join(f"{w * 1e3:g} mm {v:.3g}" for w, v in zip(size_table.width_m, size_table.ax_rms_m_s2))
    + f" m/s^2 (healthy {float(healthy_m['ax_rms_m_s2']):.3g})"
)

# %%
# NBVAL_CHECK_OUTPUT
top = size_table.loc[size_table.ax_2bsf_line_m_s2.idxmax()]
print(
    f"line at 2xBSF in a_x largest at {top.width_m * 1e3:g} mm ({top.ax_2bsf_line_m_s2:.3g} m/s^2); at "
    f"{size_table.width_m.iloc[-1] * 1e3:g} mm {size_table.ax_2bsf_line_m_s2.iloc[-1]:.3g} m/s^2, depth against the inner race "
    f"{size_table.depth_inner_m.iloc[-1] * 1e6:.0f} um"
)

# %% [markdown]
# ## 4. Where the defect acts, and all three locations at once
#
# As for the inner race (notebook 11, section 4): the change each encounter makes to the load of
# the defect's ball, over `turns_impacts` cage turns, for the Hermite pulse and a gap-only one. Then
# one case that carries an outer-race, an inner-race and a ball defect together, run in one batch
# with each alone: the envelope of the combined case shows all three lines.

# %%
pulses = {"hermite": "Hermite (paper)", "half_sine": "half-sine (gap only)"}
impact_runs = bm.simulate(
    rig,
    [
        bm.Case(defects=(bm.Defect.from_mm_deg(width_mm, position_deg, location="ball", ball=ball, shape=sh),))
        for sh in pulses
    ],
    t_end=t_discard + turns_impacts / f.ftf,
    outputs=("x", "y"),
).after(t_discard)
impacts = pd.concat([defect_impacts(impact_runs, k).assign(shape=sh) for k, sh in enumerate(pulses)], ignore_index=True)
save_table(impacts, "x12_impacts")
trio = {loc: bm.Defect.from_mm_deg(width_mm, 0.0, location=loc) for loc in ("outer", "inner", "ball")}
mixed = bm.simulate(
    rig,
    [bm.Case(defects=(d,), label=loc) for loc, d in trio.items()]
    + [bm.Case(defects=tuple(trio.values()), label="all three")],
    t_end=t_end,
    outputs=("ax",),
).after(t_discard)
mixed_rows = []
n_mixed = bm.fast_length(mixed.t.size)
mixed_env = bm.envelope_spectrum(mixed.ax[:, :n_mixed], mixed.sample_rate, band=band_hz)
for k, c in enumerate(mixed.cases):
    for loc, d in trio.items():
        fl = d.site.characteristic_frequency(f)
        one = bm.Spectrum(mixed_env.freq, mixed_env.amplitude[k], mixed_env.window)
        got = bm.read_line_and_sidebands(one, fl, f.ftf, clear_line_ratio)
        mixed_rows.append(
            {
                "case": c.label,
                "line": loc,
                "expected_hz": fl,
                "found_hz": got["line_hz"],
                "line_to_median": got["line_to_median"],
                "clear": got["clear"],
            }
        )
mixed_table = pd.DataFrame(mixed_rows)
save_table(mixed_table, "x12_all_locations")

# %%
# NBVAL_CHECK_OUTPUT
for sh in pulses:
    got = impacts[impacts["shape"] == sh]
    hit = got[got.impact_n > 0]
    print(
        f"{sh:9s}: {len(got)} encounters in {turns_impacts:g} cage turns, {len(hit)} change the ball's load, all within "
        f"+-{hit.ball_angle_deg.abs().max():.1f} deg of the load line (static zone +-{math.degrees(eq.zone_half_angle):.1f} deg)"
    )
for r in mixed_table.itertuples():
    if r.case == "all three" or r.case == r.line:
        print(
            f"{r.case:9s} {r.line:5s} line: expected {r.expected_hz:7.2f} Hz, found {r.found_hz:7.2f} Hz, "
            f"{r.line_to_median:6.0f}x the median ({'clear' if r.clear else 'not clear'})"
        )

# %% [markdown]
# ## 5. Against measurement: CWRU's ball records
#
# The same reading as for the inner race (notebook 11): the model's 2 x BSF at each record's speed,
# the largest line of the record's envelope spectrum within ±FTF/2 of it, its ratio to the median
# level, and the sidebands at ±FTF; the model at the record's speed with a defect of the record's
# EDM diameter on ball 0, at the paper's 424 N (CWRU's radial load is not published), run as long
# as a record (0.1 Hz bins). `diagnosable` is this notebook's rough rule (a fixed band, a line 20
# times the median inside a window of ±FTF/2), much weaker than Smith & Randall's methods; their
# grades (as transcribed) stand beside it, and `what_it_shows` says which of the two found what.
# Where the rule finds no clear line, the largest bin of the window is floor, and its frequency
# (and "error") means nothing. Records 3005-3008 (0.028 in) were made on NTN bearings of
# unpublished geometry: the 6205's kinematics are assumed for them; a line at the 6205's 2 x BSF
# there says only that the NTN bearing has about the 6205's ratio of ball to pitch diameter, which
# is all 2 x BSF / f_s depends on. As in notebook 11, the geometric drop takes the EDM pit as a
# groove across the whole contact.

# %%
table, recs, envelopes = compare_with_records(
    rig, records, "ball", band_hz, clear_line_ratio, t_discard + record_t_kept, t_discard
)


def why(r):
    """What the record shows, read from this notebook's rule and Smith & Randall's grade."""
    sr = str(r.smith_randall_2015)
    if r.diagnosable:
        return "clear line here" + (
            "; Smith & Randall also find it" if sr.startswith("Y") else f"; Smith & Randall: {sr}"
        )
    if sr.startswith("Y"):
        return "no clear line with this fixed-band rule; Smith & Randall's methods find it (graded Y)"
    if sr.startswith("P"):
        return "no clear line; Smith & Randall: partly diagnosable"
    return "no clear line; Smith & Randall: not diagnosable by any of their methods"


table["what_it_shows"] = [why(r) for r in table.itertuples()]
save_table(table, "x12_ball_records")

# %%
# NBVAL_CHECK_OUTPUT
for r in table.itertuples():
    print(
        f"{r.record:9s} {r.fault_size_m * 1e3:4.2f} mm {r.motor_load_hp:.0f} hp  2xBSF model {r.model_hz:6.2f} Hz, "
        f"measured {r.measured_hz:6.2f} Hz ({r.error_pct:+5.2f} %), line/median {r.line_to_median:5.1f} "
        f"({'clear' if r.diagnosable else 'no clear line'}; S&R {r.smith_randall_2015}); FTF sidebands "
        f"{r.sideband_spacing_measured_hz:5.2f} Hz apart (FTF {r.sideband_hz:5.2f}); model line {r.model_line_hz:6.2f} Hz, "
        f"line/median {r.model_line_to_median:5.0f}: {r.what_it_shows}"
    )
clear = table[table.diagnosable]
skf = table[table.geometry_published]
print(
    f"SKF ball records with a clear line: {int(skf.diagnosable.sum())} of {len(skf)}; "
    f"graded Y by Smith & Randall: {', '.join(skf.record[skf.smith_randall_2015.str.startswith('Y')])}"
)
print(
    f"clear 2xBSF lines: {len(clear)} of {len(table)} records ({', '.join(clear.record) or 'none'}); "
    f"their |error| {clear.error_pct.abs().min():.2f} to {clear.error_pct.abs().max():.2f} %; "
    f"records Smith & Randall grade Y: {', '.join(table.record[table.smith_randall_2015.str.startswith('Y')])}"
)
print(
    f"model: clear line in {int(table.model_line_to_median.ge(clear_line_ratio).sum())} of {len(table)}, "
    f"|model line - 2xBSF| <= {np.max(np.abs(table.model_line_hz - table.model_hz)):.2f} Hz"
)

# %%
zero_hp = [n for n in records if recs[n].meta["load"] == "0"]
pairs = envelope_rows(table, envelopes, zero_hp, orders=(2, 4))
fig, axes = envelope_pairs(
    pairs,
    (
        f"measured (CWRU, drive end, 0 hp; envelope of {band_hz[0]:g}-{band_hz[1]:g} Hz)",
        f"model at the record's speed and fault size ({rig.load:g} N assumed)",
    ),
    fmax=320.0,
    line_label="BSF",
    spacing_label="FTF",
    orders=(2, 4),
    sideband_top=0.78,  # the dotted sideband lines stop below the labels at the top (2×BSF)
)
# the measured records' strongest lines are at the shaft rate f_s and its multiples: marked there
# (dash-dot; the multiples short, below the other labels), f_s labelled once per panel
shaft_hz = table.set_index("record").shaft_hz
for ax, row in zip(axes[:, 0], pairs):
    fs_rec = float(shaft_hz[row["record"]])
    for k in range(1, int(ax.get_xlim()[1] // fs_rec) + 1):
        ax.axvline(k * fs_rec, ymax=0.92 if k == 1 else 0.72, color="C4", lw=0.8, ls="-.", alpha=0.8, zorder=0)
    label_line(ax, fs_rec, 0.92, "$f_s$", "C4")
fig.suptitle("Ball faults: envelope spectra, 2×BSF ± k·FTF marked; measured: also k·$f_s$ (shaft rate)", fontsize=10)
save_figure(fig, "x12_cwru_envelopes")
save_table(marked_lines(pairs, (2, 4), "BSF", "FTF"), "x12_cwru_envelopes")
plt.show()

# %% [markdown]
# ## Summary
#
# * A defect on one ball gives what the kinematics say it should: its envelope line at 2 x BSF
#   within a bin, sidebands at ± FTF and a line at FTF, because its ball carries it in and out of
#   the load zone once per cage turn (sections 1-2). The position on the ball and the choice of
#   ball change only phases (section 3, spreads printed). As on the inner race, a gap-only pulse
#   acts only near the load zone, the Hermite pulse well beyond it (section 4, angles printed).
# * Defects of all three locations in one case give all three lines in one envelope spectrum
#   (section 4).
# * On CWRU's ball records this notebook's rough rule finds a clear line in none of the SKF records,
#   not even in those Smith & Randall grade diagnosable with their more advanced methods (section
#   5 prints which). The only clear lines are in three of the NTN records, whose geometry is not
#   published; there a line at the 6205's 2 x BSF says only that the two bearings have about the
#   same ratio of ball to pitch diameter, and their sidebands are not spaced at the FTF (printed).
#   Where the rule finds no clear line, the frequency of the largest bin in its window is floor and
#   means nothing.
# * The model, with its fixed spin axis, no slip and a load zone set by an assumed 424 N, shows a
#   clear line for every record. What it leaves out may be what hides real ball faults (a ball's
#   spin axis wanders, so the defect leaves the contact track for a while; the ball and cage slip):
#   a hypothesis this model cannot test, since it has none of them.
#
# ## References
# * P. G. Kulkarni, A. D. Sahasrabudhe, "A dynamic model of ball bearing for simulating localized defects
#   on outer race using cubic hermite spline", J. Mech. Sci. Technol. (2014), the paper
#   reproduced here (Section 5: future work).
# * T. A. Harris, *Rolling Bearing Analysis*, 4th ed., ch. 8 (ball spin; defect frequencies).
# * R. B. Randall, J. Antoni, Mech. Syst. Signal Process. 25 (2011) 485-520 (envelope analysis).
# * W. A. Smith, R. B. Randall, Mech. Syst. Signal Process. 64-65 (2015) 100-131 (the CWRU benchmark).
# * N. Sawalhi, R. B. Randall, Mech. Syst. Signal Process. 22 (2008) 1924-1951 (defect geometry).
