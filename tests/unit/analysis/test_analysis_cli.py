"""``shipwave compare hull-profile | resistance | wave-pattern`` on small synthetic NetCDF inputs: metrics.json
and a figure; bad input exits 2 with one paragraph and no traceback."""
import json

import numpy as np
import pytest
import xarray as xr
from conftest import FN

from shipwave.analysis import hull_profile as hp
from shipwave.cli import main

SCENE = {"physics": {"gravity": [0.0, 0.0, -1.0]},
         "open_boundaries": {"inflow": {"velocity": FN, "ramp_time": 0.0}},
         "bodies": [{"name": "hull", "wigley": {"length": 1.0, "beam": 0.1, "draft": 0.0625,
                                                 "position": [0.5, 0.0, 0.0]}}]}


@pytest.fixture(scope="module")
def inputs(tmp_path_factory, kelvin_field):
    d = tmp_path_factory.mktemp("ship")
    attrs = {"scene_config": json.dumps(SCENE)}
    # hull profile: the U. Tokyo profile at Fn 0.316 in metres (L = g = 1), 0.01 L stations
    xe, ze = hp.read_profile(FN)["U. Tokyo"]
    xs = np.linspace(0.0, 1.0, 101)
    x, eta = hp.from_profile_units(xs, np.interp(xs, xe, ze), FN, 1.0, 1.0)
    xr.Dataset({"eta_mean_hull": (("x_hull",), eta), "eta_hull": (("time", "x_hull"), np.stack([eta, eta]))},
               coords={"time": [8.0, 9.0], "x_hull": x}, attrs=attrs).to_netcdf(d / "eta_hull.nc")
    t = np.linspace(0.0, 9.0, 37)
    cw = 1.5e-3 * (1 - np.exp(-t))
    win = {"mean_window_s": [7.0, 9.0], "froude_number": FN}
    xr.Dataset({"cw_pressure": (("time",), cw), "cw_reaction": (("time",), 1.02 * cw),
                "cw_pressure_mean": ((), 1.5e-3, win), "cw_reaction_mean": ((), 1.53e-3, win)},
               coords={"time": t}, attrs={"froude_number": FN}).to_netcdf(d / "wave_resistance.nc")
    # maps: the Kelvin source (reference) and a noisy copy of it as the run (steady limit 0.316 * 18 / 2 = 2.84)
    gx, gy, ge = kelvin_field
    scale = 1e-3
    wl = np.linspace(0.0, 0.2, 11)
    xr.Dataset({"eta": (("time", "y", "x"), scale * ge[None]), "wave_resistance_coefficient": ((), 1.832e-3),
                "y_hull": (("x_hull",), 0.02 * (1 - ((wl - 0.1) / 0.1) ** 2))},
               coords={"time": [0.0], "y": gy, "x": gx, "x_hull": wl},
               attrs={"froude_number": FN, "length_m": 1.0, "gravity_m_s2": 1.0,
                      "speed_m_s": FN}).to_netcdf(d / "michell.nc")
    noisy = scale * (ge + 0.02 * np.random.default_rng(0).standard_normal(ge.shape))
    xr.Dataset({"eta": (("time", "y", "x"), noisy[None]), "time_bnds": (("time", "nv"), [[18.0, 21.0]])},
               coords={"time": [20.0], "y": gy, "x": gx}, attrs=attrs).to_netcdf(d / "eta_mean_full.nc")
    (d / "not_netcdf.nc").write_text("this is not a NetCDF file\n")
    return d


def _run(argv, capsys):
    rc = main(argv)
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_hull_profile(inputs, tmp_path, capsys):
    rc, out, err = _run(["compare", "hull-profile", "--sim", str(inputs / "eta_hull.nc"), "--fn", str(FN),
                         "--out", str(tmp_path), "--case", "synthetic"], capsys)
    assert rc == 0, err
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert (tmp_path / m["figures"][0]).stat().st_size > 1000 and m["kind"] == "hull-profile"
    ut = m["series"]["U. Tokyo"]  # the experiment itself, resampled at 0.01 L and back
    assert ut["nrms_bow_peak"] < 0.01 and ut["correlation"] > 0.999 and abs(ut["phase_lag_xi"]) < 1e-3
    assert m["primary"] == "nrms_profile_ut" and m["length_m"] == 1.0 and m["bow_x_m"] == 0.0
    assert m["series"]["SRI"]["nrms_bow_peak"] > ut["nrms_bow_peak"]


