"""``shipwave extract`` on a half-domain run with a body through the surface: the footprint masked, the level
next to the body and along its waterline (eta_hull.nc), the map mirrored to full width (eta_mean_full.nc),
CF compliance; and the wave-resistance coefficient of a ship run (wave_resistance_<body>.nc).

The run is synthetic: still water (surface z = 0.15 m) on the lattice of the scene, a box crossing the
surface and the centre plane y = 0 (a mirror wall), faces on the lattice's half spacing, so the exact
level is 0.15 m everywhere, also at the box's faces."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from shipwave.bodies import write_bodies
from shipwave.cli import main
from shipwave.config import load_scene
from solver.io import SnapshotWriter, write_json_atomic

DX, LEVEL = 0.01, 0.15
SCENE = {
    "name": "half_box", "domain": {"min": [0.0, 0.0, 0.0], "max": [0.3, 0.2, 0.3]},
    "walls": [{"axis": "x", "side": "min"}, {"axis": "x", "side": "max"}, {"axis": "y", "side": "min"},
              {"axis": "y", "side": "max"}, {"axis": "z", "side": "min"}],
    "fluid": [{"box": {"min": [0.0, 0.0, 0.0], "max": [0.3, 0.2, LEVEL]}}],
    "bodies": [{"name": "box", "box": {"min": [0.1, -0.05, 0.02], "max": [0.2, 0.05, 0.3]}}],
    "numerics": {"dx": DX}, "run": {"t_end": 0.1},
}
CHECKER = shutil.which("compliance-checker", path=str(Path(sys.executable).parent)) or "compliance-checker"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    from shipwave.scenes import build_scene

    d = tmp_path_factory.mktemp("half_box")
    (d / "scene.yaml").write_text(yaml.safe_dump(SCENE))
    cfg = load_scene(d / "scene.yaml")
    fluid = build_scene(cfg).fluid
    w = SnapshotWriter(d)
    for step, t in ((0, 0.0), (10, 0.1)):
        w.write(step, t, {"position": fluid.x, "velocity": fluid.v, "density": fluid.rho, "pressure": 0 * fluid.rho,
                          "id": fluid.id, "kind": np.zeros(fluid.n, dtype=np.int8)})
    write_bodies(d / "bodies.h5", cfg)
    write_json_atomic(d / "run.json", {"status": "completed", "scene": {"name": "half_box", "dx": DX, "h": 1.33 * DX,
                                       "rho0": 1000.0, "kernel": "gaussian"}, "scene_config": cfg.to_dict(),
                                       "provenance": {"versions": {"numpy": np.__version__}}})
    return d


@pytest.fixture(scope="module")
def products(run_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("extract")
    assert main(["extract", str(run_dir), "--out", str(out), "--z-range", "0.05", "0.25"]) == 0
    return out


def test_footprint_masked_and_level_at_the_faces(products):
    with xr.open_dataset(products / "eta_mean.nc", decode_times=False) as ds:
        x, y, eta = ds.x.values, ds.y.values, ds.eta.values[0]
    gx, gy = np.meshgrid(x, y)
    inside = (gx > 0.1) & (gx < 0.2) & (gy < 0.05)
    assert np.isnan(eta[inside]).all() and inside.sum() == 50
    assert np.abs(eta[~inside] - LEVEL).max() < 1e-3 * DX  # measured 1e-5 dx, the cells next to the faces too


def test_hull_profile_along_the_waterline(products):
    with xr.open_dataset(products / "eta_hull.nc", decode_times=False) as ds:
        xs, ys, prof = ds.x_box.values, ds.y_waterline_box.values, ds.eta_mean_box.values[0]
        assert ds.eta_box.shape == (2, xs.size)
    assert xs.min() > 0.1 and xs.max() < 0.2 and xs.size == 10  # one station per grid spacing, bow to stern
    assert np.abs(ys - (0.05 + 0.1 * DX)).max() < 1e-9  # the waterline found by bisection, plus 0.1 dx
    assert np.abs(prof - LEVEL).max() < 1e-3 * DX  # measured 1e-5 dx


def test_full_width_map_is_the_mirror(products):
    with xr.open_dataset(products / "eta_mean_full.nc", decode_times=False) as full, \
            xr.open_dataset(products / "eta_mean.nc", decode_times=False) as half:
        assert full.eta.shape == (1, 2 * half.sizes["y"], half.sizes["x"])
        np.testing.assert_allclose(full.y.values, np.concatenate([-half.y.values[::-1], half.y.values]))
        np.testing.assert_array_equal(full.eta.values[0, half.sizes["y"]:], half.eta.values[0])
        np.testing.assert_array_equal(full.eta.values[0, :half.sizes["y"]], half.eta.values[0, ::-1])


@pytest.mark.parametrize("name", ["eta_hull", "eta_mean_full"])
def test_cf_compliance_of_the_ship_products(products, name):
    res = subprocess.run([CHECKER, "--test=cf:1.11", str(products / f"{name}.nc")], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0 and "All tests passed!" in res.stdout, res.stdout[-3000:]


def test_a_run_without_its_bodies_file_is_refused(run_dir, tmp_path, capsys):
    bad = tmp_path / "nobodies"
    shutil.copytree(run_dir, bad)
    (bad / "bodies.h5").unlink()
    assert main(["extract", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "bodies.h5" in capsys.readouterr().err


def test_wave_resistance_coefficient(tmp_path):
    """Cw = F_x / (rho0 U^2 S f / 2) for the half Wigley of the Fn 0.316 case (f = 1/2 behind the symmetry
    plane), from a diagnostics file with a known force; the hull stage's S for the standard Wigley."""
    from shipwave.extract.resistance import wave_resistance, write_resistance
    from shipwave.extract.run_data import load_run

    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "wigley_fn0.316.yaml"
    cfg = load_scene(scene, scale=4)
    write_bodies(tmp_path / "bodies.h5", cfg)
    t = np.linspace(0.0, 9.0, 181)
    fx = 1e-4 * (1.0 + 0.1 * np.sin(t))
    lines = ["# units: ,s,N,N", "step,time,force_hull_x,reaction_hull_x"]
    lines += [f"{k},{float(a)!r},{float(b)!r},{float(1.02 * b)!r}" for k, (a, b) in enumerate(zip(t, fx))]
    (tmp_path / "diagnostics.csv").write_text("\n".join(lines) + "\n")
    (tmp_path / "snapshots").mkdir()
    SnapshotWriter(tmp_path).write(0, 0.0, {"position": np.zeros((1, 3)), "velocity": np.zeros((1, 3)),
                                            "density": np.ones(1), "pressure": np.zeros(1), "id": np.zeros(1, int),
                                            "kind": np.zeros(1, dtype=np.int8)})
    write_json_atomic(tmp_path / "run.json", {"status": "completed", "scene": {"name": cfg.name, "dx": cfg.numerics.dx,
                      "h": cfg.numerics.h, "rho0": 1.0, "kernel": "gaussian"}, "scene_config": cfg.to_dict()})
    run = load_run(tmp_path)
    (rec,) = wave_resistance(run, (7.0, 9.0))
    assert rec["simulated_fraction"] == pytest.approx(0.5, abs=1e-12)  # the hull's elements are symmetric in y
    # the hull stage's S of the meshed standard Wigley against the exact S/L^2: -0.24 % at 0.042 m triangles
    assert rec["wetted_surface"] == pytest.approx(0.148791, rel=5e-3)
    q = 0.5 * 1.0 * 0.316 ** 2 * rec["wetted_surface"] * 0.5
    sel = (t >= 7.0) & (t <= 9.0)
    assert rec["cw_pressure_mean"] == pytest.approx(fx[sel].mean() / q, rel=1e-12)
    assert rec["cw_reaction_mean"] == pytest.approx(1.02 * fx[sel].mean() / q, rel=1e-12)
    assert rec["froude_number"] == pytest.approx(0.316, rel=1e-9)
    path = write_resistance(rec, run, tmp_path / "wave_resistance_hull.nc", {})
    with xr.open_dataset(path, decode_times=False) as ds:
        assert float(ds.cw_pressure_mean) == pytest.approx(rec["cw_pressure_mean"], rel=1e-12)
        assert ds.cw_reaction.shape == t.shape
    res = subprocess.run([CHECKER, "--test=cf:1.11", str(path)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout[-3000:]


def test_the_profile_reader_of_compare_reads_the_extract_layout(products):
    from shipwave.analysis.hull_profile import read_sim_profile

    body, x, eta, _ = read_sim_profile(products / "eta_hull.nc")
    assert body == "box" and x.shape == eta.shape == (10,) and np.abs(eta - LEVEL).max() < 1e-3 * DX
