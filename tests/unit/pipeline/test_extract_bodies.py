"""The free surface next to bodies of surface elements (shipwave.extract.bodies): the fluid's mirror images
across the body complete the colour function's support, the footprint is masked, the waterline is found.

Synthetic surfaces with a known level: a cubic lattice around a box standing through the surface (faces on
the lattice's half spacing), and particles on rings around a vertical cylinder (the volume of each ring
cell exact), each with a flat surface and one that varies along the wall (a free-slip wall has no normal
slope).  Acceptance: the level at the wall (0.1 dx off it) within 0.1 dx; without the images it is off by
more than a dx (the test can fail)."""
import numpy as np
import pytest

from shipwave.extract.bodies import body_images, mask_inside, waterline
from shipwave.extract.colour import surface_elevation
from solver.boundaries import SurfaceElements

from test_extract_level_set import DX, H, SUPPORT, sheared_block


def level(points, x, v, elements, images=True):
    if images:
        xi, vi = body_images(x, v, elements, SUPPORT)
        x, v = np.concatenate([x, xi]), np.concatenate([v, vi])
    eta, _ = surface_elevation(points, x, v, H, z_range=(0.0, 0.3), dx=DX)
    return eta


BOX_LO, BOX_HI = np.array([0.1, 0.1, 0.02]), np.array([0.2, 0.2, 0.3])


@pytest.mark.parametrize("surface", [lambda a, b: 0.15 + 0.0 * a, lambda a, b: 0.15 + 0.1 * (b - 0.15)],
                         ids=["flat", "sloping along the face"])
def test_level_at_a_box_face(surface):
    box = SurfaceElements.box(BOX_LO, BOX_HI, 0.5 * H, "box")
    x, v = sheared_block(surface, 30, 30, 14)
    out = box.winding_number(x) < 0.5
    x, v = x[out], v[out]
    ys = np.linspace(0.105, 0.195, 10)  # up to half a spacing from the box's vertical edges
    pts = np.column_stack([np.full(ys.size, BOX_HI[0] + 0.1 * DX), ys])
    exact = surface(pts[:, 0], pts[:, 1])
    err = np.abs(level(pts, x, v, box) - exact).max()
    assert err < 0.012 * DX, err  # measured 6e-3 dx (sloping), 1e-5 dx (flat)
    assert np.abs(level(pts, x, v, box, images=False) - exact).max() > 1.0 * DX  # measured 2.1 dx


def cylinder(xc, yc, radius, z0, z1, size):
    """A closed vertical cylinder of surface elements: side cells on the circle, polar cells on the caps."""
    nth, nz = int(np.ceil(2 * np.pi * radius / size)), int(np.ceil((z1 - z0) / size))
    th = (np.arange(nth) + 0.5) * 2 * np.pi / nth
    t, z = [a.ravel() for a in np.meshgrid(th, z0 + (np.arange(nz) + 0.5) * (z1 - z0) / nz)]
    cen = [np.column_stack([xc + radius * np.cos(t), yc + radius * np.sin(t), z])]
    nrm = [np.column_stack([np.cos(t), np.sin(t), 0 * t])]
    area = [np.full(t.size, radius * 2 * np.pi / nth * (z1 - z0) / nz)]
    nr = int(np.ceil(radius / size))
    for zc, nzc in ((z0, -1.0), (z1, 1.0)):
        for i in range(nr):
            r0, r1 = i * radius / nr, (i + 1) * radius / nr
            nt = max(3, int(np.ceil(np.pi * (r0 + r1) / size)))
            tc = (np.arange(nt) + 0.5) * 2 * np.pi / nt
            cen.append(np.column_stack([xc + 0.5 * (r0 + r1) * np.cos(tc), yc + 0.5 * (r0 + r1) * np.sin(tc),
                                        np.full(nt, zc)]))
            nrm.append(np.tile([0.0, 0.0, nzc], (nt, 1)))
            area.append(np.full(nt, np.pi * (r1 ** 2 - r0 ** 2) / nt))
    return SurfaceElements(np.concatenate(cen), np.concatenate(area), np.concatenate(nrm),
                           np.zeros(sum(a.size for a in area), dtype=int), ["cylinder"], [True])


