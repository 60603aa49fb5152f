"""Tests for solver.io.snapshot: HDF5 round trip and the XDMF index."""

import os
import shutil
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

import solver.io.snapshot as snapshot_mod
from solver.io import SnapshotWriter, read_snapshot

# XDMF (NumberType, Precision) for every numpy dtype the writer may emit.
_XDMF_TYPES = {("Float", "8"): np.float64, ("Float", "4"): np.float32,
               ("Int", "8"): np.int64, ("Int", "4"): np.int32,
               ("Char", "1"): np.int8, ("UChar", "1"): np.uint8}


def make_fields(n, seed=0, extra=True):
    rng = np.random.default_rng(seed)
    fields = {
        "position": rng.random((n, 3)), "velocity": rng.standard_normal((n, 3)),
        "density": 1000.0 + rng.standard_normal(n), "pressure": rng.standard_normal(n),
        "id": np.arange(n, dtype=np.int64) + 10**12,
        "kind": rng.integers(0, 3, n).astype(np.int8),
    }
    if extra:
        fields["vorticity"] = rng.standard_normal((n, 3))
        fields["h_over_dx"] = rng.random(n).astype(np.float32)
    return fields


def check_xdmf(xdmf_path, expected):
    """Validate the index against the HDF5 files; `expected` = [(step, time, n)]."""
    root = ET.parse(xdmf_path).getroot()
    assert root.tag == "Xdmf" and root.get("Version") == "3.0"
    (collection,) = root.findall("./Domain/Grid")
    assert collection.get("GridType") == "Collection"
    assert collection.get("CollectionType") == "Temporal"
    grids = collection.findall("Grid")
    assert [float(g.find("Time").get("Value")) for g in grids] == [t for _, t, _ in expected]
    for grid, (step, _, n) in zip(grids, expected):
        assert grid.get("GridType") == "Uniform" and str(step) in grid.get("Name")
        topo = grid.find("Topology")
        assert topo.get("TopologyType") == "Polyvertex"
        assert int(topo.get("NumberOfElements")) == n
        assert grid.find("Geometry").get("GeometryType") == "XYZ"
        geo_ref = grid.find("Geometry/DataItem").text.strip()
        assert geo_ref == f"snapshots/particles_{step:08d}.h5:/position"
        for attr in grid.findall("Attribute"):
            assert attr.get("Center") == "Node"
            ncomp = 3 if attr.get("AttributeType") == "Vector" else 1
            assert attr.get("AttributeType") in ("Scalar", "Vector")
            item = attr.find("DataItem")
            assert item.text.strip().endswith(":/" + attr.get("Name"))
            assert item.get("Dimensions") == (f"{n} 3" if ncomp == 3 else f"{n}")
        items = grid.iter("DataItem")
        for item in items:
            assert item.get("Format") == "HDF"
            filename, dataset = item.text.strip().split(":", 1)
            assert not os.path.isabs(filename)
            h5_path = xdmf_path.parent / filename  # relative to the xdmf folder
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            dtype = _XDMF_TYPES[(item.get("NumberType"), item.get("Precision"))]
            with h5py.File(h5_path, "r") as h5:
                assert dataset in h5, (h5_path, dataset)
                assert h5[dataset].shape == dims
                assert h5[dataset].dtype == np.dtype(dtype)
    return grids


def test_round_trip_exact(tmp_path):
    fields = make_fields(57)
    writer = SnapshotWriter(tmp_path)
    path = writer.write(12, 0.125, fields)
    assert path == tmp_path / "snapshots" / "particles_00000012.h5"
    data = read_snapshot(path)
    assert data.pop("time") == 0.125 and data.pop("step") == 12
    assert set(data) == set(fields)
    for name, arr in fields.items():
        assert data[name].dtype == arr.dtype, name
        np.testing.assert_array_equal(data[name], arr)
    with h5py.File(path, "r") as h5:
        assert h5.attrs["n_particles"] == 57


def test_xdmf_lists_all_snapshots_and_references_valid(tmp_path):
    writer = SnapshotWriter(tmp_path, prefix="particles")
    expected = []
    for k, (step, time, n) in enumerate([(0, 0.0, 10), (50, 0.1, 12), (100, 0.30000000000000004, 9)]):
        writer.write(step, time, make_fields(n, seed=k))
        expected.append((step, time, n))
        check_xdmf(tmp_path / "particles.xdmf", expected)
    assert [(s, t) for s, t, _ in writer.snapshots] == [(s, t) for s, t, _ in expected]
    assert writer.last_good == tmp_path / "snapshots" / "particles_00000100.h5"
    grid = ET.parse(tmp_path / "particles.xdmf").getroot().find("./Domain/Grid/Grid")
    types = {a.get("Name"): (a.get("AttributeType"), a.find("DataItem").get("NumberType"),
                             a.find("DataItem").get("Precision")) for a in grid.iter("Attribute")}
    assert types["id"] == ("Scalar", "Int", "8")
    assert types["kind"] == ("Scalar", "Char", "1")
    assert types["velocity"] == ("Vector", "Float", "8")
    assert types["h_over_dx"] == ("Scalar", "Float", "4")


