"""Notebook 18's study: a fault classifier trained on model signals alone, tested on every measured record.

The training set (:func:`generate`) is drawn per case over what a real rig does not tell
(:data:`RANGES`, each with its source), on two bearings at two rates (:data:`RIGS`): the CWRU
drive-end 6205 at 12 kHz and the MFPT bearing at 24,414 Hz (a quarter of MFPT's 97,656 Hz and half
its 48,828 Hz: measured records at those rates are decimated to it). Every transfer path is drawn,
none is the fit of a measured record. Two quantities come from measured records, both of which are
also test records: the noise is drawn about the level of each rig's fault-free record (cwru_97,
mfpt_baseline_1, as the rigs table holds it), and the clearance's range is notebook 17's, whose
preload end rests partly on CWRU's 12:00 records. Each case is simulated
for :data:`T_END` with :data:`T_DISCARD` dropped, leaving one segment of :data:`SEGMENT_S`, and
stored by :func:`~bearingmodel.analysis.sweeps.sweep` (Zarr + Parquet, checksummed); the
classifier's features (:func:`~bearingmodel.analysis.classifier.fault_features`) are computed once
per store and cached beside it.

The measured records (:func:`measured_segments`) are cut into segments of the same length after
the same decimation, and never enter training, feature selection or tuning: :func:`train` takes a
table of simulated cases and refuses one that holds a measured row.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import multiprocessing
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from bearingmodel.analysis import classifier as clf
from bearingmodel.analysis import sweeps
from bearingmodel.io.records import load_record, registry
from bearingmodel.measurement import TransferPath
from bearingmodel.model.bearing import load_rig, rpm_to_rad_s
from bearingmodel.model.defects import Defect

from . import prediction
from .paths import DATA

#: Where the training set is cached (ignored by git: made by the first run, reused by the next).
CACHE = DATA / "cache" / "sim2real"
#: The two rigs simulated: the rigs table's name and the rate the signals are made at [Hz].
RIGS = {"cwru": ("cwru_de", 12000.0), "mfpt": ("mfpt_nice", 24414.0)}
#: Simulated time per case and the start dropped [s]: one 1 s segment is kept (the rotor settles
#: within 0.1 s, notebook 04; the housing mode's start-up within a few ms).
T_END, T_DISCARD = 1.25, 0.25
SEGMENT_S = 1.0
LOCATIONS = clf.CLASSES
_CLEARANCE = prediction.RANGES["CWRU"]["clearance"]
#: The training ranges: (law, low, high, unit, source). ``log``: uniform in the logarithm.
RANGES = {
    "speed": (
        "lin",
        rpm_to_rad_s(1400.0),
        rpm_to_rad_s(1900.0),
        "rad/s",
        "shaft 1400-1900 rpm: CWRU's 1720-1797 rpm and MFPT's 1500 rpm, with margin",
    ),
    "load": (
        "log",
        100.0,
        1500.0,
        "N",
        "radial load: CWRU publishes none (notebook 17 estimates 42-424 N), MFPT 25-300 lbf (111-1334 N)",
    ),
    "width": (
        "lin",
        0.15e-3,
        1.2e-3,
        "m",
        "defect width: CWRU's 0.18-0.71 mm seeded faults, MFPT's unpublished ones (notebook 13 takes 1 mm)",
    ),
    "position": ("lin", 0.0, 2.0 * math.pi, "rad", "any angle"),
    "slip": ("lin", 0.005, 0.02, "", "ball slip, 0.5-2 % of a spacing (Randall & Antoni 2011: 1-2 %)"),
    "clearance": (
        "lin",
        *_CLEARANCE[1:3],
        "m",
        "mounted radial clearance, down to a preload (notebook 17's range): " + _CLEARANCE[3],
    ),
    "resonance": (
        "log",
        2000.0,
        None,
        "Hz",
        "the housing mode: 2 kHz up to 0.4 x the rate (accelerometer-mounted housings ring at a few kHz)",
    ),
    "damping_ratio": ("lin", 0.02, 0.08, "", "the mode's damping ratio, 2-8 % (structural modes of housings)"),
    "gain": ("log", 0.01, 10.0, "1/kg", "the mode's gain 1/m_r: a modal mass of 0.1-100 kg"),
    "noise_factor": (
        "log",
        0.5,
        2.0,
        "",
        "the sensor noise's density over the rig's fault-free record's (rigs table: cwru_97, mfpt_baseline_1)",
    ),
}
#: The defect template whose fields the design sets, and the cases per chunk of the stores.
_TEMPLATE = Defect(position=0.0, width=0.5e-3)
CHUNK = 64
#: Cases per rig in the training set, and the seed of its design.
CASES_PER_RIG = 1024
SEED = 0
#: The measured records' labels in the class names.
FAULT_CLASS = {"none": "none", "outer race": "outer", "inner race": "inner", "ball": "ball"}


def _draw(rng, key, n, hi=None):
    law, lo, top, *_ = RANGES[key]
    top = hi if top is None else top
    if law == "log":
        return np.exp(rng.uniform(math.log(lo), math.log(top), n))
    return rng.uniform(lo, top, n)


def design(rig_key: str, n: int, seed: int = SEED):
    """The zipped sweep axes and the transfer paths of ``n`` training cases on rig ``rig_key``.

    A quarter of the cases per location (shuffled); every other quantity drawn by
    :data:`RANGES` with numpy's PCG64 seeded by (``seed``, the rig's place in :data:`RIGS`); the
    case's slip and noise stream seeded by a number no other case of either rig shares."""
    name, fs = RIGS[rig_key]
    rig = load_rig(name)
    k_rig = list(RIGS).index(rig_key)
    rng = np.random.Generator(np.random.PCG64([seed, k_rig]))
    location = np.array(LOCATIONS)[rng.permutation(np.arange(n) % len(LOCATIONS))]
    draws = {k: _draw(rng, k, n, hi=0.4 * fs) for k in RANGES}
    paths = [
        TransferPath(float(f), float(z), float(g), noise_density=0.0)
        for f, z, g in zip(draws["resonance"], draws["damping_ratio"], draws["gain"])
    ]
    axes = {
        "location": location.tolist(),
        "width": draws["width"].tolist(),
        "position": draws["position"].tolist(),
        "load": draws["load"].tolist(),
        "speed": draws["speed"].tolist(),
        "slip": draws["slip"].tolist(),
        "clearance": draws["clearance"].tolist(),
        "seed": [(seed * len(RIGS) + k_rig) * 2**32 + i for i in range(n)],
        "noise_density": (rig.sensor.noise_density * draws["noise_factor"]).tolist(),
    }
    return rig, fs, axes, paths