def ring_fluid(xc, yc, radius, surface, layers, nz, dx=DX):
    """Particles on rings r = radius + (k + 1/2) dx around the cylinder, the top one of each column dx/2
    below the surface, each with the exact volume r dtheta dx^2 of its ring cell."""
    xs, vs = [], []
    for k in range(layers):
        r = radius + (k + 0.5) * dx
        nt = int(round(2 * np.pi * r / dx))
        t = (np.arange(nt) + 0.5) * 2 * np.pi / nt
        px, py = xc + r * np.cos(t), yc + r * np.sin(t)
        for j in range(nz):
            xs.append(np.column_stack([px, py, surface(px, py) - (j + 0.5) * dx]))
            vs.append(np.full(nt, r * 2 * np.pi / nt * dx * dx))
    return np.concatenate(xs), np.concatenate(vs)


XC = YC = 0.3
RADIUS = 0.15


@pytest.mark.parametrize("surface", [
    lambda a, b: 0.15 + 0.0 * a,
    lambda a, b: 0.15 + DX * np.cos(2.0 * np.arctan2(b - YC, a - XC)),  # a wave along the wall, no normal slope
], ids=["flat", "varying along the wall"])
def test_level_next_to_a_curved_hull(surface):
    el = cylinder(XC, YC, RADIUS, 0.0, 0.3, 0.5 * H)
    x, v = ring_fluid(XC, YC, RADIUS, surface, 10, 12)
    th = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
    pts = np.column_stack([XC + (RADIUS + 0.1 * DX) * np.cos(th), YC + (RADIUS + 0.1 * DX) * np.sin(th)])
    exact = surface(pts[:, 0], pts[:, 1])
    err = np.abs(level(pts, x, v, el) - exact).max()
    assert err < 0.1 * DX, err  # tangent-plane images of a wall curved on 3.8 supports: measured 0.055, 0.062 dx
    assert np.abs(level(pts, x, v, el, images=False) - exact).max() > 1.0 * DX  # measured 1.13 dx


def test_the_footprint_is_masked():
    el = cylinder(XC, YC, RADIUS, 0.0, 0.3, 0.5 * H)
    x, v = ring_fluid(XC, YC, RADIUS, lambda a, b: 0.15 + 0.0 * a, 10, 12)
    xi, vi = body_images(x, v, el, SUPPORT)
    pts = np.column_stack([np.full(7, XC), YC + np.array([-0.14, -0.12, 0.0, 0.12, 0.14, 0.16, 0.2])])
    eta, _ = surface_elevation(pts, np.concatenate([x, xi]), np.concatenate([v, vi]), H, z_range=(0.0, 0.3), dx=DX)
    masked = mask_inside(pts, eta, el)
    assert np.isnan(masked[:5]).all()  # inside the cylinder: at its wall the images would give a level
    assert np.isfinite(eta[[0, 4]]).all()  # ... which the mask removes
    assert np.abs(masked[5:] - 0.15).max() < 0.1 * DX


def test_waterline_of_a_wigley_hull():
    from shipwave.hull import make_body

    L, B, T, z_w = 0.3, 0.04, 0.03, 0.12
    hull = make_body("wigley", element_size=0.75 * H, L=L, B=B, T=T, translate=(0.2, 0.0, z_w), waterline=z_w)
    el = SurfaceElements(hull.centroid, hull.area, hull.normal, np.zeros(hull.area.size, dtype=int), ["hull"], [True])
    xs, y = waterline(el, 0, z_w, np.linspace(0.0, 0.4, 41), 0.2)
    assert xs.min() > 0.2 - L / 2 and xs.max() < 0.2 + L / 2 and xs.size >= 29  # the stations on the hull
    exact = 0.5 * B * (1.0 - (2.0 * (xs - 0.2) / L) ** 2)
    assert np.abs(y - exact).max() < 1.5e-4  # measured 5.9e-5 m with 0.01 m triangles
