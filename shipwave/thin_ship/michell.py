"""Michell's wave resistance of a thin ship and Havelock's far-field wave amplitude.

Michell (1898), in the form of Tuck (1989, J. Eng. Math. 23) and Newman (*Marine Hydrodynamics*, §6.19):

.. math::
    R_w=\\frac{4\\rho g^2}{\\pi U^2}\\int_1^\\infty |I(\\lambda)|^2\\frac{\\lambda^2}{\\sqrt{\\lambda^2-1}}\\,d\\lambda,
    \\qquad C_w=\\frac{R_w}{\\tfrac12\\rho U^2 S},

with :math:`I(\\lambda)` of :mod:`.hulls` [m^2], :math:`K_0=g/U^2` [1/m], U [m/s], S the wetted
surface of the whole hull [m^2] (Cw is dimensionless and independent of rho).

Havelock's far field (Havelock 1934): behind the ship the free waves are
:math:`\\zeta=\\mathrm{Re}\\int_{-\\pi/2}^{\\pi/2}A(\\theta)e^{iK_0\\sec^2\\theta(x\\cos\\theta+y\\sin\\theta)}d\\theta`
with :math:`A=(2K_0/\\pi)\\sec^3\\theta\\,\\overline{I(\\sec\\theta)}` [m], and the energy flux they carry
away gives :math:`R_w=\\tfrac\\pi2\\rho U^2\\int|A|^2\\cos^3\\theta\\,d\\theta` -- the same number
(:func:`havelock_resistance` evaluates it independently, in t = tan(theta), as a check).

Quadrature of the Michell integral.  The square-root singularity at lambda = 1 is removed by
lambda = cosh u (integrand |I|^2 cosh^2 u) on [1, 2]; beyond, lambda itself.  |I|^2 oscillates in
lambda with periods down to 2 pi/(K0 L) (the interference of bow and stern), so both parts use
Gauss-Legendre panels no wider than a quarter of that period.  Because the hull pierces the
free surface, |I|^2 decays only algebraically (|I| ~ lambda^-3: the z integral gives 1/(K0 lambda^2),
the x integral the waterline ends' 1/(K0 lambda)), so the integrand ~ c lambda^-5 and the part
beyond the last node Lambda is added as <integrand lambda^5>/(4 Lambda^4), the mean taken over
the last quarter of the range.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["MichellResult", "michell_resistance", "havelock_amplitude", "havelock_resistance", "froude_scales"]

#: Gauss-Legendre nodes per panel (panels are a quarter oscillation period wide: far more than enough)
_NODES = 8


def froude_scales(fn, length, gravity):
    """U = Fn sqrt(g L) [m/s] and K0 = g/U^2 [1/m]."""
    U = fn * math.sqrt(gravity * length)
    return U, gravity / (U * U)


def _panels(a, b, width):
    """Gauss-Legendre nodes and weights on [a, b] with panels of at most ``width``."""
    n = max(1, int(math.ceil((b - a) / width)))
    edges = np.linspace(a, b, n + 1)
    g, w = np.polynomial.legendre.leggauss(_NODES)
    half = 0.5 * np.diff(edges)[:, None]
    x = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half * g[None, :]
    return x.ravel(), (half * w[None, :]).ravel()


@dataclass
class MichellResult:
    """Michell wave resistance of one hull at one speed.

    Attributes
    ----------
    Cw : float
        R_w / (1/2 rho U^2 S) (dimensionless).
    Rw_over_rho : float
        R_w / rho [m^4/s^2] (N per kg/m^3).
    wetted_surface : float
        S [m^2], both sides below z = 0.
    U, K0 : float
        Speed [m/s] and K0 = g/U^2 [1/m].
    lambda_max : float
        Last quadrature node of lambda = sec(theta); the tail beyond is added analytically.
    tail_fraction : float
        Share of the integral from the tail estimate beyond lambda_max.
    n_nodes : int
    """

    Cw: float
    Rw_over_rho: float
    wetted_surface: float
    U: float
    K0: float
    lambda_max: float
    tail_fraction: float
    n_nodes: int


def michell_resistance(hull, fn, length=None, gravity=1.0, lambda_max=None):
    """Michell's wave resistance of ``hull`` (:mod:`.hulls`) at Froude number ``fn``.

    Parameters
    ----------
    hull : WigleyHull or ElementHull
    fn : float
        Froude number U / sqrt(g L).
    length : float, optional
        L of the Froude number [m] (default: the hull's length).
    gravity : float
        g [m/s^2] (default 1: lengths in L, times in sqrt(L/g)).
    lambda_max : float, optional
        Last node in lambda (default 64, with |I|^2 lambda^2 there ~ 1e-9 of its peak for the Wigley).
    """
    L = hull.L if length is None else length
    U, K0 = froude_scales(fn, L, gravity)
    lam_max = 32.0 if lambda_max is None else float(lambda_max)
    width = 0.5 * 2.0 * math.pi / (K0 * max(hull.L, 1e-300))
    u1 = math.acosh(2.0)
    u, wu = _panels(0.0, u1, width / math.sinh(u1))  # d lambda/du <= sinh(u1)
    lam_a = np.cosh(u)
    lam_b, wb = _panels(2.0, lam_max, width)
    Ia = hull.michell_I(lam_a, K0)
    Ib = hull.michell_I(lam_b, K0)
    ga = np.abs(Ia) ** 2 * lam_a**2  # |I|^2 cosh^2 u
    gb = np.abs(Ib) ** 2 * lam_b**2 / np.sqrt(lam_b**2 - 1.0)
    body = float(np.dot(wu, ga) + np.dot(wb, gb))
    last = lam_b >= 0.75 * lam_max
    mean_c = float(np.dot(wb[last], gb[last] * lam_b[last] ** 5) / wb[last].sum())
    tail = mean_c / (4.0 * lam_max**4)
    integral = body + tail
    Rw = 4.0 * gravity**2 / (math.pi * U * U) * integral
    S = hull.wetted_surface()
    return MichellResult(Cw=Rw / (0.5 * U * U * S), Rw_over_rho=Rw, wetted_surface=S, U=U, K0=K0,
                         lambda_max=lam_max, tail_fraction=tail / integral, n_nodes=lam_a.size + lam_b.size)


def havelock_amplitude(hull, K0, theta):
    """Far-field free-wave amplitude A(theta) = (2 K0/pi) sec^3(theta) conj I(sec theta) [m]."""
    theta = np.asarray(theta, dtype=float)
    s = 1.0 / np.cos(theta)
    return (2.0 * K0 / math.pi) * s**3 * np.conj(hull.michell_I(np.abs(s), K0).reshape(s.shape))


def havelock_resistance(hull, fn, length=None, gravity=1.0, t_max=400.0):
    """R_w / rho [m^4/s^2] from the wave amplitude: (pi/2) U^2 int |A(theta)|^2 cos^3(theta) d theta.

    Evaluated in t = tan(theta) (d theta = dt/(1+t^2)) on [-t_max, t_max] with Gauss-Legendre panels
    (a different variable and quadrature from :func:`michell_resistance`, so the two agree only if
    the amplitude and the resistance are consistent); |A|^2 cos^3 theta d theta ~ t^-5 dt beyond."""
    L = hull.L if length is None else length
    U, K0 = froude_scales(fn, L, gravity)
    width = 0.25 * 2.0 * math.pi / (K0 * hull.L)
    t, w = _panels(0.0, t_max, width)
    th = np.arctan(t)
    A = havelock_amplitude(hull, K0, th)
    g = np.abs(A) ** 2 * np.cos(th) ** 3 / (1.0 + t * t)
    last = t >= 0.75 * t_max
    tail = float(np.dot(w[last], g[last] * t[last] ** 5) / w[last].sum()) / (4.0 * t_max**4)
    # |A(-theta)| = |A(theta)|: twice the half range
    return 0.5 * math.pi * U * U * 2.0 * (float(np.dot(w, g)) + tail)
