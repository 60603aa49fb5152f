"""Contract: a two-band scene (multi_resolution:) on 2 ranks gives the serial run's state and band diagnostics.

The contract dam break (``dam_break_long.yaml``) with a fine band of 4 layers under its top and coarse
particles at 1.5 dx below (800 + 495 particles), 40 + 12 steps as in ``test_mpi_contract.py``: the
first 40 with an unbalanced cut at x = 0.46 m that the collapsing front crosses, the last 12 after a
rebalance.  Positions agree with the serial ``Simulation`` to 1e-10 relative, velocities to 1e-8,
densities to 1e-10 (the tolerances of the dam-break contract), in both halo modes; the band diagnostics of
the end state (particles per band, coarse particles within 2h of the free surface -- the column's front
face is coarse below the band, so there are some) and the run's pair evaluations per band equal the
serial run's.
"""
import sys

import numpy as np
import pytest

from mpi_testing import HERE, relative_differences, run_mpi

DRIVER = HERE / "two_band_run.py"
STEPS = ("40", "12")
BANDS = ("n_fine", "n_coarse", "n_coarse_near_surface", "pairs_fine", "pairs_coarse")


def launch(tmp_path_factory, n, args, names):
    out = tmp_path_factory.mktemp(f"two_band_{n}ranks")
    r = run_mpi(n, [sys.executable, DRIVER, "--out", out, "--steps", *STEPS, *args])
    assert r.returncode == 0, f"mpiexec -n {n} failed:\n{r.stdout}\n{r.stderr}"
    return {m: dict(np.load(out / f"{m}.npz")) for m in names}


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    return launch(tmp_path_factory, 1, ["--modes", "--serial"], ["serial"])["serial"]


@pytest.fixture(scope="module")
def two_ranks(tmp_path_factory):
    # cut at neighbour cell 10 (x = 0.419 m): rank 1 starts with the column's last 8 cm, and the particles
    # behind the cut follow the collapsing front into it (the dam-break contract's cell 11 lies 1.4 cm
    # ahead of the nearest coarse particle of rank 0, which the first 40 steps do not reach)
    return launch(tmp_path_factory, 2, ["--cuts", "0", "10", "24", "--modes", "wide", "narrow"], ["wide", "narrow"])


def test_the_serial_run_counts_both_bands(serial):
    assert int(serial["n_fine"]) == 800 and int(serial["n_coarse"]) == 495
    assert int(serial["n_coarse_near_surface"]) > 0  # the coarse part of the front face: the test sees the measure
    # one pass's pairs per band; pass 1 (Antuono's delta-term) visits them again
    assert 2 * (int(serial["pairs_fine"]) + int(serial["pairs_coarse"])) == int(serial["pair_interactions"])


@pytest.mark.parametrize("halo", ["wide", "narrow"])
def test_two_ranks_give_the_serial_state_and_band_diagnostics(serial, two_ranks, halo):
    run = two_ranks[halo]
    d = relative_differences(run, serial)
    measured = {k: (int(run[k]), int(serial[k])) for k in BANDS}
    print(f"{halo}: relative differences to serial {d}; migrated {int(run['migrated'])}, rebalances "
          f"{int(run['rebalances'])}; (2 ranks, serial) {measured}")  # pytest -rP
    assert float(run["time"]) == pytest.approx(float(serial["time"]), rel=1e-12)
    assert d["x"] < 1e-10 and d["v"] < 1e-8 and d["rho"] < 1e-10, d
    assert int(run["migrated_before_rebalance"]) > 0, "no particle crossed the slab border: test too short"
    assert int(run["rebalances"]) >= 1 and int(run["rebalance_moved"]) > 0, "no rebalance happened"
    assert all(a == b for a, b in measured.values()), measured
    assert int(run["pair_interactions"]) == int(serial["pair_interactions"])


def test_shipwave_run_on_two_ranks_writes_the_serial_band_columns_and_record(tmp_path):
    """``mpiexec -n 2 shipwave run``: diagnostics.csv's band columns and run.json's multi_resolution record
    (gathered and summed over the ranks) are the serial run's."""
    import json

    run = [sys.executable, "-m", "shipwave.cli", "run", HERE / "dam_break_long.yaml", "--t-end", "0.02", "--quiet",
           "--threads", "1", "--set", "multi_resolution={band_depth: 0.04}", "--set", "run.diagnostics_interval=0.005"]
    for n in (1, 2):
        r = run_mpi(n, [*run, "--out", tmp_path / f"r{n}"])
        assert r.returncode == 0, r.stderr
    d1, d2 = (np.genfromtxt(tmp_path / f"r{n}" / "diagnostics.csv", delimiter=",", names=True, skip_header=1)
              for n in (1, 2))
    assert d1.shape == d2.shape and len(d1) == 5
    for col in BANDS[:3]:
        assert np.array_equal(d1[col], d2[col]), col
    assert (d1["n_coarse_near_surface"] > 0).all()
    m1, m2 = (json.loads((tmp_path / f"r{n}" / "run.json").read_text()) for n in (1, 2))
    assert m2["parallel"]["ranks"] == 2
    assert m2["multi_resolution"] == m1["multi_resolution"]
    assert m1["multi_resolution"]["particles_per_band"] == {"fine": 800, "coarse": 495}
