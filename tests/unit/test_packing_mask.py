"""Which particles `packing:` moves (shipwave/packing.py).

Still water (one common top of the fluid blocks, gravity along -z): every particle within two kernel
supports of a body, up to the surface, which packing closes by a mirror plane at that level.  Blocks
with different tops: the particles within one support of the top of their block stay.
"""
from pathlib import Path

import numpy as np

from shipwave.config import load_scene
from shipwave.packing import movable_mask
from shipwave.scenes import build_scene

CASES = Path(__file__).resolve().parents[2] / "config" / "cases"


def test_still_water_is_packed_up_to_the_surface():
    cfg = load_scene(CASES / "hydrostatic_wigley.yaml", scale=2.0)
    scene = build_scene(cfg)
    assert cfg.still_water_level == 0.126
    support = scene.kernel.support * scene.h
    mask = movable_mask(cfg, scene)
    assert np.array_equal(mask, scene.bodies.distance_below(scene.fluid.x, 2 * support))
    assert (mask & (scene.fluid.x[:, 2] > 0.126 - support)).sum() > 20  # the waterline next to the hull


def test_blocks_of_different_tops_keep_their_surfaces_fixed():
    two = [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.15, 0.3, 0.3]}},
           {"box": {"min": [0.15, 0.0, 0.0], "max": [0.3, 0.3, 0.26]}}]
    cfg = load_scene(CASES / "hydrostatic_box.yaml", scale=2.0, overrides={"fluid": two})
    scene = build_scene(cfg)
    assert cfg.still_water_level is None
    x = scene.fluid.x
    support = scene.kernel.support * scene.h
    mask = movable_mask(cfg, scene)
    near = scene.bodies.distance_below(x, 2 * support)
    top = np.where(x[:, 0] < 0.15, 0.3, 0.26)
    assert np.array_equal(mask, near & (x[:, 2] < top - support))
    assert mask.any() and (near & ~mask).any()
