"""Kernel normalisation, gradient consistency and lattice sums.

Kernels: the truncated Gaussian of Antuono et al. 2010 and Marrone et al. 2011, and the Wendland (1995) C2.
The truncated Gaussian's 3D constant and the perfect-lattice sums are this project's computation
(docs/validation.md)."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from solver.kernels import get_kernel
from solver.particles import lattice_block


@pytest.mark.parametrize("name", ["gaussian", "wendland_c2"])
def test_normalisation_by_quadrature(name):
    k = get_kernel(name)
    h = 0.7
    val, _ = quad(lambda r: 4 * math.pi * r * r * k.value_exact(r * r, 1 / h), 0, k.support * h, limit=200)
    assert abs(val - 1.0) < 1e-9
    # the hot-loop version (tabulated for the Gaussian) to its interpolation accuracy
    val, _ = quad(lambda r: 4 * math.pi * r * r * k.value(r * r, 1 / h), 0, k.support * h, limit=400)
    assert abs(val - 1.0) < 1e-6


@pytest.mark.parametrize("name", ["gaussian", "wendland_c2"])
def test_gradient_factor_is_derivative(name):
    """F r = dW/dr (central differences) inside the support."""
    k = get_kernel(name)
    h = 1.0
    for r in np.linspace(0.05, 0.97 * k.support, 25):
        e = 1e-6
        dw = (k.value_exact((r + e) ** 2, 1 / h) - k.value_exact((r - e) ** 2, 1 / h)) / (2 * e)
        assert k.grad_factor_exact(r * r, 1 / h) * r == pytest.approx(dw, rel=1e-6, abs=1e-10)
        assert k.grad_factor(r * r, 1 / h) * r == pytest.approx(dw, rel=2e-6, abs=1e-10)


def test_gaussian_constant():
    assert get_kernel("gaussian").sigma == pytest.approx(0.1801178221, rel=1e-9)


@pytest.mark.parametrize("h_over_dx, shepard, bxx, neighbours", [(1.33, 1.00008, 0.9996, 251), (0.887, 1.0027, 0.991, 81)])
def test_lattice_sums(h_over_dx, shepard, bxx, neighbours):
    """Sum W V and B_xx on a perfect lattice equal the independently computed values (docs/validation.md)."""
    k = get_kernel("gaussian")
    dx = 1.0
    h = h_over_dx * dx
    pts = lattice_block(np.full(3, -10.0), np.full(3, 10.0), dx)
    centre = pts[np.argmin((pts**2).sum(axis=1))]
    r = pts - centre
    r2 = (r * r).sum(axis=1)
    inside = r2 < (k.support * h) ** 2
    w = np.array([k.value_exact(q, 1 / h) for q in r2[inside]])
    f = np.array([k.grad_factor_exact(q, 1 / h) for q in r2[inside]])
    assert inside.sum() == neighbours
    assert w.sum() * dx**3 == pytest.approx(shepard, abs=1e-4)
    assert -(f * r[inside, 0] ** 2).sum() * dx**3 == pytest.approx(bxx, abs=1e-3)


def test_gaussian_table_matches_closed_form():
    from solver.kernels import gaussian

    h = 0.013
    r = np.linspace(0, 3 * h * 0.99999, 20001)
    f_tab = np.array([gaussian.grad_factor(q * q, 1 / h) for q in r])
    f_ex = np.array([gaussian.grad_factor_exact(q * q, 1 / h) for q in r])
    w_tab = np.array([gaussian.value(q * q, 1 / h) for q in r])
    w_ex = np.array([gaussian.value_exact(q * q, 1 / h) for q in r])
    assert np.abs(f_tab - f_ex).max() < 7e-7 * np.abs(f_ex).max()
    assert np.all(np.abs(f_tab - f_ex) <= 7e-7 * np.abs(f_ex) + 1e-300)  # relative, point by point
    assert np.abs(w_tab - w_ex).max() < 7e-7 * w_ex.max()
