"""The right-hand side of one rank: owned rows plus halo rows from the two neighbouring slabs.

:class:`DistributedRightHandSide` is the serial :class:`~solver.rhs.RightHandSide`
(same compiled passes, same terms, same mirror walls) with three changes:

* at a rebuild the halo is chosen and received (:mod:`.halo`), mirror ghosts
  are made for owned **and** halo particles (a ghost within R of an owned
  particle has its parent within R too, so no ghost is missing; ghosts of
  particles nobody here needs are harmless sources), and the table rows are
  the pass destinations only: owned rows, plus the inner halo in the wide mode;
* at every stage the halo state is refreshed from the neighbours before the
  EOS, the ghosts and pass 1 (and, in the narrow mode, the halo's
  ``<grad rho>`` after pass 1);
* pass 2 runs on the owned rows only, so every fluid particle's rate is
  computed exactly once, on its owner, from the same set of neighbours as in
  the serial run (only the summation order differs: round-off).

Reported counts (ghosts, pairs, gradient fallbacks) are those of the owned
particles, so their sums over ranks equal the serial run's.
"""
import time

import numpy as np

from ..rhs import RightHandSide
from .adopt import adopted
from .comm import LEFT, RIGHT, NeighbourExchange, allreduce_max
from .decomposition import DecompositionError
from .halo import Halo, select

HALO_MODES = {"narrow": 1, "wide": 2}


