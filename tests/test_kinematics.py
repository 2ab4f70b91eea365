"""Eqs. 1-3 against the values CWRU publishes for the same bearing (SKF 6205: 9 x 7.94 mm, d_m 39.04 mm)."""

import math

import pytest

from bearingmodel import cage_speed, defect_frequencies, load_bearing, rpm_to_rad_s


def sig4(v):
    """Round to four significant figures: "agree to four significant figures" means equal after this."""
    return float(f"{v:.4g}")


def test_paper_speeds(bearing):
    ws = rpm_to_rad_s(2400)
    assert ws == pytest.approx(251.327, abs=5e-4)  # 2400 rpm = 80 pi rad/s, to half a unit of its third decimal
    assert sig4(cage_speed(bearing, ws)) == 100.1  # docs/model_notes.md 100.106; paper rounds to 100
    f = defect_frequencies(bearing, ws)
    assert f.shaft == pytest.approx(40.0, rel=1e-12)  # 80 pi / 2 pi: rounding only
    assert round(f.bpfo, 2) == 143.39  # docs/model_notes.md; the paper says 144
    assert round(f.ftf, 3) == 15.932
    assert round(f.bpfi, 3) == 216.609


def test_orders_match_cwru_published_multiples(bearing):
    orders = defect_frequencies(bearing, rpm_to_rad_s(1797)).orders()
    # CWRU "Bearing Specifications" for the 6205-2RS JEM drive-end bearing: 3.5848, 5.4152, 0.39828, 4.7135
    assert sig4(orders["BPFO"]) == sig4(3.5848)
    assert sig4(orders["BPFI"]) == sig4(5.4152)
    assert sig4(orders["FTF"]) == sig4(0.39828)
    assert sig4(orders["2xBSF"]) == sig4(4.7135)


def test_frequencies_scale_linearly_with_speed(bearing):
    f1 = defect_frequencies(bearing, 100.0)
    f3 = defect_frequencies(bearing, 300.0)
    for name in ("shaft", "ftf", "bpfo", "bpfi", "bsf"):
        assert getattr(f3, name) == pytest.approx(3 * getattr(f1, name), rel=1e-13)  # rounding only
    # BPFO + BPFI = Z f_s for any geometry (outer race fixed), an identity of Eqs. 1-2
    assert f1.bpfo + f1.bpfi == pytest.approx(bearing.n_balls * f1.shaft, rel=1e-13)


def test_mfpt_bearing_bpfo():
    # MFPT data README: NICE bearing, 8 x 0.235 in on 1.245 in, shaft 25 Hz -> BPFO 81.12 Hz
    f = defect_frequencies(load_bearing("MFPT_NICE"), 2 * math.pi * 25)
    assert round(f.bpfo, 2) == 81.12
    assert round(f.ftf, 2) == 10.14