def test_resistance(inputs, tmp_path, capsys):
    rc, out, err = _run(["compare", "resistance", "--sim", str(inputs / "wave_resistance.nc"), "--fn", str(FN),
                         "--michell", str(inputs / "michell.nc"), "--out", str(tmp_path)], capsys)
    assert rc == 0, err
    m = json.loads((tmp_path / "metrics.json").read_text())
    rows = {r["metric"]: r["value"] for r in m["summary"]}
    assert rows["cw_pressure_vs_experiment"] == pytest.approx(1.5e-3 / m["experiment"]["mean"] - 1)
    assert rows["cw_pressure_vs_michell"] == pytest.approx(1.5 / 1.832 - 1)
    assert rows["cw_reaction_vs_experiment"] == pytest.approx(1.53e-3 / m["experiment"]["mean"] - 1)
    assert (tmp_path / "resistance.png").stat().st_size > 1000


def test_wave_pattern(inputs, tmp_path, capsys):
    rc, out, err = _run(["compare", "wave-pattern", "--sim", str(inputs / "eta_mean_full.nc"), "--reference",
                         str(inputs / "michell.nc"), "--fn", str(FN), "--y-window", "0.15", "0.8",
                         "--out", str(tmp_path)], capsys)
    assert rc == 0, err
    m = json.loads((tmp_path / "metrics.json").read_text())
    assert m["steady_region"]["x_limit_m"] == pytest.approx(FN * 18.0 / 2)
    assert m["x_window_m"] == [0.0, pytest.approx(FN * 18.0 / 2)]
    rows = {r["metric"]: r["value"] for r in m["summary"]}
    assert abs(rows["kelvin_angle_difference"]) < 0.3  # 2 % noise on the same field: measured -0.055 deg
    assert rows["kelvin_angle_reference"] == pytest.approx(19.47, abs=1.1)
    # the default window starts at the source, so its near field is in the track fit: measured -1.64 % both
    assert abs(rows["transverse_wavelength_reference"]) < 0.033
    assert rows["transverse_wavelength_sim"] == pytest.approx(rows["transverse_wavelength_reference"], abs=0.002)
    assert rows["map_decorrelation"] < 0.01
    assert rows["upstream_noise_sim"] is not None
    assert (tmp_path / "wave_pattern.png").stat().st_size > 1000


@pytest.mark.parametrize("argv, needle", [
    (["hull-profile", "--sim", "{d}/eta_hull.nc", "--fn", "0.35"], "--fn 0.316"),       # the run is at Fn 0.316
    (["hull-profile", "--sim", "{d}/eta_hull.nc", "--fn", "0.316", "--body", "keel"], "--body keel"),
    (["hull-profile", "--sim", "{d}/not_netcdf.nc", "--fn", "0.316"], "not a readable NetCDF"),
    (["hull-profile", "--sim", "{d}/missing.nc", "--fn", "0.316"], "not found"),
    (["resistance", "--sim", "{d}/wave_resistance.nc", "--fn", "0.3"], "--fn 0.316"),
    (["resistance", "--sim", "{d}/eta_hull.nc", "--fn", "0.316"], "cw_pressure"),
    (["resistance", "--sim", "{d}/wave_resistance.nc", "--fn", "0.316", "--michell", "{d}/eta_hull.nc"],
     "wave_resistance_coefficient"),
    (["wave-pattern", "--sim", "{d}/eta_mean_full.nc", "--reference", "{d}/not_netcdf.nc", "--fn", "0.316"],
     "--reference"),
    (["wave-pattern", "--sim", "{d}/eta_hull.nc", "--reference", "{d}/michell.nc", "--fn", "0.316"], "eta(time, y, x)"),
    (["wave-pattern", "--sim", "{d}/eta_mean_full.nc", "--reference", "{d}/michell.nc", "--fn", "0.316",
      "--x-window", "2.9", "3.0", "--y-window", "0.5", "0.6"], "--x-window"),
])
def test_bad_input_exits_2_with_one_paragraph(inputs, tmp_path, capsys, argv, needle):
    argv = ["compare"] + [a.format(d=inputs) for a in argv] + ["--out", str(tmp_path / "o")]
    rc, out, err = _run(argv, capsys)
    assert rc == 2
    assert needle in err and "Fix" in err and "Traceback" not in err
    assert not (tmp_path / "o" / "metrics.json").exists()