def generate(root=CACHE, n_per_rig: int = CASES_PER_RIG, seed: int = SEED, executor=None, progress=None) -> dict:
    """Simulate the training set into ``root``/<rig> (resuming, or reusing a finished store of the
    same design) and return each rig's store."""
    stores = {}
    for key in RIGS:
        rig, fs, axes, paths = design(key, n_per_rig, seed)
        store = Path(root) / f"{key}-{n_per_rig}-{seed}"
        kwargs = dict(
            t_end=T_END,
            t_discard=T_DISCARD,
            defect=_TEMPLATE,
            zipped=True,
            sensor=paths,
            fs=fs,
            store=store,
            chunk=CHUNK,
            executor=executor,
            progress=progress,
            dtype="float32",
        )
        try:
            sweeps.sweep(rig, **kwargs, **axes)
        except ValueError as err:  # the cache holds another design, or one of an older package: made again
            if "holds another sweep" not in str(err):
                raise
            shutil.rmtree(store)
            sweeps.sweep(rig, **kwargs, **axes)
        stores[key] = store
    return stores


def _source_digest() -> str:
    return hashlib.sha256(Path(clf.__file__).read_bytes()).hexdigest()[:16]


def training_table(stores: dict, workers: int = 1) -> pd.DataFrame:
    """The classifier's features of every simulated case with its labels (one row per case), cached
    beside each store under the store's fingerprint and the feature code's digest."""
    from concurrent.futures import ProcessPoolExecutor

    tables = []
    for key, store in stores.items():
        spec = sweeps._read_spec(Path(store))
        cache = (
            Path(store).parent / f"{Path(store).name}.features-{spec['fingerprint'][:16]}-{_source_digest()}.parquet"
        )
        if cache.exists():
            tables.append(pd.read_parquet(cache))
            continue
        labels = sweeps.read_features(store)[
            [
                "case",
                "location",
                "width",
                "position",
                "load",
                "speed",
                "slip",
                "clearance",
                "noise_density",
                "resonance",
                "damping_ratio",
                "gain",
            ]
        ]
        bounds = sweeps.chunk_bounds(len(labels), 32)
        jobs = [(store, lo, hi) for lo, hi in bounds]
        if workers > 1:  # fresh interpreters (spawn): a forked child of a threaded parent can hang;
            # the package's function, which a fresh interpreter imports (this module may not be on its path)
            with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
                parts = list(pool.map(clf.store_features, *zip(*jobs)))
        else:
            parts = [clf.store_features(*j) for j in jobs]
        feats = pd.DataFrame(np.concatenate(parts), columns=clf.feature_names())
        table = pd.concat([labels.reset_index(drop=True).assign(rig=key, fs_Hz=RIGS[key][1]), feats], axis=1)
        for old in Path(store).parent.glob(f"{Path(store).name}.features-*.parquet"):
            old.unlink()  # the features of an older store or feature code: never read again
        table.to_parquet(cache, index=False)
        tables.append(table)
    out = pd.concat(tables, ignore_index=True)
    out.attrs["source"] = "simulated"
    return out


