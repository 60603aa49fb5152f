"""Hostile hull input not covered by tests/unit/hull/test_hull_bad_input.py: NaN/inf vertices, a hull
file 1000x too large or small for the scene (or outside it), truncated, foreign or damaged HDF5 given
as ``bodies: [{file: ...}]``, and an --out that cannot be written (full disk, virtual file system)."""
from __future__ import annotations

import errno
import os

import h5py
import numpy as np
import pytest

from hostile_util import base_scene, one_paragraph, run_main, write_yaml
from shipwave.config import SceneError, load_scene
from shipwave.hull import HullError, make_body, read_elements, write_elements


def _cube_obj(path, bad=None):
    V = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]
    F = [[1, 3, 2], [1, 4, 3], [5, 6, 7], [5, 7, 8], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 4, 8],
         [3, 8, 7], [4, 1, 5], [4, 5, 8]]
    lines = [f"v {x} {y} {z}" for x, y, z in V]
    if bad is not None:
        lines[6] = f"v {bad} 1 1"
    path.write_text("\n".join(lines + [f"f {a} {b} {c}" for a, b, c in F]) + "\n")
    return path


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf"])
def test_non_finite_vertices_are_refused(tmp_path, bad):
    p = _cube_obj(tmp_path / f"cube_{bad.strip('-')}.obj", bad)
    code, _, err = run_main(["hull", p, "--element-size", 0.5, "--out", tmp_path / "o.h5"])
    assert code == 2 and one_paragraph(err), err
    assert str(p) in err and "NaN or infinite" in err
    assert not (tmp_path / "o.h5").exists()


# ---------------------------------------------------------------- hull files in a scene
def _scene_with_hull(tmp_path, hull_path):
    d = base_scene()
    d["bodies"] = [{"name": "hull", "file": str(hull_path)}]
    d.pop("relaxation")
    return load_scene(write_yaml(tmp_path / "scene.yaml", d))


def _box_hull(path, scale=1.0, shift=(0.0, 0.0, 0.0)):
    lo = np.array([0.05, 0.03, 0.05]) * scale + shift
    hi = np.array([0.1, 0.07, 0.1]) * scale + shift
    el = make_body("box", lo=tuple(lo), hi=tuple(hi), element_size=0.005 * scale, submerged=True,
                   waterline=float(hi[2]) + 1.0, hydrostatics=False)
    return write_elements(path, el)


def _build(cfg):
    from shipwave.bodies import body_elements

    return body_elements(cfg)


def _refused(cfg, phrase):
    with pytest.raises(SceneError) as info:
        _build(cfg)
    msg = str(info.value)
    assert info.value.key == "bodies[0].file" and one_paragraph(msg) and str(cfg.source) in msg, msg
    for p in [phrase] if isinstance(phrase, str) else phrase:
        assert p in msg, msg
    return msg


def test_a_good_hull_file_builds(tmp_path):
    cfg = _scene_with_hull(tmp_path, _box_hull(tmp_path / "good.h5"))
    el = _build(cfg)
    assert el is not None and len(el.area) > 0


def test_a_hull_1000x_too_large_names_the_unit(tmp_path):
    p = tmp_path / "mm.h5"
    V = read_elements(_box_hull(tmp_path / "m.h5")).vertices
    el = make_body("box", lo=tuple(V.min(0) * 1000), hi=tuple(V.max(0) * 1000), element_size=5.0, submerged=True,
                   waterline=1e6, hydrostatics=False)
    write_elements(p, el)
    _refused(_scene_with_hull(tmp_path, p), ["1000 x too large", "--units mm", "x the scene's domain"])


def test_a_hull_1000x_too_small_names_the_unit(tmp_path):
    el = make_body("box", lo=(5e-5, 3e-5, 5e-5), hi=(1e-4, 7e-5, 1e-4), element_size=5e-6, submerged=True,
                   waterline=1.0, hydrostatics=False)
    p = write_elements(tmp_path / "tiny.h5", el)
    _refused(_scene_with_hull(tmp_path, p), ["less than two particle spacings", "1000 x too small"])


def test_a_hull_outside_the_domain_is_refused(tmp_path):
    p = _box_hull(tmp_path / "far.h5", shift=(5.0, 0.0, 0.0))
    _refused(_scene_with_hull(tmp_path, p), ["wholly outside the domain", "--translate"])


