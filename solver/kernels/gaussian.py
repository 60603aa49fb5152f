r"""Truncated-and-shifted Gaussian kernel, support :math:`3h` (the INSEAN default).

.. math::
    W(r;h) = \frac{\sigma}{h^3}\left(e^{-q^2} - e^{-9}\right),\quad q=r/h<3,\qquad
    \nabla_i W_{ij} = -\frac{2\sigma}{h^5} e^{-q^2}\,\mathbf r_{ij},

with :math:`\sigma = 1/(\pi^{3/2}\,\mathrm{erf}\,3 - 42\pi e^{-9})` so that the
truncated, shifted kernel integrates to one exactly
(:math:`\int_0^3 4\pi q^2(e^{-q^2}-e^{-9})\,dq=\pi^{3/2}\mathrm{erf}\,3-42\pi e^{-9}`).  The
shift makes :math:`W` continuous at the cut-off; the gradient keeps a jump of
:math:`6e^{-9}\sigma` there, which is negligible.  At :math:`h/\Delta x=1.33`
the support holds 251 lattice neighbours (266 in the continuum estimate).

Why a table: a scalar ``exp`` costs ~12 ns here (80 M/s), more than all the
other work of a pair, and the gather loops do not vectorise it.  The pair
loops therefore read :math:`e^{-q^2}` from a table uniform in :math:`q^2`
(4096 intervals on [0, 9], 32 kB, linear interpolation: relative error
< 7e-7, see ``tests/unit/solver/test_kernels.py``).  The table depends on
:math:`q^2=r^2/h^2` only, so every exact property of a radial kernel
(symmetric :math:`\mathbf B`, pairwise antisymmetry, :math:`\boldsymbol\psi_{ij}\cdot\nabla W_{ij}=0`
for linear fields) still holds to round-off.  ``value_exact`` and
``grad_factor_exact`` keep the closed forms for reference and tests.
"""
import math

import numpy as np

from .._jit import JIT_INLINE, njit

SUPPORT = 3.0
SIGMA = 1.0 / (math.pi**1.5 * math.erf(3.0) - 42.0 * math.pi * math.exp(-9.0))
_E9 = math.exp(-9.0)
_Q2MAX = SUPPORT * SUPPORT
_NTAB = 4096
_DU = _Q2MAX / _NTAB
_INV_DU = 1.0 / _DU
#: exp(-q^2) at q^2 = k * _DU, k = 0.._NTAB (+1 guard entry)
_EXP_TABLE = np.exp(-_DU * np.arange(_NTAB + 2))


@njit(**JIT_INLINE)
def _exp_minus(q2):
    u = q2 * _INV_DU
    ki = int(u)
    f = u - ki
    k = np.uint64(ki)  # unsigned: no wrap-around test on the two table reads (neighbours.verlet.source_index)
    return _EXP_TABLE[k] + f * (_EXP_TABLE[k + np.uint64(1)] - _EXP_TABLE[k])


@njit(**JIT_INLINE)
def value(r2, inv_h):
    """Kernel value W(r; h) [1/m^3] (tabulated exponential); zero beyond 3h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return SIGMA * inv_h**3 * (_exp_minus(q2) - _E9)


@njit(**JIT_INLINE)
def grad_factor(r2, inv_h):
    """F with grad_i W_ij = F * r_ij [1/m^5] (tabulated exponential); zero beyond 3h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return -2.0 * SIGMA * inv_h**5 * _exp_minus(q2)


@njit(**JIT_INLINE)
def value_exact(r2, inv_h):
    """Closed-form W(r; h) [1/m^3]."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return SIGMA * inv_h**3 * (math.exp(-q2) - _E9)


@njit(**JIT_INLINE)
def grad_factor_exact(r2, inv_h):
    """Closed-form F with grad_i W_ij = F * r_ij [1/m^5]."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return -2.0 * SIGMA * inv_h**5 * math.exp(-q2)
