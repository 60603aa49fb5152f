"""Why the coarse band's hydrostatic pressure is steeper: the kernel-gradient sum of a cubic lattice at the
coarse band's h/dx.

With one smoothing length the coarse lattice (ratio 1.5) has h/dx = 1.33 / 1.5 = 0.89.  The seed's pressure
term of a linear field p = p_i + G . (x - x_i) on a lattice reduces to (volumes V = dx^3)

    sum_j (p_i + p_j) grad_i W_ij V_j = G . M,    M = sum_j (x_j - x_i) (x) grad_i W_ij V_j ,

so still water balances gravity with the pressure gradient rho g / M_zz: 1/M_zz - 1 too steep.  M_zz is 1 to
5e-4 at h/dx = 1.33 (the fine band) and 0.94 % short at 0.89 (the coarse band, Gaussian truncated at 3h):
the two-band tank's bed pressure 1.6 % high against 0.26 % (docs/validation.md) and the two-band channel's
pressure 1.38 % off at ratio 1.5 against 0.52 % at 1.33 follow it.
"""
import numpy as np
import pytest

from solver.kernels import get_kernel


def lattice_moment_zz(kernel, h_over_dx):
    """M_zz of an infinite cubic lattice (spacing 1) for the kernel at h = h_over_dx."""
    h = float(h_over_dx)
    R = kernel.support * h
    n = int(np.ceil(R)) + 1
    g = np.arange(-n, n + 1, dtype=float)
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    r2 = X**2 + Y**2 + Z**2
    sel = (r2 > 0) & (r2 < R * R)
    F = np.array([kernel.grad_factor_exact(v, 1.0 / h) for v in r2[sel]])  # grad_i W_ij = F (x_i - x_j)
    return float(np.sum(Z[sel] * (-F * -Z[sel])))  # (x_j - x_i)_z (grad_i W_ij)_z, with x_j - x_i = (X, Y, Z)


def test_gaussian_lattice_gradient_moment_at_the_two_bands():
    k = get_kernel("gaussian")
    fine, coarse = lattice_moment_zz(k, 1.33), lattice_moment_zz(k, 1.33 / 1.5)
    assert abs(fine) == pytest.approx(1.0 - 4.5e-4, abs=1e-4)
    assert abs(coarse) == pytest.approx(1.0 - 9.4e-3, abs=1e-4)
    assert abs(lattice_moment_zz(k, 1.0)) == pytest.approx(1.0 - 4.9e-3, abs=1e-4)  # ratio 1.33: h/dx 1
