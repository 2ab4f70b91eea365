"""`make bench`, part (f): sweeps at scale (bearingmodel.analysis.sweeps), in process and on a Dask LocalCluster.

The workload: cases through the CWRU sensor chain at 12 kHz (rig cwru_de), the four locations in
turn (outer, inner, ball 1 mm, none), loads 200-800 N, 0.5 s simulated with the first 0.1 s dropped,
written to a Zarr and Parquet store (float32 signals) in chunks of 256 cases, features included.
Printed: (f1) the same 1,024 cases in process (the kernel on every core) and on a 2-worker
LocalCluster (one kernel thread per worker), the cluster's overhead in percent (target < 20 %);
(f2) throughput against the number of cases (256 to 16,384), each count in a fresh driver process on
a fresh cluster, with the driver's resident set before the sweep and its largest during it (psutil,
sampled), and the busiest worker's peak (getrusage) (target: the driver's at 16,384 cases within
1.5 x its at 1,024); (f3) what the store's checksums cost: the same cases in process into a store
with them (the crc32c codec, the SHA-256 of every file in the done records) and into one without
(as written before they existed), in alternating rounds, and the time of ``verify`` on the finished
store (which every open and resume does), each against the sweep's time (target: at most 5 %);
(f4) the time of ``make dataset`` for 4,096 cases on a 2-worker LocalCluster. Medians of ``--repeats``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

import bearingmodel as bm

RIG_NAME = "cwru_de"
FS = 12000.0
T_END, T_DISCARD = 0.5, 0.1
CHUNK = 256
LOCATIONS = ("outer", "inner", "ball", "none")


DEFECT = bm.Defect.from_mm_deg(1.0, 0.0)


def axes(n: int) -> dict:
    """The zipped sweep axes of ``n`` cases."""
    return dict(
        location=[LOCATIONS[i % 4] for i in range(n)],
        load=list(200.0 + 600.0 * np.arange(n) / max(n - 1, 1)),
        seed=list(range(n)),
    )


def run_sweep(n: int, store: Path, executor=None, chunk: int = CHUNK) -> float:
    """Seconds to run ``n`` cases into a new ``store`` (bm.sweep, signals stored in float32)."""
    t0 = time.perf_counter()
    bm.sweep(
        bm.load_rig(RIG_NAME),
        t_end=T_END,
        t_discard=T_DISCARD,
        defect=DEFECT,
        zipped=True,
        sensor=True,
        fs=FS,
        executor=executor,
        store=store,
        chunk=chunk,
        progress=False,
        dtype="float32",
        **axes(n),
    )
    return time.perf_counter() - t0


class RssWatch:
    """The largest resident set of this process while it runs, sampled every 20 ms (psutil): the
    process's peak since its start (getrusage) would be its imports' and warm-up's, whatever the sweep."""

    def __init__(self):
        import psutil

        self.proc, self.peak, self.stop = psutil.Process(), 0, threading.Event()
        self.start_mb = self.proc.memory_info().rss / 2**20
        self.thread = threading.Thread(target=self.watch, daemon=True)
        self.thread.start()

    def watch(self):
        while not self.stop.is_set():
            self.peak = max(self.peak, self.proc.memory_info().rss)
            self.stop.wait(0.02)

    def done(self) -> float:
        self.stop.set()
        self.thread.join()
        return max(self.peak, self.proc.memory_info().rss) / 2**20


def cluster(workers: int = 2):
    from distributed import Client, LocalCluster

    cl = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return cl, Client(cl)


def warm(tmp: Path, executor, chunk: int) -> None:
    """Two chunks' worth first, so that every process has loaded the kernel (both of its paths) and scipy."""
    run_sweep(2 * chunk, tmp / f"warm-{id(executor)}", executor, chunk=chunk)


def child(n: int, chunk: int) -> None:
    """One case count in this fresh process on a fresh cluster: prints a JSON line."""
    tmp = Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    cl, client = cluster()
    try:
        warm(tmp, client, chunk)
        watch = RssWatch()
        seconds = run_sweep(n, tmp / "store", client, chunk=chunk)
        driver = watch.done()
        workers = client.run(lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)  # kB on Linux
        row = {"n": n, "seconds": seconds, "driver_before_mb": watch.start_mb, "driver_mb": driver}
        print(json.dumps(row | {"worker_mb": max(workers.values())}))
    finally:
        client.close()
        cl.close()
        shutil.rmtree(tmp, ignore_errors=True)


