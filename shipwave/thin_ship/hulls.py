"""Thin-ship source strength of a hull: the Wigley closed form and the surface-element (mesh) form.

A thin, symmetric hull :math:`y=\\pm f(x,z)` is replaced by a centre-plane sheet of Kelvin
sources of density :math:`\\sigma=2Uf_x` (Michell 1898; Tuck 1989; Newman, *Marine
Hydrodynamics* §6.19).  Everything the reference needs is one of three transforms of
:math:`f_x` over the wetted centre plane :math:`D` (:math:`z<0`), in the scene frame (bow at
x = 0, x downstream, z up, still water z = 0; lengths in m, wavenumbers in 1/m):

* Michell's :math:`I(\\lambda)=\\iint_D f_x\\,e^{K_0\\lambda^2z}e^{iK_0\\lambda x}\\,dx\\,dz`
  (:meth:`michell_I`; m^2 -- f_x is dimensionless);
* the truncated :math:`J(\\theta;x_c)=\\iint_{D\\cap\\{x'<x_c\\}} f_x\\,e^{K_0\\sec^2\\theta\\,z'}
  e^{-iK_0\\sec\\theta\\,x'}\\,dx'dz'` of the Kelvin wave part (:meth:`kelvin_J`; the residue form
  of :mod:`.kelvin`, Havelock 1932); for :math:`x_c` past the stern it is :math:`\\overline{I(\\sec\\theta)}`;
* the Fourier transform :math:`S(k_x,k)=\\iint_D f_x\\,e^{kz}e^{-ik_xx}\\,dx\\,dz` of the full
  linear field (:meth:`spectrum`, used by :mod:`.profile`).

:class:`WigleyHull` evaluates them in closed form, :class:`ElementHull` from the flat
triangles of a ``shipwave hull`` file (Hogner's form: on the y >= 0 side
:math:`f_x\\,dx\\,dz=-n_x\\,dA` with the unit normal out of the hull, because the outward normal
of :math:`y=f(x,z)` is :math:`(-f_x,1,-f_z)/\\sqrt{1+f_x^2+f_z^2}` and :math:`dx\\,dz=n_y\\,dA`).
The exponent is linear in (x, z), so its integral over each flat triangle is exact
(:func:`triangle_exp_integral`): the mesh form differs from the smooth hull only by faceting.
"""
from __future__ import annotations

import numpy as np

__all__ = ["WigleyHull", "ElementHull", "triangle_exp_integral", "wigley_X", "wigley_Z"]


# ---------------------------------------------------------------- Wigley closed form
def wigley_X(k, a):
    """X(k) = sin(ka)/k^2 - a cos(ka)/k = int_0^a xi sin(k xi) dxi  [m^2] (odd in k).

    Below ka = 0.05 the two terms cancel to q^3/3 of 1/k^2, so the Taylor series
    a^2 (q/3 - q^3/30 + q^5/840) with q = ka is used there (error < 1e-14 relative)."""
    k = np.asarray(k, dtype=float)
    q = k * a
    small = np.abs(q) < 0.05
    ks = np.where(small, 1.0, k)
    full = np.sin(ks * a) / ks**2 - a * np.cos(ks * a) / ks
    series = a * a * (q / 3.0 - q**3 / 30.0 + q**5 / 840.0)
    return np.where(small, series, full)


def wigley_Z(m, T):
    """Z(m) = int_{-T}^0 (1 - z^2/T^2) e^{mz} dz = 1/m - 2/(m^3T^2) + e^{-mT}(2/(m^2T) + 2/(m^3T^2))  [m].

    For mT < 0.5 the closed form cancels (three terms of order 1/(m^3T^2) leave 2T/3), so the
    series T sum_n (-mT)^n/n! * 2/((n+1)(n+3)) is used (16 terms: error < 1e-17 there)."""
    m = np.asarray(m, dtype=float)
    p = m * T
    small = p < 0.5
    ms = np.where(small, 1.0, m)
    full = 1.0 / ms - 2.0 / (ms**3 * T * T) + np.exp(-ms * T) * (2.0 / (ms**2 * T) + 2.0 / (ms**3 * T * T))
    series = np.zeros_like(p)
    term = np.ones_like(p)
    for n in range(16):
        series = series + term * 2.0 / ((n + 1) * (n + 3))
        term = term * (-p) / (n + 1)
    return np.where(small, T * series, full)


