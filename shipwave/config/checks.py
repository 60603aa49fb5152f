"""Scene checks that JSON Schema cannot express.

They run on the schema-valid, default-filled scene dict (dx already scaled, every optional
key present with its schema default) and return :class:`Problem` objects in document order.  Geometry comparisons
use a tolerance of 1e-9 times the domain size so that values written with a
finite number of decimals (0.02 vs 4*0.005) compare as intended.
"""
from __future__ import annotations

import math
import warnings

from .derived import (ELEMENT_SIZE_DEFAULT, ELEMENT_SIZE_LIMIT, default_element_size,  # noqa: F401 (re-exported)
                      derive_c0, element_size_limit, reference_speed, smoothing_length, support_radius,
                      wigley_freeboard)
from .errors import Problem, SceneWarning, show
from .model import AXES

__all__ = ["semantic_problems", "derive_c0", "reference_speed", "scene_warnings", "thin_body_problems"]


def semantic_problems(d: dict, scale: float) -> list[Problem]:
    probs = _domain_problems(d)
    if probs:  # the other geometry checks compare against the domain
        return probs
    probs += _wall_problems(d)
    probs += _fluid_problems(d, scale)
    probs += _body_problems(d)
    probs += _thin_body_problems(d)
    probs += _relaxation_problems(d)
    probs += _shifting_problems(d)
    probs += _packing_problems(d)
    probs += _multi_resolution_problems(d)
    probs += _extract_problems(d)
    if not probs:  # c0 derivation needs sane fluid blocks
        probs += _c0_problems(d)
    return probs


def _relaxation_problems(d: dict) -> list[Problem]:
    # an open channel's buffers move with the stream from t = 0; relaxing them at rest is not built
    if d["relaxation"] is not None and d["open_boundaries"] is not None:
        return [Problem(("relaxation",),
                        "is not available with open_boundaries (the inflow buffer is not relaxed at rest)",
                        "remove relaxation: from this scene, or the open_boundaries: section")]
    # the submerged cube across the band interface, relaxed, carried about 20 % less than its buoyancy (one
    # run, not a test); packed, it carries it within 1.1 % (tests/integration/test_cli_bodies.py)
    if d["relaxation"] is not None and d["multi_resolution"] is not None and d["bodies"]:
        return [Problem(("relaxation",),
                        "is not available with multi_resolution and bodies: relaxing the two lattices next to a "
                        "body leaves it about 20 % short of its buoyancy",
                        "replace relaxation: by packing: {iterations: 60}")]
    return []


def _shifting_problems(d: dict) -> list[Problem]:
    # the shifting sums hold the fluid and the mirror images only (solver.shifting)
    if d["particle_shifting"] is None:
        return []
    if d["bodies"]:
        return [Problem(("particle_shifting",), "is not available with bodies (the surface elements are not in "
                        "the shifting sums: particles next to a body would be pushed into it)",
                        "remove particle_shifting:, or the bodies")]
    if d["open_boundaries"] is not None:
        return [Problem(("particle_shifting",), "is not available with open_boundaries (the buffers are not in "
                        "the shifting sums)", "remove particle_shifting:, or the open_boundaries: section")]
    # A quasi-2D slab (two mirror walls closer than twice the support) is a 2D flow only while its layers
    # stay identical; the shifting moves a cubic lattice towards an isotropic one (a 1e-3 dx perturbation
    # of the lattice grows in 30 shifts: tests/unit/solver/test_shifting.py), so the layers drift apart
    # along the slab's normal and the flow turns 3D.
    n = d["numerics"]
    reach = 2.0 * support_radius(n["kernel"], smoothing_length(n["h_over_dx"], n["dx"]))
    sides = {(w["axis"], w["side"]) for w in d["walls"]}
    for a, axis in enumerate(AXES):
        width = d["domain"]["max"][a] - d["domain"]["min"][a]
        if (axis, "min") in sides and (axis, "max") in sides and width < reach:
            return [Problem(("particle_shifting",),
                            f"is not available in a quasi-2D slab: the mirror walls at {axis} = "
                            f"{d['domain']['min'][a]:g} and {d['domain']['max'][a]:g} m are {width:g} m apart, less "
                            f"than twice the kernel support ({reach:g} m), and the shifting rearranges the slab's "
                            f"layers along {axis} (the flow turns 3D)",
                            f"remove particle_shifting:, or widen the slab along {axis} to at least {reach:g} m")]
    return []


