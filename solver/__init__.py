"""shipwave's 3D weakly-compressible delta-SPH solver (numba).

Public API::

    from solver import Scene, Simulation, FluidParticles, hydrostatic_block
    from solver.terms import Continuity, AntuonoDensityDiffusion, PressureGradient, ArtificialViscosity, Gravity, LinearEOS
    from solver.kernels import get_kernel
    from solver.boundaries import MirrorWalls, WallPlane

This package never imports trimesh, xarray or snakemake.
"""
from .particles import FluidParticles, concatenate, hydrostatic_block, lattice_block
from .scene import Scene
from .simulation import Simulation
from .guard import BlowUpError

__all__ = ["FluidParticles", "concatenate", "hydrostatic_block", "lattice_block", "Scene", "Simulation", "BlowUpError"]
