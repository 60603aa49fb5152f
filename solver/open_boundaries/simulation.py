"""The time loop of an open channel: :class:`~solver.simulation.Simulation` plus the buffers' upkeep.

Per step: at a rebuild -- and only then, so tables and RK
buffers stay consistent -- the particle-count changes of
:meth:`~.channel.OpenBoundaries.update` (outlet crossing, inlet crossing, new
inflow planes, deletions), then the usual sort and rebuild; RK4 with the
imposed rows at each stage time (:class:`~.integrators.OpenRK4`); after the
step the damping zone, then the outflow buffer's update (a free outflow extrapolates the
fluid's state into its rows, :mod:`.outflow`).  A scene without open boundaries never reaches this code.
"""
import math

import numpy as np

from ..particles import FLUID
from ..simulation import Simulation
from . import diagnostics as open_diag
from .integrator import OpenRK4

BUFFER = 2  #: ``kind`` code of buffer (imposed) particles in snapshots


class OpenChannelSimulation(Simulation):
    """Advance an :class:`~.scene.OpenChannelScene` (same parameters as ``Simulation``)."""

    CHECKPOINT_STATE = Simulation.CHECKPOINT_STATE + ("open", "flux", "n_damped")
    #: under MPI each rank counts the buffer events it saw; the run's totals are the sums over the ranks
    RANK_SUMS = Simulation.RANK_SUMS + (("open", "totals"), ("open", "mass_in"), ("open", "mass_out"))

    def __init__(self, scene, t_end, **kwargs):
        super().__init__(scene, t_end, **kwargs)
        self.open = self.rhs.open
        self.integrator = OpenRK4(self.open)
        self.fluid = self.open.start_fluid(self.fluid)
        self.flux = open_diag.FluxMeter()
        self.n_damped = 0
        self.timers["open_boundaries"] = 0.0

    def _sort_by_cell(self) -> None:
        """At a rebuild at a step start: the particle-count changes, then the sort by cell."""
        import time as wallclock

        t0 = wallclock.perf_counter()
        self.open.time = self.time
        self.fluid = self.open.update(self.fluid)
        self.timers["open_boundaries"] += wallclock.perf_counter() - t0
        super()._sort_by_cell()

    def advance(self, dt_max: float = math.inf) -> float:
        self.open.time = self.time
        self.integrator.t0 = self.time
        dt = super().advance(dt_max)
        self.open.time = self.time
        self.n_damped = self.open.damp(self.fluid, dt)
        self.open.after_step(self.fluid)
        return dt

    def _open_totals(self):
        """(state with ``totals``, ``mass_in``, ``mass_out``, ``inflow``, ``outflow``, ``velocity``; damped
        particle count) of the whole run -- here this process's; a distributed run sums its ranks'."""
        return self.open, self.n_damped

    def _measure(self) -> dict:
        row = super()._measure()
        state, n_damped = self._open_totals()
        row.update(self.flux.row(state, self.time, n_damped))
        return row

    @property
    def columns(self):
        return super().columns + open_diag.COLUMNS

    @property
    def units(self):
        return {**super().units, **open_diag.UNITS}

    def _fields(self, fluid=None) -> dict:
        """Snapshots hold the fluid (kind 0) followed by the buffer particles (kind 2) at the current time."""
        out = super()._fields(fluid)
        if fluid is not None or out is None:  # the last-good state (no buffers kept), or not the writing rank
            return out
        xb, vb, rb, _ = self.open.imposed_state(self.time)
        nb = xb.shape[0]
        return {
            "position": np.concatenate((out["position"], xb)),
            "velocity": np.concatenate((out["velocity"], vb)),
            "density": np.concatenate((out["density"], rb)),
            "pressure": np.concatenate((out["pressure"], self.scene.eos.pressure(rb))),
            "id": np.concatenate((out["id"], self.open.all_ids())),
            "kind": np.concatenate((out["kind"], np.full(nb, BUFFER, dtype=np.int8))),
        }

    def record(self) -> dict:
        """Open-boundary totals for run.json and reports."""
        o, _ = self._open_totals()
        return {**o.totals, "mass_in": o.mass_in, "mass_out": o.mass_out, "n_inflow_buffer": o.inflow.n,
                "n_outflow_buffer": o.outflow.n, "inflow_planes": self.open.n_planes,
                "outflow_mode": o.outflow.mode}


__all__ = ["OpenChannelSimulation", "BUFFER", "FLUID"]