def _extract_problems(d: dict) -> list[Problem]:
    w = d["extract"]["mean_window"]
    if w is not None and not w[0] < w[1]:
        return [Problem(("extract", "mean_window"), f"is [{w[0]:g}, {w[1]:g}] s, which is not a window t0 < t1",
                        "give [t0, t1] with t0 < t1, or null for the second half of the run")]
    return []


def _multi_resolution_problems(d: dict) -> list[Problem]:
    mr = d["multi_resolution"]
    if mr is None:
        return []
    from .model import still_water_level

    key = ("multi_resolution",)
    level = still_water_level(d)
    if level is None:
        return [Problem(key, "needs still water: one common top of the fluid blocks and gravity along -z "
                        "(the band lies under that level)", "give the fluid blocks one top, or remove "
                        "multi_resolution:")]
    nu = d["numerics"]
    dx, h = nu["dx"], smoothing_length(nu["h_over_dx"], nu["dx"])
    support = 3.0 * h
    n_fine = round(mr["band_depth"] / dx)
    if n_fine * dx < support * (1 - 1e-9):
        return [Problem(key + ("band_depth",), f"{mr['band_depth']:g} m holds {n_fine} fine layers of dx = {dx:g} m "
                        f"({n_fine * dx:g} m), thinner than one kernel support 3h = {support:g} m: the surface "
                        "particles would reach the coarse band", f"give band_depth >= {support:g} m")]
    bottom = min(b["box"]["min"][2] for b in d["fluid"])
    if level - n_fine * dx < bottom + mr["ratio"] * dx * (1 - 1e-9):
        return [Problem(key + ("band_depth",), f"{mr['band_depth']:g} m leaves no coarse layer under the band "
                        f"(the water is {level - bottom:g} m deep)", "give a shallower band, or remove "
                        "multi_resolution: (one resolution)")]
    return []


def _packing_problems(d: dict) -> list[Problem]:
    if d["packing"] is None:
        return []
    if not d["bodies"]:  # packing balances the wall term of the bodies' elements
        return [Problem(("packing",), "needs bodies: (a lattice is already packed next to mirror walls)",
                        "remove packing: from this scene, or add the body it should pack around")]
    return []


def _tol(d: dict) -> float:
    lo, hi = d["domain"]["min"], d["domain"]["max"]
    return 1e-9 * max([abs(v) for v in lo + hi] + [1e-3])


def _domain_problems(d: dict) -> list[Problem]:
    lo, hi = d["domain"]["min"], d["domain"]["max"]
    out = []
    for i, ax in enumerate(AXES):
        if not hi[i] > lo[i]:
            out.append(Problem(
                ("domain", "max"),
                f"must be > domain.min on every axis, but along {ax} max = {show(hi[i])} m "
                f"and min = {show(lo[i])} m",
                f"make domain.max[{i}] larger than domain.min[{i}] (the domain box must have "
                "a positive size along x, y and z)"))
    return out


def _wall_problems(d: dict) -> list[Problem]:
    out, seen = [], {}
    for j, w in enumerate(d["walls"]):
        key = (w["axis"], w["side"])
        if key in seen:
            out.append(Problem(
                ("walls", j),
                f"duplicate wall {{axis: {key[0]}, side: {key[1]}}} (already given as "
                f"walls[{seen[key]}])", "remove one of the two entries"))
        else:
            seen[key] = j
    return out


