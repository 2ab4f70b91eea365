"""The kurtogram beside the field's own code: openConMo's port of Antoni's fast kurtogram
(openconmo 0.0.6, a test-only dependency), on every CWRU 12 kHz drive-end record of the registry.

Both build the same 1/3-binary tree with the same prototype filters (order 16, cut-off 0.4; order
24 for the thirds). They differ in detail: openConMo's upper-half filter is Antoni's time-reversed,
sign-alternated copy of the lower one (ours: the prototype shifted to 3/8), its filters start from
rest on the first sample (ours keep only the samples whose window lies inside the record), and it
clips SK at 0. On the bands the anti-aliasing filter leaves nearly empty (near fs/2) those details
move SK most. The table of notebook 14 (studies.comparison.kurtogram_beside_openconmo) must give the
same band or a neighbour in the tree on every record but the two named here, each explained by a
number.
"""

import csv
import os
from pathlib import Path

import numpy as np
import pytest

from bearingmodel.io import records
from bearingmodel.signal import kurtogram
from bearingmodel.signal.kurtogram import fast_kurtogram

pytest.importorskip("openconmo.kurtogram")
from studies.comparison import kurtogram_beside_openconmo  # noqa: E402

MIRROR = os.environ.get(records.MIRROR_ENV) or str(Path(__file__).resolve().parents[2] / "shared" / "data")
needs_mirror = pytest.mark.skipif(not Path(MIRROR, "cwru", "130.mat").is_file(), reason="no data mirror")
FS = 12000.0
ROOT = Path(__file__).resolve().parents[1]

#: The records whose best bands are neither the same nor neighbours. 199, whose SK is low
#: everywhere (0.65): openConMo's 4969-5062 Hz against our 4750-5000 Hz, a near tie (our SK in its
#: band: 0.63). 236: openConMo's best is the narrowest band at fs/2 (5906-6000 Hz, SK 37.7), ours
#: the whole spectrum (level 0, 20.2; ours in that top band: 9.3). The difference is its upper-half
#: filter: with openConMo's (Antoni's time-reversed, sign-alternated copy of the lower one, as its
#: code builds it) in our bank, our SK in that band rises to 23.5; the rest is its filters' start
#: from rest. Both are tested below.
NEAR_TIES = {"199"}
UPPER_FILTER = {"236"}


def openconmo_upper_filter(h):
    """The upper-half filter as openConMo's code builds it from the lower one h (16th order)."""
    n = np.arange(2, h.size + 1)
    return h[(1 - n) % (h.size - 1)] * (-1.0) ** (1 - n)


def cwru_12k_drive_end():
    with open(Path(records.table_path("records.csv")), newline="", encoding="utf-8") as fh:
        return [r["name"] for r in csv.DictReader(fh) if r["dataset"] == "CWRU" and r["fs_hz"] == "12000"]


def sk_in(kg, lo, hi):
    """Our SK in the tree's band [lo, hi] [Hz]."""
    i = int(np.argmin([abs(FS / 2 / n - (hi - lo)) for n in kg.bands]))
    return float(kg.sk[i][int(round(lo / (hi - lo)))])


@needs_mirror
def test_the_best_band_is_openconmos_or_a_neighbour_on_every_cwru_record(monkeypatch):
    monkeypatch.setenv(records.MIRROR_ENV, MIRROR)
    table = kurtogram_beside_openconmo(cwru_12k_drive_end(), FS)
    assert len(table) == 60
    neither = table[table["verdict"] == "neither"]
    assert set(neither["record"]) == NEAR_TIES | UPPER_FILTER, neither
    assert (table["verdict"] == "same").sum() >= 50  # 52 of the 60 are the very same band
    for _, row in neither.iterrows():
        x = records.load_record(f"cwru_{row['record']}").signal
        theirs = (row["openconmo_lo_hz"], row["openconmo_hi_hz"])
        ours_there = sk_in(fast_kurtogram(x, FS, nlevel=6), *theirs)
        if row["record"] in NEAR_TIES:  # our SK in their band is within 10 % of our best
            assert ours_there > 0.9 * row["ours_sk"], (row["record"], ours_there, row["ours_sk"])
            continue
        (h, _), thirds = kurtogram._filters()
        swapped = ((h, openconmo_upper_filter(h)), thirds)
        with monkeypatch.context() as m:
            m.setattr(kurtogram, "_filters", lambda bank=swapped: bank)
            with_their_filter = sk_in(fast_kurtogram(x, FS, nlevel=6), *theirs)
        assert with_their_filter > 2 * ours_there, (row["record"], ours_there, with_their_filter)


def test_the_cepstrum_prewhitening_is_openconmos_to_one_bin_and_grades_alike():
    """Notebook 14's x14_openconmo_benchmark.csv: method 2 with openConMo's cepstrum prewhitening for
    ours. The two may differ only in the zero-frequency bin, which holds rounding after the mean is
    removed: a unit bin there is a constant 1/N per sample, against the whitened signal's RMS of
    sqrt(N - 1)/N (np.std removes the mean), so the scaled difference is k/sqrt(N - 1) with k = 0, 1
    (one code has the bin) or 2 (the two have it with opposite signs). k is whole to 1e-4: the table
    keeps six digits (a relative 1e-6) and k = 0 stands for rounding of order 1e-12."""
    import math

    import pandas as pd

    from bearingmodel.io import records as bmdata

    path = ROOT / "results" / "tables" / "x14_openconmo_benchmark.csv"
    if not path.exists():
        pytest.skip("notebook 14 has not been run")
    t = pd.read_csv(path)
    m2 = t[t.method == 2]
    reg = bmdata.registry()
    assert len(m2) >= 60
    for r in m2.itertuples():
        k = r.prewhitened_difference * math.sqrt(int(reg[r.record]["samples"]) - 1)
        assert min(abs(k - j) for j in (0, 1, 2)) <= 1e-4, (r.record, k)
    assert m2.same_found.all() and (m2.ours_grade.fillna("") == m2.openconmo_grade.fillna("")).all()


def test_openconmos_drs_leaves_a_sine_that_our_linear_predictor_removes():
    """Notebook 14 says openConMo 0.0.6's DRS does not separate a stationary sine; the evidence, run
    here: a unit sine plus white noise of RMS 0.3. Our linear predictor leaves the noise (within 5 %:
    the predictor of order 100 cannot whiten white noise further); openConMo's DRS leaves more than
    the input. If openConMo mends it, this test fails and notebook 14's reading must change."""
    from studies.comparison import drs_on_a_sine

    r = drs_on_a_sine()
    assert r["lp_residual_rms"] == pytest.approx(r["noise_rms"], rel=0.05)
    assert r["drs_residual_rms"] > r["input_rms"]