class WigleyHull:
    """Wigley hull y = +-B/2 (1 - ((x - L/2)/(L/2))^2)(1 - (z/T)^2), bow at x = 0, stern at x = L [m].

    Parameters
    ----------
    L, B, T : float
        Length, beam and draft [m] (standard form B/L = 0.1, T/L = 0.0625; Wigley 1934).
    """

    kind = "wigley"

    def __init__(self, L=1.0, B=0.1, T=0.0625):
        self.L, self.B, self.T = float(L), float(B), float(T)
        self.a = 0.5 * self.L
        self.x_range = (0.0, self.L)

    def half_breadth(self, x, z):
        """f(x, z) [m] for 0 <= x <= L, -T <= z <= 0 (zero outside)."""
        xi = (np.asarray(x, dtype=float) - self.a) / self.a
        zt = np.asarray(z, dtype=float) / self.T
        f = 0.5 * self.B * (1.0 - xi**2) * (1.0 - zt**2)
        return np.where((np.abs(xi) <= 1.0) & (zt <= 0.0) & (zt >= -1.0), f, 0.0)

    def waterline_half_breadth(self, x):
        """f(x, 0) [m] (zero off the hull)."""
        return self.half_breadth(x, 0.0)

    def wetted_surface(self, n=96):
        """Wetted area of both sides below z = 0, 2 iint sqrt(1 + f_x^2 + f_z^2) dx dz [m^2].

        Gauss-Legendre n x n: the integrand is a smooth function of (x, z) on the rectangle."""
        g, w = np.polynomial.legendre.leggauss(n)
        x = self.a * (1.0 + g)
        z = -0.5 * self.T * (1.0 - g)
        X, Z = np.meshgrid(x, z, indexing="ij")
        xi, zt = (X - self.a) / self.a, Z / self.T
        fx = 0.5 * self.B * (-2.0 * xi / self.a) * (1.0 - zt**2)
        fz = 0.5 * self.B * (1.0 - xi**2) * (-2.0 * zt / self.T)
        return float(2.0 * (self.a * 0.5 * self.T) * np.einsum("i,j,ij->", w, w, np.sqrt(1.0 + fx**2 + fz**2)))

    def michell_I(self, lam, K0):
        """Michell's I(lambda) [m^2] = -(8iB/L^2) X(K0 lam) Z(K0 lam^2) e^{i K0 lam L/2}.

        The phase factor moves the origin from midship (where the textbook form holds) to the bow."""
        lam = np.asarray(lam, dtype=float)
        k, m = K0 * lam, K0 * lam * lam
        return -(8j * self.B / self.L**2) * wigley_X(k, self.a) * wigley_Z(m, self.T) * np.exp(1j * k * self.a)

    def _P(self, k, xc):
        """int_0^{x_c} p(x') e^{-ikx'} dx' with p = -2(x' - a)/a^2 (f_x over B/2 (1 - z^2/T^2)); [m]."""
        a = self.a
        xc = np.clip(xc, 0.0, self.L)

        def F(x):  # antiderivative of p e^{-ikx}: e^{-ikx} (i p/k + p'/k^2)
            return np.exp(-1j * k * x) * (1j * (-2.0 * (x - a) / a**2) / k + (-2.0 / a**2) / k**2)

        return F(xc) - F(0.0)

    def kelvin_J(self, s, K0, xc):
        """J(theta; x_c) [m^2] for sec(theta) = s, sources with x' < x_c only (arrays broadcast)."""
        s = np.asarray(s, dtype=float)
        return 0.5 * self.B * wigley_Z(K0 * s * s, self.T) * self._P(K0 * s, xc)

    def spectrum(self, kx, k):
        """S(k_x, k) = (2iB/a^2) e^{-i k_x a} X(k_x) Z(k)  [m^2] (arrays broadcast)."""
        return (2j * self.B / self.a**2) * np.exp(-1j * kx * self.a) * wigley_X(kx, self.a) * wigley_Z(k, self.T)

    def describe(self):
        return {"hull": "wigley", "length_m": self.L, "beam_m": self.B, "draft_m": self.T,
                "hull_formula": "y = +-B/2 (1 - ((x - L/2)/(L/2))^2)(1 - (z/T)^2), bow at x = 0, 0 <= x <= L, -T <= z <= 0"}


