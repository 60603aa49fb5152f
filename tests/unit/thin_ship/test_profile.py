"""Linear hull profile by the FFT full field (against an independent FFT computation), closed form and mesh form."""
import numpy as np
import pytest

from shipwave.thin_ship.profile import hull_profile

# independent FFT computation: Fn 0.25, 2 g zeta / U^2 at x/L from midship -0.50 .. -0.20 (eps 0.5, grid L/100)
X_MID = np.array([-0.50, -0.45, -0.40, -0.35, -0.30, -0.25, -0.20])
THIN_SHIP = np.array([0.105, 0.313, 0.223, -0.023, -0.221, -0.205, -0.093])


def test_wigley_profile_fn025(standard):
    """Measured 0.105 0.315 0.229 -0.032 -0.233 -0.196 -0.083: within 0.012 of the reference everywhere.

    The reference does not say how its grid field was taken at y = f(x, 0) (we use the exact trigonometric
    interpolant in y); moving y to the nearest grid row changes the values by up to 0.05, so the
    tolerance is 0.025 (twice the measured 0.012).  The box (16 L x 8 L vs 24 x 16) changes nothing."""
    fn = 0.25
    x, y, eta, info = hull_profile(standard, fn, box=(16.0, 8.0))
    assert info["epsilon"] == 0.5 and info["spacing"] == 0.01
    np.testing.assert_allclose(y, standard.waterline_half_breadth(x))
    idx = [int(np.argmin(np.abs(x - (xm + 0.5)))) for xm in X_MID]
    np.testing.assert_allclose(2.0 * eta[idx] / fn**2, THIN_SHIP, atol=0.025)


def test_epsilon_trend(standard):
    """As epsilon falls the wave amplitude along the hull grows towards the undamped solution."""
    peaks = [np.abs(hull_profile(standard, 0.25, epsilon=e, spacing=0.02, box=(12.0, 6.0))[2]).max()
             for e in (1.0, 0.5, 0.25)]
    assert peaks[0] < peaks[1] < peaks[2]


def test_mesh_profile_matches_closed_form(standard, mesh_hull):
    """Hull-stage file (element size L/50): measured max difference 0.0023 in 2 g zeta/U^2 (peak 0.31)."""
    fn = 0.25
    _, _, a, _ = hull_profile(standard, fn, spacing=0.02, box=(12.0, 6.0))
    _, _, b, _ = hull_profile(mesh_hull, fn, spacing=0.02, box=(12.0, 6.0))
    assert np.abs(2.0 * (b - a) / fn**2).max() < 0.005
