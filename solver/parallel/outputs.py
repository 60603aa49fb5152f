"""Outputs of a distributed run: rank 0 writes the serial run's files, the other ranks write nothing.

The solver's own writers (:mod:`solver.outputs`) are used unchanged on rank 0;
the snapshot fields arrive already gathered (:meth:`.slabs.Slabs.gather`).
Gathering to one writer keeps the outputs identical to a serial run (one
HDF5 file per snapshot, one XDMF index, particles ordered by id) and needs no
parallel HDF5 (the PyPI h5py has none); its cost is one gather of the state
per snapshot, small next to the steps between snapshots at the sizes this
machine runs (see docs/performance.md for when per-rank files would be needed).
"""
from ..outputs import _record, boundary_records


class RankOutputs:
    """Wrap rank 0's writer (``RunOutputs`` or ``NullOutputs``) or another rank's ``NullOutputs``."""

    def __init__(self, sim, inner):
        self.sim = sim
        self.inner = inner

    @property
    def last_snapshot_step(self):
        return self.inner.last_snapshot_step

    def start(self):
        self.inner.start()

    def diagnostics(self, row):
        self.inner.diagnostics(row)

    def snapshot(self, step, time, fields, label=None):
        self.inner.snapshot(step, time, fields, label)  # fields is None off rank 0, whose writer ignores it

    def checkpoint_state(self):
        return self.inner.checkpoint_state()

    def resume(self, state):
        self.inner.resume(state)

    def progress(self, wall_s):
        if self.sim.root:
            self.inner.progress(wall_s)

    def message(self, text):
        if self.sim.root:
            self.inner.message(text)

    def finish(self, status, error, wall_time_s):
        """Global counts (collective), then rank 0 writes run.json; returns the record on every rank."""
        import numpy as np

        sim = self.sim
        rhs = sim.rhs
        par = sim.layout.record(sim)
        tot = sim.layout.sum(np.array([sim.fluid.n, rhs.n_ghost_owned, rhs.pairs_evaluated,
                                                sim.wall_corrections, rhs.memory_bytes() if rhs.table is not None else 0]))
        rec = _record(sim, status, error, wall_time_s)
        n = max(1, int(tot[0]))
        rec.update(n_particles=int(tot[0]), n_ghost=int(tot[1]), pair_interactions=int(tot[2]),
                   wall_corrections=int(tot[3]), memory_bytes_per_particle=float(tot[4]) / n, parallel=par)
        rec.update(boundary_records(sim))
        if sim.root and hasattr(self.inner, "record"):
            self.inner.table.flush()
            self.inner.record.update(**rec).write()
        return rec
