"""Particle shifting (solver.shifting; Sun et al. 2017): no shift on a regular lattice, a disordered
lattice made more uniform, no shift on the free surface and none across it near it, the fields carried
to first order (exact for linear fields), and refused where its sums would be incomplete."""
from pathlib import Path

import numpy as np
import pytest

from solver import hydrostatic_block
from solver.kernels import get_kernel
from solver.shifting import LAMBDA_FREE, ParticleShifting
from solver.terms import LinearEOS

DX = 0.1
KERNEL = get_kernel("wendland_c2")
H = 1.33 * DX
EOS = LinearEOS(10.0, 1000.0)


def _block(n=14, jitter=0.0, seed=1):
    f = hydrostatic_block(np.zeros(3), np.full(3, n * DX), DX, 1000.0, 10.0, 0.0)
    if jitter:
        f.x += np.random.default_rng(seed).uniform(-jitter, jitter, f.x.shape) * DX
    return f


def _interior(f, depth=3.0):
    lo, hi = f.x.min(axis=0), f.x.max(axis=0)
    return np.all((f.x > lo + depth * DX) & (f.x < hi - depth * DX), axis=1)


def _concentration(f):
    """sum_j W_ij V_j of every particle, brute force (Wendland C2: (1 - q/2)^4 (2q + 1), q = r/h)."""
    V = f.m / f.rho
    q = np.sqrt(((f.x[:, None, :] - f.x[None, :, :]) ** 2).sum(axis=2)) / H
    w = np.where(q < 2.0, (1.0 - 0.5 * q) ** 4 * (2.0 * q + 1.0), 0.0) * 21.0 / (16.0 * np.pi * H**3)
    return (w * V[None, :]).sum(axis=1)


def test_regular_lattice_is_not_shifted():
    f = _block()
    d = ParticleShifting(1.0).shift(f, KERNEL, H, DX, dt=0.01, eos=EOS)
    inside = _interior(f)
    assert inside.sum() == 6**3
    assert np.abs(d[inside]).max() < 1e-12 * DX


def test_disordered_lattice_becomes_more_uniform():
    f = _block(jitter=0.2)
    inside = _interior(f)
    spread0 = _concentration(f)[inside].std()
    shifter = ParticleShifting(1.0)
    for _ in range(10):  # coefficient 4 h U dt = 0.3 h^2 (the rotating square's at C = 0.5)
        shifter.shift(f, KERNEL, H, DX, dt=0.01, eos=EOS)
    spread = _concentration(f)[inside].std()
    assert spread < 0.3 * spread0, (spread0, spread)  # measured 0.19


def test_free_surface_kept():
    """A flat top over a horizontally disordered block: the surface layer (lambda = 0.5) is not shifted,
    the layers below it move along the surface (the normal is z)."""
    f = _block()
    f.x[:, :2] += np.random.default_rng(3).uniform(-0.1, 0.1, (f.n, 2)) * DX
    shifter = ParticleShifting(1.0)
    x0 = f.x.copy()
    d = shifter.shift(f, KERNEL, H, DX, dt=0.01, eos=EOS)
    moved = np.linalg.norm(d, axis=1)
    side = np.all((x0[:, :2] > 3.0 * DX) & (x0[:, :2] < 11.0 * DX), axis=1)  # away from the vertical faces
    top = x0[:, 2].max()
    surface = side & (x0[:, 2] == top)
    assert surface.sum() >= 49 and np.all(moved[surface] == 0.0)
    below = side & (x0[:, 2] < top) & (x0[:, 2] > top - 2.5 * DX)  # within 2h of the surface layer
    assert moved[below].min() > 5e-4 * DX  # measured 1.3e-3
    # the normal there is the surface particles' (their own tilts with the disorder): measured 0.027
    assert np.abs(d[below, 2]).max() < 0.055 * moved[below].max()


def test_fields_carried_to_first_order():
    f = _block(jitter=0.2, seed=5)
    a, omega = 0.01, 0.3
    f.rho[:] = 1000.0 * (1.0 + a * f.x[:, 0] + 0.5 * a * f.x[:, 2])
    f.v[:] = omega * np.column_stack([-f.x[:, 1], f.x[:, 0], 0.2 * f.x[:, 2]])
    inside = _interior(f)
    d = ParticleShifting(1.0).shift(f, KERNEL, H, DX, dt=0.025, eos=EOS)
    assert np.linalg.norm(d[inside], axis=1).min() > 1e-3 * DX
    rho_new = 1000.0 * (1.0 + a * f.x[:, 0] + 0.5 * a * f.x[:, 2])
    v_new = omega * np.column_stack([-f.x[:, 1], f.x[:, 0], 0.2 * f.x[:, 2]])
    np.testing.assert_allclose(f.rho[inside], rho_new[inside], rtol=1e-12)
    np.testing.assert_allclose(f.v[inside], v_new[inside], rtol=0, atol=1e-12)


