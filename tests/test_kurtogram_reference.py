"""The kurtogram beside the field's own code: openConMo's port of Antoni's fast kurtogram
(openconmo 0.0.6, a test-only dependency), on every CWRU 12 kHz drive-end record of the registry.

Both build the same 1/3-binary tree with the same prototype filters (order 16, cut-off 0.4; order
24 for the thirds). They differ in detail: openConMo's upper-half filter is Antoni's time-reversed,
sign-alternated copy of the lower one (ours: the prototype shifted to 3/8), its filters start from
rest on the first sample (ours keep only the samples whose window lies inside the record), and it
clips SK at 0. On the bands the anti-aliasing filter leaves nearly empty (near fs/2) those details
move SK most. The test asks for the same band or a neighbour in the tree on every record, and names
the records where the two differ more, with what the difference is.
"""

import csv
import os
from pathlib import Path

import numpy as np
import pytest

from bearingmodel.io import records
from bearingmodel.signal import kurtogram
from bearingmodel.signal.kurtogram import fast_kurtogram

openconmo_kurtogram = pytest.importorskip("openconmo.kurtogram")

MIRROR = os.environ.get(records.MIRROR_ENV) or str(Path(__file__).resolve().parents[2] / "shared" / "data")
needs_mirror = pytest.mark.skipif(not Path(MIRROR, "cwru", "130.mat").is_file(), reason="no data mirror")
FS = 12000.0

#: Where the best bands are not neighbours. 199, whose SK is low everywhere (0.65): openConMo's
#: 4969-5062 Hz against our 4750-5000 Hz, a near tie (our SK in its band: 0.63). 236: openConMo's
#: best is the narrowest band at fs/2 (5906-6000 Hz, SK 37.7), ours the whole spectrum (level 0,
#: 20.2; ours in that top band: 9.3). The difference is its upper-half filter: with openConMo's
#: (Antoni's time-reversed, sign-alternated copy of the lower one, as its code builds it) in our
#: bank, our SK in that band rises to 23.5 (tested below); the rest is its filters' start from rest.
NEAR_TIES = {"cwru_199"}
UPPER_FILTER = {"cwru_236"}


def openconmo_upper_filter(h):
    """The upper-half filter as openConMo's code builds it from the lower one h (16th order)."""
    n = np.arange(2, h.size + 1)
    return h[(1 - n) % (h.size - 1)] * (-1.0) ** (1 - n)


def cwru_12k_drive_end():
    with open(Path(records.table_path("records.csv")), newline="", encoding="utf-8") as fh:
        return [r["name"] for r in csv.DictReader(fh) if r["dataset"] == "CWRU" and r["fs_hz"] == "12000"]


def level_index(kg, width):
    return [0.5 * FS / n for n in kg.bands].index(pytest.approx(width))


@needs_mirror
def test_the_best_band_is_openconmos_or_a_neighbour_on_every_cwru_record(monkeypatch):
    monkeypatch.setenv(records.MIRROR_ENV, MIRROR)
    same = neighbour = 0
    for name in cwru_12k_drive_end():
        x = records.load_record(name).signal
        ours = fast_kurtogram(x, FS, nlevel=6)
        best = ours.best()
        _, _, _, fc, bw = openconmo_kurtogram.fast_kurtogram(x.copy(), FS, nlevel=6)
        theirs = (fc - bw / 2, fc + bw / 2)
        lo, hi = best["band_hz"]
        if abs(lo - theirs[0]) < 1e-6 * FS and abs(hi - theirs[1]) < 1e-6 * FS:
            same += 1
            continue
        overlap = min(hi, theirs[1]) - max(lo, theirs[0]) > 0
        steps = abs(level_index(ours, hi - lo) - level_index(ours, bw))
        if overlap and steps <= 2:  # a parent, a child or an adjacent band of the next level
            neighbour += 1
            continue
        i, j = level_index(ours, bw), int(round(theirs[0] / bw))
        if name in NEAR_TIES:
            assert ours.sk[i][j] > 0.9 * best["kurtosis"], (name, ours.sk[i][j], best["kurtosis"])
            continue
        assert name in UPPER_FILTER, (name, best["band_hz"], theirs)
        (h, _), thirds = kurtogram._filters()
        swapped = ((h, openconmo_upper_filter(h)), thirds)
        monkeypatch.setattr(kurtogram, "_filters", lambda bank=swapped: bank)
        theirs_in_ours = fast_kurtogram(x, FS, nlevel=6).sk[i][j]
        monkeypatch.undo()
        monkeypatch.setenv(records.MIRROR_ENV, MIRROR)
        assert theirs_in_ours > 2 * ours.sk[i][j], (name, ours.sk[i][j], theirs_in_ours)
    n = len(cwru_12k_drive_end())
    assert n == 60 and same + neighbour + len(NEAR_TIES) + len(UPPER_FILTER) == n
    assert same >= 50  # 52 of the 60 are the very same band (the rest: 6 neighbours, 199 and 236)
