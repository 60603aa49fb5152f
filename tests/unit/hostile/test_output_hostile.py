"""Output folders that cannot be written or fill up: a clear message and exit 2, and no half-written
file (every writer goes through solver.io.atomic).  Root ignores permissions, so "not writable" is a
path in /proc or under a regular file; "full" is os.fsync / a write raising ENOSPC."""
from __future__ import annotations

import errno
import json
import os

import numpy as np
import pytest

from hostile_util import run_main
from solver.io import SnapshotWriter, write_json_atomic, write_text_atomic


def _enospc(*a, **k):
    raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))


def _fields(n):
    return {"position": np.zeros((n, 3)), "velocity": np.zeros((n, 3)), "density": np.ones(n),
            "pressure": np.zeros(n), "id": np.arange(n), "kind": np.zeros(n, np.int8)}


def _names(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


def test_a_full_disk_during_snapshots_leaves_the_previous_files_whole(tmp_path, monkeypatch):
    w = SnapshotWriter(tmp_path)
    first = w.write(0, 0.0, _fields(20))
    before, xdmf = first.read_bytes(), (tmp_path / "particles.xdmf").read_bytes()
    monkeypatch.setattr(os, "fsync", _enospc)
    with pytest.raises(OSError) as info:
        w.write(5, 0.5, _fields(20))
    assert info.value.errno == errno.ENOSPC
    assert first.read_bytes() == before and (tmp_path / "particles.xdmf").read_bytes() == xdmf
    assert _names(tmp_path) == ["particles.xdmf", "snapshots", "snapshots/particles_00000000.h5"]


@pytest.mark.parametrize("writer", [lambda p: write_json_atomic(p, {"a": 1}), lambda p: write_text_atomic(p, "x" * 10**5)])
def test_a_full_disk_never_leaves_a_partial_text_file(tmp_path, monkeypatch, writer):
    target = tmp_path / "run.json"
    target.write_text(json.dumps({"status": "running"}))
    monkeypatch.setattr(os, "fsync", _enospc)  # the data is in the temporary file, the disk refuses it
    with pytest.raises(OSError):
        writer(target)
    assert json.loads(target.read_text()) == {"status": "running"} and _names(tmp_path) == ["run.json"]


def _run_dir(tmp_path):
    d = tmp_path / "run"
    SnapshotWriter(d).write(0, 0.0, _fields(10))
    (d / "run.json").write_text(json.dumps({
        "status": "completed", "scene": {"dx": 0.01, "h": 0.0133, "rho0": 1000.0, "kernel": "gaussian"},
        "scene_config": {"name": "t"}}))
    return d


@pytest.mark.parametrize("where", ["/proc/shipwave_extract_out", "FILE/products"])
def test_extract_out_that_cannot_be_created(tmp_path, where):
    (tmp_path / "FILE").write_text("a regular file")
    out = where.replace("FILE", str(tmp_path / "FILE"))
    code, _, err = run_main(["extract", _run_dir(tmp_path), "--out", out])
    assert code == 2 and err.startswith("shipwave extract: --out") and "Fix:" in err and "Traceback" not in err, err
    assert err.count("\n") == 1 and not os.path.exists(out)


@pytest.mark.parametrize("where", ["/proc/shipwave_run_out", "/sys/shipwave_run_out"])
def test_run_out_on_a_virtual_file_system_exits_2_before_the_run(tmp_path, where):
    from hostile_util import CASE

    code, _, err = run_main(["run", CASE, "--out", where, "--scale", "2", "--quiet"])
    assert code == 2 and "option '--out'" in err and where in err and "Traceback" not in err, err
    assert not os.path.exists(where)
