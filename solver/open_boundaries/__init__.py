"""Open boundaries for channel flows in the ship frame (Federico et al. 2012; Tafuni et al. 2018; seed §III).

An inflow buffer of lattice particles moving with the ramped stream, an
outflow buffer with deletion (hydrostatic still-water state, or free: the fluid's state
extrapolated, :mod:`.outflow`), a damping zone before the outlet, and the
bookkeeping of variable particle counts.  Only scenes that name an open
channel use this package: :class:`OpenChannelScene` adds an
:class:`OpenChannelBoundary` to its boundaries (imposed buffer rows, count changes, damping,
diagnostics); closed scenes carry none of it.
"""
from .buffers import InflowBuffer, InletLattice, OutflowBuffer, buffer_planes, hydrostatic_density
from .channel import CoarseBand, OpenBoundaries, OpenChannel, lattice_coordinates
from .counts import GrowingArrays, IdAllocator, apply_count_changes
from .damping import DampingZone, LateralDampingZone
from .outflow import MODES as OUTFLOW_MODES, FreeOutflow, HydrostaticOutflow, make_outflow
from .boundary import BUFFER, OpenChannelBoundary
from .scene import OpenChannelScene
from .stream import RampedStream

__all__ = ["InflowBuffer", "InletLattice", "OutflowBuffer", "CoarseBand", "buffer_planes", "hydrostatic_density", "OpenBoundaries", "OpenChannel",
           "lattice_coordinates", "GrowingArrays", "IdAllocator", "apply_count_changes", "DampingZone",
           "LateralDampingZone", "OUTFLOW_MODES", "FreeOutflow", "HydrostaticOutflow", "make_outflow",
           "OpenChannelBoundary", "OpenChannelScene", "BUFFER", "RampedStream"]
