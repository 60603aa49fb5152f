r"""Which particles lie near the free surface: the renormalisation matrix's smallest eigenvalue.

The indicator is the one pass 1 already forms (:mod:`solver.rhs.gradient_pass`; Marrone et al. 2010,
Comput. Phys. Commun. 181:1526, doi:10.1016/j.cpc.2010.04.024, step 1):

.. math::
    \mathbf B_i = \sum_j (\mathbf r_j-\mathbf r_i)\otimes\nabla_iW_{ij}V_j ,\qquad
    \lambda_i = \lambda_{\min}(\mathbf B_i),

with :math:`V_j = m_j/\rho_j` over the fluid and the walls' mirror images (the solver's ghost set, so a
wall does not look like a surface).  :math:`\lambda_i \approx 1` inside the fluid, of either band, and
:math:`\approx 0.5` on a flat surface; a particle with :math:`\lambda_i <` :data:`LAMBDA_SURFACE` (Marrone's
bound between the interior and the particles that need a further test) is counted as a *surface
particle*.  The set is a superset of the surface layer (it may hold the layer below it), so a distance to
it errs towards the surface: a count of particles near it never misses one.

A particle is **within d of the free surface** when it is a surface particle itself or a surface particle
lies closer than ``d`` (images excluded: an image is never closer than the particle it mirrors).  Both
loops walk one neighbour table of the fluid over the fluid and the images (:mod:`solver.neighbours`),
built for the call: the diagnostics see the current state, not the last right-hand side's stage state.
"""
from functools import lru_cache

import numpy as np

from .._jit import JIT_PASS, njit, prange
from ..jit_cache import disk_cached
from ..neighbours import build_table, lattice_row_estimate
from ..neighbours.gather import make_neighbour_sum
from ..rhs.linalg3 import sym3_min_eigenvalue

#: below this smallest eigenvalue of B_i a particle counts as a surface particle (Marrone et al. 2010)
LAMBDA_SURFACE = 0.75


