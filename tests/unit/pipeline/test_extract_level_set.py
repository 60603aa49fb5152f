"""Colour-function level set on synthetic particle sets with a known surface (flat, sinusoidal, sloping).

The particle sets are cubic lattices sheared vertically so that the top
particle of every column sits at eta(x, y) - dx/2 (volume dx^3 each, the
shear keeps the volume): the physical surface is eta.  Acceptance: eta
within 0.1 dx away from walls (beyond the kernel support 3h of the edges of
the block); with wall images also next to the walls.
"""
import numpy as np
import pytest

from shipwave.extract.colour import colour_function, surface_elevation
from shipwave.extract.images import wall_images

DX = 0.01
H = 1.33 * DX
SUPPORT = 3.0 * H


def sheared_block(eta, nx, ny, nz, dx=DX, x0=0.0, y0=0.0):
    """Columns at lattice (x, y); particles at z = eta(x, y) - dx/2 - k dx, k < nz."""
    xs = x0 + (np.arange(nx) + 0.5) * dx
    ys = y0 + (np.arange(ny) + 0.5) * dx
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    top = eta(gx, gy) - 0.5 * dx
    pts = [np.column_stack([gx.ravel(), gy.ravel(), (top - k * dx).ravel()]) for k in range(nz)]
    x = np.concatenate(pts)
    return x, np.full(x.shape[0], dx**3)


def interior_points(nx, ny, margin, dx=DX, n=15):
    xs = np.linspace(margin, nx * dx - margin, n)
    ys = np.linspace(margin, ny * dx - margin, n)
    gx, gy = np.meshgrid(xs, ys)
    return np.column_stack([gx.ravel(), gy.ravel()])


def test_colour_is_one_inside_and_half_at_the_surface():
    x, v = sheared_block(lambda a, b: 0.0 * a + 0.2, 16, 16, 16)
    c = colour_function(np.array([[0.08, 0.08, 0.1], [0.08, 0.08, 0.2]]), x, v, H)
    assert c[0] == pytest.approx(1.0, abs=2e-3)   # kernel sum of a full lattice
    assert c[1] == pytest.approx(0.5, abs=2e-3)   # the top plane + dx/2


def test_flat_surface_no_walls_interior():
    eta0 = 0.123
    x, v = sheared_block(lambda a, b: 0.0 * a + eta0, 24, 24, 12)
    pts = interior_points(24, 24, SUPPORT + DX)
    eta, nc = surface_elevation(pts, x, v, H, z_range=(0.0, 0.2), dx=DX)
    assert np.all(nc == 1)
    assert np.max(np.abs(eta - eta0)) < 0.1 * DX


def test_sinusoidal_surface_in_x_and_y():
    lam, amp, mean = 32 * DX, 1.0 * DX, 0.15

    def eta_fn(a, b):
        return mean + amp * np.cos(2 * np.pi * a / lam) * np.sin(2 * np.pi * b / lam + 0.3)

    x, v = sheared_block(eta_fn, 40, 40, 12)
    pts = interior_points(40, 40, SUPPORT + DX, n=21)
    eta, _ = surface_elevation(pts, x, v, H, z_range=(0.0, 0.25), dx=DX)
    err = eta - eta_fn(pts[:, 0], pts[:, 1])
    assert np.max(np.abs(err)) < 0.1 * DX, np.max(np.abs(err)) / DX
    # the surface really varies: a flat answer would miss by the amplitude
    assert np.ptp(eta) > 1.5 * amp


def test_sloping_plane():
    def eta_fn(a, b):
        return 0.12 + 0.15 * a - 0.1 * b

    x, v = sheared_block(eta_fn, 32, 32, 12)
    pts = interior_points(32, 32, SUPPORT + DX)
    eta, _ = surface_elevation(pts, x, v, H, z_range=(0.0, 0.25), dx=DX)
    assert np.max(np.abs(eta - eta_fn(pts[:, 0], pts[:, 1]))) < 0.1 * DX


def test_wall_images_complete_the_support_next_to_walls():
    """Tank with walls on x, y (both sides) and the floor: with images eta is right up to the walls,
    without them it is wrong by more than 0.1 dx next to the walls (so the images matter)."""
    eta0, n = 0.1, 16
    x, v = sheared_block(lambda a, b: 0.0 * a + eta0, n, n, 10)
    walls = {0: (0.0, n * DX), 1: (0.0, n * DX), 2: (0.0, None)}
    xa, va = wall_images(x, v, walls, SUPPORT)
    g = (np.arange(n) + 0.5) * DX
    pts = np.array([[a, b] for a in g for b in g])
    eta, _ = surface_elevation(pts, xa, va, H, z_range=(0.0, 0.2), dx=DX)
    assert np.max(np.abs(eta - eta0)) < 0.1 * DX
    eta_bare, _ = surface_elevation(pts, x, v, H, z_range=(0.0, 0.2), dx=DX)
    assert np.nanmax(np.abs(eta_bare - eta0)) > 0.1 * DX


def test_thin_slab_between_two_walls():
    """Quasi-2D slab of 2 particle layers between mirror walls: the image series fills the support."""
    eta0 = 0.08
    x, v = sheared_block(lambda a, b: 0.0 * a + eta0, 20, 2, 10)
    xa, va = wall_images(x, v, {1: (0.0, 2 * DX), 2: (0.0, None)}, SUPPORT)
    pts = np.column_stack([np.linspace(0.06, 0.14, 9), np.full(9, DX)])
    eta, _ = surface_elevation(pts, xa, va, H, z_range=(0.0, 0.2), dx=DX)
    assert np.max(np.abs(eta - eta0)) < 0.1 * DX


def test_dry_column_and_overturning_crest():
    """No fluid -> NaN; a layer of fluid over air over fluid -> 2 crossings, the highest returned."""
    x1, v1 = sheared_block(lambda a, b: 0.0 * a + 0.1, 20, 20, 10)
    x2, v2 = sheared_block(lambda a, b: 0.0 * a + 0.3, 20, 20, 6)
    x, v = np.concatenate([x1, x2]), np.concatenate([v1, v2])
    eta, nc = surface_elevation(np.array([[0.1, 0.1], [0.5, 0.5]]), x, v, H, z_range=(0.0, 0.4), dx=DX)
    assert nc[0] == 2 and abs(eta[0] - 0.3) < 0.1 * DX
    assert np.isnan(eta[1]) and nc[1] == 0
