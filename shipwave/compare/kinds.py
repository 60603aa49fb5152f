"""One function per comparison kind; each returns the metrics document written as ``metrics.json``.

Every document has ``kind``, ``case``, ``summary`` (rows of the validation
summary: metric, value, unit, target, description) and ``primary`` (the
summary metric used for the error-against-run-time table), ``figures`` and
the kind's details.
"""
import math
from pathlib import Path

import numpy as np

from .metrics import arrival, series_metrics
from .reference import ReferenceError, read_table
from .simulated import probe_positions_from_run, read_probe_csv, read_probe_netcdf


def _row(metric, value, unit, description, targets):
    t = (targets or {}).get(metric)
    passed = None if (t is None or value is None) else bool(abs(value) <= t)
    return {"metric": metric, "value": value, "unit": unit, "target": t, "passed": passed, "description": description}


def _fmt(m, unit):
    lag = "n/a" if m["phase_lag"] is None else f"{m['phase_lag']:.3g}"
    r = "n/a" if m["correlation"] is None else f"{m['correlation']:.3f}"
    nr = "n/a" if m["nrms"] is None else f"{m['nrms']:.3f}"
    return f"RMS {m['rms']:.3g} {unit}, NRMS {nr}, max {m['max_error']:.3g} {unit}, r {r}, lag {lag}"


def _match(positions, mapping, probe, quantity, unit):
    """Index of the mapped gauge at the probe's position (same quantity and unit)."""
    pos = positions.get(probe)
    if pos is None:
        raise ReferenceError(f"probe {probe!r}: no position, so it cannot be matched to a gauge (gauges are "
                             "identified by position, not label). Fix: declare the probe positions in the scene "
                             f"(scene_config.probes) or in simulated_probes of {mapping.path}.")
    best, dist = None, math.inf
    for i, g in enumerate(mapping.gauges):
        if g.quantity != quantity or g.unit != unit:
            continue
        n = 2 if quantity == "height" else min(len(g.position), len(pos))
        d = math.dist(g.position[:n], pos[:n])
        if d < dist:
            best, dist = i, d
    if best is None or dist > mapping.tolerance:
        return None, dist
    return best, dist


def compare_series(sim_path, mapping, out_dir, case, run_json=None, targets=None):
    """Simulated probe series (probes.csv or eta_probes.nc) against the mapped experimental gauges."""
    sim_path = Path(sim_path)
    if sim_path.suffix == ".nc":
        ts, series, positions = read_probe_netcdf(sim_path)
    else:
        ts, series = read_probe_csv(sim_path)
        positions = {}
    positions = {**mapping.simulated_probes, **positions, **probe_positions_from_run(run_json)}
    te, ref = mapping.load()
    pairs, panels, unmatched = [], {}, []
    for (probe, quantity, unit), vs in series.items():
        gi, dist = _match(positions, mapping, probe, quantity, unit)
        if gi is None:
            unmatched.append({"probe": probe, "quantity": quantity, "unit": unit,
                              "nearest_gauge_distance_m": None if math.isinf(dist) else dist})
            continue
        g = mapping.gauges[gi]
        dry = (mapping.dry_value or {}).get(quantity)
        if dry is not None:  # the in-run gauge reports NaN where it finds no water: that is a dry gauge
            vs = np.where(np.isnan(vs), dry, vs)
        try:
            m = series_metrics(ts, vs, te, ref[gi])
        except ValueError as exc:
            unmatched.append({"probe": probe, "quantity": quantity, "unit": unit, "reason": str(exc)})
            continue
        thr = mapping.arrival_threshold.get(quantity)
        if thr is not None:
            m["arrival_sim_s"], m["arrival_ref_s"] = arrival(ts, vs, thr), arrival(te, ref[gi], thr)
        pairs.append({"probe": probe, "quantity": quantity, "unit": unit, "gauge_column": g.column,
                      "gauge_label_in_file": g.label, "gauge_position_m": list(g.position),
                      "probe_position_m": list(positions[probe]), "position_distance_m": dist, **m})
        panels.setdefault(quantity, []).append(
            (f"{probe} at {tuple(round(c, 4) for c in positions[probe])} vs column {g.column} ({g.label})",
             (ts, vs), (te, ref[gi]), f"{quantity} [{unit}]", _fmt(m, unit)))
    if not pairs:
        raise ReferenceError(f"{sim_path}: none of the simulated series {sorted(series)} matches a gauge of "
                             f"{mapping.path} by position (tolerance {mapping.tolerance} m). Fix: check the probe "
                             "positions and the mapping's position_m values.")
    from .plots import overlay

    figures = []
    for quantity, pans in panels.items():
        fig = Path(out_dir) / f"series_{quantity}.png"
        overlay(pans, fig, "time [s]", f"{case}: {quantity} against {mapping.name}")
        figures.append(fig.name)
    summary = []
    for quantity in panels:
        ps = [p for p in pairs if p["quantity"] == quantity and p["nrms"] is not None]
        if ps:
            summary.append(_row(f"nrms_{quantity}", float(np.mean([p["nrms"] for p in ps])), "1",
                                f"mean normalised RMS over {len(ps)} {quantity} gauges", targets))
            lags = [p["phase_lag"] for p in ps if p["phase_lag"] is not None]
            if lags:
                summary.append(_row(f"phase_lag_{quantity}", float(np.mean(lags)), "s",
                                    f"mean cross-correlation lag over {len(lags)} {quantity} gauges", targets))
    return {"kind": "series", "case": case, "reference": mapping.name, "citation": mapping.citation,
            "mapping": str(mapping.path), "pairs": pairs, "unmatched": unmatched, "summary": summary,
            "primary": summary[0]["metric"] if summary else None, "figures": figures}


