"""Whether nbval's re-execution of the notebooks makes results/ as it is (`make test`).

    python tools/results_current.py prepare COPY   # before nbval, which then writes into COPY
    python tools/results_current.py check COPY     # after it

nbval re-executes every notebook from the current code, and each notebook writes its figures,
tables and models where ``$BEARINGMODEL_RESULTS`` points, as under `make figures`. `make test`
points it at COPY, a copy of results/ (its executed notebooks aside) whose files are all dated
1970, so that results/ itself is left as it is and a stale file keeps failing until `make figures`
rewrites it (and, for CI's clean checkout, until that is committed). Afterwards every file of results/ must be in COPY with the same
bytes and a new date (written again: no notebook leaves behind a file it no longer makes), and
COPY may hold no file results/ does not (a result not committed). Notebooks that read another's
tables (18 reads 14's; 10 those of 04-09 and 11-13), and under nbval do not wait for it, read
COPY's: the committed bytes, or the same bytes written again when the results are current. Hidden files (the temporary files of a
save) are not results. The executed notebooks themselves are checked by nbval (every cell that
prints), by tests/test_notebook_sync.py (their cells equal their sources) and, for the notebooks it
rebuilds, by tests/test_rebuild.py; `make reproducible` compares the whole of results/.
"""

import os
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SKIP = ("notebooks",)  # papermill's executed notebooks: nbval reads them, the notebooks do not write them


def files(results: Path) -> list:
    """Every result file below ``results`` (relative paths): hidden files and SKIP's folders aside."""
    return sorted(
        p.relative_to(results)
        for p in results.rglob("*")
        if p.is_file() and not p.name.startswith(".") and p.relative_to(results).parts[0] not in SKIP
    )


def main(mode: str, copy: str, results: str = str(ROOT / "results")) -> int:
    results, copy = Path(results), Path(copy)
    if mode == "prepare":
        shutil.rmtree(copy, ignore_errors=True)
        for p in files(results):
            (copy / p).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(results / p, copy / p)
            os.utime(copy / p, (0, 0))
        return 0
    if mode != "check":
        raise SystemExit(f"mode = {mode!r}: allowed prepare, check")
    ours, theirs = files(results), set(files(copy))
    problems = [f"deleted by a notebook: {p}" for p in ours if p not in theirs]
    kept = [p for p in ours if p in theirs]
    problems += [f"written by no notebook (left over): {p}" for p in kept if (copy / p).stat().st_mtime_ns == 0]
    problems += [
        f"differs from what the notebook writes now: {p}"
        for p in kept
        if (copy / p).stat().st_mtime_ns != 0 and (results / p).read_bytes() != (copy / p).read_bytes()
    ]
    problems += [f"written by a notebook, not in results/: {p}" for p in sorted(theirs - set(ours))]
    if problems:
        print(f"results/ are not current (run `make figures` and commit results/; nbval's files: {copy}):")
        print("\n".join(f"  {line}" for line in problems))
        return 1
    print(f"results current: the notebooks wrote all {len(ours)} result files again, byte for byte")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
