"""Assemble pass 1 / pass 2 for a scene and evaluate them on a stage state."""
import time
from functools import lru_cache

import numpy as np

from ..neighbours import build_table, lattice_row_estimate
from ..boundaries.boundary_integrals import make_element_sums, make_element_term
from .body_reaction import make_body_reaction
from .force_pass import fuse_bodies, fuse_pairs, make_force_pass
from .force_pass_walls import make_force_pass_walls
from .gradient_pass import make_gradient_pass


@lru_cache(maxsize=None)
def _compiled(kernel, pair_key, body_key, walls_form=None):
    """Compile (once per process) the passes for a kernel and a tuple of (term class, offset).

    ``walls_form`` is None (no boundary-integral walls: the plain pass 2) or the
    pressure form of the wall-aware pass ("symmetric" or "difference"); then the bodies' reaction loop
    (:mod:`solver.rhs.body_reaction`) comes third."""
    bodies = fuse_bodies([cls.make_body(off) for cls, off in body_key])
    grad_pass = make_gradient_pass(kernel.grad_factor)
    if walls_form is None:
        pairs = [cls.make_pair(off) for cls, off in pair_key]
        return grad_pass, make_force_pass(kernel.grad_factor, fuse_pairs(pairs), bodies)
    renorm = fuse_pairs([cls.make_pair(off) for cls, off in pair_key if cls.shepard_renormalised])
    plain = fuse_pairs([cls.make_pair(off) for cls, off in pair_key if not cls.shepard_renormalised])
    sums = make_element_sums(kernel)
    difference = walls_form == "difference"
    return (grad_pass, make_force_pass_walls(kernel.grad_factor, renorm, plain, bodies, sums, difference),
            make_body_reaction(kernel.grad_factor, renorm, make_element_term(kernel), difference))


