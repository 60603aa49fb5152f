"""Checkpoints: the full state of a run at a step boundary, written atomically, read back for a restart.

A checkpoint is one HDF5 file ``<out>/checkpoints/checkpoint_<step>.h5``:

* root attributes ``format`` (``"shipwave-checkpoint"``), ``version``, ``time`` [s], ``step``;
* ``/state``: every array of the state as a dataset (path = the component's name, e.g.
  ``simulation/fluid/x``, ``open/inflow/xi``), and the attribute ``json`` holding the rest (the
  scalars, counters and small dicts, with ``{"@array": path}`` where an array belongs) -- JSON
  keeps float64 exact (``repr`` round-trips);
* ``/run``: the attribute ``json`` with what the driver needs to rebuild the scene (the scene
  file, scale and overrides, the configuration's digest) and the outputs' positions (diagnostics
  rows written, snapshots listed, probe rows).

**What makes a restart bit-identical.**  The state is taken at the top of a loop iteration, after
that time's diagnostics and snapshot and before the callbacks (probes) and the step; the neighbour
table is not stored but rebuilt: the uninterrupted run rebuilds it (sort by cell included) at the
step after each checkpoint, exactly as the restarted run must at its first step, and both sort the
same particles in the same stored order.  Every other piece of mutable state belongs to a
component that names it in ``CHECKPOINT_STATE`` (the buffers, the id allocator, the flux meter,
...); :func:`capture` and :func:`restore` walk those names, so a new component with state lists
its fields once, next to the code that changes them.

The newest two checkpoints are kept; a file is complete or absent (atomic rename), so a job
killed at any moment loses at most one checkpoint interval.
"""
from __future__ import annotations

import copy
import json
import math
import pathlib

import h5py
import numpy as np

from .io.atomic import atomic_path

FORMAT = "shipwave-checkpoint"
VERSION = 1
KEEP = 2  #: checkpoints kept in the folder (the newest two: one may be the one being replaced)

__all__ = ["CheckpointError", "capture", "restore", "merge_rank_states", "write_checkpoint", "read_checkpoint", "latest_checkpoint",
           "checkpoint_paths", "Checkpointer", "FORMAT", "VERSION", "KEEP"]


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: missing, truncated, foreign or of another version.
    ``str(err)`` names the file, what is wrong and the fix."""

    def __init__(self, path, problem: str, fix: str):
        self.path = pathlib.Path(path)
        self.problem, self.fix = problem, fix
        super().__init__(f"{path}: {problem}. Fix: {fix}.")


# ---------------------------------------------------------------------------- components
def capture(obj) -> dict:
    """The state of ``obj``: its ``CHECKPOINT_STATE`` fields, recursively for fields that are
    components themselves (arrays copied, dicts and tuples of plain values kept)."""
    out = {}
    for name in type(obj).CHECKPOINT_STATE:
        value = getattr(obj, name)
        if hasattr(type(value), "CHECKPOINT_STATE"):
            out[name] = {"@component": capture(value)}
        elif isinstance(value, np.ndarray):
            out[name] = value.copy()
        else:
            out[name] = _plain(value, f"{type(obj).__name__}.{name}")
    return out


def restore(obj, state: dict) -> None:
    """Set ``obj``'s ``CHECKPOINT_STATE`` fields from :func:`capture`'s dict (components in place), then
    call its ``after_restore()`` when it has one (e.g. to bring a field of an older checkpoint's form
    up to date, once)."""
    for name in type(obj).CHECKPOINT_STATE:
        value = state[name]
        if isinstance(value, dict) and "@component" in value:
            restore(getattr(obj, name), value["@component"])
        elif isinstance(value, np.ndarray):
            setattr(obj, name, np.ascontiguousarray(value))
        else:
            old = getattr(obj, name)
            if isinstance(old, tuple) and isinstance(value, list):
                value = tuple(value)
            elif isinstance(old, dict) and isinstance(value, dict):  # e.g. timers: keys of this driver kept
                value = {**old, **value}
            setattr(obj, name, value)
    hook = getattr(obj, "after_restore", None)
    if hook is not None:
        hook()


def _plain(value, where):
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _plain(v, where) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v, where) for v in value]
    raise TypeError(f"checkpoint: {where} is a {type(value).__name__}, not a plain value, array or component")


# ---------------------------------------------------------------------------- file format
def _split(state, prefix, arrays):
    """JSON-able copy of ``state`` with its arrays moved into ``arrays`` (path -> array)."""
    if isinstance(state, np.ndarray):
        arrays[prefix] = state
        return {"@array": prefix}
    if isinstance(state, dict):
        return {k: _split(v, f"{prefix}/{k}" if prefix else k, arrays) for k, v in state.items()}
    if isinstance(state, (list, tuple)):
        return [_split(v, f"{prefix}/{i}", arrays) for i, v in enumerate(state)]
    return state


def _join(tree, group):
    if isinstance(tree, dict):
        if set(tree) == {"@array"}:
            return group[tree["@array"]][()]
        return {k: _join(v, group) for k, v in tree.items()}
    if isinstance(tree, list):
        return [_join(v, group) for v in tree]
    return tree


def write_checkpoint(path, time: float, step: int, state: dict, run: dict) -> pathlib.Path:
    """Write one checkpoint file atomically (see the module docstring for the layout)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {}
    tree = _split(state, "", arrays)
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as h5:
            h5.attrs["format"] = FORMAT
            h5.attrs["version"] = np.int64(VERSION)
            h5.attrs["time"] = np.float64(time)
            h5.attrs["step"] = np.int64(step)
            g = h5.create_group("state")
            for name, a in arrays.items():
                g.create_dataset(name, data=a)
            g.attrs["json"] = json.dumps(tree, allow_nan=True)
            h5.create_group("run").attrs["json"] = json.dumps(run, allow_nan=True)
    return path


