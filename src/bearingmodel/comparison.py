"""The model beside measured fault records: the same envelope reading of both (notebooks 11, 12).

For each record of ``data/records.csv``: the location's characteristic frequency at the record's
shaft speed (Eqs. 1-3 with the record's bearing), the line that :func:`~.spectra.read_line_and_sidebands`
finds in its envelope spectrum and its sidebands at the location's modulation frequency (the shaft
rate f_s for an inner-race defect, the cage rate FTF for a ball defect), and the same reading of
the model run at that speed with a defect of the record's fault diameter. The model's load and
rotor are the rig's: CWRU does not publish the radial load on its bearings, so amplitudes are not
compared, only frequencies and ratios.
"""

from __future__ import annotations

import math

import pandas as pd

from ._checks import check_choice
from .bearing import load_bearing
from .data import DATA, load_record, registry
from .defects import LOCATIONS, Defect
from .dynamics import Case, simulate
from .kinematics import defect_frequencies
from .spectra import envelope_spectrum, fast_length, read_line_and_sidebands

INCH = 0.0254  # m
#: Per location: the name of its line, and the attribute of DefectFrequencies its sidebands are spaced by.
LINES = {"outer": ("BPFO", "shaft"), "inner": ("BPFI", "shaft"), "ball": ("2xBSF", "ftf")}


def smith_randall_grades():
    """Smith & Randall's (2015) drive-end grades by record name, as transcribed (data/ file's header)."""
    return pd.read_csv(DATA / "smith_randall_2015_de_grades.csv", comment="#").set_index("record")


def compare_with_records(rig, names, location, band, clear_ratio=20.0, t_end=3.0, t_discard=1.0):
    """Read every record of ``names`` and the model beside it; returns (table, records, spectra),
    spectra the envelope spectra by (record, "measured" or "model").

    ``table`` has one row per record: record, fault_size_m, motor_load_hp, bearing (the geometry
    used), geometry_published and note (the registry's, for records whose geometry is assumed),
    shaft_hz, fault_line, model_hz, measured_hz, error_pct, line_to_median,
    diagnosable (a clear line, ``clear_ratio`` times the median), smith_randall_2015, the model's
    own line (model_line_hz, model_line_to_median) and the sidebands: their kinematic spacing
    sideband_hz (f_s or FTF), measured (empty where the record shows no clear line) and modelled (sideband_lower_hz,
    sideband_upper_hz, sideband_spacing_{measured,model}_hz, sideband_ratio_{measured,model}).
    The model case of each record carries one defect of the record's fault diameter at position 0
    (depth: the location's geometric drop) and runs at the record's speed for ``t_end`` [s], of
    which ``t_discard`` is dropped (and the end cut to :func:`~bearingmodel.spectra.fast_length`).
    """
    check_choice("location", location, LOCATIONS)
    reg = registry()
    grades = smith_randall_grades()
    records = {n: load_record(n) for n in names}
    line_name, spacing_attr = LINES[location]
    cases = [
        Case(
            defects=(Defect(position=0.0, width=float(reg[n]["fault_diameter_in"]) * INCH, location=location),),
            speed=2.0 * math.pi * records[n].shaft_hz,
            label=n,
        )
        for n in names
    ]
    model = simulate(rig, cases, t_end=t_end, outputs=("ax",)).after(t_discard)
    n_fast = fast_length(model.t.size)  # the model's kept signal, cut to a length that FFTs fast
    rows, spectra = [], {}
    for k, n in enumerate(names):
        rec, entry = records[n], reg[n]
        fr = defect_frequencies(load_bearing(entry["bearing"]), 2.0 * math.pi * rec.shaft_hz)
        expected = LOCATIONS[location].characteristic_frequency(fr)
        spacing = getattr(fr, spacing_attr)
        spectra[n, "measured"] = envelope_spectrum(rec.signal, rec.fs, band=band)
        spectra[n, "model"] = envelope_spectrum(model.ax[k, :n_fast], model.sample_rate, band=band)
        meas = read_line_and_sidebands(spectra[n, "measured"], expected, spacing, clear_ratio)
        sim = read_line_and_sidebands(spectra[n, "model"], expected, spacing, clear_ratio)
        if not meas["clear"]:  # no line, no sidebands to speak of: left empty
            meas.update(lower_hz=math.nan, upper_hz=math.nan, spacing_hz=math.nan, sideband_ratio=math.nan)
        rows.append(
            {
                "record": n,
                "fault_size_m": float(entry["fault_diameter_in"]) * INCH,
                "motor_load_hp": float(entry["load"]),
                "bearing": entry["bearing"],
                "geometry_published": not entry.get("note"),  # False: the registry's note says whose is assumed
                "note": entry.get("note", ""),
                "shaft_hz": rec.shaft_hz,
                "fault_line": line_name,
                "model_hz": expected,
                "measured_hz": meas["line_hz"],
                "error_pct": 100.0 * (meas["line_hz"] / expected - 1.0),
                "line_to_median": meas["line_to_median"],
                "diagnosable": meas["clear"],
                "smith_randall_2015": grades.loc[n, "overall"] if n in grades.index else "",
                "model_line_hz": sim["line_hz"],
                "model_line_to_median": sim["line_to_median"],
                "sideband_hz": spacing,
                "sideband_lower_hz": meas["lower_hz"],
                "sideband_upper_hz": meas["upper_hz"],
                "sideband_spacing_measured_hz": meas["spacing_hz"],
                "sideband_spacing_model_hz": sim["spacing_hz"],
                "sideband_ratio_measured": meas["sideband_ratio"],
                "sideband_ratio_model": sim["sideband_ratio"],
            }
        )
    return pd.DataFrame(rows), records, spectra


