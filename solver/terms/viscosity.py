r"""Artificial viscosity of delta-SPH (seed §II.A; Monaghan 1992 form).

.. math::
    \left.\frac{D\mathbf u_i}{Dt}\right|_{\alpha} = \frac{\alpha h c_0 \rho_0}{\rho_i}
        \sum_j \pi_{ij}\nabla_i W_{ij} V_j,\qquad
    \pi_{ij} = \frac{(\mathbf u_j-\mathbf u_i)\cdot\mathbf r_{ji}}{|\mathbf r_{ji}|^2}

Equivalent kinematic viscosity :math:`\nu = \alpha h c_0/10` in 3D
(Monaghan 2005; Antuono et al. 2012).  Pair force times :math:`m_i` is antisymmetric.
"""
from dataclasses import dataclass

from .._jit import JIT_INLINE, njit
from ._base import Constants, PairTerm, cached_factory


@dataclass(frozen=True)
class ArtificialViscosity(PairTerm):
    """alpha-term; ``alpha`` dimensionless (0.01 in the seed)."""

    alpha: float = 0.01
    n_params = 1

    def param_values(self, c: Constants):
        return [self.alpha * c.h * c.c0 * c.rho0]

    def kinematic_viscosity(self, c: Constants) -> float:
        """Equivalent kinematic viscosity alpha h c0 / 10 [m^2/s] (3D)."""
        return self.alpha * c.h * c.c0 / 10.0

    @cached_factory
    def make_pair(offset):
        @njit(**JIT_INLINE)
        def pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            # pi_ij = (u_j - u_i) . r_ji / r^2 = -(u_j - u_i) . r_ij / r^2; force density (divided by rho_i later)
            pi_ij = -((v[j, 0] - si[0]) * rx + (v[j, 1] - si[1]) * ry + (v[j, 2] - si[2]) * rz) / r2
            s = par[offset] * pi_ij * FV
            return 0.0, s * rx, s * ry, s * rz

        return pair
