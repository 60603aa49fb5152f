"""Inflow and outflow buffers: a perfect moving lattice, no gaps, no mass drift, deletion past the buffer."""
import numpy as np
import pytest

from solver.open_boundaries import (IdAllocator, InflowBuffer, OutflowBuffer, buffer_planes, hydrostatic_density,
                                    lattice_coordinates)

DX = 0.01
RHO0, C0, G = 1000.0, 10.0, 9.81


def _inflow(n_planes=6):
    y = lattice_coordinates(0.0, 0.04, DX)
    z = lattice_coordinates(0.0, 0.1, DX)
    return InflowBuffer(0.0, n_planes, DX, y, z, 0.1, RHO0, C0, G, IdAllocator(1000)), y, z


def test_initial_inflow_is_the_fluid_lattice_continued_upstream():
    b, y, z = _inflow()
    assert b.n == 6 * y.size * z.size
    xs = np.unique(np.round(b.xi[:, 0] / DX - 0.5, 9))
    np.testing.assert_allclose(xs, -np.arange(1, 7)[::-1])  # planes at -dx/2 ... -5.5 dx
    np.testing.assert_allclose(b.rho, hydrostatic_density(b.xi[:, 2], 0.1, RHO0, C0, G))
    np.testing.assert_allclose(b.m, b.rho * DX**3)
    assert b.id.min() == 1000 and np.unique(b.id).size == b.n


def test_moving_buffer_never_gaps_and_converts_exactly_the_crossed_mass():
    b, y, z = _inflow()
    ids = IdAllocator(5000)
    rng = np.random.default_rng(3)
    S, entered_mass, created, all_ids = 0.0, 0.0, 0, set(b.id.tolist())
    plane = b.plane_mass
    for _ in range(400):
        S += rng.uniform(0.0, 0.4 * DX)  # a rebuild moves the buffer by less than the skin
        fl = b.take_crossed(S, 0.3)
        entered_mass += fl.m.sum()
        assert (fl.x[:, 0] >= 0.0).all() and np.all(fl.v[:, 0] == 0.3)
        created += b.create(S, ids)
        all_ids |= set(b.id.tolist())
        x = b.xi[:, 0] + S
        # no gap: the buffer spans from its upstream plane (within one spacing of x_first) to the inlet
        assert b.x_first - 1e-12 <= x.min() < b.x_first + DX
        assert x.max() < 0.0
        # perfect lattice: every plane is an integer number of spacings from the first one
        k = (x - x.min()) / DX
        np.testing.assert_allclose(k, np.round(k), atol=1e-9)
    # mass conservation: what entered is the planes that crossed; the count of planes is S/dx to one plane
    n_crossed = entered_mass / plane
    assert n_crossed == pytest.approx(round(n_crossed), abs=1e-9)
    assert abs(n_crossed - S / DX) <= 1.0
    assert created == round(n_crossed) * b.plane_size
    assert len(all_ids) == b.n + round(n_crossed) * b.plane_size  # ids are never reused


def test_outflow_admits_with_hydrostatic_density_and_deletes_past_its_end():
    o = OutflowBuffer(1.0, 0.06, 0.1, RHO0, C0, G)
    x = np.array([[1.001, 0.01, 0.02], [1.03, 0.02, 0.09]])
    o.admit(x, np.array([1e-3, 2e-3]), np.array([7, 8]), S=0.5)
    np.testing.assert_allclose(o.xi[:, 0], x[:, 0] - 0.5)
    np.testing.assert_allclose(o.rho, RHO0 + RHO0 * G * (0.1 - x[:, 2]) / C0**2)
    assert o.delete_expired(0.5 + 0.0299) == (0, 0.0)
    k, mass = o.delete_expired(0.5 + 0.0301)
    assert (k, mass) == (1, pytest.approx(2e-3)) and o.id.tolist() == [7]


def test_buffer_planes_cover_the_support():
    assert buffer_planes(0.0399, 0.002, 0.01) == 6
    assert (buffer_planes(0.04, 0.0, 0.01) - 1.5) * 0.01 + 0.005 >= 0.04
