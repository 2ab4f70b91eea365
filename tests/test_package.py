"""The package stands alone: a built wheel holds its tables and works outside the clone, and the
README's checked example prints what the README shows."""

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import readme_example  # noqa: E402


@pytest.fixture(scope="module")
def unpacked_wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    # setuptools stages the wheel in build/lib and build/bdist.*, and never removes a file there that
    # the source no longer has: start from none, so the wheel holds exactly what src/ holds
    for stale in [ROOT / "build" / "lib", *(ROOT / "build").glob("bdist.*")]:
        shutil.rmtree(stale, ignore_errors=True)
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--quiet",
            "--no-deps",
            "--no-build-isolation",
            "-w",
            str(out),
            str(ROOT),
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = out.glob("bearingmodel-*.whl")
    site = out / "site"
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
        z.extractall(site)
    return site, names


def test_wheel_ships_the_tables_and_no_studies(unpacked_wheel):
    _, names = unpacked_wheel
    for table in ("bearings.csv", "rigs.csv", "records.csv"):
        assert f"bearingmodel/tables/{table}" in names
    assert not [n for n in names if n.startswith("studies/") or "/studies/" in n]


def test_wheel_works_outside_the_clone(unpacked_wheel, tmp_path):
    site, _ = unpacked_wheel
    code = (
        "import bearingmodel as bm, bearingmodel.io as io\n"
        "print(bm.__file__)\n"
        "print(io.table_path('rigs.csv'))\n"
        "rig = bm.load_rig()\n"
        "print(rig.name, rig.bearing.name, rig.bearing.n_balls)\n"
        "print(sorted(io.registry())[:2])\n"
    )
    env = dict(os.environ, PYTHONPATH=str(site))
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    module, table, rig, records = done.stdout.splitlines()
    assert Path(module).is_relative_to(site) and Path(table).is_relative_to(site)
    assert rig == "kulkarni2014 SKF6205 9"  # the paper's rig (Table 1): 9 balls
    assert records.startswith("['")


def test_readme_example_prints_what_the_readme_shows():
    code, shown = readme_example.example((ROOT / "README.md").read_text(encoding="utf-8"))
    assert readme_example.run(code) == shown
