"""Boundary-integral walls: the Shepard factor gamma and its gradient from surface elements.

References: the planar-wall formula gamma(d) = 1 - 2 pi int_d^R r (r - d) W dr and
gamma'(d) = 2 pi int_d^R r W dr (this project's derivation; values for the truncated Gaussian,
h = 1, from an independent quadrature), and the element-size tolerances of an independent
computation of the flat-plate set-up (docs/validation.md).
"""
import numpy as np
import pytest
from scipy.integrate import quad

from solver.boundaries.boundary_integrals import shepard_factor, shepard_moment_table
from solver.kernels import get_kernel
from sph_testing import box_elements, plate_elements

GAUSS = get_kernel("gaussian")
# (d/h, gamma, h gamma') for the truncated Gaussian, independent quadrature of the planar-wall formula
TABLE = [(0.0, 0.5000, 0.5652), (0.25, 0.6384, 0.5309), (0.5, 0.7607, 0.4400), (1.0, 0.9219, 0.2075),
         (1.5, 0.9835, 0.0591), (2.0, 0.9979, 0.0100)]


def planar_gamma(kernel, d, h=1.0):
    R = kernel.support * h
    w = lambda r: kernel.value_exact(r * r, 1.0 / h)
    g = 1.0 - 2 * np.pi * quad(lambda r: r * (r - d) * w(r), d, R, epsabs=1e-13)[0]
    dg = 2 * np.pi * quad(lambda r: r * w(r), d, R, epsabs=1e-13)[0]
    return g, dg


def test_planar_reference_matches_the_method_notes_table():
    for d, g, dg in TABLE:
        gq, dgq = planar_gamma(GAUSS, d)
        assert gq == pytest.approx(g, abs=6e-5) and dgq == pytest.approx(dg, abs=6e-5)


def test_moment_table_normalised():
    g, dq = shepard_moment_table(GAUSS)
    q_end = dq * (len(g) - 2)
    assert 4 * np.pi * g[-2] * q_end**3 == pytest.approx(1.0, abs=1e-9)  # 4 pi M(R) = 1


@pytest.mark.parametrize("a_over_R, tol_gamma, tol_grad", [(1 / 12, 1.7e-4 * 1.5, 1.5e-6 * 3),
                                                          (1 / 6, 6.4e-4 * 1.5, 1.0e-5 * 3)])
@pytest.mark.parametrize("kernel", ["gaussian", "wendland_c2"])
def test_flat_plate_against_planar_formula(kernel, a_over_R, tol_gamma, tol_grad):
    """Random lateral offsets and heights above a plate much wider than the support.

    Element sizes a = R/12 and R/6 are 0.25 h and 0.5 h for the 3h Gaussian, whose tolerances are the
    figures of an independent computation of the same set-up (x1.5 for gamma, x3 for the gradient;
    relative to max gamma'; docs/validation.md)."""
    k = get_kernel(kernel)
    h = 1.0
    R = k.support * h
    a = a_over_R * R
    plate = plate_elements(8.0, a)
    rng = np.random.default_rng(1)
    d = np.concatenate(([0.01, 0.25, 0.5, 1.0, 1.5, 2.0], rng.uniform(0.01, 1.07 * R, 30)))
    pts = np.column_stack((rng.uniform(-a, a, d.size), rng.uniform(-a, a, d.size), d))
    gamma, grad = shepard_factor(plate, k, h, pts)
    ref = np.array([planar_gamma(k, di, h) for di in d])
    assert np.abs(gamma - ref[:, 0]).max() < tol_gamma
    assert np.abs(grad[:, 2] - ref[:, 1]).max() < tol_grad * ref[:, 1].max()


def test_gamma_converges_with_element_size():
    h = 1.0
    pts = np.array([[0.1, 0.07, 0.2], [0.3, -0.2, 0.6], [0.0, 0.0, 1.1]])
    ref = np.array([planar_gamma(GAUSS, z)[0] for z in pts[:, 2]])
    errs = [np.abs(shepard_factor(plate_elements(8.0, a), GAUSS, h, pts)[0] - ref).max() for a in (1.0, 0.5, 0.25)]
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 3e-4


