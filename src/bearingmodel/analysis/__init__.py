"""Analysis of many runs: sweeps at scale, per-case features, amplitudes, and chaos checks.

:mod:`~bearingmodel.analysis.sweeps` (grids of cases on executors and Dask, streamed to a Zarr and
Parquet store, resumable), :mod:`~bearingmodel.analysis.features` (the per-case features and labels
of a sweep), :mod:`~bearingmodel.analysis.measures` (the studies' line amplitudes) and
:mod:`~bearingmodel.analysis.chaos` (twin runs and Lyapunov exponents: is a run regular or chaotic,
and is a number read from it reproducible).
"""
