"""The book of ``make book`` (tools/build_book.py), built from the committed notebooks into a temporary
folder: every page there and checked (no missing image, no broken link, nothing remote), the contents
in the paper's order after the claims table, each notebook's figures inline, its math as MathML. Where
Chromium is installed, a real browser loads two pages too (``make book-check`` does the same)."""

import importlib.util
import re
import shutil
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "results" / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


build_book, book_check = load("build_book"), load("book_check")


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    if not NOTEBOOKS:
        pytest.fail("no executed notebooks in results/notebooks: run make figures first")
    out = tmp_path_factory.mktemp("book") / "book"
    build_book.build(ROOT / "results", out)
    return out


def test_every_notebook_has_a_page_and_the_book_checks_clean(book):
    assert sorted(p.name for p in book.iterdir()) == sorted(["index.html"] + [f"{n.stem}.html" for n in NOTEBOOKS])
    assert book_check.static_problems(book, forbidden=[str(ROOT), str(book)]) == []


def test_index_has_the_claims_table_first_then_the_notebooks_in_order(book):
    index = (book / "index.html").read_text(encoding="utf-8")
    claims = index.index("<table")
    contents = [m.group(1) for m in re.finditer(r'<li><a href="(\d\d_\w+)\.html"', index)]
    assert contents == [n.stem for n in NOTEBOOKS]
    assert claims < index.index('<h2 id="Contents"') < index.index(f'href="{contents[0]}.html"')
    # every claim of the table is on the page
    lines = (ROOT / "results" / "tables" / "paper_claims.md").read_text(encoding="utf-8").splitlines()
    rows = sum(line.startswith("| ") for line in lines)  # the header and one a claim
    assert index[claims : index.index("</table>")].count("<tr>") == rows


def test_each_page_is_titled_by_its_first_heading_and_shows_its_figures(book):
    for source in NOTEBOOKS:
        nb = nbformat.read(source, as_version=4)
        page = (book / f"{source.stem}.html").read_text(encoding="utf-8")
        title = build_book.first_heading(nb, source.name)
        assert f"<title>{title.replace('&', '&amp;')}</title>" in page
        figures = sum("image/png" in o.get("data", {}) for c in nb.cells for o in c.get("outputs", []))
        assert len(re.findall(r'<img [^>]*src="data:image/png;base64,', page)) == figures, source.name


def test_math_is_mathml_and_nothing_is_loaded_from_the_network(book):
    page = (book / "01_kinematics.html").read_text(encoding="utf-8")
    assert "<math" in page and r"$\omega_c" not in page
    assert "<script src=" not in page and "mathjax" not in page.lower()


def test_the_check_finds_a_missing_image_and_a_broken_link(book, tmp_path):
    broken = tmp_path / "broken"
    shutil.copytree(book, broken)
    page = broken / "04_time_response.html"
    text = page.read_text(encoding="utf-8")
    text = text.replace('src="data:image/png;base64,', 'src="data:image/png;base64,AAAA', 1)
    text = text.replace("</main>", '<img src="figures/gone.png"><a href="09_nowhere.html">x</a></main>', 1)
    text = text.replace('href="index.html#Contents"', 'href="index.html#no-such-id"', 1)
    page.write_text(text, encoding="utf-8")
    problems = "\n".join(book_check.static_problems(broken))
    for what in ("bytes are not one", "figures/gone.png does not exist", "09_nowhere.html names no page", "no id"):
        assert what in problems


def test_no_notebooks_says_what_to_run(tmp_path):
    (tmp_path / "notebooks").mkdir()
    with pytest.raises(SystemExit, match="no executed notebooks in .*: run make figures first"):
        build_book.build(tmp_path, tmp_path / "book")


@pytest.mark.skipif(not book_check.find_chromium(), reason="no Chromium here (make book-check needs it)")
def test_a_browser_shows_every_image_and_follows_every_link(book):
    for page in ("index.html", "04_time_response.html"):
        report = book_check.browser_report(book, page, book_check.find_chromium())
        assert report["problems"] == [], page
    assert report["images"] >= 6 and report["math"] > 0