def _fluid_problems(d: dict, scale: float) -> list[Problem]:
    dx, tol = d["numerics"]["dx"], _tol(d)
    dlo, dhi = d["domain"]["min"], d["domain"]["max"]
    walls = {(w["axis"], w["side"]): j for j, w in enumerate(d["walls"])}
    scaled = f" (after --scale {show(scale)})" if scale != 1.0 else ""
    out: list[Problem] = []
    for k, block in enumerate(d["fluid"]):
        lo, hi = block["box"]["min"], block["box"]["max"]
        base = ("fluid", k, "box")
        for i, ax in enumerate(AXES):
            ext = hi[i] - lo[i]
            if not ext > 0:
                out.append(Problem(
                    base + ("max",),
                    f"must be > min on every axis, but along {ax} max = {show(hi[i])} m and "
                    f"min = {show(lo[i])} m (the block has no volume)",
                    f"make fluid[{k}].box.max[{i}] larger than fluid[{k}].box.min[{i}]"))
            elif ext < dx * (1.0 - 1e-9):
                out.append(Problem(
                    base,
                    f"extent along {ax} is {ext:.6g} m, less than one particle spacing "
                    f"dx = {dx:.6g} m{scaled}, so no particle layer fits",
                    f"make the block at least dx thick along {ax}, or use a smaller dx"
                    + (" or a smaller --scale" if scale > 1.0 else "")))
        for i, ax in enumerate(AXES):
            for side, value, limit, beyond in (("min", lo[i], dlo[i], lo[i] < dlo[i] - tol),
                                               ("max", hi[i], dhi[i], hi[i] > dhi[i] + tol)):
                if not beyond:
                    continue
                rel = "below" if side == "min" else "above"
                if (ax, side) in walls:
                    what = (f"fluid outside the walls: {ax} = {show(value)} m is {rel} the wall "
                            f"walls[{walls[(ax, side)]}] {{axis: {ax}, side: {side}}} at "
                            f"{ax} = {show(limit)} m")
                else:
                    what = (f"fluid outside the domain: {ax} = {show(value)} m is {rel} "
                            f"domain.{side}[{i}] = {show(limit)} m")
                out.append(Problem(base + (side,), what,
                                   f"keep the block inside the domain box "
                                   f"(between domain.min and domain.max along {ax}), or enlarge "
                                   "the domain"))
    for k in range(len(d["fluid"])):
        for j in range(k):
            common = _overlap(d["fluid"][j]["box"], d["fluid"][k]["box"], tol)
            if common:
                out.append(Problem(
                    ("fluid", k, "box"),
                    f"overlaps fluid[{j}] (common region {show(common[0])} to "
                    f"{show(common[1])} m); particles there would be created twice",
                    "make the blocks touch at a face at most, e.g. split the region into "
                    "non-overlapping boxes"))
    return out


def _body_problems(d: dict) -> list[Problem]:
    out, names = [], {}
    h = smoothing_length(d["numerics"]["h_over_dx"], d["numerics"]["dx"])
    for j, b in enumerate(d["bodies"]):
        kinds = [k for k in ("box", "wigley", "file") if k in b]
        if len(kinds) != 1:
            out.append(Problem(
                ("bodies", j),
                f"body {b['name']!r} gives {len(kinds)} shapes ({', '.join(kinds) or 'none'})",
                "give exactly one of box: {min, max}, wigley: {length, beam, draft, position} or file: PATH"))
        if b["name"] in names:
            out.append(Problem(("bodies", j, "name"), f"duplicate body name {b['name']!r} (also bodies[{names[b['name']]}])",
                               "give every body its own name"))
        names.setdefault(b["name"], j)
        es = b["element_size"]
        limit = element_size_limit(next((k for k in ELEMENT_SIZE_LIMIT if k in b), "file"), h)
        if es is not None and es > limit * (1 + 1e-9):
            out.append(Problem(("bodies", j, "element_size"),
                               f"{show(es)} m is larger than {show(limit)} m ({'0.5 h for box squares' if 'box' in b else 'h for triangle edges'}; "
                               "docs/validation.md: the wall terms lose accuracy quickly above that)",
                               f"use at most {show(limit)} m, or null for the default"))
        if "box" in b:
            lo, hi = b["box"]["min"], b["box"]["max"]
            if not all(hi[i] > lo[i] for i in range(3)):
                out.append(Problem(("bodies", j, "box", "max"), "must be > box.min on every axis",
                                   "make every component of max larger than the matching min"))
    return out


#: The closest a fill particle may start [dx] to a face of a body thinner than the kernel support (without
#: packing), measured on plates 1-2.8 dx thick in still water (validation/stability/
#: thin_and_inside_metrics.json): particles started 0, 0.1 and 0.2 dx from the faces entered the plate,
#: none of those started 0.25 dx away (three plates) or at the default dx/2.
THIN_BODY_MIN_DISTANCE = 0.25


def _thin_body_problems(d: dict) -> list[Problem]:
    return thin_body_problems(d)


