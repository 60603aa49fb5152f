r"""Solid bodies as lists of surface elements: centroid, area, unit normal into the fluid.

This is how the seed hands a CAD hull to the solver (seed §II.A; De Leffe et
al. 2009).  The module holds the element set and its pure geometry:

* the **solid angle** of a square patch (exact for a rectangle): an element of area
  :math:`S` is taken as a square of side :math:`a=\sqrt S` centred at its
  centroid in the plane normal to :math:`\mathbf n`; seen from a point at height
  :math:`d=(\mathbf r-\mathbf r_s)\cdot\mathbf n` whose foot has in-plane corner
  offsets :math:`x_{1,2}, y_{1,2}`,

  .. math:: \Omega=F(x_2,y_2)-F(x_1,y_2)-F(x_2,y_1)+F(x_1,y_1),\qquad
            F(x,y)=\arctan\frac{xy}{d\sqrt{x^2+y^2+d^2}},

  signed positive on the side the normal points to;
* the **generalised winding number** :math:`w(\mathbf x)=-\frac1{4\pi}\sum_s\Omega_s(\mathbf x)`
  (1 inside a closed body, 0 outside) that removes the initial fluid particles
  inside bodies (Barill et al. 2018);
* **mirror images** of the elements near the planar mirror walls, so that a
  body touching a tank wall (SPHERIC Test 2's box on the floor) is seen whole by
  the ghosts' side of the kernel support; elements lying on a mirror plane and
  facing it are dropped (the body and its image are one solid there).
"""
from dataclasses import dataclass, field

import numpy as np

from .._jit import JIT_INLINE, JIT_PARALLEL, njit, prange

IMAGE = -1  #: ``body`` index of a mirror-image element (not part of any body's force)


@njit(**JIT_INLINE)
def square_solid_angle(d, x1, x2, y1, y2):
    """Signed solid angle [sr] of the rectangle [x1,x2]x[y1,y2] seen from height ``d`` above its plane."""
    if d == 0.0:
        return 0.0  # in the element's plane: the patch is seen edge-on
    return (_corner(x2, y2, d) - _corner(x1, y2, d) - _corner(x2, y1, d) + _corner(x1, y1, d))


@njit(**JIT_INLINE)
def _corner(x, y, d):
    return np.arctan(x * y / (d * np.sqrt(x * x + y * y + d * d)))


@njit(**JIT_INLINE)
def element_solid_angle(px, py, pz, c, nrm, t1, t2, half, s):
    """Solid angle of element ``s`` (square of half-side ``half[s]``) seen from point p."""
    rx = px - c[s, 0]
    ry = py - c[s, 1]
    rz = pz - c[s, 2]
    d = rx * nrm[s, 0] + ry * nrm[s, 1] + rz * nrm[s, 2]
    # element centre relative to the foot of the perpendicular, in the element's tangent frame
    u = -(rx * t1[s, 0] + ry * t1[s, 1] + rz * t1[s, 2])
    w = -(rx * t2[s, 0] + ry * t2[s, 1] + rz * t2[s, 2])
    a = half[s]
    return square_solid_angle(d, u - a, u + a, w - a, w + a)


def tangent_frames(normal: np.ndarray, centroid: np.ndarray = None, area: np.ndarray = None):
    """Two unit tangents per element, (t1, t2, n) right-handed.

    The square patch that stands for an element is aligned with the direction to
    its nearest neighbour element of similar normal (in its plane): on a
    structured tiling the squares then tile the surface exactly, and the frame
    turns with the body, so gamma is invariant under rotations of the body.
    Without centroids (or for an isolated element) an axis-based frame is used.
    """
    n = np.asarray(normal, dtype=np.float64)
    least = np.argmin(np.abs(n), axis=1)
    e = np.zeros_like(n)
    e[np.arange(n.shape[0]), least] = 1.0
    if centroid is not None and n.shape[0] > 1:
        from ..neighbours.cross_table import build_cross_table

        c = np.ascontiguousarray(centroid, dtype=np.float64)
        t = build_cross_table(c, c, 2.0 * float(np.sqrt(np.max(area))) + 1e-12)
        _nearest_in_plane(c, n, t.start, t.index, e)
    t1 = e - (e * n).sum(axis=1)[:, None] * n
    t1 /= np.linalg.norm(t1, axis=1)[:, None]
    t2 = np.cross(n, t1)
    return t1, t2


