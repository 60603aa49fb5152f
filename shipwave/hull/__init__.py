"""The hull stage: bodies as surface elements (centroid, area, normal into the fluid).

``make_body(kind="wigley"|"box"|"ruled"|"file", ..., element_size=...) -> HullElements``
builds one body in memory (scene-build time); ``io.write_elements`` / ``io.read_elements``
store it as a ``shipwave-hull`` HDF5 file; ``shipwave hull`` is the command line.
trimesh is only imported (lazily) when a mesh is processed: pip install -e '.[hull]'.
"""
from .elements import HullElements
from .errors import HullError

__all__ = ["make_body", "read_elements", "write_elements", "HullElements", "HullError"]


def make_body(kind="wigley", **kwargs) -> HullElements:
    """See :func:`shipwave.hull.build.make_body`."""
    from .build import make_body as _make

    return _make(kind, **kwargs)


def read_elements(path) -> HullElements:
    """See :func:`shipwave.hull.io.read_elements`."""
    from .io import read_elements as _read

    return _read(path)


def write_elements(path, elements):
    """See :func:`shipwave.hull.io.write_elements`."""
    from .io import write_elements as _write

    return _write(path, elements)
