"""Print the readability measures that save_figure wrote into every PNG of results/figures (or of
the folder given), as the README shows each figure, and flag those that break the rules."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
from bearingmodel.plotting import MIN_TEXT_PX, shown_text  # noqa: E402

if __name__ == "__main__":
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "results" / "figures"
    for stem, frac, px, over in shown_text(folder, ROOT / "README.md"):
        flag = ("TEXT " if px < MIN_TEXT_PX else "") + ("LEGEND " if over != "none" else "")
        print(f"{stem:34s} shown {frac:4.0%}  smallest text {px:5.1f} px  {flag:12s} {over if over != 'none' else ''}")
