"""numerics.body_fill_gap next to a body thinner than the kernel support (shipwave/config/checks.py).

The scene check refuses a fill that keeps particles closer than 0.25 dx to a face of a body thinner than
the kernel support with fluid on both sides, unless ``packing:`` moves the particles before t = 0:
particles started 0, 0.1 and 0.2 dx from the faces of thin plates entered them, those 0.25 dx away did not
(validation/stability/thin_and_inside_metrics.json).  For a box the closest particle is the nearest
lattice plane the gap keeps; for a curved hull, the gap.  Thick hulls filled with gap 0 (the ship cases) load as before.
"""
import warnings
from pathlib import Path

import pytest

from scene_testutil import CASES, write_scene
from shipwave.config import SceneError, load_scene

DX = 0.02  # h = 1.33 dx: the Gaussian support 3h = 0.0798 m (3.99 dx)
SUPPORT = 3 * 1.33 * DX


def _tank(body, gap=0.0, **extra):
    """Still water 0.2 m deep in a 0.4 m tank (walls but the top), 4 layers in y, one body."""
    d = {"name": "thin", "domain": {"min": [0.0, 0.0, 0.0], "max": [0.4, 0.08, 0.4]},
         "walls": [{"axis": a, "side": s} for a in "xy" for s in ("min", "max")] + [{"axis": "z", "side": "min"}],
         "fluid": [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.4, 0.08, 0.2]}}],
         "bodies": [{"name": "plate", **body}],
         "numerics": {"dx": DX, "body_fill_gap": gap}, "run": {"t_end": 1.0}}
    d.update(extra)
    return d


def _box(lo, hi):
    return {"box": {"min": lo, "max": hi}}


VERTICAL_DX = _box([0.19, 0.0, 0.05], [0.21, 0.08, 0.3])  # thin_plate_tank.yaml's plate, through the surface


def _refusal(tmp_path, d):
    path = write_scene(tmp_path, d)
    with pytest.raises(SceneError) as err:
        load_scene(path)
    return path, err.value


def test_a_gap_0_next_to_a_plate_dx_thick_is_refused_with_file_key_and_fix(tmp_path):
    path, err = _refusal(tmp_path, _tank(VERTICAL_DX))
    msg = str(err)
    assert err.key == "numerics.body_fill_gap" and err.line is not None
    assert str(path) in msg and "'numerics.body_fill_gap'" in msg
    assert "body 'plate' (bodies[0]) is 0.02 m thick across x" in msg and f"kernel support {SUPPORT:.4g} m" in msg
    assert "so particles that start closer than 0.25 dx to it enter it" in msg
    assert "the fill keeps particles on its face x = 0.19 m" in msg and "closer than 0.25 dx" in msg
    assert "Fix: use body_fill_gap >= 0.25" in msg and "at least 0.0798 m thick across x" in msg
    assert "\n" not in msg and "Traceback" not in msg and err.more == 0


@pytest.mark.parametrize("lo, hi, gap, closest", [
    (0.172, 0.228, 0.0, "0.1 dx from its face x = 0.172 m"),   # 2.8 dx, faces 0.1 dx from lattice planes
    (0.172, 0.228, 0.1, "0.1 dx from its face x = 0.172 m"),   # the gap keeps the plane 0.1 dx away
    (0.174, 0.226, 0.2, "0.2 dx from its face x = 0.174 m"),   # 2.6 dx, faces 0.2 dx from the planes
    (0.174, 0.206, 0.0, "0.2 dx from its face x = 0.174 m"),   # 1.6 dx
])
def test_a_fill_closer_than_0_25_dx_to_a_thin_plate_is_refused(tmp_path, lo, hi, gap, closest):
    _, err = _refusal(tmp_path, _tank(_box([lo, 0.0, 0.05], [hi, 0.08, 0.3]), gap))
    assert f"is {gap:g} dx" in str(err) and f"the fill keeps particles {closest}" in str(err)


@pytest.mark.parametrize("what, d", [
    ("gap 0.25", _tank(VERTICAL_DX, 0.25)),
    ("gap 0.2, particles 0.25 dx from the faces", _tank(_box([0.175, 0.0, 0.05], [0.225, 0.08, 0.3]), 0.2)),
    ("gap 0.19 next to a 2.8 dx plate: the plane 0.1 dx away goes, the next is 1.1 dx away",
     _tank(_box([0.172, 0.0, 0.05], [0.228, 0.08, 0.3]), 0.19)),
    ("gap 0, plate 2 dx thick, faces on lattice mid-planes (0.5 dx: the default fill)",
     _tank(_box([0.18, 0.0, 0.05], [0.22, 0.08, 0.3]))),
    ("the default gap dx/2", _tank(VERTICAL_DX, 0.5)),
    ("gap 0 with packing", _tank(VERTICAL_DX, 0.0, packing={"iterations": 60})),
    ("gap 0, plate 4 dx thick (>= the support)", _tank(_box([0.16, 0.0, 0.05], [0.24, 0.08, 0.3]))),
    # thin across z, but no fluid above it: a lid over the surface
    ("gap 0, plate dx thick lying above the water", _tank(_box([0.05, 0.0, 0.22], [0.35, 0.08, 0.24]))),
    # thin across z, the water only below it (its top at the plate's underside)
    ("gap 0, plate dx thick resting on the surface", _tank(
        _box([0.05, 0.0, 0.19], [0.35, 0.08, 0.21]), fluid=[{"box": {"min": [0.0, 0.0, 0.0], "max": [0.4, 0.08, 0.19]}}])),
])
def test_accepted(tmp_path, what, d):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_scene(write_scene(tmp_path, d))


