"""`make bench`, part (g): the FFT length of the linear predictor's autocorrelation
(bearingmodel.diagnosis.linear_prediction_residual, lags 0..100), timed on a signal of a CWRU
record's length (cwru_130: 121,991 samples, a prime, so 2n has the prime factor 121,991): padded
to 2n, as before, against the next fast length >= n + p, after checking that both give the same
lags. Medians of ``--repeats``; no data files needed (seeded noise).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np
from scipy import fft

from bearingmodel.diagnosis import LP_ORDER, _autocorrelation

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


if __name__ == "__main__":
    main()
