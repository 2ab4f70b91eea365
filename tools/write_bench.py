"""Write what `make bench` printed into docs/performance.md, between its bench markers.

    python tools/write_bench.py build/bench.txt

The block says what ran it (Python, cores, CPU) and holds the benchmarks' own output as they
printed it, so that the speed figures readers see are those of the last `make bench`, never typed.
"""

import os
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
START, END = "<!-- bench-start -->\n", "<!-- bench-end -->"


def cpu() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def block(output: str) -> str:
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    head = f"Written by `make bench`: CPython {platform.python_version()}, {cores} cores, {cpu()}.\n\n"
    return head + "```text\n" + output.rstrip() + "\n```\n"


def main(argv) -> int:
    output = Path(argv[0]).read_text(encoding="utf-8")
    page = ROOT / "docs" / "performance.md"
    text = page.read_text(encoding="utf-8")
    if START not in text or END not in text:
        raise SystemExit(f"{page.relative_to(ROOT)} has no {START.strip()} ... {END} markers")
    text = text.split(START)[0] + START + block(output) + END + text.split(END)[1]
    tmp = page.with_suffix(".md.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(page)
    print(f"wrote the bench block of {page.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