def test_a_submerged_horizontal_plate_is_thin_across_z(tmp_path):
    _, err = _refusal(tmp_path, _tank(_box([0.05, 0.0, 0.09], [0.35, 0.08, 0.11])))
    assert "0.02 m thick across z" in str(err)


def test_a_body_touching_a_mirror_wall_counts_its_image(tmp_path):
    """A plate 1.5 dx thick on the bed (its top face on a lattice plane) is 3 dx with its image (the bed's
    ghosts lie under it): thin; a plate 2.5 dx thick there is 5 dx: not."""
    _, err = _refusal(tmp_path, _tank(_box([0.05, 0.0, 0.0], [0.35, 0.08, 0.03])))
    assert "0.06 m thick across z" in str(err) and "on its face z = 0.03 m" in str(err)
    load_scene(write_scene(tmp_path, _tank(_box([0.05, 0.0, 0.0], [0.35, 0.08, 0.05]))))


def _half_wigley(beam, **extra):
    """A Wigley hull on the symmetry plane y = 0 (a mirror wall), piercing still water 0.3 m deep."""
    d = {"name": "ship", "domain": {"min": [-0.5, 0.0, -0.3], "max": [1.5, 0.5, 0.2]},
         "walls": [{"axis": "x", "side": "min"}, {"axis": "x", "side": "max"}, {"axis": "y", "side": "min"},
                   {"axis": "y", "side": "max"}, {"axis": "z", "side": "min"}],
         "fluid": [{"box": {"min": [-0.5, 0.0, -0.3], "max": [1.5, 0.5, 0.0]}}],
         "bodies": [{"name": "hull", "wigley": {"length": 1.0, "beam": beam, "draft": 0.0625,
                                                "position": [0.5, 0.0, 0.0]}}],
         "numerics": {"dx": 0.04, "body_fill_gap": 0.0}, "run": {"t_end": 1.0}}  # support 0.16 m
    d.update(extra)
    return d


def test_a_wigley_hull_narrower_than_the_support_is_thin_across_its_full_beam(tmp_path):
    """The half hull on the symmetry plane is its full beam B thick (its image is the other half); its
    depth T + freeboard is not a thickness (no fluid above the deck)."""
    _, err = _refusal(tmp_path, _half_wigley(0.1))
    assert "body 'hull' (bodies[0]) is 0.1 m thick across y" in str(err)
    load_scene(write_scene(tmp_path, _half_wigley(0.2)))  # B > support: the hull is thin only at its ends
    load_scene(write_scene(tmp_path, _half_wigley(0.1, packing={"iterations": 60})))


def test_a_hull_file_is_not_read_at_load_time(tmp_path):
    d = _tank({"file": "hulls/plate.h5"})
    load_scene(write_scene(tmp_path, d))  # the file need not exist yet: the thin-body check skips it


@pytest.mark.parametrize("case", ["test4", "test5", "wigley_fn0.25", "wigley_fn0.316", "hydrostatic_wigley",
                                  "hydrostatic_wigley_deep"])
def test_the_ship_cases_filled_with_gap_0_load_without_warnings(case):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        cfg = load_scene(CASES / f"{case}.yaml")
        assert cfg.numerics.body_fill_gap == 0.0
        load_scene(CASES / f"{case}.yaml", scale=4)  # the coarse runs of the tests and the envelope


def test_the_ship_scene_at_scale_4_without_packing_is_refused():
    """At --scale 4 the standard Wigley (B = 0.1 m) is thinner than the support 0.166 m: its gap-0 fill is
    accepted only with the case file's packing."""
    with pytest.raises(SceneError) as err:
        load_scene(CASES / "wigley_fn0.316.yaml", scale=4, overrides={"packing": None})
    assert "set by override 'packing'" not in str(err.value) and "0.1 m thick across y" in str(err.value)


def test_the_existing_gap_test_cube_is_accepted(tmp_path):
    """A cube 3.5 dx wide (thinner than the support 3.99 dx) filled with gap 0.2: particles 0.25 dx from its
    faces, as test_scene_bodies.py's gap test builds it."""
    from scene_testutil import base_scene

    d = base_scene()
    d["bodies"] = [{"name": "cube", "box": {"min": [0.0475] * 3, "max": [0.0825] * 3}}]
    d["numerics"]["body_fill_gap"] = 0.2
    load_scene(write_scene(tmp_path, d))
    d["bodies"][0]["box"] = {"min": [0.047] * 3, "max": [0.082] * 3}  # faces 0.2 dx from the planes
    with pytest.raises(SceneError, match="0.035 m thick across x"):
        load_scene(write_scene(tmp_path, d, "gap02.yaml"))


def test_a_thin_hull_file_is_refused_when_the_scene_is_built(tmp_path):
    """A hull file's thickness is known only once the file is read (shipwave.bodies): the same refusal
    then, before any particle is placed; with a gap of 0.25 dx it builds."""
    from shipwave.hull import make_body, write_elements
    from shipwave.scenes import build_scene

    h = 1.33 * DX
    write_elements(tmp_path / "plate.h5", make_body("box", element_size=0.5 * h, lo=(0.19, -0.02, 0.05),
                                                    hi=(0.21, 0.1, 0.3), any_size=True, hydrostatics=False))
    cfg = load_scene(write_scene(tmp_path, _tank({"file": "plate.h5"})))  # loads: the file is not read yet
    with pytest.raises(SceneError) as err:
        build_scene(cfg)
    msg = str(err.value)
    assert err.value.key == "numerics.body_fill_gap" and str(cfg.source) in msg
    assert "body 'plate' (bodies[0]) is 0.02 m thick across x" in msg and "as close as 0 dx" in msg
    assert "Fix: use body_fill_gap >= 0.25" in msg and "\n" not in msg
    build_scene(load_scene(write_scene(tmp_path, _tank({"file": "plate.h5"}, gap=0.25))))
