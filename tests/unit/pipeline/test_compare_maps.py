"""``shipwave compare field`` and ``cut`` on analytic elevation maps: known offsets and shifts are recovered."""
import json

import numpy as np
import pytest
import xarray as xr

from shipwave.cli import main

K = 2 * np.pi / 0.5


def eta(x, y):
    return 0.01 * np.cos(K * x) * np.cos(0.5 * K * y)


@pytest.fixture(scope="module")
def sim(tmp_path_factory):
    d = tmp_path_factory.mktemp("sim")
    x = np.linspace(0.0, 2.0, 401)
    y = np.linspace(0.0, 0.6, 121)
    gx, gy = np.meshgrid(x, y)
    xr.Dataset({"eta": (("time", "y", "x"), eta(gx, gy)[None])},
               coords={"time": [1.0], "x": x, "y": y}).to_netcdf(d / "eta_mean.nc")
    cy = np.array([0.1, 0.3])
    xr.Dataset({"eta": (("time", "y", "x"), np.stack([eta(x, c) for c in cy])[None])},
               coords={"time": [1.0], "x": x, "y": cy}).to_netcdf(d / "eta_cuts.nc")
    return d


def test_field_against_scattered_reference_with_offset(sim, tmp_path):
    rng = np.random.default_rng(0)
    px, py = rng.uniform(0.1, 1.9, 400), rng.uniform(0.05, 0.55, 400)
    np.savetxt(tmp_path / "ref.csv", np.column_stack([px, py, eta(px, py) - 1e-3]), delimiter=",",
               header="x,y,eta", comments="")
    assert main(["compare", "field", "--sim", str(sim / "eta_mean.nc"), "--reference", str(tmp_path / "ref.csv"),
                 "--out", str(tmp_path / "o"), "--case", "analytic"]) == 0
    m = json.loads((tmp_path / "o" / "metrics.json").read_text())
    # bilinear interpolation error of the 5 mm grid is ~1e-5 m, far below the 1 mm offset
    assert m["rms"] == pytest.approx(1e-3, rel=0.05) and m["bias"] == pytest.approx(1e-3, rel=0.05)
    assert m["correlation"] > 0.999 and m["n_points"] == 400
    assert (tmp_path / "o" / "field.png").stat().st_size > 10_000


def test_cut_shift_is_the_phase_shift(sim, tmp_path):
    x = np.linspace(0.2, 1.8, 161)
    np.savetxt(tmp_path / "cut.csv", np.column_stack([x, eta(x - 0.02, 0.3)]), delimiter=",", header="x,eta",
               comments="")
    assert main(["compare", "cut", "--sim", str(sim / "eta_cuts.nc"), "--reference", str(tmp_path / "cut.csv"),
                 "--y", "0.29", "--out", str(tmp_path / "o")]) == 0
    m = json.loads((tmp_path / "o" / "metrics.json").read_text())
    assert m["y_m"] == pytest.approx(0.3)           # nearest simulated cut
    assert m["phase_lag"] == pytest.approx(-0.02, abs=2e-3)  # reference is shifted by +0.02 m -> sim leads