def test_closed_box_inside_outside_and_faces():
    h = 0.1
    box = box_elements([0, 0, 0], [1, 1, 1], 0.025)
    far_out = np.array([[-0.5, 0.5, 0.5], [0.5, 0.5, 1.4]])
    assert shepard_factor(box, GAUSS, h, far_out)[0] == pytest.approx([1.0, 1.0], abs=1e-12)
    # inside, at depth d below the middle of a face, the fluid fills 1 - gamma_plane(d) of the support.
    # The local formula assumes the far elements' solid angles sum to minus the near ones' (true outside a
    # closed body); inside they sum to -4 pi minus that, so it returns gamma + w with the winding number w = 1
    g_in = shepard_factor(box, GAUSS, h, np.array([[0.5, 0.5, 0.95], [0.5, 0.02, 0.5]]))[0] - 1.0
    assert g_in == pytest.approx([1 - planar_gamma(GAUSS, 0.5)[0], 1 - planar_gamma(GAUSS, 0.2)[0]], abs=2e-3)
    # near the middle of a face (outside) the planar value holds; near an edge the solid is a quarter space
    g_face = shepard_factor(box, GAUSS, h, np.array([[0.5, 0.5, 1.05]]))[0][0]
    assert g_face == pytest.approx(planar_gamma(GAUSS, 0.5)[0], abs=2e-3)
    g_edge = shepard_factor(box, GAUSS, h, np.array([[0.5, 1.0 + 1e-6, 1.0 + 1e-6]]))[0][0]
    assert g_edge == pytest.approx(0.75, abs=3e-3)  # 3/4 of the support outside a convex right edge
    g_corner = shepard_factor(box, GAUSS, h, np.array([[1.0 + 1e-6, 1.0 + 1e-6, 1.0 + 1e-6]]))[0][0]
    assert g_corner == pytest.approx(7.0 / 8.0, abs=3e-3)


def test_gamma_and_gradient_invariant_under_rotation():
    from scipy.spatial.transform import Rotation

    h = 0.1
    box = box_elements([0, 0, 0], [0.6, 0.4, 0.3], 0.025)
    rng = np.random.default_rng(3)
    pts = np.column_stack((rng.uniform(-0.2, 0.8, 40), rng.uniform(-0.2, 0.6, 40), rng.uniform(-0.2, 0.5, 40)))
    gamma, grad = shepard_factor(box, GAUSS, h, pts)
    rot = Rotation.from_euler("zyx", [31.0, -17.0, 48.0], degrees=True).as_matrix()
    from solver.boundaries import SurfaceElements

    rbox = SurfaceElements(box.centroid @ rot.T, box.area, box.normal @ rot.T, box.body, ["box"], [True])
    g2, gr2 = shepard_factor(rbox, GAUSS, h, pts @ rot.T)
    # the square-patch solid angle depends on the tangent frame, so rotation changes gamma at the level
    # of the element-size error only
    assert np.abs(g2 - gamma).max() < 1e-3
    assert np.abs(gr2 - grad @ rot.T).max() < 1e-9 * np.abs(grad).max() + 1e-9


def test_winding_number_and_mirror_images():
    from solver.boundaries import MirrorWalls, WallPlane

    box = box_elements([0.2, 0.2, 0.0], [0.4, 0.4, 0.2], 0.02)
    pts = np.array([[0.3, 0.3, 0.1], [0.3, 0.3, 0.199], [0.1, 0.3, 0.1], [0.3, 0.3, 0.3]])
    w = box.winding_number(pts)
    assert w == pytest.approx([1, 1, 0, 0], abs=1e-2)  # used with the threshold 0.5
    walls = MirrorWalls([WallPlane.of("z", "min", 0.0)], (0, 0, -9.81))
    img = box.with_mirror_images(walls, 0.3)
    # the bottom face lies on the floor, faces it, and is dropped; every other element within reach is imaged
    n_bottom = np.sum(np.isclose(box.centroid[:, 2], 0.0) & (box.normal[:, 2] < -0.99))
    assert (img.body >= 0).sum() == box.n - n_bottom
    assert (img.body < 0).sum() == box.n - n_bottom
    # a particle on the floor next to the box sees a box of double height: gamma as for a plane wall face
    h = 0.02
    p = np.array([[0.4 + 0.5 * h, 0.3, 0.0 + 0.01]])
    g = shepard_factor(img, GAUSS, h, p)[0][0]
    assert g == pytest.approx(planar_gamma(GAUSS, 0.5)[0], abs=2e-3)


