"""The fast kurtogram (Antoni 2007, MSSP 21, 108-124): which frequency band carries the impulses.

Spectral kurtosis of a band is the kurtosis of the band's complex envelope c(t),

    ``SK = <|c|^4> / <|c|^2>^2 - 2``,

0 for stationary Gaussian noise (``|c|^2`` is then exponentially distributed, ``<|c|^4> = 2
<|c|^2>^2``), positive where a band is dominated by repeated transients, such as a bearing's
impacts ringing a resonance. The kurtogram maps SK over a **1/3-binary tree** of bands between 0
and fs/2: level k (k = 0, 1, 2, ...) splits [0, fs/2] into 2^k equal bands, the levels between
(k + log2(3) - 1 = 1.6, 2.6, ...) into 3 x 2^(k-1); the band of largest SK over the tree is the
one to demodulate. Level 0 is the signal itself, which is real: its kurtosis less 3, as in
Antoni's own code.

The tree is computed as Antoni computes it: a recursive bank of quasi-analytic FIR filters. At each
node, a low-pass prototype of order 16 and cut-off 0.4 of the Nyquist frequency, shifted to the
node's lower and upper halves, splits the node in two (each decimated by 2), and one of order 24
and cut-off 2/3 of that, shifted to its thirds, splits it in three (each decimated by 3); an upper
child is moved back to the positive frequencies (a factor (-1)^n), so that each child can be split
in turn. Each filter output keeps only the samples whose filter window lies inside its input: a
filter started on the first sample or run past the last would see the record's ends as steps, and
in a band the anti-aliasing filter leaves nearly empty such a step is all there is (the artefact of
cutting bands out of one FFT of the record, which treats its last and first samples as neighbours).
Written from the paper's description with numpy and scipy.signal; tests/test_diagnosis.py checks it
on signals of known answer, on a record whose ends do not meet, and against openConMo's port of
Antoni's code on every CWRU 12 kHz drive-end record.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.signal import firwin

from .._checks import check_int, check_positive, check_signal

#: The order of the binary split's low-pass prototype (Antoni 2007, Section 3.2: 16).
ORDER = 16
#: Its cut-off, as a fraction of the Nyquist frequency of the node (Antoni's 0.4).
CUTOFF = 0.4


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
        Impulses every 10 ms ringing a 3.3 kHz resonance, under noise:

        >>> import numpy as np
        >>> from bearingmodel.signal import fast_kurtogram
        >>> fs, rng = 12000.0, np.random.default_rng(0)
        >>> x = 0.5 * rng.standard_normal(12000)
        >>> n = np.arange(60)
        >>> for k in range(0, 11900, 120):
        ...     x[k : k + 60] += np.exp(-0.05 * n) * np.sin(2 * np.pi * 3300 * n / fs)
        >>> best = fast_kurtogram(x, fs, nlevel=4).best()
        >>> print(best["level"], best["band_hz"], f"{best['kurtosis']:.2f}")
        3.0 (3000.0, 3750.0) 0.55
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
    """Levels of the 1/3-binary tree up to ``nlevel``: (label, number of bands), by number of bands."""
    out = [(0.0, 1)]
    for k in range(1, nlevel + 1):
        out.append((float(k), 2**k))
        if k < nlevel:
            out.append((round(k + math.log2(3) - 1, 1), 3 * 2 ** (k - 1)))
    return sorted(out, key=lambda t: t[1])


@functools.cache
def _filters() -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """The binary pair (lower, upper half) and the ternary triple (thirds) of quasi-analytic filters."""
    n = np.arange(ORDER + 1)
    lowpass = firwin(ORDER + 1, CUTOFF)
    binary = tuple(lowpass * np.exp(2j * np.pi * c * n / 8) for c in (1, 3))  # centred on 1/8, 3/8
    m = np.arange(3 * ORDER // 2 + 1)
    lowpass3 = firwin(m.size, 2 * CUTOFF / 3)
    ternary = tuple(lowpass3 * np.exp(2j * np.pi * c * m / 12) for c in (1, 3, 5))  # on 1/12, 3/12, 5/12
    return binary, ternary


def _split(s: np.ndarray, filters: tuple[np.ndarray, ...]) -> list[np.ndarray]:
    """The children of node ``s``: each filter's output decimated by the number of filters, only the
    samples whose window lies inside ``s``, odd children moved back to the positive frequencies."""
    q = len(filters)
    out = []
    for k, h in enumerate(filters):
        # y[m] = sum_j h[j] s[q m - j], the convolution at q m, for q m from h.size - 1 to s.size - 1
        # (the filter's window inside s): rows of a strided view of s times the reversed filter, one
        # matrix-vector product (as fast as scipy.signal.upfirdn's loop for real input, 3-4 times
        # faster for the complex nodes; the same sums, tests/test_diagnosis.py)
        m0 = -(-(h.size - 1) // q)
        windows = np.lib.stride_tricks.sliding_window_view(s, h.size)[q * m0 - (h.size - 1) :: q]
        y = windows[: (s.size - 1) // q - m0 + 1] @ h[::-1]
        if k % 2:
            y = y * np.where(np.arange(y.size) % 2, -1.0, 1.0)
        out.append(y)
    return out


def _real_kurtosis(x: np.ndarray) -> float:
    """``<x^4> / <x^2>^2 - 3`` of a real signal of zero mean (0 for Gaussian noise)."""
    p = x * x
    m2 = float(np.mean(p))
    return float(np.mean(p * p) / (m2 * m2) - 3.0) if m2 > 0 else 0.0


def spectral_kurtosis(c: np.ndarray) -> float:
    """``SK = <|c|^4> / <|c|^2>^2 - 2`` of a complex envelope (0 for complex Gaussian noise).

    The mean of ``c`` is removed first (as in Antoni's code).

    Parameters
    ----------
    c : numpy.ndarray
        A complex envelope (one band of the kurtogram's filter bank).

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
    >>> tone = np.exp(2j * np.pi * 0.1 * np.arange(1000))  # a constant envelope: SK = -1
    >>> print(f"{spectral_kurtosis(c):.2f}", f"{spectral_kurtosis(tone):.2f}")
    0.00 -1.00
    """
    c = np.asarray(c)
    c = c - c.mean()
    p = c.real**2 + c.imag**2
    m2 = float(np.mean(p))
    return float(np.mean(p * p) / (m2 * m2) - 2.0) if m2 > 0 else 0.0


def fast_kurtogram(x, fs: float, nlevel: int = 6) -> Kurtogram:
    """The kurtogram of ``x`` (sampled at ``fs`` [Hz]) over the 1/3-binary tree to level ``nlevel``.

    The bands are split by Antoni's filter bank [1]_ (see the module docstring), each band's SK
    computed by :func:`~bearingmodel.signal.kurtogram.spectral_kurtosis`; level 0 is the kurtosis of
    the signal itself, less 3. The mean is removed first, so a signal and the same signal offset or
    scaled give the same kurtogram.

    Parameters
    ----------
    x : array_like
        The signal, 1-D, finite (units of the signal).
    fs : float
        The sample rate [Hz].
    nlevel : int, optional
        The deepest level (default 6), at most log2(n) - 7 for n samples (as in Antoni's code: the
        deepest band keeps at least 128 samples).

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
    >>> print(f"{max(float(s.max()) for s in kg.sk):.2f}")  # Gaussian noise: SK near 0 in every band
    0.24
    """
    fs = check_positive("fs", fs, " Hz")
    x = check_signal("signal", x)
    n = x.size
    top = int(math.floor(math.log2(max(n, 2)) - 7))
    nlevel = check_int("nlevel", nlevel, lo=1, hi=max(top, 1))
    x = x - x.mean()
    binary, ternary = _filters()
    sk = {0.0: np.array([_real_kurtosis(x)])}
    nodes = [x]  # the bands of binary level `depth`, in frequency order
    for depth in range(nlevel):
        if depth + 1 < nlevel:  # the thirds of this depth's bands: level depth + log2(3)
            sk[round(depth + math.log2(3), 1)] = np.array(
                [spectral_kurtosis(c) for s in nodes for c in _split(s, ternary)]
            )
        nodes = [c for s in nodes for c in _split(s, binary)]
        sk[float(depth + 1)] = np.array([spectral_kurtosis(c) for c in nodes])
    tree = _levels(nlevel)
    return Kurtogram(
        fs=fs,
        levels=tuple(label for label, _ in tree),
        bands=tuple(n for _, n in tree),
        sk=tuple(sk[label] for label, _ in tree),
    )
