"""Run provenance and the ``run.json`` record of a simulation.

:func:`provenance` collects what is needed to reproduce or trace a result:
interpreter, host, library versions, source revision and command line.
:class:`RunRecord` keeps a dict and rewrites ``run.json`` atomically on every
:meth:`~RunRecord.write`, so a run can record ``status="running"`` at start
and ``"completed"``/``"failed"`` at the end; a job killed in between leaves
a valid file whose status is still ``"running"`` (and whose ``updated``
timestamp shows when it was last alive).
"""

from __future__ import annotations

import copy
import datetime as _dt
import importlib.metadata
import os
import pathlib
import platform
import socket
import subprocess
import sys
from typing import Any

from .atomic import write_json_atomic

__all__ = ["provenance", "git_revision", "RunRecord", "utc_now"]

# The source tree whose revision is recorded: the directory that contains
# the ``solver`` package (the repository root in a checkout).
_SOURCE_ROOT = pathlib.Path(__file__).resolve().parents[2]


def utc_now() -> str:
    """Current time as an ISO 8601 string in UTC, e.g. ``2025-01-31T12:00:00+00:00``."""
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _version(dist: str) -> str | None:
    # importlib.metadata reads the installed distribution's metadata without
    # importing the package (mpi4py import would initialise MPI).
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        return None


def _git(args: list[str], cwd: pathlib.Path) -> str | None:
    env = dict(os.environ, GIT_OPTIONAL_LOCKS="0", LC_ALL="C")  # no index.lock races
    try:
        res = subprocess.run(["git", *args], cwd=cwd, env=env, capture_output=True,
                             text=True, timeout=20, check=False)
    except (OSError, subprocess.SubprocessError):
        return None
    return res.stdout if res.returncode == 0 else None


def git_revision(root: str | os.PathLike | None = None) -> dict | None:
    """Git revision of the source working tree.

    Parameters
    ----------
    root : str or os.PathLike, optional
        Directory inside the working tree; default: the parent directory of
        the ``solver`` package.

    Returns
    -------
    dict or None
        ``{"revision": <40-hex HEAD>, "dirty": bool}`` where ``dirty`` means
        ``git status --porcelain`` reported modified or untracked files;
        None if git is missing, `root` is not in a repository, or the
        package is an installed copy (site-packages) rather than a checkout.
    """
    root = pathlib.Path(root) if root is not None else _SOURCE_ROOT
    if root is _SOURCE_ROOT and {"site-packages", "dist-packages"} & set(root.parts):
        return None  # an installed copy; an enclosing repo would be a lie
    head = _git(["rev-parse", "HEAD"], root)
    if head is None:
        return None
    status = _git(["status", "--porcelain"], root)
    return {"revision": head.strip(),
            "dirty": None if status is None else bool(status.strip())}


def cpu_model() -> str | None:
    """The processor's model name (``/proc/cpuinfo``; ``platform.processor()`` elsewhere): the machines a
    benchmark or a run may land on differ (AVX-512 Xeon, AVX2-only EPYC), so records carry it."""
    try:
        with open("/proc/cpuinfo") as fh:
            return next(ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor() or None


def cpu_vector_flags() -> list[str]:
    """The processor's vector-instruction flags (``avx*``, ``fma``, ``sse4*`` of ``/proc/cpuinfo``; empty
    elsewhere): whether AVX-512 is there decides which code the compiler can emit."""
    try:
        with open("/proc/cpuinfo") as fh:
            flags = next(ln.split(":", 1)[1].split() for ln in fh if ln.startswith("flags"))
    except (OSError, StopIteration):
        return []
    return sorted(f for f in flags if f.startswith(("avx", "fma", "sse4")))


def compiled_code_target() -> str:
    """The instruction set numba compiles for: ``NUMBA_CPU_NAME`` when set (e.g. ``haswell``: AVX2 code on
    any newer processor), else the host's CPU name as LLVM knows it (``native (...)``); with ``", scalar
    loops"`` appended when LLVM's loop vectoriser is off (``NUMBA_LOOP_VECTORIZE=0``)."""
    import os

    name = os.environ.get("NUMBA_CPU_NAME")
    if not name:
        try:
            from llvmlite import binding

            name = f"native ({binding.get_host_cpu_name()})"
        except Exception:  # noqa: BLE001 - a record field, never a reason to fail
            name = "native"
    from numba.core import config

    return name if config.LOOP_VECTORIZE else name + ", scalar loops"


def provenance() -> dict[str, Any]:
    """Describe the current process for the run record.

    Returns
    -------
    dict
        Keys: ``python`` (version), ``python_executable``, ``platform``, ``cpu`` (:func:`cpu_model`),
        ``hostname``, ``pid``, ``cwd``, ``versions`` (dict with ``numpy``,
        ``numba``, ``h5py`` and -- only if installed -- ``mpi4py``),
        ``git`` (see :func:`git_revision`, may be None), ``argv`` (list)
        and ``start_time`` (ISO 8601, UTC).
    """
    versions = {name: _version(name) for name in ("numpy", "numba", "h5py")}
    mpi = _version("mpi4py")
    if mpi is not None:
        versions["mpi4py"] = mpi
    return {
        "python": platform.python_version(),
        "python_executable": sys.executable,
        "platform": platform.platform(),
        "cpu": cpu_model(),
        "hostname": socket.gethostname(),
        "pid": os.getpid(),
        "cwd": os.getcwd(),
        "versions": versions,
        "git": git_revision(),
        "argv": list(sys.argv),
        "start_time": utc_now(),
    }


class RunRecord:
    """A JSON run record (``run.json``) that is rewritten atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file, typically ``out_dir/run.json``.
    base : dict, optional
        Initial content (deep-copied), e.g. ``{"provenance": provenance(),
        "config": cfg}``.

    Examples
    --------
    >>> rec = RunRecord(out / "run.json", {"provenance": provenance()})
    >>> rec.update(status="running").write()
    >>> ...
    >>> rec.update(status="completed", end_time=utc_now()).write()
    """

    def __init__(self, path: str | os.PathLike, base: dict | None = None):
        self.path = pathlib.Path(path)
        self.data: dict[str, Any] = copy.deepcopy(dict(base or {}))

    def update(self, **fields: Any) -> "RunRecord":
        """Set top-level fields (replacing existing ones); returns self for chaining."""
        self.data.update(fields)
        return self

    def write(self) -> pathlib.Path:
        """Write the record atomically as strict JSON and return the path.

        An ``updated`` field with the current UTC time is set first.  NaN and
        infinities are written as ``null``; numpy values are converted.
        """
        self.data["updated"] = utc_now()
        return write_json_atomic(self.path, self.data)
