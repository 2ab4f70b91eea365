"""Copy generated blocks into README.md and the pages of docs/ (``make readme``; tests keep them in step),
so that the numbers the text quotes are the notebooks', never typed by hand.

Each name is a block between ``<!-- <name>-start -->`` and ``<!-- <name>-end -->`` markers, spliced
into every file (README.md, docs/*.md) that holds that pair of markers:

* ``<name>``: the table ``results/tables/<name>.md`` as the notebook wrote it;
* ``claims_tally``: the count of the paper's claims by verdict, computed here from the verdict
  column of ``results/tables/paper_claims.csv``. Naming ``paper_claims`` splices it too (one
  notebook writes both files).

    python tools/splice_readme.py paper_claims x13_summary x14_agreement
"""

import csv
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TABLES = ROOT / "results" / "tables"

#: The verdicts of paper_claims.csv, in the order the tally shows them, with their column heads.
VERDICTS = {"reproduced": "reproduced", "partly": "partly", "not": "not reproduced", "extended": "extended"}


def targets(root: Path = ROOT) -> list[Path]:
    """The files a block may be spliced into: README.md, then docs/*.md."""
    return [root / "README.md", *sorted((root / "docs").glob("*.md"))]


def claims_tally(claims_csv: Path = TABLES / "paper_claims.csv") -> str:
    """The headline tally of the claims table: how many claims have each verdict, as a Markdown table."""
    with open(claims_csv, newline="", encoding="utf-8") as fh:
        verdicts = [row["verdict"].strip() for row in csv.DictReader(fh)]
    unknown = sorted(set(verdicts) - set(VERDICTS))
    if unknown:
        raise SystemExit(f"{claims_csv.name}: verdicts {unknown} are not among {list(VERDICTS)}")
    n = Counter(verdicts)
    head = " | ".join(VERDICTS.values())
    counts = " | ".join(str(n[v]) for v in VERDICTS)
    return f"| {head} | claims checked |\n|{'---|' * (len(VERDICTS) + 1)}\n| {counts} | {len(verdicts)} |\n"


def block(name: str, tables: Path = TABLES) -> str:
    """The text that goes between the markers of ``name``."""
    if name == "claims_tally":
        return claims_tally(tables / "paper_claims.csv")
    return (tables / f"{name}.md").read_text(encoding="utf-8")


def splice(text: str, name: str, table: str) -> str:
    """``text`` with the block between the markers of ``name`` replaced by ``table``."""
    a, b = f"<!-- {name}-start -->\n", f"<!-- {name}-end -->"
    if text.count(a) != 1 or text.count(b) != 1 or text.index(a) > text.index(b):
        raise SystemExit(f"no single {a.strip()} ... {b} pair of markers")
    return text.split(a)[0] + a + table + b + text.split(b)[1]


def has_markers(text: str, name: str) -> bool:
    return f"<!-- {name}-start -->\n" in text or f"<!-- {name}-end -->" in text


def main(names, root: Path = ROOT) -> int:
    names = list(dict.fromkeys(names))
    if "paper_claims" in names and "claims_tally" not in names:
        names.append("claims_tally")
    texts = {path: path.read_text(encoding="utf-8") for path in targets(root) if path.exists()}
    for name in names:
        table = block(name, root / "results" / "tables")
        hits = [path for path, text in texts.items() if has_markers(text, name)]
        if not hits:
            raise SystemExit(f"no file of README.md, docs/*.md has <!-- {name}-start --> ... <!-- {name}-end -->")
        for path in hits:
            try:
                texts[path] = splice(texts[path], name, table)
            except SystemExit as e:
                raise SystemExit(f"{path.relative_to(root)}: {e}") from None
    for path, text in texts.items():
        if text != path.read_text(encoding="utf-8"):
            tmp = path.with_suffix(".md.tmp")
            tmp.write_text(text, encoding="utf-8")
            tmp.replace(path)
            print(f"spliced {path.relative_to(root)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
