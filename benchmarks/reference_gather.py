"""The yardstick for the solver's passes: the two δ-SPH passes in the plainest numba form.

A gather over a prebuilt int64 CSR neighbour list (``start[i]:start[i+1]`` indexes ``nbr``), float64
positions in one (n, 3) array, the truncated Gaussian with ``math.exp`` in the loop, ``prange`` over
particles, one write per particle -- no tabulated kernel, no 16-bit offsets, no fused term functions.
Pass 1: the renormalisation matrix :math:`\\mathbf B_i^{-1}` and the renormalised density gradient
:math:`\\langle\\nabla\\rho\\rangle_i^L` (Antuono et al. 2010, Marrone et al. 2011), zero where B is
ill-conditioned.  Pass 2: continuity, the δ-term, the :math:`(p_i+p_j)` pressure term and the α
viscosity of the seed's system (Marrone, Bouscasse & Colagrossi):

.. math::
    \\dot\\rho_i = -\\rho_i\\sum_j(\\mathbf u_j-\\mathbf u_i)\\cdot\\nabla_iW_{ij}V_j
        + \\delta h c_0\\sum_j\\boldsymbol\\psi_{ij}\\cdot\\nabla_iW_{ij}V_j,\\qquad
    \\rho_i\\dot{\\mathbf u}_i = -\\sum_j(p_i+p_j)\\nabla_iW_{ij}V_j
        + \\alpha h c_0\\rho_0\\sum_j\\pi_{ij}\\nabla_iW_{ij}V_j .

``benchmarks/bench_passes.py`` and ``benchmarks/bench_dam_break_3d.py`` time it in the same process as
the solver's passes; ``tests/unit/solver/test_reference_gather.py`` checks that both give the same rates.
"""
import math

import numba
import numpy as np
from numba import prange

from solver.kernels.gaussian import SIGMA, SUPPORT
from solver.rhs.gradient_pass import LAMBDA_MIN, MIN_NEIGHBOURS
from solver.rhs.linalg3 import sym3_inverse, sym3_min_eigenvalue

__all__ = ["csr_neighbours", "reference_pass1", "reference_pass2", "jittered_cube", "seed_pass2", "median_time",
           "interleaved_times", "median_ratio", "reference_calls"]


def jittered_cube(n_side, dx=0.01, h_over_dx=1.33, jitter=0.05, seed=0, c0=20.0, rho0=1000.0):
    """The particles of the pass benchmarks: an n_side^3 lattice, +-``jitter`` dx noise, sorted by cell,
    random velocities and densities about rho0 with the linear EOS.  Returns ``(case dict, rng)``."""
    from solver.kernels import get_kernel
    from solver.neighbours import CellGrid, cell_order
    from solver.particles import lattice_block

    h = h_over_dx * dx
    R = get_kernel("gaussian").support * h
    x = lattice_block(np.zeros(3), np.full(3, n_side * dx), dx)
    rng = np.random.default_rng(seed)
    x += rng.uniform(-jitter, jitter, x.shape) * dx
    _, _, order = cell_order(x, CellGrid.covering(x, R))
    x = np.ascontiguousarray(x[order])
    n = len(x)
    v = rng.normal(size=(n, 3))
    rho = rho0 + rng.normal(size=n)
    case = {"x": x, "n": n, "V": np.full(n, dx**3), "v": v, "rho": rho, "p": c0**2 * (rho - rho0), "h": h,
            "R": R, "dx": dx, "c0": c0, "rho0": rho0}
    return case, rng


def seed_pass2(h, c0, rho0, delta=0.1, alpha=0.01):
    """The solver's pass 2 for the seed's four terms (continuity, Antuono's δ-term, pressure, α viscosity)
    with the Gaussian kernel: ``(force_pass, params)``."""
    from solver.kernels import get_kernel
    from solver.rhs.force_pass import fuse_bodies, fuse_pairs, make_force_pass
    from solver.terms import AntuonoDensityDiffusion, ArtificialViscosity, Continuity, PressureGradient
    from solver.terms._base import Constants

    c = Constants(h, c0, rho0)
    pairs, par = [], []
    for t in (Continuity(), AntuonoDensityDiffusion(delta), PressureGradient(), ArtificialViscosity(alpha)):
        pairs.append(type(t).make_pair(len(par)))
        par += t.param_values(c)
    fp = make_force_pass(get_kernel("gaussian").grad_factor, fuse_pairs(pairs), fuse_bodies([]))
    return fp, tuple(par + [0.0])  # a tuple, as the solver passes it (RightHandSide.pass_params)


def csr_neighbours(x, reach):
    """int64 CSR lists of every particle's neighbours within ``reach`` (itself included), by a k-d tree."""
    from scipy.spatial import cKDTree

    lists = cKDTree(x).query_ball_point(x, reach)
    counts = np.fromiter((len(a) for a in lists), dtype=np.int64, count=len(lists))
    start = np.zeros(len(lists) + 1, dtype=np.int64)
    np.cumsum(counts, out=start[1:])
    nbr = np.fromiter((j for a in lists for j in sorted(a)), dtype=np.int64, count=int(start[-1]))
    return start, nbr


