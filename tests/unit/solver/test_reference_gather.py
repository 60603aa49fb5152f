"""The plain reference gather of the benchmarks (benchmarks/reference_gather.py: math.exp, int64 CSR,
no fused terms) and the solver's passes (tabulated Gaussian, 16-bit offset table, fused term functions)
give the same renormalised gradients and rates: the benchmark compares like with like."""
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "benchmarks"))
from reference_gather import csr_neighbours, jittered_cube, reference_pass1, reference_pass2, seed_pass2  # noqa: E402

from solver.kernels import get_kernel  # noqa: E402
from solver.neighbours import build_table  # noqa: E402
from solver.rhs.gradient_pass import make_gradient_pass  # noqa: E402


def test_reference_gather_equals_the_solver_passes():
    delta, alpha = 0.1, 0.01
    cs, _ = jittered_cube(12, seed=1)
    x, n, V, v, rho, p, h, R = (cs[k] for k in ("x", "n", "V", "v", "rho", "p", "h", "R"))
    c0, rho0 = cs["c0"], cs["rho0"]
    k = get_kernel("gaussian")
    force_pass, par = seed_pass2(h, c0, rho0, delta, alpha)
    tab = build_table(x, x, R)
    g_s, fb_s = np.zeros((n, 3)), np.zeros(n, dtype=np.int8)
    make_gradient_pass(k.grad_factor)(n, x, rho, V, *tab.arrays(), 1 / h, R * R, g_s, fb_s)
    drho_s, acc_s, npairs = np.zeros(n), np.zeros((n, 3)), np.zeros(n, dtype=np.int64)
    force_pass(n, x, v, rho, p, V, g_s, *tab.arrays(), 1 / h, R * R, par, drho_s, acc_s, npairs)

    start, nbr = csr_neighbours(x, R)
    g_r, fb_r = np.zeros((n, 3)), np.zeros(n, dtype=np.int8)
    reference_pass1(x, rho, V, start, nbr, h, g_r, fb_r)
    drho_r, acc_r = np.zeros(n), np.zeros((n, 3))
    reference_pass2(x, v, rho, p, V, g_s, start, nbr, h, delta * h * c0, alpha * h * c0 * rho0, drho_r, acc_r)

    assert np.array_equal(fb_r, fb_s) and fb_s.sum() > 0 and (fb_s == 0).sum() > 0  # corners fall back
    rel = lambda a, b: float(np.abs(a - b).max() / np.abs(b).max())  # noqa: E731
    # the solver's table of exp(-q^2) is accurate to 7e-7 (solver/kernels/gaussian.py); measured here:
    # 8.8e-8 (gradient), 4.1e-7 (drho/dt), 3.6e-7 (acceleration) of each field's largest value
    assert rel(g_r, g_s) < 2e-7
    assert rel(drho_r, drho_s) < 8e-7
    assert rel(acc_r, acc_s) < 8e-7
    assert npairs.mean() == pytest.approx(np.diff(start).mean() - 1, rel=0.01)