@njit(**JIT_PARALLEL)
def _nearest_in_plane(c, n, start, index, e):
    for i in prange(c.shape[0]):
        best = 1e300
        bx = by = bz = 0.0
        for k in range(start[i], start[i + 1]):
            j = index[k]
            if j == i or n[i, 0] * n[j, 0] + n[i, 1] * n[j, 1] + n[i, 2] * n[j, 2] < 0.9:
                continue
            dx = c[j, 0] - c[i, 0]
            dy = c[j, 1] - c[i, 1]
            dz = c[j, 2] - c[i, 2]
            dn = dx * n[i, 0] + dy * n[i, 1] + dz * n[i, 2]
            dx -= dn * n[i, 0]
            dy -= dn * n[i, 1]
            dz -= dn * n[i, 2]
            d2 = dx * dx + dy * dy + dz * dz
            if d2 < best * (1.0 - 1e-9) and d2 > 0.0:  # ties: the first in the list
                best = d2
                bx, by, bz = dx, dy, dz
        if best < 1e300:
            e[i, 0] = bx
            e[i, 1] = by
            e[i, 2] = bz


@dataclass
class SurfaceElements:
    """Surface elements of one or more bodies (SI units).

    ``centroid`` (m,3) [m], ``area`` (m,) [m^2], ``normal`` (m,3) unit vectors
    pointing into the fluid, ``body`` (m,) index into ``body_names`` (or
    :data:`IMAGE` for mirror images), ``closed`` per body (closed bodies are used
    for the inside test of the initial fill).  ``source`` (m,) is the index of the
    element an image mirrors (-1 for a body's own elements; an image's source is
    always one of these, and the images follow them in the arrays) and ``reflect``
    (m,3) the signs (+-1) that map a vector at the element back to its source's
    side of the mirror planes (ones for a body's own elements).
    """

    centroid: np.ndarray
    area: np.ndarray
    normal: np.ndarray
    body: np.ndarray
    body_names: list = field(default_factory=list)
    closed: list = field(default_factory=list)
    reference_point: np.ndarray = None  # (n_bodies, 3): moment reference [m]
    source: np.ndarray = None
    reflect: np.ndarray = None

    def __post_init__(self):
        self.centroid = np.ascontiguousarray(self.centroid, dtype=np.float64)
        self.area = np.ascontiguousarray(self.area, dtype=np.float64)
        nrm = np.asarray(self.normal, dtype=np.float64)
        self.normal = np.ascontiguousarray(nrm / np.linalg.norm(nrm, axis=1)[:, None])
        self.body = np.ascontiguousarray(self.body, dtype=np.int64)
        self.source = np.ascontiguousarray(np.full(self.body.shape[0], -1) if self.source is None else self.source,
                                           dtype=np.int64)
        if ((self.body < 0) != (self.source >= 0)).any():
            raise ValueError("a mirror-image element (body IMAGE) needs its source element, and only an image "
                             "has one (made by with_mirror_images)")
        self.reflect = np.ascontiguousarray(np.ones((self.body.shape[0], 3)) if self.reflect is None
                                            else self.reflect, dtype=np.float64)
        self.t1, self.t2 = tangent_frames(self.normal, self.centroid, self.area)
        self.half = 0.5 * np.sqrt(self.area)
        if self.reference_point is None:
            self.reference_point = np.array([self.centroid[self.body == b].mean(axis=0) if np.any(self.body == b)
                                             else np.zeros(3) for b in range(len(self.body_names))]).reshape(-1, 3)

    @property
    def n(self) -> int:
        return self.area.shape[0]

    @staticmethod
    def from_bodies(bodies) -> "SurfaceElements":
        """Join bodies given as dicts with ``name, centroid, area, normal`` and optional ``closed``."""
        cs, ars, ns, ids, names, closed = [], [], [], [], [], []
        for k, b in enumerate(bodies):
            cs.append(np.asarray(b["centroid"], dtype=float))
            ars.append(np.asarray(b["area"], dtype=float))
            ns.append(np.asarray(b["normal"], dtype=float))
            ids.append(np.full(len(b["area"]), k))
            names.append(b["name"])
            closed.append(bool(b.get("closed", True)))
        return SurfaceElements(np.concatenate(cs), np.concatenate(ars), np.concatenate(ns), np.concatenate(ids),
                               names, closed)

    @staticmethod
    def box(lo, hi, element_size: float, name: str = "box") -> "SurfaceElements":
        """A closed axis-aligned box [lo, hi] [m] tiled by rectangles of sides <= ``element_size``.

        A structured tiling of near-square elements is what the square-patch solid
        angle represents best (the patches tile each face exactly)."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        cs, ars, ns = [], [], []
        for ax in range(3):
            u, w = [b for b in range(3) if b != ax]
            nu = max(1, int(np.ceil((hi[u] - lo[u]) / element_size - 1e-9)))
            nw = max(1, int(np.ceil((hi[w] - lo[w]) / element_size - 1e-9)))
            du, dw = (hi[u] - lo[u]) / nu, (hi[w] - lo[w]) / nw
            gu, gw = np.meshgrid(lo[u] + du * (0.5 + np.arange(nu)), lo[w] + dw * (0.5 + np.arange(nw)),
                                 indexing="ij")
            for pos, sgn in ((lo[ax], -1.0), (hi[ax], 1.0)):
                c = np.zeros((gu.size, 3))
                c[:, ax], c[:, u], c[:, w] = pos, gu.ravel(), gw.ravel()
                nrm = np.zeros((gu.size, 3))
                nrm[:, ax] = sgn
                cs.append(c)
                ns.append(nrm)
                ars.append(np.full(gu.size, du * dw))
        c = np.concatenate(cs)
        return SurfaceElements(c, np.concatenate(ars), np.concatenate(ns), np.zeros(c.shape[0], dtype=np.int64),
                               [name], [True])

    def real(self) -> np.ndarray:
        """Mask of the elements that belong to a body (not mirror images)."""
        return self.body >= 0

    def with_mirror_images(self, walls, reach: float) -> "SurfaceElements":
        """These elements plus their images in the mirror walls (double/triple images at edges, corners).

        Elements lying on a mirror plane and facing it are dropped first: there
        the body and its image form one solid without an inner face.  Elements
        behind a mirror plane (outside the fluid's side) are dropped too: a hull
        cut by a symmetry plane (the centre plane y = 0 of a half domain, a
        mirror wall) is completed by the images of its fluid-side half,
        so the far half would be counted twice.
        """
        if walls is None:
            return self
        c, nrm = self.centroid, self.normal
        scale = max(1.0, float(np.abs(c).max()))
        keep = np.ones(self.n, dtype=bool)
        for a in range(3):
            for has, pos, sign in ((walls.has_lo[a], walls.lo[a], -1.0), (walls.has_hi[a], walls.hi[a], 1.0)):
                if has:
                    on_plane = np.abs(c[:, a] - pos) < 1e-9 * scale
                    keep &= ~(on_plane & (sign * nrm[:, a] > 0.99))
                    keep &= sign * (c[:, a] - pos) <= 1e-9 * scale  # behind the plane: the image's part
        c, nrm, area, body = c[keep], nrm[keep], self.area[keep], self.body[keep]
        reflect = self.reflect[keep]
        out_c, out_n, out_a, out_b, out_r = [c], [nrm], [area], [body], [reflect]
        out_s = [np.full(c.shape[0], -1)]  # the kept elements come first: an image's source is its index there
        # per axis: no mirror, the min plane or the max plane if within reach; all combinations but identity
        options = []
        for a in range(3):
            opts = [None]
            if walls.has_lo[a]:
                opts.append(walls.lo[a])
            if walls.has_hi[a]:
                opts.append(walls.hi[a])
            options.append(opts)
        for wx in options[0]:
            for wy in options[1]:
                for wz in options[2]:
                    planes = (wx, wy, wz)
                    if all(p is None for p in planes):
                        continue
                    sel = np.ones(c.shape[0], dtype=bool)
                    for a, p in enumerate(planes):
                        if p is not None:
                            sel &= np.abs(c[:, a] - p) < reach
                    if not sel.any():
                        continue
                    ci, ni, ri = c[sel].copy(), nrm[sel].copy(), reflect[sel].copy()
                    for a, p in enumerate(planes):
                        if p is not None:
                            ci[:, a] = 2.0 * p - ci[:, a]
                            ni[:, a] = -ni[:, a]
                            ri[:, a] = -ri[:, a]
                    out_c.append(ci)
                    out_n.append(ni)
                    out_a.append(area[sel])
                    out_b.append(np.full(int(sel.sum()), IMAGE))
                    out_r.append(ri)
                    out_s.append(np.nonzero(sel)[0])
        return SurfaceElements(np.concatenate(out_c), np.concatenate(out_a), np.concatenate(out_n),
                               np.concatenate(out_b), list(self.body_names), list(self.closed),
                               self.reference_point.copy(), np.concatenate(out_s), np.concatenate(out_r))

    def winding_number(self, points: np.ndarray) -> np.ndarray:
        """Generalised winding number of each point w.r.t. the closed bodies (1 inside, 0 outside).

        A point outside a body's bounding box (the box of its elements' footprints) is outside that
        body: the body adds exactly 0 there, which for a closed surface is the exact value, and the
        O(points x elements) sum runs only over the points in the box (a hull's box holds a few per
        cent of a ship case's fluid)."""
        points = np.ascontiguousarray(points, dtype=np.float64)
        out = np.zeros(points.shape[0])
        for b, closed in enumerate(self.closed):
            sel = np.nonzero(self.body == b)[0] if closed else np.empty(0, dtype=np.int64)
            if sel.size == 0:
                continue
            inb = self.in_box(points, sel, 0.0)
            if inb.size == 0:
                continue
            w = np.zeros(inb.size)
            _winding(points[inb], self.centroid[sel], self.normal[sel], self.t1[sel], self.t2[sel],
                     self.half[sel], self.area[sel], w)
            out[inb] += w
        return out

    def distance_below(self, points: np.ndarray, d_max: float) -> np.ndarray:
        """Mask of points closer than ``d_max`` to some element (its square footprint or its centroid).

        Only the points within ``d_max`` of the elements' bounding box can be; the others are not
        visited."""
        points = np.ascontiguousarray(points, dtype=np.float64)
        out = np.zeros(points.shape[0], dtype=np.bool_)
        if self.n == 0:
            return out
        inb = self.in_box(points, np.arange(self.n), d_max)
        near = np.zeros(inb.size, dtype=np.bool_)
        _near(points[inb], self.centroid, self.normal, self.t1, self.t2, self.half, d_max, near)
        out[inb] = near
        return out

    def in_box(self, points, sel, margin):
        """Indices of the points inside the bounding box of the footprints of elements ``sel``, widened
        by ``margin`` [m] (a square footprint reaches sqrt(2) half-sides from its centroid)."""
        c = self.centroid[sel]
        reach = np.sqrt(2.0) * self.half[sel].max() * (1.0 + 1e-9) + margin
        lo, hi = c.min(axis=0) - reach, c.max(axis=0) + reach
        return np.nonzero(np.all((points >= lo) & (points <= hi), axis=1))[0]


@njit(**JIT_PARALLEL)
def _winding(p, c, nrm, t1, t2, half, area, out):
    inv4pi = 1.0 / (4.0 * np.pi)
    for i in prange(p.shape[0]):
        w = 0.0
        for s in range(c.shape[0]):
            rx = c[s, 0] - p[i, 0]
            ry = c[s, 1] - p[i, 1]
            rz = c[s, 2] - p[i, 2]
            r2 = rx * rx + ry * ry + rz * rz
            if r2 < 64.0 * half[s] * half[s]:
                w -= element_solid_angle(p[i, 0], p[i, 1], p[i, 2], c, nrm, t1, t2, half, s)
            else:  # far: the point-source approximation S (r_s - p).n / r^3 = -Omega
                w += area[s] * (rx * nrm[s, 0] + ry * nrm[s, 1] + rz * nrm[s, 2]) / (r2 * np.sqrt(r2))
        out[i] = w * inv4pi


@njit(**JIT_PARALLEL)
def _near(p, c, nrm, t1, t2, half, d_max, out):
    for i in prange(p.shape[0]):
        for s in range(c.shape[0]):
            rx = p[i, 0] - c[s, 0]
            ry = p[i, 1] - c[s, 1]
            rz = p[i, 2] - c[s, 2]
            if rx * rx + ry * ry + rz * rz < d_max * d_max:
                out[i] = True
                break
            d = rx * nrm[s, 0] + ry * nrm[s, 1] + rz * nrm[s, 2]
            if abs(d) < d_max:
                u = rx * t1[s, 0] + ry * t1[s, 1] + rz * t1[s, 2]
                w = rx * t2[s, 0] + ry * t2[s, 1] + rz * t2[s, 2]
                if abs(u) <= half[s] and abs(w) <= half[s]:
                    out[i] = True
                    break
