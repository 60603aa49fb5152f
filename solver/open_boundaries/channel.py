"""The open-boundary state of one run: both buffers, the damping zone, the id allocator and the
flux bookkeeping, and the imposed rows they give the right-hand side at any stage time.

The outflow buffer is the class of the channel's ``outflow_mode`` (:mod:`.outflow`:
``hydrostatic`` imposes the still-water state of the inflow depth, ``free`` extrapolates
the state of the fluid crossing the outlet)."""
from dataclasses import dataclass

import numpy as np

from ..layout import SingleProcess
from ..particles import pack, unpack
from .buffers import InflowBuffer, InletLattice, buffer_planes
from .counts import IdAllocator, apply_count_changes, take_rows
from .damping import DampingZone
from .outflow import MODES, make_outflow
from .stream import RampedStream


@dataclass(frozen=True)
class CoarseBand:
    """The coarse lattice of a two-band channel (``multi_resolution:``): below ``z_interface`` [m] the
    particles sit at ``spacing`` = (s_x, s_y, s_z) [m] instead of dx, on the lattice from
    (x_in, y_lo, z_bed); above it the fine band at dx reaches the still-water level."""

    z_interface: float
    spacing: tuple


@dataclass(frozen=True)
class OpenChannel:
    """Geometry and stream of an open channel along +x (SI units; the scene's description of it).

    x_in, x_out : inlet and outlet planes [m] (the fluid lives in between).
    z_bed, depth : bed level and inflow depth [m]; the still-water level is ``z_bed + depth``.
    y_lo, y_hi : the channel's lateral extent [m] (the inflow lattice fills it).
    stream : the imposed stream U(t).
    outflow_length : outflow buffer length [m]; None = the support radius plus skin plus dx.
    damping : the damping zone or None.
    outflow_mode : ``"hydrostatic"`` (the still-water state of the inflow depth, moving with U) or
        ``"free"`` (the crossing fluid's state extrapolated through mirrored nodes); :mod:`.outflow`.
    lateral_damping : :class:`~.damping.LateralDampingZone` strips along the side walls (may be empty).
    coarse_band : :class:`CoarseBand` of a two-band channel, or None (one lattice of spacing dx).
    """

    x_in: float
    x_out: float
    z_bed: float
    depth: float
    y_lo: float
    y_hi: float
    stream: RampedStream
    outflow_length: float = None
    damping: DampingZone = None
    outflow_mode: str = "hydrostatic"
    lateral_damping: tuple = ()
    coarse_band: CoarseBand = None

    def __post_init__(self):
        if self.outflow_mode not in MODES:
            raise ValueError(f"unknown outflow mode {self.outflow_mode!r}; choose one of {', '.join(MODES)}")
        if not self.x_out > self.x_in:
            raise ValueError(f"outflow position {self.x_out} m must be downstream of the inflow position {self.x_in} m")
        if not self.depth > 0.0:
            raise ValueError(f"inflow depth must be > 0 m (got {self.depth})")

    @property
    def z_surface(self) -> float:
        return self.z_bed + self.depth

    def inlet_lattices(self, dx, radius, skin) -> list:
        """The inflow buffer's lattices (:class:`~.buffers.InletLattice`): the section at dx, or in a
        two-band channel the fine band at dx above the interface and the coarse lattice below; each
        keeps the planes its own spacing needs for the inlet fluid's support ``radius`` + ``skin`` [m]."""
        y = lattice_coordinates(self.y_lo, self.y_hi, dx)
        cb = self.coarse_band
        z_fine_lo = self.z_bed if cb is None else cb.z_interface
        lattices = [InletLattice(dx, y, lattice_coordinates(z_fine_lo, self.z_surface, dx),
                                 buffer_planes(radius, skin, dx))]
        if cb is not None:
            sx, sy, sz = cb.spacing
            lattices.append(InletLattice(cb.spacing, lattice_coordinates(self.y_lo, self.y_hi, sy),
                                         lattice_coordinates(self.z_bed, cb.z_interface, sz),
                                         buffer_planes(radius, skin, sx)))
        for lat in lattices:
            if lat.plane_size == 0:
                raise ValueError(f"the inlet section (width {self.y_hi - self.y_lo:g} m, depth {self.depth:g} m) "
                                 f"holds no lattice point at spacing {lat.spacing} m")
        return lattices


def lattice_coordinates(lo, hi, dx):
    """Lattice coordinates lo + dx (k + 1/2) inside [lo, hi] (as :func:`solver.particles.lattice_block`)."""
    n = int(np.floor((hi - lo) / dx + 1e-9))
    return lo + dx * (0.5 + np.arange(n))


