"""Checkpoint/restart under ``mpiexec``: one file with every rank's part and the slab cuts.

Restarted on as many ranks, a run ends bit-identical to the uninterrupted one (every snapshot array,
diagnostics.csv, probes.csv); restarted on another rank count -- or a serial checkpoint on two ranks --
it agrees per particle id to 1e-12 of the state's scale (summation order differs, nothing else).
"""
import shutil

import h5py
import numpy as np

from mpi_testing import REPO, run_mpi
from solver.checkpoint import checkpoint_paths, read_checkpoint

SHIPWAVE = ["python", "-m", "shipwave.cli"]
DAM = REPO / "config" / "cases" / "dam_break_quasi2d.yaml"
DAM_ARGS = ["--scale", "2", "--t-end", "0.12", "--checkpoint-interval", "0.04", "--quiet", "--threads", "1"]
SHIP = REPO / "config" / "cases" / "wigley_fn0.316.yaml"
SHIP_ARGS = ["--scale", "4", "--t-end", "0.3", "--checkpoint-interval", "0.1", "--quiet", "--threads", "1",
             "--set", "packing={iterations: 8}", "--set", "run.snapshot_interval=0.1",
             "--set", "run.diagnostics_interval=0.02",
             "--set", "probes=[{name: G1, quantity: height, position: [0.3, 0.2, 0.0]}, "
                      "{name: P1, quantity: pressure, position: [0.05, 0.02, -0.03]}]"]


def _run(ranks, args, timeout=400):
    r = run_mpi(ranks, [*SHIPWAVE, *args], timeout=timeout)
    assert r.returncode == 0, r.stderr
    return r


def _from_older(ref, out):
    shutil.copytree(ref, out)
    paths = checkpoint_paths(out)
    assert len(paths) == 2
    paths[-1].unlink()
    return read_checkpoint(paths[0])


def _snapshots(d):
    return sorted(p.name for p in (d / "snapshots").glob("particles_*.h5"))


def _restart(ref, out, ranks):
    """``ref`` copied to ``out`` without its newest checkpoint, restarted there on ``ranks`` ranks."""
    _from_older(ref, out)
    _run(ranks, ["run", "--restart", out, "--quiet", "--threads", "1"])
    return out


def _bit_identical(a, b):
    assert _snapshots(a) == _snapshots(b) and len(_snapshots(a)) >= 3
    for name in _snapshots(a):
        with h5py.File(a / "snapshots" / name) as fa, h5py.File(b / "snapshots" / name) as fb:
            for k, ds in fa.items():
                if isinstance(ds, h5py.Dataset):
                    assert np.array_equal(ds[()], fb[k][()]), (name, k)
    for table in ("diagnostics.csv", "probes.csv"):
        if (a / table).exists():
            assert (a / table).read_bytes() == (b / table).read_bytes(), table


def _agree(a, b, tol=1e-12):
    """Every snapshot of ``b`` holds ``a``'s particles (by id) within ``tol`` of the state's scale."""
    assert _snapshots(a) == _snapshots(b)
    worst = 0.0
    for name in _snapshots(a):
        with h5py.File(a / "snapshots" / name) as fa, h5py.File(b / "snapshots" / name) as fb:
            ia, ib = np.argsort(fa["id"][()]), np.argsort(fb["id"][()])
            assert np.array_equal(fa["id"][()][ia], fb["id"][()][ib]), name
            for k in ("position", "velocity", "density"):
                x, y = fa[k][()][ia], fb[k][()][ib]
                scale = max(np.abs(x).max(), 1e-300)
                worst = max(worst, float(np.abs(x - y).max() / scale))
    assert worst <= tol, worst
    return worst


def test_dam_break_restart_on_two_ranks_is_bit_identical_and_on_one_agrees(tmp_path):
    ref = tmp_path / "ref2"
    _run(2, ["run", DAM, "--out", ref, *DAM_ARGS])
    t, step, state, run = read_checkpoint(checkpoint_paths(ref)[-1])
    assert len(state["ranks"]) == 2 and run["ranks"] == 2
    assert sum(p["fluid"]["@component"]["x"].shape[0] for p in state["ranks"]) == 400
    _bit_identical(ref, _restart(ref, tmp_path / "same", 2))
    _agree(ref, _restart(ref, tmp_path / "one", 1))


def test_serial_checkpoint_continues_on_two_ranks(tmp_path):
    ref = tmp_path / "ref1"
    _run(1, ["run", DAM, "--out", ref, *DAM_ARGS])
    _agree(ref, _restart(ref, tmp_path / "two", 2))


def test_ship_scene_with_probes_restart_on_two_ranks_is_bit_identical(tmp_path):
    ref = tmp_path / "ship2"
    _run(2, ["run", SHIP, "--out", ref, *SHIP_ARGS])
    _bit_identical(ref, _restart(ref, tmp_path / "same", 2))
