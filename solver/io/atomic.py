"""Atomic file writing.

Every output file of the solver goes through :func:`atomic_path`: the data is
written to a hidden temporary file in the *same directory* as the target
(``.<name>.<random>.tmp``), flushed to disk with ``os.fsync`` and then moved
onto the final name with ``os.replace``.  ``os.replace`` is atomic on POSIX
(and on Windows for files on the same volume), so a reader -- or a restart
after the job was killed -- sees either the complete old file or the complete
new one, never a truncated mixture.  If anything fails before the rename the
temporary file is deleted and a pre-existing final file is left untouched.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import json
import math
import os
import pathlib
import tempfile
from typing import Any, Iterator

import numpy as np

__all__ = ["atomic_path", "write_text_atomic", "write_json_atomic", "to_jsonable"]


def _current_umask() -> int:
    # mkstemp creates files with mode 0600; outputs should get the usual
    # permissions (0666 & ~umask).  Reading the umask requires setting it, so
    # do it once at import time, when no other threads are writing files yet.
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_current_umask()


def _fsync_path(path: pathlib.Path, directory: bool = False) -> None:
    """fsync a file (or directory) by path; directories may not support it."""
    flags = os.O_RDONLY | (getattr(os, "O_DIRECTORY", 0) if directory else 0)
    try:
        fd = os.open(path, flags)
    except OSError:
        if directory:  # e.g. Windows cannot open directories: best effort
            return
        raise
    try:
        os.fsync(fd)
    except OSError:
        if not directory:
            raise
    finally:
        os.close(fd)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[pathlib.Path]:
    """Context manager yielding a temporary path that replaces `path` on success.

    Parameters
    ----------
    path : str or os.PathLike
        Final file name.  Its parent directory must exist.

    Yields
    ------
    pathlib.Path
        Temporary file (already created, empty) in the same directory as
        `path`.  The caller writes to it and must have *closed* it before the
        ``with`` block ends (e.g. an inner ``with open(...)`` or
        ``with h5py.File(...)``).

    Notes
    -----
    On normal exit the temporary file is fsync'ed, renamed onto `path` with
    :func:`os.replace` and the directory entry is fsync'ed.  On any exception
    (including ``KeyboardInterrupt``) the temporary file is removed, the
    exception propagates and an existing `path` is left unchanged.
    """
    final = pathlib.Path(path)
    # Same directory as the target: os.replace is only atomic within one
    # filesystem, and a leading '.' keeps the partial file out of globs.
    fd, tmp_name = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".tmp",
                                    dir=final.parent)
    os.close(fd)
    tmp = pathlib.Path(tmp_name)
    try:
        yield tmp
        os.chmod(tmp, _FILE_MODE)
        _fsync_path(tmp)  # data must be on disk before the rename is
        os.replace(tmp, final)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise
    _fsync_path(final.parent, directory=True)  # make the rename durable


def write_text_atomic(path: str | os.PathLike, text: str,
                      encoding: str = "utf-8") -> pathlib.Path:
    """Write `text` to `path` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    text : str
        Full file content; written verbatim (no newline translation).
    encoding : str, optional
        Text encoding, UTF-8 by default.

    Returns
    -------
    pathlib.Path
        The final path.
    """
    with atomic_path(path) as tmp:
        with open(tmp, "w", encoding=encoding, newline="") as fh:
            fh.write(text)
    return pathlib.Path(path)


def to_jsonable(obj: Any) -> Any:
    """Convert `obj` recursively into plain JSON-compatible Python objects.

    numpy scalars and arrays become Python numbers and (nested) lists,
    tuples become lists, paths become strings, datetimes ISO 8601 strings,
    and non-finite floats (NaN, +-inf) become ``None`` because strict JSON
    has no representation for them.  Dictionary keys are converted to str.

    Parameters
    ----------
    obj : object
        Object to convert.

    Returns
    -------
    object
        A structure of dict/list/str/int/float/bool/None.

    Raises
    ------
    TypeError
        If an object of unsupported type is encountered.
    """
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return to_jsonable(obj.item())
    if isinstance(obj, bool) or obj is None or isinstance(obj, (int, str)):
        return obj
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(to_jsonable(k)): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, os.PathLike):
        return os.fspath(obj)
    if isinstance(obj, (_dt.datetime, _dt.date)):
        return obj.isoformat()
    raise TypeError(f"object of type {type(obj).__name__} is not JSON serialisable")


def write_json_atomic(path: str | os.PathLike, obj: Any) -> pathlib.Path:
    """Write `obj` as strict JSON (indent 2, key order kept) atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    obj : object
        Data; converted with :func:`to_jsonable` first, so numpy types are
        accepted and NaN/inf are written as ``null``.

    Returns
    -------
    pathlib.Path
        The final path.
    """
    # allow_nan=False guarantees the output is parseable by any strict JSON
    # reader; to_jsonable has already replaced every non-finite float.
    text = json.dumps(to_jsonable(obj), indent=2, sort_keys=False,
                      allow_nan=False, ensure_ascii=False)
    return write_text_atomic(path, text + "\n")
