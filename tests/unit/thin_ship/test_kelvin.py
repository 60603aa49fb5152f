"""Kelvin free-wave field: the Wigley cuts of an independent residue-form computation (docs/validation.md),
no waves upstream, symmetry, transverse wavelength."""
import math

import numpy as np
import pytest

from shipwave.thin_ship.kelvin import free_wave_elevation

# the reference cuts give x from midship; the scene frame has the bow at 0, so x_scene = x_mid + L/2
MID_TO_BOW = 0.5
Y_CUT = 0.1509


def test_alliance_cut_exact(alliance):
    x = np.array([0.0, 1.0, 2.0]) + MID_TO_BOW
    eta, _ = free_wave_elevation(alliance, 0.328, x, Y_CUT)
    # measured -1.847e-2, -9.880e-3, 2.482e-3 (t_max 32; 16 and 64 differ by < 3e-7)
    assert np.all(np.abs(eta - [-1.85e-2, -9.88e-3, 2.48e-3]) <= [5e-5, 5e-6, 5e-6]), eta


def test_standard_cut_exact(standard):
    eta, _ = free_wave_elevation(standard, 0.316, np.array([1.0, 2.0]) + MID_TO_BOW, Y_CUT)
    np.testing.assert_allclose(eta, [-8.46e-3, 1.76e-3], atol=5e-6)


def test_band_limited_shift(alliance):
    """lambda_min = 4 dx at dx = L/100 gives the band-limited reference values (-1.84e-2, -9.67e-3, 1.96e-3)."""
    x = np.array([0.0, 1.0, 2.0]) + MID_TO_BOW
    eta, info = free_wave_elevation(alliance, 0.328, x, Y_CUT, lambda_min=0.04)
    assert np.all(np.abs(eta - [-1.84e-2, -9.67e-3, 1.96e-3]) <= [5e-5, 5e-6, 5e-6]), eta
    assert info["kappa_c"] == pytest.approx(2 * math.pi / 0.04)
    exact, _ = free_wave_elevation(alliance, 0.328, x, Y_CUT)
    assert np.all(np.abs(eta - exact) > 1e-5)  # the filter does shift every value


def test_no_waves_upstream(alliance):
    """Zero on the track ahead of the bow; off the track one length ahead below 1 % of the wave height."""
    y = np.array([0.0, 0.25, 0.5, 1.0])
    up, _ = free_wave_elevation(alliance, 0.328, np.array([-1.0, -2.0])[None, :], y[:, None])
    down, _ = free_wave_elevation(alliance, 0.328, np.array([0.5, 1.5, 2.5])[None, :], y[:, None])
    assert np.all(up[0] == 0.0)
    peak = np.abs(down).max()  # measured 1.21e-2; upstream 9.6e-5 at x = -L, 1.9e-5 at -2 L
    assert np.abs(up[:, 0]).max() < 0.01 * peak
    assert np.abs(up[:, 1]).max() < 0.5 * np.abs(up[:, 0]).max()


def test_symmetric_in_y(alliance):
    x = np.array([0.3, 1.2, 2.0])
    a, _ = free_wave_elevation(alliance, 0.328, x, 0.3, lambda_min=0.04)
    b, _ = free_wave_elevation(alliance, 0.328, x, -0.3, lambda_min=0.04)
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-15)


def test_transverse_wavelength_on_track(alliance):
    """Zero-crossing wavelength on y = 0 over x in [8, 14] L: measured 0.6771 against 2 pi Fn^2 L = 0.6760 (+0.17 %)."""
    fn = 0.328
    x = np.linspace(8.0, 14.0, 1201)
    eta, _ = free_wave_elevation(alliance, fn, x, 0.0, lambda_min=0.04)
    i = np.nonzero(np.sign(eta[:-1]) != np.sign(eta[1:]))[0]
    xz = x[i] - eta[i] * (x[i + 1] - x[i]) / (eta[i + 1] - eta[i])
    wavelength = 2.0 * (xz[-1] - xz[0]) / (len(xz) - 1)
    assert wavelength == pytest.approx(2 * math.pi * fn**2, rel=0.004)


def test_mesh_field_matches_closed_form(standard, mesh_hull):
    """The element form on the hull-stage file: measured -1.7 % and +3.2 % at x_mid = 1, 2 (y 0.1509, Fn 0.316)."""
    x = np.array([1.0, 2.0]) + MID_TO_BOW
    a, _ = free_wave_elevation(mesh_hull, 0.316, x, Y_CUT, lambda_min=0.04)
    b, _ = free_wave_elevation(standard, 0.316, x, Y_CUT, lambda_min=0.04)
    np.testing.assert_allclose(a, b, rtol=0.07)
