"""Build the book: the executed notebooks of results/notebooks as a static HTML site (``make book``).

    python tools/build_book.py [RESULTS [OUT]]        (defaults: results build/book)

One page per executed notebook (nbconvert's HTML exporter, JupyterLab's look; the figures are the
notebooks' own PNG outputs, inline as data: URIs) and index.html: the paper's claims table
(RESULTS/tables/paper_claims.md) first, then the notebooks in the paper's order, which is the order
of their numbers, each titled by its first heading. Nothing is executed and nothing is fetched: the
template's scripts from the network (MathJax, require.js, mermaid) are left out and the notebooks'
$...$ math is turned into MathML (latex2mathml), which browsers draw themselves. The site is
written into a temporary folder beside OUT, checked (tools/book_check.py: every image has data or
a file, every relative link a target), and only then moved into place.
"""

import html
import re
import shutil
import sys
from pathlib import Path

import jinja2
import nbformat
from latex2mathml.converter import convert as tex_to_mathml
from nbconvert import HTMLExporter
from nbconvert.filters.markdown_mistune import IPythonRenderer, MarkdownWithMath

sys.path.insert(0, str(Path(__file__).resolve().parent))
from book_check import static_problems  # noqa: E402

BOOK_TITLE = "[Re] Kulkarni & Sahasrabudhe (2014): the notebooks"

# nbconvert's JupyterLab template without the scripts it would load from a CDN, with a bar of
# links (contents, previous, next) above and below each page.
TEMPLATE = r"""{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{%- block jupyter_widgets -%}{%- endblock jupyter_widgets -%}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block extra_css -%}
<style type="text/css">
nav.book-nav { font-family: var(--jp-ui-font-family); font-size: 14px; padding: 8px 0;
  margin-left: calc(var(--jp-cell-prompt-width) + 2 * var(--jp-cell-padding) + 12px); }
nav.book-nav a { margin-right: 1.5em; color: var(--jp-content-link-color); }
.jp-RenderedMarkdown table { font-size: 12px; }
</style>
{%- endblock extra_css -%}
{%- block body_header -%}{{ super() }}
{%- if resources.book_nav %}<nav class="book-nav">{{ resources.book_nav }}</nav>{% endif -%}
{%- endblock body_header -%}
{%- block body_footer -%}
{%- if resources.book_nav %}<nav class="book-nav">{{ resources.book_nav }}</nav>{% endif %}
{{ super() }}
{%- endblock body_footer -%}
"""


class MathMLRenderer(IPythonRenderer):
    """nbconvert's Markdown renderer, with math as MathML instead of TeX left for MathJax."""

    def inline_math(self, body: str) -> str:
        return tex_to_mathml(body)

    def block_math(self, body: str) -> str:
        return tex_to_mathml(body, display="block")

    def latex_environment(self, name: str, body: str) -> str:
        return tex_to_mathml(rf"\begin{{{name}}}{body}\end{{{name}}}", display="block")


class BookExporter(HTMLExporter):
    """HTMLExporter with the book's template and MathML math."""

    def __init__(self, **kw):
        super().__init__(
            template_name="lab",
            template_file="book.html.j2",
            extra_loaders=[jinja2.DictLoader({"book.html.j2": TEMPLATE})],
            **kw,
        )

    @jinja2.pass_context
    def markdown2html(self, context, source):
        cell = context.get("cell", {})
        renderer = MathMLRenderer(
            escape=False,
            attachments=cell.get("attachments", {}),
            embed_images=self.embed_images,
            anchor_link_text=self.anchor_link_text,
        )
        return MarkdownWithMath(renderer=renderer).render(source)


def first_heading(nb, name: str) -> str:
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            m = re.search(r"^#+\s+(.+?)\s*#*\s*$", cell.source, re.M)
            if m:
                return m.group(1)
    raise SystemExit(f"{name}: no markdown heading to title its page with")


