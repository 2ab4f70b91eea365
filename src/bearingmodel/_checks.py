"""Input checks shared by the model: every refusal names the parameter, its value and the range."""

from __future__ import annotations

import math
from numbers import Real

import numpy as np


def _is_real(value) -> bool:
    return isinstance(value, (Real, np.floating, np.integer)) and not isinstance(value, (bool, np.bool_))


def check_real(
    name: str,
    value,
    *,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
    hi_open: bool = False,
    unit: str = "",
) -> float:
    """Return ``value`` as a float if it is a finite real number within [lo, hi] (or open ends).

    Raises ``ValueError`` naming the parameter, the value and the allowed range otherwise.
    """
    rng = _range_text(lo, hi, lo_open, hi_open, unit)
    if not _is_real(value):
        raise ValueError(f"{name} must be a real number {rng}; got {value!r} of type {type(value).__name__}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite {rng}; got {v!r}")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        raise ValueError(f"{name} = {v!r}{unit} is out of range: allowed {rng}")
    if hi is not None and (v > hi or (hi_open and v == hi)):
        raise ValueError(f"{name} = {v!r}{unit} is out of range: allowed {rng}")
    return v


def check_positive(name: str, value, unit: str = "") -> float:
    return check_real(name, value, lo=0.0, lo_open=True, unit=unit)


def check_int(name: str, value, *, lo: int | None = None, hi: int | None = None) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        if _is_real(value) and float(value).is_integer():
            value = int(value)
        else:
            raise ValueError(
                f"{name} must be an integer {_range_text(lo, hi, False, False, '')}; "
                f"got {value!r} of type {type(value).__name__}"
            )
    v = int(value)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        raise ValueError(f"{name} = {v} is out of range: allowed {_range_text(lo, hi, False, False, '')}")
    return v


def check_signal(name: str, x) -> np.ndarray:
    """``x`` as a 1-D float array of finite samples, or an error naming the bad samples."""
    raw = np.asarray(x)
    if np.iscomplexobj(raw):
        raise ValueError(f"{name} must be real; got a complex array of dtype {raw.dtype} (allowed: real samples)")
    x = raw.astype(float, copy=False)
    if x.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional; got shape {x.shape}")
    if x.size == 0:
        raise ValueError(f"{name} is empty (allowed: at least one sample)")
    bad = ~np.isfinite(x)
    if bad.any():
        raise ValueError(f"{name} has {int(bad.sum())} NaN or infinite samples (first at index {int(np.argmax(bad))})")
    return x


def check_choice(name: str, value, choices) -> str:
    if value not in choices:
        try:
            allowed = sorted(choices)
        except TypeError:  # choices of mixed types (such as None among names): in their given order
            allowed = list(choices)
        raise ValueError(f"{name} = {value!r} is not one of the allowed values {allowed}")
    return value


def _range_text(lo, hi, lo_open, hi_open, unit) -> str:
    if lo is None and hi is None:
        return "(any finite value)"
    if hi is None:
        return f"{'>' if lo_open else '>='} {lo:g}{unit}"
    if lo is None:
        return f"{'<' if hi_open else '<='} {hi:g}{unit}"
    return f"in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}{unit}"
