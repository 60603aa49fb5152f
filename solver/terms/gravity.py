r"""Gravity as a body force, :math:`D\mathbf u_i/Dt \mathrel{+}= \mathbf g` [m s^-2]."""
from dataclasses import dataclass

from .._jit import JIT_INLINE, njit
from ._base import Constants, cached_factory


@dataclass(frozen=True)
class Gravity:
    """Uniform gravitational acceleration ``g`` (vector, m/s^2)."""

    g: tuple = (0.0, 0.0, -9.81)
    n_params = 3

    def param_values(self, c: Constants):
        return [float(a) for a in self.g]

    @cached_factory
    def make_body(offset):
        @njit(**JIT_INLINE)
        def body(i, x, v, par):
            return par[offset], par[offset + 1], par[offset + 2]

        return body
