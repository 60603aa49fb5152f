"""The open channel as a boundary of a run: buffer rows in the right-hand side, count changes at
rebuilds, the stage clock, damping and the outflow's upkeep after a step, and its diagnostics.

Rows: the inflow and outflow buffer particles (and their mirror ghosts at the bed and side walls)
follow the fluid rows and the fluid's ghosts.  Like the ghosts they are sources for the fluid's sums
and never destinations; at every stage they get their imposed state at the stage time
(:class:`~.channel.OpenBoundaries`), and the Gravity term's x slot carries the frame acceleration
:math:`\\dot U_\\infty(t)` of the start-up ramp (a uniform body force, so it is the effective gravity of
the accelerating frame).

Per step: at a rebuild -- and only then, so tables and RK buffers stay consistent -- the particle-count
changes of :meth:`~.channel.OpenBoundaries.update` (outlet crossing, inlet crossing, new inflow planes,
deletions); each RK stage at its own time (t, t + dt/2, t + dt/2, t + dt); after the step the damping
zones, then the outflow buffer's update (a free outflow extrapolates the fluid's state into its rows,
:mod:`.outflow`).

In a distributed run every rank keeps the *same* buffers (their state is a function of time only) and
adds all buffer rows after its own, so a fluid particle sees every buffer row within R whatever rank it
lives on; the open-boundary state does its few collectives through the run's layout
(:class:`~.channel.OpenBoundaries`).  A scene without open boundaries never reaches this code.
"""
import numpy as np

from ..boundaries import MirrorWalls
from ..boundaries.protocol import Boundary
from ..terms import Gravity
from . import diagnostics as open_diag

BUFFER = 2  #: ``kind`` code of buffer (imposed) particles in snapshots


def _gravity_slot(pair_terms, body_terms, constants):
    """Index of the Gravity term's x component in the parameter vector (as RightHandSide lays it out)."""
    off = sum(len(t.param_values(constants)) for t in pair_terms)
    for t in body_terms:
        if isinstance(t, Gravity):
            return off
        off += len(t.param_values(constants))
    return None


