"""``shipwave extract``: particle snapshots -> free-surface products in CF NetCDF.

* :mod:`.images`   mirror images of the fluid across the planar walls (full kernel support near walls)
* :mod:`.colour`   numba kernel: colour function on vertical columns and its C = 0.5 level (docs/pipeline.md)
* :mod:`.run_data` a run folder: run.json, snapshots, particle volumes
* :mod:`.surface`  eta(x, y, t) on a grid, at probes and along longitudinal cuts; time average
* :mod:`.netcdf`   the CF-1.11 files (grid, time mean, cuts, timeSeries probes)
* :mod:`.cli`      the command line
"""
from .colour import surface_elevation
from .images import wall_images

__all__ = ["surface_elevation", "wall_images"]
