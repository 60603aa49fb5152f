r"""Linear standing wave in a closed rectangular tank: the initial state, the free-surface elevation at the
end walls and the damped-cosine fit that gives its period and decay rate.

**Linear theory** (Lamb, *Hydrodynamics*, 6th ed., 1932, Ch. IX, Arts. 227-228).  Still water of depth H
[m] on a bed at z = z_b, walls at x = 0 and x = L [m].  The n-th mode, with the wavenumber k = n pi / L
[1/m] (u = 0 on both walls), has the elevation and velocity potential

.. math::

    \eta(x, t) = a \cos kx \,\sin\omega t, \qquad
    \phi(x, z, t) = \frac{a\omega}{k}\,\frac{\cosh k(z - z_b)}{\sinh kH}\,\cos kx\,\cos\omega t,

    \omega^2 = g k \tanh kH, \qquad T = 2\pi/\omega

(the kinematic condition :math:`\eta_t = \phi_z` and the dynamic one :math:`\phi_t + g\eta = 0` at the
still level, together).  At t = 0 the surface is flat and the pressure hydrostatic (:math:`\phi_t = 0`),
so the still-water lattice with :math:`u = \nabla\phi` is the wave's exact linear initial state:

.. math::

    u = -a\omega\,\frac{\cosh k(z - z_b)}{\sinh kH}\,\sin kx, \qquad
    w = a\omega\,\frac{\sinh k(z - z_b)}{\sinh kH}\,\cos kx .

**Decay.**  A kinematic viscosity nu [m^2/s] damps the amplitude as :math:`e^{-\gamma t}` with
:math:`\gamma = 2\nu k^2` [1/s] (Lamb, Art. 348; over a free-slip bed and walls the rate does not depend
on the depth: the dissipation :math:`\mu\oint\partial_n|u|^2\,dS` of the irrotational flow comes from the
free surface alone).  An SPH scheme's artificial viscosity alpha acts in the bulk as
:math:`\nu = \alpha h c_0 / 10` (3D; Monaghan 2005), its density diffusion and the kernel truncation at
the surface add their own (Colagrossi, Souto-Iglesias, Antuono & Marrone 2013, Phys. Rev. E 87, 023302):
the measured rate is the scheme's, :func:`viscous_decay_rate` gives the bulk estimate for context.

**Measurement.**  The elevation at the two end walls, :math:`\eta(0)` and :math:`\eta(L)`, by the
colour-function level set C = 0.5 (:func:`shipwave.extract.colour.surface_elevation`, with the fluid's
mirror images in the walls so that the column on a wall sees a full support; it weighs each particle by
its own volume m/rho, so two lattices need nothing more).  Their half difference
:math:`s = (\eta(0) - \eta(L))/2` is the odd modes' (:math:`\cos k_n L = -1`): the first mode, without
the even second-order harmonic (:math:`\cos 2kx`, equal at both ends) or the level's offset (the C = 0.5
surface sits about dx/2 above the top particles).  :func:`fit_damped_cosine` fits

.. math::

    s(t) = A\,e^{-\gamma t}\cos(\omega_d t + \varphi) + c

by least squares: the period :math:`T = 2\pi/\omega_d` [s] and the decay rate gamma [1/s], with their
standard errors from the fit's covariance (:math:`\omega_d^2 = \omega^2 - \gamma^2`: at
:math:`\gamma/\omega \sim 10^{-3}` the damped and undamped periods agree to :math:`10^{-6}`).
:func:`modal_amplitude` projects the elevation sampled across the tank on :math:`\cos kx`, a cross-check
that averages over all columns.  SI units throughout.
"""
from __future__ import annotations

import math

import numpy as np

from ._common import AnalysisError


# ---------------------------------------------------------------------------------------- linear theory
def wavenumber(length: float, mode: int = 1) -> float:
    """k = n pi / L [1/m] of the n-th standing mode between walls ``length`` [m] apart."""
    return mode * math.pi / float(length)


def angular_frequency(k: float, depth: float, g: float = 9.81) -> float:
    """omega = sqrt(g k tanh kH) [rad/s] (Lamb, Art. 228)."""
    return math.sqrt(g * k * math.tanh(k * depth))


