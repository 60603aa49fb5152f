"""Two-band contract driver, run under ``mpiexec -n R``: the contract dam break laid out in two bands, on R
ranks, with its band diagnostics and per-band pair counts.

    mpiexec -n R python tests/mpi/two_band_run.py --out DIR --steps N1 N2 [--cuts c0 .. cR] [--modes wide narrow]
    mpiexec -n 1 python tests/mpi/two_band_run.py --out DIR --steps N1 N2 --modes --serial

As ``contract_run.py``: each mode runs N1 steps with the unbalanced ``--cuts`` and rebalancing off
(particles migrate across them), then N2 steps with rebalancing on; rank 0 writes ``DIR/<mode>.npz``
(the state by id, migration and rebalance counts, and the band diagnostics of the end state: the
columns ``n_fine``, ``n_coarse``, ``n_coarse_near_surface`` and the run's pair evaluations per band);
``--serial`` writes the plain serial ``Simulation``'s ``DIR/serial.npz``.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parents[1]))

from contract_run import run_on_slabs, save  # noqa: E402

#: the fine band: 4 layers of dx = 0.01 m (one kernel support, 3h = 0.0399 m) under the column's top,
#: 1.5 dx below: 800 fine and 495 coarse particles
MULTI_RESOLUTION = {"band_depth": 0.04, "ratio": 1.5}


def two_band_scene():
    from shipwave.config import load_scene
    from shipwave.scenes import build_scene

    return build_scene(load_scene(HERE / "dam_break_long.yaml", overrides={"multi_resolution": MULTI_RESOLUTION}))


def bands(sim) -> dict:
    """The band diagnostics of the current state and the run's pair evaluations per band (collective)."""
    b = sim.boundary("multi_resolution")
    row = b.measure(sim)
    pairs = b.record(sim)["pair_evaluations_run_total"]
    return {**{k: np.array(v) for k, v in row.items()},
            "pairs_fine": np.array(pairs["fine"]), "pairs_coarse": np.array(pairs["coarse"]),
            "pair_interactions": np.array(int(sim.layout.sum(np.array([sim.rhs.pairs_evaluated]))[0]))}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--steps", type=int, nargs=2, default=(40, 12))
    ap.add_argument("--cuts", type=int, nargs="*", default=None)
    ap.add_argument("--modes", nargs="*", default=["wide"])
    ap.add_argument("--serial", action="store_true")
    a = ap.parse_args(argv)
    from solver import Simulation
    from solver.parallel.comm import world

    comm = world()
    out = Path(a.out)
    n1, n2 = a.steps
    if a.serial and comm.rank == 0:
        sim = Simulation(two_band_scene(), 1.0, progress_interval_s=0)
        for _ in range(n1 + n2):
            sim.advance()
        save(out / "serial.npz", sim.fluid, time=sim.time, steps=sim.step, **bands(sim))
    for mode in a.modes:
        run_on_slabs(comm, two_band_scene(), mode, a.cuts, n1, n2, out / f"{mode}.npz", measure=bands)
    return 0


if __name__ == "__main__":
    sys.exit(main())
