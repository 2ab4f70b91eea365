"""A killed `make figures` leaves only complete files, and the next run recovers and rebuilds the
same bytes; and the results check of `make test` (tools/results_current.py) finds what it should.

The rebuild runs on a few short notebooks (REBUILT), on a copy of results/: two `make figures`
runs, of which the first is killed when one notebook is done and the others are still running:
* interrupted runs: after the SIGKILL (no clean-up) every file in the results folder must be
  complete: identical to the committed version, since a rebuild gives the same bytes (old and new
  versions coincide);
* recovery: a second `make figures` finishes the work;
* the rebuilt folder, executed notebooks included, must equal the committed results/ file for file.
That every notebook's figures, tables and models are current is checked without a second
execution: in `make test` nbval re-executes every notebook into a copy of results/, and
tools/results_current.py requires the copy to equal results/. `make reproducible` rebuilds
everything twice from clean.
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
#: The notebooks rebuilt: four short ones (6-15 s each here), so that with two cores or more some
#: are still running when the first is done; every other result is left as the copy holds it.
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
    assert ran <= set(REBUILT), f"notebooks executed that were not asked for: {sorted(ran - set(REBUILT))}"
    # each asked for was executed again (its copy dated 1970 above; "ok" may be lost to the kill)
    assert all((scratch / "notebooks" / f"{n}.ipynb").stat().st_mtime > 0 for n in REBUILT)
    assert tree(scratch, temporary=True) == [], "temporary files left after recovery"
    diff = differences(scratch, RESULTS)
    assert diff == [], (
        f"the rebuilt results differ from the committed results/ (run `make figures` and commit results/): {diff}"
    )


def test_the_results_check_names_a_changed_a_new_a_deleted_and_a_left_over_file(tmp_path, capsys):
    # tools/results_current.py as make test runs it around nbval: prepare the copy, let the
    # "notebooks" write into it, check it against results/, which is never written
    import importlib.util

    spec = importlib.util.spec_from_file_location("results_current", ROOT / "tools" / "results_current.py")
    rc = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(rc)
    res, copy = tmp_path / "results", tmp_path / "copy"
    names = ("same.csv", "changed.csv", "left.csv", "deleted.csv")
    (res / "tables").mkdir(parents=True)
    (res / "notebooks").mkdir()
    for name in names:
        (res / "tables" / name).write_text(name)
    (res / "notebooks" / "01.ipynb").write_text("{}")  # not a notebook's output: not copied, not checked
    (res / "tables" / ".tmp-x.csv").write_text("a killed save")  # hidden: not a result
    assert rc.main("prepare", str(copy), str(res)) == 0
    assert sorted(p.name for p in copy.rglob("*") if p.is_file()) == sorted(names)

    def write(name, text):  # as save_table does: a new file moved into place
        tmp = copy / "tables" / f".tmp-{name}"
        tmp.write_text(text)
        os.replace(tmp, copy / "tables" / name)

    write("same.csv", "same.csv")  # the same bytes again
    write("changed.csv", "other bytes")
    (copy / "tables" / "deleted.csv").unlink()
    (copy / "figures").mkdir()
    (copy / "figures" / "new.png").write_bytes(b"png")
    assert rc.main("check", str(copy), str(res)) == 1
    out = capsys.readouterr().out
    assert "differs from what the notebook writes now: tables/changed.csv" in out
    assert "not in results/: figures/new.png" in out
    assert "left over): tables/left.csv" in out
    assert "deleted by a notebook: tables/deleted.csv" in out
    assert "same.csv" not in out and "ipynb" not in out and ".tmp-" not in out
    assert (res / "tables" / "changed.csv").read_text() == "changed.csv", "results/ was written"
    # every file written again with the bytes results/ holds: current
    (copy / "figures" / "new.png").unlink()
    for name in names[1:]:
        write(name, name)
    assert rc.main("check", str(copy), str(res)) == 0
    assert "all 4 result files" in capsys.readouterr().out
