"""`make bench`: the solver's speed and memory, against the compiled loops of shared/bench.

Prints, for the model of shared/bench/limit.c (semi-implicit Euler at the paper's step, 9 balls,
one 1 mm Hermite defect at 0 deg, Table 1, K = 49582 N/mm^1.5), medians of several runs, the
solver on ONE thread against the compiled loops (which run on one core: the per-core ratio, the
figure that counts; the solver and the loops timed back to back in rounds, each ratio the median
of the rounds' ratios) and, separately, its scaling to every core: (a) one case over 10 simulated
seconds; (b) 64 cases with loads over 212-848 N, 1 s each; the compiled loops are plain.c's
(-O2), tuned.c's (-O3 -march=native) and tuned.c's limit build (also -fno-math-errno, which lets
gcc vectorise the square root; its header calls it the limit to aim at). Then (c) the cost against
the number of cases and the simulated time; (d) the cost of each defect location, speed profile
and pulse shape (the finite ball's path, and the pit of notebook 17) against the outer-race constant-speed case, and (d2) of heterogeneous batches (64 and 256 cases,
each with its own slip seed, defect position, load and speed, or all of these as in the data set,
and a preloaded batch) against the uniform batch, per case on one thread, and (d3) the mix with one of its
traits made the same for every case, to show where its time goes; (e) the peak memory against the arrays returned,
also for a seeded and a mixed batch.
Before any time is reported, each workload's mean displacement is checked against the compiled
loop's checksum (1e-6 relative).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numba
import numpy as np

import bearingmodel as bm

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "notebooks"))
from studies import dataset  # noqa: E402  (make dataset's draw: the mix of (d2))

ROOT = Path(__file__).resolve().parents[1]

BENCH_SRC = Path(os.environ.get("BEARINGMODEL_BENCH", ROOT.parent / "shared" / "bench"))
RIG = bm.load_rig("kulkarni2014")
DEFECT = bm.Defect.from_mm_deg(1.0, 0.0)


def cases(n):
    loads = [424.0] if n == 1 else list(212.0 + (848.0 - 212.0) * np.arange(n) / (n - 1))
    return [bm.Case(load=w, defects=(DEFECT,)) for w in loads]


def solve(n, t_end, outputs=("x",)):
    return bm.simulate(RIG, cases(n), t_end=t_end, outputs=outputs)


def timed(fn, repeats):
    out, times = None, []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def compile_c(tmp):
    if shutil.which("gcc") is None or not (BENCH_SRC / "limit.c").exists():
        return {}
    exes = {}
    for name, src, flags in (
        ("plain", "limit", ["-O2"]),
        ("tuned", "tuned", ["-O3", "-march=native"]),
        ("limit", "tuned", ["-O3", "-march=native", "-fno-math-errno"]),
    ):
        exe = Path(tmp) / name
        subprocess.run(["gcc", *flags, "-o", str(exe), str(BENCH_SRC / f"{src}.c"), "-lm"], check=True)
        exes[name] = exe
    return exes


def check(result, checksum, what):
    mean = float(result.x[:, 1:].mean())
    rel = abs(mean / checksum - 1)
    if rel > 1e-6:
        sys.exit(
            f"bench: {what}: mean displacement {mean:.9e} differs from the compiled loop's {checksum:.9e} "
            f"by {rel:.1e} (allowed 1e-6): not timing a different computation"
        )
    return rel


def jit_compile_time(empty=True):
    """Seconds of the first call in a fresh process with an empty numba cache, minus a warm call
    (``empty=False``: with the cache as it is, which times loading it; the smoke test's shortcut)."""
    code = (
        "import time, bearingmodel as bm; r = bm.load_rig(); c = [bm.Case(defects=(bm.Defect.from_mm_deg(1.0, 0.0),))];"
        "t0 = time.perf_counter(); bm.simulate(r, c, t_end=0.01); t1 = time.perf_counter();"
        "bm.simulate(r, c, t_end=0.01); t2 = time.perf_counter(); print(t1 - t0 - (t2 - t1))"
    )
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache) if empty else dict(os.environ)
        out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True).stdout
    return float(out.strip().splitlines()[-1])


def peak_memory(n, t_end, outputs=("x",), batch=None):
    tracemalloc.start()
    res = solve(n, t_end, outputs) if batch is None else bm.simulate(RIG, batch, t_end=t_end, outputs=outputs)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    returned = sum(getattr(res, o).nbytes for o in res.outputs()) + res.t.nbytes
    return peak, returned


