r"""Truncated-and-shifted Gaussian kernel, support :math:`3h` (the INSEAN default).

.. math::
    W(r;h) = \frac{\sigma}{h^3}\left(e^{-q^2} - e^{-9}\right),\quad q=r/h<3,\qquad
    \nabla_i W_{ij} = -\frac{2\sigma}{h^5} e^{-q^2}\,\mathbf r_{ij},

with :math:`\sigma = 1/(\pi^{3/2}\,\mathrm{erf}\,3 - 42\pi e^{-9})` so that the
truncated, shifted kernel integrates to one exactly (method_notes §1.2).  The
shift makes :math:`W` continuous at the cut-off; the gradient keeps a jump of
:math:`6e^{-9}\sigma` there, which is negligible.  At :math:`h/\Delta x=1.33`
the support holds 251 lattice neighbours (266 in the continuum estimate).
"""
import math

from .._jit import JIT_INLINE, njit

SUPPORT = 3.0
SIGMA = 1.0 / (math.pi**1.5 * math.erf(3.0) - 42.0 * math.pi * math.exp(-9.0))
_E9 = math.exp(-9.0)
_Q2MAX = SUPPORT * SUPPORT


@njit(**JIT_INLINE)
def value(r2, inv_h):
    """Kernel value W(r; h) [1/m^3]; zero beyond 3h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return SIGMA * inv_h**3 * (math.exp(-q2) - _E9)


@njit(**JIT_INLINE)
def grad_factor(r2, inv_h):
    """F with grad_i W_ij = F * r_ij [1/m^5]; zero beyond 3h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    return -2.0 * SIGMA * inv_h**5 * math.exp(-q2)