def linear_period(length: float, depth: float, g: float = 9.81, mode: int = 1) -> float:
    """T = 2 pi / sqrt(g k tanh kH) [s] of the n-th mode in a tank ``length`` [m] long, ``depth`` [m] deep."""
    return 2.0 * math.pi / angular_frequency(wavenumber(length, mode), depth, g)


def viscous_decay_rate(nu: float, k: float) -> float:
    """gamma = 2 nu k^2 [1/s]: the amplitude's decay under a kinematic viscosity ``nu`` [m^2/s] (Lamb, Art. 348)."""
    return 2.0 * float(nu) * float(k) ** 2


def initial_velocity(x: np.ndarray, length: float, depth: float, amplitude: float, g: float = 9.81,
                     mode: int = 1, z_bed: float = 0.0, x_wall: float = 0.0) -> np.ndarray:
    """u = grad phi [m/s] at positions ``x`` (N, 3) [m] at the phase of zero elevation (the module's
    docstring): the surface then rises at the wall ``x_wall`` (eta = a sin omega t there)."""
    x = np.asarray(x, dtype=float)
    k = wavenumber(length, mode)
    omega = angular_frequency(k, depth, g)
    kx, kz = k * (x[:, 0] - x_wall), k * (x[:, 2] - z_bed)
    scale = amplitude * omega / math.sinh(k * depth)
    u = np.zeros_like(x)
    u[:, 0] = -scale * np.cosh(kz) * np.sin(kx)
    u[:, 2] = scale * np.sinh(kz) * np.cos(kx)
    return u


# ---------------------------------------------------------------------------------------- measurement
def surface_elevations(columns_xy, x, volume, h, kernel, walls, dx):
    """eta [m] (the C = 0.5 level) at the (n, 2) columns ``columns_xy`` [m] for particles ``x`` [m] of
    volumes ``volume`` [m^3], with their images in the ``walls`` ``{axis: (lo, hi)}``
    (:func:`shipwave.extract.images.walls_from_scene`); ``kernel`` a solver kernel, ``h`` [m]."""
    from ..extract.colour import surface_elevation
    from ..extract.images import wall_images

    x_all, v_all = wall_images(x, volume, walls, kernel.support * h)
    eta, _ = surface_elevation(np.asarray(columns_xy, dtype=float), x_all, v_all, h, kernel=kernel.name, dx=dx)
    return eta


class ElevationRecorder:
    """A :meth:`solver.Simulation.add_callback` callback: the elevation at the two end walls (x = lo, hi
    of the x walls, y mid-tank) and at ``n_columns`` evenly spaced columns (cell centres) across the tank.

    ``rows``: dicts of ``t`` [s], ``eta_lo``, ``eta_hi`` [m] and ``eta_columns`` (list [m])."""

    def __init__(self, walls, y_mid, dx, n_columns=0):
        self.walls, self.dx = walls, float(dx)
        lo, hi = walls[0]
        if lo is None or hi is None:
            raise AnalysisError("a standing wave needs walls at both x ends (x min and x max). Fix: give both.")
        self.x_lo, self.x_hi = float(lo), float(hi)
        xc = self.x_lo + (np.arange(n_columns) + 0.5) * (self.x_hi - self.x_lo) / max(n_columns, 1)
        self.columns_x = xc
        xs = np.concatenate(([self.x_lo, self.x_hi], xc))
        self.points = np.column_stack([xs, np.full(xs.size, float(y_mid))])
        self.rows = []

    def __call__(self, sim):
        f, s = sim.fluid, sim.scene
        eta = surface_elevations(self.points, f.x, f.m / f.rho, s.h, s.kernel, self.walls, self.dx)
        self.rows.append({"t": float(sim.time), "eta_lo": float(eta[0]), "eta_hi": float(eta[1]),
                          "eta_columns": [float(e) for e in eta[2:]]})

    def series(self):
        """``(t, s)``: the times [s] and the odd modes' end-wall elevation s = (eta_lo - eta_hi)/2 [m]."""
        t = np.array([r["t"] for r in self.rows])
        return t, 0.5 * (np.array([r["eta_lo"] for r in self.rows]) - np.array([r["eta_hi"] for r in self.rows]))

    def modal_series(self, k):
        """``(t, a_1)``: the projection (2/N) sum_j eta_j cos(k (x_j - x_lo)) of the N columns [m]."""
        t = np.array([r["t"] for r in self.rows])
        eta = np.array([r["eta_columns"] for r in self.rows])
        return t, modal_amplitude(eta, self.columns_x - self.x_lo, k)


