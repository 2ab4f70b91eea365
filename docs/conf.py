"""Sphinx configuration of the documentation site (``make docs``: build/docs/html).

The site is built from a source tree under build/ that this file fills (:func:`stage`), never from
docs/ itself: ``sphinx-build -c docs build/docs/src build/docs/html``. Staged there are

* the pages of docs/ (Markdown, read by MyST);
* the executed notebooks of results/notebooks (``BEARINGMODEL_RESULTS``, default results/) as
  notebooks/NN_*.ipynb, under a page that lists them (notebooks/index.md), rendered by myst-nb as
  they are (``nb_execution_mode = "off"``: nothing is re-run; their figures are their own PNG
  outputs), and the paper's claims table (results/tables/paper_claims.md) that the landing page shows;
* the API reference: one page per public module of :mod:`bearingmodel` (api/<module>.rst), each
  listing the module's public names (its ``__all__``, else what it defines itself, not what it
  imports) in autosummary tables; autosummary writes a page per object under api/generated/.

Offline: no intersphinx, nothing fetched at build time, and math as MathML (latex2mathml), which
browsers draw without MathJax from a CDN.
"""

from __future__ import annotations

import ast
import filecmp
import functools
import importlib
import importlib.metadata
import inspect
import os
import pkgutil
import shutil
from pathlib import Path

import sphinx.ext.autosummary as autosummary_ext  # its table of abbreviations, below
from docutils import nodes
from latex2mathml.converter import convert as tex_to_mathml
from sphinx.errors import ConfigError
from sphinx.util import logging
from sphinx.util.math import get_node_equation_number

# autosummary cuts a summary line at its first ". ": here "Eq. (6a)" and "Eqs. 10-11" end no sentence
autosummary_ext.WELL_KNOWN_ABBREVIATIONS = (*autosummary_ext.WELL_KNOWN_ABBREVIATIONS, "Eq.", "Eqs.")

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
RESULTS = Path(os.environ.get("BEARINGMODEL_RESULTS") or ROOT / "results")
PACKAGE = "bearingmodel"
# The order of the package's layers on the API pages (the package docstring's); others follow, sorted.
LAYER_ORDER = ["model", "signal", "measurement", "io", "diagnosis", "analysis", "plotting", "constants"]

logger = logging.getLogger(__name__)

# -- Project ----------------------------------------------------------------------------------------

project = "[Re] Kulkarni & Sahasrabudhe (2014)"
author = "the reproduction's authors"
copyright = "the reproduction's authors (BSD-3-Clause)"
release = version = importlib.metadata.version(PACKAGE)

extensions = [
    "myst_nb",  # MyST Markdown and notebooks (loads myst_parser)
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
]
templates_path = [str(DOCS / "_templates")]
# _include/: files pages include (the claims table), not pages of their own
exclude_patterns = ["_build", "_templates", "_include", "**.ipynb_checkpoints", "README.md"]
root_doc = "index"
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}

# -- Notebooks (myst-nb) ----------------------------------------------------------------------------

nb_execution_mode = "off"  # the committed, executed notebooks as they are
nb_merge_streams = True
nb_output_stderr = "show"
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# -- API reference (autosummary, numpydoc) ----------------------------------------------------------

autosummary_generate = True
autosummary_imported_members = False
autosummary_ignore_module_all = False
autodoc_default_options: dict = {}  # the class template asks for :members: itself
autodoc_typehints = "signature"
autodoc_member_order = "bysource"
numpydoc_show_class_members = False  # members come from autodoc (docs/_templates/autosummary/class.rst)
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

# -- HTML -------------------------------------------------------------------------------------------

html_theme = "pydata_sphinx_theme"
html_title = "[Re] Kulkarni & Sahasrabudhe (2014)"
html_theme_options = {
    "navigation_with_keys": False,
    "collapse_navigation": True,  # the sidebar shows the current page's branch, not 300 API pages each time
    "show_toc_level": 2,
    "header_links_before_dropdown": 4,
    "navbar_align": "left",
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
    "check_switcher": False,
}
# The guide's pages have no pages under them: no empty navigation column beside them
html_sidebars = {"*": [], "api": ["sidebar-nav-bs"]}
html_show_sourcelink = False
html_copy_source = False  # the notebooks are megabytes of PNG: no second copy under _sources/
html_last_updated_fmt = None
html_math_renderer = "mathml"
html_static_path = ["_static"]
html_css_files = ["wrap.css"]

# -- Public names of the package ---------------------------------------------------------------------