class RightHandSide:
    """Right-hand side ``(drho/dt, du/dt)`` of the fluid particles.

    Parameters
    ----------
    kernel : solver.kernels.Kernel
    h : float
        Smoothing length [m].
    pair_terms, body_terms : list
        Term objects (see :mod:`solver.terms`); only these contribute code.
    eos : solver.terms.LinearEOS
    constants : solver.terms._base.Constants
    walls : solver.boundaries.MirrorWalls or None
    skin : float
        Verlet skin [m] added to the support radius for the neighbour table.
    dx : float
        Particle spacing [m]; only sizes the first neighbour table (lattice estimate of a row).
    bodies : solver.boundaries.BoundaryIntegralWalls or None
        Bodies of surface elements (boundary-integral walls); None compiles the plain pass 2.
    """

    CHECKPOINT_STATE = ("pairs_evaluated", "timers")  # cumulative counters (solver.checkpoint)

    def __init__(self, kernel, h, pair_terms, body_terms, eos, constants, walls=None, skin=0.0, dx=None,
                 bodies=None):
        self.kernel = kernel
        self.h = float(h)
        self.inv_h = 1.0 / self.h
        self.radius = kernel.support * self.h
        self.skin = float(skin)
        self.eos = eos
        self.walls = walls
        self.needs_gradient = any(t.needs_gradient for t in pair_terms)
        self.dx = float(dx) if dx is not None else self.h
        params, pair_key, body_key = [], [], []
        for t in pair_terms:
            pair_key.append((type(t), len(params)))
            params += t.param_values(constants)
        for t in body_terms:
            body_key.append((type(t), len(params)))
            params += t.param_values(constants)
        self.params = np.array(params + [0.0], dtype=np.float64)
        self.bodies = bodies
        walls_form = None if bodies is None else bodies.pressure_form
        passes = _compiled(kernel, tuple(pair_key), tuple(body_key), walls_form)
        self._grad_pass, self._force_pass = passes[:2]
        self._body_reaction = passes[2] if bodies is not None else None
        # the reaction loop reuses the density gradients of the last evaluation: fine as long as no
        # renormalised pair term (continuity, pressure) reads them
        self._renorm_reads_gradient = any(t.needs_gradient and t.shepard_renormalised for t in pair_terms)
        self.n_fluid = 0
        self.n_ghost = 0
        self.x = None  # particle arrays (fluid rows first, then ghosts), allocated by the first rebuild
        self.table = None
        self.x_build = None
        self.pairs_evaluated = 0  # pair interactions inside the support, both passes
        self.timers = {"neighbours": 0.0, "ghosts_and_eos": 0.0, "pass1": 0.0, "pass2": 0.0}
        if bodies is not None:
            self.timers["wall_pressure"] = 0.0  # part of pass2
        self.fallback_count = 0

    # ------------------------------------------------------------------ neighbours
    def rebuild(self, x_fluid: np.ndarray, v, rho, m) -> None:
        """Choose the ghosts and build the neighbour table for the current positions."""
        t0 = time.perf_counter()
        n = x_fluid.shape[0]
        reach = self.radius + self.skin
        self.n_ghost = self.walls.select(x_fluid, reach) if self.walls is not None else 0
        self._allocate(n, self.n_ghost + self._imposed_rows(n, reach))
        self._load(x_fluid, v, rho, m)
        self._build_tables(n, n, reach)
        self.x_build = x_fluid.copy()
        self.timers["neighbours"] += time.perf_counter() - t0

    def _build_tables(self, n_dest, n_integrated, reach) -> None:
        """Neighbour table of the first ``n_dest`` rows over all rows, and the particle/element tables
        of the first ``n_integrated`` (the pass-2 destinations)."""
        # sized by the previous table (or first by the lattice estimate); it grows itself when short.
        # The integrated rows are cell-sorted, the rows after them (halo, ghosts, buffer rows) follow
        # their parents: two parts, each within a few cell layers of a row's particle (16-bit offsets)
        self.table = build_table(self.x[:n_dest], self.x, reach, previous=self.table,
                                 width_hint=lattice_row_estimate(reach, self.dx), split_at=n_integrated,
                                 recycle=True)
        if self.bodies is not None:
            # element -> particle lists over every row: an element's wall pressure needs all the fluid
            # within R of it (across ranks the wide halo holds it)
            self.bodies.rebuild(self.x[:n_integrated], self.x)

    def _imposed_rows(self, n_rows, reach) -> int:
        """Source rows after the ghosts whose state is imposed, not integrated (none here; open
        channels: the inflow/outflow buffers and their ghosts); chosen at a build over ``n_rows``."""
        return 0

    def max_displacement(self, x_fluid: np.ndarray) -> float:
        """Largest distance a fluid particle moved since the last rebuild [m]."""
        d = x_fluid - self.x_build
        return float(np.sqrt((d * d).sum(axis=1).max())) if d.size else 0.0

    def _allocate(self, n, ng):
        if self.n_fluid == n and self.x is not None and self.x.shape[0] == n + ng:
            return
        nt = n + ng
        self.n_fluid = n
        self.x = np.zeros((nt, 3))
        self.v = np.zeros((nt, 3))
        self.rho = np.zeros(nt)
        self.p = np.zeros(nt)
        self.V = np.zeros(nt)
        self.grad = np.zeros((nt, 3))
        self.fallback = np.zeros(n, dtype=np.int8)
        self.npairs = np.zeros(n, dtype=np.int64)
        self.gamma = np.ones(n)  # wall Shepard factor (written by the wall-aware pass 2)

    def _load(self, x, v, rho, m):
        n = self.n_fluid
        self.x[:n] = x
        self.v[:n] = v
        self.rho[:n] = rho
        self.eos.pressure(rho, self.p[:n])
        np.divide(m, rho, out=self.V[:n])
        if self.walls is not None and self.n_ghost:
            self.walls.update(n, self.eos.c0, self.eos.rho0, self.x, self.v, self.rho, self.p, self.V)

    # ------------------------------------------------------------------ evaluation
    def __call__(self, x, v, rho, m, drho_out, acc_out) -> None:
        """Evaluate the rates for the stage state ``(x, v, rho)`` into the output arrays."""
        t0 = time.perf_counter()
        self._load(x, v, rho, m)
        n = self.n_fluid
        r2max = self.radius * self.radius
        t = self.table
        t1 = time.perf_counter()
        self.timers["ghosts_and_eos"] += t1 - t0
        if self.needs_gradient:
            self._grad_pass(n, self.x, self.rho, self.V, *t.arrays(), self.inv_h, r2max,
                            self.grad, self.fallback)
            self.fallback_count = int(self.fallback.sum())
            if self.walls is not None and self.n_ghost:
                self.walls.update_gradient(n, self.eos.c0, self.rho, self.grad)
        t2 = time.perf_counter()
        self.timers["pass1"] += t2 - t1
        if self.bodies is None:
            self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                             self.inv_h, r2max, self.params, drho_out, acc_out, self.npairs)
        else:
            tw = time.perf_counter()
            self.bodies.update_pressure(self.x, self.p, self.rho, self.V, self.inv_h)
            self.timers["wall_pressure"] += time.perf_counter() - tw
            self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                             self.inv_h, r2max, self.params, drho_out, acc_out, self.npairs,
                             *self.bodies.element_arrays(), self.gamma)
        # pass 1 visits the same pairs as pass 2: count them for each pass that ran
        self.pairs_evaluated += int(self.npairs.sum()) * (2 if self.needs_gradient else 1)
        self.timers["pass2"] += time.perf_counter() - t2

    def refresh_wall_pressure(self, x, v, rho, m) -> None:
        """Wall pressures of the bodies' elements for the state ``(x, v, rho)`` (for forces at output times)."""
        self._load(x, v, rho, m)
        self.bodies.update_pressure(self.x, self.p, self.rho, self.V, self.inv_h)

    def body_reactions(self, x, v, rho, m) -> np.ndarray:
        """Force [N] on each body (n_bodies, 3) for the state ``(x, v, rho)``: the reaction to what its
        terms add to the accelerations of the fluid rows this right-hand side integrates
        (:mod:`solver.rhs.body_reaction`).  Refreshes the wall pressures."""
        if self._renorm_reads_gradient:
            raise NotImplementedError("body reaction: a Shepard-renormalised pair term reads the density "
                                      "gradient, which the reaction loop does not recompute")
        self.refresh_wall_pressure(x, v, rho, m)
        n = self._n_integrated
        b = self.bodies
        out = np.empty((n, len(b.names), 3))
        if n:
            self._body_reaction(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *self.table.arrays(),
                                self.inv_h, self.radius * self.radius, self.params, *b.element_arrays(),
                                b.owner, b.elements.reflect, out)
        return out.sum(axis=0)

    @property
    def _n_integrated(self) -> int:
        """Fluid rows whose rates pass 2 writes (all of them here; the owned ones across ranks)."""
        return self.n_fluid

    def memory_bytes(self) -> int:
        """Bytes held by the particle arrays (with the positions at the last build and the wall Shepard
        factors) and the neighbour table."""
        arrays = [self.x, self.v, self.rho, self.p, self.V, self.grad, self.fallback, self.npairs,
                  self.gamma] + ([self.x_build] if self.x_build is not None else [])
        return sum(a.nbytes for a in arrays) + (self.table.nbytes() if self.table is not None else 0)

