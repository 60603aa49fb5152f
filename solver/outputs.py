"""Run outputs of :class:`~solver.simulation.Simulation`: snapshots, diagnostics, run.json, console.

``RunOutputs`` writes under ``out_dir``::

    particles.xdmf, snapshots/particles_<step>.h5   particle snapshots (ParaView opens the .xdmf)
    last_good.xdmf, snapshots/last_good_<step>.h5   only after a blow-up: the state before the failing step
    diagnostics.csv                                 the diagnostics time series (one row per interval)
    run.json                                        scene, provenance, counts, wall time, exit status

``NullOutputs`` keeps the diagnostics in memory only (tests, benchmarks).
"""
import sys



class NullOutputs:
    """Keep diagnostics in ``sim.history``; write no file, print nothing."""

    def __init__(self, sim):
        self.sim = sim
        self.last_snapshot_step = None

    def start(self):
        pass

    def diagnostics(self, row):
        self.sim.history.append(row)

    def snapshot(self, step, time, fields, label=None):
        if label is None:
            self.last_snapshot_step = step

    def progress(self, wall_s):
        pass

    def message(self, text):
        pass

    def checkpoint_state(self) -> dict:
        """Where the outputs stand, for a checkpoint (files flushed first so they hold it)."""
        return {"last_snapshot_step": self.last_snapshot_step}

    def resume(self, state: dict) -> None:
        """Continue the outputs from a checkpoint's :meth:`checkpoint_state`."""
        self.last_snapshot_step = state["last_snapshot_step"]

    def finish(self, status, error, wall_time_s):
        return {**_record(self.sim, status, error, wall_time_s), **boundary_records(self.sim)}


class RunOutputs(NullOutputs):
    """Write every output atomically under ``sim.out_dir`` and report progress on the console."""

    def __init__(self, sim):
        from .io import DiagnosticsWriter, RunRecord, SnapshotWriter, provenance

        super().__init__(sim)
        out = sim.out_dir
        out.mkdir(parents=True, exist_ok=True)
        self.snapshots = SnapshotWriter(out, prefix="particles")
        self._last_good_writer = lambda: SnapshotWriter(out, prefix="last_good")
        self.table = DiagnosticsWriter(out / "diagnostics.csv", sim.columns, units=sim.units)
        self.record = RunRecord(out / "run.json", {"provenance": provenance(), "scene": sim.scene.summary(),
                                                   **sim.extra_record})
        self.stream = sim.stream
        self._last_print = -1e300
        self._rows_since_flush = 0

    def start(self):
        self.record.update(status="running", t_end=self.sim.t_end).write()

    def diagnostics(self, row):
        super().diagnostics(row)
        self.table.append(row)
        self._rows_since_flush += 1
        if self._rows_since_flush >= 50:
            self.table.flush()
            self._rows_since_flush = 0

    def snapshot(self, step, time, fields, label=None):
        super().snapshot(step, time, fields, label)
        writer = self.snapshots if label is None else self._last_good_writer()
        writer.write(step, time, fields)
        self.table.flush()

    def progress(self, wall_s):
        sim = self.sim
        if sim.progress_interval_s is None or sim.progress_interval_s <= 0:
            return
        if wall_s - self._last_print < sim.progress_interval_s and sim.time < sim.t_end:
            return
        self._last_print = wall_s
        frac = sim.time / sim.t_end
        eta = wall_s * (1.0 - frac) / frac if frac > 0 else float("nan")
        print(f"step {sim.step:7d}  t = {sim.time:.5g} s ({100 * frac:5.1f} %)  dt = {sim.dt:.3e} s "
              f"[{sim.limiter}]  wall {wall_s:7.1f} s  ETA {eta:7.1f} s", file=self.stream or sys.stdout, flush=True)

    def message(self, text):
        print(text, file=sys.stderr, flush=True)

    def checkpoint_state(self) -> dict:
        self.table.flush()
        sw = self.snapshots
        return {**super().checkpoint_state(), "diagnostics_rows": self.table.rows,
                "snapshots": [[e.step, e.time, e.path.name] for e in sw.snapshots],
                "layouts": {str(k): [n, [[f, str(dt), c] for f, dt, c in fields]] for k, (n, fields) in sw._layouts.items()}}

    def resume(self, state: dict) -> None:
        """The diagnostics table continues from the checkpoint's rows (later rows dropped; a deleted
        diagnostics.csv, e.g. by a workflow manager after a failed job, is rewritten); the snapshot
        index lists the snapshots up to it, and later snapshot files are removed (the continued run
        writes them again)."""
        import numpy as np

        from .io import SnapshotEntry

        super().resume(state)
        self.table.resume(state["diagnostics_rows"])
        self.table.flush()
        sw = self.snapshots
        sw.snapshots[:] = [SnapshotEntry(int(s), float(t), sw.snapshot_dir / name) for s, t, name in state["snapshots"]]
        sw._layouts = {int(k): (n, [(f, np.dtype(dt), c) for f, dt, c in fields])
                       for k, (n, fields) in state["layouts"].items()}
        listed = {e.path.name for e in sw.snapshots}
        last = max((e.step for e in sw.snapshots), default=-1)
        for p in sw.snapshot_dir.glob(f"{sw.prefix}_*.h5"):
            stem = p.stem[len(sw.prefix) + 1:]
            if p.name not in listed and stem.isdigit() and int(stem) > last:
                p.unlink(missing_ok=True)

    def finish(self, status, error, wall_time_s):
        self.table.flush()
        rec = {**_record(self.sim, status, error, wall_time_s), **boundary_records(self.sim)}
        self.record.update(**rec).write()
        return rec


def boundary_records(sim) -> dict:
    """The boundaries' run.json entries (:meth:`~solver.boundaries.protocol.Boundary.record`), each under
    its boundary's name; a boundary with none adds no key (collective in a distributed run)."""
    out = {}
    for b in sim.boundaries:
        rec = b.record(sim)
        if rec:
            out[b.name] = rec
    return out


def _record(sim, status, error, wall_time_s):
    rhs = sim.rhs
    return {
        "status": status,
        "error": error,
        "t_end": sim.t_end,
        "time_reached": sim.time,
        "steps": sim.step,
        "rhs_evaluations": sim.step * sim.integrator.stages,
        "neighbour_rebuilds": sim.rebuilds,
        "wall_corrections": sim.wall_corrections,
        "n_particles": int(sim.fluid.n),
        "n_ghost": int(rhs.n_ghost),
        "pair_interactions": int(rhs.pairs_evaluated),
        "wall_time_s": wall_time_s,
        "memory_bytes_per_particle": rhs.memory_bytes() / max(1, sim.fluid.n) if rhs.table is not None else None,
    }
