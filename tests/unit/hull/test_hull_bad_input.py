"""Bad input of ``shipwave hull``: exit code 2 and one clear paragraph each."""
from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
import trimesh

from shipwave.hull import HullError, make_body, read_elements
from shipwave.hull.parametric import wigley_mesh

from hull_testutil import box_triangles, one_paragraph, run_cli, signed_volume, write_mesh


def fails(tmp_path, *args, match):
    code, out, err = run_cli(*args, "--out", tmp_path / "o.h5")
    assert code == 2, (out, err)
    assert one_paragraph(err) and err.startswith("shipwave hull: "), err
    for m in ([match] if isinstance(match, str) else match):
        assert m in err, err
    assert not (tmp_path / "o.h5").exists()
    return err


def test_missing_file(tmp_path):
    fails(tmp_path, tmp_path / "nope.stl", "--element-size", 0.1,
          match=[f"Hull file {tmp_path / 'nope.stl'}", "does not exist", "Fix:"])


def test_folder_instead_of_file(tmp_path):
    (tmp_path / "d.stl").mkdir()
    fails(tmp_path, tmp_path / "d.stl", "--element-size", 0.1, match="is a folder")


def test_unreadable_file(tmp_path):
    p = tmp_path / "garbage.stl"
    p.write_bytes(bytes(range(256)) * 3)
    fails(tmp_path, p, "--element-size", 0.1, match=["not a valid STL file", "768 bytes"])
    q = tmp_path / "broken.ply"
    q.write_text("ply\nformat ascii 1.0\nelement vertex 2\n")
    fails(tmp_path, q, "--element-size", 0.1, match="could not be read as PLY")


def test_unsupported_format(tmp_path):
    p = tmp_path / "hull.igs"
    p.write_text("IGES")
    fails(tmp_path, p, "--element-size", 0.1, match=["unsupported format '.igs'", "STL, OBJ or PLY", "gmsh"])


def test_empty_files(tmp_path):
    (tmp_path / "zero.stl").write_bytes(b"")
    fails(tmp_path, tmp_path / "zero.stl", "--element-size", 0.1, match="the file is empty (0 bytes)")
    (tmp_path / "none.stl").write_text("solid x\nendsolid x\n")
    fails(tmp_path, tmp_path / "none.stl", "--element-size", 0.1, match="contains no triangles")


def test_degenerate_mesh(tmp_path):
    # every triangle collapsed onto a line
    V = np.array([[0.0, 0, 0], [0.5, 0, 0], [1.0, 0, 0], [1.5, 0, 0]])
    F = np.array([[0, 1, 2], [1, 2, 3], [0, 2, 3]])
    p = tmp_path / "line.obj"
    p.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in V) + "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in F))
    fails(tmp_path, p, "--element-size", 0.1, match=["degenerate", "zero area"])
    # a closed but flat surface: a square pillow, the two sides with different diagonals
    p2 = tmp_path / "flat.obj"
    p2.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 2 1 4\nf 2 4 3\n")
    fails(tmp_path, p2, "--element-size", 0.1, match=["degenerate", "encloses no volume"])


def test_some_degenerate_faces_are_dropped_and_reported(tmp_path):
    V, F = box_triangles()
    F = np.vstack([F, [[0, 0, 1]]])  # a face collapsed onto an edge
    p = tmp_path / "box.obj"
    p.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in V) + "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in F))
    code, out, err = run_cli(p, "--element-size", 0.2, "--out", tmp_path / "o.h5")
    assert code == 0, err
    assert "degenerate" in err


def test_open_mesh_refused_with_the_reason(tmp_path):
    # a Wigley without its deck lid: a large open loop at the deck
    V, F = wigley_mesh(element_size=0.05)
    tri = V[F]
    keep = ~np.all(np.isclose(tri[:, :, 2], tri[:, :, 2].max()), axis=1)
    p = write_mesh(tmp_path / "open.stl", V, F[keep])
    err = fails(tmp_path, p, "--element-size", 0.05,
                match=["not closed", "boundary edges", "open loop", "perimeter", "--open-sheet"])
    assert "z in [0.0315, 0.0315]" in err  # says where the hole is


def test_small_hole_is_repaired_and_reported(tmp_path):
    V, F = box_triangles()
    p = write_mesh(tmp_path / "holed.stl", V, F[1:])  # one triangle missing
    code, out, err = run_cli(p, "--element-size", 0.2, "--out", tmp_path / "o.h5")
    assert code == 0, err
    assert "not closed: filled 1 small hole" in err
    el = read_elements(tmp_path / "o.h5")
    assert el.attrs["displaced_volume"] == pytest.approx(1.0 * 0.6 * 0.5, rel=1e-6)
    assert any("filled" in r for r in json.loads(el.attrs["repairs"]))


def test_inverted_normals_fixed_and_reported(tmp_path):
    V, F = box_triangles()
    p = write_mesh(tmp_path / "inverted.obj", V, F[:, ::-1])
    assert signed_volume(V, F[:, ::-1]) < 0
    code, out, err = run_cli(p, "--element-size", 0.2, "--out", tmp_path / "o.h5")
    assert code == 0, err
    assert "inverted normals" in err
    el = read_elements(tmp_path / "o.h5")
    assert signed_volume(el.vertices, el.faces) == pytest.approx(1.0 * 0.6 * 0.75, rel=1e-6)
    assert el.attrs["displaced_volume"] == pytest.approx(0.3, rel=1e-6)


