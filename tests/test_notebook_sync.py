"""Each executed notebook in results/notebooks is the current jupytext source, executed.

nbval then re-runs the executed copies and compares their NBVAL_CHECK_OUTPUT cells; together they
make sure the committed reading copies belong to the committed code.
"""

import re
from pathlib import Path

import jupytext
import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.py"))


def code_cells(nb):
    return [c.source.strip() for c in nb.cells if c.cell_type == "code"]


def test_there_are_notebooks():
    assert SOURCES, "no notebooks/NN_*.py sources found"


@pytest.mark.parametrize("source", SOURCES, ids=[s.stem for s in SOURCES])
def test_executed_copy_matches_source(source):
    executed = ROOT / "results" / "notebooks" / f"{source.stem}.ipynb"
    assert executed.exists(), f"{executed.relative_to(ROOT)} is missing: run `make figures`"
    src = jupytext.read(source)
    run = nbformat.read(executed, as_version=4)
    assert code_cells(run) == code_cells(src), f"{executed.name} is stale: run `make figures`"
    assert [c.source.strip() for c in run.cells if c.cell_type == "markdown"] == [
        c.source.strip() for c in src.cells if c.cell_type == "markdown"
    ]
    for cell in run.cells:
        if cell.cell_type == "code":
            assert cell.get("execution_count") is not None, f"{executed.name}: a cell was not executed"
            errors = [o for o in cell.get("outputs", []) if o.get("output_type") == "error"]
            assert not errors, f"{executed.name}: a cell raised {errors[0].get('ename')}"


@pytest.mark.parametrize("source", SOURCES, ids=[s.stem for s in SOURCES])
def test_executed_copy_holds_no_machine_specific_paths(source):
    """An absolute path in an output would differ on every machine (and break byte-identical rebuilds)."""
    executed = ROOT / "results" / "notebooks" / f"{source.stem}.ipynb"
    text = executed.read_text(encoding="utf-8")
    hits = re.findall(r"(?:/[\w.-]+)+/(?:results|notebooks|src)/[\w./-]+", text)
    assert not hits, f"{executed.name} shows absolute paths: {hits[:3]}"


def test_readme_claims_table_matches_the_csv():
    """The README's copy of results/tables/paper_claims.csv says the same verdicts."""
    import csv

    claims = ROOT / "results" / "tables" / "paper_claims.csv"
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split("<!-- paper_claims-start -->")[1].split("<!-- paper_claims-end -->")[0]
    rows = [r for r in block.strip().splitlines()[2:]]
    with open(claims, newline="", encoding="utf-8") as fh:
        table = list(csv.DictReader(fh))
    assert len(rows) == len(table), "README claims table and paper_claims.csv differ in length"
    for row, ref in zip(rows, table):
        assert ref["paper_says"] in row and f"**{ref['verdict']}**" in row and ref["this_model"] in row, ref[
            "paper_says"
        ]


@pytest.mark.parametrize("name", ["paper_claims", "x13_summary", "x14_agreement"])
def test_readme_tables_are_the_notebooks_tables(name):
    """Every table the README quotes is the notebook's own, spliced in by make readme."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    block = readme.split(f"<!-- {name}-start -->\n")[1].split(f"<!-- {name}-end -->")[0]
    assert block == (ROOT / "results" / "tables" / f"{name}.md").read_text(encoding="utf-8"), (
        f"README.md's {name} table is stale: run make readme"
    )
