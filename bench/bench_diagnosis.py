"""`make bench`, parts (g) and (h) of the diagnosis, on a signal of a CWRU record's length (cwru_130:
121,991 samples, a prime, so 2n has the prime factor 121,991). (g): the FFT length of the linear
predictor's autocorrelation (bearingmodel.diagnosis.linear_prediction_residual, lags 0..100), padded
to 2n, as before, against the next fast length >= n + p, after checking that both give the same
lags. (h): the pre-whitenings beside openConMo's (notebook 14, section 4b): cepstrum prewhitening,
ours against openConMo's, and method 3's linear-prediction residual against openConMo's DRS with its
defaults. (j): one diagnose() call per method (1-4) on 10 s at 12 kHz, a synthetic outer-race fault
(jittered impacts ringing 3 kHz) in noise, against the issue's targets (100 ms for methods 1-3, 1 s for method 4), with openConMo's
benchmark method (DRS, its kurtogram, squared envelope) timed in the same rounds. Medians of
``--repeats``; no data files needed (seeded noise).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from scipy import fft

from bearingmodel.diagnosis import LP_ORDER, _autocorrelation, cepstral_prewhitening, linear_prediction_residual

N = 121991  # cwru_130's length


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5, help="runs per timing; the median is reported")
    ap.add_argument("--quick", action="store_true", help="two repeats (a smoke test)")
    args = ap.parse_args(argv)
    rep = 2 if args.quick else args.repeats
    x = np.random.default_rng(0).standard_normal(N)
    x -= x.mean()
    p, m = LP_ORDER, fft.next_fast_len(N + LP_ORDER, real=True)
    t_2n, r_2n = median_time(lambda: _autocorrelation(x, p, 2 * N), rep)
    t_fast, r_fast = median_time(lambda: _autocorrelation(x, p, m), rep)
    agree = float(np.max(np.abs(r_fast - r_2n)) / r_2n[0])
    if agree > 1e-12:  # the same lags but for rounding: no lag <= p wraps round either length
        sys.exit(f"bench: the two autocorrelations differ by {agree:.1e} of r_0 (allowed 1e-12)")
    print(f"\n(g) the linear predictor's autocorrelation on {N} samples (a CWRU record's length), medians of {rep}")
    print(
        f"    padded to 2n = {2 * N}: {t_2n * 1e3:7.1f} ms; to the next fast length >= n + p, {m}: "
        f"{t_fast * 1e3:7.1f} ms; {t_2n / t_fast:.0f}x (lags agree to {agree:.0e} of r_0)"
    )
    import contextlib
    import io

    from openconmo.benchmark_methods import DRS, cepstrum_prewhitening

    def drs():
        with contextlib.redirect_stderr(io.StringIO()):  # its progress bar
            return DRS(x.copy(), 16384, 500)

    t_cpw, _ = median_time(lambda: cepstral_prewhitening(x), rep)
    t_cpw_oc, _ = median_time(lambda: cepstrum_prewhitening(x.copy(), 12000.0), rep)
    t_lp, _ = median_time(lambda: linear_prediction_residual(x), rep)
    t_drs, _ = median_time(drs, max(1, rep // 2))
    print(f"\n(h) the pre-whitenings beside openConMo's on {N} samples, medians of {rep} ({max(1, rep // 2)} for DRS)")
    print(
        f"    cepstrum prewhitening: ours {t_cpw * 1e3:7.1f} ms, openConMo's {t_cpw_oc * 1e3:7.1f} ms "
        f"(openConMo / ours {t_cpw_oc / t_cpw:.2f})"
    )
    print(
        f"    method 3's whitening: our linear-prediction residual {t_lp * 1e3:7.1f} ms, openConMo's DRS "
        f"(N 16384, Delta 500) {t_drs * 1e3:7.1f} ms (DRS / ours {t_drs / t_lp:.1f})"
    )

    diagnose_timings(rep)


def diagnose_timings(rep):
    """Part (j): the rounds alternate the methods, so that the machine's noise falls on all alike."""
    import contextlib
    import io
    import math

    from openconmo.benchmark_methods import benchmark_method

    from bearingmodel import defect_frequencies, load_bearing
    from bearingmodel.diagnosis import METHODS, diagnose

    fs, f_s = 12000.0, 29.95
    bearing = load_bearing("SKF6205")
    bpfo = defect_frequencies(bearing, 2 * math.pi * f_s).bpfo
    rng = np.random.default_rng(1)
    x = rng.standard_normal(120000)
    n = np.arange(60)
    ring = np.exp(-0.05 * n) * np.sin(2 * np.pi * 3000.0 * n / fs)
    # impacts 1/BPFO apart, each interval 1 % jittered (slip): a train that is random, as a bearing's
    # is, not a comb of lines that prewhitening would flatten with the rest
    hits = np.cumsum((1.0 + 0.01 * rng.standard_normal(int(9.9 * bpfo))) / bpfo)
    for k in (hits[hits < 9.99] * fs).astype(int):
        x[k : k + 60] += 3.0 * ring
    runs = {m: (lambda m=m: diagnose(x, fs, bearing, 2 * math.pi * f_s, method=m)) for m in METHODS}

    def openconmo():
        with contextlib.redirect_stderr(io.StringIO()), contextlib.redirect_stdout(io.StringIO()):
            return benchmark_method(x.copy(), fs)

    runs["openConMo"] = openconmo
    times = {k: [] for k in runs}
    found = {}
    for _ in range(max(3, rep)):
        for k, fn in runs.items():
            t0 = time.perf_counter()
            out = fn()
            times[k].append(time.perf_counter() - t0)
            found[k] = getattr(out, "found", None)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(
        f"\n(j) one diagnose() call on 10 s at 12 kHz (a synthetic outer-race fault), one core, medians of {len(times[1])} alternating rounds"
    )
    for m in METHODS:
        target = 1.0 if m == 4 else 0.1
        verdict = "ok" if med[m] <= target else "OVER"
        print(
            f"    method {m} ({METHODS[m]}): {med[m] * 1e3:7.1f} ms, found {found[m]} (target <= {target * 1e3:.0f} ms: {verdict})"
        )
    print(
        f"    openConMo's benchmark_method (DRS N 16384, Delta 500; its kurtogram, squared envelope; no grading): "
        f"{med['openConMo'] * 1e3:7.1f} ms = {med['openConMo'] / med[3]:.1f} x our method 3, {med['openConMo'] / med[4]:.1f} x method 4"
    )


if __name__ == "__main__":
    main()