class OpenBoundaries:
    """Mutable open-boundary state of a run.

    ``time`` is the stage time the imposed rows are evaluated at (set by the time loop);
    ``update(fluid)`` applies all particle-count changes at a rebuild and returns the new fluid.

    ``layout`` is the run's (:mod:`solver.layout`).  In a distributed run every rank holds the same
    buffers, and keeping the replicas identical needs one collective at each rebuild: every rank converts
    the same crossed inflow particles and creates the same planes with the same ids, and only the rank
    whose slab holds a converted particle keeps it as fluid; the fluid past the outlet leaves its owner,
    and the rows of every rank (rank order) join every rank's outflow buffer.  Counters are kept per rank
    so that their sum over the ranks is the serial run's (:meth:`reduced`): each rank counts the fluid it
    converted or removed, and the events of the replicated buffers (planes created, rows expired) are
    counted by rank 0 only.
    """

    COUNTERS = ("created", "deleted", "entered", "left", "backflow")
    #: the mutable state a checkpoint holds (solver.checkpoint); the channel, stream and zones are fixed
    CHECKPOINT_STATE = ("time", "totals", "mass_in", "mass_out", "last_update", "ids", "inflow", "outflow")

    def __init__(self, channel: OpenChannel, dx, radius, skin, rho0, c0, g_abs, first_id, id_stride=1,
                 gravity=None, kernel=None, h=None):
        self.channel = channel
        self.stream = channel.stream
        self.dx = float(dx)
        self.rho0, self.c0, self.g_abs = float(rho0), float(c0), float(g_abs)
        self.ids = IdAllocator(first_id, id_stride)
        ch = channel
        self.inflow = InflowBuffer(ch.x_in, ch.inlet_lattices(dx, radius, skin), ch.z_surface, rho0, c0, g_abs,
                                   self.ids)
        self.n_planes = [lat.n_planes for lat in self.inflow.lattices]
        self.length = self.inflow.length  # inflow buffer length L_b [m]
        out_len = ch.outflow_length if ch.outflow_length is not None else radius + skin + dx
        gravity = (0.0, 0.0, -self.g_abs) if gravity is None else gravity
        if ch.outflow_mode == "free" and (kernel is None or h is None):
            raise ValueError("a free outflow extrapolates with the kernel: give kernel and h")
        self.outflow = make_outflow(ch.outflow_mode, ch.x_out, out_len, z_surface=ch.z_surface, rho0=rho0, c0=c0,
                                    gravity=gravity, stream=self.stream, radius=radius,
                                    kernel_value=None if kernel is None else kernel.value, h=h)
        self.damping = ch.damping
        self.lateral_damping = tuple(ch.lateral_damping)
        self.time = 0.0
        self.totals = {k: 0 for k in self.COUNTERS}
        self.mass_in = 0.0  # kg entered the fluid through the inlet (buffer -> fluid)
        self.mass_out = 0.0  # kg left the fluid through the outlet (fluid -> outflow buffer) or back upstream
        self.last_update = {k: 0 for k in self.COUNTERS}
        self.layout = SingleProcess()

    @property
    def layout(self):
        return self._layout

    @layout.setter
    def layout(self, layout):
        self._layout = layout
        self.outflow.layout = layout

    # ------------------------------------------------------------------ kinematics
    def displacement(self, t=None) -> float:
        return self.stream.displacement(self.time if t is None else t)

    def velocity(self, t=None) -> float:
        return self.stream.velocity(self.time if t is None else t)

    @property
    def n_imposed(self) -> int:
        return self.inflow.n + self.outflow.n

    def start_fluid(self, fluid):
        """Initial fluid outside [x_in - L_b, x_out) is moved into the buffers' bookkeeping: particles
        downstream of the outlet become outflow particles, those upstream of the inflow buffer are
        dropped (the inflow buffer already fills its slab); a free outflow then takes its first
        extrapolated state."""
        fluid = self.update(fluid, count=False)
        self.outflow.after_step(fluid, self.time)
        return fluid

    # ------------------------------------------------------------------ count changes
    def update(self, fluid, count=True):
        """All particle-count changes at a rebuild (between steps) at ``self.time``; returns the new fluid.

        Order: fluid past the outlet -> outflow buffer; fluid upstream of the inflow buffer
        (backflow) -> deleted; inflow particles past the inlet -> fluid; new inflow planes;
        expired outflow particles deleted."""
        S = self.displacement()
        U = self.velocity()
        ch = self.channel
        x = fluid.x[:, 0]
        out = x >= ch.x_out
        back = x < ch.x_in - self.length
        self._admit_crossed(fluid, out)
        entered = self._keep_entered(self.inflow.take_crossed(S, U))
        created = self._counted_here(self.inflow.create(S, self.ids))
        deleted = self._counted_here(self.outflow.expire(self.time)[0])
        new = apply_count_changes(fluid, out | back, entered)
        step = {"created": created, "deleted": deleted + int(back.sum()), "entered": entered.n,
                "left": int(out.sum()), "backflow": int(back.sum())}
        if count:
            for k, v in step.items():
                self.totals[k] += v
            self.mass_in += float(entered.m.sum())
            self.mass_out += float(fluid.m[out].sum() + fluid.m[back].sum())
        self.last_update = step
        return new

    def _admit_crossed(self, fluid, out) -> None:
        """The fluid rows ``out`` (past the outlet) of every rank, in rank order, become outflow rows."""
        crossed = unpack(self.layout.allgather_rows(pack(fluid, np.nonzero(out)[0])))
        if crossed.n:
            self.outflow.admit_rows(crossed.x, crossed.v, crossed.rho, crossed.m, crossed.id, self.time)

    def _keep_entered(self, entered):
        """Of the inflow particles every rank converted alike, those in this rank's part of the domain."""
        return take_rows(entered, self.layout.owns(entered.x[:, 0]))

    def _counted_here(self, n: int) -> int:
        """The count of an event of the replicated buffers (planes created, rows expired): once, on rank 0."""
        return n if self.layout.root else 0

    def reduced(self, n_damped=0):
        """(counters, masses, buffers and stream as :class:`~.diagnostics.FluxMeter` reads them, summed
        over the ranks; the damped particle count summed alike) -- collective in a distributed run."""
        keys = self.COUNTERS
        s = self.layout.sum(np.array([*(self.totals[k] for k in keys), self.mass_in, self.mass_out, n_damped],
                                     dtype=np.float64))
        return ReducedOpenState(self, {k: int(round(s[i])) for i, k in enumerate(keys)}, s[len(keys)],
                                s[len(keys) + 1]), int(round(s[-1]))

    # ------------------------------------------------------------------ imposed rows
    def imposed_state(self, t=None):
        """Positions, velocities, densities, masses of the imposed rows (inflow then outflow) at time t."""
        t = self.time if t is None else t
        S = self.displacement(t)
        U = self.velocity(t)
        xi = self.inflow.xi.copy()
        xi[:, 0] += S
        vi = np.zeros_like(xi)
        vi[:, 0] = U
        xo, vo = self.outflow.state(t)
        return (np.concatenate((xi, xo)), np.concatenate((vi, vo)), np.concatenate((self.inflow.rho, self.outflow.rho)),
                np.concatenate((self.inflow.m, self.outflow.m)))

    def imposed_gradient(self, gravity) -> np.ndarray:
        """Renormalised density gradient of the hydrostatic buffer field, rho0 g / c0^2 [kg/m^4]."""
        return self.rho0 * np.asarray(gravity, float) / self.c0**2

    def damp(self, fluid, dt) -> int:
        """The damping zones' relaxation for one step (after it), towards U at ``self.time``: the zone
        before the outlet, then the lateral strips; returns the particle count over the zones."""
        U = self.velocity()
        n = 0 if self.damping is None else self.damping.apply(fluid, dt, U)
        for zone in self.lateral_damping:
            n += zone.apply(fluid, dt, U)
        return n

    def after_step(self, fluid) -> int:
        """The outflow buffer's update after a step at ``self.time`` (a free outflow extrapolates the
        fluid's state; the hydrostatic one has nothing to do); returns the rows left unchanged."""
        return self.outflow.after_step(fluid, self.time)

    def all_ids(self) -> np.ndarray:
        return np.concatenate((self.inflow.id, self.outflow.id))


class ReducedOpenState:
    """What :class:`~.diagnostics.FluxMeter` reads, with the counters and masses summed over the ranks."""

    def __init__(self, replica, totals, mass_in, mass_out):
        self.inflow, self.outflow = replica.inflow, replica.outflow  # the same on every rank
        self.velocity = replica.velocity
        self.totals, self.mass_in, self.mass_out = totals, mass_in, mass_out


__all__ = ["OpenChannel", "CoarseBand", "OpenBoundaries", "DampingZone", "RampedStream", "take_rows"]