def envelope_rows(table, spectra, which, orders=(1, 2, 3)):
    """The rows of :func:`~bearingmodel.figures.envelope_pairs` for the records ``which`` of a
    comparison: each record's two envelope spectra, the fundamental whose ``orders`` are marked
    (the fault line is its ``orders[0]``-th multiple: BSF with (2, 4) for a ball defect's 2 x BSF)
    and the sideband spacing."""
    by_record = table.set_index("record")
    return [
        {
            "record": n,
            "measured": spectra[n, "measured"],
            "model": spectra[n, "model"],
            "line": float(by_record.loc[n, "model_hz"]) / orders[0],
            "spacing": float(by_record.loc[n, "sideband_hz"]),
            "label": f"{n.split('_')[1]}.mat\n{by_record.loc[n, 'fault_size_m'] * 1e3:.2f} mm",
        }
        for n in which
    ]


def marked_lines(rows, orders, line_label, spacing_label):
    """The numbers behind :func:`~bearingmodel.figures.envelope_pairs`: for every panel (``rows`` of
    :func:`envelope_rows`), the amplitude read (largest bin within two bins) at each marked
    frequency: the fault line's ``orders``, its first marked line +- 1, 2 spacings, and the spacing itself."""
    out = []
    for row in rows:
        center = orders[0] * row["line"]
        marks = [(f"{k}x{line_label}", k * row["line"]) for k in orders]
        marks += [
            (f"{orders[0]}x{line_label}{'+' if j > 0 else '-'}{abs(j)}x{spacing_label}", center + j * row["spacing"])
            for j in (-2, -1, 1, 2)
        ]
        marks += [(f"1x{spacing_label}", row["spacing"])]
        for who in ("measured", "model"):
            spec = row[who]
            for name, freq in marks:
                amp, found = spec.amplitude_at(freq, tolerance=2.0 * spec.resolution)
                out.append(
                    {
                        "record": row["record"],
                        "source": who,
                        "mark": name,
                        "mark_hz": freq,
                        "found_hz": float(found),
                        "envelope_m_s2": float(amp),
                    }
                )
    return pd.DataFrame(out)
