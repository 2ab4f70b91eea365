# %% [markdown]
# # 10 · The paper's claims, one by one
#
# Every statement of the paper's results and conclusions, with its words, the number this model
# gives and a verdict: *reproduced*, *partly* or *not*, with the reason; the paper's future work
# (its Conclusion 5: inner-race and ball defects), done here, is marked *extended*. The numbers are read from
# the tables the other notebooks wrote (`results/tables/`), so this notebook runs last
# (`make figures` orders it) and nothing here is typed in by hand except the paper's words.
#
# Some cases of this model are chaotic (notebook 15), and a single run's amplitude is then one draw
# from a distribution. Every notebook checks the runs behind its numbers (`sensitivity.check`:
# twins started a hair apart) and reports a sensitive case as the mean of an ensemble with its
# spread. The column `sensitivity` says which: *regular* (one run, checked), *ensemble* (means ±
# the members' standard deviation), or *no simulation*; `checked_in` names the tables (and the rows)
# that carry each run's verdict. `tests/test_claims.py` reads them and fails on a claim whose
# numbers come from sensitive runs but carry no spread (it checks each claim as a whole).

# %% [markdown]
# Parameters (papermill): the cell below holds every choice this notebook makes; `make figures`
# runs it as it stands, and `make quick NB=10_paper_claims P="-p name value"` reruns it with other values
# into `build/quick/` (papermill inserts the new values after this cell). A code cell that starts
# with `# NBVAL_CHECK_OUTPUT` prints numbers that `make test` compares with the committed copy
# (nbval), so a change that moves one of them fails the tests.
#
# Where the tables are read from.

# %% tags=["parameters"]
tables_dir = ""  # empty: results/tables (or $BEARINGMODEL_RESULTS/tables)

# %%
from pathlib import Path

import pandas as pd

import bearingmodel as bm
from bearingmodel.plotting import results_dir, save_table, save_text

T = Path(tables_dir) if tables_dir else results_dir() / "tables"
rig = bm.load_rig("kulkarni2014")
f = bm.defect_frequencies(rig.bearing, rig.shaft_speed)
wc = bm.cage_speed(rig.bearing, rig.shaft_speed)
h04 = pd.read_csv(T / "x04_harmonic_amplitudes.csv").set_index("case")
pos = pd.read_csv(T / "fig11_amplitude_vs_position.csv").set_index("position_deg")
load = pd.read_csv(T / "fig13_amplitude_vs_load.csv")
size = pd.read_csv(T / "fig14_amplitude_vs_size.csv")
two = pd.read_csv(T / "fig15_two_defects.csv").set_index("configuration")
conv = pd.read_csv(T / "x04_convergence.csv")
exp = pd.read_csv(T / "x09_experimental_comparison.csv").set_index("record")
ir_lines = pd.read_csv(T / "x11_envelope_lines.csv").iloc[0]
ir_zone = pd.read_csv(T / "x11_load_zone.csv")
ir_rec = pd.read_csv(T / "x11_inner_race_records.csv").set_index("record")
ball_lines = pd.read_csv(T / "x12_envelope_lines.csv").iloc[0]
ball_rec = pd.read_csv(T / "x12_ball_records.csv").set_index("record")
sensor = pd.read_csv(T / "x13_model_vs_measured.csv")
sensor_summary = pd.read_csv(T / "x13_summary.csv").set_index(["dataset", "quantity"])

# %%
claims = []


def sensitivity_of(checked):
    """The cases behind a claim, as their notebooks checked them (`sensitivity.check`, notebook 15):
    ``checked`` lists (table, pandas query or None); every table carries a verdict per case
    (``sensitivity``, or ``model_sensitivity`` where measured and model rows share it) and the
    ensemble members behind its numbers. Returns (the column's text, the ``checked_in`` column)."""
    if isinstance(checked, str):  # a number that needs no run of the model, and why
        return f"no simulation: {checked}", ""
    if not checked:
        return "no simulation", ""
    verdicts, members = [], []
    for name, query in checked:
        t = pd.read_csv(T / f"{name}.csv")
        t = t.query(query) if query else t
        col = "sensitivity" if "sensitivity" in t else "model_sensitivity"
        mem = "members" if "members" in t else "model_members"
        verdicts += list(t[col])
        members += list(t[mem])
    sens = [m for v, m in zip(verdicts, members) if v == "sensitive"]
    where = "; ".join(f"{name}.csv" + (f"[{query}]" if query else "") for name, query in checked)
    if not sens:
        return f"regular: {len(verdicts)} value{'s' if len(verdicts) != 1 else ''}, from runs checked regular", where
    return (
        f"ensemble: {len(sens)} of {len(verdicts)} values from sensitive runs, each a mean of {int(min(sens))} members ± SD",
        where,
    )