def test_folder_can_be_moved(tmp_path):
    run = tmp_path / "run"
    writer = SnapshotWriter(run)
    writer.write(1, 0.5, make_fields(5))
    moved = tmp_path / "elsewhere" / "run_copy"
    shutil.move(str(run), str(moved))
    check_xdmf(moved / "particles.xdmf", [(1, 0.5, 5)])


def test_new_run_starts_fresh_index(tmp_path):
    first = SnapshotWriter(tmp_path)
    first.write(1, 0.1, make_fields(4))
    first.write(2, 0.2, make_fields(4))
    second = SnapshotWriter(tmp_path)
    assert second.snapshots == [] and second.last_good is None
    second.write(7, 3.0, make_fields(6))
    check_xdmf(tmp_path / "particles.xdmf", [(7, 3.0, 6)])


def test_large_arrays_compressed_small_not(tmp_path):
    writer = SnapshotWriter(tmp_path)
    path = writer.write(0, 0.0, make_fields(4000, extra=False))  # 12000 > 10k
    with h5py.File(path, "r") as h5:
        assert h5["position"].compression == "gzip"
        assert h5["position"].compression_opts == 1 and h5["position"].shuffle
        assert h5["density"].compression is None  # 4000 elements


def test_failed_write_keeps_previous_files(tmp_path, monkeypatch):
    writer = SnapshotWriter(tmp_path)
    good = writer.write(3, 0.3, make_fields(8))
    xdmf_before = (tmp_path / "particles.xdmf").read_bytes()
    original = snapshot_mod._create
    calls = []

    def failing_create(h5, name, arr, force=False):
        calls.append(name)
        if len(calls) == 3:
            raise OSError("disk full (simulated)")
        original(h5, name, arr, force)

    monkeypatch.setattr(snapshot_mod, "_create", failing_create)
    good_bytes = good.read_bytes()
    with pytest.raises(OSError):
        writer.write(3, 0.3, make_fields(8, seed=1))  # same step: would overwrite
    calls.clear()
    with pytest.raises(OSError):
        writer.write(4, 0.4, make_fields(8))
    assert good.read_bytes() == good_bytes
    assert not (tmp_path / "snapshots" / "particles_00000004.h5").exists()
    assert (tmp_path / "particles.xdmf").read_bytes() == xdmf_before
    assert writer.last_good == good and len(writer.snapshots) == 1
    tmp_files = [p for p in tmp_path.rglob("*") if p.name.endswith(".tmp")]
    assert tmp_files == []


@pytest.mark.parametrize("mutate, exc", [
    (lambda f: f.pop("kind"), KeyError),
    (lambda f: f.update(density=f["density"][:-1]), ValueError),
    (lambda f: f.update(id=f["id"].astype(float)), TypeError),
    (lambda f: f.update(kind=f["id"]), ValueError),  # values do not fit in int8
    (lambda f: f.update(flags=np.zeros(5, dtype=bool)), ValueError),
    (lambda f: f.update(time=np.zeros(5)), ValueError),  # reserved name
])
def test_invalid_fields_rejected(tmp_path, mutate, exc):
    fields = make_fields(5)
    mutate(fields)
    with pytest.raises(exc):
        SnapshotWriter(tmp_path).write(0, 0.0, fields)
    assert list((tmp_path / "snapshots").iterdir()) == []


def test_compatible_dtypes_are_cast(tmp_path):
    fields = make_fields(5, extra=False)
    fields["id"] = np.arange(5, dtype=np.int32)
    fields["kind"] = np.array([0, 1, 0, 2, 0])  # int64 with small values
    data = read_snapshot(SnapshotWriter(tmp_path).write(0, 0.0, fields))
    assert data["id"].dtype == np.int64 and data["kind"].dtype == np.int8
    np.testing.assert_array_equal(data["kind"], [0, 1, 0, 2, 0])


def test_xdmf_number_types():
    from solver.io import xdmf_number_type
    assert xdmf_number_type(np.float64) == ("Float", "8")
    assert xdmf_number_type(np.float32) == ("Float", "4")
    assert xdmf_number_type(np.int64) == ("Int", "8")
    assert xdmf_number_type(np.int8) == ("Char", "1")
    assert xdmf_number_type(np.uint8) == ("UChar", "1")
    assert xdmf_number_type(np.uint32) == ("UInt", "4")


def test_xdmf_has_explicit_vertex_connectivity(tmp_path):
    SnapshotWriter(tmp_path).write(0, 0.0, make_fields(6))
    text = (tmp_path / "particles.xdmf").read_text()
    assert text.startswith('<?xml version="1.0"')
    topo = ET.fromstring(text).find(".//Topology")
    filename, dataset = topo.find("DataItem").text.split(":", 1)
    with h5py.File(tmp_path / filename, "r") as h5:
        np.testing.assert_array_equal(h5[dataset][()], np.arange(6))
