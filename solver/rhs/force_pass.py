r"""Pass 2: continuity and momentum for every destination particle, fused.

One gather loop over each particle's neighbours calls the (already fused)
pair function of the scene's terms, accumulates in registers and writes the
density rate and acceleration once per particle: no scatter, no atomics.
Body forces are added after the loop.
"""
from .._jit import njit, prange
from ..neighbours.verlet import source_index, table_row


def make_force_pass(grad_factor, pair, body):
    """Build the pass-2 loop for a kernel, a fused pair function and a fused body force."""

    @njit(parallel=True, fastmath=True)
    def force_pass(n_dest, x, v, rho, p, V, grad, nbr, nbr_start, nbr_base, nbr_part, inv_h, r2max, par, drho, acc, npairs):
        for i in prange(n_dest):
            xi = x[i, 0]
            yi = x[i, 1]
            zi = x[i, 2]
            rhoi = rho[i]
            si = (v[i, 0], v[i, 1], v[i, 2], rhoi, p[i], grad[i, 0], grad[i, 1], grad[i, 2])
            d = 0.0
            ax = 0.0
            ay = 0.0
            az = 0.0
            n = 0
            row, part, base0, base1 = table_row(nbr, nbr_start, nbr_base, nbr_part, i)
            for k in range(row.shape[0]):
                j = source_index(row, k, part, base0, base1)
                rx = xi - x[j, 0]
                ry = yi - x[j, 1]
                rz = zi - x[j, 2]
                r2 = rx * rx + ry * ry + rz * rz
                if r2 >= r2max or r2 == 0.0:
                    continue
                n += 1
                FV = grad_factor(r2, inv_h) * V[j]
                c0, c1, c2, c3 = pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par)
                d += c0
                ax += c1
                ay += c2
                az += c3
            b0, b1, b2 = body(i, x, v, par)
            npairs[i] = n
            drho[i] = d
            inv_rho = 1.0 / rhoi
            acc[i, 0] = ax * inv_rho + b0
            acc[i, 1] = ay * inv_rho + b1
            acc[i, 2] = az * inv_rho + b2

    return force_pass


def fuse_pairs(pairs):
    """Fold pair functions into one that returns the sum of their contributions."""
    if not pairs:
        @njit(inline="always")
        def none(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
            return 0.0, 0.0, 0.0, 0.0

        return none
    fused = pairs[0]
    for nxt in pairs[1:]:
        fused = _add_pairs(fused, nxt)
    return fused


def _add_pairs(f, g):
    @njit(inline="always")
    def both(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par):
        a0, a1, a2, a3 = f(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par)
        b0, b1, b2, b3 = g(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par)
        return a0 + b0, a1 + b1, a2 + b2, a3 + b3

    return both


def fuse_bodies(bodies):
    """Fold body-force functions into one (zero if the scene has none)."""
    if not bodies:
        @njit(inline="always")
        def none(i, x, v, par):
            return 0.0, 0.0, 0.0

        return none
    fused = bodies[0]
    for nxt in bodies[1:]:
        fused = _add_bodies(fused, nxt)
    return fused


def _add_bodies(f, g):
    @njit(inline="always")
    def both(i, x, v, par):
        a0, a1, a2 = f(i, x, v, par)
        b0, b1, b2 = g(i, x, v, par)
        return a0 + b0, a1 + b1, a2 + b2

    return both
