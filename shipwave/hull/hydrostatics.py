"""Hydrostatics of a closed, outward-oriented triangle mesh at a horizontal waterline.

The mesh is clipped at :math:`z=z_w` (exactly, triangle by triangle); only the wetted
part :math:`S_w` (below the plane) is integrated. The divergence theorem on the
submerged volume :math:`V` uses fields that vanish on the waterplane, so the (unknown,
possibly multiply-connected) waterplane cap never has to be triangulated:

.. math::
    V=\\oint_{S_w}(z-z_w)\\,n_z\\,dS,\\qquad
    V\\,x_B=\\oint_{S_w}x\\,(z-z_w)\\,n_z\\,dS,\\qquad
    V\\,z_B=\\oint_{S_w}\\tfrac12(z^2-z_w^2)\\,n_z\\,dS,\\qquad
    A_{wp}=-\\oint_{S_w}n_z\\,dS,

(:math:`\\mathbf n` outward; the last from :math:`\\oint n_z=0` over the closed
submerged volume, whose cap has :math:`n_z=+1`). The integrands are at most quadratic on
each flat facet, so the edge-midpoint rule is exact. Wetted surface = area of
:math:`S_w`; :math:`C_b=V/(L_{wl}B_{wl}T)` with waterline length and beam measured on the
waterline polygon along the body axes (x rotated by ``heading_deg``) and draft
:math:`T=z_w-z_{min}` (or :math:`z_w-` a given keel baseline). Units: m, m^2, m^3.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["clip_below", "hydrostatics"]


def clip_below(vertices, faces, z_w, tol=0.0):
    """Clip a triangle mesh to z <= z_w.

    Returns
    -------
    tri : (k,3,3) float
        Wetted sub-triangles with the parent's orientation. Faces lying in the plane
        (all |z-z_w| <= tol) are excluded: they are waterplane, not wetted surface.
    cut : (m,3) float
        Points on the waterline (edge crossings and vertices on the plane).
    """
    tri = np.asarray(vertices, dtype=np.float64)[np.asarray(faces)]
    d = tri[:, :, 2] - z_w
    d = np.where(np.abs(d) <= tol, 0.0, d)
    inside = d <= 0.0
    n_in = inside.sum(axis=1)
    in_plane = (d == 0.0).all(axis=1)
    parts = [tri[(n_in == 3) & ~in_plane]]
    cuts = [tri[d == 0.0]]
    rows = np.arange(len(tri))

    def rot(sel, r):
        order = (r[:, None] + np.arange(3)[None, :]) % 3
        return tri[rows[sel][:, None], order], d[rows[sel][:, None], order]

    def cross_pt(p, q, dp, dq):  # dp <= 0 < dq, so dp - dq < 0: no division by zero
        s = (dp / (dp - dq))[:, None]
        return p + s * (q - p)

    s1 = n_in == 1
    if s1.any():  # inside vertex first: a in, b and c out
        t, dd = rot(s1, np.argmax(inside[s1], axis=1))
        pab = cross_pt(t[:, 0], t[:, 1], dd[:, 0], dd[:, 1])
        pac = cross_pt(t[:, 0], t[:, 2], dd[:, 0], dd[:, 2])
        parts.append(np.stack([t[:, 0], pab, pac], axis=1))
        cuts += [pab, pac]
    s2 = n_in == 2
    if s2.any():  # outside vertex last: a, b in, c out
        t, dd = rot(s2, (np.argmin(inside[s2], axis=1) + 1) % 3)
        pbc = cross_pt(t[:, 1], t[:, 2], dd[:, 1], dd[:, 2])
        pac = cross_pt(t[:, 0], t[:, 2], dd[:, 0], dd[:, 2])
        parts += [np.stack([t[:, 0], t[:, 1], pbc], axis=1), np.stack([t[:, 0], pbc, pac], axis=1)]
        cuts += [pbc, pac]
    return np.concatenate(parts), np.concatenate(cuts)


def hydrostatics(vertices, faces, z_w=0.0, heading_deg=0.0, baseline_z=None):
    """Hydrostatic quantities of the closed outward mesh below the plane z = z_w.

    ``baseline_z``: height of the keel baseline from which the draft is measured
    (default: the lowest point of the mesh; give it when a sonar dome or an appendage
    reaches below the keel).

    Returns
    -------
    dict
        ``displaced_volume`` [m^3], ``wetted_surface`` [m^2], ``waterplane_area`` [m^2],
        ``centre_of_buoyancy`` (3,) [m], ``length_wl``, ``beam_wl``, ``draft`` [m],
        ``block_coefficient`` [-], ``submerged`` (True if no waterline, then L_wl, B_wl
        and C_b are NaN).
    """
    V = np.asarray(vertices, dtype=np.float64)
    scale = float(np.ptp(V, axis=0).max())
    tri, cut = clip_below(V, faces, z_w, tol=1e-12 * scale)
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    cr = np.cross(b - a, c - a)
    area = 0.5 * np.linalg.norm(cr, axis=1)
    an_z = 0.5 * cr[:, 2]                      # S_k n_z,k
    mids = np.stack([0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)], axis=1)
    zc = tri[:, :, 2].mean(axis=1)
    vol = float(np.sum(an_z * (zc - z_w)))
    zm = mids[:, :, 2]
    mx = float(np.sum(an_z * np.mean(mids[:, :, 0] * (zm - z_w), axis=1)))
    my = float(np.sum(an_z * np.mean(mids[:, :, 1] * (zm - z_w), axis=1)))
    mz = float(np.sum(an_z * np.mean(0.5 * (zm ** 2 - z_w ** 2), axis=1)))
    cb = np.array([mx, my, mz]) / vol if vol != 0.0 else np.full(3, np.nan)
    draft = float(z_w - (V[:, 2].min() if baseline_z is None else baseline_z))
    th = math.radians(heading_deg)
    ex, ey = np.array([math.cos(th), math.sin(th)]), np.array([-math.sin(th), math.cos(th)])
    submerged = len(cut) == 0
    if submerged:
        lwl = bwl = cbk = float("nan")
    else:
        lwl = float(np.ptp(cut[:, :2] @ ex))
        bwl = float(np.ptp(cut[:, :2] @ ey))
        cbk = vol / (lwl * bwl * draft) if lwl * bwl * draft > 0 else float("nan")
    return {
        "displaced_volume": vol,
        "wetted_surface": float(area.sum()),
        "waterplane_area": 0.0 if submerged else float(-an_z.sum()),  # no cap: the sum is round-off
        "centre_of_buoyancy": cb,
        "length_wl": lwl,
        "beam_wl": bwl,
        "draft": draft,
        "block_coefficient": cbk,
        "submerged": submerged,
    }
