"""Figures of the comparisons: series/cut overlays and reference / simulation / difference contour panels."""
import numpy as np


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path, plt):
    """Save as PNG atomically (temporary file + rename, like every other output)."""
    from solver.io import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def overlay(panels, path, xlabel, title):
    """One panel per pair: ``panels`` = [(label, (xs, ys), (xr, yr), ylabel, text)]; saved to ``path``."""
    plt = _plt()
    n = len(panels)
    fig, axes = plt.subplots(n, 1, figsize=(7, 2.2 * n + 0.6), squeeze=False, sharex=True)
    for ax, (label, sim, ref, ylabel, text) in zip(axes[:, 0], panels):
        ax.plot(ref[0], ref[1], "k-", lw=0.8, label="reference")
        ax.plot(sim[0], sim[1], "C3-", lw=1.2, label="shipwave")
        ax.set_ylabel(ylabel)
        ax.set_title(label, fontsize=9, loc="left")
        ax.text(0.99, 0.95, text, transform=ax.transAxes, ha="right", va="top", fontsize=7)
        ax.grid(alpha=0.3)
        lo, hi = max(np.nanmin(sim[0]), np.nanmin(ref[0])), min(np.nanmax(sim[0]), np.nanmax(ref[0]))
        if hi > lo:
            ax.set_xlim(lo, hi)
    axes[0, 0].legend(fontsize=7, loc="upper left")
    axes[-1, 0].set_xlabel(xlabel)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path, plt)


def contour_panels(x, y, ref, sim, path, title, scattered=False):
    """Reference / simulation / difference maps (as the seed's Figure 13) on the reference points."""
    plt = _plt()
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    finite = np.isfinite(ref) & np.isfinite(sim)
    vmax = float(np.nanmax(np.abs(np.concatenate([ref[finite], sim[finite]])))) if finite.any() else 1.0
    lev = np.linspace(-vmax, vmax, 21) if vmax > 0 else 21
    diff = sim - ref
    dmax = float(np.nanmax(np.abs(diff[finite]))) if finite.any() else 1.0
    dlev = np.linspace(-dmax, dmax, 21) if dmax > 0 else 21
    for ax, field, name, levels in zip(axes, (ref, sim, diff), ("reference", "shipwave", "shipwave - reference"),
                                       (lev, lev, dlev)):
        if scattered:
            cs = ax.tricontourf(x[finite], y[finite], field[finite], levels=levels, cmap="RdBu_r")
        else:
            cs = ax.contourf(x, y, np.ma.masked_invalid(field), levels=levels, cmap="RdBu_r")
        fig.colorbar(cs, ax=ax, label="eta [m]")
        ax.set_title(name, fontsize=9, loc="left")
        ax.set_ylabel("y [m]")
        ax.set_aspect("equal", adjustable="box")
    axes[-1].set_xlabel("x [m]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path, plt)
