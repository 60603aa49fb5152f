"""Conforming refinement: edges <= target, watertight and orientation kept, geometry unchanged."""
from __future__ import annotations

import numpy as np
import pytest
import trimesh

from shipwave.hull.elements import edge_lengths
from shipwave.hull.refine import refine_to_size

from hull_testutil import box_triangles, signed_volume


def test_refined_box_stays_closed_and_outward():
    V, F = box_triangles()
    V2, F2, passes = refine_to_size(V, F, 0.1)
    m = trimesh.Trimesh(V2, F2, process=False)
    assert passes > 0 and len(F2) > 50 * len(F)
    assert edge_lengths(V2, F2).max() <= 0.1 * (1 + 1e-6)
    assert m.is_watertight and m.is_winding_consistent  # no hanging nodes, no flipped child
    assert signed_volume(V2, F2) == pytest.approx(signed_volume(V, F), rel=1e-12)
    assert m.area == pytest.approx(trimesh.Trimesh(V, F).area, rel=1e-12)


def test_trimesh_subdivide_to_size_would_crack_the_mesh():
    # why refine.py exists: trimesh's own routine leaves T-junctions on a mixed-size mesh
    V, F = box_triangles(hi=(4.0, 0.6, 0.25))
    v, f = trimesh.remesh.subdivide_to_size(V, F, max_edge=0.5)
    assert not trimesh.Trimesh(v, f).is_watertight
    V2, F2, _ = refine_to_size(V, F, 0.5)
    assert trimesh.Trimesh(V2, F2).is_watertight


def test_sliver_triangle_bisects_long_edge_only():
    V = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.5, 0.01, 0]])
    F = np.array([[0, 1, 2]])
    V2, F2, _ = refine_to_size(V, F, 0.3)
    tri = V2[F2]
    cr = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(cr[:, 2] > 0)  # every child keeps the parent's orientation
    assert 0.5 * np.linalg.norm(cr, axis=1).sum() == pytest.approx(0.005, rel=1e-12)
    assert edge_lengths(V2, F2).max() <= 0.3


def test_edges_at_target_up_to_float32_are_not_split():
    V = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 1.0, 0]])
    V32 = V.astype(np.float32).astype(float) * (1 + 3e-8)
    _, F2, passes = refine_to_size(V32, np.array([[0, 1, 2]]), np.sqrt(2.0))
    assert passes == 0 and len(F2) == 1
