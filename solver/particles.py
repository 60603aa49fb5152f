"""Fluid particle state as a structure of arrays, and lattice initialisation."""
from dataclasses import dataclass

import numpy as np

FLUID = 0  #: ``kind`` code of fluid particles in snapshots


@dataclass
class FluidParticles:
    """Integrated state of the fluid particles (SI units).

    ``x`` positions [m] (n, 3); ``v`` velocities [m/s] (n, 3); ``rho`` densities
    [kg/m^3]; ``m`` masses [kg] (constant in time); ``id`` persistent ids that
    survive the reordering by cell.
    """

    x: np.ndarray
    v: np.ndarray
    rho: np.ndarray
    m: np.ndarray
    id: np.ndarray

    CHECKPOINT_STATE = ("x", "v", "rho", "m", "id")  # solver.checkpoint (a class attribute, not a field)

    @property
    def n(self) -> int:
        return self.x.shape[0]

    def permute(self, order: np.ndarray) -> None:
        """Reorder every array in place by ``order`` (used for the cell sort)."""
        for name in ("x", "v", "rho", "m", "id"):
            setattr(self, name, np.ascontiguousarray(getattr(self, name)[order]))

    def copy(self) -> "FluidParticles":
        return FluidParticles(self.x.copy(), self.v.copy(), self.rho.copy(), self.m.copy(), self.id.copy())

    def copy_into(self, other) -> "FluidParticles":
        """Copy this state into ``other`` (reusing its arrays when the sizes match); returns the copy."""
        if other is None or other.n != self.n:
            return self.copy()
        for name in ("x", "v", "rho", "m", "id"):
            np.copyto(getattr(other, name), getattr(self, name))
        return other


def lattice_block(lo, hi, dx) -> np.ndarray:
    """Cubic-lattice points filling the box [lo, hi] with spacing dx, first plane at lo + dx/2."""
    axes = []
    for a in range(3):
        n = int(np.floor((hi[a] - lo[a]) / dx + 1e-9))
        axes.append(lo[a] + dx * (0.5 + np.arange(n)))
    gx, gy, gz = np.meshgrid(*axes, indexing="ij")
    return np.column_stack((gx.ravel(), gy.ravel(), gz.ravel()))


def hydrostatic_block(lo, hi, dx, rho0, c0, g_abs, first_id=0) -> FluidParticles:
    """A fluid block at rest with hydrostatic pressure below its top face.

    :math:`p = \\rho_0 g (z_{top} - z)`, :math:`\\rho = \\rho_0 + p/c_0^2`,
    :math:`m = \\rho\\,\\Delta x^3` (so each volume is exactly dx^3 at t = 0).
    """
    x = lattice_block(lo, hi, dx)
    p = rho0 * g_abs * (hi[2] - x[:, 2])
    rho = rho0 + p / c0**2
    n = x.shape[0]
    return FluidParticles(
        x=x,
        v=np.zeros((n, 3)),
        rho=rho,
        m=rho * dx**3,
        id=np.arange(first_id, first_id + n, dtype=np.int64),
    )


def concatenate(blocks) -> FluidParticles:
    """Join several blocks into one particle set."""
    return FluidParticles(*(np.concatenate([getattr(b, k) for b in blocks]) for k in ("x", "v", "rho", "m", "id")))
