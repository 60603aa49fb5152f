r"""Particle shifting after each step (the δ⁺-SPH particle shifting technique, Sun et al. 2017).

A Lagrangian WCSPH run lets particles gather along streamlines and leave holes where the pressure is
low (the tensile instability: the rotating square's negative-pressure core, Colagrossi 2005), and a
lattice whose volumes jump (the two bands of a multi-resolution layout) is no balance of the
discrete forces.  After every step each particle is moved a little towards a uniform distribution
(Sun, Colagrossi, Marrone & Zhang 2017, Comput. Methods Appl. Mech. Engrg. 315:25, eq. 19):

.. math::
    \delta\mathbf r_i = -\,C\,\mathrm{CFL}\,\mathrm{Ma}\,(2h)^2 \sum_j \Big[1 + R\Big(\frac{W_{ij}}
    {W(\Delta x)}\Big)^n\Big] \nabla_i W_{ij}\, V_j ,\qquad R = 0.2,\ n = 4,

with :math:`\mathrm{Ma} = U/c_0` (U the scene's reference speed, the one :math:`c_0` was derived
from) and :math:`\mathrm{CFL} = c_0\,\Delta t / h` of the step just taken, so that the prefactor
is :math:`4 C\,h\,U\,\Delta t` whatever time-step rule set Δt; C = 1 is Sun et al.'s.  The
:math:`R(W/W(\Delta x))^4` term pushes apart particles closer than Δx (the anti-clumping part).

**Near the free surface** the kernel is truncated, the sum points out of the fluid, and the shift
would carry particles off the surface.  Sun et al. (their §2.3, after Marrone et al. 2010) therefore
use the renormalisation matrix :math:`\mathbf B_i = \sum_j (\mathbf r_j-\mathbf r_i)\otimes
\nabla_iW_{ij}V_j` and its smallest eigenvalue :math:`\lambda_i` (≈ 1 inside, ≈ 0.5 on a flat
surface): particles with :math:`\lambda_i <` :data:`LAMBDA_FREE` (the surface itself and splashes)
are not shifted; particles with :math:`\lambda_i <` :data:`LAMBDA_NEAR` and those within
:math:`2h` of one such particle keep only the part of the shift tangent to the surface,
:math:`(\mathbf I - \mathbf n_i\otimes\mathbf n_i)\,\delta\mathbf r_i`, with the outward normal
:math:`\mathbf n_i = -\mathbf B_i^{-1}\sum_j\nabla_iW_{ij}V_j` normalised.  A shift is capped
at :data:`MAX_SHIFT_H` h (a safeguard against a step that disorders the particles badly; it is
counted, and in the verification cases it never acts).

**The fields follow the shift** to first order, :math:`\phi_i \leftarrow \phi_i + \langle\nabla
\phi\rangle_i\cdot\delta\mathbf r_i` for the density and each velocity component (Lind et al. 2012,
J. Comput. Phys. 231:1499), with the renormalised gradients :math:`\langle\nabla\phi\rangle_i =
\mathbf B_i^{-1}\sum_j(\phi_j-\phi_i)\nabla_iW_{ij}V_j`: mass is unchanged, the density field is
carried with the particle rather than re-assigned.

The sums run over the fluid and the mirror walls' images (the walls' own ghost code: positions,
free-slip velocities, hydrostatically extrapolated densities), on a neighbour table of the state at
the end of the step built for the purpose: one fused gather loop, then a second that marks the
particles within 2h of the surface.  Serial only, and not with bodies or open boundaries: the
surface elements and the buffers are not in the sums (the scene check refuses those combinations).
"""
from functools import lru_cache

import numpy as np

from ._jit import JIT_PASS, njit, prange
from .boundaries.protocol import Boundary
from .neighbours import build_table, lattice_row_estimate
from .neighbours.gather import make_neighbour_sum
from .rhs.linalg3 import sym3_inverse, sym3_min_eigenvalue

