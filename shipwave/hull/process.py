"""Mesh files -> clean, closed, outward-oriented triangle meshes (trimesh).

Steps (each problem is either repaired and reported, or refused with a HullError):

1. read STL / OBJ / PLY with trimesh (no processing on load, so every change is counted),
   convert ``units`` to metres and check the size is plausible for a body in metres;
2. merge coincident vertices, drop degenerate (zero-height) and duplicate faces;
3. closed bodies: refuse non-manifold edges; fill holes of 3 or 4 edges (a missing
   triangle or quad, ``trimesh.repair.fill_holes``) -- larger holes are refused with
   their size and position, since a fan over a large hole invents geometry;
4. make the winding consistent (``trimesh.repair.fix_winding``) and the normals point out
   of the body: each connected component must enclose a positive volume, otherwise its
   faces are flipped (reported as inverted normals). Open sheets are oriented so that the
   area-weighted normal points to the given fluid side.

trimesh is imported lazily (``errors.require_trimesh``).
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np

from .errors import HullError, require_trimesh

__all__ = ["SUPPORTED_FORMATS", "UNITS", "load_mesh_file", "check_size", "clean_mesh",
           "sha256_of", "boundary_loops"]

SUPPORTED_FORMATS = {".stl": "stl", ".obj": "obj", ".ply": "ply"}
#: metres per unit
UNITS = {"m": 1.0, "cm": 0.01, "mm": 1e-3, "in": 0.0254, "ft": 0.3048}
#: plausible overall size of a body in metres (a 0.01 m model .. a 500 m ship)
SIZE_RANGE_M = (0.01, 500.0)


def sha256_of(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def load_mesh_file(path, units="m"):
    """Read a triangle mesh file; returns (vertices [m], faces, sha256, metres_per_unit)."""
    p = Path(path)
    subject = f"Hull file {p}"
    if units not in UNITS:
        raise HullError("option --units", f"unknown unit '{units}'",
                        f"give one of {', '.join(UNITS)} (the unit the file's coordinates are in)")
    if not p.exists():
        raise HullError(subject, "the file does not exist",
                        "check the path (relative paths start from the current folder "
                        f"{os.getcwd()})")
    if p.is_dir():
        raise HullError(subject, "is a folder, not a mesh file", "give the path of an .stl, .obj or .ply file")
    ext = p.suffix.lower()
    if ext not in SUPPORTED_FORMATS:
        raise HullError(subject, f"unsupported format '{ext or '(no extension)'}'",
                        "give an STL, OBJ or PLY file (.stl/.obj/.ply); convert IGES/STEP first, "
                        "e.g. with gmsh: gmsh.open('hull.igs'); gmsh.model.mesh.generate(2); "
                        "gmsh.write('hull.stl')")
    try:
        size = p.stat().st_size
        digest = sha256_of(p)
    except OSError as exc:
        raise HullError(subject, f"cannot be read ({exc.strerror or exc})",
                        "check the file's permissions and that the disk is readable") from None
    if size == 0:
        raise HullError(subject, "the file is empty (0 bytes)", "export the mesh again from your CAD or mesh tool")
    fmt = SUPPORTED_FORMATS[ext]
    if fmt == "stl":
        _check_stl(p, size, subject)
    trimesh = require_trimesh()
    try:
        mesh = trimesh.load(str(p), file_type=fmt, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for a corrupt file
        raise HullError(subject, f"could not be read as {fmt.upper()} ({type(exc).__name__}: {exc})",
                        f"check that it is a valid {fmt.upper()} file (export it again from your mesh tool)") from None
    faces = np.asarray(getattr(mesh, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    verts = np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))), dtype=np.float64).reshape(-1, 3)
    if len(faces) == 0:
        raise HullError(subject, f"contains no triangles ({len(verts)} vertices, 0 faces)",
                        "export the surface as a triangle mesh (not a point cloud or only lines)")
    if not np.all(np.isfinite(verts)):
        raise HullError(subject, "has vertices with NaN or infinite coordinates",
                        "repair or export the mesh again")
    return verts * UNITS[units], faces, digest, UNITS[units]


def _check_stl(p, size, subject):
    """A binary STL is 84 + 50 n bytes for its n triangles; otherwise it must be ASCII STL."""
    with open(p, "rb") as fh:
        head = fh.read(84)
    if len(head) == 84 and 84 + 50 * int.from_bytes(head[80:84], "little") == size:
        return
    with open(p, "rb") as fh:
        text = fh.read(4096).lstrip().lower()
    if text.startswith(b"solid") and (b"facet" in text or b"endsolid" in text):
        return
    n = int.from_bytes(head[80:84], "little") if len(head) == 84 else 0
    raise HullError(subject, f"is not a valid STL file: not ASCII STL (no 'solid ... facet'), and as binary STL "
                             f"its header announces {n} triangles = {84 + 50 * n} bytes, but the file has {size} bytes "
                             "(truncated or not an STL)",
                    "export the mesh again as STL (binary or ASCII), or give it the extension of its real format")


def check_size(vertices, subject, units):
    """Refuse a body whose size (in metres) suggests the file's unit was misread."""
    ext = np.ptp(vertices, axis=0)
    L = float(ext.max())
    lo, hi = SIZE_RANGE_M
    if lo <= L <= hi:
        return
    per_unit = UNITS[units]
    alts = ", ".join(f"{L / per_unit * UNITS[u]:.4g} m with --units {u}" for u in UNITS if u != units)
    raise HullError(subject, f"the body is {L:.6g} m long (largest extent, read as --units {units}); "
                             f"bodies between {lo:g} m and {hi:g} m are expected, so the unit is probably wrong "
                             f"(it would be {alts})",
                    "pass the unit the file is written in, e.g. --units mm, and use --scale to go to model "
                    "scale; if the size is really meant, pass --any-size")


