"""Built-in bodies of ``shipwave hull`` against analytic values and numerical quadrature."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import dblquad

from shipwave.hull import make_body
from shipwave.hull.hydrostatics import hydrostatics
from shipwave.hull.parametric import ruled_mesh, ruled_point, wigley_half_breadth, wigley_mesh
from shipwave.hull.elements import edge_lengths

from hull_testutil import signed_volume

L, B, T = 1.0, 0.186, 0.063  # the Alliance ratios at numerical scale (seed Table II)


def wigley_wetted_quadrature(L, B, T):
    """2 * int int sqrt(1 + y_x^2 + y_z^2) dz dx over x in [-L/2, L/2], z in [-T, 0]."""
    def integrand(z, x):
        yx = 0.5 * B * (-8.0 * x / L ** 2) * (1.0 - (z / T) ** 2)
        yz = 0.5 * B * (1.0 - (2.0 * x / L) ** 2) * (-2.0 * z / T ** 2)
        return math.sqrt(1.0 + yx * yx + yz * yz)

    val, err = dblquad(integrand, -0.5 * L, 0.5 * L, -T, 0.0, epsabs=1e-12, epsrel=1e-10)
    assert err < 1e-8
    return 2.0 * val


@pytest.fixture(scope="module")
def wigley():
    return make_body("wigley", element_size=0.01)


def test_wigley_volume_is_four_ninths_LBT(wigley):
    a = wigley.attrs
    assert a["displaced_volume"] == pytest.approx(4.0 / 9.0 * L * B * T, rel=5e-3)
    assert a["block_coefficient"] == pytest.approx(4.0 / 9.0, rel=5e-3)


def test_wigley_volume_converges_second_order():
    exact = 4.0 / 9.0 * L * B * T
    err = [abs(make_body("wigley", element_size=E).attrs["displaced_volume"] - exact) for E in (0.04, 0.02)]
    # inscribed facets: error ~ E^2, so halving E divides it by ~4
    assert err[1] < err[0] / 3.0


def test_wigley_wetted_surface_matches_quadrature(wigley):
    ref = wigley_wetted_quadrature(L, B, T)
    assert wigley.attrs["wetted_surface"] == pytest.approx(ref, rel=5e-3)


def test_wigley_other_dimensions():
    el = make_body("wigley", L=2.0, B=0.3, T=0.12, freeboard=0.05, element_size=0.02)
    a = el.attrs
    assert a["displaced_volume"] == pytest.approx(4.0 / 9.0 * 2.0 * 0.3 * 0.12, rel=5e-3)
    assert a["wetted_surface"] == pytest.approx(wigley_wetted_quadrature(2.0, 0.3, 0.12), rel=5e-3)
    assert a["length_wl"] == pytest.approx(2.0, rel=1e-12)
    assert a["beam_wl"] == pytest.approx(0.3, rel=1e-12)
    assert a["draft"] == pytest.approx(0.12, rel=1e-12)
    assert el.vertices[:, 2].max() == pytest.approx(0.05)


def test_wigley_waterplane_and_centre_of_buoyancy(wigley):
    a = wigley.attrs
    # A_wp = int B(1-4x^2/L^2) dx = 2/3 L B;  z_B = int z (1-z^2/T^2) / int (1-z^2/T^2) = -3T/8
    assert a["waterplane_area"] == pytest.approx(2.0 / 3.0 * L * B, rel=5e-3)
    cb = a["centre_of_buoyancy"]
    assert cb[2] == pytest.approx(-3.0 * T / 8.0, rel=5e-3)
    assert abs(cb[0]) < 1e-12 and abs(cb[1]) < 1e-12  # mesh symmetric fore-aft and port-starboard
    assert (a["length_wl"], a["beam_wl"], a["draft"]) == pytest.approx((L, B, T), rel=1e-12)


def test_wigley_mesh_closed_on_surface_and_within_size(wigley):
    V, F = wigley.vertices, wigley.faces
    assert wigley.attrs["repairs"] == "[]"  # closed and outward by construction: nothing to repair
    assert edge_lengths(V, F).max() <= 0.01
    # every edge is shared by exactly two faces with opposite directions (closed, consistent)
    e = F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    assert len({tuple(x) for x in e}) == len(e)
    assert {tuple(x) for x in e} == {tuple(x) for x in e[:, ::-1]}
    below = V[:, 2] <= 0.0
    y = wigley_half_breadth(V[below, 0], V[below, 2], L, B, T)
    inside_lid = np.isclose(V[below, 2], 0.0) & (np.abs(V[below, 1]) < y - 1e-12)
    assert np.allclose(np.abs(V[below, 1])[~inside_lid], y[~inside_lid], atol=1e-15)
    # no element straddles the design waterline (z = 0 is a node row)
    zc = V[F][:, :, 2]
    assert not np.any((zc.min(axis=1) < -1e-15) & (zc.max(axis=1) > 1e-15))


def test_wigley_normals_point_out(wigley):
    # divergence theorem: sum S n . c / 3 = enclosed volume > 0 only for outward normals
    vol = float(np.sum(wigley.area * np.einsum("ij,ij->i", wigley.normal, wigley.centroid)) / 3.0)
    assert vol == pytest.approx(signed_volume(wigley.vertices, wigley.faces), rel=1e-10)
    assert vol > 0
    side = np.abs(wigley.normal[:, 1]) > 1e-9  # hull sides (not the deck lid)
    assert np.all(np.sign(wigley.normal[side, 1]) == np.sign(wigley.centroid[side, 1]))


@pytest.mark.parametrize("rotate", [0.0, 30.0])
def test_box_hydrostatics_exact(rotate):
    lo, hi, zw = np.array([0.0, -0.2, -0.3]), np.array([0.8, 0.2, 0.1]), -0.05
    el = make_body("box", lo=lo, hi=hi, element_size=0.07, waterline=zw, rotate_z=rotate, translate=(0.1, 0.2, 0.0))
    a = el.attrs
    Lx, Ly, d = 0.8, 0.4, zw - lo[2]
    assert a["displaced_volume"] == pytest.approx(Lx * Ly * d, rel=1e-12)
    assert a["wetted_surface"] == pytest.approx(Lx * Ly + 2 * (Lx + Ly) * d, rel=1e-12)
    assert a["waterplane_area"] == pytest.approx(Lx * Ly, rel=1e-12)
    assert a["block_coefficient"] == pytest.approx(1.0, rel=1e-12)
    assert (a["length_wl"], a["beam_wl"], a["draft"]) == pytest.approx((Lx, Ly, d), rel=1e-12)
    th = math.radians(rotate)
    c = np.array([0.4, 0.0])
    c = np.array([math.cos(th) * c[0] - math.sin(th) * c[1], math.sin(th) * c[0] + math.cos(th) * c[1]])
    assert a["centre_of_buoyancy"] == pytest.approx([c[0] + 0.1, c[1] + 0.2, lo[2] + 0.5 * d], rel=1e-12, abs=1e-14)
    assert a["total_area"] == pytest.approx(2 * (Lx * Ly + Ly * 0.4 + Lx * 0.4), rel=1e-12)
    zc = el.vertices[el.faces][:, :, 2]  # the waterline is a node plane
    assert not np.any((zc.min(axis=1) < zw - 1e-12) & (zc.max(axis=1) > zw + 1e-12))


def test_box_fully_submerged():
    el = make_body("box", lo=(0, 0, -1.0), hi=(0.5, 0.4, -0.6), element_size=0.1, submerged=True)
    a = el.attrs
    assert a["displaced_volume"] == pytest.approx(0.5 * 0.4 * 0.4, rel=1e-12)
    assert a["wetted_surface"] == pytest.approx(a["total_area"], rel=1e-12)
    assert abs(a["waterplane_area"]) < 1e-12
    assert a["centre_of_buoyancy"] == pytest.approx([0.25, 0.2, -0.8], rel=1e-12)
    assert math.isnan(a["block_coefficient"]) and "submerged" in a["hydrostatics_note"]


def test_hydrostatics_clip_of_a_tilted_box_is_exact():
    # a cube rotated 45 deg about x, centre at the waterline: the submerged half is a prism
    import trimesh

    m = trimesh.creation.box(extents=(2.0, 1.0, 1.0))
    m.apply_transform(trimesh.transformations.rotation_matrix(math.pi / 4, [1, 0, 0]))
    h = hydrostatics(m.vertices, m.faces, 0.0)
    assert h["displaced_volume"] == pytest.approx(1.0, rel=1e-12)
    assert h["waterplane_area"] == pytest.approx(2.0 * math.sqrt(2.0), rel=1e-12)
    assert h["wetted_surface"] == pytest.approx(2 * 2.0 * 1.0 + 2 * 0.5, rel=1e-12)
    # centroid of the triangle cross-section (apex at z = -sqrt(2)/2): one third of the depth
    assert h["centre_of_buoyancy"][2] == pytest.approx(-math.sqrt(2.0) / 6.0, rel=1e-12)
    assert h["draft"] == pytest.approx(math.sqrt(0.5), rel=1e-12)


def test_ruled_wall_area_and_fluid_side():
    Lr = 5.0

    def dS(u, t):
        St = u * np.array([0, 0, 1.0]) + (1 - u) * np.array([0, math.sqrt(0.5), math.sqrt(0.5)])
        Su = ruled_point(t, 1.0, Lr) - ruled_point(t, 0.0, Lr)
        return float(np.linalg.norm(np.cross(St, Su)))

    ref, _ = dblquad(dS, 0.0, 5.0, 0.0, 1.0, epsrel=1e-10)
    el = make_body("ruled", ruled_length=Lr, element_size=0.25)
    a = el.attrs
    assert a["closed"] is False and a["hydrostatics_computed"] is False
    assert "open sheet" in a["hydrostatics_note"]
    assert a["total_area"] == pytest.approx(ref, rel=5e-3)
    assert np.all(el.normal[:, 1] > 0.0)  # every element faces the fluid side +y
    V, F = ruled_mesh(Lr, 5.0, 0.25, (0.0, -1.0, 0.0))
    tri = V[F]
    assert np.all(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])[:, 1] < 0.0)
    assert edge_lengths(el.vertices, el.faces).max() <= 0.25


def test_ruled_vertices_on_the_seed_surface():
    el = make_body("ruled", ruled_length=3.0, element_size=0.5)
    x, y, z = el.vertices.T
    # invert S(t,u): x = 5 + (1-u) L gives u; then z = u t + (1-u) t/sqrt2 gives t
    u = 1.0 - (x - 5.0) / 3.0
    t = z / (u + (1.0 - u) * math.sqrt(0.5))
    assert np.allclose(ruled_point(t, u, 3.0), el.vertices, atol=1e-12)
    assert t.min() > -1e-12 and t.max() < 5.0 + 1e-12


def test_wigley_generator_rejects_bad_sizes():
    with pytest.raises(ValueError):
        wigley_mesh(L=-1.0)