def test_inconsistent_winding_fixed_and_reported(tmp_path):
    V, F = box_triangles()
    F = F.copy()
    F[[0, 5]] = F[[0, 5]][:, ::-1]
    p = write_mesh(tmp_path / "mixed.obj", V, F)
    code, out, err = run_cli(p, "--element-size", 0.2, "--out", tmp_path / "o.h5")
    assert code == 0, err
    assert "inconsistent winding: 2 faces were flipped" in err
    el = read_elements(tmp_path / "o.h5")
    assert trimesh.Trimesh(el.vertices, el.faces).is_winding_consistent
    assert el.attrs["displaced_volume"] == pytest.approx(0.3, rel=1e-6)


def test_non_manifold_refused(tmp_path):
    V, F = box_triangles()
    fin_v = np.vstack([V, [[0.5, 0.3, 2.0]]])
    F2 = np.vstack([F, [[0, 1, len(V)]]])  # a fin on an existing edge: edge used by 3 faces
    p = write_mesh(tmp_path / "fin.obj", fin_v, F2)
    fails(tmp_path, p, "--element-size", 0.2, match=["not a closed manifold", "more than two faces"])


def test_hull_not_crossing_the_waterline(tmp_path):
    fails(tmp_path, "--wigley", "--element-size", 0.05, "--translate", 0, 0, 0.5,
          match=["does not cross the waterline", "wholly above", "--translate"])
    fails(tmp_path, "--box", 0, 0, -1, 1, 1, -0.5, "--element-size", 0.2,
          match=["does not cross the waterline", "wholly below", "--submerged"])
    code, _, err = run_cli("--box", 0, 0, -1, 1, 1, -0.5, "--element-size", 0.2, "--submerged",
                           "--out", tmp_path / "sub.h5")
    assert code == 0, err
    code, _, err = run_cli("--box", 0, 0, 1, 1, 1, 2, "--element-size", 0.2, "--no-hydrostatics",
                           "--out", tmp_path / "dry.h5")
    assert code == 0, err
    assert read_elements(tmp_path / "dry.h5").attrs["hydrostatics_computed"] is False


def test_wrong_units(tmp_path):
    V, F = wigley_mesh(L=82.0, B=15.2, T=5.2, element_size=2.0)
    p = write_mesh(tmp_path / "alliance_mm.stl", V * 1000.0, F)  # written in mm
    err = fails(tmp_path, p, "--element-size", 2.0, match=["82000 m long", "--units mm", "82 m with --units mm"])
    assert "unit is probably wrong" in err
    code, _, err = run_cli(p, "--units", "mm", "--element-size", 2.0, "--out", tmp_path / "ok.h5")
    assert code == 0, err
    with h5py.File(tmp_path / "ok.h5") as h:
        assert h.attrs["length_wl"] == pytest.approx(82.0, rel=1e-6)
        assert h.attrs["units"] == "mm"
    fails(tmp_path, p, "--units", "furlong", "--element-size", 2.0, match="unknown unit 'furlong'")


def test_bad_options(tmp_path):
    fails(tmp_path, "--wigley", match=["--element-size", "missing", "--scene"])
    fails(tmp_path, "--wigley", "--element-size", -1, match=["--element-size", "positive"])
    fails(tmp_path, "--wigley", "--ruled", "--element-size", 0.1, match="more than one body")
    fails(tmp_path, "--element-size", 0.1, match="no body given")
    fails(tmp_path, "--wigley", "--element-size", 1e-5, match=["would make about", "larger --element-size"])
    fails(tmp_path, "--box", 1, 0, 0, 0, 1, 1, "--element-size", 0.1, match="LO < HI")
    fails(tmp_path, "--ruled", "--fluid-side", "up", "--element-size", 0.5, match="'up' is not a direction")
    sheet = tmp_path / "plate.obj"
    sheet.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n")
    fails(tmp_path, sheet, "--open-sheet", "--fluid-side", "+x", "--element-size", 0.5, match="parallel to the sheet")
    fails(tmp_path, sheet, "--open-sheet", "--element-size", 0.5, match="needs the side the fluid is on")
    code, _, err = run_cli(sheet, "--open-sheet", "--fluid-side", "0", "0", "-1", "--element-size", 0.5,
                           "--out", tmp_path / "plate.h5")
    assert code == 0 and "flipped" in err
    el = read_elements(tmp_path / "plate.h5")
    assert el.attrs["closed"] is False and np.allclose(el.normal, [0, 0, -1])
    fails(tmp_path, "--wigley", "--scene", tmp_path / "no.yaml", match="option --scene")
    code, _, err = run_cli("--wigley", "--element-size", 0.1, "--out", tmp_path / "no" / "dir" / "x.h5")
    assert code == 2 and "does not exist" in err


def test_api_raises_hull_error():
    with pytest.raises(HullError, match="unknown body kind"):
        make_body("sphere", element_size=0.1)
    with pytest.raises(HullError, match="option --L: must be a positive number"):
        make_body("wigley", L=-1.0, element_size=0.1)
    with pytest.raises(HullError, match="needs both corners"):
        make_body("box", lo=(0, 0, 0), element_size=0.1)


def test_missing_trimesh_gives_the_install_hint(monkeypatch):
    import sys

    from shipwave.hull.errors import require_trimesh

    monkeypatch.setitem(sys.modules, "trimesh", None)  # import trimesh -> ImportError
    with pytest.raises(HullError, match=r"pip install -e '\.\[hull\]'"):
        require_trimesh()
