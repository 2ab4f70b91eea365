"""Measured vibration records (CWRU, MFPT): registry, verified download, loading.

The packaged records table (``bearingmodel/tables/records.csv``) names every record the project
uses, with its SHA-256, sampling rate, shaft speed, fault and load, and the official source it is
fetched from. Raw files are never committed.

Where a file comes from, in order:

1. ``$BEARINGMODEL_DATA_MIRROR``, a local folder laid out like the registry's ``file`` column
   (``cwru/130.mat``, ``mfpt/...``); CI and offline users set it. The file is read in place.
2. Otherwise the cache, ``$BEARINGMODEL_DATA_CACHE`` or pooch's cache folder for ``bearingmodel``; a file
   missing there is downloaded from its ``url`` with pooch, which writes to a temporary name and
   keeps the file only if its checksum matches.

Every file is checked against its SHA-256 before it is read; a file that does not match is never
used, and the error names the file, the expected checksum and what to do.

Quirks handled: CWRU 97.mat is sampled at 48 kHz (not 12 kHz, Smith & Randall 2015 Table A1; the
rate comes from the registry, the CWRU files do not store it); MFPT's ``sr`` is uint16 or int32 and
its ``load`` a string or a uint16 (cast here); MathWorks' added FTF variable is wrong and unused.
Signals are accelerations in g, returned in m/s^2 (1 g = 9.80665 m/s^2).
"""

from __future__ import annotations

import csv
import hashlib
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..constants import G
from .tables import display_path, table_path

#: The environment variable of a local mirror of the records (module docstring).
MIRROR_ENV = "BEARINGMODEL_DATA_MIRROR"
#: The environment variable of the download cache (:func:`~bearingmodel.io.records.cache_dir`).
CACHE_ENV = "BEARINGMODEL_DATA_CACHE"


class DataError(RuntimeError):
    """A record is missing, corrupt or cannot be fetched.

    The message names the file, the expected checksum and what to do.

    See Also
    --------
    bearingmodel.io.records.fetch : Raises it.

    Examples
    --------
    >>> from bearingmodel.io import DataError
    >>> issubclass(DataError, RuntimeError)
    True
    """


@dataclass(frozen=True)
class Record:
    """One measured record: ``signal`` [m/s^2] sampled at ``fs`` [Hz], shaft at ``shaft_hz``.

    Parameters
    ----------
    name : str
        The record's name in the records table (:func:`~bearingmodel.io.records.registry`).
    signal : numpy.ndarray
        The acceleration, 1-D [m/s^2].
    fs : float
        The sample rate [Hz].
    shaft_hz : float
        The shaft rate [Hz] (CWRU: the file's RPM, else the table's; MFPT: the file's rate).
    units : str, optional
        The signal's units (default ``"m/s^2"``).
    meta : dict, optional
        The record's row of the records table.

    See Also
    --------
    bearingmodel.io.records.load_record : Makes one.

    Examples
    --------
    >>> import numpy as np
    >>> from bearingmodel.io import Record
    >>> rec = Record("synthetic", np.zeros(24000), fs=12000.0, shaft_hz=29.93)
    >>> print(f"{rec.duration:.1f}", rec.units)
    2.0 m/s^2
    """

    name: str
    signal: np.ndarray
    fs: float
    shaft_hz: float
    units: str = "m/s^2"
    meta: dict = field(default_factory=dict)

    @property
    def duration(self) -> float:
        """The record's duration [s]."""
        return self.signal.size / self.fs


def registry(path: Path | None = None) -> dict[str, dict[str, str]]:
    """The rows of the records table (the packaged one, or ``path``) by record name.

    Parameters
    ----------
    path : pathlib.Path, optional
        A records table of the same columns (default: the packaged ``records.csv``).

    Returns
    -------
    dict
        ``{name: row}``, each row a dict of the table's columns (strings): ``dataset``, ``file``,
        ``sha256``, ``samples``, ``fs_hz``, ``shaft_rpm``, ``fault``, ``load``, ``channel``, ``url``,
        ...

    Examples
    --------
    >>> from bearingmodel.io import registry
    >>> row = registry()["cwru_130"]
    >>> print(row["dataset"], row["file"], row["fs_hz"], row["fault"], row["channel"])
    CWRU cwru/130.mat 12000 outer race X130_DE_time
    >>> print(registry()["cwru_97"]["fs_hz"])
    48000
    """
    with open(path or table_path("records.csv"), newline="", encoding="utf-8") as fh:
        return {row["name"]: row for row in csv.DictReader(fh)}


