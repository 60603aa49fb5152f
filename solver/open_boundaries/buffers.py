r"""Inflow and outflow buffer zones (Federico et al. 2012, extended to 3D; Tafuni et al. 2018).

Buffer particles are *imposed* rows: they enter the sums of the fluid
particles but their equations are not integrated.  Both buffers move with the
stream, so a buffer particle is stored by its reference position
:math:`\boldsymbol\xi` and sits at :math:`\mathbf r(t)=\boldsymbol\xi+S(t)\hat{\mathbf x}`
(:class:`~.stream.RampedStream`), velocity :math:`U_\infty(t)\hat{\mathbf x}`.
Pressure and density are hydrostatic below the still-water level
:math:`z_s` (the inflow depth above the bed):

.. math:: p=\rho_0|\mathbf g|(z_s-z),\qquad \rho=\rho_0+p/c_0^2,

with the renormalised density gradient of that field,
:math:`\langle\nabla\rho\rangle^L=\rho_0\mathbf g/c_0^2`, so the delta-term of
the fluid next to a buffer stays hydrostatically neutral (Antuono et al. 2010, 2012).

* **Inflow** :math:`x\in[x_{in}-L_b,x_{in}]`: lattice planes of spacing dx on the fluid's
  (y, z) lattice.  A particle past :math:`x_{in}` becomes fluid (current position,
  :math:`U_\infty(t)`, its density and mass).  When the upstream-most plane has
  advanced by dx a new plane is created exactly dx behind it, so the lattice stays
  perfect and no mass drifts (AQUAgpusph's layer trigger).
* **Outflow** :math:`x\in[x_{out},x_{out}+L_b]`: a fluid particle past
  :math:`x_{out}` becomes an outflow particle (its position and mass; imposed
  stream velocity and hydrostatic density); one past :math:`x_{out}+L_b` is deleted.
"""
import math

import numpy as np

from ..particles import FluidParticles


def hydrostatic_density(z, z_surface, rho0, c0, g_abs):
    """:math:`\\rho=\\rho_0+\\rho_0|g|(z_s-z)/c_0^2` [kg/m^3] (the linear EOS inverted)."""
    return rho0 + rho0 * g_abs * (z_surface - np.asarray(z)) / c0**2


class ImposedParticles:
    """Reference positions ``xi`` (n, 3) [m], densities, masses and ids of buffer particles."""

    def __init__(self):
        self.xi = np.zeros((0, 3))
        self.rho = np.zeros(0)
        self.m = np.zeros(0)
        self.id = np.zeros(0, dtype=np.int64)

    @property
    def n(self) -> int:
        return self.xi.shape[0]

    def append(self, xi, rho, m, ids) -> None:
        self.xi = np.concatenate((self.xi, xi))
        self.rho = np.concatenate((self.rho, rho))
        self.m = np.concatenate((self.m, m))
        self.id = np.concatenate((self.id, ids))

    def remove(self, mask) -> None:
        keep = ~mask
        self.xi, self.rho, self.m, self.id = self.xi[keep], self.rho[keep], self.m[keep], self.id[keep]

    def copy(self):
        c = type(self).__new__(type(self))
        c.__dict__.update({k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()})
        return c


