"""The ``shipwave-hull`` HDF5 file (format version 1): writer and reader.

One file per body; data in metres, float64::

    /elements/centroid  (n,3)  element centroids [m]
    /elements/area      (n,)   element areas [m^2]
    /elements/normal    (n,3)  unit normals pointing INTO THE FLUID (out of the body)
    /mesh/vertices      (nv,3) processed triangle mesh [m]
    /mesh/faces         (n,3)  int64; element k = face k; right-hand normal = /elements/normal

Root attributes: ``format = "shipwave-hull"``, ``format_version = 1``, ``kind``
(wigley/box/ruled/file), ``closed``, ``source``, ``source_sha256`` (empty for parametric
bodies), ``units`` (of the input), ``element_size_target``, ``element_size_min/mean/max``
(longest edge of each triangle; ``element_size_measure`` says so; ``sqrt_area_*`` too),
``n_elements``, ``total_area``, ``waterline_z``, ``hydrostatics_computed`` and
``hydrostatics_note``, and for closed bodies ``displaced_volume``, ``wetted_surface``,
``waterplane_area``, ``centre_of_buoyancy`` (3), ``block_coefficient``, ``length_wl``,
``beam_wl``, ``draft``; ``repairs`` (JSON list of what processing changed), ``options``
(JSON), ``shipwave_version``, ``git_revision``, ``created_utc``. Written atomically.
"""
from __future__ import annotations

import datetime as _dt
import os
from pathlib import Path

import h5py
import numpy as np

from .elements import HullElements
from .errors import HullError

__all__ = ["FORMAT", "FORMAT_VERSION", "write_elements", "read_elements", "check_body_fits"]

FORMAT = "shipwave-hull"
FORMAT_VERSION = 1


def _provenance():
    from shipwave import __version__
    from solver.io.run_record import git_revision

    g = git_revision(Path(__file__).resolve().parent)
    rev = "" if g is None else g["revision"] + ("-dirty" if g.get("dirty") else "")
    return {"shipwave_version": __version__, "git_revision": rev,
            "created_utc": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}


def write_elements(path: str | os.PathLike, el: HullElements) -> Path:
    """Write ``el`` to ``path`` atomically (temporary file, fsync, rename)."""
    from solver.io.atomic import atomic_path

    path = Path(path)
    if not path.parent.is_dir():
        raise HullError(f"option --out {path}", f"the folder {path.parent} does not exist",
                        "create it first or give an existing folder")
    attrs = {**el.attrs, **{k: v for k, v in _provenance().items() if k not in el.attrs}}
    attrs.update(format=FORMAT, format_version=FORMAT_VERSION, n_elements=el.n)
    try:
        _write(path, el, attrs, atomic_path)
    except OSError as exc:  # full disk, read-only or virtual file system: atomic_path left no file
        raise HullError(f"option --out {path}", f"the file cannot be written ({exc.strerror or exc}); nothing "
                        "was written", "free disk space, or give --out on a writable disk") from None
    return path


def _write(path, el, attrs, atomic_path):
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as h:
            g = h.create_group("elements")
            g.create_dataset("centroid", data=np.asarray(el.centroid, np.float64))
            g.create_dataset("area", data=np.asarray(el.area, np.float64))
            g.create_dataset("normal", data=np.asarray(el.normal, np.float64))
            m = h.create_group("mesh")
            m.create_dataset("vertices", data=np.asarray(el.vertices, np.float64))
            m.create_dataset("faces", data=np.asarray(el.faces, np.int64))
            g["centroid"].attrs["units"] = "m"
            g["area"].attrs["units"] = "m^2"
            g["normal"].attrs["description"] = "unit normal pointing into the fluid (out of the body)"
            m["vertices"].attrs["units"] = "m"
            for k, v in attrs.items():
                h.attrs[k] = "" if v is None else v


def _plain(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.bool_):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.floating):
        return float(v)
    return v


def read_elements(path: str | os.PathLike) -> HullElements:
    """Read a ``shipwave-hull`` file; raises HullError with the fix if it is not one."""
    p = Path(path)
    subject = f"Hull elements file {p}"
    if not p.is_file():
        raise HullError(subject, "does not exist", "run `shipwave hull ... --out FILE` first, or check the path")
    try:
        with h5py.File(p, "r") as h:
            attrs = {k: _plain(v) for k, v in h.attrs.items()}
            if attrs.get("format") != FORMAT:
                raise HullError(subject, f"is not a shipwave-hull file (format attribute {attrs.get('format')!r})",
                                "give a file written by `shipwave hull`")
            if int(attrs.get("format_version", -1)) != FORMAT_VERSION:
                raise HullError(subject, f"has format_version {attrs.get('format_version')!r}; this code reads "
                                         f"{FORMAT_VERSION}", "write it again with this version of `shipwave hull`")
            el = HullElements(centroid=h["elements/centroid"][...], area=h["elements/area"][...],
                              normal=h["elements/normal"][...], vertices=h["mesh/vertices"][...],
                              faces=h["mesh/faces"][...], attrs=attrs)
    except (OSError, KeyError, ValueError, TypeError, RuntimeError, OverflowError) as exc:
        raise HullError(subject, f"cannot be read as a shipwave-hull file ({' '.join(str(exc).split())})",
                        "write it again with `shipwave hull`") from None
    _check_arrays(el, subject)
    return el


