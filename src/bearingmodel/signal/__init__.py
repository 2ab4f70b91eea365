"""Signal processing: arrays and a sampling rate in, no model types (in the manner of scipy.signal).

:mod:`~bearingmodel.signal.spectra` (amplitude and envelope spectra, lines and sidebands),
:mod:`~bearingmodel.signal.kurtogram` (the fast kurtogram, spectral kurtosis over the 1/3-binary
tree of bands) and :mod:`~bearingmodel.signal.cyclostationary` (the fast spectral coherence and the
improved envelope spectrum).
"""

from .cyclostationary import SpectralCoherence, spectral_coherence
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
    "SpectralCoherence",
    "Spectrum",
    "amplitude_spectrum",
    "envelope",
    "envelope_spectrum",
    "fast_kurtogram",
    "fast_length",
    "find_line",
    "read_line_and_sidebands",
    "sidebands",
    "spectral_coherence",
    "spectral_kurtosis",
]