def _damaged(path, how):
    good = _box_hull(path.with_name("src.h5"))
    data = good.read_bytes()
    if how == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "random":
        path.write_bytes(np.random.default_rng(0).bytes(4096))
    elif how == "foreign":
        with h5py.File(path, "w") as h:
            h["x"] = np.zeros(3)
    elif how == "snapshot":  # a particle snapshot given as a hull file
        from solver.io import SnapshotWriter

        n = 4
        w = SnapshotWriter(path.parent / "run")
        f = w.write(0, 0.0, {"position": np.zeros((n, 3)), "velocity": np.zeros((n, 3)), "density": np.ones(n),
                             "pressure": np.zeros(n), "id": np.arange(n), "kind": np.zeros(n, np.int8)})
        path.write_bytes(f.read_bytes())
    else:
        path.write_bytes(data)
        with h5py.File(path, "a") as h:
            if how == "nan_centroid":
                h["elements/centroid"][0, 0] = np.nan
            elif how == "no_normals":
                del h["elements/normal"]
            elif how == "bad_faces":
                h["mesh/faces"][0, 0] = 10 ** 6
            elif how == "wrong_shape":
                del h["elements/area"]
                h["elements/area"] = np.ones((3, 2))
            elif how == "zero_area":
                h["elements/area"][0] = 0.0
            elif how == "bad_version":
                h.attrs["format_version"] = "one"
    return path


DAMAGE = {"truncated": "cannot be read", "empty": "cannot be read", "random": "cannot be read",
          "foreign": "not a shipwave-hull file", "snapshot": "not a shipwave-hull file",
          "nan_centroid": "NaN or infinite", "no_normals": "cannot be read", "bad_faces": "outside 0..",
          "wrong_shape": "expected", "zero_area": "zero or negative area", "bad_version": "cannot be read"}


@pytest.mark.parametrize("how", list(DAMAGE))
def test_a_damaged_hull_file_in_a_scene_is_refused(tmp_path, how):
    p = _damaged(tmp_path / f"{how}.h5", how)
    cfg = _scene_with_hull(tmp_path, p)
    msg = _refused(cfg, [DAMAGE[how], str(p)])
    with pytest.raises(HullError):  # the reader itself
        read_elements(p)
    assert "Traceback" not in msg


def test_a_missing_hull_file_in_a_scene_is_refused(tmp_path):
    _refused(_scene_with_hull(tmp_path, tmp_path / "nope.h5"), "does not exist")


def test_shipwave_run_refuses_a_truncated_hull_file_with_exit_2(tmp_path):
    p = _damaged(tmp_path / "t.h5", "truncated")
    d = base_scene()
    d["bodies"] = [{"name": "hull", "file": str(p)}]
    d.pop("relaxation")
    scene = write_yaml(tmp_path / "scene.yaml", d)
    code, _, err = run_main(["run", scene, "--out", tmp_path / "out", "--quiet"])
    assert code == 2 and one_paragraph(err) and "bodies[0].file" in err and str(p) in err, err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


# ---------------------------------------------------------------- --out that cannot be written
def test_hull_out_on_a_full_disk_leaves_nothing(tmp_path, monkeypatch):
    def enospc(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", enospc)  # where a full disk shows up with delayed allocation
    out = tmp_path / "o.h5"
    code, _, err = run_main(["hull", "--wigley", "--element-size", 0.05, "--out", out, "--quiet"])
    assert code == 2 and one_paragraph(err) and "No space left on device" in err and str(out) in err, err
    assert list(tmp_path.iterdir()) == []  # neither the file nor atomic_path's temporary


def test_hull_out_full_while_writing_the_data(tmp_path, monkeypatch):
    calls = []
    original = h5py.Group.create_dataset

    def create(self, *a, **k):
        calls.append(a[0])
        if len(calls) == 3:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return original(self, *a, **k)

    monkeypatch.setattr(h5py.Group, "create_dataset", create)
    out = tmp_path / "o.h5"
    out.write_bytes(b"previous result")
    code, _, err = run_main(["hull", "--wigley", "--element-size", 0.05, "--out", out, "--quiet"])
    assert code == 2 and "No space left" in err and one_paragraph(err), err
    assert out.read_bytes() == b"previous result" and sorted(p.name for p in tmp_path.iterdir()) == ["o.h5"]


@pytest.mark.parametrize("where", ["/proc/shipwave_hull.h5", "FILE/sub/x.h5"])
def test_hull_out_not_writable(tmp_path, where):
    (tmp_path / "FILE").write_text("a file")
    out = where.replace("FILE", str(tmp_path / "FILE"))
    code, _, err = run_main(["hull", "--wigley", "--element-size", 0.05, "--out", out, "--quiet"])
    assert code == 2 and one_paragraph(err) and "--out" in err, err
    assert not os.path.exists(out)
