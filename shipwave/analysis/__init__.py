"""Ship-wave analyses: the SPH products against experiments and thin-ship theory (pure numpy/xarray).

* :mod:`.hull_profile`  wave profile along the hull against the Wigley experiments (U. Tokyo, SRI):
  2 g zeta/U^2 against x/L from the FP; RMS / bow peak, correlation, phase lag
* :mod:`.resistance`    wave resistance Cw of a run against the SRI/U. Tokyo series at Fn and Michell
* :mod:`.wave_pattern`  steady-region limit, Kelvin angle (caustic / first-crest line fits), transverse
  wavelength on the track, map correlation, upstream noise
* :mod:`.figures`       the contour map like the seed's Fig. 13, profile and resistance figures

Method, units and sources are in each module's docstring; ``shipwave compare hull-profile |
resistance | wave-pattern`` (:mod:`shipwave.compare.kinds`) drive them.
"""
from ._common import AnalysisError, transverse_wavelength_theory
from .wave_pattern import KELVIN_ANGLE_DEG, kelvin_angle, steady_region_limit, transverse_wavelength

__all__ = ["AnalysisError", "KELVIN_ANGLE_DEG", "kelvin_angle", "steady_region_limit", "transverse_wavelength",
           "transverse_wavelength_theory"]