def measured_records() -> list[str]:
    """Every measured record the classifier is tested on: the CWRU 12 kHz drive-end fault records,
    CWRU's fault-free record and every MFPT record (records table)."""
    reg = registry()
    return [
        n
        for n, e in reg.items()
        if e["dataset"] == "MFPT" or (e["dataset"] == "CWRU" and (e["fs_hz"] == "12000" or e["fault"] == "none"))
    ]


def measured_segments(names=None) -> pd.DataFrame:
    """One row per segment of :data:`SEGMENT_S` of every measured record (decimated to the rate its
    rig is trained at, :func:`~bearingmodel.analysis.classifier.to_rate`): the record's labels and
    the features."""
    from bearingmodel.model.bearing import load_bearing

    rates = [fs for _, fs in RIGS.values()]
    rows = []
    for name in names or measured_records():
        rec = load_record(name)
        e = rec.meta
        x, fs = clf.to_rate(rec.signal, rec.fs, rates)
        n = int(round(SEGMENT_S * fs))
        w = 2.0 * math.pi * rec.shaft_hz
        bearing = load_bearing(e["bearing"])
        for k in range(x.size // n):
            f = clf.fault_features(x[k * n : (k + 1) * n], fs, bearing, w)
            rows.append(
                {
                    "record": name,
                    "dataset": e["dataset"],
                    "fault": FAULT_CLASS[e["fault"]],
                    "size_in": float(e["fault_diameter_in"]) if e["fault_diameter_in"] else math.nan,
                    "position": e["fault_position"],
                    "load_hp": e["load"] if e["dataset"] == "CWRU" else "",
                    "fs_Hz": fs,
                    "segment": k,
                }
                | f
            )
    out = pd.DataFrame(rows)
    out.attrs["source"] = "measured"
    return out


#: The models compared by cross-validation, each with the grid searched (scikit-learn).
def candidates():
    from sklearn.ensemble import HistGradientBoostingClassifier, RandomForestClassifier
    from sklearn.linear_model import LogisticRegression
    from sklearn.pipeline import Pipeline
    from sklearn.preprocessing import StandardScaler

    return {
        "logistic regression": (
            Pipeline([("scale", StandardScaler()), ("model", LogisticRegression(max_iter=2000))]),
            {"model__C": [0.1, 1.0, 10.0]},
        ),
        "random forest": (
            RandomForestClassifier(n_estimators=200, random_state=0, n_jobs=1),
            {"min_samples_leaf": [1, 4]},
        ),
        "gradient boosting": (
            HistGradientBoostingClassifier(random_state=0),
            {"learning_rate": [0.05, 0.1]},
        ),
    }


def _check_simulated(table):
    if table.attrs.get("source") != "simulated" or "record" in table.columns:
        raise ValueError("train takes simulated cases only: this table holds measured records")


def train(table: pd.DataFrame, features=None, folds: int = 5, seed: int = SEED):
    """The model chosen by stratified ``folds``-fold cross-validation on the simulated ``table``
    alone (every candidate and grid point of :func:`candidates`), refitted on all of it. Returns
    (estimator, scores: one row per candidate and grid point, mean accuracy and its spread)."""
    from sklearn.model_selection import GridSearchCV, StratifiedKFold

    _check_simulated(table)
    features = features or clf.feature_names()
    X, y = table[features].to_numpy(), table["location"].to_numpy()
    cv = StratifiedKFold(folds, shuffle=True, random_state=seed)
    rows, best = [], None
    for name, (est, grid) in candidates().items():
        search = GridSearchCV(est, grid, cv=cv, scoring="accuracy", n_jobs=1).fit(X, y)
        for params, m, s in zip(
            search.cv_results_["params"], search.cv_results_["mean_test_score"], search.cv_results_["std_test_score"]
        ):
            rows.append({"model": name, "params": repr(params), "cv_accuracy": m, "cv_std": s})
        if best is None or search.best_score_ > best[0]:
            best = (search.best_score_, name, search.best_estimator_)
    scores = pd.DataFrame(rows)
    scores["chosen"] = (scores["model"] == best[1]) & (
        scores["cv_accuracy"] == scores[scores["model"] == best[1]]["cv_accuracy"].max()
    )
    return best[2], scores


def fit_one(table: pd.DataFrame, model: str, params: dict, features=None, random_state=None):
    """The candidate ``model`` with ``params`` fitted on the simulated ``table`` (no search); with
    ``random_state``, that seed of the estimator's own randomness instead of its default."""
    from sklearn.base import clone

    _check_simulated(table)
    est = clone(candidates()[model][0]).set_params(**params)
    if random_state is not None and "random_state" in est.get_params():
        est.set_params(random_state=random_state)
    features = features or clf.feature_names()
    return est.fit(table[features].to_numpy(), table["location"].to_numpy())


def fit_baseline(segments: pd.DataFrame, model: str, params: dict, features=None):
    """The cross-rig baseline: the candidate ``model`` with ``params`` fitted on measured
    ``segments`` (a table of :func:`measured_segments`, labels in ``fault``). It is the only model
    fitted on measured rows, and it is never the one trained on simulations."""
    from sklearn.base import clone

    if segments.attrs.get("source") != "measured" or "record" not in segments.columns:
        raise ValueError("fit_baseline takes measured segments (measured_segments)")
    est = clone(candidates()[model][0]).set_params(**params)
    features = features or clf.feature_names()
    return est.fit(segments[features].to_numpy(), segments["fault"].to_numpy())


def record_votes(est, segments: pd.DataFrame, features=None) -> pd.DataFrame:
    """Each record's predicted class (the largest mean probability over its segments, as
    :func:`~bearingmodel.analysis.classifier.classify`) and the share of its segments voting for it."""
    features = features or clf.feature_names()
    proba = est.predict_proba(segments[features].to_numpy())
    classes = np.asarray(est.classes_)
    seg = segments[["record", "dataset", "fault", "size_in", "position", "load_hp"]].copy()
    seg["vote"] = classes[np.argmax(proba, axis=1)]
    for k, c in enumerate(classes):
        seg[f"p_{c}"] = proba[:, k]
    rows = []
    for _, g in seg.groupby("record", sort=False):
        mean = g[[f"p_{c}" for c in classes]].mean().to_numpy()
        pred = classes[int(np.argmax(mean))]
        rows.append(
            g.iloc[0][["record", "dataset", "fault", "size_in", "position", "load_hp"]].to_dict()
            | {
                "segments": len(g),
                "predicted": pred,
                "share_of_segments": float(np.mean(g["vote"] == pred)),
                "segment_accuracy": float(np.mean(g["vote"] == g["fault"])),
            }
        )
    return pd.DataFrame(rows)


def data_card(stores: dict, command: str) -> str:
    """The training set's data card (Markdown): the rigs, the ranges with their sources, the labels,
    the features, the exact command, the package's version and each store's checksum."""
    from importlib.metadata import version

    lines = [
        "# Data card: notebook 18's training set (simulated only)",
        "",
        f"Made by `{command}` with bearingmodel {version('bearingmodel')}. Each case is one signal of "
        f"{SEGMENT_S:g} s (simulated {T_END:g} s, the first {T_DISCARD:g} s dropped), the sensor's acceleration in "
        "m/s^2, a quarter of each rig's cases per location (none, outer, inner, ball).",
        "",
        "| store | rig | rate [Hz] | cases | checksum (sweeps.checksum) |",
        "|---|---|---|---|---|",
    ]
    for key, store in stores.items():
        n = sweeps._read_spec(Path(store))["cases"]
        lines.append(f"| `{Path(store).name}` | {RIGS[key][0]} | {RIGS[key][1]:g} | {n} | `{sweeps.checksum(store)}` |")
    lines += ["", "## Drawn per case", "", "| quantity | law | range | unit | source |", "|---|---|---|---|---|"]
    for k, (law, lo, hi, unit, source) in RANGES.items():
        top = "0.4 x the rate" if hi is None else f"{hi:.4g}"
        lines.append(f"| `{k}` | {law} | {lo:.4g} - {top} | {unit or '-'} | {source} |")
    lines += [
        "",
        "Held as the rigs table states them: the rotor's mass and damping, the bearing's geometry. The "
        "transfer path of each case (`resonance`, `damping_ratio`, `gain` coordinates) is drawn, none is a "
        "fit to a measured record; the noise density is the rig's fault-free record's times `noise_factor`.",
        "",
        "## Files",
        "",
        "Each store: `signals.zarr` (`acceleration` on case, time, float32; the labels as coordinates), "
        "`features/` (Parquet, `bearingmodel.analysis.features`), `sweep.json`, `done/`; beside it, "
        "`<store>.features-<fingerprint>-<code>.parquet`, the classifier's features "
        "(`bearingmodel.analysis.classifier.fault_features`). Verify a copy with `bearingmodel.analysis.sweeps.verify`.",
    ]
    return "\n".join(lines) + "\n"


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description="Make notebook 18's training set (studies.sim2real).")
    ap.add_argument("--cases", type=int, default=CASES_PER_RIG, help=f"cases per rig (default {CASES_PER_RIG})")
    ap.add_argument("--seed", type=int, default=SEED)
    ap.add_argument("--workers", type=int, default=1, help="processes for the features")
    args = ap.parse_args(argv)
    command = f"python -m studies.sim2real --cases {args.cases} --seed {args.seed}"
    t0 = time.perf_counter()
    stores = generate(CACHE, args.cases, args.seed, progress=True)
    t1 = time.perf_counter()
    training_table(stores, workers=args.workers)
    t2 = time.perf_counter()
    card = data_card(stores, command)
    (CACHE / "DATACARD.md").write_text(card)
    print(card)
    print(f"sim2real: {CACHE}: simulated in {t1 - t0:.0f} s, features in {t2 - t1:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
