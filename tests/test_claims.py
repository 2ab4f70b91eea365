"""The claims table against the sensitivity checks behind it (issue 14): every number it reports is
from a run checked regular or is an ensemble mean with its spread."""

import re
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
TABLES = ROOT / "results" / "tables"
# a notebook that calls any of these runs the model
RUNS_MODEL = re.compile(
    r"\b(simulate|sweep|simulate_records|model_sensor_signals|compare_with_records|fit_rig_sensor)\("
)


def claims():
    path = TABLES / "paper_claims.csv"
    if not path.exists():
        pytest.fail("no results/tables/paper_claims.csv: the results are committed; run make figures")
    return pd.read_csv(path, keep_default_na=False)


def checked_rows(checked_in: str):
    """The rows of every table named in ``checked_in`` ("name.csv[query]; name.csv")."""
    out = []
    for part in checked_in.split("; "):
        m = re.fullmatch(r"([\w.]+\.csv)(?:\[(.*)\])?", part.strip())
        assert m, f"checked_in entry {part!r} is not 'table.csv' or 'table.csv[query]'"
        t = pd.read_csv(TABLES / m.group(1))
        t = t.query(m.group(2)) if m.group(2) else t
        assert len(t), f"{part}: selects no row"
        col = "sensitivity" if "sensitivity" in t else "model_sensitivity"
        mem = "members" if "members" in t else "model_members"
        assert col in t and mem in t, f"{m.group(1)} carries no verdict per case (sensitivity and members columns)"
        assert set(t[col]) <= {"regular", "sensitive"}, f"{part}: verdicts {sorted(set(map(str, t[col])))}"
        out.append(t.rename(columns={col: "verdict", mem: "n"})[["verdict", "n"]])
    return pd.concat(out)


def test_every_simulated_number_is_checked_and_sensitive_ones_are_ensemble_means():
    table = claims()
    assert {"sensitivity", "checked_in"} <= set(table.columns)
    for r in table.itertuples():
        where = f"claim ({r.section}) of {r.notebook}"
        runs_model = bool(RUNS_MODEL.search((ROOT / "notebooks" / f"{r.notebook}.py").read_text()))
        if not r.checked_in:
            assert r.sensitivity.startswith("no simulation"), where
            # a notebook that runs the model may report a number without it only if it says why
            assert not runs_model or r.sensitivity.startswith("no simulation: "), where
            continue
        rows = checked_rows(r.checked_in)
        sensitive = rows[rows.verdict == "sensitive"]
        if len(sensitive):
            assert (sensitive.n > 1).all(), f"{where}: a sensitive run reported as one run ({r.checked_in})"
            assert r.sensitivity.startswith("ensemble"), where
            assert "±" in r.this_model, f"{where}: numbers from sensitive runs without their spread"
        else:
            assert r.sensitivity.startswith(f"regular: {len(rows)} value"), where


def test_the_size_claims_largest_defect_is_the_sensitive_case_the_check_finds(rig):
    """The claims table's 1.5 mm number must be an ensemble mean because the case is sensitive:
    checked again here, independently of the notebooks (twins a hair apart grow apart a
    thousandfold and more within 2 s), beside the regular 1 mm case."""
    import bearingmodel as bm
    from bearingmodel.analysis import chaos as sv

    cases = [bm.Case(defects=(bm.Defect.from_mm_deg(w, 0.0),)) for w in (1.0, 1.5)]
    verdicts = list(sv.check(rig, cases, t_end=2.0, t_settle=1.0).verdict)
    assert verdicts == ["regular", "sensitive"]
    size = claims().set_index("notebook").loc["07_defect_size"]
    assert size.sensitivity.startswith("ensemble") and "±" in size.this_model
