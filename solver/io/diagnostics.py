"""Time-series diagnostics (energies, forces, wave probes, ...) as CSV.

:class:`DiagnosticsWriter` keeps the table in memory and every
:meth:`~DiagnosticsWriter.flush` rewrites the *whole* file atomically, so the
CSV on disk is always complete and parseable, even if the run is killed.
Rows appended since the last flush are lost in that case; call ``flush`` at
a sensible cadence (e.g. with every snapshot) rather than after every row.

File format::

    # units: s,,J          <- optional, one entry per column (may be empty)
    time,step,kinetic
    0.0,0,1.5
    ...

Integers are written as such, floats with ``%.17g`` (round-trip exact; a
``.0`` is appended when the result looks like an integer so the column stays
floating point on reading), NaN/inf as ``nan``/``inf``.
"""

from __future__ import annotations

import math
import os
import pathlib
import re

import numpy as np

from .atomic import write_text_atomic

__all__ = ["DiagnosticsWriter", "read_diagnostics"]

_BAD_NAME = re.compile(r"[,\n\r\"]|^\s*#|^\s*$|^\s|\s$")
_BAD_UNIT = re.compile(r"[,\n\r]")
_INT_RE = re.compile(r"^[+-]?\d+$")


def _format(column: str, value) -> str:
    if isinstance(value, (bool, np.bool_)):
        return str(int(value))
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"column {column!r}: value {value!r} is not a number") from None
    text = "%.17g" % x
    if math.isfinite(x) and not any(c in text for c in ".e"):
        text += ".0"  # keep float columns float on reading (1.0 -> "1.0" not "1")
    return text


class DiagnosticsWriter:
    """Accumulate rows of scalar diagnostics and write them as a CSV table.

    Parameters
    ----------
    path : str or os.PathLike
        Output CSV file; its directory must exist.  An existing file is
        replaced on the first :meth:`flush`.
    columns : list of str
        Column names, in file order.  Must be unique and must not contain
        commas, quotes or newlines.
    units : dict of str to str, optional
        Units per column, written as a ``# units:`` comment line.  Keys must
        be columns; columns without an entry get an empty unit.

    Notes
    -----
    Usable as a context manager; leaving the block calls :meth:`close`.
    """

    def __init__(self, path: str | os.PathLike, columns: list[str],
                 units: dict[str, str] | None = None):
        columns = list(columns)
        if not columns:
            raise ValueError("at least one column is required")
        for c in columns:
            if not isinstance(c, str) or _BAD_NAME.search(c):
                raise ValueError(f"invalid column name {c!r}")
        if len(set(columns)) != len(columns):
            raise ValueError(f"duplicate column names in {columns}")
        units = dict(units or {})
        unknown = sorted(set(units) - set(columns))
        if unknown:
            raise KeyError(f"units given for unknown column(s): {', '.join(unknown)}")
        for c, u in units.items():
            if not isinstance(u, str) or _BAD_UNIT.search(u):
                raise ValueError(f"invalid unit {u!r} for column {c!r}")
        self.path = pathlib.Path(path)
        self.columns = columns
        self.units = units
        self._rows: list[list[str]] = []
        self._closed = False

    def __len__(self) -> int:
        return len(self._rows)

    def append(self, row: dict) -> None:
        """Add one row.

        Parameters
        ----------
        row : dict
            Exactly one numeric value per column.

        Raises
        ------
        KeyError
            If a column is missing or `row` has a key that is not a column
            (the message names them).
        TypeError
            If a value is not a number.
        """
        if self._closed:
            raise ValueError(f"{self.path}: writer is closed")
        missing = [c for c in self.columns if c not in row]
        if missing:
            raise KeyError(f"missing column(s) in row: {', '.join(missing)}")
        unknown = [str(k) for k in row if k not in self.columns]
        if unknown:
            raise KeyError(f"unknown column(s) in row: {', '.join(unknown)}")
        # Format now: the row is validated immediately and later mutation of
        # caller-owned objects cannot change what was recorded.
        self._rows.append([_format(c, row[c]) for c in self.columns])

    def flush(self) -> pathlib.Path:
        """Write the whole table to :attr:`path` atomically and return the path."""
        lines = []
        if self.units:
            lines.append("# units: " + ",".join(self.units.get(c, "") for c in self.columns))
        lines.append(",".join(self.columns))
        lines.extend(",".join(r) for r in self._rows)
        return write_text_atomic(self.path, "\n".join(lines) + "\n")

    @property
    def rows(self) -> list[list[str]]:
        """The table's rows as written (formatted cells), e.g. for a checkpoint."""
        return [list(r) for r in self._rows]

    def resume(self, rows: list[list[str]]) -> None:
        """Continue the table from ``rows`` (a checkpoint's :attr:`rows`); the file is rewritten
        with them at the next :meth:`flush`, whatever it holds now (or if it was deleted)."""
        bad = [r for r in rows if len(r) != len(self.columns)]
        if bad:
            raise ValueError(f"{self.path}: a resumed row has {len(bad[0])} cells for {len(self.columns)} columns")
        self._rows = [[str(c) for c in r] for r in rows]

    def close(self) -> None:
        """Flush and refuse further appends; calling it again is harmless."""
        if not self._closed:
            self.flush()
            self._closed = True

    def __enter__(self) -> "DiagnosticsWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def read_diagnostics(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Read a CSV written by :class:`DiagnosticsWriter`.

    Parameters
    ----------
    path : str or os.PathLike
        CSV file.

    Returns
    -------
    dict of str to numpy.ndarray
        One 1-D array per column, in file order: int64 if every entry is an
        integer literal, float64 otherwise (also for an empty table).
    """
    with open(path, encoding="utf-8") as fh:
        lines = [ln.rstrip("\r\n") for ln in fh]
    lines = [ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise ValueError(f"{path}: no header line")
    columns = lines[0].split(",")
    cells = [ln.split(",") for ln in lines[1:]]
    for i, r in enumerate(cells):
        if len(r) != len(columns):
            raise ValueError(f"{path}: data row {i + 1} has {len(r)} fields, "
                             f"expected {len(columns)}")
    out: dict[str, np.ndarray] = {}
    for j, name in enumerate(columns):
        values = [r[j] for r in cells]
        if values and all(_INT_RE.match(v) for v in values):
            out[name] = np.array([int(v) for v in values], dtype=np.int64)
        else:
            out[name] = np.array([float(v) for v in values], dtype=np.float64)
    return out