def _read_xy(path, fmt="csv"):
    """Columns of a reference cut/field table (x, [y,] eta) with a one-line header."""
    _, data = read_table(path, fmt, header_lines=1)
    return data


def compare_cut(sim_nc, ref_path, y, out_dir, case, time=None, fmt="csv", targets=None):
    """A longitudinal wave cut eta(x) at ``y`` (nearest simulated cut) against a reference (x, eta) table."""
    import xarray as xr

    with xr.open_dataset(sim_nc, decode_times=False) as ds:
        c = int(np.argmin(np.abs(ds.y.values - y)))
        k = ds.sizes["time"] - 1 if time is None else int(np.argmin(np.abs(ds.time.values - time)))
        xs, es = ds.x.values.astype(float), ds.eta.values[k, c].astype(float)
        y_sim, t_sim = float(ds.y.values[c]), float(ds.time.values[k])
    data = _read_xy(ref_path, fmt)
    m = series_metrics(xs, es, data[:, 0], data[:, 1])
    from .plots import overlay

    fig = Path(out_dir) / "cut.png"
    overlay([(f"cut y = {y_sim:g} m, t = {t_sim:g} s", (xs, es), (data[:, 0], data[:, 1]), "eta [m]", _fmt(m, "m"))],
            fig, "x [m]", f"{case}: longitudinal wave cut")
    summary = [_row("nrms_cut", m["nrms"], "1", f"normalised RMS of the cut at y = {y_sim:g} m", targets),
               _row("phase_shift_cut", m["phase_lag"], "m", "cross-correlation shift of the cut (x)", targets)]
    return {"kind": "cut", "case": case, "reference": str(ref_path), "y_m": y_sim, "time_s": t_sim, **m,
            "summary": summary, "primary": "nrms_cut", "figures": [fig.name]}


def _bilinear(x, y, f, px, py):
    """Bilinear interpolation of f(y, x) on a regular grid at points (px, py); NaN outside."""
    ix = np.interp(px, x, np.arange(x.size), left=np.nan, right=np.nan)
    iy = np.interp(py, y, np.arange(y.size), left=np.nan, right=np.nan)
    out = np.full(px.shape, np.nan)
    ok = np.isfinite(ix) & np.isfinite(iy)
    i0 = np.minimum(np.floor(ix[ok]).astype(int), max(x.size - 2, 0))
    j0 = np.minimum(np.floor(iy[ok]).astype(int), max(y.size - 2, 0))
    fx, fy = ix[ok] - i0, iy[ok] - j0
    i1, j1 = np.minimum(i0 + 1, x.size - 1), np.minimum(j0 + 1, y.size - 1)
    out[ok] = ((1 - fx) * (1 - fy) * f[j0, i0] + fx * (1 - fy) * f[j0, i1]
               + (1 - fx) * fy * f[j1, i0] + fx * fy * f[j1, i1])
    return out


