"""Results are written atomically: a failed or killed save never leaves half a file."""

from pathlib import Path

import pytest


def test_a_failed_save_leaves_the_old_file_and_no_temporary(tmp_path):
    from bearingmodel.plotting import TMP_PREFIX, _write_atomically

    (tmp_path / "t.csv").write_text("old")

    def broken(tmp):
        Path(tmp).write_text("half")
        raise RuntimeError("killed mid-write")

    with pytest.raises(RuntimeError):
        _write_atomically(tmp_path, "t.csv", broken)
    assert (tmp_path / "t.csv").read_text() == "old"
    assert not list(tmp_path.glob(f"{TMP_PREFIX}*"))
    (tmp_path / f"{TMP_PREFIX}t.csv-leftover").write_text("from a SIGKILLed run")
    _write_atomically(tmp_path, "t.csv", lambda tmp: Path(tmp).write_text("new"))
    assert (tmp_path / "t.csv").read_text() == "new" and not list(tmp_path.glob(f"{TMP_PREFIX}*"))
