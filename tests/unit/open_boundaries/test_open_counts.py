"""Particle-count bookkeeping: compaction, appends, ids, arrays with spare capacity."""
import numpy as np
import pytest

from solver.open_boundaries import GrowingArrays, IdAllocator, apply_count_changes
from solver.particles import FluidParticles


def _block(n, first=0):
    rng = np.random.default_rng(first)
    return FluidParticles(rng.random((n, 3)), rng.random((n, 3)), 1000 + rng.random(n), rng.random(n),
                          np.arange(first, first + n, dtype=np.int64))


def test_remove_and_append_keep_order_and_state():
    f = _block(10)
    add = _block(3, first=100)
    rm = np.zeros(10, dtype=bool)
    rm[[0, 4, 9]] = True
    g = apply_count_changes(f, rm, add)
    assert g.n == 10
    assert g.id.tolist() == [1, 2, 3, 5, 6, 7, 8, 100, 101, 102]
    np.testing.assert_array_equal(g.x[:7], f.x[~rm])
    np.testing.assert_array_equal(g.v[7:], add.v)
    assert all(getattr(g, k).flags.c_contiguous for k in ("x", "v", "rho", "m", "id"))
    assert apply_count_changes(f, np.zeros(10, dtype=bool)) is f
    with pytest.raises(ValueError):
        apply_count_changes(f, np.zeros(9, dtype=bool))


def test_id_allocator_strides_never_collide():
    a, b = IdAllocator(50, 2), IdAllocator(51, 2)  # two ranks
    ids = np.concatenate([a.take(5), b.take(7), a.take(3)])
    assert len(set(ids.tolist())) == ids.size and ids.min() == 50


def test_growing_arrays_reuse_capacity():
    g = GrowingArrays({"x": ((3,), float), "r": ((), float)})
    v = g.resize(100)
    assert v["x"].shape == (100, 3) and v["r"].shape == (100,)
    for n in (90, 110, 50, 120):
        v = g.resize(n)
        assert v["x"].shape[0] == n and v["x"].flags.c_contiguous
    assert g.reallocations == 1  # 120 < 1.25 * 100 + 16
    g.resize(1000)
    assert g.reallocations == 2
