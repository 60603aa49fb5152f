"""An open channel under ``mpiexec``: inflow, outflow and damping on slabs give the serial run.

``config/cases/open_channel_ci.yaml`` for 0.3 s (one flow-through: every particle of the initial fill
has crossed the outlet or been replaced from the inflow buffer) on 1 rank (the serial code path), 2
and 3 ranks.  Every snapshot must hold the same particle ids with the same kinds (fluid, buffer) and
positions to 1e-10 relative, and the open-channel diagnostics (counts, masses through the inlet and
outlet, the damped count) must be the serial ones: each converted or deleted particle counted once
over the ranks.  The ranks' counts shift as the flow moves through (rebalancing) and particles cross
the slab borders (migration): both must have happened, or the test would not test them.  Both
outflow modes: the hydrostatic one (imposed state) and the free one (the fluid's state extrapolated
into the rows through one reduction of each rank's Shepard sums).
"""
import json
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from mpi_testing import REPO, run_mpi

SCENE = REPO / "config" / "cases" / "open_channel_ci.yaml"
SHIPWAVE = [sys.executable, "-m", "shipwave.cli"]
RUN = ["run", SCENE, "--t-end", "0.3", "--threads", "1", "--quiet", "--set", "run.snapshot_interval=0.1"]
OPEN_COLUMNS = ("n_fluid", "n_inflow_buffer", "n_outflow_buffer", "created", "deleted", "entered", "left",
                "backflow", "n_damped")


def _snapshots(out: Path):
    snaps = []
    for f in sorted((out / "snapshots").glob("particles_*.h5")):
        with h5py.File(f) as h:
            o = np.argsort(h["id"][:], kind="stable")
            snaps.append({"time": float(h.attrs["time"]), **{k: h[k][:][o] for k in ("id", "kind", "position")}})
    return snaps


def _diagnostics(out: Path):
    return np.genfromtxt(out / "diagnostics.csv", delimiter=",", names=True, skip_header=1)


def _same_snapshots(serial_dir: Path, par_dir: Path):
    """The two runs' snapshots hold the same particles (ids, kinds) at positions equal to 1e-10 relative;
    returns the serial run's snapshots."""
    serial, par = _snapshots(serial_dir), _snapshots(par_dir)
    assert len(serial) == len(par) == 4
    for a, b in zip(serial, par):
        assert a["time"] == b["time"]
        assert np.array_equal(a["id"], b["id"]) and np.array_equal(a["kind"], b["kind"]), a["time"]
        d = np.abs(a["position"] - b["position"]).max() / np.abs(a["position"]).max()
        assert d < 1e-10, (a["time"], d)
    return serial


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("open_mpi")
    out = {}
    for n in (1, 2, 3):
        out[n] = base / f"r{n}"
        r = run_mpi(n, [*SHIPWAVE, *RUN, "--out", out[n]], timeout=300)
        assert r.returncode == 0, f"{n} ranks: {r.stdout}\n{r.stderr}"
    return out


@pytest.mark.parametrize("ranks", [2, 3])
def test_open_channel_on_ranks_is_the_serial_run(runs, ranks):
    serial = _same_snapshots(runs[1], runs[ranks])
    # the flow went through: the last snapshot's fluid ids are not those of the first
    assert not np.isin(serial[-1]["id"][serial[-1]["kind"] == 0], serial[0]["id"]).all()
    d1, d2 = _diagnostics(runs[1]), _diagnostics(runs[ranks])
    assert d1.shape == d2.shape
    for col in OPEN_COLUMNS:
        np.testing.assert_array_equal(d2[col], d1[col], err_msg=col)
    for col in ("mass_in", "mass_out", "mass", "total_energy"):
        np.testing.assert_allclose(d2[col], d1[col], rtol=1e-10, atol=1e-14, err_msg=col)
    assert d1["entered"][-1] > 0 and d1["left"][-1] > 0 and d1["created"][-1] > 0 and d1["deleted"][-1] > 0
    par_rec = json.loads((runs[ranks] / "run.json").read_text())["parallel"]
    assert par_rec["ranks"] == ranks and par_rec["migrated_particles"] > 0 and par_rec["rebalances"] >= 1, par_rec


def _serial_and_two_ranks(base: Path, setting: str) -> dict:
    """The run folders of the channel with ``--set setting`` on 1 and 2 ranks."""
    out = {}
    for n in (1, 2):
        out[n] = base / f"r{n}"
        r = run_mpi(n, [*SHIPWAVE, *RUN, "--out", out[n], "--set", setting], timeout=300)
        assert r.returncode == 0, f"{n} ranks: {r.stdout}\n{r.stderr}"
    return out


@pytest.fixture(scope="module")
def free_runs(tmp_path_factory):
    return _serial_and_two_ranks(tmp_path_factory.mktemp("open_mpi_free"), "open_boundaries.outflow.mode=free")


def test_free_outflow_on_two_ranks_is_the_serial_run(free_runs):
    """The free outflow's rows carry the fluid's extrapolated state: each rank's share of the mirror
    nodes' Shepard sums is reduced before the division, so the buffer rows' positions (which move with
    the extrapolated velocity) and the fluid match the serial run."""
    _same_snapshots(free_runs[1], free_runs[2])
    d1, d2 = _diagnostics(free_runs[1]), _diagnostics(free_runs[2])
    for col in OPEN_COLUMNS:
        np.testing.assert_array_equal(d2[col], d1[col], err_msg=col)
    rec = json.loads((free_runs[2] / "run.json").read_text())
    assert rec["scene_config"]["open_boundaries"]["outflow"]["mode"] == "free"
    assert rec["parallel"]["migrated_particles"] > 0


@pytest.fixture(scope="module")
def two_band_runs(tmp_path_factory):
    return _serial_and_two_ranks(tmp_path_factory.mktemp("open_mpi_two_band"),
                                 "multi_resolution={band_depth: 0.04, ratio: 1.5}")


def test_two_band_channel_on_two_ranks_is_the_serial_run(two_band_runs):
    """Both lattices in the replicated inflow buffer (every rank creates the same planes of each with the
    same ids) and the outflow: the same particles, positions and counts as the serial run, the band
    columns included."""
    _same_snapshots(two_band_runs[1], two_band_runs[2])
    d1, d2 = _diagnostics(two_band_runs[1]), _diagnostics(two_band_runs[2])
    for col in OPEN_COLUMNS + ("n_fine", "n_coarse", "n_coarse_near_surface"):
        np.testing.assert_array_equal(d2[col], d1[col], err_msg=col)
    assert d1["created"][-1] > 0 and d1["n_coarse"].min() > 0
    rec1, rec2 = (json.loads((two_band_runs[n] / "run.json").read_text()) for n in (1, 2))
    assert rec2["multi_resolution"]["pair_evaluations_run_total"] == rec1["multi_resolution"]["pair_evaluations_run_total"]
    assert rec2["parallel"]["migrated_particles"] > 0
