"""Properties of the discrete delta-SPH operators (Antuono et al. 2010; Marrone et al. 2011)."""
import numpy as np
import pytest

from sph_testing import evaluate, make_rhs, particles
from solver.particles import lattice_block
from solver.terms import (AntuonoDensityDiffusion, ArtificialViscosity, Continuity, MolteniColagrossiDensityDiffusion,
                          PressureGradient)


def disordered_cloud(seed=5, n_side=10, dx=0.01):
    rng = np.random.default_rng(seed)
    x = lattice_block(np.zeros(3), np.full(3, n_side * dx), dx) + rng.uniform(-0.2, 0.2, size=(n_side**3, 3)) * dx
    v = rng.normal(0, 0.3, size=x.shape)
    rho = 1000.0 * (1 + rng.uniform(-0.01, 0.01, size=x.shape[0]))
    return particles(x, v, rho)


@pytest.mark.parametrize("terms", [[PressureGradient()], [ArtificialViscosity(0.05)],
                                   [PressureGradient(), ArtificialViscosity(0.02)]])
def test_momentum_conserved_to_round_off(terms):
    p = disordered_cloud()
    _, acc = evaluate(make_rhs(terms), p)
    total = (p.m[:, None] * acc).sum(axis=0)
    scale = np.abs(p.m[:, None] * acc).sum()
    assert np.abs(total).max() < 1e-12 * scale


def test_mass_conserved_by_diffusion_without_gradient():
    """The Molteni-Colagrossi delta-term is a pure flux: sum m_i drho_i / rho_i = sum V_i drho_i = 0."""
    p = disordered_cloud()
    drho, _ = evaluate(make_rhs([MolteniColagrossiDensityDiffusion(0.1)]), p)
    V = p.m / p.rho
    assert abs((V * drho).sum()) < 1e-12 * np.abs(V * drho).sum()


def linear_density_block():
    x = lattice_block(np.zeros(3), np.array([0.1, 0.08, 0.09]), 0.01)
    a = np.array([3.0, -2.0, -40.0])  # kg/m^4, includes a hydrostatic-like gradient
    rho = 1000.0 + x @ a
    return particles(x, rho=rho), a


def test_renormalised_gradient_exact_for_linear_field_on_truncated_support():
    p, a = linear_density_block()
    rhs = make_rhs([AntuonoDensityDiffusion(0.1)])
    evaluate(rhs, p)
    ok = rhs.fallback == 0
    # only the 8 corner particles of the block (an eighth of a support) count as ill-conditioned
    assert ok.sum() == p.n - 8
    assert np.abs(rhs.grad[ok] - a).max() < 1e-9 * np.abs(a).max()


def test_antuono_term_vanishes_for_linear_density():
    """psi_ij . grad W_ij = 0 pair by pair, hence the delta rate is zero; Molteni-Colagrossi is not."""
    p, _ = linear_density_block()
    rhs = make_rhs([AntuonoDensityDiffusion(0.1)])
    d_ant, _ = evaluate(rhs, p)
    d_mc, _ = evaluate(make_rhs([MolteniColagrossiDensityDiffusion(0.1)]), p)
    # particles whose support holds no fallback (corner) particle have exact gradients on both sides
    corners = p.x[rhs.fallback == 1]
    far = np.min(np.linalg.norm(p.x[:, None, :] - corners[None], axis=2), axis=1) >= rhs.radius
    assert far.sum() > p.n // 3
    assert np.abs(d_mc[far]).max() > 1e-3
    assert np.abs(d_ant[far]).max() < 1e-9 * np.abs(d_mc).max()


def test_continuity_of_uniform_translation_and_linear_divergence():
    x = lattice_block(np.zeros(3), np.full(3, 0.12), 0.01)
    p = particles(x, v=np.tile([0.3, -0.1, 0.2], (x.shape[0], 1)))
    drho, _ = evaluate(make_rhs([Continuity()]), p)
    assert np.abs(drho).max() < 1e-9
    # u = (x, 0, 0): div u = 1 in the bulk, drho = -rho
    p = particles(x, v=np.column_stack([x[:, 0], np.zeros(len(x)), np.zeros(len(x))]))
    drho, _ = evaluate(make_rhs([Continuity()]), p)
    interior = np.all((x > 0.045) & (x < 0.075), axis=1)
    assert np.allclose(drho[interior], -1000.0, rtol=2e-3)
