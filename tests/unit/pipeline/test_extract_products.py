"""``shipwave extract`` on a synthetic run folder: grid, probes, cuts, time mean, CF compliance, bad input.

The run holds two snapshots of a standing-wave-like surface
eta = H + A cos(2 pi x/L) cos(2 pi y/L) (t = 0) and with the opposite sign
(t = 0.1 s), in a tank with walls at x = 0, L and y = 0, L (the surface has
zero slope there, so the mirror images are consistent with it).
"""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from shipwave.cli import main
from solver.io import SnapshotWriter, write_json_atomic

from test_extract_level_set import DX, sheared_block

L, DEPTH, AMP = 32 * DX, 0.12, 1.0 * DX


def eta_at(t, x, y):
    sign = 1.0 if t == 0.0 else -1.0
    return DEPTH + sign * AMP * np.cos(2 * np.pi * x / L) * np.cos(2 * np.pi * y / L)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    w = SnapshotWriter(d)
    for step, t in ((0, 0.0), (10, 0.1)):
        x, _ = sheared_block(lambda a, b: eta_at(t, a, b), 32, 32, 12)
        n = x.shape[0]
        w.write(step, t, {"position": x, "velocity": np.zeros((n, 3)), "density": np.full(n, 1000.0),
                          "pressure": np.zeros(n), "id": np.arange(n), "kind": np.zeros(n, dtype=np.int8)})
    cfg = {"name": "synthetic", "domain": {"min": [0, 0, 0], "max": [L, L, 0.25]},
           "walls": [{"axis": a, "side": s} for a in "xy" for s in ("min", "max")] + [{"axis": "z", "side": "min"}]}
    write_json_atomic(d / "run.json", {"status": "completed", "scene": {"name": "synthetic", "dx": DX, "h": 1.33 * DX,
                                       "rho0": 1000.0, "kernel": "gaussian"}, "scene_config": cfg,
                                       "provenance": {"versions": {"numpy": np.__version__}}})
    return d


@pytest.fixture(scope="module")
def products(run_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("extract")
    code = main(["extract", str(run_dir), "--out", str(out), "--probe", "P1=0.05,0.11", "--probe", "P2=0.2,0.3",
                 "--cut", "0.08", "--cut", "0.2", "--average", "0", "0.1"])
    assert code == 0
    return out


def test_grid_everywhere_within_a_tenth_of_dx_with_walls(products):
    with xr.open_dataset(products / "eta_grid.nc", decode_times=False) as ds:
        assert ds.eta.shape == (2, 32, 32)
        for k, t in enumerate(ds.time.values):
            gx, gy = np.meshgrid(ds.x.values, ds.y.values)
            err = ds.eta.values[k] - eta_at(float(t), gx, gy)
            assert np.max(np.abs(err)) < 0.1 * DX


def test_probes_and_cuts(products):
    with xr.open_dataset(products / "eta_probes.nc", decode_times=False) as ds:
        assert list(ds.station_name.values) == ["P1", "P2"]
        for s, (px, py) in enumerate([(0.05, 0.11), (0.2, 0.3)]):
            want = [eta_at(float(t), px, py) for t in ds.time.values]
            np.testing.assert_allclose(ds.eta.values[s], want, atol=0.1 * DX)
    with xr.open_dataset(products / "eta_cuts.nc", decode_times=False) as ds:
        np.testing.assert_allclose(ds.y.values, [0.08, 0.2])
        for k, t in enumerate(ds.time.values):
            for c, y in enumerate(ds.y.values):
                np.testing.assert_allclose(ds.eta.values[k, c], eta_at(float(t), ds.x.values, y), atol=0.1 * DX)


def test_time_mean_and_bounds(products):
    with xr.open_dataset(products / "eta_mean.nc", decode_times=False) as ds:
        np.testing.assert_allclose(ds.time_bnds.values, [[0.0, 0.1]])
        assert ds.eta.attrs["cell_methods"] == "time: mean"
        np.testing.assert_allclose(ds.eta.values[0], DEPTH, atol=0.1 * DX)  # the two phases cancel


def test_provenance_and_compression(products):
    with xr.open_dataset(products / "eta_grid.nc", decode_times=False) as ds:
        assert ds.attrs["Conventions"] == "CF-1.11"
        assert json.loads(ds.attrs["scene_config"])["name"] == "synthetic"
        assert "numpy" in json.loads(ds.attrs["solver_versions"])
        assert ds.eta.encoding["zlib"] and ds.eta.encoding["shuffle"]
        assert ds.eta.attrs["standard_name"] == "water_surface_height_above_reference_datum"


CHECKER = shutil.which("compliance-checker", path=str(Path(sys.executable).parent)) or shutil.which("compliance-checker")


@pytest.mark.parametrize("name", ["grid", "mean", "cuts", "probes"])
def test_cf_compliance(products, name):
    assert CHECKER is not None, "compliance-checker is part of .[dev]: pip install -e '.[dev]'"
    res = subprocess.run([CHECKER, "--test=cf:1.11", str(products / f"eta_{name}.nc")],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout[-3000:]
    assert "All tests passed!" in res.stdout


def test_bad_input_is_one_paragraph_and_exit_2(tmp_path, run_dir, capsys):
    assert main(["extract", str(tmp_path), "--out", str(tmp_path / "o")]) == 2
    assert "run.json" in capsys.readouterr().err
    assert main(["extract", str(run_dir), "--out", str(tmp_path / "o"), "--probe", "P1=0.1"]) == 2
    assert "NAME=X,Y" in capsys.readouterr().err
    rec = json.loads((run_dir / "run.json").read_text())
    bad = tmp_path / "failed"
    shutil.copytree(run_dir, bad)
    write_json_atomic(bad / "run.json", {**rec, "status": "failed", "error": "blow-up"})
    assert main(["extract", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "not 'completed'" in capsys.readouterr().err
