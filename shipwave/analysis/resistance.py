r"""Wave resistance coefficient of a run against the Wigley experiments and Michell's integral.

:math:`C_w = R_w / (\tfrac12 \rho U^2 S)`, S the wetted surface (both sides below z = 0).

Experiments (``shipwave/data/wigley/wigleyDragExp1..4.csv``, README.txt there): resistance-test
based Cw of the fixed Wigley, digitised by mathLab/WaveBEM from the upper panel of Hendrix &
Noblesse p. 61 (S.R.I. = Exp1 and three University of Tokyo series UT1..UT3 = Exp2..4); the
columns are Fn and Cw itself (not 10^3 Cw).  Each series is interpolated **linearly** in Fn
(no extrapolation: None outside its range); this reproduces the interpolated table of
tests/unit/analysis/test_analysis_profile_resistance.py (Fn 0.316: SRI 1.36, UT1 1.44, UT2 1.45,
UT3 1.47 x 10^-3).  The "experimental mean" is the mean over the series that cover Fn, the spread
their max - min and their standard deviation (ddof 0).

Simulation (``wave_resistance.nc`` of the run): ``cw_pressure_mean`` (hull pressure integral)
and ``cw_reaction_mean`` (reaction force on the hull), the means over the window
``mean_window_s``; when a mean is missing it is taken over the series in that window.

Relative difference: :math:`C_{w,sim}/C_{w,ref} - 1`.
"""
from __future__ import annotations

import math

import numpy as np

from ._common import WIGLEY_DATA, AnalysisError, open_netcdf, read_digitised

#: series name -> packaged file
RESISTANCE_FILES = {"SRI": "wigleyDragExp1.csv", "UT1": "wigleyDragExp2.csv", "UT2": "wigleyDragExp3.csv",
                    "UT3": "wigleyDragExp4.csv"}


def read_resistance_series():
    """``{series: (Fn, Cw)}`` of the four experimental series, sorted by Fn."""
    out = {}
    for name, f in RESISTANCE_FILES.items():
        _, data = read_digitised(WIGLEY_DATA / f)
        out[name] = (data[:, 0], data[:, 1])
    return out


def experimental_cw(fn, series=None):
    """Each series' Cw at ``fn`` (linear in Fn; None outside its range), their mean, spread and std.

    Returns ``{"series": {name: Cw or None}, "mean", "spread", "std", "n"}`` (None when no series covers fn).
    """
    series = series or read_resistance_series()
    vals = {}
    for name, (f, c) in series.items():
        vals[name] = float(np.interp(fn, f, c)) if f[0] <= fn <= f[-1] else None
    have = np.array([v for v in vals.values() if v is not None])
    if not have.size:
        return {"series": vals, "mean": None, "spread": None, "std": None, "n": 0}
    return {"series": vals, "mean": float(have.mean()), "spread": float(have.max() - have.min()),
            "std": float(have.std()), "n": int(have.size)}


def relative_difference(value, reference):
    """value/reference - 1 (None if either is missing or the reference is 0)."""
    if value is None or reference is None or reference == 0 or not math.isfinite(value):
        return None
    return float(value / reference - 1.0)


def read_sim_resistance(path):
    """The run's Cw: ``{"cw_pressure", "cw_reaction" (window means or None), "window_s", "froude_number",
    "time", "cw_pressure_series", "cw_reaction_series"}`` from ``wave_resistance.nc``."""
    ds = open_netcdf(path, "--sim", "give the wave_resistance_<body>.nc of the run (shipwave extract).")
    with ds:
        have = [v for v in ("cw_pressure", "cw_reaction", "cw_pressure_mean", "cw_reaction_mean") if v in ds]
        if not have:
            raise AnalysisError(f"--sim {path}: none of cw_pressure(time), cw_reaction(time), cw_pressure_mean, "
                                "cw_reaction_mean. Fix: give the wave_resistance.nc of the run.")
        window = None
        for v in ("cw_pressure_mean", "cw_reaction_mean"):
            w = ds[v].attrs.get("mean_window_s") if v in ds else None
            if w is not None:
                window = [float(c) for c in np.atleast_1d(w)]
        if window is None and ds.attrs.get("mean_window_s") is not None:
            window = [float(c) for c in np.atleast_1d(ds.attrs["mean_window_s"])]
        fn = None
        for src in [ds.attrs] + [ds[v].attrs for v in have]:
            if src.get("froude_number") is not None:
                fn = float(src["froude_number"])
        out = {"window_s": window, "froude_number": fn,
               "time": ds["time"].values.astype(float).tolist() if "time" in ds else None}
        for q in ("pressure", "reaction"):
            series = ds[f"cw_{q}"].values.astype(float) if f"cw_{q}" in ds else None
            out[f"cw_{q}_series"] = series.tolist() if series is not None else None
            mean = float(ds[f"cw_{q}_mean"].values) if f"cw_{q}_mean" in ds else None
            if mean is None and series is not None and out["time"] is not None:
                t = np.asarray(out["time"])
                sel = (t >= window[0]) & (t <= window[1]) if window and len(window) == 2 else np.ones(t.size, bool)
                sel &= np.isfinite(series)
                mean = float(series[sel].mean()) if sel.any() else None
            out[f"cw_{q}"] = mean if mean is None or math.isfinite(mean) else None
    if out["cw_pressure"] is None and out["cw_reaction"] is None:
        raise AnalysisError(f"--sim {path}: no finite Cw (both means are missing or NaN). Fix: check that the run "
                            "reached its averaging window (mean_window_s).")
    return out


def read_michell(path):
    """``(Cw, attrs)`` of a thin-ship reference file (scalar ``wave_resistance_coefficient``)."""
    ds = open_netcdf(path, "--michell", "give the file of 'shipwave reference ... --out FILE.nc'.")
    with ds:
        if "wave_resistance_coefficient" not in ds:
            raise AnalysisError(f"--michell {path}: no scalar wave_resistance_coefficient. Fix: give the file of "
                                "'shipwave reference ... --out FILE.nc'.")
        return float(ds["wave_resistance_coefficient"].values), dict(ds.attrs)


def resistance_comparison(sim, fn, michell_cw=None):
    """Rows of the comparison: each simulated Cw against each experimental series, their mean and Michell.

    ``sim`` is the dict of :func:`read_sim_resistance`.  Returns a dict with ``experiment``
    (:func:`experimental_cw`), ``michell_cw`` and ``relative`` {quantity: {reference: rel. difference}}.
    """
    exp = experimental_cw(fn)
    rel = {}
    for q in ("cw_pressure", "cw_reaction"):
        v = sim.get(q)
        r = {name: relative_difference(v, c) for name, c in exp["series"].items()}
        r["experimental_mean"] = relative_difference(v, exp["mean"])
        r["michell"] = relative_difference(v, michell_cw)
        rel[q] = r
    return {"experiment": exp, "michell_cw": michell_cw, "michell_vs_experimental_mean":
            relative_difference(michell_cw, exp["mean"]), "relative": rel}
