"""Fit each rig's transfer path to its sensor and write it into the packaged rigs table (src/bearingmodel/tables/rigs.csv) (notebook 13 shows it).

    python tools/fit_transfer_path.py        (needs the measured records: BEARINGMODEL_DATA_MIRROR)

For every rig of studies.comparison.SENSOR_FITS: the model runs the fit record's case, the
housing mode is fitted to the measured over the modelled spectrum, the noise density is read from
the rig's fault-free record (studies.comparison.fit_rig_sensor). The four numbers go into the
rig's sensor_* columns, six significant digits, with a note of where they came from.
"""

import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "notebooks"))  # the studies package

from bearingmodel import load_rig  # noqa: E402
from bearingmodel.model.bearing import SENSOR_COLUMNS  # noqa: E402
from studies.comparison import SENSOR_FITS, fit_rig_sensor  # noqa: E402
from studies.paths import TABLES  # noqa: E402


def main() -> int:
    path = TABLES / "rigs.csv"
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    columns = list(rows[0]) + [c for c in SENSOR_COLUMNS + ("sensor_kind", "sensor_fit") if c not in rows[0]]
    for row in rows:
        fit = SENSOR_FITS.get(row["name"])
        if fit is None:
            continue
        rig = load_rig(row["name"]).with_(sensor=None)
        sensor, _, _ = fit_rig_sensor(
            rig, fit["record"], fit["noise_record"], fit["band"], kind=fit["kind"], width=fit.get("width")
        )
        values = (sensor.frequency, sensor.damping, sensor.gain, sensor.noise_density)
        row.update({c: f"{v:.6g}" for c, v in zip(SENSOR_COLUMNS, values)})
        row["sensor_kind"] = sensor.kind
        row["sensor_fit"] = (
            f"tools/fit_transfer_path.py: {sensor.kind} mode fitted on {fit['record']} over "
            f"{fit['band'][0]:g}-{fit['band'][1]:g} Hz, noise from {fit['noise_record']}"
        )
        print(row["name"], {c: row[c] for c in SENSOR_COLUMNS})
    tmp = path.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        writer.writerows({c: row.get(c, "") for c in columns} for row in rows)
    tmp.replace(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
