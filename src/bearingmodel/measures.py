"""The amplitude measures the parametric studies report (notebooks 05-08).

The paper plots an "amplitude" against defect position, load, size and number of defects
(Figs. 11, 13-15) without defining it. The studies report two measures of the rotor displacement x
after the start-up transient, side by side:

* ``x_rms``: the RMS of x about its mean, the overall vibration level [m];
* ``line_k``: the amplitude of the spectral line at k x BPFO (flat-top window, so a line reads its
  amplitude; largest bin within +-3 Hz) [m].

and the same two for the acceleration where it is kept (``ax_rms``, ``ax_line_k``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .dynamics import Result
from .spectra import amplitude_spectrum
from ._checks import check_int, check_positive

#: Half-width of the band in which a line at k x BPFO is looked for [Hz] (the spectra have 1 Hz bins).
LINE_TOLERANCE = 3.0


def amplitude_measures(result: Result, bpfo: float, n_harmonics: int = 3) -> pd.DataFrame:
    """One row per case of ``result``: label, x_rms and line_1..n of x (and of ax if present), SI."""
    f = check_positive("bpfo", bpfo, " Hz")
    n = check_int("n_harmonics", n_harmonics, lo=1, hi=20)
    table = {"label": [c.label for c in result.cases]}
    for name in ("x", "ax"):
        sig = getattr(result, name)
        if sig is None:
            continue
        prefix = "" if name == "x" else "ax_"
        spec = amplitude_spectrum(sig, result.sample_rate, window="flattop")
        lines = spec.harmonics(f, n=n, tolerance=LINE_TOLERANCE)
        table[f"{prefix or 'x_'}rms"] = np.std(sig, axis=-1)
        for k in range(n):
            table[f"{prefix}line_{k + 1}"] = lines[:, k]
    return pd.DataFrame(table)
