r"""Continuity equation, velocity-divergence part (seed §II.A, first line).

.. math:: \left.\frac{D\rho_i}{Dt}\right|_{\rm cont} = -\rho_i \sum_j (\mathbf u_j-\mathbf u_i)\cdot\nabla_i W_{ij} V_j

Units: kg m^-3 s^-1.  Reference: Antuono et al. (2010) CPC 181:532.
"""
from dataclasses import dataclass

from .._jit import JIT_INLINE, njit
from ._base import PairTerm, cached_factory


@dataclass(frozen=True)
class Continuity(PairTerm):
    """Density rate from the SPH velocity divergence."""

    shepard_renormalised = True

    @cached_factory
    def make_pair(offset):
        @njit(**JIT_INLINE)
        def pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            # (u_j - u_i) . grad_i W_ij V_j with grad_i W_ij = F r_ij
            du_dot_r = (v[j, 0] - si[0]) * rx + (v[j, 1] - si[1]) * ry + (v[j, 2] - si[2]) * rz
            return -si[3] * FV * du_dot_r, 0.0, 0.0, 0.0

        return pair