def _check_arrays(el: HullElements, subject: str) -> None:
    """Shapes, finiteness and face indices of a read file: a damaged file must not become a silent body."""
    n, nv = len(el.area), len(el.vertices)
    want = {"elements/centroid": (el.centroid, (n, 3)), "elements/area": (el.area, (n,)),
            "elements/normal": (el.normal, (n, 3)), "mesh/vertices": (el.vertices, (nv, 3)),
            "mesh/faces": (el.faces, (n, 3))}
    for name, (arr, shape) in want.items():
        if arr.shape != shape or arr.dtype.kind not in "fiu":
            raise HullError(subject, f"dataset /{name} is {arr.dtype} {arr.shape}, expected {shape} numbers "
                                     f"for {n} elements", "write it again with `shipwave hull`")
        if not np.all(np.isfinite(arr)):
            raise HullError(subject, f"dataset /{name} holds NaN or infinite values", "write it again with `shipwave hull`")
    declared = el.attrs.get("n_elements", n)
    if n == 0 or isinstance(declared, (bool, str)) or not np.isscalar(declared) or declared != n:
        raise HullError(subject, f"holds {n} elements but its n_elements attribute says {el.attrs.get('n_elements')!r}",
                        "write it again with `shipwave hull`")
    if el.faces.dtype.kind not in "iu":
        raise HullError(subject, f"/mesh/faces holds {el.faces.dtype} values, not vertex numbers",
                        "write it again with `shipwave hull`")
    el.faces = el.faces.astype(np.int64)
    if (el.faces < 0).any() or (el.faces >= nv).any():
        raise HullError(subject, f"/mesh/faces refers to vertices outside 0..{nv - 1}", "write it again with `shipwave hull`")
    if not (el.area > 0).all() or not np.allclose(np.linalg.norm(el.normal, axis=1), 1.0, atol=1e-6):
        raise HullError(subject, "has elements of zero or negative area, or normals that are not unit vectors",
                        "write it again with `shipwave hull`")


def check_body_fits(el: HullElements, domain_min, domain_max, dx: float, subject: str | None = None) -> None:
    """Refuse a hull file whose size or place cannot be meant for this scene: larger than 10 domains
    (the usual cause: a mesh in mm read as m, 1000x too large), smaller than two particle spacings
    (in m read as mm, or meshed for another --scale: no particle would see it), or wholly outside
    the domain (a wrong --translate).  Raises HullError."""
    subject = subject or f"Hull elements file {el.attrs.get('source', '')}"
    V = np.asarray(el.vertices, float)
    lo_b, hi_b = V.min(axis=0), V.max(axis=0)
    lo_d, hi_d = np.asarray(domain_min, float), np.asarray(domain_max, float)
    size, dom = float((hi_b - lo_b).max()), float((hi_d - lo_d).max())
    units = ("re-make it with the unit the mesh is written in (shipwave hull MESH --units mm|cm|m) and the "
             "scale of this run (--scale), or fix the scene's domain and dx")
    if size > 10.0 * dom:
        raise HullError(subject, f"the body is {size:.4g} m long, {size / dom:.3g} x the scene's domain "
                                 f"({dom:.4g} m): its unit is probably wrong (a mesh in mm read as m is 1000 x too large)",
                        units)
    if size < 2.0 * dx:
        raise HullError(subject, f"the body is {size:.4g} m long, less than two particle spacings (dx = {dx:.4g} m): "
                                 "no particle would feel it; its unit is probably wrong (a mesh in m read as mm is "
                                 "1000 x too small)", units)
    if (hi_b < lo_d).any() or (lo_b > hi_d).any():
        raise HullError(subject, f"the body (x, y, z from {np.round(lo_b, 4).tolist()} to {np.round(hi_b, 4).tolist()} m) "
                                 f"lies wholly outside the domain ({list(domain_min)} to {list(domain_max)} m)",
                        "move it with shipwave hull ... --translate DX DY DZ, or fix the domain")