_FIX_READ = ("restart from an earlier checkpoint of the folder (delete this file), or re-run the case "
             "from the start without --restart")


def read_checkpoint(path) -> tuple[float, int, dict, dict]:
    """``(time, step, state, run)`` of a checkpoint; raises :class:`CheckpointError` for a missing,
    truncated, foreign or other-version file."""
    p = pathlib.Path(path)
    if not p.is_file():
        raise CheckpointError(p, "does not exist", "give a run folder written with --checkpoint-interval")
    try:
        h5 = h5py.File(p, "r")
    except OSError as exc:
        raise CheckpointError(p, f"is not a readable HDF5 file ({p.stat().st_size} bytes: truncated or not HDF5; "
                              f"{' '.join(str(exc).split())})", _FIX_READ) from None
    with h5:
        fmt = h5.attrs.get("format")
        if isinstance(fmt, bytes):
            fmt = fmt.decode()
        if fmt != FORMAT:
            raise CheckpointError(p, "is an HDF5 file but not a shipwave checkpoint (no format attribute "
                                  f"{FORMAT!r})", _FIX_READ)
        version = int(h5.attrs.get("version", -1))
        if version != VERSION:
            raise CheckpointError(p, f"is a checkpoint of format version {version}; this shipwave reads version "
                                  f"{VERSION}", "restart with the shipwave version that wrote it, or re-run the case")
        try:
            time, step = float(h5.attrs["time"]), int(h5.attrs["step"])
            state = _join(json.loads(h5["state"].attrs["json"]), h5["state"])
            run = json.loads(h5["run"].attrs["json"])
        except (KeyError, OSError, RuntimeError, ValueError, TypeError) as exc:
            raise CheckpointError(p, f"is damaged or incomplete ({type(exc).__name__}: "
                                  f"{' '.join(str(exc).split())})", _FIX_READ) from None
    if not math.isfinite(time) or step < 0:
        raise CheckpointError(p, f"has a bad time {time!r} or step {step!r}", _FIX_READ)
    return time, step, state, run


def checkpoint_paths(out_dir) -> list[pathlib.Path]:
    """The checkpoint files of a run folder, oldest first (by step in the name)."""
    d = pathlib.Path(out_dir) / "checkpoints"
    return sorted(d.glob("checkpoint_*.h5")) if d.is_dir() else []


