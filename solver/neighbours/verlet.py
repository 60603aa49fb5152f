"""Fixed-width Verlet neighbour table built from a cell grid in one fill pass.

Each destination particle ``i`` gets a row of ``width`` int32 slots holding the
indices ``j`` of all source points with ``|x_i - x_j| < R + skin`` (self
included: its pair terms vanish because ``r_ij = 0``).  One parallel pass
fills the rows directly; the rare row that overflows is reported and the table
is rebuilt wider, so no count pass is needed.

Cells are half the search radius: the scan covers the 5 x 5 x 5 block of cells
around the particle (25 contiguous x-rows), i.e. 15.6 (R+s)^3 of volume instead
of the 27 (R+s)^3 of radius-sized cells -- 1.7x fewer candidates to reject.
"""
from dataclasses import dataclass

import numpy as np

from .._jit import JIT_PARALLEL, njit, prange
from .cell_list import CellGrid, bin_particles


@dataclass
class NeighbourTable:
    """Neighbours ``index[i, :count[i]]`` of destination ``i`` (sources in original numbering)."""

    index: np.ndarray  # (n_dest, width) int32
    count: np.ndarray  # (n_dest,) int32
    radius: float  # R + skin used for the build

    @property
    def n_entries(self) -> int:
        return int(self.count.sum())

    def nbytes(self) -> int:
        return self.index.nbytes + self.count.nbytes


@njit(**JIT_PARALLEL)
def _fill(x_dest, xs, order, start, origin, inv_size, nx, ny, r2max, index, count):
    width = index.shape[1]
    overflow = 0
    for i in prange(x_dest.shape[0]):
        xi = x_dest[i, 0]
        yi = x_dest[i, 1]
        zi = x_dest[i, 2]
        ix = int((xi - origin[0]) * inv_size)
        iy = int((yi - origin[1]) * inv_size)
        iz = int((zi - origin[2]) * inv_size)
        n = 0
        for dz in range(-2, 3):
            for dy in range(-2, 3):
                row = nx * ((iy + dy) + ny * (iz + dz))
                k0 = start[row + ix - 2]
                k1 = start[row + ix + 3]
                for k in range(k0, k1):
                    ddx = xi - xs[k, 0]
                    ddy = yi - xs[k, 1]
                    ddz = zi - xs[k, 2]
                    if ddx * ddx + ddy * ddy + ddz * ddz < r2max:
                        if n < width:
                            index[i, n] = order[k]
                        n += 1
        count[i] = n
        if n > width:
            overflow = max(overflow, n)
    return overflow


def build_table(x_dest: np.ndarray, x_src: np.ndarray, radius: float, width_hint: int = 0) -> NeighbourTable:
    """Neighbours in ``x_src`` within ``radius`` of each point of ``x_dest``.

    ``width_hint`` is the expected maximum count (e.g. from the lattice
    estimate); the table grows automatically if a row needs more.
    """
    grid = CellGrid.covering(x_src, 0.5 * radius, extra=x_dest, spare=2)
    start, order, xs = bin_particles(x_src, grid)
    width = max(int(width_hint), 8)
    while True:
        index = np.empty((x_dest.shape[0], width), dtype=np.int32)
        count = np.empty(x_dest.shape[0], dtype=np.int32)
        overflow = _fill(
            x_dest, xs, order, start, grid.origin, 1.0 / grid.cell_size,
            grid.shape[0], grid.shape[1], radius * radius, index, count,
        )
        if overflow == 0:
            return NeighbourTable(index, count, radius)
        width = int(overflow * 1.25) + 8