def compare_field(sim_nc, ref_path, out_dir, case, time=None, fmt="csv", targets=None):
    """An elevation map (eta_mean.nc or eta_grid.nc at ``time``) against a gridded (NetCDF eta(y, x))
    or scattered (table x, y, eta) reference; the simulation is interpolated bilinearly onto the reference."""
    import xarray as xr

    with xr.open_dataset(sim_nc, decode_times=False) as ds:
        k = ds.sizes["time"] - 1 if time is None else int(np.argmin(np.abs(ds.time.values - time)))
        x, y, f = ds.x.values.astype(float), ds.y.values.astype(float), ds.eta.values[k].astype(float)
    ref_path = Path(ref_path)
    scattered = ref_path.suffix != ".nc"
    if scattered:
        data = _read_xy(ref_path, fmt)
        px, py, ref = data[:, 0], data[:, 1], data[:, 2]
    else:
        with xr.open_dataset(ref_path, decode_times=False) as rd:
            eta = rd.eta.values
            eta = eta[0] if eta.ndim == 3 else eta
            px, py = np.meshgrid(rd.x.values.astype(float), rd.y.values.astype(float))
            ref = eta.astype(float)
    sim = _bilinear(x, y, f, px.ravel(), py.ravel()).reshape(np.shape(ref))
    ok = np.isfinite(sim) & np.isfinite(ref)
    if ok.sum() < 2:
        raise ReferenceError(f"{ref_path}: fewer than two reference points inside the simulated grid of {sim_nc}. "
                             "Fix: check that both use the same frame and units (metres).")
    d = sim[ok] - ref[ok]
    rms = float(np.sqrt(np.mean(d**2)))
    rng = float(np.ptp(ref[ok]))
    r = float(np.corrcoef(sim[ok], ref[ok])[0, 1]) if sim[ok].std() > 0 and ref[ok].std() > 0 else None
    m = {"n_points": int(ok.sum()), "rms": rms, "nrms": rms / rng if rng > 0 else None,
         "max_error": float(np.abs(d).max()), "correlation": r, "bias": float(d.mean()), "phase_lag": None}
    from .plots import contour_panels

    fig = Path(out_dir) / "field.png"
    contour_panels(px if scattered else px, py, ref, sim, fig, f"{case}: wave elevation", scattered=scattered)
    summary = [_row("nrms_field", m["nrms"], "1", "normalised RMS of the elevation map", targets),
               _row("rms_field", rms, "m", "RMS of the elevation map", targets)]
    return {"kind": "field", "case": case, "reference": str(ref_path), **m, "summary": summary,
            "primary": "nrms_field", "figures": [fig.name]}


def compare_front(run_dir, column_width, out_dir, case, z_max=5.0, targets=None):
    """Dam-break surge front against Martin & Moyce (1952) (functions of ``shipwave.dam_break``)."""
    import json

    from shipwave.dam_break import front_error, front_from_snapshots, plot_front

    rec = json.loads((Path(run_dir) / "run.json").read_text())
    dx = float(rec["scene"]["dx"])
    t, xf = front_from_snapshots(run_dir, dx)
    err = front_error(t, xf, column_width, z_max=z_max)
    fig = Path(out_dir) / "front.png"
    plot_front({f"shipwave dx = {dx:g} m": (t, xf)}, fig, column_width, title=f"{case}: surge front")
    summary = [_row("rms_Z", err["rms_Z"], "column widths",
                    f"RMS of Z_sim - Z_exp over {err['n_points']} points (Z_exp <= {z_max:g})", targets)]
    return {"kind": "front", "case": case, "reference": "Martin & Moyce 1952", "column_width_m": column_width,
            "dx_m": dx, **err, "front_t_s": t.tolist(), "front_x_m": xf.tolist(), "summary": summary,
            "primary": "rms_Z", "figures": [fig.name]}


