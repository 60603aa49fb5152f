"""An open channel on slabs along x: the buffers replicated on every rank, the fluid owned by slab.

The imposed rows are cheap (a few planes of the inlet and outlet sections) and
their state is a function of time only, so every rank keeps the *same*
:class:`~solver.open_boundaries.channel.OpenBoundaries` and adds all buffer rows
(and their mirror ghosts) as sources after its own rows: a fluid particle sees
every buffer row within R whatever rank it lives on, and no buffer row is ever
in a halo, so none is counted twice.  Keeping the replicas identical needs one
collective at each rebuild (where the serial run changes particle counts):

* inflow: every rank converts the same crossed buffer particles and creates the
  same new planes with the same ids (same allocator, same state); only the
  rank whose slab holds a converted particle keeps it as fluid;
* outflow: the fluid past the outlet leaves its owner's fluid, and the rows of
  every rank are gathered (rank order) into every rank's outflow buffer.

Counters are kept per rank so that their sum over ranks is the serial run's:
each rank counts the fluid it converted or removed; the replicated events
(planes created, buffer particles expired) are counted by rank 0 only.  The
``free`` outflow extrapolates the fluid next to the outlet into its rows after
every step: each rank adds its owned fluid's contributions to the mirror nodes'
Shepard sums, one ``Allreduce`` adds them up, and every replica divides the
same totals (:class:`DistributedFreeOutflow`).

Ranks then migrate and rebalance exactly as for a closed scene: the decomposition
upkeep in :class:`~.simulation.DistributedSimulation` runs right after the count
changes, so a load that the inflow and outflow shift is rebalanced there.
"""
import numpy as np

from ..open_boundaries import OpenChannelSimulation
from ..open_boundaries.channel import OpenBoundaries
from ..open_boundaries.counts import take_rows
from ..open_boundaries.outflow import FreeOutflow
from ..open_boundaries.rhs import OpenRightHandSide
from .adopt import adopted
from .comm import allgather_rows, allreduce_sum
from .migration import pack, unpack
from .rhs import DistributedRightHandSide
from .simulation import DistributedSimulation

class DistributedOpenBoundaries(OpenBoundaries):
    """The open-boundary state of one rank (see the module docstring); build with :meth:`adopt`."""

    @classmethod
    def adopt(cls, serial: OpenBoundaries, comm, rhs) -> "DistributedOpenBoundaries":
        """The replica of ``serial`` on this rank; ``rhs.decomposition`` says which slab is whose."""
        self = adopted(cls, serial)
        self.comm = comm
        self.rank = comm.Get_rank()
        self._rhs = rhs
        if isinstance(serial.outflow, FreeOutflow):
            self.outflow = DistributedFreeOutflow.adopt(serial.outflow, comm)
        return self

    def _admit_crossed(self, fluid, out) -> None:
        """Every rank's rows past the outlet (rank order) join every rank's outflow buffer (collective)."""
        crossed = unpack(allgather_rows(self.comm, pack(fluid, np.nonzero(out)[0])))
        if crossed.n:
            self.outflow.admit_rows(crossed.x, crossed.v, crossed.rho, crossed.m, crossed.id, self.time)

    def _keep_entered(self, entered):
        """Of the particles every rank converted alike, those in this rank's slab."""
        return take_rows(entered, self._rhs.decomposition.owner_of(entered.x[:, 0]) == self.rank)

    def _counted_here(self, n: int) -> int:
        return n if self.rank == 0 else 0  # the same event on every rank: counted once

    def reduced(self, n_damped=0) -> "ReducedOpenState":
        """Counters, masses and the damped count summed over the ranks (collective)."""
        keys = self.COUNTERS
        s = allreduce_sum(self.comm, np.array([*(self.totals[k] for k in keys), self.mass_in, self.mass_out,
                                               n_damped], dtype=np.float64))
        return ReducedOpenState(self, {k: int(round(s[i])) for i, k in enumerate(keys)}, s[len(keys)],
                                s[len(keys) + 1], int(round(s[-1])))


class DistributedFreeOutflow(FreeOutflow):
    """The free outflow's replica: each rank sums its owned fluid into the mirror nodes' sums, and the
    sums are added over the ranks before the division (the same rows and result on every rank)."""

    @classmethod
    def adopt(cls, serial: FreeOutflow, comm) -> "DistributedFreeOutflow":
        self = adopted(cls, serial)
        self.comm = comm
        return self

    def _reduce(self, sums):
        return allreduce_sum(self.comm, sums.ravel()).reshape(sums.shape)


class ReducedOpenState:
    """What :class:`~solver.open_boundaries.diagnostics.FluxMeter` reads, with the sums over the ranks."""

    def __init__(self, replica, totals, mass_in, mass_out, n_damped):
        self.inflow, self.outflow = replica.inflow, replica.outflow  # the same on every rank
        self.velocity = replica.velocity
        self.totals, self.mass_in, self.mass_out, self.n_damped = totals, mass_in, mass_out, n_damped


class DistributedOpenRightHandSide(DistributedRightHandSide, OpenRightHandSide):
    """Owned rows, halo rows, fluid ghosts, then every buffer row and its ghosts (module docstring)."""

    @classmethod
    def adopt(cls, serial, comm, decomposition, halo="wide"):
        self = super().adopt(serial, comm, decomposition, halo)
        self.open = DistributedOpenBoundaries.adopt(serial.open, comm, self)
        return self

    def _finish_load(self):
        DistributedRightHandSide._finish_load(self)
        self._load_imposed()


class DistributedOpenChannelSimulation(OpenChannelSimulation, DistributedSimulation):
    """:class:`~solver.open_boundaries.OpenChannelSimulation` over ``comm``'s ranks.

    Method order: the open channel's step (stage times, damping), count changes and diagnostics
    columns wrap the distributed step, decomposition upkeep and reduced diagnostics; the open-channel
    columns and record read the counters summed over the ranks (:meth:`_open_totals`)."""

    rhs_class = DistributedOpenRightHandSide
    CHECKPOINT_STATE = OpenChannelSimulation.CHECKPOINT_STATE + ("migrated", "rebalances", "rebalance_moved")

    def _open_totals(self):
        """The open-boundary counters and masses summed over the ranks (collective)."""
        red = self.open.reduced(self.n_damped)
        return red, red.n_damped


__all__ = ["DistributedOpenBoundaries", "DistributedOpenRightHandSide", "DistributedOpenChannelSimulation", "DistributedFreeOutflow"]
