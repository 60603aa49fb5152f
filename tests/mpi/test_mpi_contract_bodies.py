"""Contract with boundary-integral wall elements: the dam break hitting a block on the floor.

One ``mpiexec -n 3`` launch runs the scene on 3, then 2, then 1 rank(s) (sub-communicators, so the
numba passes compile once per process), then the serial ``Simulation`` on rank 0.  After migration
across the unbalanced starting cuts and a rebalance, every rank count must give the serial state
per particle id (positions to 1e-10 relative), the serial reaction force and the serial pressure force
on the block: each
element's wall pressure needs the fluid within R of it, which the wide halo (2(R + skin)) holds, and
each element's force is counted once, by the rank whose slab holds its centroid.
"""
import sys

import numpy as np
import pytest

from mpi_testing import HERE, relative_differences, run_mpi


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("bodies")
    r = run_mpi(3, [sys.executable, HERE / "contract_run.py", "--out", out, "--scene", "bodies",
                    "--steps", "40", "12", "--sizes", "3", "2", "1", "--work-balance", "--serial"], timeout=500)
    assert r.returncode == 0, f"{r.stdout}\n{r.stderr}"
    runs = {n: dict(np.load(out / f"wide_{n}ranks.npz")) for n in (1, 2, 3)}
    runs["3_work"] = dict(np.load(out / "wide_3ranks_work.npz"))
    runs["serial"] = dict(np.load(out / "serial.npz"))
    return runs


@pytest.mark.parametrize("ranks", [1, 2, 3])
def test_wall_elements_same_state_and_force_as_serial(runs, ranks):
    run, serial = runs[ranks], runs["serial"]
    d = relative_differences(run, serial)
    assert d["x"] < 1e-10 and d["v"] < 1e-8 and d["rho"] < 1e-10, d
    f, fs = run["force_box"][:3], serial["force_box"][:3]
    print(f"{ranks} ranks: relative differences to serial {d}; force {f} vs {fs} N")  # pytest -rP
    # wet elements (a Shepard sum >= 0.1) give a non-zero pressure force: ~0.9 N here, the hydrostatic
    # push of the few-cm-deep front on the block's 0.04 x 0.05 m face
    assert np.linalg.norm(fs) > 0.1, "the flow has not reached the block: the test would not test the elements"
    assert np.abs(f - fs).max() < 1e-9 * np.linalg.norm(fs), (f, fs)
    # the reaction force: each rank sums the particles it owns
    r, rs = run["force_box"][6:9], serial["force_box"][6:9]
    assert np.linalg.norm(rs) > 0.1 and np.abs(r - rs).max() < 1e-9 * np.linalg.norm(rs), (r, rs)
    if ranks > 1:
        assert int(run["migrated_before_rebalance"]) > 0 and int(run["rebalances"]) >= 1
        assert not np.array_equal(run["cuts_before"], run["cuts_after"])


def test_balancing_on_measured_work_gives_the_serial_state(runs):
    """balance='work': the cuts follow each rank's measured work instead of its particle count -- a
    different decomposition, the same physics.  The work is metered by pair interactions, 3x dearer on
    the last rank (contract_run.metered), so the outcome is reproducible: that rank ends with far fewer
    particles."""
    run, serial = runs["3_work"], runs["serial"]
    d = relative_differences(run, serial)
    assert d["x"] < 1e-10 and d["v"] < 1e-8 and d["rho"] < 1e-10, d
    f, fs = run["force_box"][:3], serial["force_box"][:3]
    assert np.abs(f - fs).max() < 1e-9 * np.linalg.norm(fs), (f, fs)
    assert int(run["rebalances"]) >= 1 and not np.array_equal(run["cuts_before"], run["cuts_after"])
    n = run["counts"]
    print(f"work-balanced counts per rank {n.tolist()} (the last rank's pairs cost 3x)")  # pytest -rP
    # balanced work: n0 ~ n1 ~ 3 n2 (the half-cell granularity and the surface's fewer pairs per particle
    # blur it); the count balance gives n0 ~ n1 ~ n2 (816, 768, 816)
    assert n[2] < 0.6 * n[:2].min(), n
