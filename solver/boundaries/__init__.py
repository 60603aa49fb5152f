"""Solid boundaries. Planar walls are imposed by mirror ghosts (:mod:`.mirror_walls`)."""
from .mirror_walls import MirrorWalls, WallPlane

__all__ = ["MirrorWalls", "WallPlane"]
