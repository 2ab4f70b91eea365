"""Whether nbval's re-execution wrote every result file back as it was (`make test`).

    python tools/results_current.py snapshot STATE.json   # before nbval
    python tools/results_current.py check STATE.json      # after it

nbval re-executes every notebook from the current code, and each notebook writes its figures,
tables and models into results/ as `make figures` does. So after nbval each of those files must
hold the bytes it held before (the results were current) and must have been written again (no
notebook leaves behind a file it no longer makes), and no file may appear that results/ did not
hold (a result not committed). `snapshot` records each file's SHA-256, and its own time stamp is
the moment; `check` compares and names every file that fails, with the command that mends it. The
executed notebooks themselves are checked by nbval (the cells marked NBVAL_CHECK_OUTPUT), by
tests/test_notebook_sync.py (their cells equal their sources) and, for the notebooks it rebuilds,
by tests/test_rebuild.py.
"""

import hashlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FOLDERS = ("figures", "tables", "models")  # what the notebooks write; results/notebooks/ is papermill's


def files(results: Path) -> dict:
    """{path relative to results: SHA-256} of every result file (temporary files of a save excluded)."""
    out = {}
    for folder in FOLDERS:
        for p in sorted((results / folder).rglob("*")):
            if p.is_file() and not p.name.startswith(".tmp-"):
                out[str(p.relative_to(results))] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def main(mode: str, state: str, results: str = str(ROOT / "results")) -> int:
    results, state = Path(results), Path(state)
    if mode == "snapshot":
        state.parent.mkdir(parents=True, exist_ok=True)
        state.write_text(json.dumps({"files": files(results)}))
        return 0
    if mode != "check":
        raise SystemExit(f"mode = {mode!r}: allowed snapshot, check")
    before = json.loads(state.read_text())
    since = state.stat().st_mtime_ns  # the file system's own clock, which stamps the files too
    after = files(results)
    changed = [p for p in after if p in before["files"] and after[p] != before["files"][p]]
    new = [p for p in after if p not in before["files"]]
    stale = [p for p in after if p in before["files"] and (results / p).stat().st_mtime_ns < since]
    problems = [f"differs from the committed bytes: {p}" for p in changed]
    problems += [f"written by a notebook, not committed: {p}" for p in new]
    problems += [f"written by no notebook (left over): {p}" for p in stale]
    if problems:
        print("results/ are not current (run `make figures` and commit results/):", *problems, sep="\n  ")
        return 1
    print(f"results current: the notebooks wrote all {len(after)} result files again, byte for byte")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
