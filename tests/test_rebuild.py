"""A killed `make figures` leaves only complete files; the next run recovers and rebuilds results/
byte for byte.

One rebuild serves three checks, because it is the expensive part (two `make figures` runs, of which
the first is killed: most of `make test`'s time):
* interrupted runs: the run is killed (SIGKILL, no clean-up) when its first notebook is done and
  others are mid-run; every file in the results folder must then be complete: identical to the
  committed version, since a rebuild gives the same bytes (old and new versions coincide);
* recovery: a second `make figures` finishes the work;
* committed results are current: the rebuilt folder (every notebook re-executed from the current
  code) must equal the committed results/ file for file, figures and tables included. When it does
  not, run `make figures` and commit results/.
`make reproducible` adds a second clean rebuild and compares the two.
"""

import filecmp
import os
import selectors
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"
#: The kill comes when the first notebook has finished (the longest run first, so the first to end
#: takes 35-50 s here and the others are mid-run); a run that prints no such line within this is a failure.
FIRST_DONE_WITHIN_S = 600.0


def tree(folder, temporary=False):
    """Files below ``folder``: the results (default) or the temporary files of interrupted saves."""
    return sorted(
        p.relative_to(folder) for p in folder.rglob("*") if p.is_file() and p.name.startswith(".tmp-") == temporary
    )


def differences(a, b):
    ta, tb = tree(a), tree(b)
    out = [f"only in one: {p}" for p in sorted(set(ta) ^ set(tb))]
    out += [f"differs: {p}" for p in sorted(set(ta) & set(tb)) if not filecmp.cmp(a / p, b / p, shallow=False)]
    return out


@pytest.mark.skipif(not any((ROOT / ".venv").glob(".installed-*")), reason="needs the built environment (make venv)")
def test_killed_run_leaves_complete_files_and_the_next_run_recovers(tmp_path):
    scratch = tmp_path / "results"
    shutil.copytree(RESULTS, scratch)
    for p in scratch.rglob("*"):
        os.utime(p, (0, 0))  # older than every source: make re-executes every notebook
    cmd = ["make", "-C", str(ROOT), "--no-print-directory", "figures", f"RESULTS={scratch}"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    printed, deadline = [], time.monotonic() + FIRST_DONE_WITHIN_S
    with selectors.DefaultSelector() as sel:  # read make's lines until a notebook is done
        sel.register(proc.stdout, selectors.EVENT_READ)
        while not any(line.startswith("ok ") for line in printed) and time.monotonic() < deadline:
            if sel.select(timeout=1.0):
                line = proc.stdout.readline()
                if not line:  # make ended
                    break
                printed.append(line)
    assert proc.poll() is None, "make figures finished before it could be interrupted: " + "".join(printed)[-2000:]
    os.killpg(proc.pid, signal.SIGKILL)
    done_before_kill = "".join(printed) + proc.communicate()[0]
    assert "ok " in done_before_kill, "no notebook finished before the kill: nothing was tested"

    complete = differences(scratch, RESULTS)  # temporary files of the killed save are not results
    assert complete == [], (
        "after the kill, files are not the old or the new complete version (or the committed "
        f"results/ are stale: run `make figures` and commit): {complete}"
    )

    rerun = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert rerun.returncode == 0, rerun.stdout[-3000:]
    assert tree(scratch, temporary=True) == [], "temporary files left after recovery"
    diff = differences(scratch, RESULTS)
    assert diff == [], (
        f"the rebuilt results differ from the committed results/ (run `make figures` and commit results/): {diff}"
    )
