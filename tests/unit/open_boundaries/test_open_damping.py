"""Damping zone: the perturbation decays by (1 - sigma(x) dt) per step, nothing outside the zone moves."""
import numpy as np

from solver.open_boundaries import DampingZone
from solver.particles import FluidParticles


def test_perturbation_relaxes_with_the_quadratic_profile():
    zone = DampingZone(1.0, 2.0, sigma_max=10.0, relax_density=True, z_surface=0.5, rho0=1000.0, c0=20.0, g_abs=9.81)
    xs = np.array([0.5, 1.0, 1.25, 1.5, 2.0, 2.5])
    n = xs.size
    x = np.column_stack((xs, np.zeros(n), np.full(n, 0.1)))
    v = np.tile([0.7, 0.2, -0.1], (n, 1))
    rho = np.full(n, 1003.0)
    f = FluidParticles(x, v.copy(), rho.copy(), np.ones(n), np.arange(n))
    U, dt = 0.5, 0.01
    count = zone.apply(f, dt, U)
    assert count == 4
    rho_h = 1000.0 + 1000.0 * 9.81 * (0.5 - 0.1) / 20.0**2
    for i, xx in enumerate(xs):
        if 1.0 <= xx <= 2.0:
            fac = 1.0 - dt * 10.0 * (xx - 1.0) ** 2
        else:
            fac = 1.0
        np.testing.assert_allclose(f.v[i], [U + (0.7 - U) * fac, 0.2 * fac, -0.1 * fac], rtol=1e-14)
        np.testing.assert_allclose(f.rho[i], rho_h + (1003.0 - rho_h) * fac if fac != 1.0 else 1003.0, rtol=1e-14)


def test_factor_is_clipped_at_zero():
    zone = DampingZone(0.0, 1.0, sigma_max=1e4, relax_density=False)
    f = FluidParticles(np.array([[1.0, 0, 0]]), np.array([[3.0, 1.0, 1.0]]), np.array([1010.0]), np.ones(1),
                       np.arange(1))
    zone.apply(f, 1.0, 2.0)
    np.testing.assert_array_equal(f.v[0], [2.0, 0.0, 0.0])
    assert f.rho[0] == 1010.0
