"""Mesh files of ``shipwave hull``: the same hull as STL/OBJ/PLY gives the same elements' totals."""
from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest
import trimesh

from shipwave.hull import make_body

E = 0.02
KEYS = ["n_elements", "total_area", "displaced_volume", "wetted_surface", "waterplane_area",
        "block_coefficient", "length_wl", "beam_wl", "draft"]


@pytest.fixture(scope="module")
def wigley():
    return make_body("wigley", element_size=E)


@pytest.mark.parametrize("ext", ["stl", "obj", "ply"])
def test_exported_wigley_gives_the_same_totals(wigley, tmp_path, ext):
    path = tmp_path / f"wigley.{ext}"
    # STL stores float32 and one vertex triple per facet: the stage must merge them back
    trimesh.Trimesh(wigley.vertices, wigley.faces, process=False).export(str(path))
    el = make_body("file", path=path, element_size=E)
    a, b = el.attrs, wigley.attrs
    assert a["n_elements"] == b["n_elements"]
    for k in KEYS[1:]:
        assert a[k] == pytest.approx(b[k], rel=2e-6), k
    np.testing.assert_allclose(a["centre_of_buoyancy"], b["centre_of_buoyancy"], atol=1e-7)
    assert a["source_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    assert a["kind"] == "file" and a["units"] == "m"


def test_millimetre_file_with_units_mm(wigley, tmp_path):
    path = tmp_path / "wigley_mm.stl"
    trimesh.Trimesh(wigley.vertices * 1000.0, wigley.faces, process=False).export(str(path))
    el = make_body("file", path=path, units="mm", element_size=E)
    assert el.attrs["units"] == "mm"
    assert el.attrs["displaced_volume"] == pytest.approx(wigley.attrs["displaced_volume"], rel=2e-6)
    assert el.attrs["n_elements"] == wigley.n


def test_coarse_file_is_refined_to_the_target(tmp_path):
    path = tmp_path / "box.stl"
    trimesh.creation.box(bounds=[[0, 0, -0.3], [1.0, 0.5, 0.2]]).export(str(path))
    el = make_body("file", path=path, element_size=0.05)
    assert el.attrs["element_size_max"] <= 0.05
    assert el.attrs["displaced_volume"] == pytest.approx(0.15, rel=1e-6)
    assert "refined from 12 to" in el.attrs["repairs"]


def test_transforms_scale_rotate_translate(tmp_path):
    path = tmp_path / "box.stl"
    trimesh.creation.box(bounds=[[0, 0, -1.0], [4.0, 1.0, 1.0]]).export(str(path))
    el = make_body("file", path=path, element_size=0.2, scale=0.5, rotate_z=90.0, translate=(1.0, 0.0, 0.0))
    lo, hi = el.vertices.min(axis=0), el.vertices.max(axis=0)
    np.testing.assert_allclose(lo, [0.5, 0.0, -0.5], atol=1e-6)
    np.testing.assert_allclose(hi, [1.0, 2.0, 0.5], atol=1e-6)
    a = el.attrs
    assert a["displaced_volume"] == pytest.approx(0.5, rel=1e-6)
    # length/beam are measured along the rotated body axes
    assert (a["length_wl"], a["beam_wl"]) == pytest.approx((2.0, 0.5), rel=1e-6)


DTMB = Path(__file__).resolve().parents[2] / "data" / "dtmb5415" / "dtmb5415_fullscale_NavalToolbox.stl"


def test_dtmb5415_against_navaltoolbox_hydrostatics():
    # independent reference (tests/data/dtmb5415/README.txt): NavalToolbox's test of this STL at
    # draft 6.15 m above the baseline z = 0 (the sonar dome reaches z = -3.02)
    el = make_body("file", path=DTMB, element_size=50.0, waterline=6.15, baseline=0.0)
    a = el.attrs
    assert "merged" in a["repairs"] and "inverted" not in a["repairs"]
    assert a["length_wl"] == pytest.approx(142.18, rel=2e-3)
    assert a["beam_wl"] == pytest.approx(19.06, rel=2e-3)
    assert a["displaced_volume"] == pytest.approx(8424.0, rel=1e-2)
    assert a["wetted_surface"] == pytest.approx(2972.6, rel=1e-2)
    assert a["block_coefficient"] == pytest.approx(0.506, rel=1e-2)
    assert a["draft"] == pytest.approx(6.15)
