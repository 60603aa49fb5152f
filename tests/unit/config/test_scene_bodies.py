"""Scene files with bodies and probes: parsing, and one clear message for each bad input."""
import pytest

from shipwave.config import SceneError, load_scene
from scene_testutil import base_scene, write_scene


def _with_body(body, **extra):
    d = base_scene()
    d["bodies"] = [body]
    d.update(extra)
    return d


def test_box_body_and_probes_parse_and_round_trip(tmp_path):
    d = _with_body({"name": "cube", "box": {"min": [0.05, 0.02, 0.02], "max": [0.1, 0.07, 0.07]}},
                   probes=[{"name": "P1", "quantity": "pressure", "position": [0.05, 0.05, 0.03]}])
    cfg = load_scene(write_scene(tmp_path, d))
    assert cfg.bodies[0].kind == "box" and cfg.bodies[0].param("min") == (0.05, 0.02, 0.02)
    assert cfg.bodies[0].element_size is None and cfg.numerics.body_pressure_form == "symmetric"
    assert cfg.probes[0].quantity == "pressure"
    again = load_scene(write_scene(tmp_path, cfg.to_dict(provenance=False), "again.yaml"))
    assert again.bodies == cfg.bodies and again.probes == cfg.probes


def test_file_body_path_is_relative_to_the_scene(tmp_path):
    (tmp_path / "hulls").mkdir()
    cfg = load_scene(write_scene(tmp_path, _with_body({"name": "hull", "file": "hulls/w.h5"})))
    assert cfg.bodies[0].param("path") == str((tmp_path / "hulls" / "w.h5").resolve())


@pytest.mark.parametrize("body, key, words", [
    ({"name": "b", "box": {"min": [0, 0, 0], "max": [0.1, 0.1, 0.1]}, "file": "x.h5"}, "bodies[0]", "exactly one"),
    ({"name": "b"}, "bodies[0]", "exactly one"),
    ({"name": "b", "box": {"min": [0, 0, 0], "max": [0.1, 0.1, 0.1]}, "element_size": 0.05},
     "bodies[0].element_size", "0.5 h"),
    ({"name": "b c", "box": {"min": [0, 0, 0], "max": [0.1, 0.1, 0.1]}}, "bodies[0].name", "letters"),
])
def test_bad_bodies_name_the_key(tmp_path, body, key, words):
    with pytest.raises(SceneError) as err:
        load_scene(write_scene(tmp_path, _with_body(body)))
    msg = str(err.value)
    assert key in msg and words in msg and "scene.yaml" in msg


def test_missing_hull_file_is_a_scene_error_naming_the_body(tmp_path):
    from shipwave.scenes import build_scene

    cfg = load_scene(write_scene(tmp_path, _with_body({"name": "hull", "file": "nothere.h5"})))
    with pytest.raises(SceneError) as err:
        build_scene(cfg)
    assert "bodies[0].file" in str(err.value) and "nothere.h5" in str(err.value)


def test_relaxation_parses_round_trips_and_defaults_its_damping_time(tmp_path):
    d = _with_body({"name": "cube", "box": {"min": [0.05, 0.02, 0.02], "max": [0.1, 0.07, 0.07]}},
                   relaxation={"duration": 0.3})
    cfg = load_scene(write_scene(tmp_path, d))
    assert cfg.relaxation.duration == 0.3 and cfg.relaxation.damping_time is None
    again = load_scene(write_scene(tmp_path, cfg.to_dict(provenance=False), "again.yaml"))
    assert again.relaxation == cfg.relaxation
    assert load_scene(write_scene(tmp_path, base_scene(), "plain.yaml")).relaxation is None


@pytest.mark.parametrize("relaxation, key, words", [
    ({"duration": 0}, "relaxation.duration", "> 0"),
    ({"duration": 0.1, "damping_time": -1}, "relaxation.damping_time", "> 0"),
    ({"damping_time": 0.01}, "relaxation.duration", "required"),
    ({"duration": 0.1, "tau": 0.01}, "relaxation.tau", "damping_time"),
])
def test_bad_relaxation_names_the_key(tmp_path, relaxation, key, words):
    with pytest.raises(SceneError) as err:
        load_scene(write_scene(tmp_path, {**base_scene(), "relaxation": relaxation}))
    assert f"key '{key}'" in str(err.value) and words in str(err.value)


def test_relaxation_is_refused_with_open_boundaries():
    from pathlib import Path

    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "open_channel.yaml"
    with pytest.raises(SceneError) as err:
        load_scene(scene, overrides={"relaxation": {"duration": 0.1}})
    assert "key 'relaxation'" in str(err.value) and "open_boundaries" in str(err.value)


