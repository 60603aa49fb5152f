r"""Pressure force in the symmetric (p_i + p_j) form (seed §II.A, second line).

.. math:: \left.\frac{D\mathbf u_i}{Dt}\right|_{p} = -\frac{1}{\rho_i}\sum_j (p_j+p_i)\nabla_i W_{ij} V_j

Multiplied by :math:`m_i=\rho_iV_i` the pair force is antisymmetric in (i, j),
so total linear momentum is conserved to round-off.  Units: m s^-2.
"""
from dataclasses import dataclass

from .._jit import JIT_INLINE, njit
from ._base import PairTerm, cached_factory


@dataclass(frozen=True)
class PressureGradient(PairTerm):
    """Symmetric pressure-gradient force."""

    shepard_renormalised = True

    @cached_factory
    def make_pair(offset):
        @njit(**JIT_INLINE)
        def pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            # force density; the pass divides the sum by rho_i once
            s = -(si[4] + p[j]) * FV
            return 0.0, s * rx, s * ry, s * rz

        return pair
