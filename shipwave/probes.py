"""In-run probes: water heights and pressures sampled at the diagnostics cadence into ``probes.csv``.

* ``height`` probe at (x, y): the free-surface elevation by the colour-function
  level set C = 0.5 (docs/pipeline.md; :func:`shipwave.extract.colour.surface_elevation`),
  with the mirror images of the fluid in the tank walls so that a probe near a
  wall sees a full support.
* ``pressure`` probe: on a body (the point within dx of a body element) the
  area-weighted mean wall pressure p_s of the body's elements within one
  element size plus dx/2 of the point -- a pressure sensor is a small patch of the
  wall; elsewhere the Shepard interpolation of the fluid pressure at the point.

Columns: ``time_s`` then ``<name>_height_m`` / ``<name>_pressure_Pa`` in probe order.
Rows are flushed to disk atomically every 50 samples and at the end.
"""
import numpy as np

from solver.io import DiagnosticsWriter


class ProbeRecorder:
    """Callback for :meth:`solver.Simulation.add_callback` that samples the scene's probes."""

    def __init__(self, probes, out_path, walls_cfg, dx):
        self.probes = list(probes)
        self.dx = float(dx)
        self.walls_cfg = walls_cfg
        self.columns = ["time_s"] + [self.column(p) for p in self.probes]
        units = {"time_s": "s", **{self.column(p): ("m" if p.quantity == "height" else "Pa") for p in self.probes}}
        self.writer = DiagnosticsWriter(out_path, self.columns, units=units) if out_path is not None else None
        self.rows = []
        self._element_sets = None

    @staticmethod
    def column(p):
        return f"{p.name}_height_m" if p.quantity == "height" else f"{p.name}_pressure_Pa"

    def __call__(self, sim):
        row = {"time_s": sim.time}
        f = sim.fluid
        V = f.m / f.rho
        h = sim.scene.h
        heights = [p for p in self.probes if p.quantity == "height"]
        if heights:
            from .extract.colour import surface_elevation
            from .extract.images import wall_images

            reach = sim.scene.kernel.support * h
            x_all, v_all = wall_images(f.x, V, self.walls_cfg, reach)
            eta, _ = surface_elevation(np.array([p.position[:2] for p in heights]), x_all, v_all, h,
                                       kernel=sim.scene.kernel.name, dx=self.dx)
            for p, e in zip(heights, eta):
                row[self.column(p)] = float(e)
        pressures = [p for p in self.probes if p.quantity == "pressure"]
        if pressures:
            p_fluid = sim.scene.eos.pressure(f.rho)
            bodies = sim.rhs.bodies
            if bodies is not None:
                sim.rhs.refresh_wall_pressure(f.x, f.v, f.rho, f.m)
            for p in pressures:
                row[self.column(p)] = self._pressure(np.asarray(p.position), f.x, V, p_fluid, h, sim.scene.kernel,
                                                     bodies)
        self.rows.append(row)
        if self.writer is not None:
            self.writer.append(row)
            if len(self.rows) % 50 == 0 or sim.time >= sim.t_end * (1 - 1e-12):
                self.writer.flush()

    def _pressure(self, point, x, V, p_fluid, h, kernel, bodies):
        if bodies is not None:
            e = bodies.elements
            real = e.body >= 0
            d = np.linalg.norm(e.centroid - point, axis=1)
            if np.any(real & (d < self.dx)):
                sel = real & (d < 2.0 * e.half + 0.5 * self.dx)
                return float(np.sum(bodies.p_s[sel] * e.area[sel]) / np.sum(e.area[sel]))
        r2 = np.sum((x - point) ** 2, axis=1)
        near = r2 < (kernel.support * h) ** 2
        w = np.array([kernel.value_exact(float(q), 1.0 / h) for q in r2[near]]) * V[near]
        return float(np.sum(w * p_fluid[near]) / np.sum(w)) if w.sum() > 0 else float("nan")

    def checkpoint_state(self) -> dict:
        """For a checkpoint (solver.checkpoint): the rows so far, flushed to probes.csv."""
        if self.writer is not None:
            self.writer.flush()
        return {"rows": self.rows}

    def resume(self, state: dict) -> None:
        """Continue from a checkpoint: its rows (probes.csv rewritten with them)."""
        self.rows = []
        if self.writer is not None:
            self.writer.resume([])
        for r in state["rows"]:
            self.rows.append(dict(r))
            if self.writer is not None:
                self.writer.append(r)
        if self.writer is not None:
            self.writer.flush()

    def finish(self):
        if self.writer is not None:
            self.writer.flush()
