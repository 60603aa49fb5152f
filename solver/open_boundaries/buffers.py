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
  (y, z) lattice (in a two-band channel two lattices, the fine band's above the interface and the
  coarse one's below, each with its own plane spacing).  A particle past :math:`x_{in}` becomes fluid (current position,
  :math:`U_\infty(t)`, its density and mass).  When the upstream-most plane has
  advanced by its spacing a new plane is created exactly one spacing behind it, so the lattice stays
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


class InletLattice:
    """One lattice of the inlet section (a two-band channel has two: the fine band and the coarse one below).

    Parameters
    ----------
    spacing : (s_x, s_y, s_z) [m]; s_x is the spacing of the planes, s_x s_y s_z a particle's volume at the
        hydrostatic state (the fluid lattice's cell).
    y_points, z_points : the lattice's y and z coordinates in the inlet section [m] (z only below the
        still-water level).
    n_planes : planes kept upstream (:func:`buffer_planes` of s_x: the inlet fluid has full support).
    """

    def __init__(self, spacing, y_points, z_points, n_planes):
        self.spacing = tuple(float(s) for s in np.broadcast_to(np.asarray(spacing, float), (3,)))
        gy, gz = np.meshgrid(np.asarray(y_points, float), np.asarray(z_points, float), indexing="ij")
        self.section = np.column_stack((gy.ravel(), gz.ravel()))
        self.n_planes = int(n_planes)

    @property
    def dx(self) -> float:
        """The spacing of the planes along the stream, s_x [m]."""
        return self.spacing[0]

    @property
    def cell_volume(self) -> float:
        return self.spacing[0] * self.spacing[1] * self.spacing[2]

    @property
    def plane_size(self) -> int:
        return self.section.shape[0]

    @property
    def length(self) -> float:
        """The buffer length this lattice fills upstream of the inlet, n_planes s_x [m]."""
        return self.n_planes * self.dx


class InflowBuffer(ImposedParticles):
    """Lattice particles upstream of the inlet plane ``x_in`` [m], one or more lattices of the section
    (:class:`InletLattice`), each continued plane by plane at its own spacing, so each feeds the fluid
    at its own rate U / s_x with the same mass flux per unit area.

    Parameters
    ----------
    x_in : inlet plane [m]; each lattice's first fluid plane is at x_in + s_x/2.
    lattices : the section's lattices.
    z_surface : still-water level [m]; rho0, c0, g_abs: EOS and |g| for the hydrostatic state.
    ids : the run's id allocator.
    """

    CHECKPOINT_STATE = ("xi", "rho", "m", "id", "xi_up")  # the mutable state (solver.checkpoint)

    def __init__(self, x_in, lattices, z_surface, rho0, c0, g_abs, ids):
        super().__init__()
        self.x_in = float(x_in)
        self.lattices = tuple(lattices)
        self._plane_rho = [hydrostatic_density(lat.section[:, 1], z_surface, rho0, c0, g_abs) for lat in self.lattices]
        # each particle's volume is exactly its lattice's cell at the hydrostatic state
        self._plane_m = [rho * lat.cell_volume for rho, lat in zip(self._plane_rho, self.lattices)]
        #: per lattice, the position of its first (upstream-most) plane at S = 0; a plane is created when
        #: the upstream-most one has moved one spacing past it
        self.x_first = [self.x_in - (lat.n_planes - 0.5) * lat.dx for lat in self.lattices]
        # per lattice, the upstream-most plane's reference x; before any plane: one spacing downstream of the last
        self.xi_up = [self.x_in + 0.5 * lat.dx for lat in self.lattices]
        for k, lat in enumerate(self.lattices):
            for _ in range(lat.n_planes):
                self._add_plane(k, self.xi_up[k] - lat.dx, ids)

    @classmethod
    def single(cls, x_in, n_planes, dx, y_points, z_points, z_surface, rho0, c0, g_abs, ids):
        """The buffer of a one-resolution channel: one cubic lattice of spacing ``dx`` [m]."""
        return cls(x_in, [InletLattice(dx, y_points, z_points, n_planes)], z_surface, rho0, c0, g_abs, ids)

    @property
    def length(self) -> float:
        """The buffer length upstream of the inlet, the longest of its lattices' [m]."""
        return max(lat.length for lat in self.lattices)

    def plane_mass(self, k: int = 0) -> float:
        """The mass of one plane of lattice ``k`` [kg]."""
        return float(self._plane_m[k].sum())

    def after_restore(self) -> None:
        """``xi_up`` as a list of floats, one per lattice, whatever form the checkpoint held (an array; one
        number in a checkpoint of a one-lattice buffer written before there were lattices)."""
        self.xi_up = [float(v) for v in np.atleast_1d(self.xi_up)]

    def _add_plane(self, k, xi_x, ids) -> None:
        lat = self.lattices[k]
        xi = np.column_stack((np.full(lat.plane_size, xi_x), lat.section))
        self.append(xi, self._plane_rho[k].copy(), self._plane_m[k].copy(), ids.take(lat.plane_size))
        self.xi_up[k] = xi_x

    def create(self, S: float, ids) -> int:
        """New planes upstream, lattice by lattice, while a lattice's upstream-most plane is >= one of its
        spacings past its ``x_first``; returns the count of particles created."""
        n0 = self.n
        for k, lat in enumerate(self.lattices):
            # the small tolerance keeps a plane that is exactly one spacing past from waiting a step
            while self.xi_up[k] + S - lat.dx >= self.x_first[k] - 1e-9 * lat.dx:
                self._add_plane(k, self.xi_up[k] - lat.dx, ids)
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