def boundary_loops(vertices, faces):
    """Open boundary of a mesh: list of (n_edges, perimeter [m], bbox min (3,), bbox max (3,))."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    e = np.sort(faces[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    uniq, count = np.unique(e, axis=0, return_counts=True)
    b = uniq[count == 1]
    if len(b) == 0:
        return []
    nodes, inv = np.unique(b, return_inverse=True)
    inv = inv.reshape(-1, 2)
    g = coo_matrix((np.ones(len(b)), (inv[:, 0], inv[:, 1])), shape=(len(nodes), len(nodes)))
    _, lab = connected_components(g, directed=False)
    loops = []
    for k in np.unique(lab):
        sel = lab[inv[:, 0]] == k
        pts = vertices[nodes[np.unique(inv[sel])]]
        per = float(np.linalg.norm(vertices[b[sel, 0]] - vertices[b[sel, 1]], axis=1).sum())
        loops.append((int(sel.sum()), per, pts.min(axis=0), pts.max(axis=0)))
    return sorted(loops, key=lambda t: -t[1])


def _rng(a, b):
    return f"[{a:.4g}, {b:.4g}]"


def _component_labels(trimesh, mesh):
    return trimesh.graph.connected_component_labels(mesh.face_adjacency, node_count=len(mesh.faces))


def _signed_volume(V, F):
    tri = V[F]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6.0)


def clean_mesh(vertices, faces, subject, closed=True, fluid_side=None):
    """Merge, drop degenerate faces, close (or refuse), orient outward (or towards the fluid).

    Parameters
    ----------
    vertices, faces : arrays
        The mesh in metres.
    subject : str
        Name used in messages (e.g. "Hull file hull.stl").
    closed : bool
        A solid body (must be watertight) or an open sheet.
    fluid_side : (3,) float, optional
        Open sheets: direction of the fluid side; the area-weighted normal is made to
        point along it.

    Returns
    -------
    vertices, faces, report
        ``report`` is a list of sentences describing every change made.
    """
    trimesh = require_trimesh()
    report = []
    mesh = trimesh.Trimesh(np.asarray(vertices, float), np.asarray(faces, np.int64), process=False)
    extent = float(np.ptp(mesh.vertices, axis=0).max())
    nv0 = len(mesh.vertices)
    mesh.merge_vertices()
    if len(mesh.vertices) < nv0:
        report.append(f"merged {nv0 - len(mesh.vertices)} duplicate vertices")
    n0 = len(mesh.faces)
    keep = mesh.nondegenerate_faces(height=1e-9 * max(extent, 1e-300))
    if not keep.all():
        mesh.update_faces(keep)
        report.append(f"dropped {int((~keep).sum())} degenerate (zero-area) faces")
    uf = mesh.unique_faces()
    if not uf.all():
        mesh.update_faces(uf)
        report.append(f"dropped {int((~uf).sum())} duplicate faces")
    mesh.remove_unreferenced_vertices()
    if len(mesh.faces) == 0:
        raise HullError(subject, f"the mesh is degenerate: all {n0} faces have zero area",
                        "export the body surface again (the triangles collapse to lines or points)")
    if closed:
        mesh = _close(trimesh, mesh, subject, report)
        _orient_solid(trimesh, mesh, subject, report)
        vol = _signed_volume(mesh.vertices, mesh.faces)
        if not vol > 1e-9 * extent ** 3:
            raise HullError(subject, f"the mesh is degenerate: it encloses no volume ({vol:.3g} m^3 for "
                                     f"a body {extent:.4g} m long)",
                            "give a closed solid (a flat or collapsed surface cannot be a body); for a wall "
                            "pass --open-sheet with --fluid-side")
    else:
        _orient_sheet(trimesh, mesh, subject, report, fluid_side)
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64), report


def _close(trimesh, mesh, subject, report):
    e = mesh.edges_sorted
    _, counts = np.unique(e, axis=0, return_counts=True)
    if (counts > 2).any():
        raise HullError(subject, f"the mesh is not a closed manifold: {int((counts > 2).sum())} edges are "
                                 "shared by more than two faces (touching or overlapping bodies, internal walls)",
                        "separate the bodies or remove the internal faces in your mesh tool")
    if mesh.is_watertight:
        return mesh
    loops = boundary_loops(mesh.vertices, mesh.faces)
    small = all(n <= 4 for n, *_ in loops)
    if small:
        area0 = mesh.area
        trimesh.repair.fill_holes(mesh)
        if mesh.is_watertight:
            report.append(f"the mesh was not closed: filled {len(loops)} small hole(s) of 3-4 edges "
                          f"(added area {mesh.area - area0:.3g} m^2)")
            return mesh
    n_edges = sum(n for n, *_ in loops)
    n, per, lo, hi = loops[0]
    raise HullError(subject, f"the mesh is not closed: {n_edges} boundary edges in {len(loops)} open loop(s); "
                             f"the largest has {n} edges, perimeter {per:.4g} m, x in {_rng(lo[0], hi[0])}, "
                             f"y in {_rng(lo[1], hi[1])}, z in {_rng(lo[2], hi[2])} m; only holes of 3-4 edges are "
                             "filled automatically (a larger fill would invent geometry)",
                    "close the surface in your mesh tool (e.g. add the deck), or pass --open-sheet with "
                    "--fluid-side if the body is meant to be an open wall")


def _orient_solid(trimesh, mesh, subject, report):
    before = mesh.face_normals.copy()
    consistent = mesh.is_winding_consistent
    trimesh.repair.fix_winding(mesh)
    labels = _component_labels(trimesh, mesh)
    F = mesh.faces.copy()
    n_parts, n_inverted = len(np.unique(labels)), 0
    for k in np.unique(labels):
        sel = labels == k
        if _signed_volume(mesh.vertices, F[sel]) < 0.0:
            F[sel] = F[sel][:, ::-1]
            n_inverted += 1
    mesh.faces = F
    # report the net change against the input, whatever route fix_winding took
    flipped = int((np.einsum("ij,ij->i", before, mesh.face_normals) < 0).sum())
    if not flipped:
        return
    if consistent:
        report.append(f"inverted normals: {n_inverted} of {n_parts} closed part(s) had normals pointing into the "
                      f"body; {flipped} faces were flipped so normals point into the fluid")
    else:
        most = " (most normals pointed into the body: inverted normals)" if flipped > len(F) / 2 else ""
        report.append(f"inconsistent winding: {flipped} faces were flipped to match their neighbours and point "
                      f"into the fluid{most}")


def _orient_sheet(trimesh, mesh, subject, report, fluid_side):
    if fluid_side is None:
        raise HullError(subject, "an open sheet needs the side the fluid is on",
                        "pass --fluid-side, e.g. --fluid-side +y or --fluid-side 0 1 0")
    d = np.asarray(fluid_side, dtype=float)
    d = d / np.linalg.norm(d)
    before = mesh.face_normals.copy()
    consistent = mesh.is_winding_consistent
    trimesh.repair.fix_winding(mesh)
    if not consistent:
        flipped = int((np.einsum("ij,ij->i", before, mesh.face_normals) < 0).sum())
        report.append(f"inconsistent winding: {flipped} faces were flipped to match their neighbours")
    labels = _component_labels(trimesh, mesh)
    F = mesh.faces.copy()
    w = mesh.face_normals * mesh.area_faces[:, None]
    for k in np.unique(labels):
        sel = labels == k
        s = float((w[sel] @ d).sum())
        if abs(s) < 1e-3 * float(mesh.area_faces[sel].sum()):
            raise HullError(subject, f"the fluid side {tuple(np.round(d, 4))} is parallel to the sheet on average, "
                                     "so it does not say which side is wet",
                            "give a --fluid-side direction that the wetted face looks towards")
        if s < 0.0:
            F[sel] = F[sel][:, ::-1]
            report.append(f"normals of an open sheet part ({int(sel.sum())} faces) pointed away from the fluid "
                          "side; flipped")
    mesh.faces = F
