"""The model beside measured fault records: the same envelope reading of both (notebooks 11, 12).

For each record of ``bearingmodel/tables/records.csv``: the location's characteristic frequency at the record's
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

from bearingmodel._checks import check_choice
from bearingmodel.analysis.chaos import check
from bearingmodel.constants import INCH, LBF
from bearingmodel.io.records import _entry, fetch, load_record, registry
from bearingmodel.measurement import fit_transfer_path, housing_force, noise_density_of, sensor_dt, sensor_signal
from bearingmodel.model.bearing import load_bearing
from bearingmodel.model.defects import LOCATIONS, Defect
from bearingmodel.model.dynamics import Case, simulate
from bearingmodel.model.kinematics import defect_frequencies
from bearingmodel.signal.spectra import envelope_spectrum, fast_length, read_line_and_sidebands

from .paths import DATA


def at_rate(rec, fs: float):
    """A CWRU record's signal at ``fs`` [Hz] and its rate: decimated by the whole ratio where the file
    is sampled faster (97.mat and the 48 kHz fan-end files; docs/data.md, CWRU quirks); any other
    rate is refused (:func:`~bearingmodel.analysis.classifier.to_rate`)."""
    from bearingmodel.analysis.classifier import to_rate

    return to_rate(rec.signal, rec.fs, (fs,))


def shaft_rate(x, fs: float, rec, speed_search: float) -> float:
    """The shaft rate [Hz] of signal ``x`` at ``fs`` [Hz], estimated within ``speed_search`` of the
    record's label (:func:`~bearingmodel.diagnosis.estimate_shaft_speed`; some labels are off)."""
    from bearingmodel import diagnosis as dg

    return dg.estimate_shaft_speed(x, fs, (1 - speed_search) * rec.shaft_hz, (1 + speed_search) * rec.shaft_hz)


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
    sideband_upper_hz, sideband_spacing_{measured,model}_hz, sideband_ratio_{measured,model}), and the
    model run's verdict of :func:`~bearingmodel.analysis.chaos.check` (model_sensitivity; one run, model_members 1).
    The model case of each record carries one defect of the record's fault diameter at position 0
    (depth: the location's geometric drop) and runs at the record's speed for ``t_end`` [s], of
    which ``t_discard`` is dropped (and the end cut to :func:`~bearingmodel.signal.spectra.fast_length`).
    """
    check_choice("location", location, LOCATIONS)
    reg = registry()
    grades = smith_randall_grades()
    records = {n: load_record(n) for n in names}
    line_name = LOCATIONS[location].line_name
    # an outer-race line carries no modulation of its own; the shaft rate then sets the reading's windows
    spacing_attr = LOCATIONS[location].modulation or "shaft"
    cases = [
        Case(
            defects=(Defect(position=0.0, width=float(reg[n]["fault_diameter_in"]) * INCH, location=location),),
            speed=2.0 * math.pi * records[n].shaft_hz,
            label=n,
        )
        for n in names
    ]

    # one run each: is it one draw? (the run keeps what the twins are compared on, so it is their base)
    run = simulate(rig, cases, t_end=t_end, outputs=("x", "y", "vx", "vy", "ax"))
    verdicts = check(rig, cases, t_end=t_end, t_settle=t_discard, base=run)["verdict"]
    model = run.after(t_discard)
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
                "model_sensitivity": verdicts[k],
                "model_members": 1,
            }
        )
    return pd.DataFrame(rows), records, spectra


def envelope_rows(table, spectra, which, orders=(1, 2, 3)):
    """The rows of :func:`~bearingmodel.plotting.envelope_pairs` for the records ``which`` of a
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
    """The numbers behind :func:`~bearingmodel.plotting.envelope_pairs`: for every panel (``rows`` of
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


# ----------------------------------------------------------------------------------------------
# The model's sensor signal beside the measured one, in m/s^2 (notebook 13)
# ----------------------------------------------------------------------------------------------
#: The model's defect location for a record's fault, and its angle from the load line for CWRU's
#: clock positions (load zone centred at 6:00, data README): 6:00 is 0 deg, 3:00 90, 12:00 180.
FAULT_LOCATION = {"outer race": "outer", "inner race": "inner", "ball": "ball"}
CLOCK_DEG = {"6:00": 0.0, "3:00": 90.0, "12:00": 180.0}
#: The rig (bearingmodel/tables/rigs.csv) whose rotor, bearing and transfer path model each data set's records.
DATASET_RIG = {"CWRU": "cwru_de", "MFPT": "mfpt_nice"}


def record_case(name: str, *, slip: float = 0.0, seed: int = 0, width: float | None = None) -> Case:
    """The model case of record ``name``: its speed (the registry's rpm), its load if it states a
    radial one (MFPT, lbf), one defect of its fault diameter at its position (CWRU's clock
    position, else 0), or none for a healthy record. ``width`` [m] stands in where the size is not
    published (MFPT); slip and seed as in :class:`~bearingmodel.model.case.Case`."""
    entry = registry()[name]
    fault = entry["fault"]
    defects = ()
    if fault in FAULT_LOCATION:
        size = entry["fault_diameter_in"]
        if width is None:
            if not size:
                raise ValueError(f"record {name!r} does not publish its fault size: give width= [m]")
            width = float(size) * INCH
        position = math.radians(CLOCK_DEG.get(entry["fault_position"], 0.0))
        defects = (Defect(position=position, width=width, location=FAULT_LOCATION[fault]),)
    load = float(entry["load"]) * LBF if entry["dataset"] == "MFPT" else None
    speed = 2.0 * math.pi * float(entry["shaft_rpm"]) / 60.0
    return Case(load=load, defects=defects, speed=speed, label=name, slip=slip, seed=seed)


def record_seed(name: str) -> int:
    """The seed of record ``name``'s model case (slip and noise): the CRC-32 of its name, so that
    each record keeps its own draw whichever records run beside it and however the registry is
    ordered."""
    import zlib

    _entry(name)  # an unknown name is refused, naming the allowed ones
    return zlib.crc32(name.encode("utf-8"))


def fault_line_hz(name: str) -> float:
    """The record's characteristic fault frequency [Hz] (BPFO for healthy records, for reference)."""
    entry = registry()[name]
    fr = defect_frequencies(load_bearing(entry["bearing"]), 2.0 * math.pi * float(entry["shaft_rpm"]) / 60.0)
    return LOCATIONS[FAULT_LOCATION.get(entry["fault"], "outer")].characteristic_frequency(fr)


def signal_measures(x, fs: float, line_hz: float, band, env=None) -> dict:
    """The quantities model and measurement are compared by, from one acceleration signal [m/s^2].

    ``rms`` [m/s^2]; ``kurtosis`` (Pearson's, 3 for a Gaussian signal); the envelope spectrum's
    (``band``, :func:`~bearingmodel.signal.spectra.envelope_spectrum`) largest line within 2 % (the slip)
    of ``line_hz`` and of 2 ``line_hz``: ``env_line``, ``env_line_2`` [m/s^2]; ``resonance_hz``, the
    centroid of the power spectral density (Welch, 25 Hz bins) over ``band``: where the signal's
    high-frequency power sits. ``env``: that envelope spectrum where the caller has it already.
    """
    import numpy as np
    from scipy import signal, stats

    x = np.asarray(x, float)
    env = envelope_spectrum(x, fs, band=band) if env is None else env
    f, p = signal.welch(x, fs, nperseg=int(round(fs / 25.0)))
    sel = (f >= band[0]) & (f <= band[1])
    return {
        "rms": float(np.sqrt(np.mean((x - x.mean()) ** 2))),
        "kurtosis": float(stats.kurtosis(x, fisher=False)),
        "env_line": float(env.amplitude_at(line_hz, tolerance=0.02 * line_hz)[0]),
        "env_line_2": float(env.amplitude_at(2.0 * line_hz, tolerance=0.04 * line_hz)[0]),
        "resonance_hz": float(np.sum(f[sel] * p[sel]) / np.sum(p[sel])),
    }


#: Units of the quantities of :func:`signal_measures`.
MEASURE_UNITS = {"rms": "m/s^2", "kurtosis": "", "env_line": "m/s^2", "env_line_2": "m/s^2", "resonance_hz": "Hz"}


def simulate_records(rig, names, fs, *, slip=0.01, t_end=3.0, width=None):
    """The model run of every record of ``names`` (cases of :func:`record_case`, slip ``slip``, seeds
    from :func:`record_seed`) at a step whose rate is a multiple of ``fs`` [Hz], acceleration kept."""

    cases = [record_case(n, slip=slip, seed=record_seed(n), width=width) for n in names]
    return simulate(rig, cases, t_end=t_end, dt=sensor_dt(fs), outputs=("ax",))


def model_sensor_signals(rig, names, fs, *, path=None, slip=0.01, t_end=3.0, t_discard=1.0, width=None, snr_db=None):
    """The model's accelerometer signal for every record of ``names`` (:func:`simulate_records`)
    through ``path`` (default the rig's sensor) at ``fs`` [Hz]: one Dataset
    (:func:`~bearingmodel.measurement.sensor_signal`) with the first ``t_discard`` [s] dropped."""

    path = rig.sensor if path is None else path
    if path is None:
        raise ValueError(
            f"rig {rig.name!r} has no sensor transfer path (bearingmodel/tables/rigs.csv sensor_* columns)"
        )
    run = simulate_records(rig, names, fs, slip=slip, t_end=t_end, width=width)
    return sensor_signal(run, path, fs, snr_db=snr_db, t_discard=t_discard)


def fit_rig_sensor(
    rig, record: str, noise_record: str, band, *, kind="driven", slip=0.01, t_end=3.0, t_discard=1.0, width=None
):
    """The transfer path of ``rig`` (form ``kind``) fitted on ``record``
    (:func:`~bearingmodel.measurement.fit_transfer_path`, the model run as :func:`model_sensor_signals`
    runs it) and the noise density of ``noise_record``, a record without the fault
    (:func:`~bearingmodel.measurement.noise_density_of`). Returns (path, frequencies [Hz], the estimated |H|^2)."""

    rec, quiet = load_record(record), load_record(noise_record)
    res = simulate_records(rig, [record], rec.fs, slip=slip, t_end=t_end, width=width)
    force = housing_force(res.after(t_discard))[0]
    path, f, h2 = fit_transfer_path(force, res.sample_rate, rec.signal, rec.fs, band, kind=kind)
    return path.with_(noise_density=noise_density_of(quiet.signal, quiet.fs)), f, h2


#: The depth of CWRU's EDM pits of 0.007-0.021 in [m]: 0.011 in (CWRU's description; docs/data.md).
CWRU_PIT_DEPTH = 0.011 * INCH
#: MFPT does not publish its fault size: the model's defect there is 1 mm wide (notebook 09's assumption).
MFPT_ASSUMED_WIDTH = 1e-3  # m
#: How each rig's transfer path is fitted (tools/fit_transfer_path.py writes bearingmodel/tables/rigs.csv from it):
#: the fit record, the fault-free record the noise density is read from, the band [Hz] (notebook
#: 09's envelope bands), the defect width where the record does not publish one, the form of the
#: resonance. The fit records are not used to judge the model.
SENSOR_FITS = {
    "cwru_de": {"record": "cwru_130", "noise_record": "cwru_97", "band": (2000.0, 5500.0), "kind": "driven"},
    "mfpt_nice": {
        "record": "mfpt_OuterRaceFault_1",
        "noise_record": "mfpt_baseline_1",
        "band": (2000.0, 10000.0),
        "width": MFPT_ASSUMED_WIDTH,
        "kind": "driven",
    },
}


def kurtogram_beside_openconmo(names, fs: float = 12000.0, nlevel: int = 6) -> pd.DataFrame:
    """The best band of our fast kurtogram and of openConMo's port of Antoni's code, record by record.

    One row per record of ``names`` (sampled at ``fs``): each best band [Hz] and SK, and the verdict:
    ``same`` band, ``neighbour`` (the bands overlap and their levels are at most two apart in the
    tree's order of widths) or ``neither``. Notebook 14 writes it; tests/test_kurtogram_reference.py
    checks it and explains the records that are ``neither``. openconmo is a test-only dependency.
    """
    import numpy as np
    from openconmo.kurtogram import fast_kurtogram as openconmo_kurtogram

    from bearingmodel.signal import fast_kurtogram

    rows = []
    for name in names:
        rec = load_record(name)
        kg = fast_kurtogram(rec.signal, fs, nlevel=nlevel)
        ours = kg.best()
        sk_oc, _, _, fc, bw = openconmo_kurtogram(rec.signal.copy(), fs, nlevel=nlevel)
        (lo, hi), (lo_oc, hi_oc) = ours["band_hz"], (fc - bw / 2, fc + bw / 2)
        widths = [fs / 2 / n for n in kg.bands]  # one per level, widest first
        level_ours = int(np.argmin([abs(w - (hi - lo)) for w in widths]))
        level_oc = int(np.argmin([abs(w - bw) for w in widths]))
        if math.isclose(lo, lo_oc, abs_tol=1e-3) and math.isclose(hi, hi_oc, abs_tol=1e-3):
            verdict = "same"
        elif min(hi, hi_oc) > max(lo, lo_oc) and abs(level_ours - level_oc) <= 2:
            verdict = "neighbour"
        else:
            verdict = "neither"
        rows.append(
            {
                "record": name.split("_")[1],
                "fault": rec.meta["fault"],
                "ours_lo_hz": lo,
                "ours_hi_hz": hi,
                "ours_sk": ours["kurtosis"],
                "openconmo_lo_hz": lo_oc,
                "openconmo_hi_hz": hi_oc,
                "openconmo_sk": float(sk_oc.max()),
                "verdict": verdict,
            }
        )
    return pd.DataFrame(rows)


def _openconmo_drs(x, n: int, delta: int):
    """openConMo's DRS of ``x`` with (N, Delta) = (``n``, ``delta``), its progress bar silenced, and
    its first N + Delta samples dropped as its benchmark method drops them: the random part."""
    import contextlib
    import io

    from openconmo.benchmark_methods import DRS

    with contextlib.redirect_stderr(io.StringIO()):
        random_part, _ = DRS(x.copy(), n, delta)
    return random_part[n + delta :]


def benchmark_beside_openconmo(names, fs: float = 12000.0, speed_search: float = 0.05, drs=(16384, 500), drs_names=()):
    """Benchmark methods 2 and 3 with openConMo's pre-whitening in place of ours, record by record.

    Method 2 with openConMo's cepstrum prewhitening (``cepstrum_prewhitening``) for ours; method 3
    with openConMo's discrete/random separation (``DRS``, its benchmark method's first step, with
    its defaults ``drs`` = (N, Delta) and its first N + Delta samples dropped, as it does) in place
    of the linear-prediction residual, on the records ``drs_names`` only (DRS costs seconds per
    record); our method 3 then runs on the same samples (the first N + Delta dropped too), so that
    both spectra have the same length. The kurtogram band each method 3 chose is kept. Everything after the pre-whitening is ours (:func:`~bearingmodel.diagnosis.kurtogram_envelope`,
    the envelope spectrum, :func:`~bearingmodel.diagnosis.grade`), so a difference is the
    pre-whitening's. One row per record and method: the location each finds, the grade of the
    record's own location, its line's ratio to the local median, and for method 2 the largest
    difference of the two pre-whitened signals, each scaled to unit RMS. openconmo is a test and
    comparison dependency.
    """
    import numpy as np
    from openconmo.benchmark_methods import cepstrum_prewhitening

    from bearingmodel import diagnosis as dg
    from bearingmodel.model.bearing import load_bearing

    rows = []
    for name in names:
        entry = registry()[name]
        rec = load_record(name)
        x = rec.signal - rec.signal.mean()
        bearing = load_bearing(entry["bearing"])
        f_s = shaft_rate(x, fs, rec, speed_search)
        freqs = defect_frequencies(bearing, 2 * math.pi * f_s)
        true = FAULT_LOCATION.get(entry["fault"])
        nyq = 0.5 * fs
        whole = (0.01 * nyq, 0.99 * nyq)
        ours_w = dg.cepstral_prewhitening(x)
        _, theirs_w = cepstrum_prewhitening(x.copy(), fs)
        # method -> (ours, openConMo's), each (envelope spectrum, band demodulated)
        pairs = {
            2: (
                (envelope_spectrum(ours_w, fs, band=whole), whole),
                (envelope_spectrum(theirs_w, fs, band=whole), whole),
            )
        }
        if name in drs_names:
            n, delta = drs
            narrow = dg.narrowest_band(freqs)
            ours3 = dg.envelope_method(x[n + delta :], fs, 3, min_bandwidth=narrow)[:2]
            pairs[3] = (ours3, dg.kurtogram_envelope(_openconmo_drs(x, n, delta), fs, narrow)[:2])
        for method, ((a, band_a), (b, band_b)) in pairs.items():
            ga, gb = dg.grade(a, freqs), dg.grade(b, freqs)
            row = {"record": name, "fault": entry["fault"], "method": method}
            for who, g in (("ours", ga), ("openconmo", gb)):
                row[f"{who}_found"] = g["found"] or "none"
                row[f"{who}_grade"] = g["grades"][true].grade if true else ""
                row[f"{who}_line_ratio"] = g["grades"][true].fundamental_ratio if true else float("nan")
            row["same_found"] = row["ours_found"] == row["openconmo_found"]
            row["ours_band_lo_hz"], row["ours_band_hi_hz"] = band_a
            row["openconmo_band_lo_hz"], row["openconmo_band_hi_hz"] = band_b
            row["prewhitened_difference"] = (  # the largest difference of the two, each scaled to unit RMS
                float(np.max(np.abs(ours_w / np.std(ours_w) - theirs_w / np.std(theirs_w))))
                if method == 2
                else float("nan")
            )
            rows.append(row)
    return pd.DataFrame(rows)


def drs_on_a_sine(fs: float = 12000.0, n: int = 120000, drs=(16384, 500), seed: int = 0) -> dict:
    """What openConMo's DRS and our linear-prediction residual leave of a stationary sine in noise:
    a unit-amplitude sine at 1000.3 Hz plus white noise of RMS 0.3 (seeded), the RMS of each
    residual (the first N + Delta samples dropped from both, as openConMo's benchmark method
    does). A separator that works leaves about the noise's RMS."""
    import numpy as np

    from bearingmodel import diagnosis as dg

    t = np.arange(n) / fs
    x = np.sin(2 * np.pi * 1000.3 * t) + 0.3 * np.random.default_rng(seed).standard_normal(n)
    k = drs[0] + drs[1]
    return {
        "input_rms": float(np.std(x[k:])),
        "noise_rms": 0.3,
        "drs_residual_rms": float(np.std(_openconmo_drs(x, *drs))),
        "lp_residual_rms": float(np.std(dg.linear_prediction_residual(x)[k:])),
    }


def method4_variants(x, fs: float, freqs, windows=(128, 256, 512), levels=(3, 4, 5), prewhitenings=("cepstral",)):
    """The location method 4 finds in one signal for every choice of its STFT window [samples],
    deepest level of carrier bands and pre-whitening: one row per choice, ``found`` (None: none).

    Each window and pre-whitening is run once to the deepest of ``levels``
    (:func:`~bearingmodel.diagnosis.coherence_envelope`); a shallower tree's choice is read from its
    table of bands (the best key among the bands of that level and above, the first on a tie, as
    the function itself chooses). Pre-whitenings other than the first are run with the first window.
    Each pre-whitening is applied once and its residual shared by the windows.
    """
    from bearingmodel import diagnosis as dg

    rows = []
    for pw in prewhitenings:
        xw = x if dg.PREWHITENINGS[pw] is None else dg.PREWHITENINGS[pw](x)
        for nw in windows if pw == prewhitenings[0] else windows[:1]:
            sel = dg.coherence_envelope(xw, fs, freqs, levels=max(levels), window=nw / fs, prewhitening=None)[2]
            for lv in levels:
                best = max((b for b in sel["table"] if b["level"] <= lv), key=lambda b: b["key"])
                rows.append({"window_samples": nw, "levels": lv, "prewhitening": pw or "none", "found": best["found"]})
    return rows


def cage_line_elsewhere(fs: float = 12000.0, speed_search: float = 0.05) -> pd.DataFrame:
    """The diagnosis rule's cage line on sensors and a rig it was not shaped on.

    Every CWRU record whose file holds a fan-end accelerometer (``*FE_time``; resampled to ``fs``
    where the file is sampled faster) and every MFPT record, diagnosed by the four methods at the
    shaft rate estimated within ``speed_search`` of the label. One row per record and method: the
    location found and whether it is a ball named by its cage line alone (the ball's only feature
    FTF; :mod:`bearingmodel.diagnosis`), the calls the cage line makes that the rest of the rule
    would not.
    """
    import numpy as np
    from scipy.io import whosmat

    from bearingmodel import diagnosis as dg

    rows = []
    for name, e in registry().items():
        if e["dataset"] == "CWRU":
            fe = [v for v, _, _ in whosmat(fetch(name)) if v.endswith("FE_time")]
            if not fe:
                continue
            rec, sensor = load_record(name, channel=fe[0]), "CWRU fan end"
            x, rate = at_rate(rec, fs)
        else:  # at its own rate
            rec, sensor = load_record(name), "MFPT"
            x, rate = rec.signal, rec.fs
        bearing = load_bearing(e["bearing"])
        est = shaft_rate(x, rate, rec, speed_search)
        for m in dg.METHODS:
            r = dg.diagnose(x, rate, bearing, 2 * np.pi * est, method=m)
            rows.append(
                {
                    "sensor": sensor,
                    "record": name,
                    "fault": e["fault"],
                    "method": m,
                    "found": r.found or "none",
                    "by_cage_line_alone": r.found == "ball" and not r.grades["ball"].fault_line_read,
                }
            )
    return pd.DataFrame(rows)
