"""make bench (i): notebook 18's training set made from nothing, the classifier trained, one record classified.

    python bench/bench_sim2real.py [--cases N]

Times, in one run on this machine: the simulation of the training set (studies.sim2real.generate,
in process, the kernel on every core) into a fresh folder, its classifier features
(studies.sim2real.training_table, two processes), the model's choice and fit (studies.sim2real.train:
every candidate's cross-validation and the refit) with its peak of traced memory (tracemalloc,
which numpy's arrays report to), and classify() on ten one-second segments. Needs no measured
record: the segments are noise.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "notebooks"))

import bearingmodel as bm  # noqa: E402
from bearingmodel.analysis import classifier as clf  # noqa: E402
from studies import sim2real as s2r  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=s2r.CASES_PER_RIG, help="cases per rig (notebook 18's default)")
    ap.add_argument("--quick", action="store_true", help="20 cases per rig (a smoke test)")
    args = ap.parse_args(argv)
    n = 20 if args.quick else args.cases
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        stores = s2r.generate(Path(tmp), n, s2r.SEED)
        t_sim = time.perf_counter() - t0
        t0 = time.perf_counter()
        table = s2r.training_table(stores, workers=2)
        t_feat = time.perf_counter() - t0
        tracemalloc.start()
        t0 = time.perf_counter()
        est, scores = s2r.train(table)
        t_train = time.perf_counter() - t0
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        model = {
            "estimator": est,
            "rates_Hz": [fs for _, fs in s2r.RIGS.values()],
            "speed_range_rad_s": [s2r.RANGES["speed"][1], s2r.RANGES["speed"][2]],
            "segment_s": s2r.SEGMENT_S,
        }
        x = np.random.default_rng(0).standard_normal(10 * 12000)
        t0 = time.perf_counter()
        clf.classify(x, 12000.0, bm.load_bearing("SKF6205"), bm.rpm_to_rad_s(1750.0), model)
        t_cls = time.perf_counter() - t0
    total = 2 * n
    chosen = scores[scores["chosen"]].iloc[0]
    print(
        f"\n(i) notebook 18's training set ({total} cases, {n} per rig, {s2r.SEGMENT_S:g} s kept of {s2r.T_END:g} s) from nothing"
    )
    print(f"    simulated into its stores:   {t_sim:7.1f} s  ({t_sim / total * 1e3:.1f} ms per case, in process)")
    print(f"    classifier features:         {t_feat:7.1f} s  ({t_feat / total * 1e3:.1f} ms per case, 2 processes)")
    print(
        f"    model chosen and fitted:     {t_train:7.1f} s  ({len(scores)} candidates x 5 folds and the refit; "
        f"chosen {chosen['model']}), peak traced memory {peak / 2**20:.0f} MiB"
    )
    print(f"    classify(), 10 segments:     {t_cls:7.2f} s")


if __name__ == "__main__":
    main()