def nav(pages, i: int) -> str:
    """A notebook page's links: the contents, the previous and the next notebook (its title on hover)."""
    links = ['<a href="index.html#Contents">Contents</a>']
    for j, arrow in ((i - 1, "&larr; {}"), (i + 1, "{} &rarr;")):
        if 0 <= j < len(pages):
            stem, title = pages[j]
            links.append(f'<a href="{stem}.html" title="{html.escape(title)}">{arrow.format(stem[:2])}</a>')
    return " ".join(links)


def index_notebook(pages, claims: str, claims_stem: str | None):
    """The contents page, as a notebook of Markdown cells: the claims table, then the notebooks."""
    made_by = f" ([{claims_stem}]({claims_stem}.html) makes it)" if claims_stem else ""
    cells = [
        f"# {BOOK_TITLE}\n\n"
        "The executed notebooks of this reproduction of P. G. Kulkarni and A. D. Sahasrabudhe, "
        '"A dynamic model of ball bearing for simulating localized defects on outer race using cubic '
        'hermite spline" (*J. Mech. Sci. Technol.*, 2014), as `make figures` left them in '
        "`results/notebooks/`, with their figures and printed numbers: first the paper's claims, "
        "then [the notebooks](#Contents) in the paper's order.",
        f"## The paper's claims\n\nOne row per statement of the paper's results and conclusions{made_by}.\n\n{claims}",
        "## Contents\n\nThe notebooks in the paper's order:\n\n"
        + "\n".join(f"* [{title}]({stem}.html)" for stem, title in pages),
    ]
    # fixed cell ids (not nbformat's random ones): the same results give the same book, byte for byte
    nb = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_markdown_cell(c, id=f"index-{k}") for k, c in enumerate(cells)]
    )
    nb.metadata["title"] = BOOK_TITLE
    return nb


def build(results: Path, out: Path) -> list[str]:
    """Write the book of ``results`` into ``out`` (replaced whole); returns the pages written."""
    sources = sorted((results / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    if not sources:
        raise SystemExit(f"no executed notebooks in {results / 'notebooks'}: run make figures first")
    claims_md = results / "tables" / "paper_claims.md"
    if not claims_md.exists():
        raise SystemExit(f"{claims_md} is missing: run make figures first")
    notebooks = [nbformat.read(s, as_version=4) for s in sources]
    pages = [(s.stem, first_heading(nb, s.name)) for s, nb in zip(sources, notebooks)]
    claims_stem = next((stem for stem, _ in pages if stem.endswith("_paper_claims")), None)

    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.parent / f".{out.name}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    exporter = BookExporter()
    written = []
    for i, ((stem, title), nb) in enumerate(zip(pages, notebooks)):
        nb.metadata["title"] = title
        page, _ = exporter.from_notebook_node(nb, resources={"book_nav": nav(pages, i)})
        (tmp / f"{stem}.html").write_text(page, encoding="utf-8")
        written.append(f"{stem}.html")
    index = index_notebook(pages, claims_md.read_text(encoding="utf-8"), claims_stem)
    page, _ = exporter.from_notebook_node(index, resources={"book_nav": ""})
    (tmp / "index.html").write_text(page, encoding="utf-8")
    written.insert(0, "index.html")

    problems = static_problems(tmp, forbidden=[str(results.resolve()), str(tmp.resolve())])
    if problems:
        raise SystemExit(f"the book in {tmp} has {len(problems)} problem(s):\n  " + "\n  ".join(problems))
    old = out.parent / f".{out.name}.old"
    shutil.rmtree(old, ignore_errors=True)
    if out.exists():
        out.rename(old)
    tmp.rename(out)
    shutil.rmtree(old, ignore_errors=True)
    return written


def main(argv) -> int:
    results = Path(argv[0]) if argv else Path("results")
    out = Path(argv[1]) if len(argv) > 1 else Path("build/book")
    pages = build(results, out)
    size = sum(p.stat().st_size for p in out.iterdir()) / 1e6
    print(f"book: {len(pages)} pages ({size:.1f} MB) in {out}/, open {out}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
