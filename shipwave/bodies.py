"""Bodies of a scene file as solver surface elements, and the initial fill around them.

A box becomes a structured tiling of near-square elements
(:meth:`solver.boundaries.SurfaceElements.box`: the square patches of the
solid-angle formula then tile each face exactly); a Wigley hull is made by the
hull stage (:func:`shipwave.hull.make_body`); a file is a ``shipwave-hull``
HDF5 file written by ``shipwave hull``.  Element sizes (defaults and limits per kind):
:data:`shipwave.config.derived.ELEMENT_SIZE_DEFAULT` and ``ELEMENT_SIZE_LIMIT``.
"""
import numpy as np

from solver.boundaries import SurfaceElements
from solver.particles import FluidParticles

from .config.derived import default_element_size, element_size_limit


#: hull-stage hydrostatics kept per body in ``bodies.h5`` (shipwave.hull.io lists them)
HYDROSTATICS_KEYS = ("displaced_volume", "wetted_surface", "waterplane_area", "length_wl", "beam_wl", "draft",
                     "waterline_z")


def body_elements(cfg):
    """SurfaceElements of every body of a scene configuration, or None if it has none."""
    bodies = _body_dicts(cfg)
    return None if bodies is None else SurfaceElements.from_bodies(bodies)


def _body_dicts(cfg):
    """Per body: ``name, centroid, area, normal, closed`` and ``hydrostatics`` (the hull stage's, or {})."""
    if not cfg.bodies:
        return None
    h = cfg.numerics.h
    bodies = []
    for j, b in enumerate(cfg.bodies):
        size = b.element_size if b.element_size is not None else default_element_size(b.kind, h)
        if b.kind == "box":
            el = SurfaceElements.box(b.param("min"), b.param("max"), size, b.name)
            bodies.append({"name": b.name, "centroid": el.centroid, "area": el.area, "normal": el.normal,
                           "closed": True, "hydrostatics": {}})
            continue
        hull = _hull(cfg, j, b, size)
        hs = {k: float(hull.attrs[k]) for k in HYDROSTATICS_KEYS
              if k in hull.attrs and np.ndim(hull.attrs[k]) == 0 and hull.attrs.get("hydrostatics_computed", True)}
        bodies.append({"name": b.name, "centroid": hull.centroid, "area": hull.area, "normal": hull.normal,
                       "closed": bool(hull.attrs.get("closed", True)), "hydrostatics": hs})
    return bodies


def write_bodies(path, cfg):
    """The scene's bodies as the solver sees them, for the stages after the run: ``bodies.h5``.

    Layout: ``/centroid (n,3)``, ``/area (n,)``, ``/normal (n,3)`` (into the fluid), ``/body (n,)`` (index
    into the root attribute ``body_names``, JSON); root attributes ``format = "shipwave-bodies"``,
    ``closed`` (JSON list) and, per body ``NAME``, its hull-stage hydrostatics as ``NAME.wetted_surface``
    etc. (:data:`HYDROSTATICS_KEYS`; m, m^2, m^3; none for a box).  Written atomically; nothing for a
    scene without bodies.  Read with :func:`read_bodies`."""
    import json

    import h5py

    from solver.io import atomic_path

    bodies = _body_dicts(cfg)
    if bodies is None:
        return None
    el = SurfaceElements.from_bodies(bodies)
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = "shipwave-bodies"
            f.attrs["body_names"] = json.dumps(el.body_names)
            f.attrs["closed"] = json.dumps(el.closed)
            for b in bodies:
                for k, v in b["hydrostatics"].items():
                    f.attrs[f"{b['name']}.{k}"] = v
            for k in ("centroid", "area", "normal", "body"):
                f.create_dataset(k, data=getattr(el, k))
    return path