def thin_body_problems(d: dict, file_extents: dict | None = None) -> list[Problem]:
    """A fill that keeps particles closer than :data:`THIN_BODY_MIN_DISTANCE` to a face of a body thinner
    than the kernel support, without ``packing:``.

    The kernel of a particle on one side then reaches the fluid on the other side through the body, and
    particles near a face (on it, with ``numerics.body_fill_gap: 0`` and a face on a lattice plane) enter
    it (docs/validation.md, thin bodies).  Thickness: the body's extent along each axis, counting its
    mirror image where it touches a mirror wall (a half hull on the symmetry plane is its full beam
    thick), and only across an axis with fluid (or the image of fluid) within one support beyond both
    faces: a box's exact thickness, a Wigley hull's beam, depth and length (only a body thinner than the
    support everywhere is found; every hull is thin at its bow).  The closest particle: for a box, the
    nearest lattice plane (a block's planes lie at its min + (i + 1/2) dx) that the fill keeps in front
    of the face (at least the gap from it); for a curved hull, the gap itself.  With ``packing:`` it is
    accepted: packing moves the particles before t = 0, and no particle crossed or entered the packed
    gap-0 plates during the run (the packed Wigley hull at --scale 4, 2.4 dx wide, has none inside).
    """
    nu = d["numerics"]
    gap = nu["body_fill_gap"]
    if gap >= THIN_BODY_MIN_DISTANCE or d["packing"] is not None or not d["bodies"]:
        return []
    dx = nu["dx"]
    support = support_radius(nu["kernel"], smoothing_length(nu["h_over_dx"], dx))
    tol = _tol(d)
    walls = [(AXES.index(w["axis"]), w["side"], d["domain"][w["side"]][AXES.index(w["axis"])]) for w in d["walls"]]
    blocks = [(b["box"]["min"], b["box"]["max"]) for b in d["fluid"]]
    fluid = blocks + [_mirrored(lo, hi, a, pos) for lo, hi in blocks for a, _, pos in walls]
    out = []
    for j, b in enumerate(d["bodies"]):
        extent = _body_extent(b) if "file" not in b else (file_extents or {}).get(j)
        if extent is None:
            continue
        for a, ax in enumerate(AXES):
            lo, hi = extent[0][a], extent[1][a]
            touching = set()
            for wa, side, pos in walls:  # the body's image in a mirror wall it touches is part of it
                if wa == a and (lo <= pos + tol if side == "min" else hi >= pos - tol):
                    touching.add(side)
                    lo, hi = min(lo, 2 * pos - hi), max(hi, 2 * pos - lo)
            if hi - lo >= support * (1 - 1e-9):
                continue
            if not (_wet(fluid, extent, a, lo - support, lo, tol) and _wet(fluid, extent, a, hi, hi + support, tol)):
                continue
            if "box" in b:  # the real faces with fluid in front of them (not one on a mirror wall)
                near = [(_closest_kept(blocks, extent, a, extent[k][a], side, gap, dx, support, tol), extent[k][a])
                        for k, side in ((0, "min"), (1, "max")) if side not in touching]
                near = [(dist, face) for dist, face in near if dist is not None]
                if not near:
                    continue
                dist, face = min(near)
                where = (f"on its face {ax} = {show(face)} m" if dist < 1e-6 else
                         f"{dist:.2g} dx from its face {ax} = {show(face)} m")
            else:
                dist, where = gap, f"as close as {gap:g} dx to its curved surface"
            if dist >= THIN_BODY_MIN_DISTANCE * (1 - 1e-6):
                continue
            out.append(Problem(
                ("numerics", "body_fill_gap"),
                f"is {gap:g} dx, and body {b['name']!r} (bodies[{j}]) is {hi - lo:.4g} m thick across {ax} with "
                f"fluid on both sides, thinner than the kernel support {support:.4g} m: the fill keeps "
                f"particles {where}, and the kernel reaches through the body, so particles that start closer "
                f"than {THIN_BODY_MIN_DISTANCE:g} dx to it enter it (docs/validation.md, thin bodies)",
                f"use body_fill_gap >= {THIN_BODY_MIN_DISTANCE:g} (the default 0.5 keeps the fill dx/2 from "
                f"every body), or make the body at least {support:.4g} m thick across {ax}; with packing: "
                "(which moves the particles before t = 0, as in the ship cases) the gap is accepted"))
            break
    return out


def _closest_kept(blocks, extent, a: int, face: float, side: str, gap: float, dx: float, support: float, tol: float):
    """Distance [dx] from a box face (its ``side``, min or max, along axis ``a``) to the nearest lattice
    plane of a fluid block in front of it that the fill keeps (at least ``gap`` dx from the face, a face
    plane itself when the gap is 0; :func:`shipwave.bodies.remove_inside`'s relative 1e-6); None when
    no block lies within one support in front of the face."""
    best = None
    for lo, hi in blocks:
        if not all(min(hi[i], extent[1][i]) - max(lo[i], extent[0][i]) > tol for i in range(3) if i != a):
            continue
        n = int(math.floor((hi[a] - lo[a]) / dx + 1e-9))  # the block's planes lo + (i + 1/2) dx, i < n
        if n < 1:
            continue
        t = (face - lo[a]) / dx - 0.5  # the face in plane numbers
        g = gap * (1 - 1e-6)
        if side == "min":  # planes below the face: i <= t - g
            i = min(math.floor(t - g + 1e-9), n - 1)
            dist = t - i if i >= 0 else None
        else:  # planes above the face: i >= t + g
            i = max(math.ceil(t + g - 1e-9), 0)
            dist = i - t if i <= n - 1 else None
        if dist is not None and dist * dx <= support and (best is None or dist < best):
            best = dist
    return best


