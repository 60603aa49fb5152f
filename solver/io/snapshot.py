"""Particle snapshots: one HDF5 file per output step plus an XDMF index.

Layout of an output directory::

    out_dir/particles.xdmf                  # XDMF 3 temporal collection
    out_dir/snapshots/particles_00000100.h5 # one file per snapshot

Each HDF5 file holds one dataset per particle field at the root, the root
attributes ``time``, ``step`` and ``n_particles``, and an auxiliary group
``/xdmf`` with the vertex connectivity (``0..N-1``) that ParaView's XDMF 3
reader needs to turn the points into renderable vertex cells.  The XDMF file
refers to the HDF5 files by paths relative to itself, so the folder can be
moved or copied as a whole.  Both kinds of file are written atomically.
"""

from __future__ import annotations

import math
import os
import pathlib
import re
from typing import NamedTuple

import h5py
import numpy as np

from .atomic import atomic_path
from .xdmf import CONNECTIVITY, GridSpec, write_xdmf

__all__ = ["SnapshotWriter", "SnapshotEntry", "read_snapshot", "snapshot_info", "SnapshotError", "REQUIRED_FIELDS"]

#: Mandatory fields and the dtype and trailing shape they are stored with.
REQUIRED_FIELDS = {
    "position": (np.float64, (3,)), "velocity": (np.float64, (3,)),
    "density": (np.float64, ()), "pressure": (np.float64, ()),
    "id": (np.int64, ()), "kind": (np.int8, ()),
}
_COMPRESS_ABOVE = 10_000  # elements; small arrays are not worth the CPU time
_NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_RESERVED = {"time", "step", "xdmf"}  # read_snapshot keys / auxiliary group


class SnapshotEntry(NamedTuple):
    """One written snapshot: output step, simulated time, HDF5 file path."""
    step: int
    time: float
    path: pathlib.Path


def _check_field(name: str, value, n: int) -> np.ndarray:
    """Validate one field and return it with its storage dtype."""
    arr = np.asarray(value)
    if name in REQUIRED_FIELDS:
        dtype, trailing = REQUIRED_FIELDS[name]
        dtype = np.dtype(dtype)
        if arr.shape != (n, *trailing):
            raise ValueError(f"field {name!r}: shape {arr.shape}, expected {(n, *trailing)}")
        if not np.can_cast(arr.dtype, dtype, "same_kind"):
            raise TypeError(f"field {name!r}: dtype {arr.dtype} cannot be stored as {dtype}")
        out = arr.astype(dtype, copy=False)
        if dtype.kind in "iu" and not np.array_equal(out, arr):
            raise ValueError(f"field {name!r}: values do not fit in {dtype}")
        return out
    if not _NAME_RE.match(name) or name in _RESERVED:
        raise ValueError(f"invalid extra field name {name!r}")
    numeric = arr.dtype.kind in "iu" or (arr.dtype.kind == "f" and arr.itemsize in (4, 8))
    if not numeric or arr.shape not in ((n,), (n, 3)):  # XDMF knows no float16/bool
        raise ValueError(f"extra field {name!r}: need a float32/64 or integer (N,) or "
                         f"(N, 3) array, got {arr.dtype} {arr.shape} with N={n}")
    return arr