def test_packing_parses_round_trips_and_defaults_its_iterations(tmp_path):
    d = _with_body({"name": "cube", "box": {"min": [0.05, 0.02, 0.02], "max": [0.1, 0.07, 0.07]}}, packing={})
    cfg = load_scene(write_scene(tmp_path, d))
    assert cfg.packing.iterations == 60
    again = load_scene(write_scene(tmp_path, cfg.to_dict(provenance=False), "again.yaml"))
    assert again.packing == cfg.packing
    assert load_scene(write_scene(tmp_path, base_scene(), "plain.yaml")).packing is None


@pytest.mark.parametrize("packing, key, words", [
    ({"iterations": 0}, "packing.iterations", ">= 1"),
    ({"iterations": 2.5}, "packing.iterations", "whole number"),
    ({"steps": 10}, "packing.steps", "iterations"),
])
def test_bad_packing_names_the_key(tmp_path, packing, key, words):
    d = _with_body({"name": "cube", "box": {"min": [0.05, 0.02, 0.02], "max": [0.1, 0.07, 0.07]}}, packing=packing)
    with pytest.raises(SceneError) as err:
        load_scene(write_scene(tmp_path, d))
    assert f"key '{key}'" in str(err.value) and words in str(err.value), str(err.value)


def test_packing_needs_bodies_and_works_in_an_open_channel(tmp_path):
    from pathlib import Path

    with pytest.raises(SceneError) as err:
        load_scene(write_scene(tmp_path, {**base_scene(), "packing": {"iterations": 5}}))
    assert "key 'packing'" in str(err.value) and "needs bodies" in str(err.value)
    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "open_channel.yaml"
    cube = {"name": "cube", "box": {"min": [0.3, 0.01, 0.05], "max": [0.4, 0.05, 0.1]}}
    cfg = load_scene(scene, overrides={"bodies": [cube], "packing": {"iterations": 5}})
    assert cfg.packing.iterations == 5 and cfg.open_boundaries is not None


def test_a_hull_file_meshed_for_a_coarser_run_is_refused(tmp_path):
    # elements with 0.03 m edges and a run with h = 1.33 dx = 0.0133 m: the wall terms would be wrong
    # without a word; the translator refuses the file, naming the key, the sizes and the command that fixes it
    from shipwave.hull import make_body, write_elements
    from shipwave.scenes import build_scene

    write_elements(tmp_path / "cube.h5", make_body("box", lo=(0.05, 0.02, 0.02), hi=(0.1, 0.07, 0.07),
                                                   element_size=0.03, submerged=True, waterline=0.2))
    cfg = load_scene(write_scene(tmp_path, _with_body({"name": "cube", "file": "cube.h5"})))
    with pytest.raises(SceneError) as err:
        build_scene(cfg)
    msg = str(err.value)
    assert "key 'bodies[0].file'" in msg and "larger than h = 0.0133 m" in msg and "--scene-scale" in msg
    fine = load_scene(write_scene(tmp_path, _with_body({"name": "cube", "file": "cube.h5"}), "coarse.yaml"),
                      scale=2.4)  # h = 0.0319 m: the same file is fine (and the cube is still over 2 dx long)
    assert build_scene(fine).bodies.n > 0


def test_body_fill_gap_sets_how_close_the_fill_comes_to_a_body(tmp_path):
    """numerics.body_fill_gap: the fill keeps particles outside the body and at least gap x dx from it.
    A box whose faces lie a quarter spacing off the lattice planes: gap 0.5 drops the plane 0.25 dx from
    each face, gap 0.2 keeps it; no kept particle is inside or closer than the gap."""
    import numpy as np

    from shipwave.scenes import build_scene

    def fill(gap):
        d = _with_body({"name": "cube", "box": {"min": [0.0475, 0.0475, 0.0475], "max": [0.0825, 0.0825, 0.0825]}})
        if gap is not None:
            d["numerics"]["body_fill_gap"] = gap
        cfg = load_scene(write_scene(tmp_path, d))
        return cfg, build_scene(cfg)

    cfg, default = fill(None)
    assert cfg.numerics.body_fill_gap == 0.5
    _, near = fill(0.2)
    dx = cfg.numerics.dx
    for gap, scene in ((0.5, default), (0.2, near)):
        assert not scene.bodies.distance_below(scene.fluid.x, gap * dx * (1 - 1e-6)).any()
    # the lattice plane x = 0.045 m lies 0.25 dx in front of the face x = 0.0475 m: across that face
    # (y, z within it) gap 0.5 drops it, gap 0.2 keeps all 9 of its particles there
    def on_plane(scene):
        x = scene.fluid.x
        return int(((np.abs(x[:, 0] - 0.045) < 1e-9) & (np.abs(x[:, 1:] - 0.065) < 0.0175).all(axis=1)).sum())
    assert on_plane(default) == 0 and on_plane(near) == 9
    assert near.fluid.n > default.fluid.n
    with pytest.raises(SceneError) as err:
        load_scene(write_scene(tmp_path, {**base_scene(), "numerics": {**base_scene()["numerics"], "body_fill_gap": 1.5}}))
    assert "numerics.body_fill_gap" in str(err.value)
