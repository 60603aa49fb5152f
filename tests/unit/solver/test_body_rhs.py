"""Right-hand side next to a body of surface elements, on a hydrostatic lattice at rest.

Reference: p = rho0 g (H - z); the wall pressure of every wet element and the
buoyancy rho0 g V_box follow from it.  The discrete/continuous Shepard mismatch on a lattice
(this project's estimate, docs/validation.md; Mayrhofer et al. 2013 describe the same mismatch)
predicts that the symmetric (p_j + p_i) form leaves a spurious force 2 p_i eps_i / (rho_i gamma_i)
of several g at depth, which the difference form removes.
"""
import numpy as np
import pytest

from solver import Scene, hydrostatic_block
from solver.boundaries import MirrorWalls, SurfaceElements, WallPlane
from solver.kernels import get_kernel
from solver.particles import FluidParticles
from solver.terms import AntuonoDensityDiffusion, ArtificialViscosity, Continuity, Gravity, LinearEOS, PressureGradient

G, RHO0, H, L, DX = 9.81, 1000.0, 0.3, 0.3, 0.02
C0 = 10 * np.sqrt(G * H)
BOX_LO, BOX_HI = np.array([0.1, 0.1, 0.06]), np.array([0.2, 0.2, 0.16])


def tank_scene(form, box=True, box_lo=BOX_LO, box_hi=BOX_HI):
    fl = hydrostatic_block(np.zeros(3), np.array([L, L, H]), DX, RHO0, C0, G)
    el = SurfaceElements.box(box_lo, box_hi, 0.5 * 1.33 * DX) if box else None
    if el is not None:
        keep = (el.winding_number(fl.x) < 0.5) & ~el.distance_below(fl.x, 0.5 * DX * (1 - 1e-6))
        fl = FluidParticles(fl.x[keep], fl.v[keep], fl.rho[keep], fl.m[keep], np.arange(keep.sum()))
    walls = MirrorWalls([WallPlane.of(a, s, v) for a, s, v in
                         [("x", "min", 0), ("x", "max", L), ("y", "min", 0), ("y", "max", L), ("z", "min", 0)]],
                        (0, 0, -G))
    terms = [Continuity(), AntuonoDensityDiffusion(0.1), PressureGradient(), ArtificialViscosity(0.01)]
    return Scene("tank", fl, get_kernel("gaussian"), 1.33 * DX, DX, LinearEOS(C0, RHO0), terms, [Gravity((0, 0, -G))],
                 walls=walls, bodies=el, body_pressure_form=form, gravity=(0, 0, -G))


def evaluate(scene):
    rhs = scene.build_rhs()
    f = scene.fluid
    rhs.rebuild(f.x, f.v, f.rho, f.m)
    drho, acc = np.zeros(f.n), np.zeros((f.n, 3))
    rhs(f.x, f.v, f.rho, f.m, drho, acc)
    return rhs, drho, acc


@pytest.fixture(scope="module")
def difference():
    return (tank_scene("difference"),) + evaluate(tank_scene("difference"))


def test_layout_keeps_the_half_spacing_layers(difference):
    scene = difference[0]
    z = scene.fluid.x[:, 2]
    under = (np.abs(scene.fluid.x[:, 0] - 0.15) < 0.011) & (np.abs(scene.fluid.x[:, 1] - 0.15) < 0.011)
    assert np.allclose(np.sort(z[under])[:3], [0.01, 0.03, 0.05])  # the layer dx/2 below the box is kept
    assert (scene.bodies.winding_number(scene.fluid.x) > 0.5).sum() == 0


def test_wall_pressure_and_buoyancy_at_rest(difference):
    scene, rhs, _, _ = difference
    bw = rhs.bodies
    rhs.refresh_wall_pressure(scene.fluid.x, scene.fluid.v, scene.fluid.rho, scene.fluid.m)
    real = bw.elements.body >= 0
    exact = RHO0 * G * (H - bw.elements.centroid[real, 2])
    assert np.abs(bw.p_s[real] / exact - 1).max() < 0.005
    force, moment = bw.forces()["box"]
    volume = np.prod(BOX_HI - BOX_LO)
    assert force[2] / (RHO0 * G * volume) == pytest.approx(1.0, abs=0.005)
    assert np.abs(force[:2]).max() < 1e-9 * force[2] and np.abs(moment).max() < 1e-9 * force[2]


def test_difference_form_removes_the_lattice_force_that_the_symmetric_form_leaves(difference):
    _, rhs_d, _, acc_d = difference
    near = np.diff(rhs_d.bodies.to_elements.start) > 0
    _, _, acc_s = evaluate(tank_scene("symmetric"))
    a_d = np.linalg.norm(acc_d[near], axis=1).max() / G
    a_s = np.linalg.norm(acc_s[near], axis=1).max() / G
    # the lattice-mismatch estimate (docs/validation.md) predicts ~0.05 (H/h) g = 0.56 g for the symmetric
    # form at H/h = 11: measured 0.51 g;
    # the difference form leaves 0.038 g (at the box's bottom edges)
    assert a_s > 0.3
    assert a_d < 0.1 and a_d < a_s / 5


def test_far_from_the_body_the_wall_pass_equals_the_plain_pass():
    scene = tank_scene("difference", box_lo=np.array([0.1, 0.1, 0.2]), box_hi=np.array([0.2, 0.2, 0.3]))
    plain = Scene(**{**scene.__dict__, "bodies": None})
    rhs_b, drho_b, acc_b = evaluate(scene)
    _, drho_p, acc_p = evaluate(plain)
    far = np.diff(rhs_b.bodies.to_elements.start) == 0
    assert far.sum() > 1000
    assert np.allclose(acc_b[far], acc_p[far], rtol=0, atol=1e-9 * G)
    assert np.allclose(drho_b[far], drho_p[far], rtol=0, atol=1e-9)
