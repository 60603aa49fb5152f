r"""Mirror images of the fluid across planar walls, for the colour function near walls.

Next to a free-slip wall the solver completes the kernel support with mirror
ghosts (``solver.boundaries.mirror_walls``).  The colour function needs the
same completion, or C drops below 1 within 3h of every wall and the C = 0.5
level bends down there.  Here the images are the full reflection group of
the walls per axis: with one wall at ``a`` the images are ``2a - x``; with
walls at ``a`` and ``b`` (a channel or a quasi-2D slab) they are
``x + 2nL`` and ``2a - x + 2nL`` (``L = b - a``, n integer), as many as
reach within ``reach`` of the domain.  The solver's single and double
mirrors are the n = 0 terms; a thin slab (4 particle layers in the
quasi-2D dam break) needs the further terms for C to reach 1 in its
middle, which is why this is not ``MirrorWalls.select``.  Images carry the
volume of their parent.
"""
import itertools

import numpy as np


def _axis_transforms(lo, hi, reach):
    """(sign, shift) pairs x' = sign * x + shift of the reflection group of walls ``lo``/``hi`` (None = no wall)."""
    out = [(1.0, 0.0)]
    if lo is not None and hi is not None:
        length = hi - lo
        n_max = int(np.ceil(reach / (2.0 * length))) + 1
        for n in range(-n_max, n_max + 1):
            if n != 0:
                out.append((1.0, 2.0 * n * length))
            out.append((-1.0, 2.0 * lo + 2.0 * n * length))
    elif lo is not None:
        out.append((-1.0, 2.0 * lo))
    elif hi is not None:
        out.append((-1.0, 2.0 * hi))
    return out


def wall_images(x, volume, walls, reach):
    """Particles plus their wall images within ``reach`` of the domain.

    Parameters
    ----------
    x : (N, 3) array
        Fluid particle positions [m].
    volume : (N,) array
        Particle volumes [m^3].
    walls : dict
        ``{axis (0, 1, 2): (lo or None, hi or None)}`` wall plane positions [m].
    reach : float
        Kernel support radius [m]; images farther than this from the walls are dropped.

    Returns
    -------
    x_all : (N + M, 3) array, volume_all : (N + M,) array (the fluid first, then the images)
    """
    x = np.asarray(x, dtype=np.float64)
    volume = np.asarray(volume, dtype=np.float64)
    per_axis = []
    for a in range(3):
        lo, hi = walls.get(a, (None, None))
        cands = []
        for sign, shift in _axis_transforms(lo, hi, reach):
            xa = sign * x[:, a] + shift
            keep = np.ones(x.shape[0], dtype=bool)
            if lo is not None:
                keep &= xa > lo - reach
            if hi is not None:
                keep &= xa < hi + reach
            cands.append((xa, keep, sign == 1.0 and shift == 0.0))
        per_axis.append(cands)
    xs, vs = [x], [volume]
    for combo in itertools.product(*per_axis):
        if all(c[2] for c in combo):
            continue  # the identity: the fluid itself
        keep = combo[0][1] & combo[1][1] & combo[2][1]
        if not keep.any():
            continue
        xs.append(np.column_stack([c[0][keep] for c in combo]))
        vs.append(volume[keep])
    return np.concatenate(xs), np.concatenate(vs)


def walls_from_scene(scene_config):
    """Wall planes ``{axis: (lo, hi)}`` of a scene configuration (run.json ``scene_config``)."""
    lo, hi = scene_config["domain"]["min"], scene_config["domain"]["max"]
    out = {}
    for w in scene_config.get("walls", []) or []:
        a = "xyz".index(w["axis"])
        pair = list(out.get(a, (None, None)))
        if w["side"] == "min":
            pair[0] = float(w.get("position", lo[a]))
        else:
            pair[1] = float(w.get("position", hi[a]))
        out[a] = tuple(pair)
    return out
