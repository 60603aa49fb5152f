"""The centre plane y = 0 of a half domain as a symmetry plane for a hull that it cuts: the hull's elements
behind the plane are dropped and the images of its y > 0 half complete it, so every particle of the half
domain sees the full hull's wall Shepard factor gamma (the force half: test_body_reaction.py, a box cut by
the plane gets exactly half the full box's force)."""
import numpy as np

from shipwave.hull import make_body
from solver.boundaries import MirrorWalls, SurfaceElements, WallPlane
from solver.boundaries.boundary_integrals import shepard_factor
from solver.kernels import get_kernel


def test_half_hull_and_its_images_give_the_full_hulls_gamma():
    dx = 0.02
    h = 1.33 * dx
    kernel = get_kernel("gaussian")
    reach = kernel.support * h
    hull = make_body("wigley", element_size=0.75 * h, L=1.0, B=0.186, T=0.063, translate=(0.5, 0.0, 0.0),
                     waterline=0.0)

    def elements():
        return SurfaceElements(hull.centroid, hull.area, hull.normal, np.zeros(hull.area.size, dtype=int),
                               ["hull"], [True])

    full = elements()
    half = elements().with_mirror_images(MirrorWalls([WallPlane.of("y", "min", 0.0)], (0.0, 0.0, -1.0)), reach)
    assert (half.body < 0).any() and (half.centroid[half.body >= 0, 1] >= 0.0).all()  # images, no y < 0 element
    grid = np.mgrid[-0.1:1.1:dx, 0.005:0.25:dx, -0.12:0.0:dx].reshape(3, -1).T
    points = grid[full.distance_below(grid, reach) & (full.winding_number(grid) < 0.5)]
    g_full, _ = shepard_factor(full, kernel, h, points)
    g_half, _ = shepard_factor(half, kernel, h, points)
    assert points.shape[0] > 1000 and (1.0 - g_full).max() > 0.5  # points deep in the wall's support
    # the mesh is symmetric to 4.5e-4 m in its centroids: measured 1.5e-6
    assert np.abs(g_half - g_full).max() < 3e-6
    # without the images the half hull would miss the far side's part of gamma near the centre plane
    g_cut, _ = shepard_factor(SurfaceElements(half.centroid[half.body >= 0], half.area[half.body >= 0],
                                              half.normal[half.body >= 0], np.zeros(int((half.body >= 0).sum()),
                                                                                    dtype=int),
                                              ["hull"], [True]), kernel, h, points)
    assert np.abs(g_cut - g_full).max() > 0.05
