"""Notebook 18's protocol and the package's classifier (bearingmodel.analysis.classifier).

Trained on model signals only: the training set's making and training read no measured record
(a spy on the record loader), ``train`` refuses measured rows; a sweep with a transfer path per
case gives each case the bits of its own single-path sweep; the features find an impulse train at
its fault order; a saved model rebuilds byte for byte and loads back to the same predictions, and a
file holding an untrusted type is refused; ``classify`` refuses a rate, speed or length outside the
training's, by name.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import bearingmodel as bm
from bearingmodel.analysis import classifier as clf
from bearingmodel.measurement import TransferPath


@pytest.fixture(scope="module")
def small_set(tmp_path_factory):
    """A training set of 16 cases per rig (made here, never read from the cache)."""
    from studies import sim2real as s2r

    root = tmp_path_factory.mktemp("sim2real")
    stores = s2r.generate(root, 16, seed=7)
    return s2r, stores, s2r.training_table(stores)


def test_training_reads_no_measured_record(monkeypatch, tmp_path):
    from studies import sim2real as s2r

    calls = []
    import bearingmodel.io.records as records

    def spy(*args, **kwargs):
        calls.append(args)
        raise AssertionError("a measured record was read")

    monkeypatch.setattr(records, "load_record", spy)
    monkeypatch.setattr(s2r, "load_record", spy)
    stores = s2r.generate(tmp_path, 8, seed=3)
    table = s2r.training_table(stores)
    s2r.train(table, folds=2)
    assert calls == []
    assert set(table["location"]) == set(clf.CLASSES)


def test_train_refuses_measured_rows(small_set):
    s2r, _, table = small_set
    measured = table.assign(record="cwru_130")
    measured.attrs["source"] = "measured"
    with pytest.raises(ValueError, match="simulated cases only"):
        s2r.train(measured, folds=2)
    with pytest.raises(ValueError, match="simulated cases only"):
        s2r.fit_one(measured, "random forest", {})


def test_design_ranges_and_streams(small_set):
    s2r, stores, table = small_set
    for key, (_, fs) in s2r.RIGS.items():
        t = table[table["rig"] == key]
        law, lo, hi, *_ = s2r.RANGES["resonance"]
        assert t["resonance"].between(lo, 0.4 * fs).all()
        assert t["speed"].between(s2r.RANGES["speed"][1], s2r.RANGES["speed"][2]).all()
        assert (t["location"].value_counts() == len(t) // 4).all()  # a quarter per location
    assert table.groupby("rig")["case"].count().tolist() == [16, 16]
    # every case's slip and noise stream of its own, across both rigs
    seeds = np.concatenate([s2r.design(k, 16, 7)[2]["seed"] for k in s2r.RIGS])
    assert len(set(seeds.tolist())) == seeds.size


def test_sweep_with_a_path_per_case_matches_each_alone():
    rig = bm.load_rig("cwru_de")
    paths = [TransferPath(2500.0 + 700.0 * k, 0.03 + 0.01 * k, 0.5 + k, noise_density=0.0) for k in range(3)]
    loads, seeds = [300.0, 450.0, 600.0], [11, 12, 13]
    kw = dict(t_end=0.06, t_discard=0.02, fs=12000.0, zipped=True, noise_density=[1e-3, 2e-3, 3e-3])
    ds = bm.sweep(rig, sensor=paths, load=loads, seed=seeds, **kw)
    assert ds["resonance"].values.tolist() == [p.frequency for p in paths]
    for k in range(3):
        one = bm.sweep(
            rig, sensor=paths[k], load=[loads[k]], seed=[seeds[k]], **(kw | {"noise_density": [kw["noise_density"][k]]})
        )
        assert np.array_equal(one["acceleration"].values[0], ds["acceleration"].values[k])
    with pytest.raises(ValueError, match="one per case"):
        bm.sweep(rig, sensor=paths[:2], load=loads, seed=seeds, **kw)
    with pytest.raises(ValueError, match="sensor must be"):
        bm.sweep(rig, sensor=["a path"] * 3, load=loads, seed=seeds, **kw)


def test_features_find_an_impulse_train_at_its_order():
    # impulses at the fault frequency f in white noise make a line at f in the envelope spectrum
    # far above its floor (a ratio of 10 or more: log10 >= 1); the other locations' fundamentals
    # stay near the noise's ratio (log10 below 0.7, a ratio of 5). The spacing jitters by 1 %, as
    # slip makes it: a strictly periodic train shorter than the linear predictor's order (100
    # samples; BPFI's period is 74) would be predicted, and removed, by the kurtogram's pre-whitening
    b, w, fs = bm.load_bearing("SKF6205"), bm.rpm_to_rad_s(1750.0), 12000.0
    freqs = bm.defect_frequencies(b, w)
    rng = np.random.default_rng(1)
    for loc, f in (("outer", freqs.bpfo), ("inner", freqs.bpfi)):
        x = rng.standard_normal(12000)
        t = np.cumsum(np.full(int(f) + 2, 1.0 / f) * (1.0 + 0.01 * rng.standard_normal(int(f) + 2)))
        x[np.round(t[t < 0.999] * fs).astype(int)] += 12.0
        v = clf.fault_features(x, fs, b, w)
        assert v[f"kurtogram_{loc}_1"] >= 1.0 and v[f"prewhitened_{loc}_1"] >= 1.0
        others = [o for o in ("outer", "inner") if o != loc]
        assert all(v[f"kurtogram_{o}_1"] < 0.7 for o in others)
    assert list(v) == clf.feature_names()


def test_to_rate_decimates_whole_multiples_only():
    x = np.sin(2 * np.pi * 100.0 * np.arange(97656) / 97656.0)
    y, r = clf.to_rate(x, 97656.0, (12000.0, 24414.0))
    assert r == 24414.0 and y.size == 24414
    # the 100 Hz tone survives the anti-aliasing filter: RMS 1/sqrt(2) within 1 % (edges aside)
    assert abs(np.sqrt(np.mean(y[1000:-1000] ** 2)) - 1 / math.sqrt(2)) < 0.01
    with pytest.raises(ValueError, match="fs = 10000 Hz is outside"):
        clf.to_rate(x, 10000.0, (12000.0, 24414.0))
    # a rate within the tolerance of a trained one keeps its own value (the features use the true rate)
    y, r = clf.to_rate(x[:12100], 12100.0, (12000.0, 24414.0))
    assert r == 12100.0 and y.size == 12100
    y, r = clf.to_rate(x, 97656.0 * 1.005, (12000.0, 24414.0))
    assert r == 97656.0 * 1.005 / 4


def test_saved_model_is_byte_stable_and_loads_the_same(small_set, tmp_path):
    s2r, _, table = small_set
    est = s2r.fit_one(table, "random forest", {"min_samples_leaf": 1})
    kw = dict(rates=[12000.0, 24414.0], speed_range=(150.0, 200.0), segment_s=1.0, trained_on="test")
    a = clf.save_model(tmp_path / "a.skops", est, **kw)
    b = clf.save_model(tmp_path / "b.skops", est, **kw)
    assert a.read_bytes() == b.read_bytes()
    m = clf.load_model(a)
    X = table[clf.feature_names()].to_numpy()
    assert np.array_equal(m["estimator"].predict_proba(X), est.predict_proba(X))
    assert m["classes"] == list(est.classes_)  # the order of the probabilities' columns
    # a file holding a type outside TRUSTED is refused before anything in it runs
    import skops.io as sio

    sio.dump({"estimator": pd.Timestamp(0), "features": clf.feature_names()}, tmp_path / "bad.skops")
    with pytest.raises(ValueError, match="not trusted"):
        clf.load_model(tmp_path / "bad.skops")


def test_classify_refuses_what_it_was_not_trained_on(small_set, tmp_path):
    s2r, _, table = small_set
    est = s2r.fit_one(table, "random forest", {"min_samples_leaf": 1})
    w_lo, w_hi = s2r.RANGES["speed"][1], s2r.RANGES["speed"][2]
    path = clf.save_model(
        tmp_path / "m.skops", est, rates=[12000.0, 24414.0], speed_range=(w_lo, w_hi), segment_s=1.0, trained_on="t"
    )
    b = bm.load_bearing("SKF6205")
    x = np.random.default_rng(0).standard_normal(30000)
    c = clf.classify(x, 12000.0, b, 0.5 * (w_lo + w_hi), path)
    assert c.segments == 2 and c.location in clf.CLASSES
    assert math.isclose(sum(c.probability.values()), 1.0)
    with pytest.raises(ValueError, match="fs = 10000 Hz is outside"):
        clf.classify(x, 10000.0, b, w_lo, path)
    with pytest.raises(ValueError, match="shaft_speed = .* outside the training range"):
        clf.classify(x, 12000.0, b, 0.5 * w_lo, path)
    with pytest.raises(ValueError, match="at least one segment"):
        clf.classify(x[:6000], 12000.0, b, w_lo, path)
    with pytest.raises(ValueError, match="NaN or infinite"):
        clf.classify(np.full(12000, np.nan), 12000.0, b, w_lo, path)
    with pytest.raises(ValueError, match="signal is constant"):
        clf.classify(np.zeros(12000), 12000.0, b, w_lo, path)
    m = clf.load_model(path) | {"bearings": ["MFPT_NICE"]}
    with pytest.warns(UserWarning, match="not one the model was trained on"):
        clf.classify(x, 12000.0, b, w_lo, m)


def test_committed_table_columns_and_no_measured_training():
    from studies.paths import RESULTS

    t = pd.read_csv(RESULTS / "tables" / "x18_sim2real.csv")
    issue_columns = [
        "record", "dataset", "fault", "size_in", "position", "load_hp", "segments", "predicted",
        "share_of_segments", "diagnose_found", "smith_randall_grade",
    ]  # fmt: skip
    assert all(c in t.columns for c in issue_columns)
    assert set(t["fault"]) == set(clf.CLASSES)
    assert t["record"].is_unique
    m = clf.load_model(RESULTS / "models" / "sim2real.skops")
    assert "no measured record" in m["trained_on"]
