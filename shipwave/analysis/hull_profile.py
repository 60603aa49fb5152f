r"""The wave profile along the hull against the Wigley experiments (U. Tokyo, SRI).

Data (``shipwave/data/wigley/tokyoFr*.csv``, README.txt there): the fixed Wigley model's wave
profile at Fn 0.25, 0.267, 0.289, 0.316, 0.354, 0.408 as digitised by mathLab/WaveBEM from
Hendrix & Noblesse (DTRC workshop paper, pp. 61-64), original data McCarthy (1985) DTNSRDC-85/011.
Columns x/L with the **bow at -0.5**, Curve1 = U. Tokyo, Curve2 = SRI (absent at 0.354, 0.408);
ordinate :math:`2g\zeta/U^2`.  The digitiser's near-duplicate points (pairs 0.0001-0.0006 L apart,
stations 0.025 L apart) are sorted and averaged within ``MERGE_TOL`` = 0.005 L.

Conversion of a simulated profile :math:`\eta(x)` [m] in the ship frame (bow at ``x_bow``, x
downstream): :math:`\xi = (x - x_{bow})/L` (x/L from the FP, 0 at the bow, 1 at the stern) and
:math:`Z = 2 g \eta / U^2` with :math:`U = Fn\sqrt{gL}`.

Metrics (:func:`profile_metrics`), on the experimental stations inside the simulated range (the
simulation, finer, interpolated linearly onto them):

* RMS of :math:`Z_{sim} - Z_{exp}`, and normalised by the experiment's **bow peak**
  :math:`\max Z_{exp}` over the forward quarter :math:`0 \le \xi \le 1/4`;
* Pearson correlation of :math:`Z_{sim}` and :math:`Z_{exp}` at the stations;
* phase lag: the x/L shift maximising the normalised cross-correlation
  (:func:`shipwave.compare.metrics.phase_lag`), both profiles interpolated onto a uniform grid
  ``LAG_REFINE`` times finer than the experimental station spacing; lag > 0 means the simulated
  profile lies aft (downstream) of the experiment, :math:`Z_{sim}(\xi) \approx Z_{exp}(\xi - lag)`.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..compare.metrics import phase_lag
from ._common import WIGLEY_DATA, AnalysisError, open_netcdf, read_digitised, speed

#: Froude number -> packaged profile file
PROFILE_FILES = {0.25: "tokyoFr025.csv", 0.267: "tokyoFr0267.csv", 0.289: "tokyoFr0289.csv",
                 0.316: "tokyoFr0316.csv", 0.354: "tokyoFr0354.csv", 0.408: "tokyoFr0408.csv"}
#: series label of each digitised column
SERIES = {"Curve1": "U. Tokyo", "Curve2": "SRI"}
#: near-duplicate digitised points closer than this in x/L are averaged
MERGE_TOL = 0.005
#: the lag search grid is this many times finer than the experiment's station spacing
LAG_REFINE = 10
#: an --fn this close to a packaged Froude number selects its file
FN_TOL = 0.002


def profile_file(fn):
    """Path of the packaged U. Tokyo/SRI profile at Froude number ``fn`` (within ``FN_TOL``)."""
    best = min(PROFILE_FILES, key=lambda f: abs(f - fn))
    if abs(best - fn) > FN_TOL:
        raise AnalysisError(f"--fn {fn:g}: no Wigley wave-profile experiment at this Froude number (the data are at "
                            f"Fn {', '.join(f'{f:g}' for f in PROFILE_FILES)}). Fix: give one of these, or your own "
                            "table with --reference.")
    return WIGLEY_DATA / PROFILE_FILES[best]


def read_profile(fn=None, path=None):
    """The experimental profiles: ``{series: (xi, Z)}`` with xi = x/L from the FP (bow 0, stern 1) and
    Z = 2 g zeta/U^2, sorted, near-duplicates averaged.  ``path`` overrides the packaged file of ``fn``
    (same layout: ``%x,Curve1[,Curve2]``, x/L with the bow at -0.5)."""
    path = Path(path) if path is not None else profile_file(fn)
    labels, data = read_digitised(path, merge_tol=MERGE_TOL)
    if not (-0.6 <= data[0, 0] and data[-1, 0] <= 0.6):
        raise AnalysisError(f"{path}: x runs from {data[0, 0]:g} to {data[-1, 0]:g}, expected x/L with the bow at -0.5 "
                            "and the stern at +0.5. Fix: convert the table to that frame.")
    out = {}
    for j, lab in enumerate(labels[1:], start=1):
        ok = np.isfinite(data[:, j])
        out[SERIES.get(lab, lab)] = (data[ok, 0] + 0.5, data[ok, j])
    return out


def to_profile_units(x, eta, fn, length, gravity, x_bow=0.0):
    """(xi, Z): x [m] in the ship frame -> x/L from the FP; eta [m] -> 2 g eta / U^2."""
    u = speed(fn, length, gravity)
    return (np.asarray(x, float) - x_bow) / length, 2.0 * gravity * np.asarray(eta, float) / u**2


def from_profile_units(xi, z, fn, length, gravity, x_bow=0.0):
    """Inverse of :func:`to_profile_units`: (x [m], eta [m])."""
    u = speed(fn, length, gravity)
    return x_bow + np.asarray(xi, float) * length, np.asarray(z, float) * u**2 / (2.0 * gravity)


def bow_peak(xi, z, quarter=0.25):
    """Max of the profile over the forward quarter 0 <= xi <= ``quarter`` (None if no point there)."""
    sel = (xi >= 0.0) & (xi <= quarter)
    return float(np.max(z[sel])) if sel.any() else None


def profile_metrics(xi_sim, z_sim, xi_exp, z_exp):
    """Metrics of a simulated profile against an experimental one (module docstring); both in (x/L from
    the FP, 2 g zeta/U^2).  NaN samples of the simulation are dropped."""
    xs, zs = np.asarray(xi_sim, float), np.asarray(z_sim, float)
    ok = np.isfinite(xs) & np.isfinite(zs)
    xs, zs = xs[ok], zs[ok]
    order = np.argsort(xs)
    xs, zs = xs[order], zs[order]
    xe, ze = np.asarray(xi_exp, float), np.asarray(z_exp, float)
    if xs.size < 2:
        raise AnalysisError("the simulated profile has fewer than two finite stations. Fix: check the hull "
                            "profile of the extraction (eta_mean_<body>).")
    inside = (xe >= xs[0]) & (xe <= xs[-1])
    if inside.sum() < 3:
        raise AnalysisError(f"the simulated profile covers x/L {xs[0]:.3g}..{xs[-1]:.3g} from the FP, which holds "
                            f"{int(inside.sum())} experimental stations. Fix: check --length and the bow position "
                            "(the ship frame has the bow at x = 0).")
    xe_in, ze_in = xe[inside], ze[inside]
    zs_at = np.interp(xe_in, xs, zs)
    d = zs_at - ze_in
    rms = float(np.sqrt(np.mean(d**2)))
    peak = bow_peak(xe, ze)
    with np.errstate(invalid="ignore"):
        r = float(np.corrcoef(zs_at, ze_in)[0, 1]) if zs_at.std() > 0 and ze_in.std() > 0 else None
    step = float(np.median(np.diff(xe))) / LAG_REFINE
    lo, hi = max(xs[0], xe[0]), min(xs[-1], xe[-1])
    grid = lo + step * np.arange(int(math.floor((hi - lo) / step + 1e-9)) + 1)
    lag = phase_lag(np.interp(grid, xs, zs), np.interp(grid, xe, ze), step) if r is not None and grid.size >= 8 \
        else None
    k = int(np.argmax(np.abs(d)))
    return {"n_stations": int(inside.sum()), "range_xi": [float(xe_in[0]), float(xe_in[-1])], "rms": rms,
            "bow_peak_exp": peak, "nrms_bow_peak": rms / peak if peak else None, "max_error": float(abs(d[k])),
            "max_error_at_xi": float(xe_in[k]), "bias": float(d.mean()), "correlation": r, "phase_lag_xi": lag,
            "bow_peak_sim": bow_peak(xs, zs)}


def read_sim_profile(path, body=None):
    """``(body, x [m], eta_mean [m], attrs)`` of ``eta_hull.nc`` (variable eta_mean_<body>(mean_time, x_<body>),
    one mean_time record; a plain eta_mean_<body>(x_<body>) is read alike)."""
    ds = open_netcdf(path, "--sim", "give the eta_hull.nc written by shipwave extract.")
    with ds:
        bodies = sorted(v[len("eta_mean_"):] for v in ds.data_vars if v.startswith("eta_mean_"))
        if not bodies:
            raise AnalysisError(f"--sim {path}: no variable eta_mean_<body>(x_<body>). Fix: give the eta_hull.nc "
                                "written by shipwave extract for a scene with a body.")
        if body is None:
            if len(bodies) > 1:
                raise AnalysisError(f"--sim {path} holds the profiles of {', '.join(bodies)}. Fix: choose one with "
                                    "--body.")
            body = bodies[0]
        if body not in bodies:
            raise AnalysisError(f"--body {body}: not in {path} (bodies: {', '.join(bodies)}). Fix: give one of them.")
        v = ds[f"eta_mean_{body}"]
        return body, ds[v.dims[-1]].values.astype(float), v.values.astype(float).reshape(-1), dict(ds.attrs)
