"""Missing, truncated and foreign HDF5 snapshots: ``solver.io.read_snapshot``/``snapshot_info`` raise
SnapshotError naming the file, ``load_run`` a RunDataError, and ``shipwave extract`` exits 2 with one
paragraph before writing anything."""
from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from hostile_util import run_main
from shipwave.extract.run_data import RunDataError, load_run
from solver.io import SnapshotWriter, read_snapshot
from solver.io.snapshot import SnapshotError, snapshot_info


def _fields(n, seed=0):
    rng = np.random.default_rng(seed)
    return {"position": rng.random((n, 3)), "velocity": rng.random((n, 3)), "density": 1000 + rng.random(n),
            "pressure": rng.random(n), "id": np.arange(n, dtype=np.int64), "kind": np.zeros(n, np.int8)}


@pytest.fixture
def run_dir(tmp_path):
    """A minimal completed run folder: run.json and three snapshots of 50 particles."""
    d = tmp_path / "run"
    w = SnapshotWriter(d)
    for k in range(3):
        w.write(k * 10, 0.1 * k, _fields(50, k))
    rec = {"status": "completed", "error": None,
           "scene": {"name": "t", "dx": 0.01, "h": 0.0133, "rho0": 1000.0, "kernel": "gaussian"},
           "scene_config": {"name": "t", "domain": {"min": [0, 0, 0], "max": [1, 1, 1]}, "walls": []}}
    (d / "run.json").write_text(json.dumps(rec))
    return d


def _snap(run_dir, k):
    return run_dir / "snapshots" / f"particles_{k * 10:08d}.h5"


def _foreign(path):
    with h5py.File(path, "w") as h:
        h["data"] = np.arange(10.0)
    return path


def _without(path, field):
    with h5py.File(path, "a") as h:
        del h[field]
    return path


def _attr(path, **attrs):
    with h5py.File(path, "a") as h:
        for k, v in attrs.items():
            h.attrs[k] = v
    return path


def _truncate(path, keep=0.5):
    data = path.read_bytes()
    path.write_bytes(data[: int(len(data) * keep)])
    return path


DAMAGE = {
    "missing": (lambda p: (p.unlink(), p)[-1], "does not exist"),
    "folder": (lambda p: (p.unlink(), p.mkdir(), p)[-1], "is not a file"),
    "empty": (lambda p: (p.write_bytes(b""), p)[-1], "not a readable HDF5 file (0 bytes"),
    "truncated_half": (lambda p: _truncate(p, 0.5), "truncated"),
    "truncated_header": (lambda p: _truncate(p, 0.01), "truncated"),
    "text": (lambda p: (p.write_text("position,velocity\n1,2\n"), p)[-1], "not a readable HDF5 file"),
    "random_bytes": (lambda p: (p.write_bytes(np.random.default_rng(1).bytes(5000)), p)[-1], "not a readable HDF5"),
    "foreign_hdf5": (_foreign, "not a shipwave snapshot"),
    "no_pressure": (lambda p: _without(p, "pressure"), "no 'pressure' dataset"),
    "nan_time": (lambda p: _attr(p, time=np.nan), "bad 'time' attribute"),
    "negative_step": (lambda p: _attr(p, step=-3), "bad 'step' attribute"),
    "wrong_count": (lambda p: _attr(p, n_particles=7), "a snapshot of 7 particles"),
}


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_reader_names_the_file(run_dir, damage):
    fn, phrase = DAMAGE[damage]
    p = fn(_snap(run_dir, 1))
    for reader in (read_snapshot, snapshot_info):
        with pytest.raises(SnapshotError) as info:
            reader(p)
        msg = str(info.value)
        assert msg.startswith(f"{p}: ") and phrase in msg and "Fix:" in msg and "\n" not in msg, msg


def test_good_snapshots_still_read(run_dir):
    s = read_snapshot(_snap(run_dir, 2))
    assert s["time"] == pytest.approx(0.2) and s["step"] == 20 and s["position"].shape == (50, 3)
    assert snapshot_info(_snap(run_dir, 2)) == (pytest.approx(0.2), 20, 50)
    assert len(load_run(run_dir).snapshots) == 3


@pytest.mark.parametrize("damage", [d for d in DAMAGE if d not in ("missing", "folder")])
def test_load_run_refuses_a_damaged_snapshot_naming_it(run_dir, damage):
    fn, phrase = DAMAGE[damage]
    p = fn(_snap(run_dir, 1))
    with pytest.raises(RunDataError) as info:
        load_run(run_dir)
    assert str(p) in str(info.value) and phrase in str(info.value)


@pytest.mark.parametrize("record, phrase", [
    ("[1, 2]", "not a run record"),
    ('{"status": "completed", "scene": {"dx": "fine", "h": 1, "rho0": 1, "kernel": "gaussian"}, '
     '"scene_config": {}}', "scene.dx is 'fine'"),
    ('{"status": "completed", "scene": {"dx": -1, "h": 1, "rho0": 1, "kernel": "gaussian"}, '
     '"scene_config": {}}', "scene.dx is -1"),
    ('{"status": "completed", "scene": [], "scene_config": {}}', "missing from the record"),
    ("{not json", "not valid JSON"),
    (b"\xff\xfe\x00garbage", "not valid JSON"),
])
def test_load_run_refuses_a_damaged_record(run_dir, record, phrase):
    rj = run_dir / "run.json"
    rj.write_bytes(record if isinstance(record, bytes) else record.encode())
    with pytest.raises(RunDataError) as info:
        load_run(run_dir)
    assert str(rj) in str(info.value) and phrase in str(info.value), str(info.value)


def test_extract_cli_exits_2_on_a_truncated_snapshot_and_writes_nothing(run_dir, tmp_path):
    _truncate(_snap(run_dir, 2), 0.3)
    out = tmp_path / "products"
    code, stdout, err = run_main(["extract", run_dir, "--out", out])
    assert code == 2, (stdout, err)
    assert err.startswith("shipwave extract: ") and err.count("\n") == 1 and "Traceback" not in err, err
    assert str(_snap(run_dir, 2)) in err and "truncated" in err and "Fix:" in err
    assert not out.exists()


def test_extract_cli_exits_2_on_a_foreign_snapshot_and_on_no_snapshots(run_dir, tmp_path):
    _foreign(_snap(run_dir, 0))
    code, _, err = run_main(["extract", run_dir, "--out", tmp_path / "o1"])
    assert code == 2 and "not a shipwave snapshot" in err and str(_snap(run_dir, 0)) in err, err
    for k in range(3):
        _snap(run_dir, k).unlink()
    code, _, err = run_main(["extract", run_dir, "--out", tmp_path / "o2"])
    assert code == 2 and "no particle snapshots" in err, err
    assert not (tmp_path / "o1").exists() and not (tmp_path / "o2").exists()
