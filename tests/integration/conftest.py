"""Helpers for the end-to-end tests of the ``shipwave run`` command line.

The tests drive the real CLI on a tiny scene (the quasi-2D dam break with
``--scale 2``: 400 particles) for a few hundredths of a simulated second.
Compiling the numba kernels costs 10-20 s once per process (less with the
on-disk cache), so the test modules share one run per scenario through
module-scoped fixtures and run the CLI in-process wherever a separate process
is not essential.

Helper functions live in this module; tests reach them through the
``helpers`` fixture (``helpers.check_xdmf(...)``), because two ``conftest``
modules (tests/ and tests/integration/) cannot both be imported by name.
"""
from __future__ import annotations

import contextlib
import io
import json
import math
import os
import re
import sys
import time
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
CASE = REPO / "config" / "cases" / "dam_break_quasi2d.yaml"
#: dx multiplier for all quick runs: dx = 0.01 m, 10 x 2 x 20 = 400 particles
SCALE = "2"
#: the fields every snapshot must hold: name -> (numpy dtype, trailing shape)
SNAPSHOT_FIELDS = {
    "position": (np.float64, (3,)), "velocity": (np.float64, (3,)),
    "density": (np.float64, ()), "pressure": (np.float64, ()),
    "id": (np.int64, ()), "kind": (np.int8, ()),
}
#: XDMF NumberType/Precision for numpy dtype kinds/sizes (see solver/io/xdmf.py)
_XDMF_TYPES = {("Float", "8"): np.dtype(np.float64), ("Float", "4"): np.dtype(np.float32),
               ("Int", "8"): np.dtype(np.int64), ("Int", "4"): np.dtype(np.int32),
               ("Char", "1"): np.dtype(np.int8), ("UChar", "1"): np.dtype(np.uint8)}
#: "Run stopped at step 28, t = 0.0268412 s: <cause>; particle ids [360, 380] ..."
BLOWUP_RE = re.compile(r"Run stopped at step (?P<step>\d+), t = (?P<time>[-+0-9.eE]+) s: "
                       r"(?P<cause>.+?); particle ids \[(?P<ids>[\d, ]*)\]")


# ---------------------------------------------------------------- running the CLI
@dataclass
class CliResult:
    """Outcome of one CLI invocation (in-process or subprocess)."""
    code: int
    stdout: str
    stderr: str
    out: Path | None = None
    seconds: float = 0.0
    warnings: list = field(default_factory=list)


def exit_status(exc: SystemExit) -> int:
    """The process exit status the interpreter would produce for ``exc``.

    ``SystemExit(None)`` -> 0, ``SystemExit(int)`` -> that int, anything else
    (e.g. a message string) -> 1, with the message printed to stderr.
    """
    code = exc.code
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


def run_cli(argv: list[str], out: Path | None = None) -> CliResult:
    """Run ``shipwave.cli.main(argv)`` in this process, capturing stdout/stderr/warnings.

    Usable from module-scoped fixtures (where ``capsys`` is not available).
    Exceptions other than SystemExit propagate: an unexpected traceback is a
    test failure.
    """
    from shipwave.cli import main

    so, se = io.StringIO(), io.StringIO()
    t0 = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught, \
            contextlib.redirect_stdout(so), contextlib.redirect_stderr(se):
        warnings.simplefilter("always")
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:
            code = exit_status(exc)
    return CliResult(code=code, stdout=so.getvalue(), stderr=se.getvalue(), out=out,
                     seconds=time.perf_counter() - t0, warnings=list(caught))


def run_cli_capsys(argv: list[str], capsys) -> CliResult:
    """Like :func:`run_cli` but lets pytest's ``capsys`` capture the output."""
    from shipwave.cli import main

    capsys.readouterr()  # discard anything printed before
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:
        code = exit_status(exc)
    cap = capsys.readouterr()
    return CliResult(code=code, stdout=cap.out, stderr=cap.err)


def quick_run_args(out: Path, t_end: float, *sets: str, scene: Path = CASE,
                   scale: str = SCALE, quiet: bool = True) -> list[str]:
    """``run SCENE --out OUT --scale S --t-end T [--set k=v ...] [--quiet]``."""
    argv = ["run", str(scene), "--out", str(out), "--scale", scale, "--t-end", repr(float(t_end))]
    for s in sets:
        argv += ["--set", s]
    if quiet:
        argv.append("--quiet")
    return argv


