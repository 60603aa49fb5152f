r"""The imposed stream of an open channel: :math:`U_\infty(t)=U_\infty f(t)` with a smooth start-up ramp.

Ramp (no impulsive start): :math:`f(t)=\sin^2\!\big(\tfrac{\pi t}{2T}\big)` for :math:`t<T`, 1 after, so
:math:`\dot U` is continuous and vanishes at both ends of the ramp:

.. math::
    \dot U_\infty(t)=U_\infty\frac{\pi}{2T}\sin\frac{\pi t}{T},\qquad
    S(t)=\int_0^tU_\infty\,d\tau=U_\infty\Big(\frac t2-\frac{T}{2\pi}\sin\frac{\pi t}{T}\Big)\quad(t<T),

:math:`S(t)=U_\infty(t-T/2)` after the ramp.  ``T = 0`` is an impulsive start (the
fluid must then start at :math:`U_\infty`).  The buffers move by exactly
:math:`S(t)`, so their lattice planes never drift.
"""
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class RampedStream:
    """Stream speed ``U`` [m/s] along +x reached after ``ramp_time`` [s] (0: from t = 0)."""

    U: float
    ramp_time: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.U) and self.U > 0.0):
            raise ValueError(f"stream velocity U must be a finite number > 0 m/s (got {self.U!r})")
        if not (math.isfinite(self.ramp_time) and self.ramp_time >= 0.0):
            raise ValueError(f"ramp_time must be a finite number >= 0 s (got {self.ramp_time!r})")

    def velocity(self, t: float) -> float:
        """:math:`U_\\infty(t)` [m/s]."""
        T = self.ramp_time
        if t >= T:
            return self.U
        if t <= 0.0:
            return 0.0
        return self.U * math.sin(0.5 * math.pi * t / T) ** 2

    def acceleration(self, t: float) -> float:
        """:math:`\\dot U_\\infty(t)` [m/s^2], the frame acceleration applied to the fluid during the ramp."""
        T = self.ramp_time
        if t >= T or t <= 0.0:
            return 0.0
        return self.U * 0.5 * math.pi / T * math.sin(math.pi * t / T)

    def displacement(self, t: float) -> float:
        """:math:`S(t)=\\int_0^t U_\\infty` [m], the distance a buffer particle moved since t = 0."""
        T = self.ramp_time
        if t <= 0.0:
            return 0.0
        if t >= T:
            return self.U * (t - 0.5 * T)
        return self.U * (0.5 * t - T / (2.0 * math.pi) * math.sin(math.pi * t / T))