@numba.njit(parallel=True)
def reference_pass1(x, rho, V, start, nbr, h, grad, fallback):
    """<grad rho>^L_i into ``grad`` (n, 3); ``fallback[i] = 1`` where B_i is ill-conditioned."""
    inv_h = 1.0 / h
    r2max = (SUPPORT * h) ** 2
    c = -2.0 * SIGMA * inv_h**5
    for i in prange(x.shape[0]):
        b00 = b01 = b02 = b11 = b12 = b22 = 0.0
        g0 = g1 = g2 = 0.0
        n = 0
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
            rx = x[i, 0] - x[j, 0]
            ry = x[i, 1] - x[j, 1]
            rz = x[i, 2] - x[j, 2]
            r2 = rx * rx + ry * ry + rz * rz
            if r2 >= r2max or r2 == 0.0:
                continue
            n += 1
            fv = c * math.exp(-r2 * inv_h * inv_h) * V[j]
            b00 -= fv * rx * rx
            b01 -= fv * rx * ry
            b02 -= fv * rx * rz
            b11 -= fv * ry * ry
            b12 -= fv * ry * rz
            b22 -= fv * rz * rz
            s = (rho[j] - rho[i]) * fv
            g0 += s * rx
            g1 += s * ry
            g2 += s * rz
        if sym3_min_eigenvalue(b00, b01, b02, b11, b12, b22) < LAMBDA_MIN or n < MIN_NEIGHBOURS:
            grad[i, 0] = grad[i, 1] = grad[i, 2] = 0.0
            fallback[i] = 1
        else:
            _, l00, l01, l02, l11, l12, l22 = sym3_inverse(b00, b01, b02, b11, b12, b22)
            grad[i, 0] = l00 * g0 + l01 * g1 + l02 * g2
            grad[i, 1] = l01 * g0 + l11 * g1 + l12 * g2
            grad[i, 2] = l02 * g0 + l12 * g1 + l22 * g2
            fallback[i] = 0


@numba.njit(parallel=True)
def reference_pass2(x, v, rho, p, V, grad, start, nbr, h, delta_hc0, alpha_hc0_rho0, drho, acc):
    """drho/dt and the acceleration without body forces, from the seed's system (module docstring)."""
    inv_h = 1.0 / h
    r2max = (SUPPORT * h) ** 2
    c = -2.0 * SIGMA * inv_h**5
    for i in prange(x.shape[0]):
        d = 0.0
        ax = ay = az = 0.0
        for k in range(start[i], start[i + 1]):
            j = nbr[k]
            rx = x[i, 0] - x[j, 0]
            ry = x[i, 1] - x[j, 1]
            rz = x[i, 2] - x[j, 2]
            r2 = rx * rx + ry * ry + rz * rz
            if r2 >= r2max or r2 == 0.0:
                continue
            fv = c * math.exp(-r2 * inv_h * inv_h) * V[j]  # grad_i W_ij V_j = fv r_ij
            du_r = (v[j, 0] - v[i, 0]) * rx + (v[j, 1] - v[i, 1]) * ry + (v[j, 2] - v[i, 2]) * rz
            d -= rho[i] * fv * du_r  # continuity
            gsum = (grad[i, 0] + grad[j, 0]) * rx + (grad[i, 1] + grad[j, 1]) * ry + (grad[i, 2] + grad[j, 2]) * rz
            d += delta_hc0 * fv * (-2.0 * (rho[j] - rho[i]) - gsum)  # psi_ij . grad W V, Antuono et al. 2010
            s = -(p[i] + p[j]) * fv - alpha_hc0_rho0 * du_r / r2 * fv  # pressure; pi_ij = -(u_j-u_i).r_ij/r^2
            ax += s * rx
            ay += s * ry
            az += s * rz
        drho[i] = d
        acc[i, 0] = ax / rho[i]
        acc[i, 1] = ay / rho[i]
        acc[i, 2] = az / rho[i]


def median_time(fn, repeats):
    """Median wall time [s] of ``repeats`` calls of ``fn`` after one untimed call (compilation, first touch)."""
    import statistics
    import time

    fn()
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def interleaved_times(calls, repeats):
    """Wall times [s] of ``repeats`` rounds, each calling every function of ``calls`` (a dict) once in
    turn, after one untimed call of each: ``{name: [t, ...]}``.  On a machine whose speed drifts (other
    tenants, clock changes) a ratio of two codes is read per round, where both ran within a second of
    each other, not from two medians taken minutes apart."""
    import time

    for fn in calls.values():
        fn()
    times = {name: [] for name in calls}
    for _ in range(repeats):
        for name, fn in calls.items():
            t0 = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - t0)
    return times


def median_ratio(t_num, t_den):
    """Median over rounds of ``t_num[k] / t_den[k]`` (per-round ratio of two :func:`interleaved_times` lists)."""
    import statistics

    return statistics.median(a / b for a, b in zip(t_num, t_den))


def reference_calls(case, grad=None):
    """The reference gather on ``case`` (:func:`jittered_cube`) ready to time: ``(pairs, {"pass1": f,
    "pass2": f})`` with ``pairs`` the pair evaluations of one pass (inside the support, self excluded)."""
    x, n, V, v, rho, p, h, R = (case[k] for k in ("x", "n", "V", "v", "rho", "p", "h", "R"))
    if grad is None:
        grad = np.random.default_rng(1).normal(size=(n, 3))
    start, nbr = csr_neighbours(x, R)
    gr, fbr, drr, acr = np.zeros((n, 3)), np.zeros(n, dtype=np.int8), np.zeros(n), np.zeros((n, 3))
    dhc, ahc = 0.1 * h * case["c0"], 0.01 * h * case["c0"] * case["rho0"]
    pairs = int(np.diff(start).sum()) - n
    return pairs, {"pass1": lambda: reference_pass1(x, rho, V, start, nbr, h, gr, fbr),
                   "pass2": lambda: reference_pass2(x, v, rho, p, V, grad, start, nbr, h, dhc, ahc, drr, acr)}