class OpenChannelBoundary(Boundary):
    """Inflow and outflow buffers and damping zones of ``open`` (:class:`~.channel.OpenBoundaries`).

    ``walls`` are the scene's mirror walls: the buffer rows get their own ghosts there."""

    name = "open_channel"
    ADDS_ROWS = True
    CHECKPOINT_STATE = ("open", "flux", "n_damped")
    #: under MPI each rank counts the buffer events it saw; the run's totals are the sums over the ranks
    RANK_SUMS = (("open", "totals"), ("open", "mass_in"), ("open", "mass_out"))
    columns = open_diag.COLUMNS
    units = open_diag.UNITS

    def __init__(self, open_boundaries, walls=None):
        self.open = open_boundaries
        self.buffer_walls = MirrorWalls(walls.planes, walls.g) if walls is not None else None
        self.flux = open_diag.FluxMeter()
        self.n_damped = 0
        self.n_buffer = 0
        self.n_buffer_ghost = 0
        self.first = 0
        self._buf_build = np.zeros((0, 3))
        self._g_slot = None
        self._g_x = 0.0
        self.gravity = np.asarray(walls.g if walls is not None else (0.0, 0.0, -9.81), float)

    def bind(self, rhs) -> None:
        """Find the Gravity term's slot in ``rhs``'s parameters (the ramp's frame acceleration goes there)."""
        self._g_slot = _gravity_slot(rhs.pair_terms, rhs.body_terms, rhs.constants)
        if self._g_slot is None and self.open.stream.ramp_time > 0.0:
            raise ValueError("an open channel with a start-up ramp needs a Gravity body term: the frame "
                             "acceleration is applied through its x component")
        self._g_x = rhs.params[self._g_slot] if self._g_slot is not None else 0.0
        if self._g_slot is not None:
            self.gravity = rhs.params[self._g_slot:self._g_slot + 3].copy()

    # ------------------------------------------------------------------ rows of the right-hand side
    def select_rows(self, x_fluid, first, reach) -> int:
        """The buffer rows and their mirror ghosts at ``open.time``, from row ``first`` on."""
        xb, _, _, _ = self.open.imposed_state()
        self._buf_build = xb  # buffer positions at the build (displacement)
        self.first = first
        self.n_buffer = xb.shape[0]
        self.n_buffer_ghost = 0
        if self.buffer_walls is not None:
            self.n_buffer_ghost = self.buffer_walls.select(xb, reach)
            self.buffer_walls.parent += first  # parents are rows of the buffer block
        return self.n_buffer + self.n_buffer_ghost

    def displacement(self, rhs) -> float:
        if not self.n_buffer:
            return 0.0
        xb, _, _, _ = self.open.imposed_state()
        return float(np.sqrt(((xb - self._buf_build) ** 2).sum(axis=1).max()))

    def imposed_sources(self):
        """The buffers' particles at ``open.time``: ``(x, V)`` (the fluid's neighbours, not fluid)."""
        x, _, rho, m = self.open.imposed_state()
        return x, m / rho

    def load_rows(self, rhs) -> None:
        """The buffer rows' imposed state at ``open.time`` and their ghosts, and the ramp's frame
        acceleration in the Gravity term."""
        op = self.open
        t = op.time
        if self._g_slot is not None:  # frame acceleration of the ramp as effective gravity
            rhs.params[self._g_slot] = self._g_x + op.stream.acceleration(t)
        if self.n_buffer == 0:
            return
        b0 = self.first
        b1 = b0 + self.n_buffer
        xb, vb, rb, mb = op.imposed_state(t)
        rhs.x[b0:b1] = xb
        rhs.v[b0:b1] = vb
        rhs.rho[b0:b1] = rb
        rhs.eos.pressure(rb, rhs.p[b0:b1])
        np.divide(mb, rb, out=rhs.V[b0:b1])
        rhs.grad[b0:b1] = op.imposed_gradient(self.gravity)
        if self.buffer_walls is not None and self.n_buffer_ghost:
            self.buffer_walls.update(b1, rhs.eos.c0, rhs.eos.rho0, rhs.x, rhs.v, rhs.rho, rhs.p, rhs.V)
            if rhs.needs_gradient:
                self.buffer_walls.update_gradient(b1, rhs.eos.c0, rhs.rho, rhs.grad)

    # ------------------------------------------------------------------ the time loop
    def start(self, sim) -> None:
        """The initial fluid past the outlet moves into the outflow buffer (this process's part)."""
        self.open.layout = sim.layout
        sim.timers["open_boundaries"] = 0.0
        sim.fluid = self.open.start_fluid(sim.fluid)

    def at_time(self, t: float) -> None:
        self.open.time = t

    def at_rebuild(self, sim) -> None:
        import time as wallclock

        t0 = wallclock.perf_counter()
        self.open.time = sim.time
        sim.fluid = self.open.update(sim.fluid)
        sim.timers["open_boundaries"] += wallclock.perf_counter() - t0

    def after_step(self, sim, dt: float) -> None:
        self.open.time = sim.time
        self.n_damped = self.open.damp(sim.fluid, dt)
        self.open.after_step(sim.fluid)

    def totals(self):
        """(counters, masses, buffers, stream: what :class:`~.diagnostics.FluxMeter` reads; the damped
        count) of the whole run: this process's, summed over the ranks in a distributed run (collective)."""
        return self.open.reduced(self.n_damped)

    def measure(self, sim) -> dict:
        state, n_damped = self.totals()
        return self.flux.row(state, sim.time, n_damped)

    def fields(self, sim, out) -> dict:
        """The fluid (kind 0) followed by the buffer particles (kind 2) at the current time."""
        xb, vb, rb, _ = self.open.imposed_state(sim.time)
        nb = xb.shape[0]
        return {
            "position": np.concatenate((out["position"], xb)),
            "velocity": np.concatenate((out["velocity"], vb)),
            "density": np.concatenate((out["density"], rb)),
            "pressure": np.concatenate((out["pressure"], sim.scene.eos.pressure(rb))),
            "id": np.concatenate((out["id"], self.open.all_ids())),
            "kind": np.concatenate((out["kind"], np.full(nb, BUFFER, dtype=np.int8))),
        }

    def record(self, sim) -> dict:
        """Open-boundary totals for run.json and reports (collective)."""
        o, _ = self.totals()
        return {**o.totals, "mass_in": o.mass_in, "mass_out": o.mass_out, "n_inflow_buffer": o.inflow.n,
                "n_outflow_buffer": o.outflow.n, "inflow_planes": _one_or_all(self.open.n_planes),
                "outflow_mode": o.outflow.mode}


def _one_or_all(values):
    """A list of one value per inlet lattice as that value when there is one lattice (run.json's form)."""
    return values[0] if len(values) == 1 else list(values)


__all__ = ["OpenChannelBoundary", "BUFFER"]
