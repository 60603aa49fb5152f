"""Contract-test driver, run under ``mpiexec -n R``: advance a scene on R ranks and save the state by id.

    mpiexec -n R python tests/mpi/contract_run.py --out DIR --scene dam_break|bodies
                   --steps N1 N2 [--cuts c0 c1 ... cR] [--modes wide narrow no-gradient-exchange] [--serial]
    mpiexec -n 3 python tests/mpi/contract_run.py --out DIR --scene bodies --sizes 3 2 1 --serial

Each mode runs a fresh distributed simulation: N1 steps with rebalancing off
(the unbalanced initial ``--cuts`` stay; particles migrate across them), then
rebalancing on (threshold 5 %: the next rebuild recomputes the cuts and
redistributes the particles), then N2 more steps.  Rank 0 writes
``DIR/<mode>.npz`` (ids, positions, velocities, densities ordered by id; time;
migration and rebalance counts; cuts before and after).  ``--serial`` (one
rank) also runs the plain serial ``Simulation`` for N1 + N2 steps
(``DIR/serial.npz``).  Mode ``no-gradient-exchange`` is the narrow halo with
the exchange of <grad rho> switched off: a negative control the comparison
must catch.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))


def dam_break_scene():
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    return build_scene(load_scene(HERE / "dam_break_long.yaml"))


def bodies_scene():
    """The dam break hitting a fixed box of surface elements (boundary-integral walls) on the floor."""
    from dataclasses import replace

    from solver.boundaries import SurfaceElements

    base = dam_break_scene()
    # a block on the floor 2 cm ahead of the column, across the whole (quasi-2D) tank width: its side
    # faces lie on the y mirror planes, its bottom on the floor; elements of half a smoothing length
    box = SurfaceElements.box(np.array([0.52, 0.0, 0.0]), np.array([0.60, 0.04, 0.05]), 0.5 * base.h, name="box")
    return replace(base, bodies=box, name="dam_break_box")


SCENES = {"dam_break": dam_break_scene, "bodies": bodies_scene}


def decomposition_cuts(scene, n_ranks, halo, cuts):
    """Cuts given in neighbour cells (R + skin, from the domain's lower end; the last one = the end)
    as the driver's decomposition cells ((R + skin) / SUBCELLS); None stays None."""
    if cuts is None:
        return None
    from solver.parallel.slabs import HALO_MODES, SUBCELLS, decompose

    cell = scene.kernel.support * scene.h + scene.skin
    n_cells = decompose(scene, n_ranks, cell, HALO_MODES[halo]).n_cells
    return [0, *(SUBCELLS * int(c) for c in cuts[1:-1]), n_cells]


def save(path, fluid, **extra):
    o = np.argsort(fluid.id, kind="stable")
    np.savez(path, id=fluid.id[o], x=fluid.x[o], v=fluid.v[o], rho=fluid.rho[o], **extra)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--scene", default="dam_break", choices=sorted(SCENES))
    ap.add_argument("--steps", type=int, nargs=2, default=(40, 12))
    ap.add_argument("--cuts", type=int, nargs="*", default=None)
    ap.add_argument("--modes", nargs="*", default=["wide"])
    ap.add_argument("--serial", action="store_true")
    ap.add_argument("--work-balance", action="store_true",
                    help="with --sizes: also run the largest size balanced on work (balance='work', metered by "
                         "pair interactions, LAST_RANK_PAIR_COST times dearer on the last rank): <wide>_<size>ranks_work.npz")
    ap.add_argument("--sizes", type=int, nargs="*", default=None,
                    help="run on sub-communicators of these sizes in turn (one launch, compiled once); the "
                         "output names get the size: <mode>_<size>ranks.npz")
    a = ap.parse_args(argv)
    from solver import Simulation
    from solver.parallel import Slabs
    from solver.parallel.comm import world
    from solver.parallel.halo import Halo

    comm = world()
    out = Path(a.out)
    n1, n2 = a.steps
    if a.serial and comm.rank == 0:
        sim = Simulation(SCENES[a.scene](), 1.0, progress_interval_s=0)
        for _ in range(n1 + n2):
            sim.advance()
        save(out / "serial.npz", sim.fluid, time=sim.time, steps=sim.step)
    if a.sizes:
        return run_sizes(a, comm, out, n1, n2, Simulation, Slabs)
    exchange_gradient = Halo.exchange_gradient
    for mode in a.modes:
        halo = "narrow" if mode == "no-gradient-exchange" else mode
        Halo.exchange_gradient = (lambda self, ex, grad: None) if mode == "no-gradient-exchange" else exchange_gradient
        run_on_slabs(comm, SCENES[a.scene](), halo, a.cuts, n1, n2, out / f"{mode}.npz")
    return 0


def run_on_slabs(comm, scene, halo, cuts, n1, n2, path, measure=None, slabs=None, **slab_options):
    """``n1`` steps on slabs (class ``slabs``, default Slabs) with the given starting cuts and no
    rebalance, then ``n2`` with the rebalance on (threshold 0.05); rank 0 saves the gathered state, the
    migration and rebalance counters, the cuts before and after, and ``measure(sim)``'s entries
    (computed on every rank: it may be collective) to ``path``."""
    from solver import Simulation
    from solver.parallel import Slabs

    lay = (slabs or Slabs)(comm, halo=halo, rebalance_threshold=np.inf,
                           cuts=decomposition_cuts(scene, comm.Get_size(), halo, cuts), **slab_options)
    sim = Simulation(scene, 1.0, layout=lay, progress_interval_s=0)
    cuts_before = lay.decomposition.cuts.copy()
    for _ in range(n1):
        sim.advance()
    migrated_before = lay.migrated
    lay.rebalance_threshold = 0.05
    for _ in range(n2):
        sim.advance()
    g = lay.gather(sim.fluid)
    extra = measure(sim) if measure is not None else {}
    if comm.rank == 0:
        save(path, g, time=sim.time, steps=sim.step, migrated_before_rebalance=migrated_before,
             migrated=lay.migrated, rebalances=lay.rebalances, rebalance_moved=lay.rebalance_moved,
             cuts_before=cuts_before, cuts_after=lay.decomposition.cuts, **extra)


#: unbalanced starting cuts (neighbour cells of 0.042 m) of the long-column scenes: a cut in the front region
#: (x = 0.46 m) that particles cross, and that the rebalance then moves back into the column
SKEWED = {1: None, 2: [0, 11, 24], 3: [0, 5, 11, 24]}


def sleeping_barrier(comm):
    """A barrier whose waiting ranks sleep (MPICH spins in a plain one, stealing the 2 cores)."""
    import time

    req = comm.Ibarrier()
    while not req.Test():
        time.sleep(0.01)


#: the cost of one pair interaction on the last rank relative to the others in the work-balanced run:
#: a deterministic stand-in for the measured seconds (on 3 ranks over 2 cores those are noise).  The
#: last rank, because the first two already sit at the minimum slab width when balanced by count
LAST_RANK_PAIR_COST = 3.0


def metered(Slabs):
    """The slab layout whose "measured work" is its pair interactions, LAST_RANK_PAIR_COST times
    dearer on the last rank (a slow node): balance='work' must then give that rank about
    1/LAST_RANK_PAIR_COST of the particles of the others -- reproducibly, which the wall-clock meter on
    an oversubscribed machine is not."""

    class MeteredWork(Slabs):
        def _compute_seconds(self, sim):
            return 1e-9 * sim.rhs.pairs_evaluated * (LAST_RANK_PAIR_COST if self.rank == self.size - 1 else 1.0)

    return MeteredWork


def run_sizes(a, comm, out, n1, n2, Simulation, Slabs):
    """Each size in ``a.sizes`` on the first ``size`` ranks (the others wait, sleeping), then the serial run."""
    rank = comm.Get_rank()
    runs = [(size, "count") for size in a.sizes] + ([(max(a.sizes), "work")] if a.work_balance else [])
    for size, balance in runs:
        sub = comm.Split(0 if rank < size else 1, rank)
        if rank < size:
            def measure(sim):
                forces = sim.body_forces() if getattr(sim.rhs, "bodies", None) is not None else {}  # collective
                return {"counts": np.array(sub.allgather(sim.fluid.n)),
                        **{f"force_{k}": np.concatenate(v) for k, v in forces.items() if rank == 0}}

            name = f"wide_{size}ranks" + ("_work" if balance == "work" else "")
            run_on_slabs(sub, SCENES[a.scene](), "wide", SKEWED[size], n1, n2, out / f"{name}.npz", measure=measure,
                         slabs=metered(Slabs) if balance == "work" else None, balance=balance)
        sleeping_barrier(comm)  # idle ranks sleep instead of spinning on the 2 cores
        sub.Free()
    if a.serial and rank == 0:
        sim = Simulation(SCENES[a.scene](), 1.0, progress_interval_s=0)
        for _ in range(n1 + n2):
            sim.advance()
        forces = sim.body_forces() if getattr(sim.rhs, "bodies", None) is not None else {}
        save(out / "serial.npz", sim.fluid, time=sim.time, steps=sim.step,
             **{f"force_{k}": np.concatenate(v) for k, v in forces.items()})
    sleeping_barrier(comm)  # MPI_Finalize would spin while rank 0 runs the serial case
    return 0


if __name__ == "__main__":
    sys.exit(main())
