"""Surface elements of a body: the data the solver's boundary-integral wall reads.

Element k is triangle k of the processed mesh: centroid
:math:`\\mathbf r_k=(\\mathbf a+\\mathbf b+\\mathbf c)/3`, area
:math:`S_k=\\tfrac12|(\\mathbf b-\\mathbf a)\\times(\\mathbf c-\\mathbf a)|` and unit normal
:math:`\\mathbf n_k=(\\mathbf b-\\mathbf a)\\times(\\mathbf c-\\mathbf a)/(2S_k)` (right-hand rule on
the face's vertex order), pointing into the fluid (out of the body). Seed §II.B / §IV.B;
De Leffe et al. 2009. All lengths in metres.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["HullElements", "element_geometry", "edge_lengths"]


def element_geometry(vertices: np.ndarray, faces: np.ndarray):
    """Centroid (n,3) [m], area (n,) [m^2] and unit right-hand normal (n,3) of each triangle."""
    tri = vertices[faces]
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    twice = np.linalg.norm(cr, axis=1)
    # a zero-area face has no normal; the processing stage drops such faces before this
    normal = cr / np.where(twice > 0.0, twice, 1.0)[:, None]
    return tri.mean(axis=1), 0.5 * twice, normal


def edge_lengths(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(n,3) lengths of edges (v0,v1), (v1,v2), (v2,v0) of each face [m]."""
    tri = vertices[faces]
    return np.linalg.norm(tri[:, [1, 2, 0]] - tri, axis=2)


@dataclass
class HullElements:
    """One body as surface elements (the in-memory form of a ``shipwave-hull`` HDF5 file).

    Attributes
    ----------
    centroid : (n,3) float64, m
    area : (n,) float64, m^2
    normal : (n,3) float64, unit, pointing into the fluid
    vertices : (nv,3) float64, m -- the processed triangle mesh
    faces : (n,3) int64 -- element k is face k; right-hand normal of face k = normal[k]
    attrs : dict -- metadata (see ``shipwave.hull.io`` for the keys)
    """

    centroid: np.ndarray
    area: np.ndarray
    normal: np.ndarray
    vertices: np.ndarray
    faces: np.ndarray
    attrs: dict = field(default_factory=dict)

    @classmethod
    def from_mesh(cls, vertices, faces, attrs=None) -> "HullElements":
        """Elements of an (already oriented) triangle mesh."""
        v = np.ascontiguousarray(vertices, dtype=np.float64)
        f = np.ascontiguousarray(faces, dtype=np.int64)
        c, a, n = element_geometry(v, f)
        return cls(c, a, n, v, f, dict(attrs or {}))

    @property
    def n(self) -> int:
        """Number of elements."""
        return int(self.area.shape[0])
