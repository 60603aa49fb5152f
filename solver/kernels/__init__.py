"""Smoothing kernels behind one interface.

Every kernel is a :class:`Kernel` record holding two pure numba functions of the
squared distance ``r2`` and the inverse smoothing length ``inv_h``:

* ``value(r2, inv_h)``  -> :math:`W(r; h)`  [1/m^3]
* ``grad_factor(r2, inv_h)`` -> :math:`F` such that :math:`\\nabla_i W_{ij} = F\\,\\mathbf r_{ij}`
  [1/m^5]; ``F <= 0`` for monotone kernels,

plus the support radius ``support * h`` and the normalisation constant
``sigma`` (3D).  Pair loops only ever call these two functions, so switching
kernel changes no other code.
"""
from dataclasses import dataclass
from typing import Callable

from . import gaussian, wendland_c2


@dataclass(frozen=True)
class Kernel:
    """A radial smoothing kernel with compact support ``support * h``."""

    name: str
    support: float
    sigma: float
    value: Callable
    grad_factor: Callable
    value_exact: Callable  # closed form (the hot-loop versions may be tabulated)
    grad_factor_exact: Callable


GAUSSIAN = Kernel("gaussian", gaussian.SUPPORT, gaussian.SIGMA, gaussian.value, gaussian.grad_factor,
                  gaussian.value_exact, gaussian.grad_factor_exact)
WENDLAND_C2 = Kernel("wendland_c2", wendland_c2.SUPPORT, wendland_c2.SIGMA, wendland_c2.value,
                     wendland_c2.grad_factor, wendland_c2.value, wendland_c2.grad_factor)

KERNELS = {k.name: k for k in (GAUSSIAN, WENDLAND_C2)}


def get_kernel(name: str) -> Kernel:
    """Return the kernel registered under ``name`` (``gaussian`` or ``wendland_c2``)."""
    try:
        return KERNELS[name]
    except KeyError:
        raise ValueError(f"unknown kernel {name!r}; choose one of {sorted(KERNELS)}") from None
