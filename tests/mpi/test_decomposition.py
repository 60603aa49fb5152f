"""The slab decomposition and the halo selection, serially (no MPI needed)."""
import numpy as np
import pytest

from solver.parallel import DecompositionError, SlabDecomposition, balanced_cuts, imbalance
from solver.parallel.halo import select

LEFT, RIGHT = 0, 1


def test_balanced_cuts_are_within_one_cell_of_the_ideal_split():
    rng = np.random.default_rng(1)
    for _ in range(200):
        counts = rng.integers(0, 500, size=rng.integers(12, 60))
        p = int(rng.integers(2, 5))
        cuts = balanced_cuts(counts, p, 3)
        assert cuts[0] == 0 and cuts[-1] == len(counts) and (np.diff(cuts) >= 3).all()
        loads = np.add.reduceat(counts, cuts[:-1])
        # unconstrained by the width: each cut is the boundary nearest its target, so no slab exceeds
        # the mean by more than the two cells at its ends
        if (np.diff(cuts) > 3).all() and counts.min() > 0:
            assert loads.max() <= counts.sum() / p + 2 * counts.max()


def test_cuts_follow_a_moving_load_and_keep_the_minimum_width():
    counts = np.zeros(24, dtype=np.int64)
    counts[:12] = 200  # a column over the first half of the tank
    assert balanced_cuts(counts, 2, 3).tolist() == [0, 6, 24]
    assert balanced_cuts(counts, 3, 3).tolist() == [0, 4, 8, 24]
    counts[:] = 0
    counts[0] = 1000  # everything in one cell: slabs keep their width, rank 0 takes it all
    assert balanced_cuts(counts, 3, 3).tolist() == [0, 3, 6, 24]


def test_owner_and_bounds_agree_and_the_ends_are_open():
    d = SlabDecomposition(0.0, 0.1, 12, np.array([0, 4, 8, 12]), 3)
    x = np.array([-5.0, 0.0, 0.399, 0.4, 0.799, 0.8, 1.2, 9.0])
    assert d.owner_of(x).tolist() == [0, 0, 0, 1, 1, 2, 2, 2]
    for r in range(3):
        lo, hi = d.bounds(r)
        inside = (x >= lo) & (x < hi)
        assert (d.owner_of(x[inside]) == r).all()
    assert d.bounds(0)[0] == -np.inf and d.bounds(2)[1] == np.inf


def test_too_many_ranks_is_refused_with_the_fix():
    with pytest.raises(DecompositionError, match="at most 4 ranks"):
        SlabDecomposition.covering(0.0, 1.0, 0.08, 5, 3)


def test_imbalance():
    assert imbalance([10, 10]) == 0.0
    assert imbalance([15, 5]) == pytest.approx(0.5)
    assert imbalance([0, 0]) == 0.0


def test_halo_selection_inner_first_and_width():
    x = np.array([0.0, 0.05, 0.11, 0.19, 0.25, 0.5])
    # receiver on the left ends at 0.0; inner width 0.1, outer 0.2
    idx, n_inner = select(x, -1.0, 0.0, LEFT, 0.1, 0.2)
    assert idx.tolist() == [0, 1, 2, 3] and n_inner == 2
    idx, n_inner = select(x, 0.3, 0.6, RIGHT, 0.1, 0.2)  # receiver on the right starts at 0.3
    assert idx.tolist() == [4, 5, 2, 3] and n_inner == 2
    idx, _ = select(x, np.inf, -np.inf, LEFT, 0.1, 0.2)  # an empty receiver needs nothing
    assert idx.size == 0


def test_cuts_balance_a_weighted_load_measured_work():
    # uniform particles, the right half twice as costly per particle: the cut moves right so that each
    # slab carries half the work (12 + 3 x 2 = 18 of 36), not half the particles
    load = np.concatenate((np.ones(12), 2.0 * np.ones(12)))
    assert balanced_cuts(load, 2, 3).tolist() == [0, 15, 24]
    assert balanced_cuts(np.ones(24), 2, 3).tolist() == [0, 12, 24]