#: the δ⁺ anti-clumping term R (W_ij / W(Δx))^n (Sun et al. 2017)
R_CLUMP = 0.2
N_CLUMP = 4
#: below this λ_min(B_i) a particle is on the free surface (or a splash) and is not shifted
LAMBDA_FREE = 0.55
#: below this λ_min(B_i) a particle is a splash (B_i near singular): it has no normal
LAMBDA_SPLASH = 0.2
#: below this λ_min(B_i) a particle is near the free surface (Marrone et al. 2010's interior bound)
LAMBDA_NEAR = 0.75
#: the largest shift of one step, in smoothing lengths
MAX_SHIFT_H = 0.1


@lru_cache(maxsize=None)
def make_shift_loops(kernel):
    """The two loops for a kernel: ``sums(n, x, V, rho, v, table..., inv_h, r2max, w_ref_inv, out)``
    writes per particle (λ, δr-sum (3), n (3), <∇ρ> (3), <∇u> (9)); ``near(n, x, surface, table...,
    r2max, out)`` marks the particles within the table's radius of a surface particle."""
    grad_factor, value = kernel.grad_factor, kernel.value

    @njit(inline="always")
    def visit(acc, j, rx, ry, rz, r2, ctx):
        V, rho, v, inv_h, w_ref_inv, rho_i, u_i, v_i, w_i = ctx
        fv = grad_factor(r2, inv_h) * V[j]
        gx, gy, gz = fv * rx, fv * ry, fv * rz  # grad_i W_ij V_j
        q = value(r2, inv_h) * w_ref_inv
        q2 = q * q
        c = 1.0 + R_CLUMP * q2 * q2
        dr, du, dv, dw = rho[j] - rho_i, v[j, 0] - u_i, v[j, 1] - v_i, v[j, 2] - w_i
        return (acc[0] - gx * rx, acc[1] - gx * ry, acc[2] - gx * rz, acc[3] - gy * ry, acc[4] - gy * rz,
                acc[5] - gz * rz,
                acc[6] + gx, acc[7] + gy, acc[8] + gz,
                acc[9] + c * gx, acc[10] + c * gy, acc[11] + c * gz,
                acc[12] + dr * gx, acc[13] + dr * gy, acc[14] + dr * gz,
                acc[15] + du * gx, acc[16] + du * gy, acc[17] + du * gz,
                acc[18] + dv * gx, acc[19] + dv * gy, acc[20] + dv * gz,
                acc[21] + dw * gx, acc[22] + dw * gy, acc[23] + dw * gz)

    neighbour_sum = make_neighbour_sum(visit)

    @njit(inline="always")
    def solve(b, s0, s1, s2):
        return (b[1] * s0 + b[2] * s1 + b[3] * s2, b[2] * s0 + b[4] * s1 + b[5] * s2,
                b[3] * s0 + b[5] * s1 + b[6] * s2)

    @njit(**JIT_PASS)
    def sums(n, x, V, rho, v, nbr, nbr_start, nbr_base, nbr_part, inv_h, r2max, w_ref_inv, out):
        z = 0.0
        for i in prange(n):
            a, _ = neighbour_sum(i, x[i, 0], x[i, 1], x[i, 2], x, nbr, nbr_start, nbr_base, nbr_part, r2max,
                                 (z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z, z),
                                 (V, rho, v, inv_h, w_ref_inv, rho[i], v[i, 0], v[i, 1], v[i, 2]))
            lam = sym3_min_eigenvalue(a[0], a[1], a[2], a[3], a[4], a[5])
            out[i, 0] = lam
            out[i, 1], out[i, 2], out[i, 3] = a[9], a[10], a[11]
            for k in range(4, 19):
                out[i, k] = 0.0
            if lam < LAMBDA_SPLASH:  # a splash: B_i is singular, no normal and no shift
                continue
            b = sym3_inverse(a[0], a[1], a[2], a[3], a[4], a[5])
            nx, ny, nz = solve(b, -a[6], -a[7], -a[8])
            norm = (nx * nx + ny * ny + nz * nz) ** 0.5
            if norm > 0.0:
                out[i, 4], out[i, 5], out[i, 6] = nx / norm, ny / norm, nz / norm
            if lam < LAMBDA_FREE:  # on the surface: its normal is needed, no shift
                continue
            for k in range(4):  # rho, u, v, w
                g0, g1, g2 = solve(b, a[12 + 3 * k], a[13 + 3 * k], a[14 + 3 * k])
                out[i, 7 + 3 * k], out[i, 8 + 3 * k], out[i, 9 + 3 * k] = g0, g1, g2

    @njit(inline="always")
    def visit_surface(acc, j, rx, ry, rz, r2, ctx):
        surface, normal, n, inv_h = ctx
        if j < n and surface[j]:  # rows from n on are wall images
            w = value(r2, inv_h)
            return acc[0] + w * normal[j, 0], acc[1] + w * normal[j, 1], acc[2] + w * normal[j, 2], acc[3] + 1.0
        return acc

    surface_sum = make_neighbour_sum(visit_surface, skip_self=False)

    @njit(**JIT_PASS)
    def near(n, x, surface, normal, nbr, nbr_start, nbr_base, nbr_part, inv_h, r2max, out, n_near):
        nu = np.uint64(n)  # the sources are unsigned (solver.neighbours.verlet.source_index)
        for i in prange(n):
            a, _ = surface_sum(i, x[i, 0], x[i, 1], x[i, 2], x, nbr, nbr_start, nbr_base, nbr_part, r2max,
                               (0.0, 0.0, 0.0, 0.0), (surface, normal, nu, inv_h))
            norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) ** 0.5
            out[i] = a[3] > 0.0
            if norm > 0.0:
                n_near[i, 0], n_near[i, 1], n_near[i, 2] = a[0] / norm, a[1] / norm, a[2] / norm
            else:
                n_near[i, 0] = n_near[i, 1] = n_near[i, 2] = 0.0

    return sums, near


