"""XDMF 3 index for particle snapshots, readable by ParaView and VisIt.

The index is light XML only; all arrays stay in the HDF5 snapshot files and
are referenced as ``<relative path>:/<dataset>``.  Paths are relative to the
directory of the ``.xdmf`` file so a run folder can be moved as a whole.
"""

from __future__ import annotations

import os
import pathlib
import xml.etree.ElementTree as ET
from typing import Iterable, NamedTuple

import numpy as np

from .atomic import write_text_atomic

__all__ = ["GridSpec", "xdmf_number_type", "write_xdmf"]

#: Dataset (inside each snapshot file) holding the vertex connectivity 0..N-1.
CONNECTIVITY = "xdmf/connectivity"
_NUMBER_TYPE = {"f": "Float", "i": "Int", "u": "UInt"}


class GridSpec(NamedTuple):
    """What the index needs to know about one snapshot file."""
    time: float
    name: str  # grid name, e.g. "step_00000100"
    h5_path: pathlib.Path
    n: int  # number of particles
    fields: list  # [(dataset name, numpy dtype, n_components 1 or 3)]


def xdmf_number_type(dtype) -> tuple[str, str]:
    """Return XDMF ``(NumberType, Precision)`` for a numpy dtype.

    Parameters
    ----------
    dtype : numpy.dtype or type
        float32/64 or an integer type.

    Returns
    -------
    tuple of str
        E.g. ``("Float", "8")``, ``("Int", "8")``; 1-byte integers are
        ``("Char", "1")`` / ``("UChar", "1")`` as XDMF names them.
    """
    dtype = np.dtype(dtype)
    if dtype.itemsize == 1 and dtype.kind in "iu":
        return ("Char" if dtype.kind == "i" else "UChar"), "1"
    return _NUMBER_TYPE[dtype.kind], str(dtype.itemsize)


def _data_item(parent: ET.Element, ref: str, dtype, dims: tuple) -> None:
    number_type, precision = xdmf_number_type(dtype)
    item = ET.SubElement(parent, "DataItem", Dimensions=" ".join(map(str, dims)),
                         NumberType=number_type, Precision=precision, Format="HDF")
    item.text = ref


def write_xdmf(path: str | os.PathLike, name: str, grids: Iterable[GridSpec]) -> None:
    """Write (atomically) a temporal collection of Polyvertex grids.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.xdmf`` file.
    name : str
        Name of the temporal collection.
    grids : iterable of GridSpec
        One uniform grid per snapshot, in time order.  The field called
        ``position`` becomes the XYZ geometry, every other field a
        node-centred Scalar (1 component) or Vector (3) attribute.
    """
    path = pathlib.Path(path)
    root = ET.Element("Xdmf", Version="3.0")
    collection = ET.SubElement(ET.SubElement(root, "Domain"), "Grid", Name=name,
                               GridType="Collection", CollectionType="Temporal")
    for spec in grids:
        rel = pathlib.Path(os.path.relpath(spec.h5_path, path.parent)).as_posix()
        grid = ET.SubElement(collection, "Grid", Name=spec.name, GridType="Uniform")
        ET.SubElement(grid, "Time", Value=repr(float(spec.time)))
        # Explicit connectivity: ParaView's XDMF 3 reader builds cells only
        # from topology values; without them the points would not render.
        topo = ET.SubElement(grid, "Topology", TopologyType="Polyvertex",
                             NumberOfElements=str(spec.n), NodesPerElement="1")
        _data_item(topo, f"{rel}:/{CONNECTIVITY}", np.int64, (spec.n,))
        geometry = ET.SubElement(grid, "Geometry", GeometryType="XYZ")
        for field, dtype, ncomp in spec.fields:
            dims = (spec.n, 3) if ncomp == 3 else (spec.n,)
            if field == "position":
                parent = geometry
            else:
                parent = ET.SubElement(grid, "Attribute", Name=field, Center="Node",
                                       AttributeType="Vector" if ncomp == 3 else "Scalar")
            _data_item(parent, f"{rel}:/{field}", dtype, dims)
    ET.indent(root)
    text = '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode")
    write_text_atomic(path, text + "\n")
