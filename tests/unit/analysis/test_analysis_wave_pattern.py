"""Kelvin angle, transverse wavelength, map comparison, upstream noise and the steady-region limit on
synthetic fields with known answers (tolerances about twice the errors measured on these same fields;
the measured numbers are in the comments)."""
import numpy as np
import pytest
from conftest import FN, K0, straight_crests

from shipwave.analysis import AnalysisError
from shipwave.analysis import wave_pattern as wp


@pytest.mark.parametrize("angle", [15.0, 25.0, 35.0])
@pytest.mark.parametrize("method", ["front", "crest"])
def test_straight_crest_lines_give_their_angle(angle, method):
    # a wave group whose crests are straight lines at `angle`, with 2 % white noise:
    # measured errors <= 0.15 deg (front) and <= 0.11 deg (crest) over two noise seeds
    x, y = np.arange(-0.5, 4.0, 0.01), np.arange(-0.5, 0.5001, 0.01)
    f = straight_crests(x, y, angle) + 0.02 * np.random.default_rng(1).standard_normal((y.size, x.size))
    r = wp.kelvin_angle(x, y, f, (0.0, 4.0), (0.1, 0.45), method=method)
    assert r["angle_deg"] == pytest.approx(angle, abs=0.3)
    assert r["n_cuts"] >= 30 and r["angle_uncertainty_deg"] < 0.8


def test_kelvin_source_front_line_is_near_the_kelvin_angle(kelvin_field):
    # deep-water Kelvin source (K0 h = 0.5), cuts 0.15-0.8 from the track, 0.2-3 behind the source:
    # the caustic line fit measured 18.94 deg (-0.53), inner cuts excluded (0.3-0.8) 19.12 deg (-0.35);
    # the first-crest staircase is window dependent (+0.6 .. +1.4 deg, uncertainty 1.8-4.4)
    x, y, e = kelvin_field
    r = wp.kelvin_angle(x, y, e, (0.2, 3.0), (0.15, 0.8))
    assert r["angle_deg"] == pytest.approx(wp.KELVIN_ANGLE_DEG, abs=1.1)
    assert r["n_cuts"] >= 30 and r["n_rejected"] <= 3
    outer = wp.kelvin_angle(x, y, e, (0.2, 3.0), (0.3, 0.8))
    assert outer["angle_deg"] == pytest.approx(wp.KELVIN_ANGLE_DEG, abs=0.7)
    assert outer["ray_angle_from_bow_deg"] > outer["angle_deg"]  # the fitted apex lies ahead of the source
    assert -0.2 < outer["apex_x_m"] < 0.0


def test_kelvin_source_transverse_wavelength_within_a_percent(kelvin_field):
    # on the track x = 0.5-3: sine fit +0.157 %, zero crossings +0.335 % of 2 pi U^2/g
    x, y, e = kelvin_field
    r = wp.transverse_wavelength(x, y, e, (0.5, 3.0), FN, 1.0)
    assert r["theory_m"] == pytest.approx(2 * np.pi / K0, rel=1e-12)
    assert r["y_cut_m"] == pytest.approx(0.0, abs=1e-9)
    assert abs(r["relative_error"]) < 0.0035
    assert abs(r["zero_crossing_relative_error"]) < 0.007
    assert r["wavelengths_in_window"] > 3.5


def test_sine_fit_exact_on_a_pure_wave_and_track_cut_skips_the_hull():
    x = np.linspace(0.0, 2.0, 201)
    y = np.array([-0.1, -0.05, 0.0, 0.05, 0.1])
    e = np.tile(0.01 * np.cos(2 * np.pi * x / 0.7 + 0.4) + 0.002, (y.size, 1))
    e[1:4, :150] = np.nan  # a hull footprint over |y| <= 0.05 for x < 1.5
    r = wp.transverse_wavelength(x, y, e, (0.0, 2.0))
    assert r["y_cut_m"] == pytest.approx(0.1)
    assert r["wavelength_m"] == pytest.approx(0.7, rel=1e-6)
    # zero crossings of c - mean(c): the mean of 2.9 wavelengths is not the 2 mm offset (measured -0.56 %)
    assert r["zero_crossing_wavelength_m"] == pytest.approx(0.7, rel=0.012)


def test_steady_region_limit_matches_ship_reference_3_8():
    u = 0.328  # seed units L = g = 1: t = 4, 5, 10 -> 0.66, 0.82, 1.64 L behind the bow
    assert [round(wp.steady_region_limit(t, u), 2) for t in (4, 5, 10)] == [0.66, 0.82, 1.64]
    # the Wigley case: ramp 1.6, mean window from t = 7 -> x < 0.98
    assert wp.steady_region_limit(7.0, 0.316, 1.6) == pytest.approx(0.316 * 6.2 / 2)
    assert wp.steady_region_limit(0.5, 0.316, 1.6, x_bow=0.2) == 0.2


def test_map_difference_identical_offset_and_regridded():
    x, y = np.linspace(-0.5, 2.0, 126), np.linspace(-0.6, 0.6, 61)
    X, Y = np.meshgrid(x, y)
    f = 0.01 * np.cos(9.0 * X) * np.cos(5.0 * Y)
    same = wp.map_difference(x, y, f, x, y, f)
    assert same["correlation"] == pytest.approx(1.0) and same["rms_difference_m"] == pytest.approx(0.0, abs=1e-15)
    off = wp.map_difference(x, y, f + 1e-3, x, y, f, x_window=(0.0, 2.0))
    assert off["rms_difference_m"] == pytest.approx(1e-3) and off["bias_m"] == pytest.approx(1e-3)
    # a reference on a 4x finer grid with a NaN patch: bilinear error of the 0.02 m grid is ~ 3e-5 of 0.01
    xf, yf = np.linspace(-0.5, 2.0, 501), np.linspace(-0.6, 0.6, 241)
    XF, YF = np.meshgrid(xf, yf)
    ref = 0.01 * np.cos(9.0 * XF) * np.cos(5.0 * YF)
    ref[100:140, 200:260] = np.nan
    r = wp.map_difference(x, y, f, xf, yf, ref)
    assert r["n_points"] < x.size * y.size and r["correlation"] > 0.9999 and r["rms_difference_m"] < 3e-5
    with pytest.raises(AnalysisError, match="ship frame"):
        wp.map_difference(x, y, f, x + 10.0, y, f)


def test_upstream_noise_ratio():
    x, y = np.linspace(-0.5, 1.0, 151), np.linspace(-0.5, 0.5, 51)
    X, Y = np.meshgrid(x, y)
    rng = np.random.default_rng(3)
    f = 0.02 * np.exp(-((X - 0.1) ** 2 + Y**2) / 0.002) + np.where(X < 0.0, 2e-4 * rng.standard_normal(X.shape), 0)
    r = wp.upstream_noise(x, y, f, 0.0, 1.0)
    assert r["bow_max_abs_m"] == pytest.approx(0.02, rel=1e-3)
    assert r["rms_ratio"] == pytest.approx(0.01, rel=0.1)  # 2e-4 / 0.02; the bow bump is < 1e-10 upstream
    assert r["max_ratio"] < 0.05