def test_inside_and_near_tests_visit_only_the_bounding_box_and_agree_with_brute_force():
    # two closed boxes; points everywhere, many within a few dx of the faces and of the bounding boxes'
    # sides: the box-filtered tests must classify every point as the plain loops over all points and
    # all elements do
    from solver.boundaries import SurfaceElements
    from solver.boundaries.surface_elements import _near, _winding

    a, b = box_elements([0.2, 0.2, 0.0], [0.4, 0.4, 0.2], 0.02), box_elements([0.6, 0.1, 0.1], [0.7, 0.3, 0.3], 0.02)
    parts = [{"name": "a", "centroid": a.centroid, "area": a.area, "normal": a.normal},
             {"name": "b", "centroid": b.centroid, "area": b.area, "normal": b.normal}]
    el = SurfaceElements.from_bodies(parts)
    rng = np.random.default_rng(4)
    pts = np.concatenate([rng.uniform([-0.1, -0.1, -0.1], [0.9, 0.5, 0.4], (4000, 3)),
                          a.centroid[rng.integers(0, a.n, 1000)] + rng.normal(0, 0.01, (1000, 3)),
                          b.centroid[rng.integers(0, b.n, 1000)] + rng.normal(0, 0.01, (1000, 3))])
    w_all = np.zeros(pts.shape[0])
    _winding(pts, el.centroid, el.normal, el.t1, el.t2, el.half, el.area, w_all)
    w = el.winding_number(pts)
    assert ((w > 0.5) == (w_all > 0.5)).all()
    assert 500 < (w > 0.5).sum() < 3000  # points inside both boxes are there
    # what is left out, a body's discrete sum at points outside its box, is small next to the threshold
    assert np.abs(w - w_all).max() < 0.01
    for d_max in (0.005, 0.03):
        near_all = np.zeros(pts.shape[0], dtype=np.bool_)
        _near(pts, el.centroid, el.normal, el.t1, el.t2, el.half, d_max, near_all)
        near = el.distance_below(pts, d_max)
        assert (near == near_all).all() and near.any() and not near.all()


def test_a_body_cut_by_a_symmetry_plane_equals_the_whole_body():
    # half domain y >= 0.3 with a mirror plane through the box's centre: the elements behind the plane
    # are dropped and the images of the fluid-side half complete the box; gamma and grad gamma of
    # points on the fluid side equal those of the whole box without the plane
    from solver.boundaries import MirrorWalls, WallPlane

    h = 0.02
    box = box_elements([0.2, 0.2, 0.1], [0.4, 0.4, 0.3], 0.01)
    walls = MirrorWalls([WallPlane.of("y", "min", 0.3)], (0, 0, -9.81))
    half = box.with_mirror_images(walls, 3 * h)
    assert (half.body >= 0).sum() < box.n and (half.centroid[half.body >= 0, 1] >= 0.3 - 1e-12).all()
    rng = np.random.default_rng(7)
    pts = np.c_[rng.uniform(0.15, 0.45, 200), rng.uniform(0.3, 0.36, 200), rng.uniform(0.05, 0.35, 200)]
    pts = pts[box.winding_number(pts) < 0.5]
    g_whole, gr_whole = shepard_factor(box, GAUSS, h, pts)
    g_half, gr_half = shepard_factor(half, GAUSS, h, pts)
    assert np.abs(g_half - g_whole).max() < 1e-3  # the square-patch frames of the images differ slightly
    assert np.abs(gr_half - gr_whole).max() < 1e-6 * np.abs(gr_whole).max() + 1e-9


def test_the_safeguard_mirrors_particles_back_through_real_elements_only():
    # a particle 0.3 of d_min "behind" an element inside its footprint is mirrored in front of it; behind a
    # mirror IMAGE (the other half of a hull cut by a symmetry plane) it must stay where it is: the image's
    # square footprint at a thin stem overhangs the fluid side, and mirroring would push it through the plane
    from solver.boundaries import SurfaceElements
    from solver.boundaries.boundary_integrals import BoundaryIntegralWalls
    from solver.boundaries.surface_elements import IMAGE

    h, d_min = 0.02, 0.0045
    c = np.array([[0.0, -0.001, 0.0], [0.5, -0.001, 0.0]])
    n = np.array([[0.0, -1.0, 0.0], [0.0, -1.0, 0.0]])
    el = SurfaceElements(c, np.full(2, 0.01**2), n, np.array([0, IMAGE]), ["hull"], [True], source=np.array([-1, 0]))
    walls = BoundaryIntegralWalls(el, GAUSS, h, (0, 0, -9.81), 1000.0)
    x = np.array([[0.0, 0.002, 0.0], [0.5, 0.002, 0.0]])
    v = np.array([[0.0, 0.1, 0.0], [0.0, 0.1, 0.0]])
    walls.rebuild(x, x)
    hits = walls.enforce_no_penetration(x, v, d_min)
    assert hits == 1
    assert x[0, 1] == pytest.approx(-0.001 - 0.003)  # behind the real element: mirrored to its front (y < c_y)
    assert x[1, 1] == 0.002 and v[1, 1] == 0.1        # behind the image: untouched