def compare_hydrostatic(run_dir, depth, out_dir, case, eta_mean=None, targets=None):
    """Still water: bottom pressure against rho0 g H, surface drift, and the level-set surface against H
    (functions of ``shipwave.hydrostatic`` on the last snapshot)."""
    import json

    from shipwave.hydrostatic import bottom_pressure, surface_level
    from solver.io import read_snapshot

    rec = json.loads((Path(run_dir) / "run.json").read_text())
    sc = rec["scene_config"]
    dx, rho0 = float(rec["scene"]["dx"]), float(rec["scene"]["rho0"])
    g = math.sqrt(sum(c * c for c in sc["physics"]["gravity"]))
    snaps = sorted((Path(run_dir) / "snapshots").glob("particles_*.h5"))
    first, last = read_snapshot(snaps[0]), read_snapshot(snaps[-1])
    pb = bottom_pressure(last["position"], last["density"], last["pressure"], dx, g)
    drift = (surface_level(last["position"], dx) - surface_level(first["position"], dx)) / dx
    out = {"kind": "hydrostatic", "case": case, "reference": "rho0 g H", "depth_m": depth, "time_s": last["time"],
           "bottom_pressure_Pa": pb, "bottom_pressure_reference_Pa": rho0 * g * depth,
           "bottom_pressure_rel_error": pb / (rho0 * g * depth) - 1.0, "surface_drift_dx": drift}
    summary = [_row("bottom_pressure_rel_error", out["bottom_pressure_rel_error"], "1",
                    "bottom pressure / (rho0 g H) - 1 at the last snapshot", targets),
               _row("surface_drift_dx", drift, "dx", "drift of the top-layer level since t = 0", targets)]
    if eta_mean is not None:
        import xarray as xr

        with xr.open_dataset(eta_mean, decode_times=False) as ds:
            eta = ds.eta.values[0]
        inner = eta[1:-1, 1:-1] if min(eta.shape) > 2 else eta
        out["level_set_mean_m"] = float(np.nanmean(inner))
        out["level_set_error_dx"] = (float(np.nanmean(inner)) - depth) / dx
        summary.append(_row("level_set_error_dx", out["level_set_error_dx"], "dx",
                            "time-mean colour-function surface minus H", targets))
    out.update(summary=summary, primary="bottom_pressure_rel_error", figures=[])
    return out


#: the seed's plunging-jet height of Break1 and Break2 (Table I), in inflow depths H
SEED_H_PJ_OVER_H = 0.5


def compare_jet(run_dir, out_dir, case, window=None, targets=None):
    """Break1/Break2 (seed §III, Table I): plunging-jet height, crest and mass balance of an
    open-channel run with the ruled wall (functions of ``shipwave.breaking``), the transversal cut
    (like seed Fig. 6) and the elevation map at the last snapshot (like Fig. 7)."""
    from shipwave.breaking import T_BALANCE, analyse, plot_cut, plot_elevation

    window = (T_BALANCE, np.inf) if window is None else tuple(window)
    res, snaps = analyse(case, run_dir, window)
    figs = ["cut.png", "elevation.png"]
    plot_cut(case, res, snaps, Path(out_dir) / figs[0])
    plot_elevation(case, res, snaps, Path(out_dir) / figs[1])
    err = res["H_pj_over_H"] - SEED_H_PJ_OVER_H
    summary = [
        _row("H_pj_over_H_error", err, "H", f"H_pj / H - {SEED_H_PJ_OVER_H:g} (the seed's Table I); H_pj by the "
             "cavity rule of shipwave.breaking, 0 if no jet is resolved", targets),
        _row("H_pj_over_dx", res["H_pj_over_dx"], "1", "plunging-jet height in particle spacings (seed: 12.5 "
             "Break1, 25 Break2)", targets),
        _row("mass_flux_imbalance", res["mass_flux_out_over_in"] - 1.0, "1",
             f"mass flux out / in - 1 over {window[0]:g} < t <= {window[1]:g} s (steady state: 0)", targets),
    ]
    series = res.pop("series")
    return {"kind": "jet", "case": case, "reference": "seed Table I (H_pj = 0.5 H)", **res,
            "H_pj_series": [{k: r[k] for k in ("time", "H_pj", "crest", "n_fluid")} for r in series],
            "summary": summary, "primary": "H_pj_over_H_error", "figures": figs}