class DistributedRightHandSide(RightHandSide):
    """Right-hand side of the particles owned by one rank (see the module docstring).

    Build it from a serial one with :meth:`adopt` (so that whatever the scene
    assembled -- terms, walls -- is carried over unchanged).
    """

    @classmethod
    def adopt(cls, serial: RightHandSide, comm, decomposition, halo: str = "wide") -> "DistributedRightHandSide":
        """The distributed version of ``serial`` for ``comm``, halo mode ``'wide'`` or ``'narrow'``."""
        if halo not in HALO_MODES:
            raise ValueError(f"halo must be one of {sorted(HALO_MODES)}, not {halo!r}")
        if getattr(serial, "bodies", None) is not None and halo != "wide":
            # a particle's element terms need the wall pressure of elements within R, i.e. the fluid
            # within 2R: only the wide halo holds it (the narrow one would need an exchange of p_s)
            raise ValueError("a scene with boundary-integral bodies needs halo='wide'")
        self = adopted(cls, serial)
        self.comm = comm
        self.ex = NeighbourExchange(comm)
        self.decomposition = decomposition
        self.halo_mode = halo
        self.halo_cells = HALO_MODES[halo]
        self.n_own = 0
        self.n_dest1 = 0  # pass-1 destination rows: owned (+ inner halo when wide)
        self.n_ghost_owned = 0
        self.halo = None
        self.m_all = None
        self.timers["halo"] = 0.0
        return self

    @property
    def cell(self) -> float:
        return self.radius + self.skin

    # ------------------------------------------------------------------ rebuild
    def rebuild(self, x_owned: np.ndarray, v, rho, m) -> None:
        """Choose the halo and the ghosts and build the table for the owned positions (collective)."""
        t0 = time.perf_counter()
        ex = self.ex
        n = x_owned.shape[0]
        reach = self.cell
        w_outer = self.halo_cells * reach
        w_inner = reach if self.halo_cells == 2 else 0.0  # narrow: no halo row is a pass destination
        xs = x_owned[:, 0]
        # the region this rank answers for: its slab, widened to particles that drifted out of it; the
        # slab itself is included so that an element (or any point) of the slab sees all fluid within
        # R of it, even where the owned particles do not fill the slab
        lo, hi = self.decomposition.bounds(ex.rank)
        if n:
            lo, hi = min(lo, float(xs.min())), max(hi, float(xs.max()))
        self._check_reach(lo, hi, w_outer)
        h0 = ex.seconds
        ext = ex.exchange_float([np.array([lo, hi]), np.array([lo, hi])])
        send, send_inner = [None, None], [0, 0]
        for s in (LEFT, RIGHT):
            if ex.partner[s] is None:
                send[s] = np.empty(0, dtype=np.int64)
                continue
            send[s], send_inner[s] = select(xs, ext[s][0], ext[s][1], s, w_inner, w_outer)
        counts = ex.exchange_counts([np.array([send_inner[s], len(send[s])]) for s in (LEFT, RIGHT)])
        halo = Halo(send, send_inner, [c[0] for c in counts], [c[1] for c in counts], n)
        packed = np.column_stack((x_owned, v, rho, m))
        got = halo.exchange_rows(ex, packed)
        self.timers["halo"] += ex.seconds - h0
        nf = n + halo.n_halo
        x_all = np.empty((nf, 3))
        rest = np.empty((nf, 5))
        x_all[:n] = x_owned
        rest[:n, 0:3], rest[:n, 3], rest[:n, 4] = v, rho, m
        for s in (LEFT, RIGHT):
            x_all[halo.rows[s]] = got[s][:, 0:3]
            rest[halo.rows[s]] = got[s][:, 3:8]
        self.halo = halo
        self.n_own = n
        self.n_dest1 = n + (halo.n_inner if self.halo_cells == 2 else 0)
        self.n_ghost = self.walls.select(x_all, reach) if self.walls is not None else 0
        self.n_ghost_owned = int((self.walls.parent < n).sum()) if self.walls is not None else 0
        self._allocate(nf, self.n_ghost + self._imposed_rows(nf, reach))
        self.m_all = rest[:, 4].copy()
        self.x[:nf] = x_all
        self.v[:nf] = rest[:, 0:3]
        self.rho[:nf] = rest[:, 3]
        self._finish_load()
        # the owned rows are the pass-2 destinations; pass 1 also visits the inner halo (wide halo)
        self._build_tables(self.n_dest1, n, reach)
        self.x_build = x_owned.copy()
        self.timers["neighbours"] += time.perf_counter() - t0

    @property
    def _n_integrated(self) -> int:
        return self.n_own

    def _check_reach(self, lo, hi, w):
        """The halo must come from the two adjacent slabs only: the slab beyond a neighbour must lie
        farther than the halo width (plus the skin the particles may still move) from our particles."""
        d, r = self.decomposition, self.ex.rank
        if r + 1 < d.n_ranks - 1 and np.isfinite(hi) and hi + w + self.skin > d.bounds(r + 1)[1]:
            raise DecompositionError(f"rank {r}: particles at x = {hi:.4g} m need halo particles beyond the "
                                     f"next slab (ends at {d.bounds(r + 1)[1]:.4g} m); use fewer ranks")
        if r - 1 > 0 and np.isfinite(lo) and lo - w - self.skin < d.bounds(r - 1)[0]:
            raise DecompositionError(f"rank {r}: particles at x = {lo:.4g} m need halo particles beyond the "
                                     f"previous slab (starts at {d.bounds(r - 1)[0]:.4g} m); use fewer ranks")

    def max_displacement(self, x_owned: np.ndarray) -> float:
        """Largest distance any particle of any rank moved since the last rebuild [m] (collective)."""
        return allreduce_max(self.comm, super().max_displacement(x_owned))

    # ------------------------------------------------------------------ evaluation
    def _finish_load(self):
        """EOS, volumes and ghost state for the owned and halo rows (rows already hold x, v, rho)."""
        nf = self.n_fluid
        self.eos.pressure(self.rho[:nf], self.p[:nf])
        np.divide(self.m_all, self.rho[:nf], out=self.V[:nf])
        if self.walls is not None and self.n_ghost:
            self.walls.update(nf, self.eos.c0, self.eos.rho0, self.x, self.v, self.rho, self.p, self.V)

    def _load(self, x, v, rho, m):
        n = self.n_own
        self.x[:n] = x
        self.v[:n] = v
        self.rho[:n] = rho
        h0 = self.ex.seconds
        self.halo.exchange_state(self.ex, self.x, self.v, self.rho)
        self.timers["halo"] += self.ex.seconds - h0
        self._finish_load()

    def __call__(self, x, v, rho, m, drho_out, acc_out) -> None:
        """Rates of the owned particles for the stage state ``(x, v, rho)`` of the owned rows (collective)."""
        t0 = time.perf_counter()
        self._load(x, v, rho, m)
        n = self.n_own
        r2max = self.radius * self.radius
        t = self.table
        t1 = time.perf_counter()
        self.timers["ghosts_and_eos"] += t1 - t0
        if self.needs_gradient:
            if self.n_dest1:
                self._grad_pass(self.n_dest1, self.x, self.rho, self.V, *t.arrays(), self.inv_h, r2max,
                                self.grad, self.fallback)
            self.fallback_count = int(self.fallback[:n].sum())
            if self.halo_cells == 1:
                h0 = self.ex.seconds
                self.halo.exchange_gradient(self.ex, self.grad)
                self.timers["halo"] += self.ex.seconds - h0
            if self.walls is not None and self.n_ghost:
                self.walls.update_gradient(self.n_fluid, self.eos.c0, self.rho, self.grad)
        t2 = time.perf_counter()
        self.timers["pass1"] += t2 - t1
        if self.bodies is not None:
            tw = time.perf_counter()
            self.bodies.update_pressure(self.x, self.p, self.rho, self.V, self.inv_h)
            self.timers["wall_pressure"] += time.perf_counter() - tw
            if n:
                self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                                 self.inv_h, r2max, self.params, drho_out, acc_out, self.npairs,
                                 *self.bodies.element_arrays(), self.gamma)
        elif n:
            self._force_pass(n, self.x, self.v, self.rho, self.p, self.V, self.grad, *t.arrays(),
                             self.inv_h, r2max, self.params, drho_out, acc_out, self.npairs)
        self.pairs_evaluated += int(self.npairs[:n].sum()) * (2 if self.needs_gradient else 1)
        self.timers["pass2"] += time.perf_counter() - t2
