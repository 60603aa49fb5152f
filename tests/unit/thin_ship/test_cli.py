"""``shipwave reference``: one CF-1.11 file with the documented variables; bad input exits 2, writes nothing."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from shipwave.cli import main

CHECKER = shutil.which("compliance-checker", path=str(Path(sys.executable).parent)) or shutil.which("compliance-checker")
SMALL = ["--x-range", "-0.2", "1.6", "--y-range", "-0.4", "0.4", "--spacing", "0.05", "--profile-spacing", "0.02"]


@pytest.fixture(scope="module")
def product(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "alliance.nc"
    assert main(["reference", "--hull", "wigley", "--beam", "0.186", "--draft", "0.063", "--fn", "0.328",
                 "--dx", "0.01", "--out", str(out), *SMALL]) == 0
    return out


def test_cf_compliance(product):
    assert CHECKER is not None, "compliance-checker is part of .[dev]"
    res = subprocess.run([CHECKER, "--test=cf:1.11", str(product)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout[-3000:]
    assert "All tests passed!" in res.stdout


def test_contents(product):
    with xr.open_dataset(product, decode_times=False) as ds:
        assert ds.eta.dims == ("time", "y", "x") and ds.sizes["time"] == 1
        assert ds.eta.attrs["standard_name"] == "water_surface_height_above_reference_datum"
        assert float(ds.x[0]) == pytest.approx(-0.2) and float(ds.y[0]) == pytest.approx(-0.4)
        assert 1e3 * float(ds.wave_resistance_coefficient) == pytest.approx(4.04, abs=0.005)
        assert ds.wave_resistance_coefficient.attrs["units"] == "1"
        assert float(ds.wetted_surface) == pytest.approx(0.19082, abs=1e-5)
        assert ds.attrs["lambda_min_m"] == pytest.approx(0.04)
        assert "4 dx" in ds.attrs["band_limit"]
        eta = ds.eta.values[0]
        np.testing.assert_allclose(eta, eta[::-1], equal_nan=True, atol=1e-9)  # symmetric in y
        inside = np.abs(ds.y.values[:, None]) < 0.5 * 0.186 * (1 - ((ds.x.values[None, :] - 0.5) / 0.5) ** 2)
        assert np.all(np.isnan(eta[inside])) and np.all(np.isfinite(eta[~inside]))
        assert ds.x_hull.values[0] == pytest.approx(0.0) and ds.x_hull.values[-1] == pytest.approx(1.0)
        assert np.isfinite(ds.eta_hull.values).all()


def test_mesh_file_frame(wigley_file, tmp_path):
    """A hull-stage Wigley (midship at 0) lands with its bow at x = 0; Cw within 3 % of the closed form."""
    out = tmp_path / "mesh.nc"
    assert main(["reference", "--hull", str(wigley_file), "--fn", "0.35", "--lambda-min", "0.1", "--out", str(out),
                 "--x-range", "0", "1", "--y-range", "-0.1", "0.1", "--spacing", "0.1", "--profile-spacing", "0.025"]) == 0
    with xr.open_dataset(out, decode_times=False) as ds:
        assert 1e3 * float(ds.wave_resistance_coefficient) == pytest.approx(1.2479, rel=0.03)
        assert ds.x_hull.values[0] == pytest.approx(0.0) and ds.x_hull.values[-1] == pytest.approx(1.0)
        assert "bow_x_in_file_m" in ds.attrs["reference_settings"]


@pytest.mark.parametrize("args, option", [
    (["--hull", "wigley", "--fn", "0"], "--fn"),
    (["--hull", "wigley", "--fn", "-0.3"], "--fn"),
    (["--hull", "wigley", "--fn", "0.3", "--beam", "-1"], "--beam"),
    (["--hull", "NOFILE.h5", "--fn", "0.3"], "--hull"),
    (["--hull", "wigley", "--fn", "0.3", "--x-range", "2", "1"], "--x-range"),
])
def test_bad_input(tmp_path, capsys, args, option):
    out = tmp_path / "x.nc"
    with_missing = [a.replace("NOFILE.h5", str(tmp_path / "missing.h5")) for a in args]
    assert main(["reference", *with_missing, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert option in err and "Fix" in err and "Traceback" not in err and err.count("\n") == 1
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_not_a_hull_file_and_beam_on_mesh(tmp_path, capsys, wigley_file):
    txt = tmp_path / "notes.h5"
    txt.write_text("not hdf5")
    out = tmp_path / "x.nc"
    assert main(["reference", "--hull", str(txt), "--fn", "0.3", "--out", str(out)]) == 2
    assert "shipwave-hull" in capsys.readouterr().err
    assert main(["reference", "--hull", str(wigley_file), "--beam", "0.2", "--fn", "0.3", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "--beam" in err and "Fix" in err
    assert not out.exists()


def test_the_defaults_from_a_ship_scene(tmp_path):
    """--scene: the hull, Fn, g, dx (band limit 4 dx) and the fluid region of the SPH case, at its --scale."""
    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "wigley_fn0.316.yaml"
    out = tmp_path / "m.nc"
    assert main(["reference", "--scene", str(scene), "--scene-scale", "4", "--spacing", "0.05", "--out", str(out)]) == 0
    with xr.open_dataset(out, decode_times=False) as ds:
        assert ds.attrs["froude_number"] == pytest.approx(0.316) and ds.attrs["lambda_min_m"] == pytest.approx(4 / 24)
        assert 1e3 * float(ds.wave_resistance_coefficient) == pytest.approx(1.832, abs=0.001)  # Michell, Fn 0.316
        assert float(ds.x[0]) == pytest.approx(-0.375) and float(ds.y[0]) == pytest.approx(-0.5)
    assert main(["reference", "--scene", str(Path(__file__).resolve().parents[3] / "config" / "cases" /
                                             "hydrostatic_tank.yaml"), "--out", str(tmp_path / "t.nc")]) == 2
    assert not (tmp_path / "t.nc").exists()
