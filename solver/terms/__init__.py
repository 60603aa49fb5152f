"""Physical terms of the delta-SPH right-hand side, one module per term.

A term is a frozen dataclass (its parameters) that hands the right-hand-side
builder a pure numba *pair function* with the common signature::

    pair(i, j, rx, ry, rz, r2, F, Vj, v, rho, p, grad, par) -> (drho, ax, ay, az)

where ``(rx, ry, rz) = r_i - r_j``, ``F`` is the kernel gradient factor
(``grad_i W_ij = F r_ij``), ``Vj = m_j / rho_j`` and ``par`` the scene's
parameter vector (the term reads its own slots, starting at ``offset``).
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
