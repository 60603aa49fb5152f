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


def test_packing_leaves_no_particle_inside_a_body():
    """The safeguard's square footprints (half side sqrt(area)/2) leave gaps between a box face's
    rectangular elements: along the 4 dx plate's side face, neighbouring elements lie further apart than
    their half sides add up to.  With the fill gap 0 the layer under the surface next to the plate was
    packed into it through them (4 particles inside at t = 0, validation/stability/thin_and_inside.py).
    Moves that end inside a closed body are undone."""
    import warnings

    from shipwave.packing import pack_scene

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        cfg = load_scene(CASES / "thin_plate_tank.yaml",
                         overrides={"numerics.body_fill_gap": 0.0, "packing": {"iterations": 60},
                                    "bodies.0.box.min": [0.16, 0.0, 0.05], "bodies.0.box.max": [0.24, 0.08, 0.3]})
    scene = build_scene(cfg)
    e = scene.bodies
    side = np.nonzero(e.normal[:, 0] < -0.99)[0]  # the face x = 0.16
    column = side[np.abs(e.centroid[side, 1] - e.centroid[side[0], 1]) < 1e-9]
    column = column[np.argsort(e.centroid[column, 2])]
    gaps = np.diff(e.centroid[column, 2]) - (e.half[column[1:]] + e.half[column[:-1]])
    assert gaps.max() > 0.0  # a strip of the face that no footprint covers
    assert (scene.bodies.winding_number(scene.fluid.x) > 0.5).sum() == 0
    packed, record = pack_scene(scene, cfg, True)
    assert record["moves_into_bodies_undone"] > 0  # the gaps are met here: the safeguard alone lets them in
    assert (scene.bodies.winding_number(packed.fluid.x) > 0.5).sum() == 0
    assert record["mismatch_after"]["mean"] < 0.5 * record["mismatch_before"]["mean"]
