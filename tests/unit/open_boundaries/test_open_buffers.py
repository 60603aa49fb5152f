"""Inflow and outflow buffers: a perfect moving lattice, no gaps, no mass drift, deletion past the buffer."""
import numpy as np
import pytest

from solver.open_boundaries import (IdAllocator, InflowBuffer, InletLattice, OutflowBuffer, buffer_planes, hydrostatic_density,
                                    lattice_coordinates)

DX = 0.01
RHO0, C0, G = 1000.0, 10.0, 9.81


def _inflow(n_planes=6):
    y = lattice_coordinates(0.0, 0.04, DX)
    z = lattice_coordinates(0.0, 0.1, DX)
    return InflowBuffer.single(0.0, n_planes, DX, y, z, 0.1, RHO0, C0, G, IdAllocator(1000)), y, z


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
    plane = b.plane_mass()
    for _ in range(400):
        S += rng.uniform(0.0, 0.4 * DX)  # a rebuild moves the buffer by less than the skin
        fl = b.take_crossed(S, 0.3)
        entered_mass += fl.m.sum()
        assert (fl.x[:, 0] >= 0.0).all() and np.all(fl.v[:, 0] == 0.3)
        created += b.create(S, ids)
        all_ids |= set(b.id.tolist())
        x = b.xi[:, 0] + S
        # no gap: the buffer spans from its upstream plane (within one spacing of x_first) to the inlet
        assert b.x_first[0] - 1e-12 <= x.min() < b.x_first[0] + DX
        assert x.max() < 0.0
        # perfect lattice: every plane is an integer number of spacings from the first one
        k = (x - x.min()) / DX
        np.testing.assert_allclose(k, np.round(k), atol=1e-9)
    # mass conservation: what entered is the planes that crossed; the count of planes is S/dx to one plane
    n_crossed = entered_mass / plane
    assert n_crossed == pytest.approx(round(n_crossed), abs=1e-9)
    assert abs(n_crossed - S / DX) <= 1.0
    assert created == round(n_crossed) * b.lattices[0].plane_size
    assert len(all_ids) == b.n + round(n_crossed) * b.lattices[0].plane_size  # ids are never reused


def test_two_band_inflow_feeds_each_lattice_at_its_own_rate_with_one_mass_flux():
    """A fine lattice (dx) over a coarse one (1.5 dx in x, 1.6 in y, 1.5 in z): each stays a perfect
    lattice of its own spacing, and each delivers rho U A per unit time through its own part A of the
    section (to one plane of each)."""
    z_i = 0.06
    coarse = (1.5 * DX, 0.04 / round(0.04 / (1.5 * DX)), 0.06 / round(0.06 / (1.5 * DX)))
    fine = InletLattice(DX, lattice_coordinates(0.0, 0.04, DX), lattice_coordinates(z_i, 0.1, DX),
                        buffer_planes(0.03, 0.005, DX))
    coarse_lat = InletLattice(coarse, lattice_coordinates(0.0, 0.04, coarse[1]), lattice_coordinates(0.0, z_i, coarse[2]),
                              buffer_planes(0.03, 0.005, coarse[0]))
    b = InflowBuffer(0.0, [fine, coarse_lat], 0.1, RHO0, C0, G, IdAllocator(1000))
    assert b.length == pytest.approx(max(fine.length, coarse_lat.length))
    assert fine.length >= 0.035 and coarse_lat.length >= 0.035  # each covers the support + skin
    ids = IdAllocator(10**6)
    rng = np.random.default_rng(5)
    S, entered = 0.0, {"fine": 0.0, "coarse": 0.0}
    for _ in range(300):
        S += rng.uniform(0.0, 0.4 * DX)
        fl = b.take_crossed(S, 0.3)
        below = fl.x[:, 2] < z_i
        entered["coarse"] += fl.m[below].sum()
        entered["fine"] += fl.m[~below].sum()
        b.create(S, ids)
        x = b.xi[:, 0] + S
        for k, (lat, sel) in enumerate(((fine, b.xi[:, 2] > z_i), (coarse_lat, b.xi[:, 2] < z_i))):
            xs = x[sel]
            assert b.x_first[k] - 1e-12 <= xs.min() < b.x_first[k] + lat.dx  # no gap upstream
            assert xs.max() < 0.0
            kk = (xs - xs.min()) / lat.dx
            np.testing.assert_allclose(kk, np.round(kk), atol=1e-9)  # a perfect lattice of its own spacing
    # each lattice's mass through its own part of the section: rho U A t to one plane of that lattice
    for name, lat, z0, z1 in (("fine", fine, z_i, 0.1), ("coarse", coarse_lat, 0.0, z_i)):
        rho_mean = b._plane_m[0 if name == "fine" else 1].sum() / lat.plane_size / lat.cell_volume
        expected = rho_mean * S * 0.04 * (z1 - z0)
        one_plane = rho_mean * lat.dx * 0.04 * (z1 - z0)
        assert abs(entered[name] - expected) <= one_plane * (1 + 1e-9)
    assert np.unique(b.id).size == b.n
    # the two lattices' particle masses differ by the cell volumes (3.4x: told apart by mass)
    m_fine, m_coarse = b.m[b.xi[:, 2] > z_i], b.m[b.xi[:, 2] < z_i]
    assert m_coarse.min() > 3.0 * m_fine.max()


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


def test_restored_buffer_of_an_older_checkpoint_keeps_creating_planes():
    """A checkpoint written before buffers held lattices stores ``xi_up`` as one number, and HDF5 gives
    arrays back: ``restore`` brings it to one float per lattice once (``after_restore``), and the restored
    buffer creates the same planes as the buffer it was captured from."""
    from solver.checkpoint import capture, restore

    ref, _, _ = _inflow()
    state = capture(ref)
    S = 2.5 * DX
    n_ref = ref.create(S, IdAllocator(5000))
    assert n_ref == 2 * ref.lattices[0].plane_size
    for old_form in (float(state["xi_up"][0]), np.array(state["xi_up"])):
        b, _, _ = _inflow()
        restore(b, {**state, "xi_up": old_form})
        assert isinstance(b.xi_up, list) and all(isinstance(v, float) for v in b.xi_up)
        assert b.create(S, IdAllocator(5000)) == n_ref
        np.testing.assert_array_equal(b.xi, ref.xi)