def latest_checkpoint(out_dir, warn=None):
    """``(path, time, step, state, run)`` of the newest usable checkpoint of ``out_dir``; a damaged
    newest file is reported through ``warn(message)`` and the previous one used.  Raises
    :class:`CheckpointError` when the folder has none usable."""
    paths = checkpoint_paths(out_dir)
    if not paths:
        raise CheckpointError(pathlib.Path(out_dir) / "checkpoints", "holds no checkpoint",
                              "restart only a run started with --checkpoint-interval DT that reached its first "
                              "checkpoint; otherwise run the case again")
    errors = []
    for p in reversed(paths):
        try:
            return (p, *read_checkpoint(p))
        except CheckpointError as exc:
            errors.append(exc)
            if warn is not None:
                warn(f"{exc} Trying the previous checkpoint.")
    raise errors[-1]


class Checkpointer:
    """Write a checkpoint every ``interval`` simulated seconds into ``out_dir/checkpoints`` (the newest
    :data:`KEEP` kept).  ``due(time)`` says whether one is due; ``write`` takes the state and the run
    information from the caller (the time loop)."""

    def __init__(self, out_dir, interval: float | None, next_time: float | None = None):
        if interval is not None and not (interval > 0 and math.isfinite(interval)):
            raise ValueError(f"checkpoint interval must be a finite time > 0 s or None (got {interval!r})")
        self.dir = pathlib.Path(out_dir) / "checkpoints" if out_dir is not None else None  # None: schedule only
        self.interval = None if interval is None else float(interval)  # None: on demand (a stop signal) only
        self.next_time = math.inf if interval is None else (float(interval) if next_time is None else float(next_time))
        self.written = 0

    def due(self, time: float, eps: float) -> bool:
        return time >= self.next_time - eps

    def advance_past(self, time: float) -> None:
        """The next checkpoint time: the first multiple of the interval after ``time``."""
        while self.interval is not None and self.next_time <= time + 1e-12 * max(1.0, abs(time)):
            self.next_time += self.interval

    def write(self, time: float, step: int, state: dict, run: dict) -> pathlib.Path:
        path = write_checkpoint(self.dir / f"checkpoint_{step:08d}.h5", time, step, state, run)
        self.written += 1
        self.advance_past(time)
        for old in checkpoint_paths(self.dir.parent)[:-KEEP]:
            old.unlink(missing_ok=True)
        return path


def merge_rank_states(parts, rank_sums, first=True):
    """One state from the parts the ranks of a distributed run wrote (each rank's :func:`capture`): the
    particles of all ranks (ordered by id), the per-rank counters ``rank_sums`` (paths into the state)
    summed on the ``first`` rank and zero elsewhere, the rest (time, step, schedule, the replicated
    buffers) from rank 0's part."""
    out = copy.deepcopy(parts[0])
    fluids = [p["fluid"]["@component"] for p in parts]
    ids = np.concatenate([f["id"] for f in fluids])
    order = np.argsort(ids, kind="stable")
    out["fluid"]["@component"] = {k: np.concatenate([f[k] for f in fluids])[order] for k in fluids[0]}
    for path in rank_sums:
        total = None
        for p in parts:
            node = p
            for key in path:
                node = node[key]["@component"] if isinstance(node[key], dict) and "@component" in node[key] else node[key]
            total = copy.deepcopy(node) if total is None else _add(total, node)
        _set_path(out, path, total if first else _zero(total))
    return out


def _add(a, b):
    if isinstance(a, dict):
        return {k: _add(a[k], b[k]) for k in a}
    return a + b


def _zero(a):
    if isinstance(a, dict):
        return {k: _zero(v) for k, v in a.items()}
    return type(a)(0)


def _set_path(state, path, value):
    node = state
    for key in path[:-1]:
        node = node[key]["@component"] if isinstance(node[key], dict) and "@component" in node[key] else node[key]
    node[path[-1]] = value
