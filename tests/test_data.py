"""The experimental-data loader: checksums, quirks, refusal of bad files."""

import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from bearingmodel import defect_frequencies, envelope_spectrum, load_bearing
from bearingmodel.analysis.classifier import to_rate
from bearingmodel.io import records as bmdata

ROOT = Path(__file__).resolve().parents[1]

MIRROR = Path(os.environ.get(bmdata.MIRROR_ENV) or ROOT.parent / "shared" / "data")
needs_mirror = pytest.mark.skipif(
    not (MIRROR / "cwru" / "130.mat").is_file(), reason=f"no data mirror (set {bmdata.MIRROR_ENV})"
)


@pytest.fixture
def mirror(monkeypatch):
    monkeypatch.setenv(bmdata.MIRROR_ENV, str(MIRROR))
    return MIRROR


@needs_mirror
def test_every_registry_checksum_matches_the_mirror(mirror):
    for name, entry in bmdata.registry().items():
        path = mirror / entry["file"]
        assert path.stat().st_size == int(entry["bytes"]), name
        assert bmdata.sha256(path) == entry["sha256"], name


@needs_mirror
def test_cwru_record_length_rate_and_speed(mirror):
    r = bmdata.load_record("cwru_130")
    assert r.signal.size == 121991 and r.fs == 12000.0  # data README: 121991 samples at 12 kHz
    assert r.shaft_hz == pytest.approx(1796 / 60, rel=1e-12)  # X130RPM = 1796, divided by 60: rounding only
    assert bmdata.load_record("cwru_97").fs == 48000.0  # the 48 kHz quirk of 97.mat


@needs_mirror
def test_mfpt_record_length_rate_and_speed(mirror):
    r = bmdata.load_record("mfpt_OuterRaceFault_vload_3")
    assert r.signal.size == 146484 and r.fs == 48828.0  # sr stored as uint16
    assert r.shaft_hz == 25.0
    assert bmdata.load_record("mfpt_baseline_1").fs == 97656.0  # sr stored as int32


@needs_mirror
def test_envelope_finds_bpfo_within_one_percent_in_130(mirror):
    r = bmdata.load_record("cwru_130")
    bpfo = defect_frequencies(load_bearing("SKF6205"), 2 * np.pi * r.shaft_hz).bpfo
    spec = envelope_spectrum(r.signal, r.fs, band=(2000.0, 5500.0))
    amp, f = spec.amplitude_at(bpfo, tolerance=0.07 * bpfo)  # search +-7 %, as the data README did
    assert abs(f / bpfo - 1) < 0.01  # measured 107.6 Hz vs 107.3 Hz: 0.3 % (slip)


@needs_mirror
def test_a_flipped_byte_is_refused(mirror, tmp_path, monkeypatch):
    (tmp_path / "cwru").mkdir()
    bad = tmp_path / "cwru" / "130.mat"
    shutil.copyfile(mirror / "cwru" / "130.mat", bad)
    with open(bad, "r+b") as fh:
        fh.seek(5000)
        b = fh.read(1)
        fh.seek(5000)
        fh.write(bytes([b[0] ^ 0x01]))
    monkeypatch.setenv(bmdata.MIRROR_ENV, str(tmp_path))
    with pytest.raises(bmdata.DataError, match=r"130.mat does not match its checksum: expected sha256 35a09530"):
        bmdata.load_record("cwru_130")


def test_a_missing_mirror_file_names_the_file_and_the_checksum(tmp_path, monkeypatch):
    monkeypatch.setenv(bmdata.MIRROR_ENV, str(tmp_path))
    with pytest.raises(bmdata.DataError, match=r"cwru/130.mat is missing from the mirror .*sha256 35a09530"):
        bmdata.fetch("cwru_130")


def test_an_unreachable_source_gives_one_clear_error_and_leaves_the_cache_clean(tmp_path, monkeypatch):
    monkeypatch.delenv(bmdata.MIRROR_ENV, raising=False)
    monkeypatch.setenv(bmdata.CACHE_ENV, str(tmp_path / "cache"))
    entry = dict(bmdata.registry()["cwru_130"], url="http://127.0.0.1:9/130.mat")  # discard port: refused
    monkeypatch.setattr(bmdata, "_entry", lambda name: entry)
    with pytest.raises(bmdata.DataError, match=r"could not download cwru/130.mat from http://127.0.0.1:9/130.mat"):
        bmdata.fetch("cwru_130")
    assert list((tmp_path / "cache").rglob("*.mat")) == []  # no partial file left behind


