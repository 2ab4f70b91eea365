"""The repository's folders, anchored at its root, so nothing depends on the working directory."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: Small committed inputs of the studies (the benchmark's published grades); cache/ is ignored.
DATA = ROOT / "data"
#: Committed figures, tables and executed notebooks (``make figures``).
RESULTS = ROOT / "results"
#: The tables the installed package ships (bearings, rigs, records), as this clone holds them.
TABLES = ROOT / "src" / "bearingmodel" / "tables"