def package_modules() -> list[str]:
    """Every module of the package that is not private (no part of its name starts with ``_``)."""
    pkg = importlib.import_module(PACKAGE)
    names = [PACKAGE]
    for info in pkgutil.walk_packages(pkg.__path__, prefix=f"{PACKAGE}."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return sorted(names)


@functools.cache
def defined_names(module) -> list[str]:
    """Top-level names the module's own source binds (def, class, assignment), in source order."""
    try:
        tree = ast.parse(inspect.getsource(module))
    except (OSError, TypeError):
        return []
    found: list[str] = []
    for node in tree.body:
        targets: list[ast.expr] = []
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            found.append(node.name)
        elif isinstance(node, ast.Assign):
            targets = node.targets
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            targets = [node.target]
        elif type(node).__name__ == "TypeAlias":  # `type X = ...` (Python 3.12)
            targets = [node.name]
        for t in targets:
            for n in ast.walk(t):
                if isinstance(n, ast.Name):
                    found.append(n.id)
    return list(dict.fromkeys(found))


def public_names(module) -> list[str]:
    """The module's ``__all__`` if it has one, else the names it defines that do not start with ``_``."""
    if hasattr(module, "__all__"):
        return list(module.__all__)
    return [n for n in defined_names(module) if not n.startswith("_") and hasattr(module, n)]


def kind(obj) -> str:
    if inspect.isclass(obj):
        return "Exceptions" if issubclass(obj, BaseException) else "Classes"
    if callable(obj):
        return "Functions"
    return "Data"


def api_plan() -> dict[str, list[tuple[str, str]]]:
    """For each public module, its public names with where each is documented: ``(name, here)`` with
    ``here`` the module whose page documents it (the module that defines it when that module is public
    and lists it, else the first module, in import order, that lists it)."""
    modules = {m: importlib.import_module(m) for m in package_modules()}
    public = {m: public_names(mod) for m, mod in modules.items()}
    all_modules = {m: importlib.import_module(m) for m in sorted(modules)}

    def origin(m: str, name: str) -> str:
        obj = getattr(modules[m], name)
        candidates = []
        where = getattr(obj, "__module__", None) if (inspect.isclass(obj) or inspect.isroutine(obj)) else None
        if where and getattr(importlib.import_module(where), name, None) is obj:
            candidates.append(where)
        candidates += [
            o for o, mod in all_modules.items() if name in defined_names(mod) and getattr(mod, name, None) is obj
        ]
        for o in candidates:
            if o in public and name in public[o]:
                return o
        return m

    documented: dict[tuple[str, str], str] = {}
    plan: dict[str, list[tuple[str, str]]] = {}
    for m in modules:
        plan[m] = []
        for name in public[m]:
            if not hasattr(modules[m], name):
                raise ConfigError(f"{m}.__all__ names {name!r}, which the module does not have")
            o = origin(m, name)
            here = documented.setdefault((o, name), o)
            plan[m].append((name, here))
    return plan


def _title(text: str) -> str:
    return f"{text}\n{'=' * len(text)}\n"


def _relative(name: str, module: str) -> str:
    return name[len(module) + 1 :] if name.startswith(module + ".") else name


def _submodules(plan, m: str) -> list[str]:
    depth = m.count(".") + 1
    subs = sorted(s for s in plan if s.startswith(m + ".") and s.count(".") == depth)
    if m == PACKAGE:
        order = {f"{PACKAGE}.{n}": i for i, n in enumerate(LAYER_ORDER)}
        subs.sort(key=lambda s: (order.get(s, len(order)), s))
    return subs


def api_pages(plan) -> dict[str, str]:
    """The reST of each module's page: its docstring, its public names by kind, its submodules."""
    pages = {}
    for m, entries in plan.items():
        mod = importlib.import_module(m)
        lines = [_title(m), f".. automodule:: {m}\n", f".. currentmodule:: {m}\n"]
        groups: dict[str, list[str]] = {}
        elsewhere: list[str] = []
        for name, here in entries:
            if here == m:
                groups.setdefault(kind(getattr(mod, name)), []).append(name)
            else:  # relative to the current module: autosummary refuses items that repeat it
                elsewhere.append(f"~{_relative(f'{here}.{name}', m)}")
        for group in ("Classes", "Exceptions", "Functions", "Data"):
            if groups.get(group):
                lines += [f".. rubric:: {group}\n", ".. autosummary::", "   :toctree: generated", "   :nosignatures:\n"]
                lines += [f"   {n}" for n in groups[group]] + [""]
        if elsewhere:
            what = "Names of its ``__all__``" if m == PACKAGE else "Also here (documented where they are defined)"
            lines += [f".. rubric:: {what}\n", ".. autosummary::", "   :nosignatures:\n"]
            lines += [f"   {n}" for n in elsewhere] + [""]
        subs = _submodules(plan, m)
        if subs:
            lines += [".. rubric:: Modules\n", ".. autosummary::", "   :nosignatures:\n"]
            lines += (
                [f"   {_relative(s, m)}" for s in subs]
                + ["", ".. toctree::", "   :hidden:\n"]
                + [f"   {s}" for s in subs]
            )
        pages[f"api/{m}.rst"] = "\n".join(lines).rstrip() + "\n"
    return pages


# -- The source tree ----------------------------------------------------------------------------------


def _write(path: Path, text: str, made: set[Path]) -> None:
    made.add(path)
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return  # unchanged: Sphinx keeps its cached page
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")


def _copy(src: Path, dst: Path, made: set[Path]) -> None:
    made.add(dst)
    if dst.exists() and filecmp.cmp(src, dst, shallow=False):
        return
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy2(src, dst)


NOTEBOOKS_PAGE = """# Notebooks

The executed notebooks of `results/notebooks/`, in the paper's order, as `make figures` left them:
their code, printed numbers and figures, nothing re-run for this site. Each is made from its jupytext
source in `notebooks/`; `make quick` reruns one with other parameters.

```{toctree}
:maxdepth: 1
:glob:

*
```
"""


def stage(srcdir: Path) -> None:
    """Fill ``srcdir`` with the site's sources (see the module docstring); remove what is stale."""
    if srcdir.resolve() == DOCS:
        raise ConfigError(
            "build the site with make docs (sphinx-build -c docs build/docs/src build/docs/html), not from docs/"
        )
    notebooks = sorted((RESULTS / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    if not notebooks:
        raise ConfigError(f"no executed notebooks in {RESULTS / 'notebooks'}: run make figures first")
    claims = RESULTS / "tables" / "paper_claims.md"
    if not claims.is_file():
        raise ConfigError(f"{claims} is missing: run make figures first")
    made: set[Path] = set()
    for f in sorted(DOCS.rglob("*")):
        rel = f.relative_to(DOCS)
        if f.is_file() and rel.parts[0] not in ("_templates", "__pycache__", "_build") and rel.name != "conf.py":
            _copy(f, srcdir / rel, made)
    for nb in notebooks:
        _copy(nb, srcdir / "notebooks" / nb.name, made)
    _copy(claims, srcdir / "_include" / "paper_claims.md", made)
    _write(srcdir / "notebooks" / "index.md", NOTEBOOKS_PAGE, made)
    plan = api_plan()
    for rel, text in api_pages(plan).items():
        _write(srcdir / rel, text, made)
    # autosummary's pages of the objects documented here (it writes them after this)
    made |= {srcdir / "api" / "generated" / f"{m}.{n}.rst" for m, es in plan.items() for n, here in es if here == m}
    for f in sorted(srcdir.rglob("*"), reverse=True):
        if f.is_file() and f not in made:
            f.unlink()
        elif f.is_dir() and not any(f.iterdir()):
            f.rmdir()


# -- Math as MathML ----------------------------------------------------------------------------------


def _mathml(self, node, display: bool) -> str:
    tex = node.astext()
    try:
        return tex_to_mathml(tex, display="block" if display else "inline")
    except Exception as exc:  # noqa: BLE001 (latex2mathml raises many kinds)
        logger.warning("math not converted to MathML (%s: %s): %s", type(exc).__name__, exc, tex, location=node)
        return f"<code>{self.encode(tex)}</code>"


def visit_math(self, node) -> None:
    self.body.append(self.starttag(node, "span", "", CLASS="math notranslate nohighlight"))
    self.body.append(_mathml(self, node, display=False) + "</span>")
    raise nodes.SkipNode


def visit_math_block(self, node) -> None:
    self.body.append(self.starttag(node, "div", CLASS="math notranslate nohighlight"))
    if node.get("number"):
        self.body.append(f'<span class="eqno">({get_node_equation_number(self, node)})')
        self.add_permalink_ref(node, "Link to this equation")
        self.body.append("</span>")
    self.body.append(_mathml(self, node, display=True) + "</div>\n")
    raise nodes.SkipNode


def setup(app):
    app.add_html_math_renderer("mathml", inline_renderers=(visit_math, None), block_renderers=(visit_math_block, None))
    stage(Path(app.srcdir))
    return {"parallel_read_safe": True, "parallel_write_safe": True}
