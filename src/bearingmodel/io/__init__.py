"""Input: the tables shipped with the package and the measured vibration records.

:mod:`~bearingmodel.io.tables` finds the packaged bearing, rig and record tables (read with
``importlib.resources``, so an installed package needs no clone); :mod:`~bearingmodel.io.records` fetches,
verifies and loads the measured records (CWRU, MFPT) named in the records table.
"""

from .records import DataError, Record, cache_dir, fetch, load_record, registry
from .tables import display_path, table_path

__all__ = ["DataError", "Record", "cache_dir", "display_path", "fetch", "load_record", "registry", "table_path"]
