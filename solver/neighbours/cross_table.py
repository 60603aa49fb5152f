"""Compressed (CSR) neighbour lists between two point sets: particles and surface elements.

The sources near destination ``i`` are ``index[start[i]:start[i+1]]``, as in
the particle-particle table (:mod:`.verlet`), but built differently: between
particles and wall elements the counts are very uneven -- most particles are
far from any body and have none -- so no scratch width fits; and the
destinations may lie outside the source grid.  Two parallel passes over the
destinations (count, then fill after a prefix sum), each writing only its own
row: no atomics.
"""
from dataclasses import dataclass

import numpy as np

from .._jit import JIT_PARALLEL, njit, prange
from .cell_list import CellGrid, bin_particles


@dataclass
class CrossTable:
    """Sources ``index[start[i]:start[i+1]]`` within ``radius`` of destination ``i``."""

    start: np.ndarray  # (n_dest + 1,) int64
    index: np.ndarray  # (n_entries,) int32, source indices in their original numbering
    radius: float

    def count(self) -> np.ndarray:
        return np.diff(self.start)

    def nbytes(self) -> int:
        return self.start.nbytes + self.index.nbytes


@njit(**JIT_PARALLEL)
def _scan(x_dest, xs, order, cstart, origin, inv_size, nx, ny, nz, r2max, row_start, index, fill):
    """Count (``fill=False``) or write (``fill=True``) the sources within reach of each destination."""
    for i in prange(x_dest.shape[0]):
        xi = x_dest[i, 0]
        yi = x_dest[i, 1]
        zi = x_dest[i, 2]
        ix = int((xi - origin[0]) * inv_size)
        iy = int((yi - origin[1]) * inv_size)
        iz = int((zi - origin[2]) * inv_size)
        n = 0
        k_out = row_start[i]
        # destinations may lie outside the source grid: clip the 3 x 3 x 3 block to the grid
        for cz in range(max(iz - 1, 0), min(iz + 2, nz)):
            for cy in range(max(iy - 1, 0), min(iy + 2, ny)):
                x0 = max(ix - 1, 0)
                x1 = min(ix + 2, nx)
                if x0 >= x1:
                    continue
                row = nx * (cy + ny * cz)
                for k in range(cstart[row + x0], cstart[row + x1]):
                    ddx = xi - xs[k, 0]
                    ddy = yi - xs[k, 1]
                    ddz = zi - xs[k, 2]
                    if ddx * ddx + ddy * ddy + ddz * ddz < r2max:
                        if fill:
                            index[k_out + n] = order[k]
                        n += 1
        if not fill:
            row_start[i + 1] = n


def build_cross_table(x_dest: np.ndarray, x_src: np.ndarray, radius: float) -> CrossTable:
    """All source points within ``radius`` of each destination point (CSR, sources ascending by cell)."""
    n_dest = x_dest.shape[0]
    start = np.zeros(n_dest + 1, dtype=np.int64)
    if n_dest == 0 or x_src.shape[0] == 0:
        return CrossTable(start, np.empty(0, dtype=np.int32), float(radius))
    grid = CellGrid.covering(x_src, radius, spare=1)
    cstart, order, xs = bin_particles(x_src, grid)
    nx, ny, nz = grid.shape
    args = (xs, order, cstart, grid.origin, 1.0 / grid.cell_size, nx, ny, nz, radius * radius)
    dummy = np.empty(0, dtype=np.int32)
    _scan(x_dest, *args, start, dummy, False)
    np.cumsum(start, out=start)
    index = np.empty(int(start[-1]), dtype=np.int32)
    _scan(x_dest, *args, start, index, True)
    return CrossTable(start, index, float(radius))
