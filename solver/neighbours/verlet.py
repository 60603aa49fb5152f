"""Verlet neighbour table in compressed-row (CSR) form, built from a cell grid.

Destination particle ``i`` has the sources ``index[start[i]:start[i+1]]`` (int32,
original numbering) with ``|x_i - x_j| < R + skin`` (self included: its pair
terms vanish because ``r_ij = 0``).  Rows are exact, so the table holds the
mean neighbour count per particle, not the largest: 4 bytes x 295 entries on
the benchmark dam break instead of 4 x 331 for the fixed-width table it
replaced (the width had to fit the fullest row plus a margin).

Build without a count pass: blocks of :data:`BLOCK` destinations are filled in
parallel into a fixed-width scratch block (one cache-sized buffer, reused),
then copied packed behind the previous blocks.  The output grows if the
estimate of the total (the previous build's count, or the first block's mean
per row) falls short, and a row that overflows the scratch width refills its
block wider -- so no neighbour is ever dropped.

Cells are half the search radius: the scan covers the 5 x 5 x 5 block of cells
around the particle (25 contiguous x-rows), i.e. 15.6 (R+s)^3 of volume instead
of the 27 (R+s)^3 of radius-sized cells -- 1.7x fewer candidates to reject.
"""
from dataclasses import dataclass

import numpy as np

from .._jit import JIT_PARALLEL, njit, prange
from .cell_list import CellGrid, bin_particles

#: destinations per scratch block: 2048 rows x ~330 int32 = 2.7 MB, about one core's L2
BLOCK = 2048
#: spare fraction of the packed index when its size is estimated (grown by this much when short)
SPARE = 0.02


@dataclass
class NeighbourTable:
    """Neighbours ``index[start[i]:start[i + 1]]`` of destination ``i`` (sources in original numbering)."""

    index: np.ndarray  # (capacity,) int32; entries beyond start[-1] are unused spare
    start: np.ndarray  # (n_dest + 1,) int64 row offsets
    radius: float  # R + skin used for the build

    @staticmethod
    def empty(radius: float) -> "NeighbourTable":
        """A table of no destinations."""
        return NeighbourTable(np.empty(0, dtype=np.int32), np.zeros(1, dtype=np.int64), radius)

    @property
    def count(self) -> np.ndarray:
        """Entries per row (a new array)."""
        return np.diff(self.start)

    @property
    def n_entries(self) -> int:
        return int(self.start[-1])

    def row(self, i: int) -> np.ndarray:
        return self.index[self.start[i]:self.start[i + 1]]

    def nbytes(self) -> int:
        return self.index.nbytes + self.start.nbytes


@njit(**JIT_PARALLEL)
def _fill_block(x_dest, i0, xs, order, start, origin, inv_size, nx, ny, r2max, scratch, count):
    """Rows ``i0 .. i0 + len(count)`` into ``scratch``; returns the largest row if one overflowed, else 0."""
    width = scratch.shape[1]
    overflow = 0
    for b in prange(count.shape[0]):
        i = i0 + b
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
                            scratch[b, n] = order[k]
                        n += 1
        count[b] = n
        if n > width:
            overflow = max(overflow, n)
    return overflow


@njit(**JIT_PARALLEL)
def _pack_block(scratch, count, offset, index):
    """Row ``b`` of ``scratch`` to ``index[offset[b]:offset[b] + count[b]]``."""
    for b in prange(count.shape[0]):
        o = offset[b]
        for k in range(count[b]):
            index[o + k] = scratch[b, k]


def lattice_row_estimate(radius: float, dx: float) -> int:
    """Sources within ``radius`` of a particle inside a lattice of spacing ``dx``, plus 5 % and 8: the
    scratch width of a first build (4/3 pi (radius/dx)^3)."""
    return int(4.18879 * (radius / dx) ** 3 * 1.05) + 8


def build_table(x_dest: np.ndarray, x_src: np.ndarray, radius: float, previous: NeighbourTable = None,
                width_hint: int = 0) -> NeighbourTable:
    """Neighbours in ``x_src`` within ``radius`` of each point of ``x_dest``.

    ``previous`` (the last table of the same particles) sizes the packed index and the scratch
    width; without it the first block's mean row sizes the index and ``width_hint`` (the expected
    largest row, e.g. a lattice estimate) the scratch.  Either grows when short.
    """
    n = x_dest.shape[0]
    if n == 0:
        return NeighbourTable.empty(radius)
    start = np.zeros(n + 1, dtype=np.int64)
    grid = CellGrid.covering(x_src, 0.5 * radius, extra=x_dest, spare=2)
    cell_start, order, xs = bin_particles(x_src, grid)
    args = (xs, order, cell_start, grid.origin, 1.0 / grid.cell_size, grid.shape[0], grid.shape[1], radius * radius)
    if previous is not None and previous.start.shape[0] > 1:
        width = int(previous.count.max() * 1.05) + 8
        capacity = int(previous.n_entries * (1.0 + SPARE) * n / (previous.start.shape[0] - 1)) + 64
    else:
        width, capacity = max(int(width_hint), 8), 0
    scratch = np.empty((min(BLOCK, n), width), dtype=np.int32)
    index = np.empty(capacity, dtype=np.int32)
    total = 0
    for i0 in range(0, n, BLOCK):
        count = np.empty(min(BLOCK, n - i0), dtype=np.int32)
        while True:
            overflow = _fill_block(x_dest, i0, *args, scratch, count)
            if overflow == 0:
                break
            width = int(overflow * 1.25) + 8  # a fuller row than any so far: this block again, wider
            scratch = np.empty((min(BLOCK, n), width), dtype=np.int32)
        ends = total + np.cumsum(count, dtype=np.int64)
        if ends[-1] > index.shape[0]:  # estimate short (or first block): grow to the projected total
            rows_done = i0 + count.shape[0]
            projected = int(ends[-1] * (1.0 + SPARE) * n / rows_done) + 64
            grown = np.empty(max(projected, int(ends[-1])), dtype=np.int32)
            grown[:total] = index[:total]
            index = grown
        start[i0 + 1:i0 + 1 + count.shape[0]] = ends
        _pack_block(scratch, count, ends - count, index)
        total = int(ends[-1])
    return NeighbourTable(index, start, radius)