def pm(value, sd, members, fmt=".2f", scale=1.0):
    """A number as the table prints it: ``value`` alone for one run checked regular, ``value ± sd``
    (the members' standard deviation) for an ensemble mean."""
    v = f"{value * scale:{fmt}}"
    return v if members <= 1 else f"{v} ± {sd * scale:.2g}"


def claim(section, words, ours, verdict, reason, notebook, checked=()):
    text, where = sensitivity_of(checked)
    claims.append(
        {
            "section": section,
            "paper_says": words,
            "this_model": ours,
            "verdict": verdict,
            "reason": reason,
            "notebook": notebook,
            "sensitivity": text,
            "checked_in": where,
        }
    )


claim(
    "3.1",
    "Cage speed omega_c = 100 rad/sec",
    f"{wc:.2f} rad/s",
    "reproduced",
    "the paper rounds Eq. 2",
    "01_kinematics",
)
claim(
    "3.1",
    "Ball pass frequency of outer race fod = 144 Hz",
    f"{f.bpfo:.2f} Hz",
    "reproduced",
    f"the paper rounds up ({100 * (144 / f.bpfo - 1):+.1f} %)",
    "01_kinematics",
)
claim(
    "2.2",
    "The value of K for 6205 bearing is 49582 N/mm",
    f"Hertz Eqs. 7a-7c: {bm.bearing_stiffness(rig.bearing):.3g} N/m^1.5 at f = 0.52; the paper's value as N/mm^1.5: {bm.PAPER_K:.3g}",
    "not",
    "six times below the Hertz value of the paper's own Eqs. 7a-7c, units unclear; the reproduction uses the stated value",
    "02_stiffness",
)
claim(
    "2.3",
    "23 stay instants for 1 mm defect size",
    f"{bm.Defect.from_mm_deg(1.0).stay_instants(rig.bearing, wc, bm.PAPER_DT):.1f} stay instants",
    "partly",
    "derived from the raceway arc and the step; 23 corresponds to no stated geometry",
    "03_pulse_shape",
)
si = conv[(conv.case == "healthy")].sort_values("dt_s").iloc[-1]
claim(
    "3.1",
    "Using Euler's method Eqs. (10) and (11) are solved ... time step of 1.745e-5 sec",
    f"forward Euler diverges (stable only below {bm.stable_step(rig, 'forward'):.2g} s); semi-implicit Euler is stable, "
    f"{si.relative_error_end:.1e} relative error at 20 ms",
    "partly",
    "only the semi-implicit form of Euler's method is stable at the paper's step",
    "04_time_response",
    [("x04_harmonic_amplitudes", "case in ['healthy', 'defect']")],
)
d, hl = h04.loc["defect"], h04.loc["healthy"]
claim(
    "3.2",
    "The spectra ... shows dominant peak at this frequency [BPFO] and its second harmonic",
    f"1 mm at 0 deg: BPFO {d.x_bpfo_line_m * 1e6:.2f} um, 2xBPFO {d.x_2bpfo_line_m * 1e6:.2f} um, "
    f"3xBPFO {d.x_3bpfo_line_m * 1e6:.2f} um",
    "not",
    f"the rotor's natural frequency ({bm.linearised_rotor(rig, rig.load).natural_frequency:.0f} Hz with the paper's K) "
    "is near 3xBPFO, which dominates",
    "04_time_response",
    [("x04_harmonic_amplitudes", "case == 'defect'")],
)
claim(
    "5 (1)",
    "predicts the presence of fault on the outer race ... by showing peak in the spectrum at the characteristic defect frequency",
    f"BPFO line {d.x_bpfo_line_m * 1e6:.3f} um with the defect, {hl.x_bpfo_line_m * 1e6:.3f} um healthy",
    "partly",
    "a healthy bearing with clearance has a BPFO line too (varying compliance); the defect raises it",
    "04_time_response",
    [("x04_harmonic_amplitudes", "case in ['healthy', 'defect']")],
)
pos_um = pos.select_dtypes("number") * 1e6  # x_rms_m, x_bpfo_line_m, ... in um for the text
imax = pos_um.x_rms_m.idxmax()
mono = bool((pos_um.x_rms_m.loc[imax:90].diff().dropna() <= 0).all())
bp_mono = bool((pos_um.x_bpfo_line_m.loc[0:90].diff().dropna() <= 0).all())
claim(
    "3.2, 5 (2)",
    "When the defect is at 0 degree, i.e. just below the load, the amplitude of vibration is maximum. "
    "As the position of the defect is changed away from this reference position ... the amplitude of vibration reduces",
    f"RMS of x: {pos_um.x_rms_m.loc[0]:.2f} um at 0 deg (max {pos_um.x_rms_m.max():.2f} at {imax:g} deg), "
    f"{pos_um.x_rms_m.loc[60]:.2f} at 60, {pos_um.x_rms_m.loc[90]:.2f} at 90; falls monotonically: {mono}; "
    f"BPFO line monotonic: {bp_mono}",
    "reproduced" if mono else "not",
    "true for the overall level; the BPFO line alone is not monotonic; beyond "
    f"{pos.index[(pos.x_rms_m > 1.01 * hl.x_rms_m) & (pos.index <= 180)].max():g} deg (outside the load zone) the defect changes nothing",
    "05_defect_position",
    [("fig11_amplitude_vs_position", None)],
)
lp = load[(load.stiffness == "paper")]
dl = lp[lp.defective].set_index("load_N")
hl_ = lp[~lp.defective].set_index("load_N")
share = (dl.x_rms_m - hl_.x_rms_m) * 1e6
claim(
    "3.3",
    "for the outer race defect, with the increase in load, there is significant increase in the amplitude level",
    f"0.5 mm at 60 deg, RMS of x: {dl.x_rms_m[212.0] * 1e6:.2f} um at 212 N, peak {dl.x_rms_m.max() * 1e6:.2f} um at "
    f"{dl.x_rms_m.idxmax():g} N, {dl.x_rms_m[848.0] * 1e6:.2f} um at 848 N; defect's share {share.min():+.2f} to {share.max():+.2f} um",
    "partly",
    "the level rises with load to the 3xBPFO resonance and falls past it; most of it is the healthy bearing's",
    "06_radial_load",
    [("fig13_amplitude_vs_load", "stiffness == 'paper'")],
)
sg = size[size.depth_law == "geometric"].set_index("width_m")
at = lambda mm: sg.iloc[int((abs(sg.index - mm * 1e-3)).argmin())]  # noqa: E731
claim(
    "3.4, 5 (2)",
    "the amplitude level increases with the increase in defect size",
    "RMS of x at 0.5/1.0/1.5 mm: "
    + "/".join(pm(at(w).x_rms_m, at(w).x_rms_m_sd, at(w).members, scale=1e6) for w in (0.5, 1.0, 1.5))
    + " um",
    "reproduced",
    "steeper than the paper's figure: above about 1 mm the geometric depth exceeds the loaded ball's static deflection, "
    "and past it the response is multistable and, at the largest sizes, chaotic (1.5 mm: an ensemble mean)",
    "07_defect_size",
    [("fig14_amplitude_vs_size", "depth_law == 'geometric'")],
)
ratio = two.loc["paper pair"].x_rms_m / two.loc["one"].x_rms_m
claim(
    "3.5, 5 (2)",
    "the vibration amplitude is almost doubled in case of two defects 180 deg apart as compared to a single defect",
    f"RMS ratio two/one = {ratio:.3f}",
    "not",
    f"the defect at 180 deg is outside the load zone ({rig.bearing.clearance * 1e6:g} um clearance): its balls carry "
    "no load",
    "08_two_defects",
    [("fig15_two_defects", "configuration in ['one', 'paper pair']")],
)
clear = exp[(exp.fault == "outer race") & (exp.env_line_to_median > 20)]
claim(
    "4",
    "variation of about 4% in the theoretical and experimental values of outer race defect frequency",
    f"CWRU and MFPT records with a clear envelope line: {clear.difference_percent.abs().min():.1f} to "
    f"{clear.difference_percent.abs().max():.1f} % ({len(clear)} records)",
    "reproduced",
    f"the kinematic BPFO matches measured lines within {clear.difference_percent.abs().max():.1f} % (slip), closer than "
    "the paper's rig",
    "09_experimental_comparison",
    "measured lines against the kinematic BPFO (Eqs. 1-3)",
)
sz = exp.loc[["cwru_130", "cwru_197", "cwru_234"]]
claim(
    "4, 5 (1)",
    "with the increase in defect size on outer race, the amplitude of vibration increases as predicted by the theoretical model",
    "CWRU envelope line at BPFO for 0.18/0.36/0.53 mm: "
    + "/".join(f"{v:.2g}" for v in sz.env_line_m_s2)
    + " m/s^2 measured, "
    + "/".join(f"{v:.2g}" for v in sz.model_env_line_m_s2)
    + " m/s^2 model (the rotor's acceleration, not at the sensor: trends only; notebook 13 compares levels)",
    "not",
    "on CWRU's rig the fault size does not order the signals (Smith & Randall 2015: assembly effects dominate; "
    "the 0.36 mm records are undiagnosable); the paper's rig data are not public",
    "09_experimental_comparison",
    [("x09_experimental_comparison", "record in ['cwru_130', 'cwru_197', 'cwru_234']")],
)
skf = ir_rec[ir_rec.geometry_published]
claim(
    "5 (5)",
    "This model simulates the defect on outer race only. [...] In the next study, efforts will be made to implement "
    "the cubic hermite spline for the defective inner race",
    f"inner-race defect on the same Eqs. 10-11 (one module, no modulation term): envelope line at {ir_lines.line_hz:.2f} Hz "
    f"(BPFI {ir_lines.bpfi_hz:.2f} Hz, bin {ir_lines.resolution_hz:.2f} Hz), sidebands at {ir_lines.sideband_lower_hz:.2f} and "
    f"{ir_lines.sideband_upper_hz:.2f} Hz (f_s = {ir_lines.shaft_hz:g} Hz) from the load zone alone; modulation index, "
    f"clearance {ir_zone.clearance_m.min() * 1e6:g} to {ir_zone.clearance_m.max() * 1e6:g} um: "
    + ", ".join(
        f"{sh} {pm(g.modulation_index.iloc[0], g.modulation_index_sd.iloc[0], g.members.iloc[0])} to "
        f"{pm(g.modulation_index.iloc[-1], g.modulation_index_sd.iloc[-1], g.members.iloc[-1])}"
        for sh, g in ir_zone.sort_values("clearance_m").groupby("shape", sort=False)
    )
    + "; CWRU SKF inner-race records: BPFI within "
    f"{skf.error_pct.abs().min():.2f} to {skf.error_pct.abs().max():.2f} % ({int(skf.diagnosable.sum())} of {len(skf)} with a clear line)",
    "extended",
    "kinematics and modulation hold (the modulation's growth with clearance is mostly the Hermite pulse's pressing half, "
    f"which reaches balls outside the load zone); the sideband/line ratio does not (model {skf.sideband_ratio_model.min():.2f} to "
    f"{skf.sideband_ratio_model.max():.2f}, measured {skf.sideband_ratio_measured.min():.2f} to {skf.sideband_ratio_measured.max():.2f}): "
    "CWRU's radial load, which sets the load zone, is not published",
    "11_inner_race",
    [("x11_sensitivity", None), ("x11_load_zone", None), ("x11_inner_race_records", "geometry_published")],
)
clear_ball = ball_rec[ball_rec.diagnosable]
skf_ball = ball_rec[ball_rec.geometry_published]
claim(
    "5 (5)",
    "[...] and the defective ball",
    f"ball defect (one module; fixed spin axis): envelope line at {ball_lines.line_hz:.2f} Hz (2 x BSF {ball_lines.two_bsf_hz:.2f} Hz), "
    f"sidebands {ball_lines.spacing_hz:.2f} Hz apart (FTF {ball_lines.ftf_hz:.2f} Hz); CWRU ball records, a clear 2xBSF line by the "
    f"notebook's rough rule: {int(skf_ball.diagnosable.sum())} of {len(skf_ball)} SKF records, "
    f"{len(clear_ball) - int(skf_ball.diagnosable.sum())} of {len(ball_rec) - len(skf_ball)} NTN records (geometry unpublished); "
    f"Smith & Randall grade {int(skf_ball.smith_randall_2015.str.startswith('Y').sum())} of the {len(skf_ball)} SKF records diagnosable",
    "extended",
    "the model always shows the line, most records do not; what it leaves out (the ball's wandering spin axis, slip, "
    "the unknown load) may be what hides real ball faults, a hypothesis the model cannot test",
    "12_rolling_element",
    [("x12_sensitivity", None), ("x12_ball_records", None)],
)
pred = sensor[sensor.role == "predict"].set_index(["record", "quantity"])
near = [f"cwru_{n}" for n in (131, 132, 133)]
far = pred.xs("env_line", level="quantity")
mfpt = far[far.dataset == "MFPT"]
mfpt_lines = mfpt.ratio
lo_, hi_ = mfpt.loc[mfpt.ratio.idxmin()], mfpt.loc[mfpt.ratio.idxmax()]
claim(
    "4",
    "the theoretical model [...] predicts the presence of fault on the outer race",
    "the model's signal carried to the accelerometer in m/s^2 (notebook 13: slip, one housing resonance fitted on CWRU 130 "
    "and on MFPT OuterRaceFault_1, each rig's fault-free noise), predicting records it was not fitted on, model/measured: "
    "CWRU 131-133 envelope line at BPFO x"
    + "/".join(f"{pred.loc[(n, 'env_line'), 'ratio']:.2f}" for n in near)
    + ", RMS x"
    + "/".join(f"{pred.loc[(n, 'rms'), 'ratio']:.2f}" for n in near)
    + "; CWRU 144 (3:00) and 156 (12:00) line x"
    + "/".join(f"{far.loc[n, 'ratio']:.2g}" for n in ("cwru_144", "cwru_156"))
    + f", 234 (0.53 mm) x{far.loc['cwru_234', 'ratio']:.3g}, inner race 105/209 x"
    + "/".join(f"{far.loc[n, 'ratio']:.2g}" for n in ("cwru_105", "cwru_209"))
    + f"; MFPT load series line x{pm(lo_.ratio, lo_.ratio_sd, lo_.members, '.2g')} to "
    f"x{pm(hi_.ratio, hi_.ratio_sd, hi_.members, '.2g')} (ensemble means: every MFPT case is sensitive), "
    f"RMS median x{sensor_summary.loc[('MFPT', 'rms'), 'median_ratio']:.2g}",
    "extended",
    "in the units of a measurement the model predicts the level of faults like the one it was fitted on, within a factor of "
    f"{max(max(r, 1 / r) for r in pred.loc[[(n, q) for n in near for q in ('env_line', 'rms')], 'ratio']):.2f} on CWRU's "
    "0.18 mm records at 6:00 (a near test: the same fault at other motor loads); it misses by orders of magnitude where "
    "the unpublished load zone decides (3:00, 12:00) and grows far too fast with the defect's size; on MFPT (size "
    "assumed) its lines come within a factor of "
    f"{max(max(r, 1 / r) for r in mfpt_lines):.2g} and its RMS is mostly the fault-free record's noise",
    "13_sensor_signal",
    [("x13_model_vs_measured", None)],  # the predictions and the fit record whose one run set the path
)
table = pd.DataFrame(claims)
save_table(table, "paper_claims")
# The README's copy of the table (`make readme` splices it in; a test keeps the two in step)
md = ["| § | the paper says | this model | verdict | one run or an ensemble |", "|---|---|---|---|---|"]
md += [
    f"| {r.section} | {r.paper_says} | {r.this_model} | **{r.verdict}**: {r.reason} | {r.sensitivity} |"
    for r in table.itertuples()
]
save_text("\n".join(md) + "\n", "paper_claims.md", T)

# %%
# NBVAL_CHECK_OUTPUT
for r in table.itertuples():
    print(f"[{r.verdict:10s}] ({r.section}) {r.paper_says[:90]}{'...' if len(r.paper_says) > 90 else ''}")
    print(f"             model: {r.this_model}")
    print(f"             {r.sensitivity}")
print(table.verdict.value_counts().to_string())

# %% [markdown]
# ## Summary
#
# The kinematics and the qualitative trends of position and size are reproduced; the dominant
# harmonics, the load trend's cause and the doubling with two defects 180° apart are not, for
# reasons the notebooks trace to the paper's stated K (the rotor's resonance near 3xBPFO) and to
# the load zone that clearance creates. The future work of Conclusion 5 is done: inner-race and ball
# defects run on the same equations, their lines and modulation come out of the load zone, and the
# inner-race line matches CWRU's records; ball faults, on the model always visible, mostly are not on
# the rig.
#
# ## References
# * P. G. Kulkarni, A. D. Sahasrabudhe, J. Mech. Sci. Technol. (2014), the paper (README); every row
#   names the notebook behind it.