def test_needs_a_reference_speed():
    with pytest.raises(ValueError, match="reference speed"):
        ParticleShifting(0.0)


def test_surface_threshold_is_sun_et_al():
    assert LAMBDA_FREE == 0.55


@pytest.mark.parametrize("over, text", [
    ({"bodies": [{"name": "box", "box": {"min": [0.3, 0.0, 0.0], "max": [0.4, 0.1, 0.05]}}]}, "with bodies"),
])
def test_refused_where_its_sums_are_incomplete(over, text):
    from shipwave.config import SceneError, load_scene

    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "dam_break_quasi2d.yaml"
    with pytest.raises(SceneError, match=text) as err:
        load_scene(scene, overrides={"particle_shifting": {"coefficient": 1.0}, **over})
    assert "particle_shifting" in str(err.value) and "remove particle_shifting:" in str(err.value)


def test_refused_in_a_quasi_2d_slab():
    from shipwave.config import SceneError, load_scene

    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "dam_break_quasi2d.yaml"
    with pytest.raises(SceneError, match="quasi-2D slab") as err:  # y walls 4 dx apart, support 4 dx
        load_scene(scene, overrides={"particle_shifting": {"coefficient": 1.0}})
    assert "widen the slab along y" in str(err.value)
    load_scene(scene, overrides={"particle_shifting": {"coefficient": 1.0}, "domain.max": [0.6, 0.04, 0.3],
                                 "fluid.0.box.max": [0.1, 0.04, 0.2]})  # 8 dx: accepted


@pytest.mark.parametrize("kernel, h_over_dx, growth", [("wendland_c2", 1.33, 40.0), ("gaussian", 1.33, 1.4)])
def test_cubic_lattice_is_rearranged(kernel, h_over_dx, growth):
    """The cubic lattice is an equilibrium of the shifting but not a stable one: a 1e-3 dx perturbation
    grows (measured in 30 shifts of 0.6 h^2: 75x Wendland C2, 1.6x Gaussian, h/dx = 1.33; 2.0x Wendland
    h/dx = 2), the particles move towards an isotropic arrangement.  Harmless in 3D, it breaks a quasi-2D
    slab's identical layers (hence the refusal above)."""
    k, h = get_kernel(kernel), h_over_dx * DX
    f = hydrostatic_block(np.zeros(3), np.full(3, 16 * DX), DX, 1000.0, 10.0, 0.0)
    x0 = f.x.copy()
    lo, hi = x0.min(axis=0), x0.max(axis=0)
    inside = np.all((x0 > lo + 5 * DX) & (x0 < hi - 5 * DX), axis=1)
    f.x += np.random.default_rng(1).uniform(-1e-3, 1e-3, f.x.shape) * DX
    e0 = np.abs(f.x - x0)[inside].max()
    shifter = ParticleShifting(1.0)
    for _ in range(30):
        shifter.shift(f, k, h, DX, dt=0.6 * h / 4.0, eos=EOS)  # 4 h U dt = 0.6 h^2
    assert np.abs(f.x - x0)[inside].max() / e0 > growth


def test_refused_with_open_boundaries():
    from shipwave.config import SceneError, load_scene

    scene = Path(__file__).resolve().parents[3] / "config" / "cases" / "open_channel.yaml"
    with pytest.raises(SceneError, match="with open_boundaries"):
        load_scene(scene, overrides={"particle_shifting": {"coefficient": 1.0}})


def test_wall_images_kept_between_steps_shift_as_fresh_ones():
    """Next to a mirror floor the shift reads the particles' images; the shifter keeps the images' own wall
    object between steps (rebuilt only for another walls object): three steps with it move every particle
    exactly as three shifters that each build the images afresh, and the images matter (the floor's layer
    moves differently without them)."""
    from solver.boundaries import MirrorWalls, WallPlane

    walls = MirrorWalls([WallPlane.of("z", "min", 0.0)], (0.0, 0.0, -9.81))
    kept, fresh, bare = _block(jitter=0.2), _block(jitter=0.2), _block(jitter=0.2)
    shifter = ParticleShifting(1.0)
    for _ in range(3):
        shifter.shift(kept, KERNEL, H, DX, dt=0.01, walls=walls, eos=EOS)
        ParticleShifting(1.0).shift(fresh, KERNEL, H, DX, dt=0.01, walls=walls, eos=EOS)
        ParticleShifting(1.0).shift(bare, KERNEL, H, DX, dt=0.01, eos=EOS)
    assert shifter._images[0] is walls
    np.testing.assert_array_equal(kept.x, fresh.x)
    floor = fresh.x[:, 2] < 1.5 * DX
    assert np.abs(fresh.x[floor] - bare.x[floor]).max() > 1e-3 * DX
