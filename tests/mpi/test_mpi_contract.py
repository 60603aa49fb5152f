"""Contract: the same scene on 1, 2 and 3 ranks gives the serial run's state per particle id.

Acceptance of the MPI driver of ``shipwave run``: after N steps -- with particles that migrated across slab
borders and a rebalance that moved the cuts and redistributed the particles --
positions agree with the serial ``Simulation`` to 1e-10 relative (the ranks sum
the same pairs in another order: round-off only).  Velocities and densities are
checked too.  A negative control (the narrow halo without its exchange of
<grad rho>) must differ, so the comparison is able to fail.

Each launch compiles the numba passes once per rank (~10 s) and runs its modes
in the same processes; one numba thread per rank.
"""
import sys

import numpy as np
import pytest

from mpi_testing import HERE, relative_differences, run_mpi

DRIVER = HERE / "contract_run.py"
STEPS = ("40", "12")
TOL_X = 1e-10


def launch(tmp_path_factory, n, cuts, modes, serial=False, scene="dam_break"):
    out = tmp_path_factory.mktemp(f"{scene}_{n}ranks")
    args = [sys.executable, DRIVER, "--out", out, "--scene", scene, "--steps", *STEPS, "--modes", *modes]
    if cuts:
        args += ["--cuts", *cuts]
    if serial:
        args.append("--serial")
    r = run_mpi(n, args)
    assert r.returncode == 0, f"mpiexec -n {n} failed:\n{r.stdout}\n{r.stderr}"
    return {m: dict(np.load(out / f"{m}.npz")) for m in modes + (["serial"] if serial else [])}


@pytest.fixture(scope="module")
def one_rank(tmp_path_factory):
    return launch(tmp_path_factory, 1, None, ["wide"], serial=True)


@pytest.fixture(scope="module")
def two_ranks(tmp_path_factory):
    # cut at cell 11 (x = 0.46 m): rank 1 starts with the column's last cell only, the front migrates
    # into it, then the rebalance moves the cut back to the middle of the column
    return launch(tmp_path_factory, 2, ["0", "11", "24"], ["wide", "no-gradient-exchange"])


@pytest.fixture(scope="module")
def three_ranks(tmp_path_factory):
    return launch(tmp_path_factory, 3, ["0", "5", "11", "24"], ["wide", "narrow"])


def _check(run, serial, expect_migration=True):
    d = relative_differences(run, serial)
    print(f"relative differences to serial: {d}; migrated {int(run.get('migrated', 0))}, "
          f"rebalances {int(run.get('rebalances', 0))}")  # shown with pytest -rP
    assert float(run["time"]) == pytest.approx(float(serial["time"]), rel=1e-12)
    assert d["x"] < TOL_X, d
    assert d["v"] < 1e-8 and d["rho"] < 1e-10, d
    if expect_migration:
        assert int(run["migrated_before_rebalance"]) > 0, "no particle crossed a slab border: test too short"
        assert int(run["rebalances"]) >= 1 and int(run["rebalance_moved"]) > 0, "no rebalance happened"
        assert not np.array_equal(run["cuts_before"], run["cuts_after"])
    return d


def test_one_rank_is_the_serial_run(one_rank):
    # one rank: no neighbour, no halo; same rows in the same order as the serial run
    d = _check(one_rank["wide"], one_rank["serial"], expect_migration=False)
    assert d["x"] == 0.0 and d["rho"] == 0.0, d


def test_two_ranks_match_serial_after_migration_and_rebalance(one_rank, two_ranks):
    _check(two_ranks["wide"], one_rank["serial"])


@pytest.mark.parametrize("halo", ["wide", "narrow"])
def test_three_ranks_match_serial_after_migration_and_rebalance(one_rank, three_ranks, halo):
    _check(three_ranks[halo], one_rank["serial"])


def test_a_missing_gradient_exchange_is_caught(one_rank, two_ranks):
    """Negative control: without the halo's <grad rho>, pass 2 is wrong near the cut."""
    d = relative_differences(two_ranks["no-gradient-exchange"], one_rank["serial"])
    print(f"negative control, relative differences to serial: {d}")
    assert d["x"] > 1e3 * TOL_X, d
