"""The shipwave-hull HDF5 contract: datasets, attributes, orientation, atomic writing."""
from __future__ import annotations

import json

import h5py
import numpy as np
import pytest

from shipwave.hull import HullError, make_body, read_elements, write_elements

CONTRACT_ATTRS = ["format", "format_version", "kind", "closed", "source", "source_sha256", "units",
                  "element_size_target", "element_size_min", "element_size_mean", "element_size_max",
                  "n_elements", "total_area", "waterline_z", "shipwave_version", "git_revision",
                  "created_utc", "options"]
HYDRO_ATTRS = ["displaced_volume", "wetted_surface", "waterplane_area", "centre_of_buoyancy",
               "block_coefficient", "length_wl", "beam_wl", "draft"]


@pytest.fixture(scope="module")
def wigley_file(tmp_path_factory):
    el = make_body("wigley", element_size=0.03)
    path = tmp_path_factory.mktemp("io") / "wigley.h5"
    write_elements(path, el)
    return path, el


def test_file_layout_and_attributes(wigley_file):
    path, el = wigley_file
    with h5py.File(path, "r") as h:
        n = h.attrs["n_elements"]
        assert h["elements/centroid"].shape == (n, 3) and h["elements/centroid"].dtype == np.float64
        assert h["elements/area"].shape == (n,) and h["elements/normal"].shape == (n, 3)
        assert h["mesh/faces"].dtype == np.int64 and h["mesh/faces"].shape == (n, 3)
        assert h["mesh/vertices"].dtype == np.float64
        for k in CONTRACT_ATTRS + HYDRO_ATTRS:
            assert k in h.attrs, k
        assert h.attrs["format"] == "shipwave-hull" and h.attrs["format_version"] == 1
        assert h.attrs["kind"] == "wigley" and bool(h.attrs["closed"]) is True
        assert h.attrs["centre_of_buoyancy"].shape == (3,)
        assert json.loads(h.attrs["options"])["kind"] == "wigley"
        assert h.attrs["element_size_max"] <= h.attrs["element_size_target"]


def test_round_trip_and_face_orientation(wigley_file):
    path, el = wigley_file
    r = read_elements(path)
    for name in ("centroid", "area", "normal", "vertices", "faces"):
        np.testing.assert_array_equal(getattr(r, name), getattr(el, name))
    tri = r.vertices[r.faces]
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    np.testing.assert_allclose(cr / np.linalg.norm(cr, axis=1)[:, None], r.normal, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(r.normal, axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(tri.mean(axis=1), r.centroid, atol=1e-15)
    np.testing.assert_allclose(0.5 * np.linalg.norm(cr, axis=1), r.area, rtol=1e-12)
    assert r.attrs["total_area"] == pytest.approx(r.area.sum(), rel=1e-12)
    assert isinstance(r.attrs["closed"], bool) and r.attrs["n_elements"] == r.n
    # into the fluid = out of the body: the flux of x through the surface is 3 V > 0
    assert float(np.sum(r.area * np.einsum("ij,ij->i", r.normal, r.centroid))) > 0


def test_write_is_atomic_and_leaves_no_temporary(tmp_path, monkeypatch):
    el = make_body("box", lo=(0, 0, -0.1), hi=(0.2, 0.1, 0.05), element_size=0.05)
    path = tmp_path / "box.h5"
    write_elements(path, el)
    before = path.read_bytes()
    import h5py as _h5

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(_h5.Group, "create_dataset", boom)
    with pytest.raises(RuntimeError):
        write_elements(path, el)
    assert path.read_bytes() == before  # the old file is untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["box.h5"]


def test_read_refuses_other_files(tmp_path):
    p = tmp_path / "other.h5"
    with h5py.File(p, "w") as h:
        h.attrs["format"] = "something-else"
    with pytest.raises(HullError, match="not a shipwave-hull file"):
        read_elements(p)
    with pytest.raises(HullError, match="does not exist"):
        read_elements(tmp_path / "missing.h5")
    (tmp_path / "junk.h5").write_bytes(b"not hdf5")
    with pytest.raises(HullError, match="cannot be read"):
        read_elements(tmp_path / "junk.h5")


def test_sheet_file_says_hydrostatics_not_computed(tmp_path):
    write_elements(tmp_path / "r.h5", make_body("ruled", element_size=0.5))
    r = read_elements(tmp_path / "r.h5")
    assert r.attrs["closed"] is False and r.attrs["hydrostatics_computed"] is False
    assert "displaced_volume" not in r.attrs and "open sheet" in r.attrs["hydrostatics_note"]
