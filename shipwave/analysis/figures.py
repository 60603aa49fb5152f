"""Figures of the ship-wave comparisons (matplotlib, Agg backend, PNG written atomically).

* :func:`pattern_halves`  -- contour map like the seed's Fig. 13: the simulation on y > 0, the
  reference mirrored onto y < 0, the same colour levels, the hull waterline, the steady-region limit
  and the fitted Kelvin lines;
* :func:`profile_figure`  -- hull wave profile 2 g zeta/U^2 against x/L with the experiments;
* :func:`resistance_figure` -- Cw(Fn) of the experiments with the run's and Michell's values, and the
  run's Cw time series with its averaging window.
"""
from __future__ import annotations

import numpy as np

from shipwave.compare.plots import _plt, _save  # Agg backend, atomic PNG: one home for both


def symmetric_levels(fields, n=21, percentile=99.5):
    """n contour levels symmetric about 0, spanning the ``percentile`` of |eta| over all fields (a few
    spikes at the hull do not flatten the rest of the map)."""
    vals = np.concatenate([np.abs(np.asarray(f, float)[np.isfinite(f)]).ravel() for f in fields])
    vmax = float(np.percentile(vals, percentile)) if vals.size else 0.0
    if not vmax > 0:
        vmax = float(vals.max()) if vals.size and vals.max() > 0 else 1.0
    return np.linspace(-vmax, vmax, n)


def pattern_halves(sim, ref, path, title, waterline=None, x_limit=None, kelvin=None, labels=("shipwave", "reference")):
    """Contour map: ``sim`` = (x, y, eta) on y > 0 and ``ref`` = (x, y, eta) mirrored onto y < 0.

    waterline : (x, half_breadth) of the hull, drawn on both halves;  x_limit : steady-region limit [m];
    kelvin : {"sim": fit, "ref": fit} of :func:`.wave_pattern.kelvin_angle` (points and fitted lines).
    """
    plt = _plt()
    xs, ys, es = (np.asarray(a, float) for a in sim)
    xr_, yr, er = (np.asarray(a, float) for a in ref)
    up, lo = ys >= 0, yr > 0  # the simulation's half; the reference's y > 0 half, drawn at -y
    levels = symmetric_levels([es[up], er[lo]])
    fig, ax = plt.subplots(figsize=(9, 5.2))
    cs = ax.contourf(xs, ys[up], np.ma.masked_invalid(es[up]), levels=levels, cmap="RdBu_r", extend="both")
    ax.contourf(xr_, -yr[lo][::-1], np.ma.masked_invalid(er[lo][::-1]), levels=levels, cmap="RdBu_r", extend="both")
    ax.axhline(0.0, color="k", lw=0.6)
    if waterline is not None:
        wx, wy = (np.asarray(a, float) for a in waterline)
        ax.fill_between(wx, -wy, wy, color="0.35", lw=0, zorder=3)
        ax.plot(wx, wy, "k-", wx, -wy, "k-", lw=0.8, zorder=4)
    if x_limit is not None:
        ax.axvline(x_limit, color="0.2", ls=":", lw=1.0)
        ax.text(x_limit, ax.get_ylim()[1], " steady limit", fontsize=7, va="top")
    for key, sign, colour in (("sim", 1.0, "k"), ("ref", -1.0, "C2")):
        fit = (kelvin or {}).get(key)
        if not fit:
            continue
        py, px = np.asarray(fit["points_y_m"]), np.asarray(fit["points_x_m"])
        ax.plot(px, sign * py, ".", color=colour, ms=2.5)
        yy = np.array([0.0, py.max()])
        ax.plot(fit["apex_x_m"] + fit["slope_dx_dy"] * yy, sign * yy, "-", color=colour, lw=1.0,
                label=f"{labels[0] if key == 'sim' else labels[1]}: {fit['angle_deg']:.2f} +- "
                      f"{fit['angle_uncertainty_deg']:.2f} deg")
    if kelvin:
        ax.legend(fontsize=7, loc="lower right")
    ax.text(0.01, 0.98, labels[0], transform=ax.transAxes, va="top", fontsize=8)
    ax.text(0.01, 0.02, f"{labels[1]} (mirrored)", transform=ax.transAxes, va="bottom", fontsize=8)
    ax.set_xlabel("x [m] (bow at 0)")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="box")
    fig.colorbar(cs, ax=ax, label="eta [m]", shrink=0.8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path, plt)


def profile_figure(sim, experiments, path, title, text=""):
    """``sim`` = (xi, Z); ``experiments`` = {label: (xi, Z)}; xi = x/L from the FP, Z = 2 g zeta/U^2."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(7, 3.6))
    ax.plot(sim[0], sim[1], "C3-", lw=1.3, label="shipwave")
    for (label, (xe, ze)), m in zip(experiments.items(), ("o", "x", "s", "^")):
        ax.plot(xe, ze, m, ms=4, mfc="none", color="k" if m == "o" else "C0", label=label)
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set_xlabel("x/L from the FP (bow 0, stern 1)")
    ax.set_ylabel("2 g zeta / U^2")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    if text:
        ax.text(0.99, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=7)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path, plt)


def resistance_figure(series, fn, sim, michell, path, title, time=None, sim_series=None, window=None):
    """Left: experimental Cw(Fn) curves ({name: (Fn, Cw)}), the run's Cw {label: value} at ``fn`` and
    Michell's; right (when given): the run's Cw time series {label: values} and the averaging window."""
    plt = _plt()
    two = time is not None and sim_series
    fig, axes = plt.subplots(1, 2 if two else 1, figsize=(10 if two else 6, 3.8), squeeze=False)
    ax = axes[0, 0]
    for (name, (f, c)), m in zip(series.items(), ("o-", "s-", "^-", "v-")):
        ax.plot(f, 1e3 * c, m, ms=3, lw=0.8, mfc="none", label=name)
    for (label, v), m in zip(sim.items(), ("*", "P")):
        if v is not None:
            ax.plot([fn], [1e3 * v], m, ms=11, color="C3", label=f"shipwave {label}")
    if michell is not None:
        ax.plot([fn], [1e3 * michell], "D", ms=7, color="k", mfc="none", label="Michell")
    ax.set_xlabel("Fn")
    ax.set_ylabel("10^3 Cw")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    if two:
        ax2 = axes[0, 1]
        for label, v in sim_series.items():
            if v is not None:
                ax2.plot(time, 1e3 * np.asarray(v, float), lw=1.0, label=label)
        if window:
            ax2.axvspan(window[0], window[-1], color="0.85", zorder=0, label="mean window")
        ax2.set_xlabel("t [s]")
        ax2.set_ylabel("10^3 Cw")
        ax2.grid(alpha=0.3)
        ax2.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    _save(fig, path, plt)
