r"""The free surface next to bodies: mirror images of the fluid across the body surface, the masking of
columns inside a body, and the hull's waterline (the stations of the hull wave profile).

Next to a body the colour function :math:`C=\sum_j V_jW(\mathbf x-\mathbf r_j)` lacks the part of the
kernel support that lies inside the body, so the level :math:`C=0.5` bends down there (a vertical wall
halves C at the contact line).  The extraction completes the support as the solver does for mirror
walls: every fluid particle within ``reach`` of a body is mirrored across the tangent plane of its
nearest element, :math:`\mathbf r'=\mathbf r-2[(\mathbf r-\mathbf c_s)\cdot\mathbf n_s]\,\mathbf n_s`,
with its volume.  An image is kept only inside the body and in the part of it nearest to its own face
(the element nearest to the image faces the same way, within 60 degrees): across a body thinner than two
supports, past an edge or across a sharp stem it would add to the supports of points on another face,
whose own images complete them already.  For a locally plane wall this is exact (``tests/unit/pipeline/test_extract_bodies.py``).

A column whose level lies inside a closed body (winding number > 0.5) is the body's footprint, not
water: it is masked (NaN).
"""
import numpy as np


def body_images(x, volume, elements, reach):
    """The fluid's mirror images across the surface of the bodies (module docstring).

    Parameters
    ----------
    x : (N, 3) fluid positions [m]; volume : (N,) volumes [m^3];
    elements : :class:`solver.boundaries.SurfaceElements` (the bodies' own elements);
    reach : kernel support radius [m] (particles farther from the surface get no image).

    Returns
    -------
    (M, 3) image positions [m], (M,) image volumes [m^3]
    """
    from scipy.spatial import cKDTree

    real = elements.body >= 0
    c, nrm = elements.centroid[real], elements.normal[real]
    if c.shape[0] == 0 or x.shape[0] == 0:
        return np.empty((0, 3)), np.empty(0)
    tree = cKDTree(c)
    d_near, k = tree.query(x, distance_upper_bound=reach + 2.0 * float(np.sqrt(elements.area[real].max())))
    cand = np.isfinite(d_near)
    k = k[cand]
    xc = x[cand]
    d = np.einsum("ij,ij->i", xc - c[k], nrm[k])
    front = (d >= 0.0) & (d < reach)
    img = xc[front] - 2.0 * d[front, None] * nrm[k[front]]
    vol = np.asarray(volume)[cand][front]
    if img.shape[0] == 0:
        return img, vol
    # an image belongs to the part of the body nearest to its own face: across a thin body or past an edge
    # it would add to the supports of points on another face, whose own images already complete them
    d2, k2 = tree.query(img, k=2)
    # on the bisector of an edge two images of one point meet, one from each face: a tie is given to the
    # element of smaller index, so exactly one of them is kept (round-off must not decide)
    tie = np.abs(d2[:, 1] - d2[:, 0]) <= 1e-6 * (d2[:, 0] + np.sqrt(elements.area[real].min()))
    k_img = np.where(tie, k2.min(axis=1), k2[:, 0])
    own = np.einsum("ij,ij->i", nrm[k_img], nrm[k[front]]) > OWN_FACE_COS
    inside = own & (elements.winding_number(img) > 0.5)
    return img[inside], vol[inside]


#: an image is kept where the element nearest to it faces within 60 degrees of the one it was mirrored across
OWN_FACE_COS = 0.5


def mask_inside(points_xy, eta, elements):
    """``eta`` with NaN where the point (x, y, eta) lies inside a closed body (its footprint)."""
    eta = np.array(eta, dtype=float)
    ok = np.isfinite(eta)
    if ok.any():
        p = np.column_stack([np.asarray(points_xy)[ok], eta[ok]])
        inside = elements.winding_number(p) > 0.5
        idx = np.nonzero(ok)[0]
        eta[idx[inside]] = np.nan
    return eta


def waterline(elements, body, level, stations, y_out):
    """Half-breadth of ``body`` at the still-water ``level`` [m] on the side towards ``y_out``.

    For each station x the largest |y - y_c| still inside the body at z = level - 1e-9 (bisection on the
    winding number from the body's centre line y_c, the middle of its elements' y range; 48 halvings).
    Returns ``(x, y)`` of the stations that lie within the body's length at that level.
    """
    sel = elements.body == body
    yc = 0.5 * (elements.centroid[sel, 1].min() + elements.centroid[sel, 1].max())
    z = level - 1e-9 * max(1.0, abs(level))
    xs = np.asarray(stations, dtype=float)
    y_in = np.full(xs.size, yc)
    inside = elements.winding_number(np.column_stack([xs, y_in, np.full(xs.size, z)])) > 0.5
    xs, y_in = xs[inside], y_in[inside]
    lo, hi = y_in.copy(), np.full(xs.size, float(y_out))
    for _ in range(48):
        mid = 0.5 * (lo + hi)
        w = elements.winding_number(np.column_stack([xs, mid, np.full(xs.size, z)])) > 0.5
        lo = np.where(w, mid, lo)
        hi = np.where(w, hi, mid)
    return xs, 0.5 * (lo + hi)