def read_bodies(path):
    """``(SurfaceElements, {body name: hydrostatics dict})`` from a ``bodies.h5`` of :func:`write_bodies`;
    raises ``ValueError`` naming the file when it is not one."""
    import json

    import h5py

    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != "shipwave-bodies":
                raise ValueError(f"{path}: not a shipwave bodies file (no format = shipwave-bodies)")
            names, closed = json.loads(f.attrs["body_names"]), json.loads(f.attrs["closed"])
            el = SurfaceElements(f["centroid"][...], f["area"][...], f["normal"][...], f["body"][...], names, closed)
            hs = {n: {k: float(f.attrs[f"{n}.{k}"]) for k in HYDROSTATICS_KEYS if f"{n}.{k}" in f.attrs}
                  for n in names}
    except (OSError, KeyError) as exc:
        raise ValueError(f"{path}: cannot be read as a shipwave bodies file ({exc})") from None
    return el, hs


def _hull(cfg, j, b, size):
    from .config import SceneError
    from .hull import HullError

    try:
        if b.kind == "file":
            from .hull import read_elements
            from .hull.io import check_body_fits

            hull = read_elements(b.param("path"))
            check_body_fits(hull, cfg.domain.min, cfg.domain.max, cfg.numerics.dx)  # units, place (HullError)
            _check_file_element_size(cfg, j, b, hull)
            _check_file_thickness(cfg, j, hull)
            return hull
        from .hull import make_body

        pos = b.param("position")
        return make_body("wigley", element_size=size, L=b.param("length"), B=b.param("beam"),
                         T=b.param("draft"), freeboard=b.param("freeboard"), translate=tuple(pos),
                         waterline=float(pos[2]))
    except HullError as exc:
        raise SceneError(str(cfg.source), str(exc), "fix the body definition or the hull file",
                         key=f"bodies[{j}].{b.kind}") from None


def _check_file_element_size(cfg, j, b, hull):
    """A hull file meshed for a coarser run would silently degrade the wall terms: refuse it (the limit of
    ``element_size`` for a hull, :func:`shipwave.config.derived.element_size_limit`)."""
    from .config import SceneError

    h = cfg.numerics.h
    edge = hull.attrs.get("element_size_max")
    if edge is None or float(edge) <= element_size_limit("file", h) * (1 + 1e-9):
        return
    raise SceneError(
        str(cfg.source),
        f"the elements of {b.param('path')} have edges up to {float(edge):.4g} m, larger than h = {h:.4g} m of "
        f"this run (dx = {cfg.numerics.dx:.4g} m after --scale {cfg.scale:g}); the wall terms lose accuracy "
        "quickly above that (docs/validation.md)",
        f"mesh the body for this run: shipwave hull ... --scene {cfg.source} --scene-scale {cfg.scale:g} "
        f"--out FILE (element size {default_element_size('file', 1.0):g} h), or run at a coarser --scale",
        key=f"bodies[{j}].file")


def _check_file_thickness(cfg, j, hull):
    """The scene check of bodies thinner than the kernel support (shipwave.config.checks), with the
    file's bounding box, which the scene loader cannot know."""
    from .config import SceneError
    from .config.checks import thin_body_problems
    from .config.schema import fill_defaults

    V = np.asarray(hull.vertices, float)
    d = fill_defaults(cfg.to_dict(provenance=False))
    for p in thin_body_problems(d, {j: (V.min(axis=0).tolist(), V.max(axis=0).tolist())}):
        raise SceneError(str(cfg.source), p.problem, p.fix, key=".".join(map(str, p.path)))


def remove_inside(fluid: FluidParticles, elements, gap: float) -> FluidParticles:
    """The fluid particles outside every closed body and at least ``gap`` [m] from every element.

    Inside test: generalised winding number > 0.5 (Barill et al. 2018).  The
    scenes' gap is ``numerics.body_fill_gap`` x dx (default dx/2, the lattice's
    own half spacing); a relative 1e-6 tolerance keeps a lattice plane that lies
    exactly at the gap from a face (round-off must not decide).
    """
    if elements is None:
        return fluid
    inside = elements.winding_number(fluid.x) > 0.5
    near = elements.distance_below(fluid.x, gap * (1.0 - 1e-6)) if gap > 0 else np.zeros(fluid.n, dtype=bool)
    keep = ~(inside | near)
    return FluidParticles(fluid.x[keep], fluid.v[keep], fluid.rho[keep], fluid.m[keep],
                          np.arange(int(keep.sum()), dtype=np.int64))
