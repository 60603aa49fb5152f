"""Assemble pass 1 / pass 2 for a scene and evaluate them on a stage state."""
import time
from functools import lru_cache

import numpy as np

from ..jit_cache import disk_cached
from ..neighbours import build_table, lattice_row_estimate
from ..boundaries.boundary_integrals import make_element_sums, make_element_term
from .body_reaction import make_body_reaction
from .force_pass import fuse_bodies, fuse_pairs, make_force_pass
from .force_pass_walls import make_force_pass_walls
from .gradient_pass import make_gradient_pass
from ..particles import GrowingArrays


def _passes(kernel, pair_key, body_key, walls_form=None):
    """Compile the passes for a kernel and a tuple of (term class, offset).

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


def _spec(key):
    """((term class, offset), ...) as literals: (module, qualified name, offset)."""
    return tuple((c.__module__, c.__qualname__, off) for c, off in key)


def _resolve(spec):
    import importlib

    out = []
    for module, qualname, off in spec:
        obj = importlib.import_module(module)
        for part in qualname.split("."):
            obj = getattr(obj, part)
        out.append((obj, off))
    return tuple(out)


@lru_cache(maxsize=None)
def build_passes(kernel_name, pair_spec, body_spec, walls_form):
    """The passes of :func:`_passes` from literals (the builder :mod:`solver.jit_cache` calls)."""
    from ..kernels import get_kernel

    return _passes(get_kernel(kernel_name), _resolve(pair_spec), _resolve(body_spec), walls_form)


def _literal(kernel, key) -> bool:
    """Whether the kernel is a registered one and every term class importable by its name (a test may
    build its own: those are compiled in the process)."""
    from ..kernels import KERNELS

    try:
        return KERNELS.get(kernel.name) is kernel and _resolve(_spec(key)) == tuple(key)
    except (ImportError, AttributeError):
        return False


@lru_cache(maxsize=None)
def _compiled(kernel, pair_key, body_key, walls_form=None):
    """The passes, reused from disk when a process compiled them before (:mod:`solver.jit_cache`)."""
    if not (_literal(kernel, pair_key) and _literal(kernel, body_key)):
        return _passes(kernel, pair_key, body_key, walls_form)
    names = ("gradient_pass", "force_pass") + (("body_reaction",) if walls_form is not None else ())
    return disk_cached("solver.rhs.assemble:build_passes", (kernel.name, _spec(pair_key), _spec(body_key), walls_form),
                       names)


class RightHandSide:
    """Right-hand side ``(drho/dt, du/dt)`` of the fluid particles.

    Rows: ``[fluid | rows of each boundary that adds some, in the scene's order]`` -- the fluid rows are
    this process's particles followed by the halo from the neighbouring slabs in a distributed run (the
    :mod:`solver.layout` hands them over); the boundaries' rows (mirror ghosts, inflow/outflow buffers,
    :mod:`solver.boundaries.protocol`) are sources of the fluid's sums and never destinations.  Pass 1
    visits the fluid rows the layout names (this process's, plus the inner halo when it is wide), pass 2
    this process's particles only, so every rate is computed once, on its owner.

    Parameters
    ----------
    kernel : solver.kernels.Kernel
    h : float
        Smoothing length [m].
    pair_terms, body_terms : list
        Term objects (see :mod:`solver.terms`); only these contribute code.
    eos : solver.terms.LinearEOS
    constants : solver.terms._base.Constants
    boundaries : list of solver.boundaries.protocol.Boundary
        The scene's boundaries, in order; a :class:`~solver.boundaries.BoundaryIntegralWalls` among them
        compiles the wall-aware pass 2 and the bodies' reaction loop, none compiles the plain pass 2.
    skin : float
        Verlet skin [m] added to the support radius for the neighbour table.
    dx : float
        Particle spacing [m]; only sizes the first neighbour table (lattice estimate of a row).
    layout : solver.layout.SingleProcess or solver.parallel.Slabs
        Where the particles live (set by the time loop; serial by default).
    """

    CHECKPOINT_STATE = ("pairs_evaluated", "timers")  # cumulative counters (solver.checkpoint)

    def __init__(self, kernel, h, pair_terms, body_terms, eos, constants, boundaries=(), skin=0.0, dx=None,
                 layout=None):
        from ..boundaries import BoundaryIntegralWalls, MirrorWalls
        from ..layout import SingleProcess

        self.kernel = kernel
        self.h = float(h)
        self.inv_h = 1.0 / self.h
        self.radius = kernel.support * self.h
        self.skin = float(skin)
        self.reach = self.radius + self.skin  # search radius of the neighbour table [m]
        self.eos = eos
        self.boundaries = list(boundaries)
        self.walls = next((b for b in self.boundaries if isinstance(b, MirrorWalls)), None)
        self.bodies = next((b for b in self.boundaries if isinstance(b, BoundaryIntegralWalls)), None)
        self._row_boundaries = [b for b in self.boundaries if b.ADDS_ROWS]
        self.layout = layout if layout is not None else SingleProcess()
        self.needs_gradient = any(t.needs_gradient for t in pair_terms)
        self.dx = float(dx) if dx is not None else self.h
        params, pair_key, body_key = [], [], []
        for t in pair_terms:
            pair_key.append((type(t), len(params)))
            params += t.param_values(constants)
        for t in body_terms:
            body_key.append((type(t), len(params)))
            params += t.param_values(constants)
        self.params = np.array(params + [0.0], dtype=np.float64)  # the home of the values (open boundaries update theirs)
        self.pair_terms, self.body_terms, self.constants = list(pair_terms), list(body_terms), constants
        bodies = self.bodies
        walls_form = None if bodies is None else bodies.pressure_form
        passes = _compiled(kernel, tuple(pair_key), tuple(body_key), walls_form)
        self._grad_pass, self._force_pass = passes[:2]
        self._body_reaction = passes[2] if bodies is not None else None
        # the reaction loop reuses the density gradients of the last evaluation: fine as long as no
        # renormalised pair term (continuity, pressure) reads them
        self._renorm_reads_gradient = any(t.needs_gradient and t.shepard_renormalised for t in pair_terms)
        self.n_fluid = 0  # fluid rows: this process's particles, then the halo
        self.n_own = 0  # this process's particles (the pass-2 destinations)
        self.n_pass1 = 0  # pass-1 destinations (n_own, plus the inner halo when the halo is wide)
        self.n_ghost = 0  # mirror ghosts (of the fluid rows)
        self.n_ghost_owned = 0  # of them, the ghosts of this process's particles
        self.rows_of = {}  # rows each boundary adds, by name
        self.m_rows = None  # masses of the fluid rows
        self.x = None  # particle arrays (fluid rows first, then the boundaries' rows), allocated by the first rebuild
        self.table = None
        self.x_build = None
        self.pairs_evaluated = 0  # pair interactions inside the support, both passes
        self.timers = {"neighbours": 0.0, "ghosts_and_eos": 0.0, "pass1": 0.0, "pass2": 0.0}
        if bodies is not None:
            self.timers["wall_pressure"] = 0.0  # part of pass2
        self.fallback_count = 0
        for b in self.boundaries:
            b.bind(self)
        self._rows = GrowingArrays({"x": ((3,), float), "v": ((3,), float), "rho": ((), float),
                                    "p": ((), float), "V": ((), float), "grad": ((3,), float)})
        self._fluid_rows = GrowingArrays({"fallback": ((), np.int8), "npairs": ((), np.int64), "gamma": ((), float)})

    def pass_params(self) -> tuple:
        """The terms' parameters as the passes take them: a tuple of floats, not the array.

        A tuple is passed by value, so each ``par[offset]`` is a register; an array's elements are
        loads that LLVM cannot hoist out of the neighbour loop's support test, and where it vectorises
        the loop it gathers them for every pair (bit-identical results, pass 2 7-9 % slower:
        ``pass2_tuple_over_parameter_array`` of ``benchmarks/bench_passes.py``)."""
        return tuple(self.params.tolist())

    def boundary(self, name):
        """The boundary called ``name`` (None if the scene has none)."""
        return next((b for b in self.boundaries if b.name == name), None)

    # ------------------------------------------------------------------ neighbours
    def rebuild(self, x_own: np.ndarray, v, rho, m) -> None:
        """Choose the halo (via the layout) and the boundaries' rows, and build the neighbour table for
        the current positions of this process's particles (collective in a distributed run)."""
        t0 = time.perf_counter()
        n = x_own.shape[0]
        reach = self.reach
        x_f, v_f, rho_f, m_f, n_pass1 = self.layout.fluid_rows(self, x_own, v, rho, m, reach)
        nf = x_f.shape[0]
        self.n_own, self.n_pass1 = n, n_pass1
        first = nf
        for b in self._row_boundaries:
            k = b.select_rows(x_f, first, reach)
            self.rows_of[b.name] = k
            first += k
        w = self.walls
        self.n_ghost = self.rows_of.get(w.name, 0) if w is not None else 0
        self.n_ghost_owned = int((w.parent < n).sum()) if w is not None else 0
        self._allocate(nf, first - nf)
        self.m_rows = np.array(m_f, dtype=np.float64)
        self.x[:nf] = x_f
        self.v[:nf] = v_f
        self.rho[:nf] = rho_f
        self._finish_load()
        self._build_tables(n_pass1, n, reach)
        self.x_build = x_own.copy()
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

    def max_displacement(self, x_own: np.ndarray) -> float:
        """Largest distance a particle or a boundary row moved since the last rebuild [m], over the run
        (collective in a distributed run)."""
        d = x_own - self.x_build
        local = float(np.sqrt((d * d).sum(axis=1).max())) if d.size else 0.0
        for b in self._row_boundaries:
            local = max(local, b.displacement(self))
        return self.layout.max(local)

    def _allocate(self, n, n_other):
        """Rows with spare capacity (views of :class:`GrowingArrays`): counts may change at every rebuild."""
        self.n_fluid = n
        r = self._rows.resize(n + n_other)
        self.x, self.v, self.rho, self.p, self.V, self.grad = (r[k] for k in ("x", "v", "rho", "p", "V", "grad"))
        f = self._fluid_rows.resize(n)
        self.fallback, self.npairs, self.gamma = f["fallback"], f["npairs"], f["gamma"]
        self.gamma[:] = 1.0  # wall Shepard factor (written by the wall-aware pass 2)
        self.grad[:] = 0.0

    # ------------------------------------------------------------------ stage state
    def _load(self, x, v, rho, m):
        """The stage state of this process's particles, the halo's from its owners, then the rest."""
        n = self.n_own
        self.x[:n] = x
        self.v[:n] = v
        self.rho[:n] = rho
        self.layout.exchange_state(self)
        self._finish_load()

    def _finish_load(self):
        """EOS and volumes of the fluid rows (which hold x, v, rho), then the boundaries' rows."""
        nf = self.n_fluid
        self.eos.pressure(self.rho[:nf], self.p[:nf])
        np.divide(self.m_rows, self.rho[:nf], out=self.V[:nf])
        for b in self._row_boundaries:
            b.load_rows(self)

    # ------------------------------------------------------------------ evaluation
    def __call__(self, x, v, rho, m, drho_out, acc_out) -> None:
        """Evaluate the rates of this process's particles for the stage state ``(x, v, rho)`` into the
        output arrays (collective in a distributed run)."""
        t0 = time.perf_counter()
        self._load(x, v, rho, m)
        n = self.n_own
        r2max = self.radius * self.radius
        t = self.table
        t1 = time.perf_counter()
        self.timers["ghosts_and_eos"] += t1 - t0
        if self.needs_gradient:
            if self.n_pass1:
                self._grad_pass(self.n_pass1, self.x, self.rho, self.V, *t.arrays(), self.inv_h, r2max,
                                self.grad, self.fallback)
            self.fallback_count = int(self.fallback[:n].sum())
            self.layout.exchange_gradient(self)
            for b in self._row_boundaries:
                b.load_gradient(self)
        t2 = time.perf_counter()
        self.timers["pass1"] += t2 - t1
        if self.bodies is not None:
            tw = time.perf_counter()
            self.bodies.update_pressure(self.x, self.p, self.rho, self.V, self.inv_h)
            self.timers["wall_pressure"] += time.perf_counter() - tw
            if n:
                self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                                 self.inv_h, r2max, self.pass_params(), drho_out, acc_out, self.npairs,
                                 *self.bodies.element_arrays(), self.gamma)
        elif n:
            self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                             self.inv_h, r2max, self.pass_params(), drho_out, acc_out, self.npairs)
        # pass 1 visits the same pairs as pass 2: count them for each pass that ran
        self.pairs_evaluated += int(self.npairs[:n].sum()) * (2 if self.needs_gradient else 1)
        self.timers["pass2"] += time.perf_counter() - t2

    def refresh_wall_pressure(self, x, v, rho, m) -> None:
        """Wall pressures of the bodies' elements for the state ``(x, v, rho)`` (for forces at output times)."""
        self._load(x, v, rho, m)
        self.bodies.update_pressure(self.x, self.p, self.rho, self.V, self.inv_h)

    def body_reactions(self, x, v, rho, m) -> np.ndarray:
        """Force [N] on each body (n_bodies, 3) for the state ``(x, v, rho)``: the reaction to what its
        terms add to the accelerations of this process's particles (:mod:`solver.rhs.body_reaction`).
        Refreshes the wall pressures."""
        if self._renorm_reads_gradient:
            raise NotImplementedError("body reaction: a Shepard-renormalised pair term reads the density "
                                      "gradient, which the reaction loop does not recompute")
        self.refresh_wall_pressure(x, v, rho, m)
        n = self.n_own
        b = self.bodies
        out = np.empty((n, len(b.names), 3))
        if n:
            self._body_reaction(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *self.table.arrays(),
                                self.inv_h, self.radius * self.radius, self.pass_params(), *b.element_arrays(),
                                b.owner, b.elements.reflect, out)
        return out.sum(axis=0)

    def memory_bytes(self) -> int:
        """Bytes held by the particle arrays (with the positions at the last build and the wall Shepard
        factors) and the neighbour table."""
        arrays = [self.x, self.v, self.rho, self.p, self.V, self.grad, self.fallback, self.npairs,
                  self.gamma] + ([self.x_build] if self.x_build is not None else [])
        return sum(a.nbytes for a in arrays) + (self.table.nbytes() if self.table is not None else 0)
