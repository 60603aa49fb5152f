"""Free-wave (Kelvin) elevation of a thin ship: the wave part of the linear solution.

Each centre-plane source of flux 2U f_x dA is a Kelvin (Havelock) source; by residue calculus on
the Rayleigh-damped Fourier representation its waves are (derived here; Havelock 1932,
Newman 1977 §6.19, Tuck 1989)

.. math::
    \\zeta_w(x,y)=\\frac{2K_0}{\\pi}\\,\\mathrm{Re}\\int_{-\\pi/2}^{\\pi/2}\\sec^3\\theta\\;
    J(\\theta;\\,x+y\\tan\\theta)\\;e^{iK_0\\sec^2\\theta\\,(x\\cos\\theta+y\\sin\\theta)}\\,d\\theta,

with :math:`J(\\theta;x_c)` of :mod:`.hulls`: only the sources with :math:`x'<x_c=x+y\\tan\\theta`
(the Heaviside factor of each elementary wave, which keeps every wave downstream of its source).
Far behind the ship :math:`J=\\overline{I(\\sec\\theta)}` and the field is Havelock's plane-wave
sum with :math:`A(\\theta)` (:func:`.michell.havelock_amplitude`).  Frame: the scene's (bow at
x = 0, x downstream, y transverse, z up); x, y, zeta in m, K0 = g/U^2 in 1/m.

In t = tan(theta): :math:`\\sec^3\\theta\\,d\\theta=\\sqrt{1+t^2}\\,dt` and the phase is
:math:`K_0\\sqrt{1+t^2}\\,(x+yt)`.  The waterline radiates arbitrarily short diverging waves, so a
point value converges only slowly in t_max (default 32, where it is converged: 16 and 64 change
the cut values by < 3e-7, measured in docs/validation.md); for comparison with SPH the integrand
is band-limited by :math:`\\exp(-(\\kappa/\\kappa_c)^2)`, :math:`\\kappa=K_0\\sec^2\\theta` the wavenumber of the
elementary wave, :math:`\\kappa_c=2\\pi/\\lambda_{min}`, and then t_max is where that factor is
e^-16.  The t integral is the trapezoidal rule on a uniform grid with ``points_per_period`` nodes
in the shortest period of the phase over the points and the hull.
"""
from __future__ import annotations

import math

import numpy as np

from .michell import froude_scales

__all__ = ["free_wave_elevation", "free_wave_grid", "band_t_max", "T_MAX_UNBANDED"]

#: |tan theta| limit of the unbanded integral (point values converge for 16-32; docs/validation.md)
T_MAX_UNBANDED = 32.0
#: the band-limit factor exp(-(kappa/kappa_c)^2) at the end of the t range
_BAND_END = 16.0


def band_t_max(K0, lambda_min):
    """|tan theta| where exp(-(K0 sec^2 theta / kappa_c)^2) = e^-16, kappa_c = 2 pi/lambda_min."""
    kc = 2.0 * math.pi / lambda_min
    return math.sqrt(max(math.sqrt(_BAND_END) * kc / K0 - 1.0, 1.0))


def free_wave_elevation(hull, fn, x, y, length=None, gravity=1.0, lambda_min=None, t_max=None,
                        points_per_period=8, max_block=2_000_000):
    """Free-wave elevation zeta_w [m] at the points (x, y) [m] (arrays broadcast).

    Parameters
    ----------
    hull : WigleyHull or ElementHull
    fn : float
        Froude number U/sqrt(g L).
    length, gravity : float
        L of Fn [m] (default the hull's) and g [m/s^2] (default 1).
    lambda_min : float, optional
        Band limit: the integrand is multiplied by exp(-(kappa/kappa_c)^2), kappa_c = 2 pi/lambda_min
        [m]; None = no band limit.
    t_max : float, optional
        Range |tan theta| <= t_max (default 32 without a band limit, else :func:`band_t_max`).
    points_per_period : float
        Trapezoid nodes per shortest period of the phase in t.
    max_block : int
        Largest (t nodes x points) block held at once (memory ~ 100 bytes each).

    Returns
    -------
    eta : ndarray [m], the broadcast shape of x and y
    info : dict  -- t_max, n_t, dt, kappa_c (None if unbanded), U, K0
    """
    L = hull.L if length is None else length
    U, K0 = froude_scales(fn, L, gravity)
    X, Y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    shape = X.shape
    X, Y = X.ravel(), Y.ravel()
    kc = None if lambda_min is None else 2.0 * math.pi / lambda_min
    tm = (T_MAX_UNBANDED if kc is None else band_t_max(K0, lambda_min)) if t_max is None else float(t_max)
    # shortest period of K0 s (x - x' + y t) in t: |d/dt| <= K0 (|x - x'| + 2 s |y|) over the hull's x'
    x0, x1 = hull.x_range
    reach = max(float(np.max(np.abs(X - x0))), float(np.max(np.abs(X - x1)))) if X.size else 1.0
    rate = K0 * (reach + 2.0 * math.sqrt(1.0 + tm * tm) * (float(np.max(np.abs(Y))) if Y.size else 0.0))
    n = int(math.ceil(2.0 * tm * rate * points_per_period / (2.0 * math.pi))) + 1
    n += (n + 1) % 2  # odd: t = 0 is a node and the grid is symmetric, so zeta(x, -y) = zeta(x, y) exactly
    t = np.linspace(-tm, tm, n)
    dt = t[1] - t[0]
    w = np.full(n, dt)
    w[[0, -1]] = 0.5 * dt
    s = np.sqrt(1.0 + t * t)
    weight = w * s * (1.0 if kc is None else np.exp(-(K0 * s * s / kc) ** 2))
    eta = np.zeros(X.size)
    if X.size:
        step = max(1, int(max_block // X.size))
        for i in range(0, n, step):
            tt, ss, ww = t[i:i + step, None], s[i:i + step, None], weight[i:i + step, None]
            xc = X[None, :] + Y[None, :] * tt
            J = hull.kelvin_J(ss, K0, xc)
            eta += (ww * (J * np.exp(1j * K0 * ss * xc)).real).sum(axis=0)
    eta *= 2.0 * K0 / math.pi
    info = {"t_max": tm, "n_t": n, "dt": dt, "kappa_c": kc, "U": U, "K0": K0, "points_per_period": points_per_period}
    return eta.reshape(shape), info


def free_wave_grid(hull, fn, x, y, **kw):
    """zeta_w on the regular grid x (nx,) by y (ny,) [m] -> (ny, nx), NaN inside the hull's waterline.

    Keyword arguments go to :func:`free_wave_elevation`."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    Xg, Yg = np.meshgrid(x, y)
    eta, info = free_wave_elevation(hull, fn, Xg, Yg, **kw)
    inside = np.abs(Yg) < hull.waterline_half_breadth(Xg)
    eta[inside] = np.nan
    return eta, info
