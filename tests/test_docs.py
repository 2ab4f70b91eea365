"""The documentation site of ``make docs`` (docs/conf.py, tools/docs_check.py).

* Every public name of the package (a module's ``__all__``, else what it defines itself), found here
  by introspection of its own, has an entry in the API reference: a new public function without one
  fails.
* The site, built from the committed notebooks into a temporary folder with warnings as errors, checks
  clean (every image a file that is an image, every local link a file and an id, nothing remote); each
  notebook is a page with all its figures; the landing page shows the claims table and every notebook.
* The check finds a broken image and a broken link. Where Chromium is installed, a browser loads two
  pages too (``make docs-check`` does the same; CI has no browser).
"""

import html as htmllib
import importlib
import importlib.util
import inspect
import os
import pkgutil
import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
RESULTS = Path(os.environ.get("BEARINGMODEL_RESULTS") or ROOT / "results")
NOTEBOOKS = sorted((RESULTS / "notebooks").glob("[0-9][0-9]_*.ipynb"))
PACKAGE = "bearingmodel"


def load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


docs_check = load("docs_check", ROOT / "tools" / "docs_check.py")


def public_modules() -> list[str]:
    pkg = importlib.import_module(PACKAGE)
    found = [PACKAGE] + [m.name for m in pkgutil.walk_packages(pkg.__path__, prefix=f"{PACKAGE}.")]
    return sorted(m for m in found if not any(p.startswith("_") for p in m.split(".")))


def defined_here(module, name: str, obj) -> bool:
    """Whether ``module`` defines ``name`` (not imports it): by the object's module for a class or a
    function, else by a top-level ``def``, ``class`` or assignment of the name in the module's source."""
    if inspect.ismodule(obj):
        return False
    if inspect.isclass(obj) or inspect.isfunction(obj):
        return obj.__module__ == module.__name__
    source = inspect.getsource(module)
    pattern = rf"^(?:(?:async\s+)?def\s+{name}\b|class\s+{name}\b|{name}\s*(?::[^=\n]+)?=(?!=))"
    return re.search(pattern, source, re.M) is not None


def public_names() -> dict[str, set[str]]:
    """module -> its public names, by the definition of the API reference (docs/api.md)."""
    names = {}
    for m in public_modules():
        mod = importlib.import_module(m)
        if hasattr(mod, "__all__"):
            names[m] = set(mod.__all__)
        else:
            names[m] = {n for n, obj in vars(mod).items() if not n.startswith("_") and defined_here(mod, n, obj)}
    return names


def test_the_layers_have_public_names():
    names = public_names()
    for m in ("bearingmodel", "bearingmodel.model.bearing", "bearingmodel.signal.spectra", "bearingmodel.io.records"):
        assert names[m], m
    assert {"simulate", "Case", "Defect", "load_rig", "sweep"} <= names["bearingmodel"]
    assert "Bearing" in names["bearingmodel.model.bearing"] and "np" not in names["bearingmodel.model.bearing"]


def autosummary_items(rst: str) -> set[str]:
    """The last part of every item of the autosummary tables of an API page's reST."""
    items, inside = set(), False
    for line in rst.splitlines():
        if line.startswith(".. autosummary::"):
            inside = True
        elif inside and line.startswith("   ") and not line.strip().startswith(":"):
            items.add(line.strip().lstrip("~").split(".")[-1])
        elif inside and line.strip() and not line.startswith("   "):
            inside = False
    return items


def test_every_public_name_has_an_entry_in_the_api_reference_sources():
    conf = load("docs_conf", ROOT / "docs" / "conf.py")
    pages = conf.api_pages(conf.api_plan())
    missing = []
    for m, names in public_names().items():
        page = pages.get(f"api/{m}.rst")
        if page is None:
            missing.append(f"{m}: no API page")
            continue
        missing += [f"{m}.{n}" for n in sorted(names - autosummary_items(page))]
    assert missing == [], "public names without an API entry (docs/conf.py makes them): " + ", ".join(missing)


# -- The site, built ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    if not NOTEBOOKS:
        pytest.fail(f"no executed notebooks in {RESULTS / 'notebooks'}: run make figures first")
    work = tmp_path_factory.mktemp("docs")
    (work / "src").mkdir()
    env = {**os.environ, "BEARINGMODEL_RESULTS": str(RESULTS)}
    cmd = [sys.executable, "-m", "sphinx", "-b", "html", "-E", "-W", "--keep-going", "-q", "-c", str(ROOT / "docs")]
    cmd += ["-d", str(work / "doctrees"), str(work / "src"), str(work / "html")]
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=ROOT, timeout=600)
    assert run.returncode == 0, f"make docs would fail:\n{run.stderr[-6000:]}"
    return work / "html"