@lru_cache(maxsize=None)
def make_surface_loops(kernel):
    """The two loops for a kernel over the particles ``rows`` (row k of the table is particle
    ``rows[k]``): ``eigenvalues(rows, x, V, table..., inv_h, r2max, lam)`` and
    ``near(rows, x, surface, candidate, table..., r2max, out)``."""
    grad_factor = kernel.grad_factor

    @njit(inline="always")
    def visit_b(acc, j, rx, ry, rz, r2, ctx):
        V, inv_h = ctx
        fv = grad_factor(r2, inv_h) * V[j]
        return (acc[0] - fv * rx * rx, acc[1] - fv * rx * ry, acc[2] - fv * rx * rz, acc[3] - fv * ry * ry,
                acc[4] - fv * ry * rz, acc[5] - fv * rz * rz)

    sum_b = make_neighbour_sum(visit_b)

    @njit(**JIT_PASS)
    def eigenvalues(rows, x, V, nbr, nbr_start, nbr_base, nbr_part, inv_h, r2max, lam):
        for k in prange(rows.shape[0]):
            i = rows[k]
            b, _ = sum_b(k, x[i, 0], x[i, 1], x[i, 2], x, nbr, nbr_start, nbr_base, nbr_part, r2max,
                         (0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (V, inv_h))
            lam[i] = sym3_min_eigenvalue(b[0], b[1], b[2], b[3], b[4], b[5])

    @njit(inline="always")
    def visit_surface(acc, j, rx, ry, rz, r2, ctx):
        surface, n = ctx
        return acc + (1 if j < n and surface[j] else 0)  # rows from n on are wall images

    count_surface = make_neighbour_sum(visit_surface)

    @njit(**JIT_PASS)
    def near(rows, x, surface, candidate, nbr, nbr_start, nbr_base, nbr_part, r2max, out):
        # the sources are unsigned (solver.neighbours.verlet.source_index): compare with an unsigned n
        n = np.uint64(surface.shape[0])
        for k in prange(rows.shape[0]):
            i = rows[k]
            if not candidate[i]:
                out[i] = False
            elif surface[i]:
                out[i] = True
            else:
                c, _ = count_surface(k, x[i, 0], x[i, 1], x[i, 2], x, nbr, nbr_start, nbr_base, nbr_part, r2max,
                                     0, (surface, n))
                out[i] = c > 0

    return eigenvalues, near


def build_surface_loops(kernel_name):
    """The loops of :func:`make_surface_loops` by kernel name (the builder :mod:`solver.jit_cache` calls)."""
    from ..kernels import KERNELS

    return make_surface_loops(KERNELS[kernel_name])


def _loops(kernel):
    from ..kernels import KERNELS

    if KERNELS.get(kernel.name) is not kernel:  # a kernel a test made up: compiled in the process
        return make_surface_loops(kernel)
    return disk_cached("solver.multi_resolution.free_surface:build_surface_loops", (kernel.name,),
                       ("eigenvalues", "near"))


class SurfaceIndicator:
    """λ_i of the particles of a state, and the test "within d of the free surface" on them.

    Parameters
    ----------
    x : (n, 3) positions [m]; V : (n,) volumes m/ρ [m³].
    kernel, h : the scene's kernel and smoothing length [m].
    walls : the scene's :class:`~solver.boundaries.MirrorWalls` (their planes give the images), or None.
    where : boolean mask of the particles whose λ_i is wanted (default all; the others get NaN and
        are no surface particles): every particle the later :meth:`within` tests or looks at.
    sources : ``(x, V)`` of further neighbours that are not tested themselves, or None: an open channel's
        buffer rows, without which the fluid at the inlet and the outlet would look like a free surface.
    """

    def __init__(self, x, V, kernel, h, walls=None, where=None, sources=None):
        from ..boundaries import MirrorWalls

        self.n = n = x.shape[0]
        self.h = float(h)
        radius = kernel.support * self.h
        self._eigenvalues, self._near = _loops(kernel)
        xs, Vs = np.ascontiguousarray(x, dtype=np.float64), np.asarray(V, dtype=np.float64)
        if sources is not None and len(sources[0]):  # rows from n on: neighbours only (as the images)
            xs = np.concatenate((xs, np.asarray(sources[0], dtype=np.float64).reshape(-1, 3)))
            Vs = np.concatenate((Vs, np.asarray(sources[1], dtype=np.float64)))
        if walls is not None and n:
            images = MirrorWalls(walls.planes, (0.0, 0.0, 0.0))
            images.select(xs, radius)
            xi = xs[images.parent].copy()
            for a in range(3):  # mirror code per axis: 0 none, 1 the min plane, 2 the max plane
                lo, hi = images.code[:, a] == 1, images.code[:, a] == 2
                xi[lo, a] = 2.0 * images.lo[a] - xi[lo, a]
                xi[hi, a] = 2.0 * images.hi[a] - xi[hi, a]
            xs, Vs = np.concatenate((xs, xi)), np.concatenate((Vs, Vs[images.parent]))
        self.x = xs
        self.rows = np.arange(n) if where is None else np.nonzero(where)[0]
        spacing = float(np.cbrt(Vs.min())) if n else self.h
        self.table = build_table(self.x[self.rows], self.x, radius, width_hint=lattice_row_estimate(radius, spacing))
        self.eigenvalue = np.full(n, np.nan)
        if self.rows.size:
            self._eigenvalues(self.rows, self.x, Vs, *self.table.arrays(), 1.0 / self.h, radius * radius,
                              self.eigenvalue)
        self.surface = self.eigenvalue < LAMBDA_SURFACE  # NaN (not computed): False

    def within(self, distance: float, candidate=None) -> np.ndarray:
        """Which particles (of ``candidate``, a boolean mask; default all) are surface particles or have
        one closer than ``distance`` [m] (at most the kernel support)."""
        if distance > self.table.radius * (1 + 1e-12):
            raise ValueError(f"distance {distance:g} m beyond the table's radius {self.table.radius:g} m")
        cand = np.ones(self.n, dtype=np.bool_) if candidate is None else np.asarray(candidate, dtype=np.bool_)
        out = np.zeros(self.n, dtype=np.bool_)
        if self.rows.size:
            self._near(self.rows, self.x, self.surface, cand, *self.table.arrays(), distance * distance, out)
        return out


__all__ = ["LAMBDA_SURFACE", "SurfaceIndicator", "make_surface_loops"]