class SnapshotWriter:
    """Write particle snapshots (HDF5) and keep an XDMF time-series index.

    Parameters
    ----------
    out_dir : str or os.PathLike
        Run output directory; created if needed.  Snapshots go to
        ``out_dir/snapshots/``, the index to ``out_dir/{prefix}.xdmf``.
    prefix : str, optional
        File name prefix, ``"particles"`` by default.

    Notes
    -----
    A new writer always starts a fresh index: an ``{prefix}.xdmf`` left by an
    earlier run in the same directory is overwritten by the first
    :meth:`write` and will list only this run's snapshots.  Old ``.h5``
    files are not deleted (except those overwritten because they have the
    same step number).
    """

    def __init__(self, out_dir: str | os.PathLike, prefix: str = "particles"):
        if not _NAME_RE.match(prefix):
            raise ValueError(f"invalid prefix {prefix!r}")
        self.out_dir = pathlib.Path(out_dir)
        self.prefix = prefix
        self.snapshot_dir = self.out_dir / "snapshots"
        self.snapshot_dir.mkdir(parents=True, exist_ok=True)
        self.xdmf_path = self.out_dir / f"{prefix}.xdmf"
        self.snapshots: list[SnapshotEntry] = []
        # step -> (n_particles, [(name, dtype, n_components)]) for the index
        self._layouts: dict[int, tuple[int, list[tuple[str, np.dtype, int]]]] = {}
        self._last_good: pathlib.Path | None = None

    @property
    def last_good(self) -> pathlib.Path | None:
        """Path of the most recently completed snapshot (None before the first)."""
        return self._last_good

    def write(self, step: int, time: float, fields: dict) -> pathlib.Path:
        """Write one snapshot and rewrite the XDMF index.

        Parameters
        ----------
        step : int
            Non-negative output/time-step number (used in the file name).
        time : float
            Simulated time, must be finite.
        fields : dict of str to array_like
            ``position`` (N,3) and ``velocity`` (N,3) float64, ``density``
            and ``pressure`` (N,) float64, ``id`` (N,) int64, ``kind`` (N,)
            int8 (0 = fluid); any extra numeric (N,) or (N,3) arrays.

        Returns
        -------
        pathlib.Path
            The snapshot file ``out_dir/snapshots/{prefix}_{step:08d}.h5``.
            Writing the same step again replaces that snapshot.
        """
        if isinstance(step, bool) or not isinstance(step, (int, np.integer)) or step < 0 \
                or not math.isfinite(time):
            raise ValueError(f"need integer step >= 0 and finite time, got {step!r}, {time!r}")
        step, time = int(step), float(time)
        missing = [k for k in REQUIRED_FIELDS if k not in fields]
        if missing:
            raise KeyError(f"missing required field(s): {', '.join(missing)}")
        shape = np.shape(fields["position"])
        n = int(shape[0]) if shape else -1  # -1: _check_field reports the bad shape
        arrays = {k: _check_field(k, v, n) for k, v in fields.items()}

        path = self.snapshot_dir / f"{self.prefix}_{step:08d}.h5"
        with atomic_path(path) as tmp:
            with h5py.File(tmp, "w") as h5:
                h5.attrs["time"] = np.float64(time)
                h5.attrs["step"] = np.int64(step)
                h5.attrs["n_particles"] = np.int64(n)
                for name, arr in arrays.items():
                    _create(h5, name, arr)
                # Vertex cells for the XDMF topology (see xdmf.py); always
                # compressed since a 0..N-1 ramp shrinks to almost nothing.
                _create(h5, CONNECTIVITY, np.arange(n, dtype=np.int64), force=True)

        # In place, so references to .snapshots held by callers stay current.
        self.snapshots[:] = sorted([e for e in self.snapshots if e.step != step]
                                   + [SnapshotEntry(step, time, path)], key=lambda e: e.step)
        self._layouts[step] = (n, [(k, a.dtype, 1 if a.ndim == 1 else a.shape[1])
                                   for k, a in arrays.items()])
        self._last_good = path
        write_xdmf(self.xdmf_path, self.prefix,
                   [GridSpec(e.time, f"step_{e.step:08d}", e.path, *self._layouts[e.step])
                    for e in self.snapshots])
        return path


def _create(h5: h5py.File, name: str, arr: np.ndarray, force: bool = False) -> None:
    if force or arr.size > _COMPRESS_ABOVE:
        # Level 1 + shuffle: most of the size gain of gzip at a fraction of
        # the cost of higher levels; shuffle groups bytes of equal weight.
        h5.create_dataset(name, data=arr, compression="gzip", compression_opts=1,
                          shuffle=True)
    else:
        h5.create_dataset(name, data=arr)


