"""Copy generated tables into README.md: each results/tables/<name>.md between the README's
``<!-- <name>-start -->`` and ``<!-- <name>-end -->`` markers (``make readme``; a test keeps them
in step), so that the README's numbers are the notebooks', never typed by hand.

    python tools/splice_readme.py paper_claims x13_summary x14_agreement
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def splice(text: str, name: str, table: str) -> str:
    a, b = f"<!-- {name}-start -->\n", f"<!-- {name}-end -->"
    if a not in text or b not in text:
        raise SystemExit(f"README.md has no {a.strip()} ... {b} markers")
    return text.split(a)[0] + a + table + b + text.split(b)[1]


def main(names) -> int:
    readme = ROOT / "README.md"
    text = readme.read_text(encoding="utf-8")
    for name in names:
        text = splice(text, name, (ROOT / "results" / "tables" / f"{name}.md").read_text(encoding="utf-8"))
    tmp = readme.with_suffix(".md.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(readme)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
