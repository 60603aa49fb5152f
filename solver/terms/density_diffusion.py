r"""Numerical density diffusion of delta-SPH (seed §II.A; Antuono et al. 2010; Marrone et al. 2011).

.. math::
    \left.\frac{D\rho_i}{Dt}\right|_{\delta} = \delta h c_0 \sum_j \boldsymbol\psi_{ij}\cdot\nabla_i W_{ij} V_j,
    \qquad
    \boldsymbol\psi_{ij} = 2(\rho_j-\rho_i)\frac{\mathbf r_{ji}}{|\mathbf r_{ji}|^2}
        - \left(\langle\nabla\rho\rangle^L_i + \langle\nabla\rho\rangle^L_j\right)

With :math:`\nabla_iW_{ij}=F\mathbf r_{ij}` the first part is
:math:`2(\rho_j-\rho_i)(\mathbf r_{ji}\cdot F\mathbf r_{ij})/r^2 = -2F(\rho_j-\rho_i)`.

* :class:`AntuonoDensityDiffusion` (Antuono et al. 2010, CPC 181:532) uses the
  renormalised gradient :math:`\langle\nabla\rho\rangle^L` of pass 1; for a linear
  (e.g. hydrostatic) density field each pair term vanishes exactly.
* :class:`MolteniColagrossiDensityDiffusion` (Molteni & Colagrossi 2009, CPC
  180:861) drops the gradient; it diffuses the hydrostatic stratification and
  is kept as the reference that shows the correction is active.
"""
from dataclasses import dataclass

from .._jit import JIT_INLINE, njit
from ._base import Constants, PairTerm, cached_factory


@dataclass(frozen=True)
class _DeltaTerm(PairTerm):
    """Shared coefficient of the delta-terms: par[offset] = delta h c0 [m^2/s]."""

    delta: float = 0.1
    n_params = 1

    def param_values(self, c: Constants):
        return [self.delta * c.h * c.c0]


@dataclass(frozen=True)
class AntuonoDensityDiffusion(_DeltaTerm):
    """delta-term with the renormalised density gradient; ``delta`` dimensionless (0.1)."""

    needs_gradient = True

    @cached_factory
    def make_pair(offset):
        @njit(**JIT_INLINE)
        def pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            # (<grad rho>_i + <grad rho>_j) . r_ij
            gsum = (si[5] + grad[j, 0]) * rx + (si[6] + grad[j, 1]) * ry + (si[7] + grad[j, 2]) * rz
            return par[offset] * FV * (-2.0 * (rho[j] - si[3]) - gsum), 0.0, 0.0, 0.0

        return pair


@dataclass(frozen=True)
class MolteniColagrossiDensityDiffusion(_DeltaTerm):
    """delta-term without the gradient correction (not hydrostatically neutral)."""

    @cached_factory
    def make_pair(offset):
        @njit(**JIT_INLINE)
        def pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            return -2.0 * par[offset] * FV * (rho[j] - si[3]), 0.0, 0.0, 0.0

        return pair
