"""Linear thin-ship wave profile along the hull: the full linear field by a 2-D FFT.

Beside the hull the local (non-wave) part of the linear solution, which decays like 1/r^2,
dominates, so the Kelvin wave part of :mod:`.kelvin` is not enough there.  The full linear
elevation of the centre-plane source sheet sigma = 2U f_x with the Rayleigh-damped free-surface
condition U^2 phi_xx + mu U phi_x + g phi_z = 0 (epsilon = mu/U) is, in Fourier space
(derivation as in Newman 1977 §6.19, Doctors & Beck 1987),

.. math::
    \\hat\\zeta(k_x,k_y)=\\frac{2ik_x\\,S(k_x,k)}{K_0k-k_x^2+i\\varepsilon k_x},\\qquad
    S=\\iint_D f_x\\,e^{kz}e^{-ik_xx}\\,dx\\,dz,\\quad k=|\\mathbf k|,

and zeta(x, y) = (1/4 pi^2) iint zeta_hat e^{i(k_x x + k_y y)} dk, evaluated on a periodic box by the
inverse DFT, zeta = ifft2(zeta_hat e^{i k . x_0})/(dx dy).  With epsilon > 0 the wake decays like
e^{-epsilon x}: epsilon must exceed about 2 pi/(box length) so the wake does not wrap round the
periodic box, so the method suits the near field -- here the waterline y = f(x, 0), where the
profile is the trigonometric interpolant of the DFT field in y (exact for the band-limited
periodic field), taken at grid columns in x.  As epsilon -> 0 the values approach the
radiation-condition solution (the check in the tests).  Units: x, y, zeta [m], k [1/m].
"""
from __future__ import annotations

import math

import numpy as np

from .michell import froude_scales

__all__ = ["hull_profile", "PROFILE_DEFAULTS"]

#: epsilon L, grid spacing / L, box length / L (x), box width / L (y), bow at this fraction of the box
PROFILE_DEFAULTS = {"epsilon_L": 0.5, "spacing_L": 0.01, "box_x_L": 24.0, "box_y_L": 16.0, "bow_at": 0.25}


def _spectrum_table(hull, kx, k_nodes):
    """S(k_x, k_j) on the FFT's k_x by the nodes k_j (4-point Lagrange interpolation in k follows)."""
    # f_x is real, so S(-k_x, k) = conj S(k_x, k): evaluate on |k_x| once
    ak, inv = np.unique(np.abs(kx), return_inverse=True)
    out = np.empty((ak.size, k_nodes.size), dtype=complex)
    for j, kj in enumerate(k_nodes):
        out[:, j] = hull.spectrum(ak, np.full_like(ak, kj))
    out = out[inv]
    return np.where((kx < 0)[:, None], np.conj(out), out)


def _interp_k(table, k_nodes, k):
    """Cubic (4-point Lagrange) interpolation of table[i, :] at k[i, :] on the uniform k_nodes."""
    h = k_nodes[1] - k_nodes[0]
    j = np.clip(np.floor((k - k_nodes[0]) / h).astype(int) - 1, 0, k_nodes.size - 4)
    u = (k - k_nodes[j]) / h  # in [1, 2): k between the middle two of the four nodes
    rows = np.arange(table.shape[0])[:, None]
    f = [table[rows, j + m] for m in range(4)]
    l0 = -(u - 1) * (u - 2) * (u - 3) / 6.0
    l1 = u * (u - 2) * (u - 3) / 2.0
    l2 = -u * (u - 1) * (u - 3) / 2.0
    l3 = u * (u - 1) * (u - 2) / 6.0
    return l0 * f[0] + l1 * f[1] + l2 * f[2] + l3 * f[3]


def hull_profile(hull, fn, length=None, gravity=1.0, epsilon=None, spacing=None, box=None):
    """Linear wave elevation zeta [m] along the waterline y = f(x, 0) of ``hull``.

    Parameters
    ----------
    hull : WigleyHull or ElementHull
    fn : float
        Froude number U/sqrt(g L).
    length, gravity : float
        L of Fn [m] (default the hull's) and g (default 1).
    epsilon : float, optional
        Rayleigh damping epsilon = mu/U [1/m] (default 0.5/L).
    spacing : float, optional
        FFT grid spacing [m] (default L/100); the profile points are the grid columns on the hull.
    box : (float, float), optional
        Periodic box length and width [m] (default 24 L by 16 L; epsilon x box length = 12).

    Returns
    -------
    x : (n,) [m] the profile stations (grid columns from bow to stern, scene frame)
    y : (n,) [m] the waterline half-breadth there
    eta : (n,) [m]
    info : dict -- epsilon, spacing, box, grid shape
    """
    L = hull.L if length is None else length
    U, K0 = froude_scales(fn, L, gravity)
    d = PROFILE_DEFAULTS
    eps = d["epsilon_L"] / L if epsilon is None else float(epsilon)
    dx = d["spacing_L"] * L if spacing is None else float(spacing)
    Dx, Dy = (d["box_x_L"] * L, d["box_y_L"] * L) if box is None else box
    nx, ny = int(round(Dx / dx)), int(round(Dy / dx))
    nx += nx % 2
    ny += ny % 2
    x0_hull, x1_hull = hull.x_range
    i_bow = int(round(d["bow_at"] * nx))
    x_origin = x0_hull - i_bow * dx  # grid column i_bow is the bow
    kx = 2.0 * math.pi * np.fft.fftfreq(nx, dx)
    ky = 2.0 * math.pi * np.fft.fftfreq(ny, dx)
    KX, KY = np.meshgrid(kx, ky, indexing="ij")
    K = np.hypot(KX, KY)
    if hasattr(hull, "B"):  # closed form everywhere
        S = hull.spectrum(KX, K)
    else:  # mesh: S(k_x, k) is smooth in k on the scale 1/draft: tabulate in k, interpolate (cubic)
        hk = 0.4 / hull.draft
        k_nodes = np.arange(-1, int(math.ceil(K.max() / hk)) + 3) * hk
        table = _spectrum_table(hull, kx, k_nodes)  # one node below k = 0 (S is smooth there too)
        S = _interp_k(table, k_nodes, K)
    den = K0 * K - KX**2 + 1j * eps * KX
    zhat = np.zeros_like(S)
    ok = KX != 0.0  # k_x = 0: the numerator vanishes (no source strength at zero frequency in x)
    zhat[ok] = 2j * KX[ok] * S[ok] / den[ok]
    zhat *= np.exp(1j * KX * x_origin)  # the grid starts at x_origin, y = 0 is row 0
    # inverse DFT in x on each needed y: zeta(x_i, y) = (1/(nx ny dx dy)) sum_kx e^{i kx (x - x0)} sum_ky e^{i ky y}
    cols = np.arange(i_bow, i_bow + int(math.floor((x1_hull - x0_hull) / dx + 1e-9)) + 1)
    xs = x_origin + cols * dx
    ys = hull.waterline_half_breadth(xs)
    Ey = np.exp(1j * np.outer(ky, ys))  # (ny, n)
    rows = zhat @ Ey  # (nx, n): sum over k_y for each station's y
    field = np.fft.ifft(rows, axis=0) * (1.0 / (ny * dx * dx))  # ifft carries 1/nx
    eta = field[cols, np.arange(cols.size)].real
    info = {"epsilon": eps, "spacing": dx, "box": (nx * dx, ny * dx), "grid": (nx, ny), "U": U, "K0": K0}
    return xs, ys, eta, info
