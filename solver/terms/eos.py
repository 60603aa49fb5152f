r"""Linear equation of state of weakly-compressible SPH (seed §II.A).

.. math:: p = c_0^2(\rho-\rho_0),\qquad \rho = \rho_0 + p/c_0^2

and the matching specific elastic energy
:math:`e(\rho)=c_0^2\left[\ln(\rho/\rho_0)+\rho_0/\rho-1\right]` [J/kg], from
:math:`de/d\rho = p/\rho^2` with :math:`e(\rho_0)=0`.
"""
from dataclasses import dataclass

import numpy as np

from .._jit import JIT_PARALLEL, njit, prange


@njit(**JIT_PARALLEL)
def _pressure(rho, c02, rho0, out):
    for i in prange(rho.shape[0]):
        out[i] = c02 * (rho[i] - rho0)


@dataclass(frozen=True)
class LinearEOS:
    """Linear EOS with sound speed ``c0`` [m/s] and reference density ``rho0`` [kg/m^3]."""

    c0: float
    rho0: float = 1000.0

    def pressure(self, rho: np.ndarray, out: np.ndarray = None) -> np.ndarray:
        out = np.empty_like(rho) if out is None else out
        _pressure(rho, self.c0 * self.c0, self.rho0, out)
        return out

    def density(self, p):
        return self.rho0 + np.asarray(p) / (self.c0 * self.c0)

    def elastic_energy(self, rho: np.ndarray, m: np.ndarray) -> float:
        """Total elastic energy sum_i m_i e(rho_i) [J]."""
        r = rho / self.rho0
        return float(np.sum(m * self.c0**2 * (np.log(r) + 1.0 / r - 1.0)))
