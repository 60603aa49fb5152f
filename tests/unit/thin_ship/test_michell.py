"""Michell's wave resistance: Havelock identity, the Wigley table of an independent evaluation of Michell's
integral (anchored on Doctors & Beck 1987; docs/validation.md), the mesh form."""
import numpy as np
import pytest

from shipwave.thin_ship.hulls import triangle_exp_integral
from shipwave.thin_ship.michell import havelock_resistance, michell_resistance


def test_wetted_surfaces(standard, alliance):
    assert standard.wetted_surface() == pytest.approx(0.148791, abs=1e-6)
    assert alliance.wetted_surface() == pytest.approx(0.19082, abs=1e-5)


def test_havelock_identity(standard, alliance):
    """R_w from the far-field amplitude A(theta) (t quadrature) equals Michell's (lambda quadrature)."""
    for hull, fn in ((standard, 0.35), (standard, 0.25), (alliance, 0.328)):
        r = michell_resistance(hull, fn)
        assert havelock_resistance(hull, fn) == pytest.approx(r.Rw_over_rho, rel=1e-6)


def test_doctors_beck_anchor(standard):
    """Doctors & Beck 1987, Table 1: 10^3 Cw = 1.2486 at Fn 0.35 (measured 1.2479, -0.06 %)."""
    assert 1e3 * michell_resistance(standard, 0.35).Cw == pytest.approx(1.2486, rel=0.005)


@pytest.mark.parametrize("fn, cw", [(0.20, 0.888), (0.25, 1.064), (0.289, 1.987), (0.30, 2.142),
                                    (0.316, 1.832), (0.40, 2.734), (0.50, 4.517)])
def test_standard_wigley_table(standard, fn, cw):
    """The independent Michell table to the digits given (one unit of the last digit: 0.316 gives 1.8315)."""
    assert 1e3 * michell_resistance(standard, fn).Cw == pytest.approx(cw, abs=1e-3)


def test_alliance_ratio_wigley(alliance):
    r = michell_resistance(alliance, 0.328)
    assert 1e3 * r.Cw == pytest.approx(4.04, abs=0.005)
    assert r.Rw_over_rho / (alliance.B**2 * alliance.T**2) == pytest.approx(0.302, abs=5e-4)


def test_tail_and_lambda_max(standard):
    """The algebraic tail beyond lambda_max is accounted for: 32 and 256 agree to 1e-6."""
    a, b = michell_resistance(standard, 0.35), michell_resistance(standard, 0.35, lambda_max=256.0)
    assert a.Cw == pytest.approx(b.Cw, rel=1e-6)
    assert 0.0 < a.tail_fraction < 1e-4


def test_triangle_integral_is_exact():
    """Flat-triangle integral of exp(linear) against a 4^7-fold subdivided centroid rule."""
    P = np.array([[[0.0, 0.0, 0.0], [0.3, 0.0, -0.1], [0.1, 0.2, -0.25]]])
    T = P
    for _ in range(7):
        a, b, c = T[:, 0], T[:, 1], T[:, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        T = np.concatenate([np.stack(v, 1) for v in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    A = 0.5 * np.linalg.norm(np.cross(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0]), axis=1)
    C = T.mean(axis=1)
    for cz, cx, tol in ((3.0, 2j, 1e-6), (1e-4, 1e-4j, 1e-12), (1e-3, 2e-3j, 1e-11), (5 + 1j, -3j, 4e-6)):
        exact = triangle_exp_integral(P, np.array([[cz]], complex), np.array([[cx]], complex))[0, 0]
        assert exact == pytest.approx((A * np.exp(cz * C[:, 2] + cx * C[:, 0])).sum(), rel=tol)


def test_mesh_form_matches_closed_form(standard, mesh_hull):
    """Hogner/Michell sum over the hull-stage file (midship origin mapped to the bow): faceting error only.

    Measured at element size L/50: -1.30 % (Fn 0.25), -1.40 % (0.35), -1.60 % (0.40); tolerance 3 %."""
    assert mesh_hull.bow_x_file == pytest.approx(-0.5)
    assert mesh_hull.L == pytest.approx(1.0) and mesh_hull.draft == pytest.approx(0.0625)
    assert mesh_hull.wetted_surface() == pytest.approx(standard.wetted_surface(), rel=0.002)
    for fn in (0.25, 0.35):
        ratio = michell_resistance(mesh_hull, fn).Cw / michell_resistance(standard, fn).Cw
        assert ratio == pytest.approx(1.0, abs=0.03)
        assert ratio < 1.0  # the flat facets lie inside the convex hull surface
    lam = np.array([1.0, 1.5, 3.0])
    np.testing.assert_allclose(mesh_hull.michell_I(lam, 8.0), standard.michell_I(lam, 8.0), rtol=0.03)
