"""Signal processing: arrays and a sampling rate in, no model types (in the manner of scipy.signal).

:mod:`~bearingmodel.signal.spectra` (amplitude and envelope spectra, lines and sidebands) and
:mod:`~bearingmodel.signal.kurtogram` (the fast kurtogram, spectral kurtosis over the 1/3-binary
tree of bands).
"""

from .kurtogram import Kurtogram, fast_kurtogram, spectral_kurtosis
from .spectra import (
    Line,
    Spectrum,
    amplitude_spectrum,
    envelope,
    envelope_spectrum,
    fast_length,
    find_line,
    read_line_and_sidebands,
    sidebands,
)

__all__ = [
    "Kurtogram",
    "Line",
    "Spectrum",
    "amplitude_spectrum",
    "envelope",
    "envelope_spectrum",
    "fast_kurtogram",
    "fast_length",
    "find_line",
    "read_line_and_sidebands",
    "sidebands",
    "spectral_kurtosis",
]
