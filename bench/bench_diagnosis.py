"""`make bench`, parts (g) and (h) of the diagnosis, on a signal of a CWRU record's length (cwru_130:
121,991 samples, a prime, so 2n has the prime factor 121,991). (g): the FFT length of the linear
predictor's autocorrelation (bearingmodel.diagnosis.linear_prediction_residual, lags 0..100), padded
to 2n, as before, against the next fast length >= n + p, after checking that both give the same
lags. (h): the pre-whitenings beside openConMo's (notebook 14, section 4b): cepstrum prewhitening,
ours against openConMo's, and method 3's linear-prediction residual against openConMo's DRS with its
defaults. Medians of ``--repeats``; no data files needed (seeded noise).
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


if __name__ == "__main__":
    main()
