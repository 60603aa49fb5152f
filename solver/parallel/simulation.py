"""The distributed time loop: the serial :class:`~solver.simulation.Simulation` on one slab per rank.

Every rank runs the same loop on its own particles; the only collective
decisions are global reductions of the quantities the serial loop takes over
all particles (largest speed and acceleration for the time step, largest
displacement for the table rebuild, the blow-up check), so all ranks take the
same steps, rebuild at the same steps and write outputs at the same times.

At a rebuild at the start of a step (and only then) particles that crossed a
slab border migrate to the neighbour, and when the particle counts are more
unbalanced than ``rebalance_threshold`` the cuts are recomputed from the
global per-cell histogram and the particles redistributed (seed §II.B).
Outputs are gathered on rank 0 and written there with the serial writers:
the same files as a serial run, particles ordered by id.
"""
import copy
import time as wallclock

import numpy as np

from .. import diagnostics
from ..guard import BlowUpError
from ..particles import FLUID
from ..simulation import Simulation
from ..timestep import max_norm
from ..checkpoint import merge_rank_states
from .comm import allreduce_max, allreduce_max_vec, allreduce_sum
from .decomposition import SlabDecomposition, imbalance
from .migration import migrate, redistribute
from .outputs import RankOutputs
from .rhs import HALO_MODES, DistributedRightHandSide


#: decomposition cells per neighbour cell R + skin: the cuts lie on the table build's half-reach cells,
#: so they can balance the load to half a neighbour cell (a 0.1 m column of 11 neighbour cells split
#: 6/5 capped 2 ranks at 92 % efficiency; on 22 half cells 11/11); the slab's minimum width in metres
#: is unchanged: (halo cells + 1) neighbour cells
SUBCELLS = 2

BALANCE_MODES = ("count", "work")


def decompose(scene, n_ranks: int, cell: float, halo_cells: int) -> SlabDecomposition:
    """Initial cuts over the scene's domain in x on cells of ``cell / SUBCELLS`` (``cell`` = R + skin),
    balanced on the initial particles."""
    x = scene.fluid.x[:, 0]
    lo = scene.domain_lo[0] if np.isfinite(scene.domain_lo[0]) else x.min() - 4 * cell
    hi = scene.domain_hi[0] if np.isfinite(scene.domain_hi[0]) else x.max() + 4 * cell
    d = SlabDecomposition.covering(lo, hi, cell / SUBCELLS, n_ranks, min_cells=SUBCELLS * (halo_cells + 1))
    return d.rebalanced(d.histogram(x))


class RootView:
    """What a callback sees on rank 0: the simulation with all particles (ordered by id) as ``fluid``
    and, with bodies, the complete element pressures; wall pressures are already fresh."""

    def __init__(self, sim, fluid, bodies):
        self._sim = sim
        self.fluid = fluid
        self.rhs = _RhsView(sim.rhs, bodies)

    def __getattr__(self, name):
        return getattr(self._sim, name)


class _RhsView:
    def __init__(self, rhs, bodies):
        self._rhs = rhs
        self.bodies = bodies

    def refresh_wall_pressure(self, *args) -> None:
        pass  # done collectively before the view was made

    def __getattr__(self, name):
        return getattr(self._rhs, name)