@njit(**JIT_PASS)
def _apply(x, v, rho, s, near, n_near, coef, cap, shifts):
    """Shift the particles by coef * sum (tangential near the surface, capped), fields to first order;
    returns the number of capped shifts."""
    capped = 0
    for i in prange(x.shape[0]):
        lam = s[i, 0]
        if lam < LAMBDA_FREE:
            shifts[i, 0] = shifts[i, 1] = shifts[i, 2] = 0.0
            continue
        dx, dy, dz = -coef * s[i, 1], -coef * s[i, 2], -coef * s[i, 3]
        if near[i]:  # keep the part tangent to the surface
            nx, ny, nz = n_near[i, 0], n_near[i, 1], n_near[i, 2]
            dn = dx * nx + dy * ny + dz * nz
            dx, dy, dz = dx - dn * nx, dy - dn * ny, dz - dn * nz
        d = (dx * dx + dy * dy + dz * dz) ** 0.5
        if d > cap:
            capped += 1
            f = cap / d
            dx, dy, dz = dx * f, dy * f, dz * f
        x[i, 0] += dx
        x[i, 1] += dy
        x[i, 2] += dz
        rho[i] += s[i, 7] * dx + s[i, 8] * dy + s[i, 9] * dz
        v[i, 0] += s[i, 10] * dx + s[i, 11] * dy + s[i, 12] * dz
        v[i, 1] += s[i, 13] * dx + s[i, 14] * dy + s[i, 15] * dz
        v[i, 2] += s[i, 16] * dx + s[i, 17] * dy + s[i, 18] * dz
        shifts[i, 0], shifts[i, 1], shifts[i, 2] = dx, dy, dz
    return capped


