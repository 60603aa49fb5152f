"""Tests for solver.io.run_record: provenance and run.json."""

import datetime as dt
import json
import sys

import numpy as np

from solver.io import RunRecord, git_revision, provenance


def _strict_load(path):
    def reject(token):
        raise AssertionError(f"non-standard JSON constant {token}")
    return json.loads(path.read_text(), parse_constant=reject)


def test_provenance_keys():
    prov = provenance()
    for key in ("python", "platform", "hostname", "versions", "git", "argv", "start_time"):
        assert key in prov, key
    assert prov["python"] == "%d.%d.%d" % sys.version_info[:3]
    for lib in ("numpy", "numba", "h5py"):
        assert isinstance(prov["versions"][lib], str)
    assert prov["versions"]["numpy"] == np.__version__
    assert prov["argv"] == sys.argv
    start = dt.datetime.fromisoformat(prov["start_time"])
    assert start.utcoffset() == dt.timedelta(0)
    if prov["git"] is not None:
        assert len(prov["git"]["revision"]) == 40 and prov["git"]["dirty"] in (True, False)
    json.dumps(prov, allow_nan=False)  # already plain JSON types


def test_git_revision_outside_repo(tmp_path):
    assert git_revision(tmp_path) is None


def test_run_record_status_cycle_strict_json(tmp_path):
    path = tmp_path / "run.json"
    rec = RunRecord(path, {"provenance": provenance(), "config": {"dx": np.float64(0.01)}})
    rec.update(status="running").write()
    assert _strict_load(path)["status"] == "running"
    rec.update(status="completed", max_error=float("nan"),
               energies=np.array([1.0, np.inf]), steps=np.int64(100))
    assert rec.write() == path
    data = _strict_load(path)
    assert data["status"] == "completed" and data["max_error"] is None
    assert data["energies"] == [1.0, None] and data["steps"] == 100
    assert data["config"] == {"dx": 0.01} and "updated" in data
    assert list(data)[:2] == ["provenance", "config"]
    assert [p.name for p in tmp_path.iterdir()] == ["run.json"]


def test_run_record_copies_base(tmp_path):
    base = {"nested": {"a": 1}}
    rec = RunRecord(tmp_path / "run.json", base)
    rec.data["nested"]["a"] = 2
    assert base["nested"]["a"] == 1
