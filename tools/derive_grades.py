"""Write data/smith_randall_2015_de_grades.csv from the data mirror's transcription of Smith & Randall (2015).

One row per record of the packaged records table (src/bearingmodel/tables/records.csv) that the transcription grades: its drive-end (DE) grades per
benchmark method and overall (best over methods, or Table 6's "not diagnosable by any method"), as
the public sources transcribe them. Where sources disagree, every grade found is kept, joined by "/"
("N" next to "N1" counts as "N1", Table 6 not saying which N). Run: python tools/derive_grades.py
"""

import csv
import os
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEADER = (
    "# Drive-end grades of Smith W.A. & Randall R.B. (2015), Mech. Syst. Signal Process. 64-65:100-131, "
    "doi:10.1016/j.ymssp.2015.04.021, as transcribed by public sources (not read from the paper; see the "
    "mirror's smith_randall_2015_grades.csv for each source). Y = diagnosable, P = partially, N = not; 1/2 = "
    "clarity. Written by tools/derive_grades.py.\n"
)


def grades(values):
    v = set(values)
    if {"N", "N1"} <= v or {"N", "N2"} <= v:
        v.discard("N")
    return "/".join(sorted(v))


def main(mirror):
    src = Path(mirror) / "smith_randall_2015_grades.csv"
    with open(src, encoding="utf-8") as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    with open(ROOT / "src" / "bearingmodel" / "tables" / "records.csv", encoding="utf-8") as fh:
        ours = {r["file"].split("/")[-1].split(".")[0]: r["name"] for r in csv.DictReader(fh)}
    found = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r["channel"] == "DE" and r["record"] in ours:
            found[r["record"]][r["method"]].append(r["grade"])
    out = ROOT / "data" / "smith_randall_2015_de_grades.csv"
    with open(out, "w", newline="", encoding="utf-8") as fh:
        fh.write(HEADER)
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["record", "method_1", "method_2", "method_3", "overall"])
        for rec in sorted(found, key=int):
            g = found[rec]
            w.writerow([ours[rec]] + [grades(g.get(m, [])) for m in ("1", "2", "3", "overall")])
    print(f"wrote {out.relative_to(ROOT)} ({len(found)} records)")


if __name__ == "__main__":
    main(
        sys.argv[1]
        if len(sys.argv) > 1
        else os.environ.get("BEARINGMODEL_DATA_MIRROR", ROOT.parent / "shared" / "data")
    )