def test_the_site_builds_without_warnings_and_checks_clean(site):
    assert docs_check.static_problems(site, forbidden=[str(ROOT), str(site.parent)]) == []


class Text(HTMLParser):
    def __init__(self):
        super().__init__()
        self.parts = []

    def handle_data(self, data):
        self.parts.append(data)


def page_text(path: Path) -> str:
    p = Text()
    p.feed(path.read_text(encoding="utf-8"))
    return " ".join(p.parts)


def test_every_public_name_is_on_its_module_page_of_the_site(site):
    missing = []
    for m, names in public_names().items():
        page = site / "api" / f"{m}.html"
        if not page.is_file():
            missing.append(f"{m}: no page")
            continue
        html = page.read_text(encoding="utf-8")
        tables = "".join(re.findall(r'<table class="autosummary.*?</table>', html, re.S))
        shown = set(re.findall(r'<span class="pre">([^<]+)</span>', tables))
        missing += [f"{m}.{n}" for n in sorted(names - shown)]
    assert missing == []


def test_each_notebook_is_a_page_with_all_its_figures(site):
    for source in NOTEBOOKS:
        nb = nbformat.read(source, as_version=4)
        page = site / "notebooks" / f"{source.stem}.html"
        assert page.is_file(), source.name
        html = page.read_text(encoding="utf-8")
        figures = sum("image/png" in o.get("data", {}) for c in nb.cells for o in c.get("outputs", []))
        images = re.findall(r'<img [^>]*src="(\.\./_images/[^"]+\.png)"', html)
        assert len(images) == figures, source.name
        title = next(c.source for c in nb.cells if c.cell_type == "markdown").splitlines()[0].lstrip("# ")
        plain = lambda text: re.sub("[`*\"'\u2018\u2019\u201c\u201d]", "", text)  # no markup; Sphinx curls quotes
        shown = htmllib.unescape(re.search(r"<title>(.*?)</title>", html, re.S).group(1))
        assert plain(shown).startswith(plain(title)), source.name


def test_the_landing_page_shows_the_claims_and_lists_every_notebook_in_order(site):
    index = (site / "index.html").read_text(encoding="utf-8")
    claims = (RESULTS / "tables" / "paper_claims.md").read_text(encoding="utf-8").splitlines()
    rows = sum(line.startswith("| ") for line in claims)  # the header and one row a claim
    table = index[index.index("<table") : index.index("</table>")]
    assert table.count("<tr") == rows
    main = index[index.index("<main") :]
    listed = re.findall(r'href="notebooks/(\d\d_\w+)\.html"', main)
    assert list(dict.fromkeys(listed)) == [n.stem for n in NOTEBOOKS]
    assert 'href="api.html"' in main


def test_math_is_mathml_and_nothing_is_loaded_from_the_network(site):
    page = (site / "notebooks" / "01_kinematics.html").read_text(encoding="utf-8")
    assert "<math" in page and "$" not in "".join(re.findall(r"<p>.*?</p>", page, re.S))
    scripts = re.findall(r"<script[^>]*>", page)
    assert scripts and not [s for s in scripts if "mathjax" in s.lower() or re.search(r'src="(https?:)?//', s)]


def test_the_check_finds_a_missing_image_and_a_broken_link(site, tmp_path):
    broken = tmp_path / "html"
    shutil.copytree(site, broken)
    page = broken / "notebooks" / "04_time_response.html"
    text = page.read_text(encoding="utf-8")
    first = re.search(r'src="\.\./(_images/[^"]+\.png)"', text).group(1)
    (broken / first).write_bytes(b"not a png")
    text = text.replace("</main>", '<img src="../_images/gone.png"><a href="09_nowhere.html">x</a></main>', 1)
    text = text.replace('href="../index.html"', 'href="../index.html#no-such-id"', 1)
    page.write_text(text, encoding="utf-8")
    problems = "\n".join(docs_check.static_problems(broken))
    for what in ("is not a .png image", "_images/gone.png does not exist", "09_nowhere.html names no file", "no id"):
        assert what in problems


@pytest.mark.skipif(not docs_check.find_chromium(), reason="no Chromium here (make docs-check needs it)")
def test_a_browser_shows_every_image_and_follows_every_link(site):
    for page in docs_check.DEFAULT_PAGES:
        report = docs_check.browser_report(site, page, docs_check.find_chromium())
        assert report["problems"] == [], page
    assert report["images"] >= 6 and report["math"] > 0