class SnapshotError(ValueError):
    """A file that is not a readable snapshot of :class:`SnapshotWriter`: missing, truncated, foreign
    HDF5, or missing a field.  ``str(err)`` names the file, what is wrong and the fix."""

    def __init__(self, path, problem: str, fix: str = "re-run the case (the snapshot is damaged or not "
                 "one written by 'shipwave run')"):
        self.path = pathlib.Path(path)
        super().__init__(f"{path}: {problem}. Fix: {fix}.")


def _open(path) -> h5py.File:
    p = pathlib.Path(path)
    if not p.is_file():
        raise SnapshotError(p, "does not exist" if not p.exists() else "is not a file",
                            "give the path of a snapshot file snapshots/particles_<step>.h5 of a run folder")
    try:
        return h5py.File(p, "r")
    except OSError as exc:
        size = p.stat().st_size
        raise SnapshotError(p, f"is not a readable HDF5 file ({size} bytes; truncated, or not HDF5: "
                            f"{' '.join(str(exc).split())})") from None


def _check_layout(h5: h5py.File, path) -> tuple[float, int, int]:
    """(time, step, n_particles) of an open snapshot whose attributes and required fields are in order."""
    try:
        time, step, n = (np.asarray(h5.attrs[k]) for k in ("time", "step", "n_particles"))
    except KeyError as exc:
        raise SnapshotError(path, f"is an HDF5 file but not a shipwave snapshot (no root attribute {exc})") from None
    if time.shape != () or time.dtype.kind not in "fiu" or not math.isfinite(float(time)):
        raise SnapshotError(path, f"has a bad 'time' attribute ({time!r}): need a finite number")
    for name, v in (("step", step), ("n_particles", n)):
        if v.shape != () or v.dtype.kind not in "iu" or int(v) < 0:
            raise SnapshotError(path, f"has a bad '{name}' attribute ({v!r}): need a whole number >= 0")
    n = int(n)
    for name, (dtype, trailing) in REQUIRED_FIELDS.items():
        ds = h5.get(name)
        if not isinstance(ds, h5py.Dataset):
            raise SnapshotError(path, f"has no '{name}' dataset (a snapshot holds {', '.join(REQUIRED_FIELDS)})")
        if ds.shape != (n, *trailing) or ds.dtype.kind != np.dtype(dtype).kind:
            raise SnapshotError(path, f"dataset '{name}' is {ds.dtype} {ds.shape}; a snapshot of {n} particles "
                                      f"has {np.dtype(dtype)} {(n, *trailing)}")
    return float(time), int(step), n


def snapshot_info(path: str | os.PathLike) -> tuple[float, int, int]:
    """``(time, step, n_particles)`` of a snapshot, reading only its metadata; raises
    :class:`SnapshotError` if it is missing, truncated, foreign or lacks a required field."""
    with _open(path) as h5:
        return _check_layout(h5, path)


def read_snapshot(path: str | os.PathLike) -> dict:
    """Read a snapshot written by :class:`SnapshotWriter`.

    Parameters
    ----------
    path : str or os.PathLike
        HDF5 snapshot file.

    Returns
    -------
    dict
        Every root dataset as a numpy array (dtype as stored), plus
        ``"time"`` (float) and ``"step"`` (int).  The auxiliary ``/xdmf``
        group is not returned.

    Raises
    ------
    SnapshotError
        The file is missing, truncated, not HDF5, not a snapshot (no time/step/n_particles
        attributes), lacks a required field or has one of the wrong shape, or its data cannot
        be read (damaged); the message names the file.
    """
    out: dict = {}
    with _open(path) as h5:
        time, step, _ = _check_layout(h5, path)
        try:
            for name, obj in h5.items():
                if isinstance(obj, h5py.Dataset):
                    out[name] = obj[()]
        except (OSError, RuntimeError) as exc:  # a damaged chunk or filter pipeline
            raise SnapshotError(path, f"its data cannot be read ({' '.join(str(exc).split())})") from None
        out["time"] = time
        out["step"] = step
    return out
