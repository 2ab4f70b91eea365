"""The tables shipped inside the package: ``bearings.csv``, ``rigs.csv``, ``records.csv``.

They are package data (``bearingmodel/tables/``), found through ``importlib.resources``, so
that an installed package reads them wherever it is installed.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

#: The packaged tables, by name.
TABLES = ("bearings.csv", "rigs.csv", "records.csv")


def table_path(name: str) -> Path:
    """The path of the packaged table ``name``.

    Parameters
    ----------
    name : str
        One of ``TABLES``: ``"bearings.csv"``, ``"rigs.csv"``, ``"records.csv"``.

    Returns
    -------
    pathlib.Path
        Where the installed package keeps it.

    Raises
    ------
    ValueError
        If ``name`` is not a packaged table.

    Examples
    --------
    >>> from bearingmodel.io import table_path
    >>> table_path("bearings.csv").name
    'bearings.csv'
    """
    if name not in TABLES:
        raise ValueError(f"name = {name!r} is not a packaged table (allowed: {', '.join(TABLES)})")
    return Path(str(files("bearingmodel") / "tables" / name))


def display_path(path) -> str:
    """``path`` as error messages show it, without a folder particular to one computer.

    A packaged table is shown as ``bearingmodel/tables/<name>``; another file relative to the
    working directory if it lies below it, else by its name.

    Parameters
    ----------
    path : str or os.PathLike
        A file.

    Returns
    -------
    str
        The path to show.

    Examples
    --------
    >>> from bearingmodel.io import display_path, table_path
    >>> display_path(table_path("rigs.csv"))
    'bearingmodel/tables/rigs.csv'
    >>> display_path("/somewhere/else/my_bearings.csv")
    'my_bearings.csv'
    """
    p = Path(path).resolve()
    packaged = Path(str(files("bearingmodel"))).resolve()
    for base, prefix in ((packaged, "bearingmodel/"), (Path.cwd().resolve(), "")):
        try:
            return prefix + p.relative_to(base).as_posix()
        except ValueError:
            continue
    return p.name