# ---------------------------------------------------------------- flat triangles
def _dd1(wa, wb):
    """First divided difference e[wa, wb] = (e^{wb} - e^{wa})/(wb - wa), without overflow or cancellation.

    Taken from the vertex with the larger real part, so the exponent of expm1 has Re <= 0."""
    swap = wb.real > wa.real
    w0 = np.where(swap, wb, wa)
    d = np.where(swap, wa, wb) - w0
    tiny = np.abs(d) < 1e-8
    d[tiny] = 1.0  # e[w, w] = e^w; the value there is set below
    phi = np.expm1(d) / d
    phi[tiny] = 1.0
    return np.exp(w0) * phi


def triangle_exp_integral(P, cz, cx):
    """Exact integral of exp(cz z + cx x) over flat triangles [m^2] (complex cz, cx).

    Parameters
    ----------
    P : (n, 3, 3) float
        Triangle vertices (x, y, z) [m].
    cz, cx : complex arrays of shape (M, 1)
        Exponent coefficients [1/m]; the result has shape (M, n).

    Notes
    -----
    For an exponent w linear on the triangle, int e^w dA = 2A e[w0, w1, w2] (the second divided
    difference of exp at the vertex values; Hermite-Genocchi).  It is formed as
    (e[wi, wk] - e[wi, wj])/(wk - wj) over the pair (j, k) with the largest |wk - wj|, which keeps
    the subtraction's loss below 3 digits; when all three values lie within 1e-2 the Taylor
    series of e[.] about w0 is used instead (error < 1e-15 relative)."""
    A = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    w0, w1, w2 = (cz * P[None, :, v, 2] + cx * P[None, :, v, 0] for v in range(3))
    d01, d12, d20 = np.abs(w1 - w0), np.abs(w2 - w1), np.abs(w0 - w2)
    # pair with the largest difference: (j, k), third vertex i
    use12 = (d12 >= d01) & (d12 >= d20)
    use20 = ~use12 & (d20 >= d01)
    wi = np.where(use12, w0, np.where(use20, w1, w2))
    wj = np.where(use12, w1, np.where(use20, w2, w0))
    wk = np.where(use12, w2, np.where(use20, w0, w1))
    near = np.maximum(np.maximum(d01, d12), d20) < 1e-2
    den = wk - wj
    den[near] = 1.0
    out = (_dd1(wi, wk) - _dd1(wi, wj)) / den
    if near.any():  # Taylor: e[w0,w1,w2] = e^{w0} sum_n h_n(a, b)/(n+2)!, a, b = w1 - w0, w2 - w0
        a, b, c = w1[near] - w0[near], w2[near] - w0[near], w0[near]
        out[near] = np.exp(c) * (0.5 + (a + b) / 6.0 + (a * a + a * b + b * b) / 24.0
                                 + (a**3 + a * a * b + a * b * b + b**3) / 120.0
                                 + (a**4 + a**3 * b + a * a * b * b + a * b**3 + b**4) / 720.0)
    return 2.0 * A * out


