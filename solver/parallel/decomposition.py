r"""Slab decomposition along x on the neighbour-search cell grid (seed §II.B, Figures 1-2).

The x axis is divided into cells of the neighbour search: :math:`(R + s)/2`
(kernel support plus Verlet skin, halved: the table build's cells; the driver's
``SUBCELLS``).  Rank ``r`` owns the whole cell
slab ``cuts[r] <= c < cuts[r+1]`` over the full y and z extent, so a particle's
owner follows from its x coordinate alone:

.. math::
    c(x) = \mathrm{clip}\big(\lfloor (x - x_0)/\Delta c \rfloor,\ 0,\ n_c-1\big),\qquad
    \mathrm{owner}(x) = \max\{r : \mathrm{cuts}_r \le c(x)\}

(particles beyond either end of the grid belong to the first / last rank).
The cuts balance the particle count (the work of a rank is nearly
proportional to it: every fluid particle has ~250 neighbours) and keep every
slab at least ``min_cells`` wide, so that a halo of width ``<= (min_cells-1)``
cells only ever reaches into the two adjacent slabs.

Pure numpy: no MPI here, so the decomposition is unit-tested serially.
"""
from dataclasses import dataclass

import numpy as np


class DecompositionError(ValueError):
    """The slab scheme cannot split this domain over this many ranks."""


@dataclass
class SlabDecomposition:
    """Cell slabs along x: rank ``r`` owns cells ``cuts[r] .. cuts[r+1]-1``.

    ``origin`` [m] is the lower face of cell 0, ``cell`` [m] the cell size,
    ``n_cells`` the number of cells along x, ``cuts`` an int64 array of
    ``n_ranks + 1`` nondecreasing cell indices (``cuts[0] = 0``,
    ``cuts[-1] = n_cells``), ``min_cells`` the narrowest slab allowed.
    """

    origin: float
    cell: float
    n_cells: int
    cuts: np.ndarray
    min_cells: int

    @property
    def n_ranks(self) -> int:
        return len(self.cuts) - 1

    @staticmethod
    def covering(x_lo: float, x_hi: float, cell: float, n_ranks: int, min_cells: int) -> "SlabDecomposition":
        """Grid of cells of size ``cell`` from ``x_lo`` to ``x_hi`` with provisional equal slabs."""
        n_cells = max(1, int(np.ceil((x_hi - x_lo) / cell - 1e-12)))
        if n_cells < n_ranks * min_cells:
            raise DecompositionError(
                f"the domain is {x_hi - x_lo:.4g} m = {n_cells} decomposition cells of {cell:.4g} m long in x, but "
                f"{n_ranks} ranks need at least {n_ranks * min_cells} cells (each slab >= {min_cells} cells so "
                f"that halos reach only the two adjacent ranks). Fix: run on at most "
                f"{max(1, n_cells // min_cells)} ranks (mpiexec -n), or use a finer dx / a longer domain.")
        cuts = np.linspace(0, n_cells, n_ranks + 1).round().astype(np.int64)
        return SlabDecomposition(float(x_lo), float(cell), n_cells, cuts, int(min_cells))

    def cell_of(self, x: np.ndarray) -> np.ndarray:
        """Cell index along x of each coordinate (clipped to the grid)."""
        c = np.floor((np.asarray(x) - self.origin) / self.cell).astype(np.int64)
        return np.clip(c, 0, self.n_cells - 1)

    def owner_of(self, x: np.ndarray) -> np.ndarray:
        """Rank owning each x coordinate."""
        return np.searchsorted(self.cuts, self.cell_of(x), side="right") - 1

    def bounds(self, rank: int) -> tuple:
        """``(x_lo, x_hi)`` of a rank's slab [m] (open-ended at the first and last rank)."""
        lo = -np.inf if rank == 0 else self.origin + self.cuts[rank] * self.cell
        hi = np.inf if rank == self.n_ranks - 1 else self.origin + self.cuts[rank + 1] * self.cell
        return lo, hi

    def histogram(self, x: np.ndarray) -> np.ndarray:
        """Number of particles per x cell."""
        return np.bincount(self.cell_of(x), minlength=self.n_cells).astype(np.int64)

    def rebalanced(self, counts: np.ndarray) -> "SlabDecomposition":
        """A copy with the cuts recomputed from the per-cell particle counts."""
        return SlabDecomposition(self.origin, self.cell, self.n_cells,
                                 balanced_cuts(counts, self.n_ranks, self.min_cells), self.min_cells)


def balanced_cuts(counts: np.ndarray, n_ranks: int, min_cells: int) -> np.ndarray:
    r"""Cuts that balance the per-cell ``counts`` (particles, or any per-cell load) over ``n_ranks`` slabs
    of at least ``min_cells`` cells.

    Cut ``r`` is the cell boundary whose prefix sum is closest to :math:`rN/P`,
    moved as little as needed to keep every slab ``>= min_cells`` wide (greedy
    from the left, then the right end is honoured by the upper bound
    :math:`n_c - (P-r)\,m`).  With single-cell granularity the largest slab
    exceeds :math:`N/P` by at most about one cell's particles.
    """
    counts = np.asarray(counts, dtype=np.float64)  # particles, or measured work, per cell
    n_cells = counts.shape[0]
    if n_cells < n_ranks * min_cells:
        raise DecompositionError(f"{n_cells} cells cannot hold {n_ranks} slabs of {min_cells} cells")
    prefix = np.concatenate(([0], np.cumsum(counts)))
    total = prefix[-1]
    cuts = np.zeros(n_ranks + 1, dtype=np.int64)
    cuts[-1] = n_cells
    for r in range(1, n_ranks):
        target = total * r / n_ranks
        c = int(np.searchsorted(prefix, target))  # first boundary with prefix >= target
        if c > 0 and target - prefix[c - 1] < prefix[min(c, n_cells)] - target:
            c -= 1
        lo = cuts[r - 1] + min_cells
        hi = n_cells - (n_ranks - r) * min_cells
        cuts[r] = min(max(c, lo), hi)
    return cuts


def imbalance(loads) -> float:
    """Load imbalance :math:`\\max_r L_r / \\bar L - 1` (0 = perfect; 0 for an empty load)."""
    loads = np.asarray(loads, dtype=np.float64)
    mean = loads.mean() if loads.size else 0.0
    return float(loads.max() / mean - 1.0) if mean > 0 else 0.0
