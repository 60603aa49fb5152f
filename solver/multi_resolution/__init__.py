"""Two-band multi-resolution runs: what they add to a run (diagnostics per band, the free-surface test).

The two lattices themselves are laid out by the scene builder (``shipwave.scenes.two_band_fluid``);
the equations are unchanged (V = m/ρ enters every sum, one h, one Δt).
"""
from .bands import TwoBandDiagnostics, body_interior, count_bands, imposed_sources
from .free_surface import LAMBDA_SURFACE, SurfaceIndicator

__all__ = ["TwoBandDiagnostics", "count_bands", "body_interior", "imposed_sources", "LAMBDA_SURFACE", "SurfaceIndicator"]