class DistributedSimulation(Simulation):
    """:class:`~solver.simulation.Simulation` over ``comm``'s ranks, slabs along x.

    Parameters (besides those of ``Simulation``)
    --------------------------------------------
    comm : mpi4py communicator
    halo : ``'wide'`` (one exchange per stage, halo 2(R+s)) or ``'narrow'`` (two exchanges, R+s)
    rebalance_threshold : recompute the cuts when the load imbalance (max/mean over ranks - 1) exceeds this
    balance : the load: ``'count'`` (particles per rank; the seed's) or ``'work'`` (each rank's measured
        compute time since the last rebalance, excluding the halo waits; the cuts then balance the
        per-cell counts weighted by each rank's measured cost per particle -- for scenes whose cost is
        not uniform, e.g. particles next to boundary-integral walls)
    cuts : initial cuts in decomposition cells ((R + skin) / SUBCELLS; ``n_ranks + 1`` ints), default
        balanced on the initial particles (tests start from unbalanced cuts to exercise the rebalancing)
    """

    rhs_class = DistributedRightHandSide  #: the serial right-hand side is adopted into this class
    #: this rank's part of a checkpoint (solver.checkpoint); the traffic counters are global sums already
    CHECKPOINT_STATE = Simulation.CHECKPOINT_STATE + ("migrated", "rebalances", "rebalance_moved")

    def __init__(self, scene, t_end, comm, halo="wide", rebalance_threshold=0.1, out_dir=None, cuts=None,
                 balance="count", **kwargs):
        self.comm = comm
        self.rank = comm.Get_rank()
        self.root = self.rank == 0
        super().__init__(scene, t_end, out_dir=out_dir if self.root else None, **kwargs)
        if not self.root:
            self.progress_interval_s = 0
        cell = self.rhs.radius + self.rhs.skin
        if halo not in HALO_MODES:
            raise ValueError(f"halo must be one of {sorted(HALO_MODES)}, not {halo!r}")
        self.decomposition = decompose(scene, comm.Get_size(), cell, HALO_MODES[halo])
        if cuts is not None:
            d = self.decomposition
            cuts = np.asarray(cuts, dtype=np.int64)
            if cuts.shape != d.cuts.shape or cuts[0] != 0 or cuts[-1] != d.n_cells or (np.diff(cuts) < d.min_cells).any():
                raise ValueError(f"cuts {cuts.tolist()}: need {d.n_ranks + 1} cells from 0 to {d.n_cells}, "
                                 f"slabs >= {d.min_cells} cells")
            self.decomposition = SlabDecomposition(d.origin, d.cell, d.n_cells, cuts, d.min_cells)
        mine = self.decomposition.owner_of(self.fluid.x[:, 0]) == self.rank
        sel = np.nonzero(mine)[0]
        f = self.fluid
        self.fluid = type(f)(f.x[sel].copy(), f.v[sel].copy(), f.rho[sel].copy(), f.m[sel].copy(), f.id[sel].copy())
        self.rhs = self.rhs_class.adopt(self.rhs, comm, self.decomposition, halo)
        self.rebalance_threshold = float(rebalance_threshold)
        if balance not in BALANCE_MODES:
            raise ValueError(f"balance must be one of {BALANCE_MODES}, not {balance!r}")
        self.balance = balance
        self._work_start = 0.0  # compute seconds of this rank at the last rebalance (balance='work')
        self.migrated = 0  # particles that changed rank by crossing a border (all ranks)
        self.rebalances = 0
        self.rebalance_moved = 0  # particles moved by rebalancing (all ranks)
        self.timers.update(migrate=0.0, rebalance=0.0)

    # ------------------------------------------------------------------ decomposition upkeep
    def _sort_by_cell(self) -> None:
        """At a rebuild: rebalance or migrate, then sort the owned particles by cell."""
        comm = self.comm
        t0 = wallclock.perf_counter()
        counts = np.array(comm.allgather(self.fluid.n))
        work = self._compute_seconds() - self._work_start
        works = np.array(comm.allgather(work)) if self.balance == "work" else None
        by_work = works is not None and works.min() > 0.0  # no measurement yet: count
        if imbalance(works if by_work else counts) > self.rebalance_threshold:
            d = self.decomposition
            hist = d.histogram(self.fluid.x[:, 0]).astype(np.float64)
            if by_work:  # this rank's measured cost per particle weights its cells
                hist *= work / max(self.fluid.n, 1)
            new = d.rebalanced(allreduce_sum(comm, hist))
            self._work_start = self._compute_seconds()
            if not np.array_equal(new.cuts, d.cuts):
                self._set_decomposition(new)
                owner = new.owner_of(self.fluid.x[:, 0])
                self.fluid, sent = redistribute(comm, self.fluid, owner)
                self.rebalance_moved += int(allreduce_sum(comm, np.array([sent]))[0])
                self.rebalances += 1
            self.timers["rebalance"] += wallclock.perf_counter() - t0
        t1 = wallclock.perf_counter()
        owner = self.decomposition.owner_of(self.fluid.x[:, 0])
        far = allreduce_max(comm, np.abs(owner - self.rank).max() if owner.size else 0)
        if far > 1:  # a particle jumped over a whole slab (never in a sane run): all-to-all
            self.fluid, sent = redistribute(comm, self.fluid, owner)
        else:
            self.fluid, sent = migrate(self.rhs.ex, self.fluid, owner)
        self.migrated += int(allreduce_sum(comm, np.array([sent]))[0])
        self.timers["migrate"] += wallclock.perf_counter() - t1
        if self.fluid.n:
            super()._sort_by_cell()

    def _compute_seconds(self) -> float:
        """Wall seconds this rank spent in steps, less the halo exchanges (which include waiting)."""
        return self.timers["steps"] - self.rhs.timers["halo"]

    def _set_decomposition(self, d: SlabDecomposition) -> None:
        self.decomposition = d
        self.rhs.decomposition = d

    # ------------------------------------------------------------------ one step
    def _global_max(self, value: float) -> float:
        """Maxima over the ranks (collective): every rank takes the same step (Simulation.advance)."""
        return allreduce_max(self.comm, value)

    # ------------------------------------------------------------------ collective helpers
    def _check(self, initial=False) -> None:
        """The blow-up guard over all ranks: every rank raises the same error if any rank fails."""
        err = None
        try:
            super()._check(initial)
        except BlowUpError as exc:
            err = (exc.cause, [int(i) for i in exc.all_ids])
        errs = [e for e in self.comm.allgather(err) if e is not None]
        if errs:
            ids = np.array(sorted(i for _, e in errs for i in e), dtype=np.int64)
            raise BlowUpError(self.step, self.time, errs[0][0], ids)

    def _measure(self) -> dict:
        """Diagnostics of all particles: sums and maxima reduced over the ranks."""
        f = self.fluid
        sums = np.zeros(11)
        maxs = np.zeros(2)
        if f.n:
            row = diagnostics.measure(self.step, self.time, self.dt, f, self.scene.gravity, self.scene.eos,
                                      0, 0)
            sums[:7] = [row[k] for k in ("kinetic_energy", "potential_energy", "elastic_energy", "mass",
                                         "momentum_x", "momentum_y", "momentum_z")]
            maxs[:] = row["max_speed"], row["max_density_deviation"]
        sums[7:] = self.rhs.fallback_count, self.wall_corrections, f.n, self.rhs.n_ghost_owned
        sums = allreduce_sum(self.comm, sums)
        maxs = allreduce_max_vec(self.comm, maxs)
        ek, ep, ee = sums[0], sums[1], sums[2]
        row = {
            "step": self.step, "time": self.time, "dt": self.dt,
            "kinetic_energy": ek, "potential_energy": ep, "elastic_energy": ee, "total_energy": ek + ep + ee,
            "mass": sums[3], "momentum_x": sums[4], "momentum_y": sums[5], "momentum_z": sums[6],
            "max_speed": maxs[0], "max_density_deviation": maxs[1],
            "gradient_fallbacks": int(sums[7]), "wall_corrections": int(sums[8]),
            "n_fluid": int(sums[9]), "n_ghost": int(sums[10]),
        }
        if getattr(self.rhs, "bodies", None) is not None:
            row.update(diagnostics.body_values(self.body_forces()))
        return row

    def body_forces(self) -> dict:
        """Pressure force, its moment and the reaction force on each body (collective): each element's
        pressure force is counted by the rank whose slab holds its centroid -- that rank has all the
        fluid within R of it -- and each particle's reaction by the rank that owns it; then summed."""
        if self.rhs.table is None:
            self._maybe_rebuild(self._global_max(max_norm(self.fluid.v)))
        reaction = self.rhs.body_reactions(self.fluid.x, self.fluid.v, self.fluid.rho, self.fluid.m)
        b = self.rhs.bodies
        mine = self.decomposition.owner_of(b.elements.centroid[:, 0]) == self.rank
        saved = b.p_s.copy()
        b.p_s[~mine] = 0.0
        local = b.forces()
        b.p_s[:] = saved
        names = list(local)
        flat = allreduce_sum(self.comm, np.concatenate([np.concatenate(local[k] + (reaction[i],))
                                                        for i, k in enumerate(names)]))
        return {k: tuple(flat[9 * i + 3 * q:9 * i + 3 * q + 3] for q in range(3)) for i, k in enumerate(names)}

    def gather(self, fluid=None):
        """All particles on rank 0, ordered by id (None on the other ranks)."""
        f = self.fluid if fluid is None else fluid
        parts = self.comm.gather((f.x, f.v, f.rho, f.m, f.id), root=0)
        if not self.root:
            return None
        x, v, rho, m, ids = (np.concatenate([p[k] for p in parts]) for k in range(5))
        order = np.argsort(ids, kind="stable")
        return type(f)(x[order], v[order], rho[order], m[order], ids[order])

    def _fields(self, fluid=None):
        g = self.gather(fluid)
        if g is None:
            return None
        return {
            "position": g.x, "velocity": g.v, "density": g.rho,
            "pressure": self.scene.eos.pressure(g.rho), "id": g.id,
            "kind": np.full(g.n, FLUID, dtype=np.int8),
        }

    # ------------------------------------------------------------------ callbacks see the whole run
    def _run_callbacks(self, eps, final=False) -> None:
        """Callbacks (probes, validation hooks) run on rank 0 with a view of *all* particles.

        Which callbacks are due depends only on the (global) time, so every rank takes part in the
        gathers; only rank 0 calls them, with :class:`RootView` standing in for the simulation."""
        due = [cb for cb in self.callbacks if self.time >= cb[2] - eps or final]
        if not due:
            return
        view = self._root_view()
        for cb in due:
            if self.root:
                cb[1](view)
            cb[2] = self.time + cb[0]

    def _root_view(self):
        """Gathered particles (and, with bodies, every element's wall pressure from the rank owning it)
        on rank 0; None elsewhere (collective)."""
        bodies = None
        b = getattr(self.rhs, "bodies", None)
        if b is not None:
            if self.rhs.table is None:
                self._maybe_rebuild(self._global_max(max_norm(self.fluid.v)))
            self.rhs.refresh_wall_pressure(self.fluid.x, self.fluid.v, self.fluid.rho, self.fluid.m)
            mine = self.decomposition.owner_of(b.elements.centroid[:, 0]) == self.rank
            both = allreduce_sum(self.comm, np.concatenate((np.where(mine, b.p_s, 0.0), np.where(mine, b.shepard, 0.0))))
            bodies = copy.copy(b)
            bodies.p_s, bodies.shepard = both[:b.p_s.size], both[b.p_s.size:]
        fluid = self.gather()
        return RootView(self, fluid, bodies) if self.root else None

    def _make_outputs(self):
        return RankOutputs(self, super()._make_outputs())

    # ------------------------------------------------------------------ checkpoints (collective)
    def _stop_requested(self, signals) -> bool:
        """A stop signal on any rank stops every rank at the same step (one small collective per step)."""
        return bool(allreduce_max(self.comm, 1.0 if signals.received is not None else 0.0))

    def _write_checkpoint(self, wall_s: float) -> None:
        """Every rank's state gathered to rank 0, which writes one file: ``{"ranks": [state of rank 0,
        ...], "cuts": the slab cuts}`` -- a restart on as many ranks gives each its own part back
        (bit-identical), on another count the parts are merged and cut anew (:meth:`resume_from`)."""
        ck = self.checkpointer
        outputs = self._writers.checkpoint_state()
        states = self.comm.gather(self.checkpoint_state(), root=0)
        if self.root:
            run = {**self.run_info, "outputs": outputs, "wall_time_s": self.wall_time_before + wall_s,
                   "checkpoint_interval": ck.interval, "ranks": self.comm.Get_size()}
            ck.write(self.time, self.step, {"ranks": states, "cuts": self.decomposition.cuts.copy()}, run)
        else:
            ck.advance_past(self.time)
        self._rebuild_next = True

    def resume_from(self, checkpoint) -> None:
        """Continue from a checkpoint of a serial or distributed run (collective; every rank reads the
        same file).  Written on as many ranks: each rank takes its own part and the cuts (the run
        continues bit-identically).  Otherwise all particles are merged, cut anew for this rank count
        (balanced on the checkpoint's particles) and each rank keeps its slab; the per-rank counters
        are summed onto rank 0 (the run agrees to round-off with the uninterrupted one)."""
        time, step, state, run = checkpoint
        parts = state["ranks"] if "ranks" in state else [state]
        size = self.comm.Get_size()
        if len(parts) == size:
            d = self.decomposition
            self._set_decomposition(SlabDecomposition(d.origin, d.cell, d.n_cells,
                                                      np.asarray(state["cuts"], dtype=np.int64), d.min_cells))
            mine = parts[self.rank]
        else:
            mine = merge_rank_states(parts, self.RANK_SUMS, first=self.root)
        for name in ("migrated", "rebalances", "rebalance_moved"):  # absent from a serial run's checkpoint
            mine.setdefault(name, 0)
        if not self.root:  # only rank 0 calls the callbacks (probes): the others keep no rows
            mine = {**mine, "callbacks": [{**cb, "state": None} for cb in mine["callbacks"]]}
        super().resume_from((time, step, mine, run))
        if len(parts) != size:
            f = self.fluid
            d = self.decomposition.rebalanced(self.decomposition.histogram(f.x[:, 0]))
            self._set_decomposition(d)
            sel = np.nonzero(d.owner_of(f.x[:, 0]) == self.rank)[0]
            self.fluid = type(f)(f.x[sel].copy(), f.v[sel].copy(), f.rho[sel].copy(), f.m[sel].copy(),
                                 f.id[sel].copy())

    def parallel_record(self) -> dict:
        """Decomposition, traffic and timing facts of this run (collective; for run.json and benchmarks)."""
        comm = self.comm
        rt = self.rhs.timers
        local = np.array([rt["halo"], self.timers["migrate"], self.timers["rebalance"], self.timers["steps"]])
        tmax = allreduce_max_vec(comm, local)
        tsum = allreduce_sum(comm, local)
        traffic = allreduce_sum(comm, np.array([self.rhs.ex.messages, self.rhs.ex.bytes,
                                                self.rhs.halo.n_halo if self.rhs.halo else 0]))
        size = comm.Get_size()
        return {
            "ranks": size,
            "halo": self.rhs.halo_mode,
            "cuts_x_m": [float(self.decomposition.origin + c * self.decomposition.cell)
                         for c in self.decomposition.cuts],
            "particles_per_rank": [int(n) for n in comm.allgather(self.fluid.n)],
            "migrated_particles": self.migrated,
            "rebalances": self.rebalances,
            "rebalance_moved_particles": self.rebalance_moved,
            "halo_particles_now": int(traffic[2]),
            "messages_sent": int(traffic[0]),
            "bytes_sent": int(traffic[1]),
            "seconds_max_over_ranks": dict(zip(("halo", "migrate", "rebalance", "steps"), tmax.tolist())),
            "seconds_mean_over_ranks": dict(zip(("halo", "migrate", "rebalance", "steps"), (tsum / size).tolist())),
        }