def modal_amplitude(eta, x_from_wall, k):
    """The cos(kx) coefficient (2/N) sum_j eta_j cos(k x_j) [m] of elevations ``eta`` (..., N) [m] at N
    evenly spaced cell-centre columns ``x_from_wall`` [m] (the midpoint rule of (2/L) int eta cos kx dx;
    a uniform offset of the level drops out: the cosines of the centres sum to 0)."""
    c = np.cos(k * np.asarray(x_from_wall, dtype=float))
    return (2.0 / c.size) * np.asarray(eta, dtype=float) @ c


def fit_damped_cosine(t, s, omega_guess, t_start=0.0):
    """Least-squares fit of s(t) = A exp(-gamma t) cos(omega t + phase) + c to the samples with
    t >= ``t_start`` [s]; ``omega_guess`` [rad/s] (linear theory) seeds it, refined first by the peak
    of the signal's periodogram near it.  Returns a dict: ``period_s``, ``omega_rad_s``,
    ``decay_rate_1_s`` (gamma), ``amplitude_m`` (A), ``phase_rad``, ``offset_m`` (c), their standard
    errors (``*_stderr``), ``residual_rms_over_amplitude`` and ``n_samples``, ``n_periods`` (the
    window's length in periods).  AnalysisError where the fit fails or the window holds under two periods."""
    from scipy.optimize import curve_fit

    t, s = np.asarray(t, dtype=float), np.asarray(s, dtype=float)
    keep = (t >= t_start) & np.isfinite(s)
    t, s = t[keep], s[keep]
    if t.size < 8 or (t[-1] - t[0]) * omega_guess / (2 * math.pi) < 2.0:
        raise AnalysisError(f"the elevation record holds {t.size} samples over {t[-1] - t[0] if t.size else 0:.3g} s, "
                            "under two periods: no period can be fitted. Fix: run longer.")
    # the seed: the frequency of the largest periodogram value within +-30 % of the guess (a guess off
    # by a few per cent would otherwise land the fit on a neighbouring local minimum), the amplitude and
    # phase of that frequency's projection
    sc = s - s.mean()
    omegas = omega_guess * np.linspace(0.7, 1.3, 601)
    proj = np.exp(-1j * np.outer(omegas, t)) @ sc
    w0 = float(omegas[np.argmax(np.abs(proj))])
    c0 = 2.0 * proj[np.argmax(np.abs(proj))] / t.size
    p0 = [float(abs(c0)), 0.0, w0, float(np.angle(c0)), float(s.mean())]

    def model(tt, amp, gamma, omega, phase, offset):
        return amp * np.exp(-gamma * tt) * np.cos(omega * tt + phase) + offset

    try:
        popt, pcov = curve_fit(model, t, s, p0=p0, maxfev=20000)
    except (RuntimeError, ValueError) as exc:
        raise AnalysisError(f"the damped-cosine fit did not converge ({exc}). Fix: check the elevation record "
                            "(NaN columns, a wave that broke).") from None
    amp, gamma, omega, phase, offset = popt
    if amp < 0:  # the same curve with the phase turned by pi
        amp, phase = -amp, phase + math.pi
    phase = (phase + math.pi) % (2 * math.pi) - math.pi
    err = np.sqrt(np.clip(np.diag(pcov), 0.0, None))
    resid = s - model(t, *popt)
    return {"period_s": 2 * math.pi / omega, "period_s_stderr": 2 * math.pi * err[2] / omega**2,
            "omega_rad_s": float(omega), "omega_rad_s_stderr": float(err[2]),
            "decay_rate_1_s": float(gamma), "decay_rate_1_s_stderr": float(err[1]),
            "amplitude_m": float(amp), "amplitude_m_stderr": float(err[0]), "phase_rad": float(phase),
            "offset_m": float(offset), "offset_m_stderr": float(err[4]),
            "residual_rms_over_amplitude": float(np.sqrt(np.mean(resid**2)) / amp),
            "n_samples": int(t.size), "n_periods": float((t[-1] - t[0]) * omega / (2 * math.pi))}


__all__ = ["ElevationRecorder", "angular_frequency", "fit_damped_cosine", "initial_velocity", "linear_period",
           "modal_amplitude", "surface_elevations", "viscous_decay_rate", "wavenumber"]