def run_c(exe, n, t_end):
    """One run of a compiled loop: its checksum (the mean displacement)."""
    out = subprocess.run([str(exe), str(n), str(t_end)], check=True, capture_output=True, text=True).stdout
    return float(re.search(r"checksum ([-+0-9.eE]+)", out).group(1))


def rounds(fns, rep):
    """``rep`` rounds, each calling every one of ``fns`` ({name: callable}) once, back to back, in an
    order that rotates from round to round. This machine's speed drifts by a third within minutes,
    so a ratio is taken within each round (the calls seconds apart): see :func:`ratio`. Returns
    ({name: [seconds]}, {name: the last call's value})."""
    names = list(fns)
    times, last = {k: [] for k in names}, {}
    for r in range(rep):
        for k in names[r % len(names) :] + names[: r % len(names)]:
            t0 = time.perf_counter()
            last[k] = fns[k]()
            times[k].append(time.perf_counter() - t0)
    return times, last


def ratio(times, a, b):
    """The median over the rounds of a's time over b's."""
    return statistics.median(x / y for x, y in zip(times[a], times[b]))


def per_core(rep, t_single):
    """The per-core part, run in a process of its own with NUMBA_NUM_THREADS=1 (an idle worker
    thread of a multi-threaded process can share the core and slow a one-thread run): prints the
    table and a last line 'per-core (b) <seconds>' for the parent."""
    solve(64, 0.2)  # warm: compiled code from the cache, caches, clocks
    with tempfile.TemporaryDirectory() as tmp:
        exes = compile_c(tmp)
        print(
            f"\nper core: the solver on 1 thread, the compiled loops on 1 core; {rep} rounds, each running all four "
            "back to back: medians of the times, and ratios as the median of the rounds' ratios"
        )
        print(
            f"{'workload':26s} {'python [s]':>11s} {'plain C':>9s} {'tuned C':>9s} {'limit C':>9s} "
            f"{'py/plain':>9s} {'py/tuned':>9s} {'py/limit':>9s}  check"
        )
        tb = None
        for label, n, T in (("(a) 1 case", 1, t_single), ("(b) 64 cases", 64, 1.0)):
            loops = {k: (lambda e=e, n=n, T=T: run_c(e, n, T)) for k, e in exes.items()}
            times, last = rounds({"python": lambda n=n, T=T: solve(n, T), **loops}, rep)
            tb = statistics.median(times["python"])
            line = f"{label + f', {T:g} s simulated':26s} {tb:11.3f}"
            if exes:
                rel = max(check(last["python"], last[k], label) for k in exes)
                line += "".join(f" {statistics.median(times[k]):9.3f}" for k in ("plain", "tuned", "limit"))
                line += "".join(f" {ratio(times, 'python', k):9.2f}" for k in ("plain", "tuned", "limit"))
                line += f"  mean x agrees to {rel:.1e}"
            else:
                line += "   (gcc or shared/bench missing: no compiled comparison)"
            print(line)
        tb_all, _ = timed(lambda: solve(64, 1.0, outputs=bm.model.dynamics.OUTPUTS), max(2, rep // 2))
    print(f"{'(b) with all six outputs':26s} {tb_all:11.3f}")

    print(
        "\n(d) cost of each defect location, speed profile and pulse shape, 64 cases x 1 s on 1 thread, against the outer race "
        f"({rep} rounds: median times, and the median of the rounds' ratios)"
    )
    ramp = bm.LinearRamp(start=bm.rpm_to_rad_s(1200), end=bm.rpm_to_rad_s(2400), duration=1.0)
    loads = 212.0 + (848.0 - 212.0) * np.arange(64) / 63
    variants = {
        "outer race, constant speed": dict(loc="outer", speed=None, same=True),
        "inner race, constant speed": dict(loc="inner", speed=None, same=True),
        "ball, constant speed": dict(loc="ball", speed=None, same=True),
        "outer race, linear ramp": dict(loc="outer", speed=ramp, same=True),
        "outer race, finite ball path": dict(loc="outer", speed=None, same=True, shape="ball_path"),
        "outer race, pit": dict(loc="outer", speed=None, same=True, shape="pit"),
    }
    batches = {
        name: [
            bm.Case(
                load=w,
                defects=(
                    bm.Defect.from_mm_deg(
                        1.0, 0.0 if v["same"] else 5.0 * k, location=v["loc"], shape=v.get("shape", "hermite")
                    ),
                ),
                speed=v["speed"],
                slip=v.get("slip", 0.0),
                seed=k,
            )
            for k, w in enumerate(loads)
        ]
        for name, v in variants.items()
    }
    times, _ = rounds(
        {k: (lambda cs=cs: bm.simulate(RIG, cs, t_end=1.0, outputs=("x",))) for k, cs in batches.items()}, rep
    )
    base = next(iter(batches))
    for name in batches:
        print(f"    {name:28s} {statistics.median(times[name]):7.3f} s   x{ratio(times, name, base):5.2f}")
    heterogeneous(rep, 0.2 if t_single < 10.0 else 1.0)
    print(f"per-core (b) {tb!r}")


#: The heterogeneous batches of (d2), each against the uniform batch (its own load only), and the
#: per-case cost that must hold (None: reported, no target).
HETEROGENEOUS = {
    "uniform (own load)": None,
    "own slip seed": 1.5,
    "own defect position": 1.5,
    "own load and speed": None,
    "the data set's mix": 2.0,
    "own load, preloaded": None,
}

#: The preload of (d2)'s last row [m]: a clearance of -5 um presses every ball, so that no ball can
#: be skipped (notebook 17's mechanism; its cost against the uniform batch with the rig's 20 um).
PRELOAD = -5e-6


def heterogeneous_cases(kind, n):
    """n cases of ``kind`` (HETEROGENEOUS): loads 212-848 N, each its own, in every kind but the
    data set's mix, which is ``make dataset``'s draw for n cases (notebooks/studies/dataset.py's
    ``cases``, design seed 0: location, width, position and speed drawn per case; load, clearance
    and slip from one of notebook 17's kept members; a slip seed each; the pit's pulse), its cases
    only: they run here on the bench's model and step, with x kept, not at the sensor's rate."""
    if kind == "the data set's mix":
        return list(dataset.cases(n))
    rng = np.random.default_rng(n)
    loads = 212.0 + (848.0 - 212.0) * np.arange(n) / max(n - 1, 1)
    out = []
    for k in range(n):
        kw = dict(load=float(loads[k]), defects=(DEFECT,))
        if kind == "own slip seed":
            kw.update(slip=0.01, seed=k)
        elif kind == "own defect position":
            kw["defects"] = (bm.Defect.from_mm_deg(1.0, 360.0 * k / n),)
        elif kind == "own load and speed":
            kw["speed"] = bm.rpm_to_rad_s(float(rng.uniform(1500.0, 2100.0)))
        elif kind == "own load, preloaded":
            kw["clearance"] = PRELOAD
        out.append(bm.Case(**kw))
    return out


#: Stands for the first case's value of a trait in MIX_PARTS.
FIRST = object()

#: (d3): the 64-case mix with one of its traits made the same for every case, each against the
#: uniform batch in the same rounds as (d2)'s 64 cases: what each trait costs on top of the others.
#: The clearance is the rig's (20 um, no case preloaded), so that its row does not become (d2)'s
#: preloaded batch.
MIX_PARTS = {
    "without its defects": {"defects": ()},
    "at one speed": {"speed": FIRST},
    "at the rig's clearance": {"clearance": None},
    "without slip": {"slip": 0.0},
}


def mix_part(kind, n):
    """The data set's mix of n cases (heterogeneous_cases) with the trait MIX_PARTS[kind] made the
    same for every case: the value given (None: the rig's), or FIRST for the first case's."""
    mix = heterogeneous_cases("the data set's mix", n)
    same = {k: (getattr(mix[0], k) if v is FIRST else v) for k, v in MIX_PARTS[kind].items()}
    return [dataclasses.replace(c, **same) for c in mix]


def heterogeneous(rep, t_end):
    """(d2): batches whose cases each carry their own slip seed, defect, load and speed, against the
    uniform batch in the same rounds, per case, on one thread; and (d3), where the mix's time goes
    (MIX_PARTS), from the same rounds as (d2)'s 64 cases, so that the mix is timed once."""
    print(
        f"\n(d2) heterogeneous batches, {t_end:g} s simulated per case on 1 thread, each against the uniform batch "
        f"in the same rounds ({rep} rounds: median times, the median of the rounds' ratios)"
    )
    parts = {}
    for n in (64, 256):
        batches = {kind: heterogeneous_cases(kind, n) for kind in HETEROGENEOUS}
        if n == 64:
            batches.update({kind: mix_part(kind, n) for kind in MIX_PARTS})
        times, _ = rounds(
            {k: (lambda cs=cs: bm.simulate(RIG, cs, t_end=t_end, outputs=("x",))) for k, cs in batches.items()}, rep
        )
        base = next(iter(batches))
        for kind, target in HETEROGENEOUS.items():
            r = ratio(times, kind, base)
            verdict = "" if target is None else f"  (target <= {target:g}: {'ok' if r <= target else 'OVER'})"
            t = statistics.median(times[kind])
            print(f"    {n:3d} cases, {kind:22s} {t:7.3f} s  {t / n * 1e3:6.2f} ms per case  x{r:5.2f}{verdict}")
        if n == 64:
            parts = {kind: (statistics.median(times[kind]), ratio(times, kind, base)) for kind in MIX_PARTS}
    print(
        "\n(d3) where the mix's time goes: (d2)'s 64 cases of the data set's mix with one trait made the same for "
        "every case, from (d2)'s 64-case rounds, each against the uniform batch"
    )
    for kind, (t, r) in parts.items():
        print(f"    {kind:22s} {t:7.3f} s  {t / 64 * 1e3:6.2f} ms per case  x{r:5.2f}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs per timing; the median is reported")
    ap.add_argument("--quick", action="store_true", help="fewer repeats and shorter runs (a smoke test)")
    ap.add_argument("--per-core", action="store_true", help=argparse.SUPPRESS)  # the child process
    args = ap.parse_args(argv)
    rep = 2 if args.quick else args.repeats
    t_single = 2.0 if args.quick else 10.0
    if args.per_core:
        per_core(rep, t_single)
        return

    print(
        f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
        f"numpy {np.__version__}, numba {__import__('numba').__version__}"
    )
    print(f"model: shared/bench (semi-implicit Euler, dt = {bm.PAPER_DT} s, 9 balls, 1 mm Hermite defect at 0 deg)")
    if args.quick:  # compiling from an empty cache takes most of a quick run: the cache as it is instead
        print(f"numba first call (--quick: the cache as it is, not the compile time): {jit_compile_time(False):.2f} s")
    else:
        print(f"numba compile time (first call, empty cache): {jit_compile_time():.2f} s")
    child = [sys.executable, str(Path(__file__).resolve()), "--per-core", "--repeats", str(args.repeats)]
    child += ["--quick"] if args.quick else []
    out = subprocess.run(
        child, env=dict(os.environ, NUMBA_NUM_THREADS="1"), check=True, capture_output=True, text=True
    ).stdout
    *table, last = out.rstrip("\n").split("\n")
    print("\n".join(table))
    tb = float(last.split()[-1])
    cores = numba.config.NUMBA_NUM_THREADS
    solve(64, 0.2)  # warm
    tb_cores, _ = timed(lambda: solve(64, 1.0), rep)
    print(
        f"\nscaling: (b) on {cores} threads {tb_cores:.3f} s, {tb / tb_cores:.2f}x the 1-thread time "
        f"({tb / tb_cores / cores:.0%} of linear)"
    )

    # (c) scaling
    print(
        f"\n(c) cost against the number of cases (1 s simulated each) and against simulated time (1 case), {cores} threads"
    )
    base = None
    for n in (1, 4, 16, 64, 256):
        t, _ = timed(lambda n=n: solve(n, 1.0), rep)  # milliseconds each: all the repeats
        base = base or t
        print(f"    {n:4d} cases: {t:7.3f} s   {t / n * 1e3:7.2f} ms per case   x{t / base:6.1f} of one case")
    base = None
    for T in (0.5, 1.0, 2.0, 4.0, 8.0):
        t, _ = timed(lambda T=T: solve(1, T), rep)
        base = base or t / T
        print(
            f"    {T:4.1f} s simulated: {t:7.3f} s   {t / T * 1e3:7.2f} ms per simulated second (x{t / T / base:.2f})"
        )

    # (e) memory
    print("\n(e) peak memory (tracemalloc) against the arrays returned")
    rows = [(64, ("x",), None), (64, bm.model.dynamics.OUTPUTS, None), (256, ("x",), None)]
    rows += [(64, ("x",), "own slip seed"), (256, ("x",), "the data set's mix")]
    for n, outs, kind in rows:
        peak, returned = peak_memory(n, 1.0, outs, None if kind is None else heterogeneous_cases(kind, n))
        limit = 2 * returned + 150e6
        what = f"{n:3d} cases, outputs {','.join(outs):16s}" + ("" if kind is None else f", {kind}")
        print(
            f"    {what:52s}: peak {peak / 1e6:7.1f} MB, returned {returned / 1e6:7.1f} MB, "
            f"target < 2 x returned + 150 MB = {limit / 1e6:.0f} MB: {'ok' if peak < limit else 'OVER'}"
        )


if __name__ == "__main__":
    main()
