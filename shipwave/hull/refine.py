"""Conforming refinement of a triangle mesh until every edge is <= a target length.

``trimesh.remesh.subdivide_to_size`` splits only the offending faces 4-ways and returns a
"triangle soup" with hanging nodes (T-junctions), which breaks watertightness and the
solver's closed-surface sums. Here every edge longer than the target is split at its
midpoint *once for all faces sharing it*, and each face is re-triangulated according to
how many of its edges were split (red-green refinement):

* 1 edge  -> 2 triangles (bisection towards the opposite vertex),
* 2 edges -> 3 triangles (the corner between them, the remaining quad cut along its
  shorter diagonal),
* 3 edges -> 4 similar triangles.

Face orientation is preserved (every child has its parent's vertex order) and the mesh
stays conforming, so a watertight input stays watertight. New vertices lie on the old
edges (the flat facets of the input are kept: curvature cannot be recovered from a mesh
file). Pure numpy.
"""
from __future__ import annotations

import numpy as np

__all__ = ["refine_to_size", "unique_edges"]


def unique_edges(faces: np.ndarray):
    """Unique undirected edges (ne,2) and the (n,3) edge id of face edges (v0v1, v1v2, v2v0)."""
    e = faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    e_sorted = np.sort(e, axis=1)
    uniq, inverse = np.unique(e_sorted, axis=0, return_inverse=True)
    return uniq, inverse.reshape(-1, 3)


def refine_to_size(vertices, faces, max_edge, rtol=1e-6, max_passes=40):
    """Split edges longer than ``max_edge*(1+rtol)`` until none is left.

    Parameters
    ----------
    vertices : (nv,3) float
    faces : (n,3) int
    max_edge : float
        Target longest edge [m]. The relative slack ``rtol`` keeps edges that are at the
        target up to float32 rounding (an STL export) from being split again.

    Returns
    -------
    vertices, faces, n_passes
    """
    V = np.asarray(vertices, dtype=np.float64)
    F = np.asarray(faces, dtype=np.int64)
    limit = max_edge * (1.0 + rtol)
    for n_pass in range(max_passes + 1):
        edges, fe = unique_edges(F)
        length = np.linalg.norm(V[edges[:, 0]] - V[edges[:, 1]], axis=1)
        split = length > limit
        if not split.any():
            return V, F, n_pass
        if n_pass == max_passes:
            raise RuntimeError(f"refinement did not reach edge length {max_edge:g} in {max_passes} passes")
        mid_id = np.full(len(edges), -1, dtype=np.int64)
        mid_id[split] = len(V) + np.arange(int(split.sum()))
        V = np.concatenate([V, 0.5 * (V[edges[split, 0]] + V[edges[split, 1]])])
        F = _split_faces(V, F, fe, split, mid_id)
    raise AssertionError("unreachable")  # pragma: no cover


def _rotate(F, M, r):
    """Cyclically rotate rows so that old position r becomes position 0."""
    rows = np.arange(len(F))[:, None]
    order = (r[:, None] + np.arange(3)[None, :]) % 3
    return F[rows, order], M[rows, order]


def _split_faces(V, F, fe, split, mid_id):
    marked = split[fe]                   # (n,3): edge (v_k, v_k+1) is split
    M = mid_id[fe]                       # midpoint id of edge k (or -1)
    k = marked.sum(axis=1)
    out = [F[k == 0]]
    # one split edge: rotate it to position 0, bisect towards v2
    s = k == 1
    if s.any():
        f, m = _rotate(F[s], M[s], np.argmax(marked[s], axis=1))
        out += [np.stack([f[:, 0], m[:, 0], f[:, 2]], 1), np.stack([m[:, 0], f[:, 1], f[:, 2]], 1)]
    # two split edges: rotate the unsplit edge to position 2 (edges 0 and 1 split)
    s = k == 2
    if s.any():
        r = (np.argmin(marked[s], axis=1) + 1) % 3
        f, m = _rotate(F[s], M[s], r)
        v0, v1, v2, m0, m1 = f[:, 0], f[:, 1], f[:, 2], m[:, 0], m[:, 1]
        out.append(np.stack([m0, v1, m1], 1))
        # quad v0-m0-m1-v2: cut along the shorter diagonal for better shapes
        d_a = np.linalg.norm(V[v0] - V[m1], axis=1)
        d_b = np.linalg.norm(V[m0] - V[v2], axis=1)
        a = d_a <= d_b
        out += [np.stack([v0, m0, m1], 1)[a], np.stack([v0, m1, v2], 1)[a],
                np.stack([v0, m0, v2], 1)[~a], np.stack([m0, m1, v2], 1)[~a]]
    s = k == 3
    if s.any():
        f, m = F[s], M[s]
        out += [np.stack([f[:, 0], m[:, 0], m[:, 2]], 1), np.stack([m[:, 0], f[:, 1], m[:, 1]], 1),
                np.stack([m[:, 2], m[:, 1], f[:, 2]], 1), np.stack([m[:, 0], m[:, 1], m[:, 2]], 1)]
    return np.concatenate(out)
