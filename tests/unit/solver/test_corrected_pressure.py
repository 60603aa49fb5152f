"""The first-order consistent pressure gradient next to bodies (``body_pressure_form="corrected"``).

Reference: for a linear pressure field the corrected gradient
M_i^-1 [sum_j (p_j - p_i) grad W V_j - sum_s (p_s - p_i) W S n] is exact whatever the
particle layout (solver/rhs/force_pass_walls.py), so a hydrostatic state next to a body is a
discrete equilibrium: du/dt = -grad p / rho_i + g = g (1 - rho0 / rho_i) exactly.  The
symmetric and difference forms leave a force proportional to grad p in the layer d < 3h.
"""
import numpy as np
import pytest

from solver import Scene
from solver.boundaries import MirrorWalls, SurfaceElements, WallPlane
from solver.kernels import get_kernel
from solver.particles import FluidParticles
from solver.rhs.force_pass_walls import LAMBDA_MIN_CORRECTED
from solver.terms import AntuonoDensityDiffusion, ArtificialViscosity, Continuity, Gravity, LinearEOS, PressureGradient

from test_body_rhs import BOX_HI, BOX_LO, DX, G, H, L, RHO0, evaluate, tank_scene

C0_STIFF = 2000.0  # rho_j ~ rho0: the hydrostatic extrapolation of p_s is then exact to ~1e-7


def jittered_scene(form, seed=3, jitter=0.2, rotate=False):
    """Hydrostatic particles on a jittered lattice around the box (p exact at every particle)."""
    rng = np.random.default_rng(seed)
    g1 = np.arange(DX / 2, L, DX)
    x = np.stack(np.meshgrid(g1, g1, np.arange(DX / 2, H, DX), indexing="ij"), -1).reshape(-1, 3)
    x = x + rng.uniform(-jitter, jitter, x.shape) * DX
    x = x[(x[:, 2] > 0.1 * DX) & (x[:, 2] < H) & (x.min(1) > 0.1 * DX) & (x[:, :2].max(1) < L - 0.1 * DX)]
    el = SurfaceElements.box(BOX_LO, BOX_HI, 0.5 * 1.33 * DX)
    x = x[(el.winding_number(x) < 0.5) & ~el.distance_below(x, 0.5 * DX)]
    rho = RHO0 + RHO0 * G * (H - x[:, 2]) / C0_STIFF**2
    m = np.full(len(x), RHO0 * DX**3)
    fl = FluidParticles(x, np.zeros_like(x), rho, m, np.arange(len(x)))
    walls = MirrorWalls([WallPlane.of(a, s, v) for a, s, v in
                         [("x", "min", 0), ("x", "max", L), ("y", "min", 0), ("y", "max", L), ("z", "min", 0)]],
                        (0, 0, -G))
    terms = [Continuity(), AntuonoDensityDiffusion(0.1), PressureGradient(), ArtificialViscosity(0.01)]
    return Scene("jittered", fl, get_kernel("gaussian"), 1.33 * DX, DX, LinearEOS(C0_STIFF, RHO0), terms,
                 [Gravity((0, 0, -G))], walls=walls, bodies=el, body_pressure_form=form, gravity=(0, 0, -G))


@pytest.fixture(scope="module")
def jittered():
    return {form: (jittered_scene(form),) + evaluate(jittered_scene(form))
            for form in ("corrected", "symmetric", "difference")}


def _near_wet(scene, rhs):
    """Particles with elements within reach and below the free-surface layer (3h under z = H)."""
    near = np.diff(rhs.bodies.to_elements.start) > 0
    return near & (scene.fluid.x[:, 2] < H - 3 * scene.h)


def test_corrected_gradient_is_exact_for_hydrostatics_on_a_disordered_layout(jittered):
    scene, rhs, _, acc = jittered["corrected"]
    sel = _near_wet(scene, rhs)
    assert sel.sum() > 500
    exact_z = -G + RHO0 * G / scene.fluid.rho[sel]
    err = np.abs(acc[sel] - np.c_[np.zeros((sel.sum(), 2)), exact_z]).max() / G
    assert err < 1e-5
    # the symmetric and difference forms on the same layout are wrong by a sizeable fraction of g
    for form in ("symmetric", "difference"):
        s_scene, s_rhs, _, s_acc = jittered[form]
        assert np.abs(s_acc[sel, 2] - exact_z).max() / G > 0.1


def test_corrected_gradient_leaves_no_lattice_force_next_to_the_box():
    rhs, _, acc = evaluate(tank_scene("corrected"))
    near = np.diff(rhs.bodies.to_elements.start) > 0
    # what remains is the compressibility residual g (1 - rho0/rho) < g H / c0^2 = 1 % g (symmetric: 0.51 g)
    assert np.linalg.norm(acc[near], axis=1).max() / G < 0.012


def test_far_from_the_body_the_corrected_pass_equals_the_plain_pass():
    scene = tank_scene("corrected", box_lo=np.array([0.1, 0.1, 0.2]), box_hi=np.array([0.2, 0.2, 0.3]))
    plain = Scene(**{**scene.__dict__, "bodies": None})
    rhs_b, drho_b, acc_b = evaluate(scene)
    _, drho_p, acc_p = evaluate(plain)
    far = np.diff(rhs_b.bodies.to_elements.start) == 0
    assert far.sum() > 1000
    assert np.allclose(acc_b[far], acc_p[far], rtol=0, atol=1e-9 * G)
    assert np.allclose(drho_b[far], drho_p[far], rtol=0, atol=1e-9)


def test_corrected_form_keeps_the_symmetric_form_where_the_matrix_is_ill_conditioned():
    # a single row of particles along x under the box's bottom face: M has no yy component
    # (the face's normal is -z, the row has no y extent), lambda_min(M) ~ 0 < LAMBDA_MIN_CORRECTED,
    # and the pass falls back to the symmetric form there; the full tank below it is corrected
    base = tank_scene("corrected")
    x = np.c_[np.arange(0.11, 0.2, DX), np.full(5, 0.15), np.full(5, BOX_LO[2] - 0.5 * DX)]
    rho = RHO0 + RHO0 * G * (H - x[:, 2]) / base.eos.c0**2
    row = FluidParticles(x, np.zeros_like(x), rho, np.full(5, RHO0 * DX**3), np.arange(5))
    results = {}
    for form in ("corrected", "symmetric"):
        sc = Scene(**{**tank_scene(form).__dict__, "fluid": row, "walls": None})
        results[form] = evaluate(sc)
    rhs_c, _, acc_c = results["corrected"]
    assert (np.diff(rhs_c.bodies.to_elements.start) > 0).all()
    assert np.isfinite(acc_c).all()
    assert np.allclose(acc_c, results["symmetric"][2], rtol=1e-10, atol=1e-9 * G)
    assert LAMBDA_MIN_CORRECTED == pytest.approx(0.2)