def shipwave_command() -> list[str]:
    """argv prefix that starts the installed ``shipwave`` console script of this venv."""
    script = Path(sys.executable).with_name("shipwave")
    if script.exists():
        return [str(script)]
    return [sys.executable, "-m", "shipwave.cli"]  # pragma: no cover - not an installed venv


def subprocess_env() -> dict:
    env = dict(os.environ)
    env.setdefault("PYTHONUNBUFFERED", "1")
    return env


# ---------------------------------------------------------------- file checks
def tmp_files(root: Path) -> list[Path]:
    """Every file under ``root`` whose name ends with '.tmp' (hidden ones included)."""
    found = []
    for dirpath, _dirs, files in os.walk(root):
        found += [Path(dirpath) / f for f in files if f.endswith(".tmp")]
    return sorted(found)


def is_temp_name(path: Path) -> bool:
    """Name pattern of solver.io.atomic's temporary files: '.<name>.<random>.tmp'."""
    return path.name.startswith(".") and path.name.endswith(".tmp")


def _reject_constant(name):
    raise ValueError(f"non-standard JSON constant {name}")


def load_json_strict(path: Path):
    """Parse a JSON file, refusing NaN/Infinity (which strict JSON does not have)."""
    text = Path(path).read_text(encoding="utf-8")
    return json.loads(text, parse_constant=_reject_constant)


def read_h5_dataset_ref(xdmf_dir: Path, ref: str) -> tuple[Path, str]:
    """'snapshots/x.h5:/position' -> (absolute h5 path, dataset name)."""
    ref = ref.strip()
    fname, sep, dset = ref.partition(":")
    assert sep and dset.startswith("/"), f"bad HDF reference {ref!r}"
    assert not Path(fname).is_absolute(), f"HDF reference {ref!r} is absolute (folder not movable)"
    return (xdmf_dir / fname).resolve(), dset


@dataclass
class XdmfGrid:
    name: str
    time: float
    n: int
    h5: Path
    attributes: list


def check_xdmf(path: Path, expect_name: str | None = None) -> list[XdmfGrid]:
    """Parse an XDMF index and check it against the HDF5 files it references.

    Asserts: well-formed XML with an ``Xdmf`` 3.0 root, one temporal
    collection, each grid with Time, Polyvertex topology, XYZ geometry;
    every DataItem is Format="HDF", its file exists, its dataset exists and
    has the shape of Dimensions and the dtype of NumberType/Precision; times
    strictly increase; the HDF5 ``time`` attribute equals the grid's Time.
    Returns one :class:`XdmfGrid` per grid.
    """
    path = Path(path)
    root = ET.parse(path).getroot()  # raises ParseError when not well-formed
    assert root.tag == "Xdmf" and root.get("Version") == "3.0", (root.tag, root.attrib)
    domains = root.findall("Domain")
    assert len(domains) == 1
    collections = domains[0].findall("Grid")
    assert len(collections) == 1
    coll = collections[0]
    assert coll.get("GridType") == "Collection" and coll.get("CollectionType") == "Temporal"
    if expect_name is not None:
        assert coll.get("Name") == expect_name
    grids = []
    for g in coll.findall("Grid"):
        assert g.get("GridType") == "Uniform"
        t_el = g.find("Time")
        assert t_el is not None
        t = float(t_el.get("Value"))
        topo = g.find("Topology")
        assert topo is not None and topo.get("TopologyType") == "Polyvertex"
        assert topo.get("NodesPerElement") == "1"
        n = int(topo.get("NumberOfElements"))
        geom = g.find("Geometry")
        assert geom is not None and geom.get("GeometryType") == "XYZ"
        items = [("topology", topo.find("DataItem")), ("geometry", geom.find("DataItem"))]
        attrs = []
        for a in g.findall("Attribute"):
            assert a.get("Center") == "Node"
            attrs.append(a.get("Name"))
            items.append((a.get("Name"), a.find("DataItem")))
        h5_files = set()
        for what, item in items:
            assert item is not None, f"{path}: grid {g.get('Name')}: no DataItem for {what}"
            assert item.get("Format") == "HDF"
            h5path, dset = read_h5_dataset_ref(path.parent, item.text or "")
            h5_files.add(h5path)
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            assert dims[0] == n, f"{what}: Dimensions {dims} but NumberOfElements {n}"
            want = _XDMF_TYPES[(item.get("NumberType"), item.get("Precision"))]
            assert h5path.is_file(), f"{path}: {what} refers to missing file {h5path}"
            with h5py.File(h5path, "r") as h5:
                assert dset in h5, f"{h5path} has no dataset {dset} (referenced by {path})"
                ds = h5[dset]
                assert ds.shape == dims, f"{h5path}:{dset} shape {ds.shape}, XDMF says {dims}"
                assert ds.dtype == want, f"{h5path}:{dset} dtype {ds.dtype}, XDMF says {want}"
            if what == "geometry":
                assert dims == (n, 3)
        assert len(h5_files) == 1, f"grid {g.get('Name')} spans several files: {h5_files}"
        h5path = h5_files.pop()
        with h5py.File(h5path, "r") as h5:
            assert float(h5.attrs["time"]) == t, (h5path, float(h5.attrs["time"]), t)
            assert int(h5.attrs["n_particles"]) == n
            assert g.get("Name") == f"step_{int(h5.attrs['step']):08d}"
        grids.append(XdmfGrid(g.get("Name"), t, n, h5path, attrs))
    times = [g.time for g in grids]
    assert all(b > a for a, b in zip(times, times[1:])), f"{path}: times not increasing: {times}"
    return grids


