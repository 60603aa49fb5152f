"""Shared pieces of :mod:`shipwave.analysis`: the error type, the packaged data folder, Froude scales,
the digitised-curve reader and the run parameters recorded in a product's global attributes."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

#: the packaged Wigley experiments (README.txt there gives the sources and the traps)
WIGLEY_DATA = Path(__file__).resolve().parent.parent / "data" / "wigley"


class AnalysisError(ValueError):
    """Input an analysis cannot use; the message names the file or quantity and the fix."""


def open_netcdf(path, option, fix):
    """The xarray dataset of a NetCDF input; a file that is missing or not NetCDF is an :class:`AnalysisError`
    naming ``option`` and ``path``, with ``fix`` (what to give instead)."""
    import xarray as xr

    try:
        return xr.open_dataset(path, decode_times=False)
    except (OSError, ValueError) as exc:
        raise AnalysisError(f"{option} {path}: not a readable NetCDF file ({str(exc).splitlines()[0][:120]}). "
                            f"Fix: {fix}") from None


def speed(fn, length, gravity):
    """Ship speed U = Fn sqrt(g L) [m/s]."""
    return float(fn) * math.sqrt(float(gravity) * float(length))


def transverse_wavelength_theory(fn, length):
    """Deep-water transverse wavelength lambda_T = 2 pi U^2/g = 2 pi Fn^2 L [m] (the deep-water wave
    of phase speed U; Newman 1977)."""
    return 2.0 * math.pi * float(fn) ** 2 * float(length)


def read_digitised(path, merge_tol=0.0):
    """(labels, data) of a WaveBEM-style digitised CSV (header ``%x,Curve1,...``), sorted by the first
    column, with points closer than ``merge_tol`` in the first column averaged (the digitiser's
    near-duplicate pairs; chains of close points are merged as one group)."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError as exc:
        raise AnalysisError(f"{path}: cannot be read ({exc.strerror}). Fix: give an existing CSV file.") from None
    if not lines or not lines[0].lstrip().startswith("%"):
        raise AnalysisError(f"{path}: expected a digitised CSV whose first line is a header like '%x,Curve1,Curve2' "
                            "(the layout of shipwave/data/wigley/). Fix: give such a file.")
    labels = [c.strip() for c in lines[0].lstrip("%").split(",")]
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        try:
            vals = [float(v) for v in line.split(",")]
        except ValueError:
            raise AnalysisError(f"{path}, line {n}: not numeric ({line[:60]!r}). Fix: give a comma-separated table "
                                "of numbers under one '%' header line.") from None
        if len(vals) != len(labels):
            raise AnalysisError(f"{path}, line {n}: {len(vals)} values, the header names {len(labels)} columns. "
                                "Fix: repair the table.")
        rows.append(vals)
    if len(rows) < 2:
        raise AnalysisError(f"{path}: fewer than two data rows. Fix: give the digitised curve.")
    data = np.asarray(rows, dtype=float)
    data = data[np.argsort(data[:, 0], kind="stable")]
    if merge_tol > 0:
        group = np.concatenate([[0], np.cumsum(np.diff(data[:, 0]) > merge_tol)])
        data = np.stack([data[group == g].mean(axis=0) for g in range(group[-1] + 1)])
    return labels, data


def run_parameters(attrs):
    """What a product's global attributes say about the run (None where they say nothing).

    Reads the keys written by :mod:`shipwave.extract.netcdf` (``scene_config`` JSON) and by the
    thin-ship reference (``froude_number``, ``length_m``, ``gravity_m_s2``, ``speed_m_s``).

    Returns a dict: gravity [m/s^2], speed [m/s] (inflow velocity), ramp_time [s], froude_number,
    length [m], bodies {name: {"length", "bow_x"}} for bodies given as a Wigley in the scene, from_run
    (True when the attributes carry a run's scene: a started, time-dependent product).
    """
    out = {"gravity": None, "speed": None, "ramp_time": None, "froude_number": None, "length": None, "bodies": {},
           "from_run": False}
    for key, name in (("froude_number", "froude_number"), ("length_m", "length"), ("gravity_m_s2", "gravity"),
                      ("speed_m_s", "speed")):
        v = attrs.get(key)
        if isinstance(v, (int, float, np.floating)) and math.isfinite(float(v)):
            out[name] = float(v)
    try:
        sc = json.loads(attrs.get("scene_config", ""))
    except (TypeError, ValueError):
        sc = None
    if not isinstance(sc, dict):
        return out
    out["from_run"] = True
    try:
        gvec = sc.get("physics", {}).get("gravity")
        if gvec is not None:
            out["gravity"] = float(math.sqrt(sum(float(c) ** 2 for c in gvec)))
    except (TypeError, ValueError, AttributeError):
        pass
    try:
        inflow = (sc.get("open_boundaries") or {}).get("inflow") or {}
        if inflow.get("velocity") is not None:
            out["speed"] = float(inflow["velocity"])
        if inflow.get("ramp_time") is not None:
            out["ramp_time"] = float(inflow["ramp_time"])
    except (TypeError, ValueError, AttributeError):
        pass
    for b in sc.get("bodies") or []:
        try:
            w = b.get("wigley")
            if w:
                L = float(w["length"])
                out["bodies"][str(b["name"])] = {"length": L, "bow_x": float(w["position"][0]) - 0.5 * L}
        except (TypeError, ValueError, KeyError, AttributeError, IndexError):
            continue
    return out


def check_froude(fn, attrs_fn, what):
    """Refuse an --fn that contradicts the Froude number a file records (more than 0.5 % apart)."""
    if attrs_fn is not None and abs(attrs_fn - fn) > 5e-3 * max(abs(fn), 1e-12):
        raise AnalysisError(f"{what} is at Fn {attrs_fn:.4g}, --fn says {fn:g}. Fix: give --fn {attrs_fn:.4g} "
                            f"or the file of the run at Fn {fn:g}.")


def resolve_scales(fn, length=None, gravity=None, params=(), body=None, what="the inputs"):
    """(L, g, x_bow) for an analysis: each from the option when given, else from the first of ``params``
    (:func:`run_parameters` dicts) that records it; x_bow defaults to 0 (the ship frame's bow).
    Refuses a Froude number that contradicts a recorded speed or Froude number."""
    def first(key):
        for p in params:
            if p.get(key) is not None:
                return p[key]
        return None

    bodies = {}
    for p in params:
        for name, b in (p.get("bodies") or {}).items():
            bodies.setdefault(name, b)
    b = bodies.get(body) if body is not None else (next(iter(bodies.values())) if len(bodies) == 1 else None)
    if length is None:
        length = b["length"] if b else first("length")
    if length is None:
        raise AnalysisError(f"{what} record no ship length. Fix: give --length L (metres; 1 for the "
                            "non-dimensional runs).")
    if gravity is None:
        gravity = first("gravity")
    if gravity is None:
        raise AnalysisError(f"{what} record no gravity. Fix: give --gravity G (m/s^2; 1 for the non-dimensional "
                            "runs, 9.81 in SI units).")
    if not (length > 0 and gravity > 0 and fn > 0):
        raise AnalysisError(f"--fn {fn:g}, --length {length:g}, --gravity {gravity:g}: all must be > 0. Fix: give "
                            "positive values.")
    x_bow = b["bow_x"] if b else 0.0
    for p in params:
        if p.get("froude_number") is not None:
            check_froude(fn, p["froude_number"], what)
        elif p.get("speed") is not None:
            check_froude(fn, p["speed"] / math.sqrt(gravity * length), f"{what} (inflow speed {p['speed']:g} m/s)")
    return float(length), float(gravity), float(x_bow)