def _entry(name: str) -> dict[str, str]:
    reg = registry()
    if name not in reg:
        raise ValueError(
            f"record name = {name!r} is not in the records table (bearingmodel/tables/records.csv); allowed: {sorted(reg)}"
        )
    return reg[name]


def sha256(path: Path) -> str:
    """The SHA-256 of the file at ``path``, read a MiB at a time.

    Parameters
    ----------
    path : pathlib.Path
        The file.

    Returns
    -------
    str
        The hexadecimal digest.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from bearingmodel.io.records import sha256
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     _ = (Path(tmp) / "empty").write_bytes(b"")
    ...     print(sha256(Path(tmp) / "empty")[:16])
    e3b0c44298fc1c14
    """
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _verify(path: Path, entry: dict[str, str], where: str) -> Path:
    got = sha256(path)
    if got != entry["sha256"]:
        raise DataError(
            f"{where} file {display_path(path) if where != 'mirror' else '$' + MIRROR_ENV + '/' + entry['file']} "
            f"does not match its checksum: expected sha256 {entry['sha256']}, got {got}. "
            f"It was not used. Replace it with the original from {entry['url']} (or delete it so that it is "
            "downloaded again), then rerun."
        )
    return path


def cache_dir() -> Path:
    """Where downloaded records are kept: ``$BEARINGMODEL_DATA_CACHE``, else pooch's cache folder.

    Returns
    -------
    pathlib.Path
        The cache folder (not created here).

    Examples
    --------
    >>> import os
    >>> from bearingmodel.io import cache_dir
    >>> before = os.environ.get("BEARINGMODEL_DATA_CACHE")
    >>> os.environ["BEARINGMODEL_DATA_CACHE"] = "/tmp/records"
    >>> cache_dir().as_posix()
    '/tmp/records'
    >>> if before is None:
    ...     del os.environ["BEARINGMODEL_DATA_CACHE"]
    ... else:
    ...     os.environ["BEARINGMODEL_DATA_CACHE"] = before
    """
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    import pooch

    return Path(pooch.os_cache("bearingmodel"))


def fetch(name: str) -> Path:
    """Path to the verified file of record ``name`` (mirror, cache, or a fresh download).

    The order of the module docstring: the mirror ``$BEARINGMODEL_DATA_MIRROR`` if set (read in
    place), else the cache (:func:`~bearingmodel.io.records.cache_dir`), else a download with pooch
    into the cache. A corrupt cache entry is deleted and fetched again; a file that does not match
    its SHA-256 is never used.

    Parameters
    ----------
    name : str
        The record's name in the records table (:func:`~bearingmodel.io.records.registry`).

    Returns
    -------
    pathlib.Path
        The verified file.

    Raises
    ------
    ValueError
        If ``name`` is not in the records table.
    DataError
        If the file is missing from the mirror, does not match its checksum, the cache cannot be
        written, or the download fails.

    Examples
    --------
    >>> from bearingmodel.io import fetch
    >>> fetch("cwru_130").name  # doctest: +SKIP
    '130.mat'

    A mirror that lacks the file is refused by name, without the network:

    >>> import os, tempfile
    >>> from bearingmodel.io import DataError
    >>> before = os.environ.get("BEARINGMODEL_DATA_MIRROR")
    >>> with tempfile.TemporaryDirectory() as mirror:
    ...     os.environ["BEARINGMODEL_DATA_MIRROR"] = mirror
    ...     try:
    ...         fetch("cwru_130")
    ...     except DataError as err:
    ...         print(str(err)[:44])
    cwru/130.mat is missing from the mirror $BEA
    >>> if before is None:
    ...     del os.environ["BEARINGMODEL_DATA_MIRROR"]
    ... else:
    ...     os.environ["BEARINGMODEL_DATA_MIRROR"] = before
    """
    entry = _entry(name)
    mirror = os.environ.get(MIRROR_ENV)
    if mirror:
        path = Path(mirror) / entry["file"]
        if not path.is_file():
            raise DataError(
                f"{entry['file']} is missing from the mirror ${MIRROR_ENV} (expected sha256 "
                f"{entry['sha256']}). Put the file there (source: {entry['url']}), or unset {MIRROR_ENV} to "
                "download it into the cache."
            )
        return _verify(path, entry, "mirror")
    target_dir = cache_dir() / Path(entry["file"]).parent
    target = target_dir / Path(entry["file"]).name
    if target.is_file():
        if sha256(target) == entry["sha256"]:
            return target
        target.unlink()  # a corrupt cache entry is never used; fetch it again below
    try:
        target_dir.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise DataError(
            f"cannot create the data cache {target_dir} ({type(err).__name__}); set {CACHE_ENV} to a writable "
            f"folder or {MIRROR_ENV} to a mirror"
        ) from err
    if not os.access(target_dir, os.W_OK):
        raise DataError(
            f"the data cache {target_dir} is not writable; set {CACHE_ENV} to a writable folder "
            f"or {MIRROR_ENV} to a mirror"
        )
    import pooch

    try:
        pooch.retrieve(
            entry["url"], known_hash=f"sha256:{entry['sha256']}", fname=target.name, path=target_dir, progressbar=False
        )
    except ValueError as err:  # pooch: checksum mismatch of the download (the file is not kept)
        raise DataError(
            f"the download of {entry['file']} from {entry['url']} does not match its checksum "
            f"(expected sha256 {entry['sha256']}): {err}"
        ) from err
    except Exception as err:  # network errors of every kind
        raise DataError(
            f"could not download {entry['file']} from {entry['url']} ({type(err).__name__}: {err}). "
            f"Work offline with {MIRROR_ENV} pointing at a folder with {entry['file']}, or place the file "
            f"(sha256 {entry['sha256']}) in {target_dir}."
        ) from err
    return _verify(target, entry, "downloaded")


