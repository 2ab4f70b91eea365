"""Stores that notice damage (bearingmodel.analysis.sweeps): a flipped bit in a signal chunk, a
Parquet part cut short or deleted, a done record deleted, edited or garbled, each found by
``verify`` and named by chunk, case range and file; reading refuses the store with that list; a rerun
of the same sweep recomputes exactly the damaged chunks and ends with the checksum of an
uninterrupted run. Damage to the template is refused, and a store of the layout before checksums is
refused as unverifiable."""

import json
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import bearingmodel as bm
from bearingmodel.analysis import sweeps

# Seven cases through the CWRU sensor chain, chunks of 2 (the last one short), 0.1 s each: the
# features, the noise and every defect location in a few seconds.
GRID = dict(
    t_end=0.1,
    defect=bm.Defect.from_mm_deg(1.0, 0.0),
    sensor=True,
    fs=12000.0,
    zipped=True,
    location=["outer", "inner", "ball", "none", "outer", "inner", "ball"],
    load=[200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0],
    noise_density=[0.0, 0.002] * 3 + [0.0],
    chunk=2,
    progress=False,
)


@pytest.fixture(scope="module")
def rig():
    return bm.load_rig("cwru_de")


@pytest.fixture(scope="module")
def pristine(rig, tmp_path_factory):
    path = tmp_path_factory.mktemp("integrity") / "pristine"
    bm.sweep(rig, store=path, **GRID)
    return path, sweeps.checksum(path)


@pytest.fixture
def store(pristine, tmp_path):
    path = tmp_path / "store"
    shutil.copytree(pristine[0], path)
    return path


def flip_bit(path: Path, at: float = 0.5):
    data = bytearray(path.read_bytes())
    data[int(len(data) * at)] ^= 0x10
    path.write_bytes(bytes(data))


def truncate(path: Path):
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])


def edit_record_hash(path: Path):
    record = json.loads(path.read_text())
    name = next(iter(record["sha256"]))
    record["sha256"][name] = "0" * 64
    path.write_text(json.dumps(record))


SIGNAL = "signals.zarr/acceleration/c/1/0"  # chunk 1: cases 2-3
PART = "features/part-000001.parquet"
DONE = "done/chunk-000001.json"
DAMAGES = {
    "flipped bit in a signal chunk": (lambda s: flip_bit(s / SIGNAL), SIGNAL, "changed"),
    "flipped bit in the noise RMS": (
        lambda s: flip_bit(s / "signals.zarr/noise_rms/c/1", 0.9),
        "signals.zarr/noise_rms/c/1",
        "changed",
    ),
    "truncated Parquet part": (lambda s: truncate(s / PART), PART, "changed"),
    "deleted Parquet part": (lambda s: (s / PART).unlink(), PART, "missing"),
    "deleted signal chunk": (lambda s: (s / SIGNAL).unlink(), SIGNAL, "missing"),
    "done record with a wrong hash": (lambda s: edit_record_hash(s / DONE), SIGNAL, "changed"),
    "garbled done record": (lambda s: (s / DONE).write_text('{"chunk": 1, "cases": [2, 4], "sha'), DONE, "unreadable"),
}


@pytest.mark.parametrize("damage", list(DAMAGES))
def test_each_damage_is_found_named_refused_and_repaired(rig, pristine, store, damage):
    do, file, kind = DAMAGES[damage]
    assert sweeps.verify(store) == []
    do(store)
    found = sweeps.verify(store)
    assert found == [sweeps.Damage(1, (2, 4), file, kind)], found
    text = str(found[0])
    assert text.startswith(f"chunk 1 (cases 2-3): {file}: ")
    # every way of reading refuses it with that line, not a codec's or pyarrow's error
    for read in (sweeps.open_store, sweeps.read_features, sweeps.checksum):
        with pytest.raises(sweeps.StoreDamaged, match="Rerun the same sweep") as err:
            read(store)
        assert text in str(err.value) and err.value.damage == found
    others = {k: (store / f"done/chunk-{k:06d}.json").stat().st_mtime_ns for k in (0, 2, 3)}
    with pytest.warns(UserWarning, match=r"recomputing 1 damaged chunk\(s\):\n  chunk 1 \(cases 2-3\)"):
        bm.sweep(rig, store=store, **GRID)
    assert {k: (store / f"done/chunk-{k:06d}.json").stat().st_mtime_ns for k in (0, 2, 3)} == others, (
        "a chunk that was whole was recomputed"
    )
    assert sweeps.verify(store) == []
    assert sweeps.checksum(store) == pristine[1]


def test_a_deleted_done_record_reads_as_not_done_and_the_rerun_completes_it(rig, pristine, store):
    (store / DONE).unlink()
    assert sweeps.verify(store) == [sweeps.Damage(1, (2, 4), DONE, "not done")]
    with pytest.raises(ValueError, match="1 of 4 chunks are not done"):
        sweeps.open_store(store)
    assert len(sweeps.read_features(store, partial=True)) == 5  # the other chunks, verified, still read
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an unfinished chunk is no damage: no warning
        bm.sweep(rig, store=store, **GRID)
    assert sweeps.checksum(store) == pristine[1]


def test_partial_reads_verify_the_chunks_done(store):
    (store / "done/chunk-000003.json").unlink()
    flip_bit(store / SIGNAL)
    with pytest.raises(sweeps.StoreDamaged, match="chunk 1 \\(cases 2-3\\)"):
        sweeps.read_features(store, partial=True)


def test_plain_readers_fail_on_a_changed_chunk_too(store):
    """The crc32c codec: xarray without this package refuses a flipped bit instead of decoding it."""
    meta = json.loads((store / "signals.zarr/acceleration/zarr.json").read_text())
    assert [c["name"] for c in meta["codecs"]] == ["bytes", "zstd", "crc32c"]
    flip_bit(store / SIGNAL)
    ds = xr.open_zarr(store / "signals.zarr", consolidated=False)
    with pytest.raises(ValueError, match="checksum"):
        ds["acceleration"].isel(case=slice(2, 4)).load()
    assert np.isfinite(ds["acceleration"].isel(case=slice(0, 2)).values).all()  # the other chunks still read


def test_damage_to_the_template_is_refused_and_nothing_is_recomputed(rig, store):
    coord = "signals.zarr/load/c/0"
    flip_bit(store / coord)
    assert sweeps.verify(store) == [sweeps.Damage(None, None, coord, "changed")]
    files = {p: p.stat().st_mtime_ns for p in store.rglob("*")}
    with pytest.raises(sweeps.StoreDamaged, match="(?s)template: signals.zarr/load/c/0: changed.*delete the store"):
        bm.sweep(rig, store=store, **GRID)
    with pytest.raises(sweeps.StoreDamaged, match="cannot be recomputed chunk by chunk"):
        sweeps.open_store(store)
    assert {p: p.stat().st_mtime_ns for p in store.rglob("*")} == files


def test_a_store_without_checksums_is_refused_as_unverifiable(rig, store):
    spec_path = store / sweeps.SPEC
    spec = json.loads(spec_path.read_text())
    spec["store_version"] = 1
    del spec["template_sha256"]
    spec_path.write_text(json.dumps(spec))
    for call in (sweeps.open_store, sweeps.read_features, sweeps.verify, lambda s: bm.sweep(rig, store=s, **GRID)):
        with pytest.raises(ValueError, match="layout version 1, written before stores carried checksums"):
            call(store)
    spec_path.write_text("{not json")
    with pytest.raises(ValueError, match="sweep.json is not valid JSON"):
        sweeps.verify(store)
