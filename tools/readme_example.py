"""Run the README's checked example and compare what it prints with the output the README shows.

    python tools/readme_example.py [README.md]

The example is the ```python block after the line ``<!-- checked-example -->``; the ```text block
right after it is what it must print. It runs in a new empty folder outside the clone, with the
interpreter that runs this script, so that with an installed (not editable) package it shows that
the package works without the repository: `make install-check` does that.
"""

import re
import subprocess
import sys
import tempfile
from pathlib import Path

MARK = "<!-- checked-example -->"


def example(readme: str) -> tuple[str, str]:
    if MARK not in readme:
        raise SystemExit(f"README has no {MARK} line")
    after = readme.split(MARK, 1)[1]
    m = re.match(r"\s*```python\n(.*?)\n```\s*```text\n(.*?)\n```", after, re.S)
    if not m:
        raise SystemExit(f"after {MARK}: expected a ```python block and then a ```text block")
    return m.group(1) + "\n", m.group(2) + "\n"


def run(code: str, python: str = sys.executable) -> str:
    with tempfile.TemporaryDirectory(prefix="bearingmodel-example-") as where:
        done = subprocess.run([python, "-c", code], cwd=where, capture_output=True, text=True, timeout=600)
    if done.returncode:
        raise SystemExit(f"the README's example failed:\n{done.stderr}")
    return done.stdout


def main(argv) -> int:
    readme = Path(argv[0] if argv else Path(__file__).resolve().parents[1] / "README.md")
    code, shown = example(readme.read_text(encoding="utf-8"))
    got = run(code)
    if got != shown:
        print("the README's example printed:\n" + got + "\nthe README shows:\n" + shown)
        return 1
    import bearingmodel

    print(f"README example: same output ({len(got.splitlines())} lines), bearingmodel from {bearingmodel.__file__}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
