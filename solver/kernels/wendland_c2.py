r"""Wendland C2 kernel in 3D, support :math:`2h` (Wendland 1995).

.. math::
    W(r;h) = \frac{\sigma}{h^3}\left(1-\tfrac q2\right)^4 (2q+1),\qquad
    \nabla_i W_{ij} = -\frac{5\sigma}{h^5}\left(1-\tfrac q2\right)^3 \mathbf r_{ij},
    \qquad \sigma = \frac{21}{16\pi}.

Note the different support: at equal :math:`h/\Delta x` it has about a third of
the Gaussian's neighbours; for the same physical smoothing use
:math:`h_{WC2}\approx 1.36\,h_{Gauss}` (equal second moments :math:`\int q^2w\,dV` of the two kernels).
"""
import math

from .._jit import JIT_INLINE, njit

SUPPORT = 2.0
SIGMA = 21.0 / (16.0 * math.pi)
_Q2MAX = SUPPORT * SUPPORT


@njit(**JIT_INLINE)
def value(r2, inv_h):
    """Kernel value W(r; h) [1/m^3]; zero beyond 2h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    q = math.sqrt(q2)
    t = 1.0 - 0.5 * q
    return SIGMA * inv_h**3 * t * t * t * t * (2.0 * q + 1.0)


@njit(**JIT_INLINE)
def grad_factor(r2, inv_h):
    """F with grad_i W_ij = F * r_ij [1/m^5]; zero beyond 2h."""
    q2 = r2 * inv_h * inv_h
    if q2 >= _Q2MAX:
        return 0.0
    t = 1.0 - 0.5 * math.sqrt(q2)
    return -5.0 * SIGMA * inv_h**5 * t * t * t