class InflowBuffer(ImposedParticles):
    """Lattice particles upstream of the inlet plane ``x_in`` [m].

    Parameters
    ----------
    x_in : inlet plane [m]; the fluid lattice's first plane is at x_in + dx/2.
    n_planes : planes kept upstream (>= (R + skin)/dx + 1 so the inlet fluid has full support).
    dx : lattice spacing [m].
    y_points, z_points : the fluid lattice's y and z coordinates in the inlet section [m]
        (z only below the still-water level).
    z_surface : still-water level [m]; rho0, c0, g_abs: EOS and |g| for the hydrostatic state.
    """

    CHECKPOINT_STATE = ("xi", "rho", "m", "id", "xi_up")  # the mutable state (solver.checkpoint)

    def __init__(self, x_in, n_planes, dx, y_points, z_points, z_surface, rho0, c0, g_abs, ids):
        super().__init__()
        self.x_in = float(x_in)
        self.dx = float(dx)
        self.n_planes = int(n_planes)
        gy, gz = np.meshgrid(np.asarray(y_points, float), np.asarray(z_points, float), indexing="ij")
        self._section = np.column_stack((gy.ravel(), gz.ravel()))
        rho = hydrostatic_density(self._section[:, 1], z_surface, rho0, c0, g_abs)
        self._plane_rho = rho
        self._plane_m = rho * self.dx**3  # each particle's volume is exactly dx^3 at the hydrostatic state
        #: position of the first (upstream-most) plane at S = 0; a plane is created when the
        #: upstream-most one has moved one spacing past it
        self.x_first = self.x_in - (self.n_planes - 0.5) * self.dx
        self.xi_up = self.x_in + 0.5 * self.dx  # before any plane: one spacing downstream of the last
        for _ in range(self.n_planes):
            self._add_plane(self.xi_up - self.dx, ids)

    @property
    def plane_size(self) -> int:
        return self._section.shape[0]

    @property
    def plane_mass(self) -> float:
        return float(self._plane_m.sum())

    def _add_plane(self, xi_x, ids) -> None:
        k = self.plane_size
        xi = np.column_stack((np.full(k, xi_x), self._section))
        self.append(xi, self._plane_rho.copy(), self._plane_m.copy(), ids.take(k))
        self.xi_up = xi_x

    def create(self, S: float, ids) -> int:
        """New planes upstream while the upstream-most plane is >= one spacing past ``x_first``; returns the count."""
        n0 = self.n
        # the small tolerance keeps a plane that is exactly one spacing past from waiting a step
        while self.xi_up + S - self.dx >= self.x_first - 1e-9 * self.dx:
            self._add_plane(self.xi_up - self.dx, ids)
        return self.n - n0

    def take_crossed(self, S: float, U: float) -> FluidParticles:
        """Remove the particles past the inlet and return them as fluid (velocity ``U`` x)."""
        mask = self.xi[:, 0] + S >= self.x_in
        k = int(mask.sum())
        x = self.xi[mask].copy()
        x[:, 0] += S
        v = np.zeros((k, 3))
        v[:, 0] = U
        out = FluidParticles(x, v, self.rho[mask].copy(), self.m[mask].copy(), self.id[mask].copy())
        self.remove(mask)
        return out


class OutflowBuffer(ImposedParticles):
    """Particles between the outlet plane ``x_out`` and ``x_out + length`` [m], moving with the stream."""

    CHECKPOINT_STATE = ("xi", "rho", "m", "id")  # the mutable state (solver.checkpoint)

    def __init__(self, x_out, length, z_surface, rho0, c0, g_abs):
        super().__init__()
        self.x_out = float(x_out)
        self.length = float(length)
        self.z_surface = float(z_surface)
        self.rho0, self.c0, self.g_abs = float(rho0), float(c0), float(g_abs)

    def admit(self, x, m, ids, S: float) -> None:
        """Fluid particles at positions ``x`` (time with displacement ``S``) become outflow particles."""
        xi = np.array(x, dtype=float, copy=True).reshape(-1, 3)
        xi[:, 0] -= S
        rho = hydrostatic_density(xi[:, 2], self.z_surface, self.rho0, self.c0, self.g_abs)
        self.append(xi, rho, np.asarray(m, float).copy(), np.asarray(ids, np.int64).copy())

    def delete_expired(self, S: float) -> tuple:
        """Delete the particles past ``x_out + length``; returns (count, mass [kg])."""
        mask = self.xi[:, 0] + S > self.x_out + self.length
        k = int(mask.sum())
        mass = float(self.m[mask].sum())
        if k:
            self.remove(mask)
        return k, mass


def buffer_planes(radius: float, skin: float, dx: float) -> int:
    """Planes an inflow buffer needs: the support plus skin, plus one plane of creation slack."""
    return int(math.ceil((radius + skin) / dx - 1e-9)) + 1
