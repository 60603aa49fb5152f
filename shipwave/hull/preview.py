"""Small PNG preview of a body as the solver sees it: elements coloured by area, normals.

Two views (from the side the normals face, and from below), facets coloured by element
area [m^2] on a shared colour bar, and a subsample of the unit normals drawn as arrows of
length ~1.5 mean element sizes from the centroids (so an inward normal is visible at a
glance). Written atomically with matplotlib's Agg backend.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .elements import HullElements
from .errors import HullError

__all__ = ["write_preview"]

#: faces drawn at most (larger meshes are subsampled: the preview is a sanity check)
MAX_FACES = 60_000
MAX_ARROWS = 400


def write_preview(path: str | os.PathLike, el: HullElements, title: str | None = None) -> Path:
    """Write the preview PNG of ``el`` to ``path``."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    except ImportError:
        raise HullError("option --preview", "matplotlib is not installed",
                        "install the plot extra: pip install -e '.[plot]' (or leave out --preview)") from None
    from solver.io.atomic import atomic_path

    path = Path(path)
    if not path.parent.is_dir():
        raise HullError(f"option --preview {path}", f"the folder {path.parent} does not exist",
                        "create it first or give an existing folder")
    rng = np.random.default_rng(0)
    idx = np.arange(el.n) if el.n <= MAX_FACES else np.sort(rng.choice(el.n, MAX_FACES, replace=False))
    tri = el.vertices[el.faces[idx]]
    area = el.area[idx]
    norm = matplotlib.colors.Normalize(vmin=float(el.area.min()), vmax=float(el.area.max()))
    colours = plt.cm.viridis(norm(area))
    lo, hi = el.vertices.min(axis=0), el.vertices.max(axis=0)
    pad = 0.05 * float((hi - lo).max())
    lo, hi = lo - pad, hi + pad
    # look at an open sheet from its wet side (the side its area-weighted normal faces)
    mean_n = (el.normal * el.area[:, None]).sum(axis=0) / el.area.sum()
    azim = float(np.degrees(np.arctan2(mean_n[1], mean_n[0]))) if np.hypot(*mean_n[:2]) > 0.2 else -60.0
    arrow = 1.5 * float(np.sqrt(el.area.mean() * 2.0))
    ai = np.arange(el.n) if el.n <= MAX_ARROWS else rng.choice(el.n, MAX_ARROWS, replace=False)
    fig = plt.figure(figsize=(10, 4.6), dpi=100)
    views = [(20, azim, "view from the side"), (-35, azim, "view from below")]
    for k, (elev, azim, name) in enumerate(views):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        ax.add_collection3d(Poly3DCollection(tri, facecolors=colours, edgecolors=(0, 0, 0, 0.15), linewidths=0.2))
        c, n = el.centroid[ai], el.normal[ai]
        ax.quiver(c[:, 0], c[:, 1], c[:, 2], n[:, 0], n[:, 1], n[:, 2], length=arrow, color="crimson",
                  linewidth=0.6, arrow_length_ratio=0.3)
        for set_lim, j in ((ax.set_xlim, 0), (ax.set_ylim, 1), (ax.set_zlim, 2)):
            set_lim(lo[j], hi[j])
        ax.set_box_aspect(tuple(hi - lo))  # true proportions (a ship is long and flat)
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.set_title(name, fontsize=9)
    sm = plt.cm.ScalarMappable(norm=norm, cmap="viridis")
    fig.colorbar(sm, ax=fig.axes, shrink=0.7, pad=0.1, label="element area [m$^2$]")
    a = el.attrs
    fig.suptitle(title or f"{a.get('kind', 'body')}: {el.n} elements, longest edge <= "
                          f"{a.get('element_size_max', float('nan')):.3g} m; red: normals into the fluid", fontsize=10)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return path
