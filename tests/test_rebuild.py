"""A killed `make figures` leaves only complete files; the next run recovers and rebuilds results/
byte for byte.

The rebuild runs on a few short notebooks (REBUILT), on a copy of results/: two `make figures`
runs, of which the first is killed when one notebook is done and another is mid-run:
* interrupted runs: after the SIGKILL (no clean-up) every file in the results folder must be
  complete: identical to the committed version, since a rebuild gives the same bytes (old and new
  versions coincide);
* recovery: a second `make figures` finishes the work;
* the rebuilt folder, executed notebooks included, must equal the committed results/ file for file.
That every other notebook's figures and tables are current is checked without a second execution:
nbval re-executes every notebook in `make test`, and tools/results_current.py requires each result
file it writes to be the bytes it was. `make reproducible` rebuilds everything twice from clean.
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
#: The notebooks rebuilt: short ones (about 15 s each here), more than the cores, so that one is
#: mid-run when the first is done; every other result is left as the copy holds it.
REBUILT = ("04_time_response", "05_defect_position", "06_radial_load", "07_defect_size")
#: The kill comes when the first notebook has finished; a run that prints no such line within this
#: is a failure.
FIRST_DONE_WITHIN_S = 300.0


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
        os.utime(p, (0, 0))  # older than every source: make re-executes every notebook asked for
    notebooks = " ".join(f"notebooks/{n}.py" for n in REBUILT)
    cmd = ["make", "-C", str(ROOT), "--no-print-directory", "figures", f"RESULTS={scratch}", f"NOTEBOOKS={notebooks}"]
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
    ran = {line.split()[1] for line in (done_before_kill + rerun.stdout).splitlines() if line.startswith("ok ")}
    assert ran == set(REBUILT), f"the notebooks executed are not those asked for: {sorted(ran)}"
    assert tree(scratch, temporary=True) == [], "temporary files left after recovery"
    diff = differences(scratch, RESULTS)
    assert diff == [], (
        f"the rebuilt results differ from the committed results/ (run `make figures` and commit results/): {diff}"
    )


def test_the_results_check_names_a_changed_a_new_and_a_left_over_file(tmp_path, capsys):
    # tools/results_current.py, as make test runs it around nbval, on a folder of four files
    import importlib.util

    spec = importlib.util.spec_from_file_location("results_current", ROOT / "tools" / "results_current.py")
    rc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(rc)
    res, state = tmp_path / "results", tmp_path / "state.json"
    for name in ("same.csv", "changed.csv", "left.csv"):
        (res / "tables").mkdir(parents=True, exist_ok=True)
        (res / "tables" / name).write_text(name)
        os.utime(res / "tables" / name, (0, 0))  # written long before, as a checkout's files are
    assert rc.main("snapshot", str(state), str(res)) == 0
    (res / "tables" / "same.csv").write_text("same.csv")  # written again, the same bytes
    (res / "tables" / "changed.csv").write_text("other bytes")
    (res / "figures").mkdir()
    (res / "figures" / "new.png").write_bytes(b"png")
    assert rc.main("check", str(state), str(res)) == 1
    out = capsys.readouterr().out
    assert "differs from the committed bytes: tables/changed.csv" in out
    assert "not committed: figures/new.png" in out
    assert "left over): tables/left.csv" in out
    assert "same.csv" not in out
    # all written again, the same bytes: current
    (res / "figures" / "new.png").unlink()
    for name in ("changed.csv", "left.csv"):
        (res / "tables" / name).write_text(name)
    assert rc.main("check", str(state), str(res)) == 0
