"""The right-hand side of the delta-SPH system, assembled from a scene's terms.

:class:`RightHandSide` owns the particle arrays that the sums read (fluid rows
first, mirror ghosts after), the neighbour table and the compiled passes.
Per evaluation: copy the stage state in, refresh the ghosts, run pass 1
(only if a term needs the renormalised density gradient), run pass 2.
"""
from .assemble import RightHandSide

__all__ = ["RightHandSide"]