def test_a_corrupt_cache_entry_is_not_used(tmp_path, monkeypatch):
    monkeypatch.delenv(bmdata.MIRROR_ENV, raising=False)
    monkeypatch.setenv(bmdata.CACHE_ENV, str(tmp_path))
    (tmp_path / "cwru").mkdir()
    (tmp_path / "cwru" / "130.mat").write_bytes(b"truncated")
    entry = dict(bmdata.registry()["cwru_130"], url="http://127.0.0.1:9/130.mat")
    monkeypatch.setattr(bmdata, "_entry", lambda name: entry)
    with pytest.raises(bmdata.DataError, match="could not download"):
        bmdata.fetch("cwru_130")
    assert not (tmp_path / "cwru" / "130.mat").exists()  # the truncated file was removed, not used


def test_unknown_record_name():
    with pytest.raises(ValueError, match="record name = 'cwru_999'"):
        bmdata.fetch("cwru_999")


def test_an_unwritable_cache_gives_one_clear_error(tmp_path, monkeypatch):
    # The tests run as root, for whom chmod does not make a folder read-only; a cache path below a
    # regular file cannot be created by anyone, which is the same fault seen from the loader.
    monkeypatch.delenv(bmdata.MIRROR_ENV, raising=False)
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("x")
    monkeypatch.setenv(bmdata.CACHE_ENV, str(blocker / "cache"))
    with pytest.raises(bmdata.DataError, match=r"cannot create the data cache .*set BEARINGMODEL_DATA_CACHE"):
        bmdata.fetch("cwru_130")
    assert blocker.read_text() == "x"


@pytest.fixture
def local_source(tmp_path):
    """A web server on loopback serving a copy of the mirror: the download path without the internet."""
    import functools
    import http.server
    import threading

    root = tmp_path / "served"
    (root / "cwru").mkdir(parents=True)
    shutil.copyfile(MIRROR / "cwru" / "130.mat", root / "cwru" / "130.mat")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(root))
    handler.log_message = lambda *a, **k: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield root, f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@needs_mirror
def test_download_verifies_caches_and_is_not_repeated(local_source, tmp_path, monkeypatch):
    root, url = local_source
    monkeypatch.delenv(bmdata.MIRROR_ENV, raising=False)
    monkeypatch.setenv(bmdata.CACHE_ENV, str(tmp_path / "cache"))
    entry = dict(bmdata.registry()["cwru_130"], url=f"{url}/cwru/130.mat")
    monkeypatch.setattr(bmdata, "_entry", lambda name: entry)
    path = bmdata.fetch("cwru_130")
    assert path == tmp_path / "cache" / "cwru" / "130.mat" and bmdata.sha256(path) == entry["sha256"]
    (root / "cwru" / "130.mat").unlink()  # the source is gone: the cached copy must serve
    assert bmdata.fetch("cwru_130") == path
    assert bmdata.load_record("cwru_130").signal.size == 121991


@needs_mirror
def test_a_corrupt_download_is_refused_and_not_kept(local_source, tmp_path, monkeypatch):
    root, url = local_source
    with open(root / "cwru" / "130.mat", "r+b") as fh:
        fh.seek(-10, 2)
        fh.write(b"0123456789")
    monkeypatch.delenv(bmdata.MIRROR_ENV, raising=False)
    monkeypatch.setenv(bmdata.CACHE_ENV, str(tmp_path / "cache"))
    entry = dict(bmdata.registry()["cwru_130"], url=f"{url}/cwru/130.mat")
    monkeypatch.setattr(bmdata, "_entry", lambda name: entry)
    with pytest.raises(bmdata.DataError, match=r"does not match its checksum \(expected sha256 35a09530"):
        bmdata.fetch("cwru_130")
    assert list((tmp_path / "cache").rglob("*.mat")) == []


@needs_mirror
def test_records_without_an_rpm_variable_take_the_nominal_speed_and_their_own_channel_name(mirror):
    """3001-3008 (0.028 in, NTN) store only X048..X059_DE_time and no RPM (data README, section 1b)."""
    r = bmdata.load_record("cwru_3001")
    # the rpm / 60: rounding only
    assert r.meta["channel"] == "X056_DE_time" and r.shaft_hz == pytest.approx(1797 / 60, rel=1e-12)
    assert r.signal.size == 120801


