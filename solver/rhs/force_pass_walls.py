r"""Pass 2 with boundary-integral walls: the renormalised divergence and pressure gradient.

Near a body (De Leffe et al. 2009; Ferrand et al. 2013), with :math:`\gamma_i` and the element sums of
:func:`solver.boundaries.boundary_integrals.make_element_sums` and a fixed wall
(:math:`\mathbf u_s=0`):

.. math::
    \frac{d\rho_i}{dt} = \frac{1}{\gamma_i}\Big[-\rho_i\sum_j(\mathbf u_j-\mathbf u_i)\cdot\nabla_iW_{ij}V_j
        - \rho_i\sum_s(\mathbf u_i\cdot\mathbf n_s)W_{is}S_s\Big] + \delta\text{-term},

    \frac{d\mathbf u_i}{dt} = \frac{1}{\rho_i\gamma_i}\Big[-\sum_j(p_j+p_i)\nabla_iW_{ij}V_j
        + \sum_s(p_s+p_i)W_{is}S_s\mathbf n_s\Big] + \mathbf g + \alpha\text{-term}.

The scene's pair terms come in two fused groups: those renormalised by
:math:`1/\gamma_i` (continuity, pressure; ``shepard_renormalised = True``) and
the others (δ and α terms: no wall contribution, not renormalised).

``difference_form=True`` uses :math:`(p_j-p_i)` and :math:`(p_s-p_i)` instead
(the zeroth-order consistent fallback): it equals the symmetric form plus
:math:`2p_i\boldsymbol\epsilon_i/(\rho_i\gamma_i)` with the discrete mismatch
:math:`\boldsymbol\epsilon_i=\sum_j\nabla_iW_{ij}V_j-\sum_sW_{is}S_s\mathbf n_s`, so it
removes the spurious lattice force at depth.  It is blended in with
:math:`\beta=\min(1,(1-\gamma_i)/0.05)` so that the force is continuous where the
first element enters a particle's support.  Far from bodies (no element
within reach) :math:`\gamma_i=1` and the pass is the plain pass 2.
"""
from .._jit import njit, prange
from ..neighbours.verlet import source_index, table_row

from ..boundaries.boundary_integrals import GAMMA_MIN

#: the difference form is blended in over 1 - gamma in [0, DIFFERENCE_BLEND] (gamma = 0.95 at d ~ 1.1 h)
DIFFERENCE_BLEND = 0.05
INV_BLEND = 1.0 / DIFFERENCE_BLEND


def make_force_pass_walls(grad_factor, pair_renorm, pair_plain, body, element_sums, difference_form):
    """Build the wall-aware pass-2 loop (one write per particle, no atomics)."""

    @njit(parallel=True, fastmath=True)
    def force_pass(n_dest, x, v, rho, p, V, grad, nbr, nbr_start, nbr_base, nbr_part, inv_h, r2max, par, drho, acc, npairs,
                   estart, eidx, ec, en, et1, et2, ehalf, earea, ep, gamma):
        for i in prange(n_dest):
            xi = x[i, 0]
            yi = x[i, 1]
            zi = x[i, 2]
            rhoi = rho[i]
            pi = p[i]
            si = (v[i, 0], v[i, 1], v[i, 2], rhoi, pi, grad[i, 0], grad[i, 1], grad[i, 2])
            dr = fx = fy = fz = 0.0  # renormalised group
            dp = qx = qy = qz = 0.0  # plain group
            sx = sy = sz = 0.0  # sum grad W V (for the difference form)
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
                a0, a1, a2, a3 = pair_renorm(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par)
                b0, b1, b2, b3 = pair_plain(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par)
                dr += a0
                fx += a1
                fy += a2
                fz += a3
                dp += b0
                qx += b1
                qy += b2
                qz += b3
                if difference_form:
                    sx += FV * rx
                    sy += FV * ry
                    sz += FV * rz
            e0 = estart[i]
            e1 = estart[i + 1]
            gam = 1.0
            if e1 > e0:
                gam, gx, gy, gz, un, px, py, pz = element_sums(xi, yi, zi, si[0], si[1], si[2], e0, e1, eidx, ec,
                                                               en, et1, et2, ehalf, earea, ep, inv_h, r2max)
                dr -= rhoi * un
                fx += px + pi * gx
                fy += py + pi * gy
                fz += pz + pi * gz
                if difference_form:
                    # blended in with 1 - gamma so that the force stays continuous where a particle's
                    # first element enters its support (gamma = 1 there)
                    beta = 2.0 * pi * min(1.0, (1.0 - gam) * INV_BLEND)
                    fx += beta * (sx - gx)
                    fy += beta * (sy - gy)
                    fz += beta * (sz - gz)
            gamma[i] = gam
            inv_g = 1.0 / max(gam, GAMMA_MIN)
            b0, b1, b2 = body(i, x, v, par)
            npairs[i] = n
            drho[i] = dr * inv_g + dp
            inv_rho = 1.0 / rhoi
            acc[i, 0] = (fx * inv_g + qx) * inv_rho + b0
            acc[i, 1] = (fy * inv_g + qy) * inv_rho + b1
            acc[i, 2] = (fz * inv_g + qz) * inv_rho + b2

    return force_pass
