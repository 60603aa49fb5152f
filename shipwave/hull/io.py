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

__all__ = ["FORMAT", "FORMAT_VERSION", "write_elements", "read_elements"]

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
    return path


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
                              faces=h["mesh/faces"][...].astype(np.int64), attrs=attrs)
    except (OSError, KeyError) as exc:
        raise HullError(subject, f"cannot be read as a shipwave-hull file ({exc})",
                        "write it again with `shipwave hull`") from None
    return el
