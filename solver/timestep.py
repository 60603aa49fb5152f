r"""Time-step limits (Antuono et al. 2012; Adami et al. 2012; Sun et al. 2017).

.. math::
    \Delta t=\min\Big(\mathrm{CFL}\,\frac{h}{c_0+|\mathbf u|_{\max}},\;
                     0.25\sqrt{h/|\mathbf a|_{\max}}\Big)

The acoustic limit on :math:`h` with CFL 1.5 keeps a factor ~2 below the RK4
stability bound of this scheme (CFL ≈ 3.3 from a lattice von Neumann
analysis).  The viscous limit :math:`0.125h^2/\nu` with
:math:`\nu=\alpha hc_0/10` equals :math:`1.25h/(\alpha c_0)` and is never
active for :math:`\alpha\le0.1`, so it is not evaluated.
"""
import numpy as np


def max_norm(a: np.ndarray) -> float:
    """Largest row norm of an (n, 3) array (0 for an empty array)."""
    if a.shape[0] == 0:
        return 0.0
    return float(np.sqrt(np.einsum("ij,ij->i", a, a).max()))


def stable_dt(h: float, c0: float, cfl: float, u_max: float, a_max: float) -> tuple:
    """Return ``(dt, limiter)``; ``limiter`` is ``'acoustic'`` or ``'force'``."""
    dt_ac = cfl * h / (c0 + u_max)
    dt_f = 0.25 * np.sqrt(h / a_max) if a_max > 0.0 else np.inf
    return (dt_ac, "acoustic") if dt_ac <= dt_f else (float(dt_f), "force")