class ParticleShifting(Boundary):
    """The δ⁺ particle shifting after each step (module docstring).

    Parameters
    ----------
    reference_speed : float
        U [m/s] of Ma = U / c0 (the scene's reference speed).
    coefficient : float
        C (1: Sun et al. 2017).
    """

    name = "particle_shifting"
    columns = ("shift_max_over_dx", "shifts_capped")
    units = {"shift_max_over_dx": "1"}
    CHECKPOINT_STATE = ("capped",)
    RANK_SUMS = ("capped",)

    def __init__(self, reference_speed: float, coefficient: float = 1.0):
        if not reference_speed > 0.0:
            raise ValueError(f"particle shifting needs a reference speed > 0 (got {reference_speed!r})")
        self.reference_speed = float(reference_speed)
        self.coefficient = float(coefficient)
        self.capped = 0
        self.last_max_shift = 0.0
        self._table = None
        self._eos = None
        self._images = None  # (walls, their MirrorWalls for the shift's images): built once per walls

    def shift(self, fluid, kernel, h, dx, dt, walls=None, eos=None):
        """Shift ``fluid`` in place for a step of ``dt`` [s] (``walls`` and their ``eos``: the mirror
        images); returns the (n, 3) shifts [m]."""
        if eos is not None:
            self._eos = eos
        sums, near = make_shift_loops(kernel)
        n = fluid.n
        radius = kernel.support * h
        x, v, rho, V = fluid.x, fluid.v, fluid.rho, fluid.m / fluid.rho
        xs, vs, rhos, Vs = x, v, rho, V
        if walls is not None and n:  # the images, by the walls' own ghost code
            from .boundaries import MirrorWalls

            if self._images is None or self._images[0] is not walls:  # its own ghost rows, not the run's
                self._images = (walls, MirrorWalls(walls.planes, walls.g))
            images = self._images[1]
            k = images.select(x, radius)
            xs, vs = np.concatenate((x, np.empty((k, 3)))), np.concatenate((v, np.empty((k, 3))))
            rhos, Vs = np.concatenate((rho, np.empty(k))), np.concatenate((V, np.empty(k)))
            p = np.concatenate((self._eos.pressure(rho), np.empty(k)))  # the images' hydrostatic extrapolation
            images.update(n, self._eos.c0, self._eos.rho0, xs, vs, rhos, p, Vs)
        self._table = build_table(x, xs, radius, previous=self._table,
                                  width_hint=lattice_row_estimate(radius, dx))
        s = np.empty((n, 19))
        inv_h = 1.0 / h
        w_ref = float(kernel.value(dx * dx, inv_h))
        sums(n, xs, Vs, rhos, vs, *self._table.arrays(), inv_h, radius * radius, 1.0 / w_ref, s)
        near_surface, n_near = np.zeros(n, dtype=np.bool_), np.empty((n, 3))
        near(n, xs, s[:, 0] < LAMBDA_NEAR, np.ascontiguousarray(s[:, 4:7]), *self._table.arrays(), inv_h,
             (2.0 * h) ** 2, near_surface, n_near)
        shifts = np.empty((n, 3))
        coef = self.coefficient * 4.0 * h * self.reference_speed * dt
        self.capped += int(_apply(x, v, rho, s, near_surface, n_near, coef, MAX_SHIFT_H * h, shifts))
        self.last_max_shift = float(np.sqrt((shifts ** 2).sum(axis=1)).max()) if n else 0.0
        return shifts

    # ------------------------------------------------------------------ time loop
    def start(self, sim) -> None:
        from .layout import SingleProcess

        if not isinstance(sim.layout, SingleProcess):  # the sums would miss the other ranks' particles
            raise ValueError("particle shifting runs in one process only (no MPI slabs): its sums have no halo")
        self._eos = sim.scene.eos

    def after_step(self, sim, dt: float) -> None:
        scene = sim.scene
        self.shift(sim.fluid, scene.kernel, scene.h, scene.dx, dt, walls=scene.walls, eos=scene.eos)

    def measure(self, sim) -> dict:
        return {"shift_max_over_dx": self.last_max_shift / sim.scene.dx, "shifts_capped": self.capped}

    def record(self, sim) -> dict:
        return {"reference_speed_m_s": self.reference_speed, "coefficient": self.coefficient,
                "shifts_capped": self.capped, "max_shift_h": MAX_SHIFT_H}


__all__ = ["ParticleShifting", "make_shift_loops", "LAMBDA_FREE", "LAMBDA_NEAR", "MAX_SHIFT_H"]