def integrity(n: int, chunk: int, rep: int) -> None:
    """(f3): the sweep into a store with and without checksums, in alternating rounds, and verify."""
    from bearingmodel.analysis import sweeps

    tmp = Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    times = {True: [], False: []}
    ratios, verify = [], []
    try:
        warm(tmp, None, chunk)
        for i in range(max(rep, 3)):
            for on in (True, False) if i % 2 == 0 else (False, True):
                sweeps._CHECKSUMS = on
                try:
                    times[on].append(run_sweep(n, tmp / f"integrity-{on}-{i}", None, chunk))
                finally:
                    sweeps._CHECKSUMS = True
            ratios.append(times[True][-1] / times[False][-1])
            t0 = time.perf_counter()
            damage = sweeps.verify(tmp / f"integrity-True-{i}")
            verify.append(time.perf_counter() - t0)
            assert damage == [], damage
        size = sum(p.stat().st_size for p in (tmp / "integrity-True-0").rglob("*") if p.is_file()) / 2**20
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    on, off, ver = (statistics.median(v) for v in (times[True], times[False], verify))
    write = 100 * (statistics.median(ratios) - 1)
    check = 100 * ver / on
    print(
        f"(f3) store checksums, {n} cases in process ({size:.0f} MB store), {len(ratios)} alternating rounds: with "
        f"{on:.2f} s, without {off:.2f} s: writing costs {write:+.1f} % (median of the rounds' ratios); "
        f"verify {ver * 1e3:.0f} ms = {check:.1f} % of the sweep (target <= 5 % each: "
        f"{'ok' if max(write, check) <= 5 else 'OVER'})"
    )


def dataset_time(n: int) -> None:
    """(f4): ``make dataset``'s command for ``n`` cases on a 2-worker LocalCluster, timed whole (the
    cluster's start, the sweep, the data card) in a fresh process, into a temporary folder."""
    root = Path(__file__).resolve().parents[1]
    tmp = Path(tempfile.mkdtemp(prefix="bench-dataset-"))
    try:
        cmd = [
            sys.executable,
            "-m",
            "studies.dataset",
            "--out",
            str(tmp / "store"),
            "--cases",
            str(n),
            "--workers",
            "2",
        ]
        env = dict(os.environ, PYTHONPATH=str(root / "notebooks"))
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=root)
        seconds = time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(
        f"(f4) make dataset, {n} cases (the data set's mix: its own location, width, position, speed, slip seed "
        f"and notebook 17 member each) on a 2-worker LocalCluster: {seconds:.1f} s"
    )


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3, help="runs per timing of (f1); the median is reported")
    ap.add_argument("--quick", action="store_true", help="small counts and chunks (a smoke test)")
    ap.add_argument("--child", type=int, help=argparse.SUPPRESS)
    ap.add_argument("--chunk", type=int, default=CHUNK, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        child(args.child, args.chunk)
        return
    chunk = 16 if args.quick else CHUNK
    n_over = 64 if args.quick else 1024
    counts = (32, 128) if args.quick else (256, 1024, 4096, 16384)
    rep = 1 if args.quick else args.repeats
    print(
        f"\n(f) sweeps at scale: rig {RIG_NAME}, sensor chain at {FS:g} Hz, {T_END} s per case ({T_DISCARD} s dropped), "
        f"chunks of {chunk}, Zarr + Parquet store"
    )
    tmp = Path(tempfile.mkdtemp(prefix="bench-sweep-"))
    try:
        warm(tmp, None, chunk)
        local = statistics.median(run_sweep(n_over, tmp / f"local-{i}", None, chunk) for i in range(rep))
        t0 = time.perf_counter()
        cl, client = cluster()
        start = time.perf_counter() - t0
        try:
            warm(tmp, client, chunk)
            on = statistics.median(run_sweep(n_over, tmp / f"cluster-{i}", client, chunk) for i in range(rep))
        finally:
            client.close()
            cl.close()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(
        f"(f1) {n_over} cases: in process {local:.2f} s, on a 2-worker LocalCluster {on:.2f} s "
        f"(cluster start {start:.1f} s, not counted): overhead {100 * (on / local - 1):+.0f} % (target < 20 %)"
    )
    integrity(n_over, chunk, rep)
    print("(f2) against the number of cases, 2-worker LocalCluster, a fresh driver each")
    rows = []
    for n in counts:
        cmd = [sys.executable, str(Path(__file__).resolve()), "--child", str(n), "--chunk", str(chunk)]
        out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=dict(os.environ)).stdout
        row = json.loads(out.strip().splitlines()[-1])
        rows.append(row)
        print(
            f"    {n:6d} cases: {row['seconds']:7.2f} s, {n * T_END / row['seconds']:6.1f} case x simulated s per s, "
            f"driver {row['driver_before_mb']:4.0f} MB before, {row['driver_mb']:4.0f} MB at most during it; "
            f"a worker's peak {row['worker_mb']:4.0f} MB"
        )
    dataset_time(64 if args.quick else 4096)
    ref = rows[0] if args.quick else next(r for r in rows if r["n"] == 1024)
    big = rows[-1]
    ratio = big["driver_mb"] / ref["driver_mb"]
    print(
        f"    driver memory at {big['n']} cases = {ratio:.2f} x that at {ref['n']} (target <= 1.5: "
        f"{'ok' if ratio <= 1.5 else 'OVER'}); worker {big['worker_mb'] / ref['worker_mb']:.2f} x"
    )


if __name__ == "__main__":
    main()
