"""Packing in an open channel (the ship frame): the hull region is packed at rest before the ramp, as the
closed scene of the fluid; the particles next to the (absent) inflow buffer and the outflow buffer's
lattice stay; the channel is put back unchanged."""
from pathlib import Path

import numpy as np

from shipwave.config import load_scene
from shipwave.packing import movable_mask, pack_scene
from shipwave.scenes import build_scene
from solver.open_boundaries import OpenChannelScene

CASE = Path(__file__).resolve().parents[3] / "config" / "cases" / "wigley_fn0.316.yaml"


def test_the_hull_region_of_a_ship_scene_is_packed_and_the_buffers_stay():
    # dx = T/1.5: 5 k particles; the domain widened in x for the longer buffers of the coarse lattice
    cfg = load_scene(CASE, scale=4, overrides={"packing.iterations": 20, "domain.min": [-0.8, 0.0, -1 / 3],
                                               "domain.max": [2.1, 0.5, 0.15]})
    scene = build_scene(cfg)
    ch, x = scene.channel, scene.fluid.x
    support = scene.kernel.support * scene.h
    movable = movable_mask(cfg, scene)
    assert movable.sum() > 100
    assert (x[movable, 0] > ch.x_in + support).all() and (x[movable, 0] < ch.x_out).all()
    packed, record = pack_scene(scene, cfg, quiet=True)
    assert isinstance(packed, OpenChannelScene) and packed.channel is scene.channel
    moved = np.linalg.norm(packed.fluid.x - x, axis=1) > 0
    assert moved.any() and not (moved & ~movable).any()  # only the movable ones, never a buffer particle
    np.testing.assert_array_equal(packed.fluid.id, scene.fluid.id)
    # the mismatch next to the hull falls (measured 1.96e-2 -> 4.05e-3 mean |eps h| in 20 iterations)
    assert record["mismatch_after"]["mean"] < 0.3 * record["mismatch_before"]["mean"], record
