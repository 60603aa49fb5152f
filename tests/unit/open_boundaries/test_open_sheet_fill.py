"""The initial fill next to an open sheet (the seed's ruled wall): particles behind it are removed."""
import math

import numpy as np

from shipwave.hull import make_body
from shipwave.open_channel import remove_behind_open_sheets
from solver.boundaries import SurfaceElements
from solver.particles import lattice_block, FluidParticles

L = 20.0


def _wall_y(x, z):
    """y of the ruled wall S(t,u) = u (5, 0, t) + (1-u) (5+L, t/sqrt2 + L/4, t/sqrt2) at (x, z)."""
    u = 1.0 - (x - 5.0) / L
    t = z / (u + (1.0 - u) / math.sqrt(2.0))
    return (1.0 - u) * (t / math.sqrt(2.0) + L / 4.0)


def test_only_the_particles_behind_the_ruled_wall_are_removed():
    hull = make_body("ruled", element_size=0.5, ruled_length=L)
    el = SurfaceElements.from_bodies([{"name": "wall", "centroid": hull.centroid, "area": hull.area,
                                       "normal": hull.normal, "closed": False}])
    dx = 0.25
    x = lattice_block(np.array([0.0, 0.0, 0.0]), np.array([25.0, 12.0, 1.0]), dx)
    n = x.shape[0]
    f = FluidParticles(x, np.zeros((n, 3)), np.full(n, 1000.0), np.ones(n), np.arange(n))
    kept = remove_behind_open_sheets(f, el)
    on_wall = (x[:, 0] >= 5.0) & (x[:, 0] <= 25.0)
    yw = np.where(on_wall, _wall_y(np.clip(x[:, 0], 5.0, 25.0), x[:, 2]), -np.inf)
    # a half-element tolerance: the sheet is made of flat facets of size 0.5
    clear_behind = yw - x[:, 1] > 0.3
    clear_front = x[:, 1] - yw > 0.3
    ids = set(kept.id.tolist())
    assert clear_behind.sum() > 500 and not any(i in ids for i in np.nonzero(clear_behind)[0])
    assert all(i in ids for i in np.nonzero(clear_front)[0])
    assert kept.n < n


def test_closed_bodies_and_no_bodies_are_untouched():
    x = lattice_block(np.zeros(3), np.ones(3), 0.25)
    n = x.shape[0]
    f = FluidParticles(x, np.zeros((n, 3)), np.full(n, 1000.0), np.ones(n), np.arange(n))
    assert remove_behind_open_sheets(f, None) is f
    box = SurfaceElements.box([2.0, 2.0, 2.0], [3.0, 3.0, 3.0], 0.25)
    assert remove_behind_open_sheets(f, box) is f
