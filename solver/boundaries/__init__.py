"""Solid boundaries.

Planar tank walls are imposed by mirror ghosts (:mod:`.mirror_walls`); bodies of
any shape, given as surface elements (:mod:`.surface_elements`), by boundary
integrals (:mod:`.boundary_integrals`).
"""
from .boundary_integrals import BoundaryIntegralWalls
from .mirror_walls import MirrorWalls, WallPlane
from .surface_elements import SurfaceElements

__all__ = ["BoundaryIntegralWalls", "MirrorWalls", "SurfaceElements", "WallPlane"]
