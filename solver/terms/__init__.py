"""Physical terms of the delta-SPH right-hand side, one module per term.

A term is a frozen dataclass (its parameters) that hands the right-hand-side
builder a pure numba *pair function* with the common signature::

    pair(j, rx, ry, rz, r2, FV, si, v, rho, p, grad, par) -> (drho, fx, fy, fz)

where ``(rx, ry, rz) = r_i - r_j``, ``FV = F_ij V_j`` with the kernel gradient
factor ``F`` (``grad_i W_ij = F r_ij``) and ``V_j = m_j / rho_j``, ``si`` the
destination's state loaded once per particle ``(u_i, v_i, w_i, rho_i, p_i,
<grad rho>_i)`` (8 floats), ``v, rho, p, grad`` the source arrays and ``par``
the scene's parameter vector (the term reads its own slots from ``offset``).
Momentum terms return a *force density* ``f``: the pass divides the summed
``f`` by ``rho_i`` once, ``du_i/dt = f_i / rho_i + body``.  Loading ``si``
once and dividing once keep the fused loop as fast as a hand-written one.
Body forces (gravity) use ``body(i, x, v, par) -> (ax, ay, az)``.  The
builder fuses the pair functions of the terms a scene names into one loop; a
term that is not named contributes no code.
"""
from .continuity import Continuity
from .density_diffusion import AntuonoDensityDiffusion, MolteniColagrossiDensityDiffusion
from .eos import LinearEOS
from .gravity import Gravity
from .pressure_gradient import PressureGradient
from .viscosity import ArtificialViscosity

__all__ = [
    "Continuity",
    "AntuonoDensityDiffusion",
    "MolteniColagrossiDensityDiffusion",
    "LinearEOS",
    "Gravity",
    "PressureGradient",
    "ArtificialViscosity",
]
