"""Neighbour search: cell-linked lists and Verlet neighbour tables.

``cell_list`` bins particles into cubic cells (counting sort, particles of a
cell contiguous).  ``verlet`` builds, from the cells, a compressed-row (CSR) table (16-bit offsets) of
the neighbours within ``R + skin`` of each destination particle; the pair
loops then filter ``r < R`` and the table is reused until some particle has
moved by more than ``skin / 2`` (then no pair inside ``R`` can be missing).
``brute_force`` is the O(N^2) reference the tests compare against.
"""
from .cell_list import CellGrid, bin_particles, cell_order
from .verlet import NeighbourTable, build_table, lattice_row_estimate, source_index
from .brute_force import brute_force_pairs

__all__ = ["CellGrid", "bin_particles", "cell_order", "NeighbourTable", "build_table", "lattice_row_estimate", "source_index",
           "brute_force_pairs"]