@needs_mirror
def test_the_model_s_bpfi_lies_within_one_percent_of_every_skf_inner_race_record(mirror, rig):
    """Issue 11's measurement check: the line the envelope reading finds in each SKF inner-race record
    (105-108, 169-172, 209-212) is within 1 % of the kinematic BPFI at the record's speed (seen: 0.04
    to 0.30 %), and its first sidebands are f_s apart within one 0.1 Hz bin of the 10 s record."""
    from studies.comparison import compare_with_records

    names = [f"cwru_{n}" for n in (105, 106, 107, 108, 169, 170, 171, 172, 209, 210, 211, 212)]
    table, _, _ = compare_with_records(rig, names, "inner", (2000.0, 5500.0), t_end=0.5, t_discard=0.1)
    assert table.geometry_published.all()
    assert (table.error_pct.abs() < 1.0).all(), table[["record", "error_pct"]]
    assert table.diagnosable.all()
    assert ((table.sideband_spacing_measured_hz - table.shaft_hz).abs() <= 0.1).all()
    # the model, read the same way, finds its own line at BPFI within its 2.5 Hz bin (0.4 s kept)
    assert ((table.model_line_hz - table.model_hz).abs() <= 2.5).all()


@needs_mirror
def test_the_shaft_speed_of_158_is_that_of_its_harmonics_not_its_label(mirror):
    """Data README, CWRU caveat 6: 158.mat says 1773 rpm; its shaft comb fits about 29.96 Hz."""
    from bearingmodel.diagnosis import estimate_shaft_speed

    r = bmdata.load_record("cwru_158")
    assert r.shaft_hz == pytest.approx(1773 / 60, rel=1e-12)  # the rpm / 60: rounding only
    est = estimate_shaft_speed(r.signal, r.fs, 0.95 * r.shaft_hz, 1.05 * r.shaft_hz)
    assert est == pytest.approx(29.96, abs=0.05)  # 0.1 Hz bins; the README's reading, to half a bin


@needs_mirror
def test_diagnose_finds_the_outer_race_in_every_record_smith_and_randall_grade_y_by_method_1(mirror):
    """Issue 13: the envelope method (1) at CWRU's 2-5.5 kHz finds the outer race wherever Smith &
    Randall (2015, as transcribed) grade the drive end Y with their method 1."""
    import math

    from bearingmodel.diagnosis import diagnose
    from studies.comparison import smith_randall_grades

    grades = smith_randall_grades()
    reg = bmdata.registry()
    names = [
        n for n in grades.index if reg[n]["fault"] == "outer race" and str(grades.loc[n, "method_1"]).startswith("Y")
    ]
    assert len(names) >= 20
    bearing = load_bearing("SKF6205")
    for n in names:
        r = bmdata.load_record(n)
        report = diagnose(r.signal, r.fs, bearing, 2 * math.pi * r.shaft_hz, method=1, band=(2000.0, 5500.0))
        assert report.found == "outer", (n, {k: g.grade for k, g in report.grades.items()})


@needs_mirror
def test_method_4_names_no_location_on_the_fault_free_record_and_the_true_one_on_clear_faults(mirror):
    """The cyclostationary method (4) against Smith & Randall's grades (2015, as transcribed): no
    location on the fault-free record 97 (the issue's requirement: no alarm), and the record's own
    on one record of each location they grade Y: outer 130, inner 105, ball 3005 (0.028 in)."""
    import math

    from bearingmodel.diagnosis import diagnose
    from studies.comparison import smith_randall_grades

    grades = smith_randall_grades()
    bearing = load_bearing("SKF6205")
    for name, true in (("cwru_97", None), ("cwru_130", "outer"), ("cwru_105", "inner"), ("cwru_3005", "ball")):
        if true is not None:
            assert str(grades.loc[name, "overall"]).startswith("Y"), name  # the premise: graded Y
        r = bmdata.load_record(name)
        x, _ = to_rate(r.signal, r.fs, (12000.0,))  # 97.mat is sampled at 48 kHz (docs/data.md, CWRU quirks)
        report = diagnose(x, 12000.0, bearing, 2 * math.pi * r.shaft_hz, method=4)
        assert report.found == true, (name, {k: g.grade for k, g in report.grades.items()})
