"""Simulated series: in-run probe tables (``probes.csv``) and ``eta_probes.nc``; probe positions.

``probes.csv``: a header ``time_s,<probe>_<quantity>_<unit>,...`` (e.g.
``H1_height_m``, ``P1_pressure_Pa``), one row per diagnostics record; lines
starting with ``#`` are comments.  Probe names may contain ``_`` (the last two
fields are quantity and unit).
"""
import csv
import json
from pathlib import Path

import numpy as np

from .reference import ReferenceError


def read_probe_csv(path):
    """(time [s], {(probe, quantity, unit): values}) of a probes.csv."""
    path = Path(path)
    if not path.is_file():
        raise ReferenceError(f"{path}: simulated probe file not found. Fix: run the case (its run writes "
                             "probes.csv) or give the right --sim path.")
    with open(path, newline="") as fh:
        rows = [r for r in csv.reader(line for line in fh if not line.startswith("#")) if r]
    head, body = rows[0], rows[1:]
    if head[0].strip() != "time_s":
        raise ReferenceError(f"{path}: first column is {head[0]!r}, expected 'time_s'. Fix: write the probes "
                             "as time_s,<probe>_<quantity>_<unit>,...")
    data = np.array([[float(v) if v.strip() else np.nan for v in r] for r in body], dtype=float).reshape(-1, len(head))
    series = {}
    for j, name in enumerate(head[1:], start=1):
        parts = name.strip().rsplit("_", 2)
        if len(parts) != 3:
            raise ReferenceError(f"{path}: column {name!r} is not <probe>_<quantity>_<unit>. Fix: rename it, "
                                 "e.g. H1_height_m.")
        series[tuple(parts)] = data[:, j]
    return data[:, 0], series


def read_probe_netcdf(path):
    """(time, {(station, 'height', 'm'): eta}, {station: (x, y)}) of an eta_probes.nc."""
    import xarray as xr

    with xr.open_dataset(path, decode_times=False) as ds:
        t = ds.time.values.astype(float)
        names = [str(s) for s in ds.station_name.values]
        series = {(n, "height", "m"): ds.eta.values[i].astype(float) for i, n in enumerate(names)}
        pos = {n: (float(ds.x.values[i]), float(ds.y.values[i])) for i, n in enumerate(names)}
    return t, series, pos


def probe_positions_from_run(run_json):
    """{probe name: (x, y[, z])} declared by the scene of a run (``scene_config.probes``), if any.

    Accepts a list of ``{name, position}`` / ``{name, x, y[, z]}`` / ``{name, point}`` or a
    ``{name: [x, y, z]}`` dict, so the format of the scene file that declares probes stays free."""
    if run_json is None or not Path(run_json).is_file():
        return {}
    rec = json.loads(Path(run_json).read_text())
    probes = (rec.get("scene_config") or {}).get("probes") or rec.get("probes") or {}
    out = {}
    if isinstance(probes, dict):
        items = [{"name": k, "position": v} for k, v in probes.items()]
    else:
        items = probes
    for p in items:
        if not isinstance(p, dict) or "name" not in p:
            continue
        pos = p.get("position") or p.get("point") or [p[c] for c in ("x", "y", "z") if c in p]
        if isinstance(pos, dict):
            pos = [pos[c] for c in ("x", "y", "z") if c in pos]
        if len(pos) >= 2:
            out[str(p["name"])] = tuple(float(c) for c in pos)
    return out
