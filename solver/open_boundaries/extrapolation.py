r"""Zero-gradient extrapolation of the fluid state into outflow particles through mirrored nodes.

For an outflow particle at :math:`\mathbf r_b` past the outlet plane :math:`x=x_{out}` the
mirror node across the plane, :math:`\mathbf r_m=(2x_{out}-x_b,\ y_b,\ z_b)`, lies in the
fluid (Tafuni et al. 2018).  Its state is the zeroth-order (Shepard) interpolation of the
fluid particles :math:`j` within the kernel support :math:`3h` of :math:`\mathbf r_m`,

.. math::
    \mathbf u_b=\frac{\sum_j W_{mj}V_j\,\mathbf u_j}{\sum_j W_{mj}V_j},\qquad
    \rho_b=\frac{\sum_j W_{mj}V_j\big[\rho_j+\mathbf G\cdot(\mathbf r_m-\mathbf r_j)\big]}
               {\sum_j W_{mj}V_j}+\mathbf G\cdot(\mathbf r_b-\mathbf r_m),
    \qquad \mathbf G=\frac{\rho_0\,\mathbf g}{c_0^2},

with :math:`V_j=m_j/\rho_j`.  The density is interpolated after removing the hydrostatic
gradient :math:`\mathbf G` (the gradient of :math:`\rho=\rho_0+\rho_0|g|(\eta-z)/c_0^2`
for *any* local level :math:`\eta`) and the gradient is added back at the particle: a
hydrostatic field of any local depth is reproduced exactly, also where the support is cut
by the bed or the free surface, where a plain Shepard average of :math:`\rho` would be
biased by :math:`\sim\rho_0|g|h/(2c_0^2)` (6 % of :math:`\rho_0 g H` at the bed of a
10 dx deep channel).  Deviations from hydrostatics (the dynamic pressure of the outflow)
are carried to zeroth order.  Velocity and the reduced density are thus extrapolated with
zero normal gradient; :math:`\mathbf G\cdot(\mathbf r_b-\mathbf r_m)` vanishes for
gravity normal to the outlet's normal and is kept for a tilted gravity.

A node with no fluid neighbour is flagged (``orphan[b] = 1``) and its state left unchanged;
:class:`~.outflow.FreeOutflow` deletes such rows at the next rebuild.  Tafuni et al. use a first-order (Liu-Liu)
correction with a determinant threshold; the hydrostatic reduction here is exact for the
dominant, vertical, gradient at no cost and needs no matrix inversion.
"""
from functools import lru_cache

from .._jit import njit, prange


@lru_cache(maxsize=None)
def make_mirror_extrapolation(kernel_value):
    """The extrapolation loop for a kernel's ``value(r2, inv_h)`` (one compiled loop per kernel)."""

    @njit(parallel=True, fastmath=True)
    def extrapolate(x_b, x_m, x_src, v_src, rho_src, V_src, nbr, cnt, inv_h, r2max, G, v_out, rho_out, orphan):
        """Write the mirrored state of each node ``x_m[b]`` into ``v_out[b]``, ``rho_out[b]``; where no
        source is within the support they are left unchanged and ``orphan[b] = 1``; returns that count."""
        kept = 0
        for b in prange(x_m.shape[0]):
            orphan[b] = 0
            xm0 = x_m[b, 0]
            xm1 = x_m[b, 1]
            xm2 = x_m[b, 2]
            s = 0.0
            u0 = u1 = u2 = 0.0
            r = 0.0
            for k in range(cnt[b]):
                j = nbr[b, k]
                rx = xm0 - x_src[j, 0]
                ry = xm1 - x_src[j, 1]
                rz = xm2 - x_src[j, 2]
                r2 = rx * rx + ry * ry + rz * rz
                if r2 >= r2max:
                    continue
                w = kernel_value(r2, inv_h) * V_src[j]
                s += w
                u0 += w * v_src[j, 0]
                u1 += w * v_src[j, 1]
                u2 += w * v_src[j, 2]
                r += w * (rho_src[j] + G[0] * rx + G[1] * ry + G[2] * rz)
            if s > 0.0:
                inv = 1.0 / s
                v_out[b, 0] = u0 * inv
                v_out[b, 1] = u1 * inv
                v_out[b, 2] = u2 * inv
                rho_out[b] = r * inv + (G[0] * (x_b[b, 0] - xm0) + G[1] * (x_b[b, 1] - xm1)
                                        + G[2] * (x_b[b, 2] - xm2))
            else:
                orphan[b] = 1
                kept += 1
        return kept

    return extrapolate
