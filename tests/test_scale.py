"""Sweeps at scale (bearingmodel.analysis.sweeps): the same values in process, on a thread pool and on a Dask
LocalCluster; a store that survives a killed worker or a killed run; a store of another grid refused;
Parquet features equal to those of the in-memory Dataset; the features against closed forms."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import bearingmodel as bm
from bearingmodel.analysis import features, sweeps
from bearingmodel.model.dynamics import describe

# A small labelled grid through the CWRU sensor chain: four locations, two loads, slip seeds, two
# noise levels, 16 cases of 0.25 s (the first 0.1 s dropped); chunks of 3 leave a short last chunk.
GRID = dict(
    t_end=0.25,
    t_discard=0.1,
    defect=bm.Defect.from_mm_deg(1.0, 0.0),
    sensor=True,
    fs=12000.0,
    zipped=True,
    location=["outer", "inner", "ball", "none"] * 4,
    load=[200.0, 400.0] * 8,
    seed=list(range(16)),
    slip=[0.01] * 16,
    noise_density=[0.0, 0.002] * 8,
)
CHUNK = 3


@pytest.fixture(scope="module")
def cwru():
    return bm.load_rig("cwru_de")


@pytest.fixture(scope="module")
def reference(cwru):
    """The grid in one batched call, in memory: what every other way must equal."""
    return bm.sweep(cwru, **GRID)


@pytest.fixture(scope="module")
def stored(cwru, tmp_path_factory):
    path = tmp_path_factory.mktemp("stores") / "uninterrupted"
    bm.sweep(cwru, store=path, chunk=CHUNK, progress=False, **GRID)
    return path


def same_values(a, b):
    """Every data variable equal to the bit, every coordinate equal value for value (strings as str)."""
    assert sorted(a.data_vars) == sorted(b.data_vars)
    for v in a.data_vars:
        np.testing.assert_array_equal(np.asarray(a[v].values), np.asarray(b[v].values), err_msg=v)
    assert sorted(a.coords) == sorted(b.coords)
    for c in a.coords:
        x, y = np.asarray(a[c].values), np.asarray(b[c].values)
        if x.dtype.kind in "OUT" or y.dtype.kind in "OUT":
            assert x.astype(object).tolist() == y.astype(object).tolist(), c
        else:
            np.testing.assert_array_equal(x, y, err_msg=c)
    assert a.attrs == b.attrs


def test_the_grid_is_labelled_with_every_location_and_noise(reference):
    ds = reference
    assert ds.sizes["case"] == 16
    assert sorted(set(ds["location"].values.tolist())) == ["ball", "inner", "none", "outer"]
    none = ds.sel(location="none")
    assert (none["n_defects"].values == 0).all() and np.isnan(none["defect_position"].values).all()
    # the noise RMS is the density spread over the band: density x sqrt(fs / 2) (sensor.sensor_signal)
    np.testing.assert_allclose(ds["noise_rms"].values, ds["noise_density"].values * np.sqrt(6000.0), rtol=1e-15)


def test_describe_gives_the_coordinates_simulate_gives(cwru):
    cases = [bm.Case(load=300.0, slip=0.01, seed=3), bm.Case(defects=(bm.Defect.from_mm_deg(0.5, 10.0),))]
    kw = dict(t_end=0.05, outputs=("x",), every=2)
    ran = bm.simulate(cwru, cases, **kw).to_xarray()
    xr.testing.assert_identical(describe(cwru, cases, **kw).to_xarray(), ran.drop_vars("x"))


def test_in_process_store_thread_pool_and_local_clusters_give_identical_values(cwru, reference, stored):
    from distributed import Client, LocalCluster

    same_values(reference, sweeps.open_store(stored).load())
    with ThreadPoolExecutor(2) as pool:
        same_values(reference, bm.sweep(cwru, executor=pool, chunk=CHUNK, progress=False, **GRID))
    for processes in (True, False):
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=processes, dashboard_address=None) as cl:
            with Client(cl) as client:
                same_values(reference, bm.sweep(cwru, executor=client, chunk=CHUNK, progress=False, **GRID))


def test_a_killed_worker_is_replaced_and_the_store_equals_the_uninterrupted_one(cwru, stored, tmp_path):
    from distributed import Client, LocalCluster

    path = tmp_path / "killed-worker"
    grid = dict(GRID)
    # one case per chunk: 16 tasks, so the kill lands while most are still to run (the checksum is of
    # the values, whatever the chunking)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        with Client(cl) as client:
            out = {}
            run = threading.Thread(
                target=lambda: out.setdefault(
                    "ds", bm.sweep(cwru, executor=client, store=path, chunk=1, progress=False, **grid)
                )
            )
            run.start()
            deadline = time.monotonic() + 120
            while len(sweeps.done_chunks(path) if (path / sweeps.DONE).is_dir() else ()) < 1:
                assert time.monotonic() < deadline, "no chunk finished within 120 s"
                time.sleep(0.02)
            victim = next(iter(client.run(os.getpid).values()))
            os.kill(victim, signal.SIGKILL)
            at_kill = len(sweeps.done_chunks(path))
            assert at_kill < 16, "every chunk was done before the kill: nothing was left to recover"
            run.join(timeout=300)
            assert not run.is_alive()
    assert "ds" in out, "the sweep did not finish after a worker was killed"
    assert sweeps.checksum(path) == sweeps.checksum(stored)
    pd.testing.assert_frame_equal(sweeps.read_features(path), sweeps.read_features(stored))


def test_a_killed_run_resumes_with_only_the_missing_chunks(stored, tmp_path):
    path = tmp_path / "killed-run"
    script = textwrap.dedent(
        f"""
        import bearingmodel as bm, test_scale as t
        bm.sweep(bm.load_rig("cwru_de"), store={str(path)!r}, chunk=1, progress=False, **t.GRID)
        """
    )
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).parent), NUMBA_NUM_THREADS="1")
    proc = subprocess.Popen([sys.executable, "-c", script], env=env)
    try:
        deadline = time.monotonic() + 120
        while not ((path / sweeps.DONE).is_dir() and sweeps.done_chunks(path)):
            assert proc.poll() is None, "the sweep ended before it could be killed"
            assert time.monotonic() < deadline, "no chunk finished within 120 s"
            time.sleep(0.005)
    finally:
        proc.kill()
        proc.wait()
    n_chunks = json.loads((path / sweeps.SPEC).read_text())["chunks"]
    first = sweeps.done_chunks(path)
    assert 0 < len(first) < n_chunks, f"the kill came too late to test a resume: {len(first)} of {n_chunks} done"
    with pytest.raises(ValueError, match="chunks are not done"):
        sweeps.open_store(path)
    with pytest.raises(ValueError, match="chunks are not done"):
        sweeps.read_features(path)
    assert len(sweeps.read_features(path, partial=True)) == len(first)
    before = {k: (path / sweeps.DONE / f"chunk-{k:06d}.json").stat().st_mtime_ns for k in first}
    bm.sweep(bm.load_rig("cwru_de"), store=path, chunk=1, progress=False, **GRID)
    after = {k: (path / sweeps.DONE / f"chunk-{k:06d}.json").stat().st_mtime_ns for k in first}
    assert before == after, "a chunk already done was run again"
    assert sweeps.done_chunks(path) == set(range(n_chunks))
    assert sweeps.checksum(path) == sweeps.checksum(stored)


def test_a_store_of_another_grid_is_refused_and_left_as_it_was(cwru, stored, tmp_path):
    files = {p: p.stat().st_mtime_ns for p in stored.rglob("*")}
    total = sweeps.checksum(stored)
    for change in (dict(load=[250.0, 400.0] * 8), dict(t_end=0.3)):
        with pytest.raises(ValueError, match="holds another sweep"):
            bm.sweep(cwru, store=stored, chunk=CHUNK, progress=False, **(GRID | change))
    with pytest.raises(ValueError, match="holds another sweep"):  # the chunking makes the store too
        bm.sweep(cwru, store=stored, chunk=CHUNK + 1, progress=False, **GRID)
    assert {p: p.stat().st_mtime_ns for p in stored.rglob("*")} == files
    assert sweeps.checksum(stored) == total
    other = tmp_path / "not-a-store"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="is not a sweep store"):
        bm.sweep(cwru, store=other, chunk=CHUNK, progress=False, **GRID)
    assert [p.name for p in other.iterdir()] == ["notes.txt"]


def test_the_store_reads_without_the_package_and_its_features_equal_the_in_memory_ones(cwru, reference, stored):
    ds = xr.open_zarr(stored / "signals.zarr", consolidated=False)  # plain xarray, no bearingmodel
    np.testing.assert_array_equal(ds["acceleration"].values, reference["acceleration"].values)
    table = pd.read_parquet(stored / "features").sort_values("case").reset_index(drop=True)
    expected = features.case_features(reference, cwru)
    # exact: a case's features do not depend on the chunk it was computed in (C-ordered input)
    pd.testing.assert_frame_equal(table, expected, check_dtype=False, check_exact=True)
    assert len(table) == 16 and table["case"].tolist() == list(range(16))
    assert {"location", "load", "seed", "noise_density", "defect_width", "env_ratio_bpfo"} <= set(table.columns)


def test_features_of_known_signals_match_their_closed_forms(cwru):
    """A sine of amplitude A at BPFO: the flat-top line reads A (flat-top scalloping < 0.01 dB),
    RMS A/sqrt 2, kurtosis 3/2 and crest factor sqrt 2 of a sine; Gaussian noise: kurtosis 3 within
    its sampling error (sd sqrt(24/n)), and no clear envelope line (ratio ~ 1)."""
    fs, n = 12000.0, 12000
    t = np.arange(n) / fs
    speed = cwru.shaft_speed
    bpfo = bm.defect_frequencies(cwru.bearing, speed).bpfo
    rng = np.random.default_rng(1)
    x = np.stack([0.5 * np.sin(2 * np.pi * bpfo * t), rng.standard_normal(n)])
    ds = xr.Dataset(
        {"acceleration": (("case", "time"), x)},
        coords={"time": t, "case_number": ("case", [0, 1]), "speed": ("case", [speed, speed])},
        attrs={"sample_rate_Hz": fs, "resonance_Hz": 3000.0},
    )
    f = features.case_features(ds, cwru)
    sine, noise = f.iloc[0], f.iloc[1]
    assert sine["line_bpfo_1_m_s2"] == pytest.approx(0.5, rel=2e-3)
    # over a fractional number of periods the RMS departs by at most 1 / (8 pi f T) = 3.7e-4 and the
    # kurtosis by at most (5/12) / (2 pi f T) = 6.2e-4 (f = BPFO, T = 1 s): 1e-3 covers both
    assert sine["rms_m_s2"] == pytest.approx(0.5 / np.sqrt(2), rel=1e-3)
    assert sine["kurtosis"] == pytest.approx(1.5, rel=1e-3)
    # a sine over a fractional number of periods has a mean of at most A / (pi f T): removing it moves
    # the peak by as much
    assert sine["crest_factor"] == pytest.approx(np.sqrt(2), rel=1.0 / (np.pi * bpfo * n / fs))
    assert noise["kurtosis"] == pytest.approx(3.0, abs=4 * np.sqrt(24 / n))
    # noise has no line: an envelope bin's amplitude is Rayleigh, and exceeds 5 times the median with
    # probability 2^-25 per bin
    assert noise["env_ratio_bpfo"] < 5.0


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(executor=object()), "executor must be None"),
        (dict(chunk=0), "chunk"),
        (dict(fs=None), "needs fs"),
    ],
)
def test_bad_input_is_refused_by_name(cwru, kwargs, match):
    with pytest.raises(ValueError, match=match):
        bm.sweep(cwru, **(GRID | kwargs))


def test_noise_needs_a_sensor(cwru):
    with pytest.raises(ValueError, match="need sensor="):
        bm.sweep(cwru, t_end=0.1, load=[100.0], noise_density=[0.0])


def test_sweep_axes_for_data_sets(cwru):
    """A fault-free case is made once whatever the defect axes; 'none' beside healthy=True, an unknown
    location, a negative noise density and outputs other than ax with a sensor are refused by name;
    a speed axis with a profile indexes its repr and keeps the mean speeds in speed_value."""
    from bearingmodel.model.results import sweep_cases

    d = bm.Defect.from_mm_deg(0.3, 0.0)
    cases, index, _ = sweep_cases(dict(location=["none", "outer"], width=[0.3e-3, 0.5e-3]), d)
    assert [c.defects == () for c in cases] == [True, False, False]
    assert len({repr(sorted(r.items())) for r in index}) == len(index)
    with pytest.raises(ValueError, match="healthy=True"):
        sweep_cases(dict(location=["none", "outer"]), d, healthy=True)
    with pytest.raises(ValueError, match="location = 'outr' is not a location: allowed"):
        sweep_cases(dict(location=["outr"]), d)
    with pytest.raises(ValueError, match="noise_density"):
        sweep_cases(dict(load=[200.0], noise_density=[0.001, -0.001]), d, sensor=True)
    with pytest.raises(ValueError, match="outputs"):
        bm.sweep(cwru, **(GRID | dict(simulate_kwargs=dict(outputs=("x",)))))
    ramp = bm.LinearRamp(start=150.0, end=170.0, duration=0.2)
    ds = bm.sweep(cwru, t_end=0.2, speed=[ramp, 160.0], simulate_kwargs=dict(outputs=("x",), every=10))
    assert ds["speed"].values.tolist() == [repr(ramp), "160.0"]
    t_last = float(ds["time"].values[-1])  # the mean over the samples kept
    # the same closed form of the ramp's mean: rounding only
    np.testing.assert_allclose(ds["speed_value"].values, [ramp.mean_speed(t_last), 160.0], rtol=1e-12)


def test_data_set_designs_of_other_seeds_share_no_random_stream():
    from studies import dataset

    a, b = dataset.design(64, 0)["axes"], dataset.design(64, 1)["axes"]
    assert not set(a["seed"]) & set(b["seed"])
    assert [a["location"].count(k) for k in dataset.LOCATIONS] == [16] * 4


def test_labels_go_with_their_cases_into_the_index_the_store_and_its_features(cwru, tmp_path):
    """labels= puts a per-case value beside the axes: an index level to select on, the same in memory
    and in a store of chunks that split the cases (so every chunk takes its own cases' values), a
    feature column, and part of the fingerprint (another labelling is another sweep); bad labels are
    refused by name."""
    grid = dict(t_end=0.05, zipped=True, load=[300.0, 600.0, 900.0], simulate_kwargs=dict(outputs=("x",)))
    member = [4, 7, 4]
    ds = bm.sweep(cwru, labels={"member": member}, **grid)
    assert ds["member"].values.tolist() == member and ds["member"].attrs["long_name"] == "label member"
    assert ds.sel(member=4)["load"].values.tolist() == [300.0, 900.0]
    np.testing.assert_array_equal(ds["x"].values, bm.sweep(cwru, **grid)["x"].values)  # a label simulates nothing
    store = tmp_path / "s"
    stored = bm.sweep(cwru, labels={"member": member}, store=store, chunk=2, progress=False, **grid)
    assert stored["member"].values.tolist() == member
    assert sweeps.read_features(store)["member"].tolist() == member
    with pytest.raises(ValueError, match="holds another sweep"):
        bm.sweep(cwru, labels={"member": [4, 7, 5]}, store=store, chunk=2, progress=False, **grid)
    # the same values as a numpy array or a pandas Series are the same sweep: the store resumes
    for same in (np.array(member), pd.Series(member)):
        bm.sweep(cwru, labels={"member": same}, store=store, chunk=2, progress=False, **grid)
    # strings through a store; with healthy=True the healthy cases come last, as sweep_cases orders them
    healthy = bm.sweep(
        cwru,
        t_end=0.05,
        defect=bm.Defect.from_mm_deg(1.0, 0.0),
        healthy=True,
        load=[300.0, 600.0],
        labels={"group": ["a", "b", "a", "b"]},
        simulate_kwargs=dict(outputs=("x",)),
        store=tmp_path / "h",
        chunk=3,
        progress=False,
    )
    assert healthy["defective"].values.tolist() == [True, True, False, False]
    assert [str(v) for v in healthy["group"].values] == ["a", "b", "a", "b"]  # StringDType from the store
    assert sweeps.read_features(tmp_path / "h")["group"].tolist() == ["a", "b", "a", "b"]
    for labels, match in [
        ({"load": [1, 2, 3]}, "the name 'load' is not allowed"),
        ({"defect_kind": [1, 2, 3]}, "the name 'defect_kind' is not allowed"),
        ({"label": [1, 2, 3]}, "the name 'label' is not allowed"),  # each case's own label coordinate
        ({"x": [1, 2, 3]}, "the name 'x' is not allowed"),  # an output
        ({"noise_rms": [1, 2, 3]}, "the name 'noise_rms' is not allowed"),  # a sensor sweep's variable
        ({"kurtosis": [1, 2, 3]}, "the name 'kurtosis' is not allowed"),  # a feature column
        ({"env_line_x": [1, 2, 3]}, "the name 'env_line_x' is not allowed"),
        ({"member": [1, 2]}, r"labels\['member'\]: 2 values for 3 cases"),
        ({"member": 4}, "a int, not a sequence"),
        ({"member": [1, None, 2]}, "a number or a string"),
        ({"member": [1, "a", 2]}, "numbers and strings mixed"),
        ({"member": [1.0, np.nan, 2.0]}, "NaN or infinite"),
        (["member"], "labels must be a dict"),
    ]:
        with pytest.raises(ValueError, match=match):
            bm.sweep(cwru, labels=labels, **grid)