def _body_extent(b: dict):
    """(min, max) corners [m] of a box or Wigley body's bounding box; None for a hull file (not read
    here) or a body the other checks refuse."""
    kinds = [k for k in ("box", "wigley", "file") if k in b]
    if kinds == ["box"]:
        lo, hi = b["box"]["min"], b["box"]["max"]
        return (lo, hi) if all(h > l for l, h in zip(lo, hi)) else None
    if kinds == ["wigley"]:
        w = b["wigley"]
        x, y, z = w["position"]
        top = w["freeboard"] if w["freeboard"] is not None else wigley_freeboard(w["draft"])
        return ([x - w["length"] / 2, y - w["beam"] / 2, z - w["draft"]],
                [x + w["length"] / 2, y + w["beam"] / 2, z + top])
    return None


def _mirrored(lo, hi, a: int, pos: float):
    """The box (lo, hi) mirrored in the plane x[a] = pos."""
    mlo, mhi = list(lo), list(hi)
    mlo[a], mhi[a] = 2 * pos - hi[a], 2 * pos - lo[a]
    return mlo, mhi


def _wet(fluid, extent, a: int, s0: float, s1: float, tol: float) -> bool:
    """Whether a fluid box overlaps the slab s0 < x[a] < s1 over the body's footprint on the other axes."""
    def across(lo, hi, i, u0, u1):
        return min(hi[i], u1) - max(lo[i], u0) > tol

    return any(across(lo, hi, a, s0, s1) and all(across(lo, hi, i, extent[0][i], extent[1][i])
                                                 for i in range(3) if i != a) for lo, hi in fluid)


def _overlap(a: dict, b: dict, tol: float):
    lo = [max(x, y) for x, y in zip(a["min"], b["min"])]
    hi = [min(x, y) for x, y in zip(a["max"], b["max"])]
    if all(h - l > tol for l, h in zip(lo, hi)):
        return [round(v, 12) for v in lo], [round(v, 12) for v in hi]
    return None


def _c0_problems(d: dict) -> list[Problem]:
    c0 = derive_c0(d) if d["physics"]["c0"] is None else 1.0
    if not (math.isfinite(c0) and c0 > 0):
        return [Problem(
            ("physics", "c0"),
            f"cannot be derived: c0 = c0_factor * max(u_max, sqrt(|g| * H_max)) = {show(c0)} "
            f"(u_max = {show(d['physics']['u_max'])} m/s, gravity = "
            f"{show(d['physics']['gravity'])} m/s^2)",
            "give physics.c0 in m/s explicitly, or set physics.u_max to the expected peak "
            "flow speed")]
    return []


def scene_warnings(d: dict, fname: str) -> None:
    """Warn (SceneWarning) about valid but suspicious settings."""
    c0 = d["physics"]["c0"]
    ref = reference_speed(d)
    if c0 is not None and c0 < 10.0 * ref:
        warnings.warn(
            f"Scene file {fname}, key 'physics.c0': c0 = {c0:.6g} m/s is below 10 x the "
            f"reference speed {ref:.4g} m/s, so density errors may exceed 1%. Consider "
            "c0: null (derived) or a larger c0.", SceneWarning, stacklevel=3)
    run = d["run"]
    w = d["extract"]["mean_window"]
    if w is not None and w[1] > run["t_end"] * (1 + 1e-12):  # a short trial run of a long case: extract refuses it
        warnings.warn(
            f"Scene file {fname}, key 'extract.mean_window': [{w[0]:.6g}, {w[1]:.6g}] s ends after t_end = "
            f"{run['t_end']:.6g} s, so shipwave extract of this run needs --average T0 T1 inside the run.",
            SceneWarning, stacklevel=3)
    if run["snapshot_interval"] is not None and run["snapshot_interval"] > run["t_end"]:
        warnings.warn(
            f"Scene file {fname}, key 'run.snapshot_interval': {run['snapshot_interval']:.6g} s "
            f"is longer than t_end = {run['t_end']:.6g} s, so only the initial state is "
            "saved. Use a smaller interval.", SceneWarning, stacklevel=3)
