"""The fast kurtogram (Antoni 2007, MSSP 21, 108-124): which frequency band carries the impulses.

Spectral kurtosis of a band is the kurtosis of the band's complex envelope c(t),

    ``SK = <|c|^4> / <|c|^2>^2 - 2``,

0 for stationary Gaussian noise (``|c|^2`` is then exponentially distributed, ``<|c|^4> = 2
<|c|^2>^2``), positive where a band is dominated by repeated transients, such as a bearing's
impacts ringing a resonance. The kurtogram maps SK over a **1/3-binary tree** of bands between 0
and fs/2: level k (k = 0, 1, 2, ...) splits [0, fs/2] into 2^k equal bands, the levels between
(k + log2(3) - 1 = 1.6, 2.6, ...) into 3 x 2^(k-1); the band of largest SK over the tree is the
one to demodulate.

Antoni computes the tree with a recursive bank of quasi-analytic FIR filters, decimating by 2 (or
3) at each split: a device that makes every level cost the same. Here each band of the same tree is
cut out of one FFT of the whole record: its bins, tapered at both edges by a Tukey window (a brick
wall would ring in time and add kurtosis of its own), moved to zero frequency and transformed back
over twice the band's width (the complex envelope, sampled at twice its bandwidth as the
decimated filter outputs are). The bands, their centres and widths are the paper's; the filters
differ in shape, so its levels need not equal those of Antoni's code: they have not been compared
with any implementation (one would have to stay out of the run-time dependencies). Written from the
paper's description with numpy; tests/test_diagnosis.py checks it on signals of known answer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._checks import check_int, check_positive, check_signal

#: The fraction of each band's width tapered at its edges (Tukey window).
TAPER = 0.25


@dataclass(frozen=True)
class Kurtogram:
    """Spectral kurtosis over the 1/3-binary tree of bands (:func:`~bearingmodel.signal.kurtogram.fast_kurtogram`).

    Band j of level ``levels[i]`` covers ``[j, j + 1] x fs / (2 bands[i])``.

    Parameters
    ----------
    fs : float
        The sample rate of the signal [Hz].
    levels : tuple of float
        The levels k, as Antoni labels them: 0, 1, 1.6, 2, 2.6, ...
    bands : tuple of int
        The number of bands of each level.
    sk : tuple of numpy.ndarray
        One array per level: the SK of each of its bands [-] (``sk[i]`` for ``levels[i]``).

    See Also
    --------
    bearingmodel.signal.kurtogram.fast_kurtogram : Makes one.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import fast_kurtogram
    >>> rng = np.random.default_rng(0)
    >>> kg = fast_kurtogram(rng.standard_normal(8192), 12000.0, nlevel=3)
    >>> print(kg.levels, kg.bands)
    (0.0, 1.0, 1.6, 2.0, 2.6, 3.0) (1, 2, 3, 4, 6, 8)
    >>> print(kg.band(2, 1))
    (2000.0, 4000.0)
    """

    fs: float
    levels: tuple
    bands: tuple  # number of bands per level
    sk: tuple  # one array per level

    def band(self, level_index: int, j: int) -> tuple[float, float]:
        """The band [f_lo, f_hi] [Hz] of band ``j`` of level ``levels[level_index]``.

        Parameters
        ----------
        level_index : int
            The index of the level in ``levels``.
        j : int
            The band's index within the level, 0 to ``bands[level_index] - 1``.

        Returns
        -------
        tuple of float
            ``(f_lo, f_hi)`` [Hz].
        """
        w = 0.5 * self.fs / self.bands[level_index]
        return j * w, (j + 1) * w

    def best(self, min_bandwidth: float = 0.0) -> dict:
        """The band of largest SK among those at least ``min_bandwidth`` [Hz] wide.

        Parameters
        ----------
        min_bandwidth : float, optional
            The narrowest band considered [Hz] (default 0: all).

        Returns
        -------
        dict
            ``level`` (its label k), ``center_hz`` and ``bandwidth_hz`` [Hz], ``band_hz`` the band
            edges ``(f_lo, f_hi)`` [Hz] and ``kurtosis`` its SK [-].

        Raises
        ------
        ValueError
            If ``min_bandwidth`` is wider than every band.

        Examples
        --------
        Impulses every 10 ms ringing a 3 kHz resonance, under noise:

        >>> import numpy as np
        >>> from bearingmodel.signal import fast_kurtogram
        >>> fs, rng = 12000.0, np.random.default_rng(0)
        >>> x = 0.5 * rng.standard_normal(12000)
        >>> n = np.arange(60)
        >>> for k in range(0, 11900, 120):
        ...     x[k : k + 60] += np.exp(-0.05 * n) * np.sin(2 * np.pi * 3000 * n / fs)
        >>> best = fast_kurtogram(x, fs, nlevel=4).best()
        >>> print(best["level"], best["band_hz"], f"{best['kurtosis']:.2f}")
        1.6 (2000.0, 4000.0) 0.46
        """
        best = None
        for i, (n, sk) in enumerate(zip(self.bands, self.sk)):
            width = 0.5 * self.fs / n
            if width < min_bandwidth:
                continue
            j = int(np.argmax(sk))
            if best is None or sk[j] > best[2]:
                best = (i, j, float(sk[j]))
        if best is None:
            raise ValueError(
                f"min_bandwidth = {min_bandwidth:g} Hz is wider than every band of the kurtogram "
                f"(allowed <= {0.5 * self.fs:g} Hz)"
            )
        i, j, k = best
        lo, hi = self.band(i, j)
        return {
            "level": self.levels[i],
            "center_hz": 0.5 * (lo + hi),
            "bandwidth_hz": hi - lo,
            "band_hz": (lo, hi),
            "kurtosis": k,
        }


def _levels(nlevel: int):
    """Levels of the 1/3-binary tree up to ``nlevel``: (label, number of bands)."""
    out = [(0.0, 1)]
    for k in range(1, nlevel + 1):
        out.append((float(k), 2**k))
        if k < nlevel:
            out.append((round(k + math.log2(3) - 1, 1), 3 * 2 ** (k - 1)))
    return sorted(out, key=lambda t: t[1])


def band_envelope(X: np.ndarray, n: int, fs: float, lo: float, hi: float) -> np.ndarray:
    """The complex envelope of the band [lo, hi] [Hz] of a real signal of ``n`` samples.

    The band's bins of ``X``, tapered at both edges (a Hann ramp over
    :data:`~bearingmodel.signal.kurtogram.TAPER` of the band's width, half at each edge), moved so
    that the band's centre lies at zero frequency, and transformed back over twice the band's width:
    the complex envelope, sampled at about twice the band's width.

    Parameters
    ----------
    X : numpy.ndarray
        The one-sided FFT of the signal (numpy.fft.rfft).
    n : int
        The number of samples of the signal.
    fs : float
        The sample rate [Hz].
    lo, hi : float
        The band's edges [Hz].

    Returns
    -------
    numpy.ndarray
        The complex envelope, twice as many samples as the band holds bins (units of the signal,
        scaled by the FFT's length).

    Raises
    ------
    ValueError
        If the band holds fewer than 4 bins.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import band_envelope
    >>> x = np.sin(2 * np.pi * 1000 * np.arange(8000) / 8000.0)
    >>> c = band_envelope(np.fft.rfft(x), x.size, 8000.0, 500.0, 1500.0)
    >>> print(c.size, f"{np.abs(c).std() / np.abs(c).mean():.3f}")
    2002 0.000
    """
    df = fs / n
    i0, i1 = int(math.ceil(lo / df)), int(math.floor(hi / df))
    i1 = min(i1, X.size - 1)
    m = i1 - i0 + 1
    if m < 4:
        raise ValueError(f"band [{lo:g}, {hi:g}] Hz holds {m} bins of {df:.3g} Hz: too narrow (allowed >= 4 bins)")
    taper = np.ones(m)
    e = max(1, int(TAPER * m / 2))
    ramp = 0.5 * (1 - np.cos(np.pi * (np.arange(e) + 0.5) / e))
    taper[:e], taper[-e:] = ramp, ramp[::-1]
    spec = np.zeros(2 * m, complex)
    half = m // 2
    band = X[i0 : i1 + 1] * taper
    spec[: m - half] = band[half:]  # the band's centre at zero frequency: its upper part first,
    spec[2 * m - half :] = band[:half]  # its lower part at the negative frequencies
    return np.fft.ifft(spec)


def spectral_kurtosis(c: np.ndarray) -> float:
    """``SK = <|c|^4> / <|c|^2>^2 - 2`` of a complex envelope (0 for complex Gaussian noise).

    Parameters
    ----------
    c : numpy.ndarray
        A complex envelope (:func:`~bearingmodel.signal.kurtogram.band_envelope`).

    Returns
    -------
    float
        The spectral kurtosis [-]; 0 if ``c`` is zero.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import spectral_kurtosis
    >>> rng = np.random.default_rng(0)
    >>> c = rng.standard_normal(100000) + 1j * rng.standard_normal(100000)
    >>> print(f"{spectral_kurtosis(c):.2f}", f"{spectral_kurtosis(np.ones(10, complex)):.2f}")
    0.00 -1.00
    """
    p = np.abs(c) ** 2
    m2 = float(np.mean(p))
    return float(np.mean(p * p) / (m2 * m2) - 2.0) if m2 > 0 else 0.0


def fast_kurtogram(x, fs: float, nlevel: int = 6) -> Kurtogram:
    """The kurtogram of ``x`` (sampled at ``fs`` [Hz]) over the 1/3-binary tree to level ``nlevel``.

    Each band of the tree is cut out of one FFT of the record
    (:func:`~bearingmodel.signal.kurtogram.band_envelope`) and its SK computed
    (:func:`~bearingmodel.signal.kurtogram.spectral_kurtosis`); see the module docstring for how
    this differs from Antoni's filter bank [1]_. The mean is removed first, so a signal and the same
    signal offset or scaled give the same kurtogram.

    Parameters
    ----------
    x : array_like
        The signal, 1-D, finite (units of the signal).
    fs : float
        The sample rate [Hz].
    nlevel : int, optional
        The deepest level (default 6), limited so that the narrowest band keeps at least 64 bins.

    Returns
    -------
    Kurtogram
        The SK of every band of the tree.

    Raises
    ------
    ValueError
        If ``fs`` is not positive, the signal is not 1-D or has NaN or infinite samples, or
        ``nlevel`` is out of range.

    See Also
    --------
    bearingmodel.signal.kurtogram.Kurtogram.best : The band to demodulate.

    References
    ----------
    .. [1] J. Antoni, "Fast computation of the kurtogram for the detection of transient faults",
       Mechanical Systems and Signal Processing 21 (2007) 108-124.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.signal import fast_kurtogram
    >>> rng = np.random.default_rng(0)
    >>> kg = fast_kurtogram(rng.standard_normal(8192), 12000.0, nlevel=3)
    >>> print(f"{max(float(s.max()) for s in kg.sk):.2f}")
    0.09
    """
    fs = check_positive("fs", fs, " Hz")
    x = check_signal("signal", x)
    n = x.size
    top = int(math.floor(math.log2(max(n, 2) / 2 / 64)))
    nlevel = check_int("nlevel", nlevel, lo=1, hi=max(top, 1))
    X = np.fft.rfft(x - x.mean())
    levels, bands, sks = [], [], []
    for label, nb in _levels(nlevel):
        w = 0.5 * fs / nb
        sk = np.array([spectral_kurtosis(band_envelope(X, n, fs, j * w, (j + 1) * w)) for j in range(nb)])
        levels.append(label)
        bands.append(nb)
        sks.append(sk)
    return Kurtogram(fs=fs, levels=tuple(levels), bands=tuple(bands), sk=tuple(sks))