def _clip_below(P, z0=0.0):
    """Parts of triangles P (n,3,3) with z <= z0, as triangles (m,3,3) and their source index (m,)."""
    below = P[:, :, 2] <= z0
    nb = below.sum(axis=1)
    out, src = [P[nb == 3]], [np.nonzero(nb == 3)[0]]

    def cut(p, q):  # point on segment p-q at z = z0
        t = (z0 - p[:, 2]) / (q[:, 2] - p[:, 2])
        r = p + t[:, None] * (q - p)
        r[:, 2] = z0
        return r

    for count in (1, 2):
        idx = np.nonzero(nb == count)[0]
        if idx.size == 0:
            continue
        T = P[idx]
        b = below[idx]
        # rotate vertex order (keeps orientation) so that vertex 0 is the lone one
        lone = np.argmax(b if count == 1 else ~b, axis=1)
        order = (lone[:, None] + np.arange(3)[None, :]) % 3
        T = np.take_along_axis(T, order[:, :, None], axis=1)
        v0, v1, v2 = T[:, 0], T[:, 1], T[:, 2]
        p01, p02 = cut(v0, v1), cut(v0, v2)
        if count == 1:  # v0 below: triangle (v0, p01, p02)
            out.append(np.stack([v0, p01, p02], axis=1))
            src.append(idx)
        else:  # v1, v2 below: quad (p01, v1, v2, p02) -> two triangles
            out.append(np.stack([p01, v1, v2], axis=1))
            out.append(np.stack([p01, v2, p02], axis=1))
            src += [idx, idx]
    return np.concatenate(out), np.concatenate(src)


