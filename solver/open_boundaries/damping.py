r"""Damping (absorbing) zone before the outlet (the DualSPHysics damping law on the perturbation).

Over :math:`x\in[x_d,x_{out}]` the *perturbation* of the uniform stream is
relaxed once per step:

.. math::
    \mathbf u\leftarrow U_\infty\hat{\mathbf x}+(\mathbf u-U_\infty\hat{\mathbf x})\,(1-\Delta t\,\sigma(x))_+,
    \qquad \sigma=\sigma_{\max}\xi^2,\quad \xi=\frac{x-x_d}{x_{out}-x_d}\in[0,1],

and, optionally, the density towards the hydrostatic still-water value
:math:`\rho_h(z)` with the same factor.  This is the DualSPHysics damping law
(:math:`\mathbf u\leftarrow\mathbf u(1-\Delta t R_{\max}\xi^2)`) applied to the
perturbation.  Defaults (scene translation): length one transverse wavelength
:math:`\lambda_T=2\pi U_\infty^2/g`, :math:`\sigma_{\max}=3g/U_\infty` [1/s].

:class:`LateralDampingZone` is the same law in a strip along a side wall (where
the Kelvin wedge, half-angle 19.47 deg = arcsin 1/3, reaches the side wall before the outlet):
:math:`\xi=|y-y_d|/w` over the strip of width :math:`w` from :math:`y_d` to the wall.
Both classes run the one loop :func:`_damp` along their axis.
"""
from dataclasses import dataclass

from .._jit import JIT_PARALLEL, njit, prange


@njit(**JIT_PARALLEL)
def _damp(x, v, rho, axis, s_start, inv_len, s_lo, s_hi, sigma_dt, U, relax_rho, z_s, rho0, k_rho):
    """Relax (u - U x, rho - rho_h) by (1 - sigma dt)_+ for s_lo <= x[:, axis] <= s_hi, with
    xi = (x[:, axis] - s_start) * inv_len (inv_len < 0 for a zone growing towards -axis); returns the count."""
    n = 0
    for i in prange(x.shape[0]):
        si = x[i, axis]
        if si >= s_lo and si <= s_hi:
            q = (si - s_start) * inv_len
            f = 1.0 - sigma_dt * q * q
            if f < 0.0:
                f = 0.0
            v[i, 0] = U + (v[i, 0] - U) * f
            v[i, 1] *= f
            v[i, 2] *= f
            if relax_rho:
                rh = rho0 + k_rho * (z_s - x[i, 2])
                rho[i] = rh + (rho[i] - rh) * f
            n += 1
    return n


@dataclass(frozen=True)
class DampingZone:
    """Damping over ``[x_start, x_end]`` [m] with peak rate ``sigma_max`` [1/s].

    ``relax_density`` also relaxes rho towards the hydrostatic value below the still-water level
    ``z_surface`` [m] (needs ``rho0`` [kg/m^3], ``c0`` [m/s], ``g_abs`` [m/s^2])."""

    x_start: float
    x_end: float
    sigma_max: float
    relax_density: bool = True
    z_surface: float = 0.0
    rho0: float = 1000.0
    c0: float = 1.0
    g_abs: float = 9.81

    def __post_init__(self):
        if not self.x_end > self.x_start:
            raise ValueError(f"damping zone [{self.x_start}, {self.x_end}] m has no length")
        if not self.sigma_max > 0.0:
            raise ValueError(f"damping sigma_max must be > 0 1/s (got {self.sigma_max})")

    def apply(self, fluid, dt: float, U: float) -> int:
        """Relax the fluid in the zone for one step ``dt`` [s] towards the stream ``U`` [m/s]; returns
        the number of particles in the zone."""
        return int(_damp(fluid.x, fluid.v, fluid.rho, 0, self.x_start, 1.0 / (self.x_end - self.x_start),
                         self.x_start, self.x_end, self.sigma_max * dt, U, self.relax_density, self.z_surface,
                         self.rho0, self.rho0 * self.g_abs / self.c0**2))


@dataclass(frozen=True)
class LateralDampingZone:
    """Damping in a strip of ``width`` [m] along the side wall at ``y_wall`` [m] (``side`` ``"min"`` or
    ``"max"``: the strip is [y_wall, y_wall + width] or [y_wall - width, y_wall]), peak rate
    ``sigma_max`` [1/s] at the wall; the other parameters as :class:`DampingZone`."""

    y_wall: float
    side: str
    width: float
    sigma_max: float
    relax_density: bool = True
    z_surface: float = 0.0
    rho0: float = 1000.0
    c0: float = 1.0
    g_abs: float = 9.81

    def __post_init__(self):
        if self.side not in ("min", "max"):
            raise ValueError(f"lateral damping side must be 'min' or 'max' (got {self.side!r})")
        if not self.width > 0.0:
            raise ValueError(f"lateral damping width must be > 0 m (got {self.width})")
        if not self.sigma_max > 0.0:
            raise ValueError(f"damping sigma_max must be > 0 1/s (got {self.sigma_max})")

    @property
    def y_start(self) -> float:
        """The strip's inner edge y_d [m] (xi = 0 there, 1 at the wall)."""
        return self.y_wall - self.width if self.side == "max" else self.y_wall + self.width

    def apply(self, fluid, dt: float, U: float) -> int:
        """Relax the fluid in the strip for one step ``dt`` [s] towards ``U`` [m/s]; returns the count."""
        y_d = self.y_start
        lo, hi = (y_d, self.y_wall) if self.side == "max" else (self.y_wall, y_d)
        inv = 1.0 / (self.y_wall - y_d)  # signed: xi grows towards the wall on either side
        return int(_damp(fluid.x, fluid.v, fluid.rho, 1, y_d, inv, lo, hi, self.sigma_max * dt, U,
                         self.relax_density, self.z_surface, self.rho0, self.rho0 * self.g_abs / self.c0**2))