def check_snapshot(path: Path, n: int | None = None, domain=None) -> dict:
    """Read a snapshot with solver.io.read_snapshot and check fields, shapes, dtypes, finiteness."""
    from solver.io import read_snapshot

    snap = read_snapshot(path)
    n = int(snap["position"].shape[0]) if n is None else n
    for name, (dtype, trailing) in SNAPSHOT_FIELDS.items():
        assert name in snap, f"{path}: no field {name!r}"
        arr = snap[name]
        assert arr.shape == (n, *trailing), f"{path}:{name} shape {arr.shape}"
        assert arr.dtype == np.dtype(dtype), f"{path}:{name} dtype {arr.dtype}"
        if arr.dtype.kind == "f":
            assert np.isfinite(arr).all(), f"{path}:{name} has non-finite values"
    assert isinstance(snap["time"], float) and math.isfinite(snap["time"])
    assert isinstance(snap["step"], int) and snap["step"] >= 0
    assert sorted(snap["id"].tolist()) == list(range(n)), f"{path}: ids are not a permutation of 0..{n - 1}"
    assert (snap["kind"] == 0).all()  # fluid only
    assert (snap["density"] > 0).all()
    with h5py.File(path, "r") as h5:
        assert int(h5.attrs["n_particles"]) == n
        assert "xdmf/connectivity" in h5
        assert np.array_equal(h5["xdmf/connectivity"][()], np.arange(n))
    if domain is not None:
        lo, hi = (np.asarray(v, dtype=float) for v in domain)
        x = snap["position"]
        assert (x >= lo - 1e-12).all() and (x <= hi + 1e-12).all(), f"{path}: particles outside {lo}..{hi}"
    return snap


def check_diagnostics(path: Path) -> dict:
    """Parse diagnostics.csv with solver.io.read_diagnostics and check its basic structure."""
    from solver.diagnostics import COLUMNS
    from solver.io import read_diagnostics

    d = read_diagnostics(path)
    assert list(d) == COLUMNS, f"{path}: columns {list(d)}"
    n = len(d["time"])
    assert n >= 1
    assert all(len(v) == n for v in d.values())
    for name in ("step", "n_fluid", "n_ghost", "gradient_fallbacks", "wall_corrections"):
        assert d[name].dtype == np.int64, f"{name}: {d[name].dtype}"
    for name, v in d.items():
        if v.dtype.kind == "f":
            assert np.isfinite(v).all(), f"{path}: column {name} has non-finite values"
    assert np.array_equal(d["step"], np.arange(n)), "diagnostics_interval 0 must give one row per step"
    assert d["time"][0] == 0.0
    assert (np.diff(d["time"]) > 0).all()
    return d


def assert_no_traceback(*texts: str) -> None:
    for t in texts:
        assert "Traceback" not in t, t


_THIS_MODULE = sys.modules[__name__]  # captured now: other folders' conftest.py also import as "conftest"


@pytest.fixture(scope="session")
def helpers():
    """This module, so tests can call ``helpers.check_xdmf(...)`` etc."""
    return _THIS_MODULE
