"""Cell-linked list: a uniform grid of cubic cells and a counting sort.

Cells are numbered ``c = ix + nx*(iy + ny*iz)`` so that the three cells
``ix-1, ix, ix+1`` of one (iy, iz) row are consecutive: after the counting
sort their particles form one contiguous slice, and a 27-cell search is nine
slice scans.  Points on a cell face belong to the upper cell (floor); the
grid has one spare layer of cells on every side, so no bounds test is needed
in the scan (two layers for the half-radius cells of :mod:`.verlet`).
"""
from dataclasses import dataclass

import numpy as np

from .._jit import JIT_SERIAL, JIT_PARALLEL, njit, prange


@dataclass(frozen=True)
class CellGrid:
    """Uniform cell grid. ``origin`` is the lower corner of cell (0, 0, 0)."""

    origin: np.ndarray
    cell_size: float
    shape: tuple  # (nx, ny, nz) including the spare layers

    @staticmethod
    def covering(points: np.ndarray, cell_size: float, extra: np.ndarray = None, spare: int = 1) -> "CellGrid":
        """Grid with cells of ``cell_size`` covering ``points`` (and ``extra``) plus ``spare`` layers per side."""
        lo = points.min(axis=0)
        hi = points.max(axis=0)
        if extra is not None and len(extra):
            lo = np.minimum(lo, extra.min(axis=0))
            hi = np.maximum(hi, extra.max(axis=0))
        lo = lo - spare * cell_size
        hi = hi + spare * cell_size
        shape = tuple(int(n) for n in np.floor((hi - lo) / cell_size).astype(np.int64) + 1 + spare)
        return CellGrid(lo, float(cell_size), shape)

    @property
    def n_cells(self) -> int:
        return self.shape[0] * self.shape[1] * self.shape[2]


@njit(**JIT_PARALLEL)
def _cell_index(x, origin, inv_size, nx, ny, cell):
    for i in prange(x.shape[0]):
        ix = int((x[i, 0] - origin[0]) * inv_size)
        iy = int((x[i, 1] - origin[1]) * inv_size)
        iz = int((x[i, 2] - origin[2]) * inv_size)
        cell[i] = ix + nx * (iy + ny * iz)


@njit(**JIT_SERIAL)
def _counting_sort(cell, n_cells, start, order):
    """Stable counting sort: ``order`` lists particles cell by cell; ``start`` is the CSR offset."""
    start[:] = 0
    for i in range(cell.shape[0]):
        start[cell[i] + 1] += 1
    for c in range(n_cells):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    for i in range(cell.shape[0]):
        c = cell[i]
        order[fill[c]] = i
        fill[c] += 1


def cell_order(x: np.ndarray, grid: CellGrid):
    """Cell index of each point and the permutation that sorts the points by cell."""
    cell = np.empty(x.shape[0], dtype=np.int64)
    _cell_index(x, grid.origin, 1.0 / grid.cell_size, grid.shape[0], grid.shape[1], cell)
    start = np.zeros(grid.n_cells + 1, dtype=np.int64)
    order = np.empty(x.shape[0], dtype=np.int64)
    _counting_sort(cell, grid.n_cells, start, order)
    return cell, start, order


def bin_particles(x: np.ndarray, grid: CellGrid):
    """Sort points by cell; returns ``(start, order, x_sorted)``.

    ``order[k]`` is the original index of the k-th sorted point;
    ``x_sorted = x[order]`` is kept so the scans read contiguous memory.
    """
    _, start, order = cell_order(x, grid)
    return start, order, np.ascontiguousarray(x[order])
