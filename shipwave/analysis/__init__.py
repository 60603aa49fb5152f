"""The analyses: the ship-wave products against experiments and thin-ship theory, and the measurements of
the validation cases (pure numpy/xarray; the per-case ones read runs through :mod:`solver.io`).

* :mod:`.hull_profile`  wave profile along the hull against the Wigley experiments (U. Tokyo, SRI):
  2 g zeta/U^2 against x/L from the FP; RMS / bow peak, correlation, phase lag
* :mod:`.resistance`    wave resistance Cw of a run against the SRI/U. Tokyo series at Fn and Michell
* :mod:`.wave_pattern`  steady-region limit, Kelvin angle (caustic / first-crest line fits), transverse
  wavelength on the track, map correlation, upstream noise
* :mod:`.figures`       the contour map like the seed's Fig. 13, profile and resistance figures

Per validation case (``validation/<case>/``):

* :mod:`.dam_break`          surge front against Martin & Moyce (1952), its convergence to its own limit
* :mod:`.hydrostatic_tank`   still-water tank: bottom pressure, free-surface level and drift, kinetic energy
* :mod:`.hydrostatic_bodies` still water around fixed bodies: force against rho0 g V, wall pressure, settled
  windows, and the diagnostics of one run (pressure-fit level, wall profile, near-wall moment and pressure,
  momentum exchange, element bias)
* :mod:`.open_channel`       the uniform open-channel flow's acceptance measurements
* :mod:`.standing_wave`      a tank's first sloshing mode: linear theory, initial flow, damped-cosine period and decay
* :mod:`.breaking`           Break1/Break2: plunging-jet height, crest, mass balance, cut and elevation map

Method, units and sources are in each module's docstring; ``shipwave compare hull-profile |
resistance | wave-pattern | front | hydrostatic | jet`` (:mod:`shipwave.compare.kinds`) and the scripts of
``validation/`` drive them.
"""
from ._common import AnalysisError, transverse_wavelength_theory
from .wave_pattern import KELVIN_ANGLE_DEG, kelvin_angle, steady_region_limit, transverse_wavelength

__all__ = ["AnalysisError", "KELVIN_ANGLE_DEG", "kelvin_angle", "steady_region_limit", "transverse_wavelength",
           "transverse_wavelength_theory"]