def load_record(name: str, channel: str | None = None) -> Record:
    """Load record ``name``: the drive-end (CWRU) or the only (MFPT) acceleration, in m/s^2.

    The file is fetched and verified (:func:`~bearingmodel.io.records.fetch`) and read with
    scipy.io.loadmat. The sample rate is the records table's (CWRU files do not store it; MFPT's own
    ``sr`` must agree); the shaft rate is the CWRU file's RPM variable (else the table's) or MFPT's
    ``rate``. The signal, in g in the files, is returned in m/s^2
    (:data:`bearingmodel.constants.G`).

    Parameters
    ----------
    name : str
        The record's name in the records table (:func:`~bearingmodel.io.records.registry`).
    channel : str, optional
        A CWRU record's variable (default: the table's ``channel``, the drive-end accelerometer).

    Returns
    -------
    Record
        The record, its table row in ``meta``.

    Raises
    ------
    ValueError
        If ``name`` is not in the records table.
    DataError
        If the file cannot be fetched, lacks the channel, disagrees with the table (sample rate,
        number of samples) or holds NaN or infinite samples.

    Examples
    --------
    >>> from bearingmodel.io import load_record
    >>> rec = load_record("cwru_130")  # doctest: +SKIP
    >>> print(rec.fs, rec.signal.size)  # doctest: +SKIP
    12000.0 121991
    """
    from scipy.io import loadmat

    entry = _entry(name)
    path = fetch(name)
    mat = loadmat(path)
    fs = float(entry["fs_hz"])
    if entry["dataset"] == "CWRU":
        var = channel or entry["channel"]
        if var not in mat:
            raise DataError(
                f"{entry['file']} has no variable {var!r}; it has {sorted(k for k in mat if not k.startswith('__'))}"
            )
        x = np.asarray(mat[var], float).ravel()
        rpm_vars = [k for k in mat if k.endswith("RPM")]
        rpm = float(np.asarray(mat[rpm_vars[0]]).ravel()[0]) if rpm_vars else float(entry["shaft_rpm"])
        shaft_hz = rpm / 60.0
    else:
        b = mat["bearing"][0, 0]
        x = np.asarray(b["gs"], float).ravel()
        fs_file = float(np.asarray(b["sr"]).astype(np.int64).ravel()[0])
        if not math.isclose(fs_file, fs):
            raise DataError(f"{entry['file']} says sr = {fs_file:g} Hz, the registry {fs:g} Hz")
        shaft_hz = float(np.asarray(b["rate"]).astype(float).ravel()[0])
    if x.size != int(entry["samples"]):
        raise DataError(f"{entry['file']} has {x.size} samples, the registry says {entry['samples']}")
    if not np.all(np.isfinite(x)):
        raise DataError(f"{entry['file']} holds NaN or infinite samples")
    return Record(name=name, signal=x * G, fs=fs, shaft_hz=shaft_hz, meta=dict(entry))
