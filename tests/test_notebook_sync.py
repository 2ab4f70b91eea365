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
def test_every_cell_that_prints_is_compared_by_nbval(source):
    """nbval runs --nbval-lax: it compares only the cells marked NBVAL_CHECK_OUTPUT. With every
    printing cell marked, make test compares every printed number of every notebook, and its results
    check (tools/results_current.py) every figure and table: the whole of results/ but the figures'
    inline copies in the executed notebooks."""

    def shows_text(o):  # printed, a cell's value, or a display that is not a figure (an image and its repr)
        kind = o.get("output_type")
        return kind in ("stream", "execute_result") or (
            kind == "display_data" and not any(m.startswith("image/") for m in o.get("data", {}))
        )

    def marked(cell):  # nbval reads its markers from any line of the cell
        return "# NBVAL_CHECK_OUTPUT" in (line.strip() for line in cell.source.splitlines())

    run = nbformat.read(ROOT / "results" / "notebooks" / f"{source.stem}.ipynb", as_version=4)
    printed = [  # in the committed copy: the cells that printed
        c.source.splitlines()[0]
        for c in run.cells
        if c.cell_type == "code" and any(shows_text(o) for o in c.get("outputs", [])) and not marked(c)
    ]
    assert not printed, f"{source.name}: cells that print but are not marked # NBVAL_CHECK_OUTPUT: {printed}"
    calls = [  # in the source: the cells that call print or display (a cell may print only in new code)
        c.source.splitlines()[0]
        for c in jupytext.read(source).cells
        if c.cell_type == "code" and re.search(r"\b(print|display)\(", c.source) and not marked(c)
    ]
    assert not calls, f"{source.name}: cells that print but are not marked # NBVAL_CHECK_OUTPUT: {calls}"


@pytest.mark.parametrize("source", SOURCES, ids=[s.stem for s in SOURCES])
def test_executed_copy_holds_no_machine_specific_paths(source):
    """An absolute path in an output would differ on every machine (and break byte-identical rebuilds)."""
    executed = ROOT / "results" / "notebooks" / f"{source.stem}.ipynb"
    text = executed.read_text(encoding="utf-8")
    hits = re.findall(r"(?:/[\w.-]+)+/(?:results|notebooks|src)/[\w./-]+", text)
    assert not hits, f"{executed.name} shows absolute paths: {hits[:3]}"


def _splice():
    """tools/splice_readme.py, the script of make readme, as a module."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("splice_readme", ROOT / "tools" / "splice_readme.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _blocks(name):
    """{file: the text between its markers of ``name``} over README.md and docs/*.md."""
    a, b = f"<!-- {name}-start -->\n", f"<!-- {name}-end -->"
    out = {}
    for path in _splice().targets(ROOT):
        text = path.read_text(encoding="utf-8")
        if a in text:
            out[path.relative_to(ROOT).as_posix()] = text.split(a)[1].split(b)[0]
    return out


def test_the_claims_table_matches_the_csv():
    """The copy of results/tables/paper_claims.csv in the docs says the same verdicts, row by row."""
    import csv

    claims = ROOT / "results" / "tables" / "paper_claims.csv"
    with open(claims, newline="", encoding="utf-8") as fh:
        table = list(csv.DictReader(fh))
    copies = _blocks("paper_claims")
    assert copies, "no file of README.md, docs/*.md carries the claims table"
    for where, block in copies.items():
        rows = block.strip().splitlines()[2:]
        assert len(rows) == len(table), f"{where}'s claims table and paper_claims.csv differ in length"
        for row, ref in zip(rows, table):
            assert ref["paper_says"] in row and f"**{ref['verdict']}**" in row and ref["this_model"] in row, (
                where,
                ref["paper_says"],
            )


def test_the_readme_tally_is_the_count_of_the_csvs_verdicts():
    """The README's headline tally counts the verdict column of paper_claims.csv (spliced by make readme)."""
    import csv
    from collections import Counter

    with open(ROOT / "results" / "tables" / "paper_claims.csv", newline="", encoding="utf-8") as fh:
        n = Counter(row["verdict"] for row in csv.DictReader(fh))
    blocks = _blocks("claims_tally")
    assert "README.md" in blocks, "README.md has no claims_tally markers"
    for where, block in blocks.items():
        head, _, counts = block.strip().splitlines()
        cells = dict(
            zip([c.strip() for c in head.strip("|").split("|")], [c.strip() for c in counts.strip("|").split("|")])
        )
        said = {v: int(cells[label]) for v, label in _splice().VERDICTS.items()}
        assert said == {v: n[v] for v in said}, (where, said, dict(n))
        assert int(cells["claims checked"]) == sum(n.values()) == sum(said.values()), where


def test_the_tally_refuses_a_verdict_it_does_not_know(tmp_path):
    (tmp_path / "paper_claims.csv").write_text("section,verdict\n3.1,reproduced\n3.2,maybe\n", encoding="utf-8")
    with pytest.raises(SystemExit, match="maybe"):
        _splice().claims_tally(tmp_path / "paper_claims.csv")


def test_splicing_fills_every_file_with_the_markers_and_refuses_a_name_without_them(tmp_path):
    splice = _splice()
    (tmp_path / "docs").mkdir()
    (tmp_path / "results" / "tables").mkdir(parents=True)
    (tmp_path / "results" / "tables" / "t.md").write_text("| a |\n|---|\n| 1 |\n", encoding="utf-8")
    (tmp_path / "README.md").write_text("x\n<!-- t-start -->\nold\n<!-- t-end -->\ny\n", encoding="utf-8")
    (tmp_path / "docs" / "page.md").write_text("# P\n<!-- t-start -->\n<!-- t-end -->\n", encoding="utf-8")
    assert splice.main(["t"], root=tmp_path) == 0
    assert (tmp_path / "README.md").read_text() == "x\n<!-- t-start -->\n| a |\n|---|\n| 1 |\n<!-- t-end -->\ny\n"
    assert (tmp_path / "docs" / "page.md").read_text() == "# P\n<!-- t-start -->\n| a |\n|---|\n| 1 |\n<!-- t-end -->\n"
    (tmp_path / "results" / "tables" / "u.md").write_text("| b |\n", encoding="utf-8")
    with pytest.raises(SystemExit, match="u-start"):
        splice.main(["u"], root=tmp_path)


SPLICED = ["claims_tally", "paper_claims", "x13_summary", "x14_agreement"]


@pytest.mark.parametrize("name", SPLICED)
def test_the_quoted_tables_are_the_notebooks_tables(name):
    """Every generated block README.md and docs/*.md quote is the current one, spliced in by make readme."""
    blocks = _blocks(name)
    assert blocks, f"no file of README.md, docs/*.md has <!-- {name}-start --> markers"
    want = _splice().block(name)
    for where, block in blocks.items():
        assert block == want, f"{where}'s {name} block is stale: run make readme"