class ElementHull:
    """A hull from the surface elements of a ``shipwave hull`` file, mapped to the scene frame.

    Parameters
    ----------
    elements : shipwave.hull.elements.HullElements
        Triangles with unit normals out of the body (the file's convention).
    bow_x : float, optional
        x of the bow (forward perpendicular) in the file's frame [m]; the scene frame has the bow
        at x = 0, so x_scene = x_file - bow_x.  Default: the smallest x of the wetted surface
        (the ``shipwave hull --wigley`` file has midship at x = 0, so its bow is at -L/2).
    waterline_z : float, optional
        z of the still water in the file's frame [m] (default: the file's ``waterline_z``, else 0).

    Notes
    -----
    Only the part below the still water counts (triangles are cut exactly at z = 0).  The Michell
    sums run over the y >= 0 side (triangle centroid y > 0); the wetted surface S over both sides.
    The length L is the x extent of the wetted surface.
    """

    kind = "elements"

    def __init__(self, elements, bow_x=None, waterline_z=None):
        zw = float(elements.attrs.get("waterline_z", 0.0)) if waterline_z is None else float(waterline_z)
        P = np.asarray(elements.vertices, dtype=float)[np.asarray(elements.faces)]
        P = P - np.array([0.0, 0.0, zw])
        wet, src = _clip_below(P, 0.0)
        area = 0.5 * np.linalg.norm(np.cross(wet[:, 1] - wet[:, 0], wet[:, 2] - wet[:, 0]), axis=1)
        keep = area > 0.0
        wet, src, area = wet[keep], src[keep], area[keep]
        if wet.shape[0] == 0:
            raise ValueError("no part of the hull lies below the still water")
        x0 = float(wet[:, :, 0].min()) if bow_x is None else float(bow_x)
        wet = wet - np.array([x0, 0.0, 0.0])
        self.bow_x_file, self.waterline_z_file = x0, zw
        self.S_wet = float(area.sum())
        self.L = float(wet[:, :, 0].max() - wet[:, :, 0].min())
        self.x_range = (float(wet[:, :, 0].min()), float(wet[:, :, 0].max()))
        starboard = wet[:, :, 1].mean(axis=1) > 0.0
        P = wet[starboard]
        nx = np.asarray(elements.normal, dtype=float)[src[starboard], 0]
        order = np.argsort(P[:, :, 0].mean(axis=1), kind="stable")
        self.P, self.nx = P[order], nx[order]
        self.xc = self.P[:, :, 0].mean(axis=1)
        self.n = len(self.nx)
        self.draft = float(-self.P[:, :, 2].min())
        # waterline: the vertices the cut put at z = 0 (or that lay there), y >= 0 side
        v = wet.reshape(-1, 3)
        on = (np.abs(v[:, 2]) <= 1e-9 * max(self.L, 1e-300)) & (v[:, 1] >= 0.0)
        xs, ys = v[on, 0], v[on, 1]
        ux = np.unique(np.round(xs / (1e-9 * self.L)))
        wx = np.array([xs[np.round(xs / (1e-9 * self.L)) == u].mean() for u in ux])
        wy = np.array([ys[np.round(xs / (1e-9 * self.L)) == u].max() for u in ux])
        self._wl = (wx, wy)
        self.beam = 2.0 * float(wy.max()) if wy.size else 0.0
        self.attrs = dict(elements.attrs)

    def wetted_surface(self):
        """Area of the hull below z = 0, both sides [m^2]."""
        return self.S_wet

    def waterline_half_breadth(self, x):
        """f(x, 0) [m]: the mesh's waterline (y >= 0) interpolated linearly, zero off the hull."""
        wx, wy = self._wl
        return np.interp(np.asarray(x, dtype=float), wx, wy, left=0.0, right=0.0)

    def _coefficients(self, cz, cx):
        """-n_x int e^{cz z + cx x} dA per y >= 0 triangle for 1-D cz, cx: shape (len(cz), n) [m^2]."""
        cz = np.asarray(cz, dtype=complex).reshape(-1, 1)
        cx = np.asarray(cx, dtype=complex).reshape(-1, 1)
        return -self.nx * triangle_exp_integral(self.P, cz, cx)

    def michell_I(self, lam, K0, chunk=None):
        """I(lambda) = -sum n_x int_tri exp(K0 lam^2 z + i K0 lam x) dA over the y >= 0 side [m^2]."""
        lam = np.asarray(lam, dtype=float).ravel()
        chunk = chunk or max(1, int(2e6 // max(self.n, 1)))
        out = np.empty(lam.shape, dtype=complex)
        for i in range(0, lam.size, chunk):
            l = lam[i:i + chunk]
            out[i:i + chunk] = self._coefficients(K0 * l * l, 1j * K0 * l).sum(axis=-1)
        return out

    def kelvin_J_table(self, s, K0):
        """Cumulative J over the triangles sorted by centroid x: (len(s), n + 1), column 0 = 0 [m^2]."""
        s = np.asarray(s, dtype=float).ravel()
        c = self._coefficients(K0 * s * s, -1j * K0 * s)
        return np.concatenate([np.zeros((len(s), 1), dtype=complex), np.cumsum(c, axis=1)], axis=1)

    def kelvin_J(self, s, K0, xc):
        """J(theta; x_c) [m^2]: triangles whose centroid lies upstream of x_c (s (nt,), xc (nt, np))."""
        table = self.kelvin_J_table(s, K0)
        idx = np.searchsorted(self.xc, xc)
        return np.take_along_axis(table, idx, axis=1)

    def spectrum(self, kx, k):
        """S(k_x, k) = -sum n_x int exp(k z - i k_x x) dA [m^2] (arrays broadcast; direct sum)."""
        kx, k = np.broadcast_arrays(np.asarray(kx, dtype=float), np.asarray(k, dtype=float))
        flat = self._coefficients(k.ravel(), -1j * kx.ravel()).sum(axis=-1)
        return flat.reshape(kx.shape)

    def describe(self):
        return {"hull": "elements", "hull_file_kind": str(self.attrs.get("kind", "")),
                "hull_file_source": str(self.attrs.get("source", "")), "length_m": self.L,
                "beam_m": self.beam, "draft_m": self.draft, "n_triangles_y_ge_0_wetted": self.n,
                "bow_x_in_file_m": self.bow_x_file, "waterline_z_in_file_m": self.waterline_z_file,
                "frame_mapping": "x_scene = x_file - bow_x_in_file_m, z_scene = z_file - waterline_z_in_file_m, y unchanged"}
