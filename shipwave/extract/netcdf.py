"""CF-1.11 NetCDF files of the free-surface products.

Four files per run, each passing ``compliance-checker --test=cf:1.11``:

``eta_grid.nc``   eta(time, y, x), instantaneous, one record per snapshot
``eta_mean.nc``   eta(time, y, x) with one record: the mean over a window (``time_bnds``, ``cell_methods``)
``eta_cuts.nc``   eta(time, y, x) on the longitudinal cuts (y = the cut positions)
``eta_probes.nc`` eta(station, time), ``featureType = "timeSeries"`` (orthogonal multidimensional)

A gridded field is not a discrete-sampling geometry, so the probes are a
separate file.  x and y are local Cartesian coordinates of the scene frame:
CF has no grid mapping for that, so they carry ``projection_x/y_coordinate``
with ``axis`` and the frame is named in ``long_name`` and ``comment``.  Time is
simulated time as ``seconds since 2000-01-01`` (CF needs a reference date;
the date itself has no meaning here, said in ``comment``).  eta is
``water_surface_height_above_reference_datum`` with the datum z = 0 of the
scene.  Compression: zlib level 4 + shuffle, float32, fill -9999.
Provenance (scene, versions, git revision of solver and extraction) goes in the global attributes.
"""
import json

import numpy as np

from solver.io import atomic_path, provenance, utc_now

FILL = np.float32(-9999.0)
TIME_UNITS = "seconds since 2000-01-01 00:00:00"
STANDARD_NAME = "water_surface_height_above_reference_datum"


def _time_attrs():
    return {"units": TIME_UNITS, "calendar": "proleptic_gregorian", "units_metadata": "leap_seconds: none",
            "axis": "T", "standard_name": "time", "long_name": "simulated time",
            "comment": "elapsed simulated time since the start of the run; the reference date has no meaning"}


def _xy_attrs(axis):
    frame = {"X": "longitudinal distance in the scene frame", "Y": "transverse distance in the scene frame"}
    return {"units": "m", "axis": axis, "standard_name": f"projection_{axis.lower()}_coordinate",
            "long_name": frame[axis], "comment": "local Cartesian frame of the scene file (SI units)"}


def _eta_attrs(long_name):
    return {"units": "m", "standard_name": STANDARD_NAME, "long_name": long_name,
            "comment": "C = 0.5 level of the SPH colour function C = sum_j V_j W(x - r_j); "
                       "reference datum: z = 0 of the scene frame (the tank floor in the tank scenes)"}


def global_attrs(run, title, settings):
    """CF + provenance global attributes for a product of ``run`` (:class:`.run_data.RunData`)."""
    from shipwave import __version__

    now = provenance()
    rprov = run.record.get("provenance", {})
    rgit = rprov.get("git") or {}
    egit = now.get("git") or {}
    return {
        "Conventions": "CF-1.11",
        "title": f"{title}: {run.name}",
        "institution": "shipwave project",
        "source": f"shipwave {__version__} delta-SPH solver (numba), scene {run.name}",
        "history": f"{utc_now()} shipwave extract {run.path} (solver run started {rprov.get('start_time')})",
        "references": "Marrone, Bouscasse & Colagrossi, Simulating ship wave patterns through a 3D parallel SPH "
                      "code; colour-function level set: shipwave docs/pipeline.md",
        "comment": "free-surface elevation from particle snapshots; see the variables' comments",
        "scene_name": run.name,
        "scene_file": str(run.record.get("scene_file", "")),
        "scene_config": json.dumps(run.scene_config, sort_keys=True),
        "solver_git_revision": str(rgit.get("revision")),
        "solver_git_dirty": str(rgit.get("dirty")),
        "solver_versions": json.dumps(rprov.get("versions", {}), sort_keys=True),
        "extract_git_revision": str(egit.get("revision")),
        "extract_versions": json.dumps(now.get("versions", {}), sort_keys=True),
        "extract_settings": json.dumps(settings, sort_keys=True),
        "particle_spacing_m": float(run.dx),
        "smoothing_length_m": float(run.h),
        "kernel": run.kernel,
    }


def _write(ds, path, data_vars, chunks):
    enc = {name: {"zlib": True, "complevel": 4, "shuffle": True, "dtype": "float32", "_FillValue": FILL,
                  **({"chunksizes": chunks[name]} if name in chunks else {})} for name in data_vars}
    for c in ds.variables:
        if c not in enc:
            enc[c] = {"_FillValue": None}
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=enc)


def _grid_dataset(time, x, y, eta, long_name, attrs):
    import xarray as xr

    return xr.Dataset(
        {"eta": (("time", "y", "x"), np.asarray(eta, dtype=np.float32), _eta_attrs(long_name))},
        coords={"time": ("time", np.asarray(time, dtype=np.float64), _time_attrs()),
                "y": ("y", np.asarray(y, dtype=np.float64), _xy_attrs("Y")),
                "x": ("x", np.asarray(x, dtype=np.float64), _xy_attrs("X"))},
        attrs=attrs)


def write_products(prod, run, out_dir, settings):
    """Write the four files into ``out_dir``; returns their paths by name."""
    import xarray as xr

    nt, ny, nx = prod.eta.shape
    paths = {k: out_dir / f"eta_{k}.nc" for k in ("grid", "mean", "cuts", "probes")}
    ds = _grid_dataset(prod.time, prod.x, prod.y, prod.eta, "free-surface elevation",
                       global_attrs(run, "Free-surface elevation on a grid", settings))
    _write(ds, paths["grid"], ["eta"], {"eta": (1, ny, nx)})

    t0, t1 = prod.mean_window
    ds = _grid_dataset([0.5 * (t0 + t1)], prod.x, prod.y, prod.eta_mean[None],
                       "time-mean free-surface elevation", global_attrs(run, "Time-mean free-surface elevation",
                                                                        {**settings, "n_snapshots": prod.n_mean}))
    ds["eta"].attrs["cell_methods"] = "time: mean"
    ds["time"].attrs["bounds"] = "time_bnds"
    ds["time_bnds"] = (("time", "nv"), np.array([[t0, t1]], dtype=np.float64))
    _write(ds, paths["mean"], ["eta"], {})

    ds = _grid_dataset(prod.time, prod.x, prod.cut_y, prod.eta_cuts, "free-surface elevation along longitudinal cuts",
                       global_attrs(run, "Longitudinal wave cuts", settings))
    ds["y"].attrs["long_name"] = "transverse position of each longitudinal cut in the scene frame"
    _write(ds, paths["cuts"], ["eta"], {"eta": (1, len(prod.cut_y), nx)})

    attrs = global_attrs(run, "Wave-probe time series", settings)
    attrs["featureType"] = "timeSeries"
    ds = xr.Dataset(
        {"eta": (("station", "time"), np.asarray(prod.eta_probes, dtype=np.float32), _eta_attrs("free-surface elevation at the probe"))},
        coords={"time": ("time", prod.time.astype(np.float64), _time_attrs()),
                "station_name": ("station", np.array(prod.probe_names, dtype=object),
                                 {"cf_role": "timeseries_id", "long_name": "probe name"}),
                "x": ("station", prod.probe_xy[:, 0], _xy_attrs("X")),
                "y": ("station", prod.probe_xy[:, 1], _xy_attrs("Y"))},
        attrs=attrs)
    for c in ("x", "y"):
        del ds[c].attrs["axis"]  # station coordinates, not grid axes (the checker wants axis on dimensions only)
    _write(ds, paths["probes"], ["eta"], {})
    if prod.symmetry_y is not None:
        paths["mean_full"] = out_dir / "eta_mean_full.nc"
        yf, ef = mirrored(prod.y, prod.eta_mean, prod.symmetry_y)
        ds = _grid_dataset([0.5 * (t0 + t1)], prod.x, yf, ef[None], "time-mean free-surface elevation",
                           global_attrs(run, "Time-mean free-surface elevation, full width",
                                        {**settings, "n_snapshots": prod.n_mean,
                                         "mirrored_across_y_m": prod.symmetry_y}))
        ds["eta"].attrs["cell_methods"] = "time: mean"
        ds["eta"].attrs["comment"] += (f"; the simulated half y >= {prod.symmetry_y:g} m mirrored across the "
                                       "centre plane (a symmetry plane of the scene)")
        ds["time"].attrs["bounds"] = "time_bnds"
        ds["time_bnds"] = (("time", "nv"), np.array([[t0, t1]], dtype=np.float64))
        _write(ds, paths["mean_full"], ["eta"], {})
    if prod.profiles:
        paths["hull"] = out_dir / "eta_hull.nc"
        _write_profiles(prod, run, paths["hull"], settings)
    return paths


def mirrored(y, field, y0):
    """``(y_full, field_full)``: a field (..., y, x) on cells y > y0 completed by its mirror image across y = y0."""
    y = np.asarray(y, dtype=np.float64)
    keep = y > y0
    yk, fk = y[keep], np.asarray(field)[..., keep, :]
    return np.concatenate([2.0 * y0 - yk[::-1], yk]), np.concatenate([fk[..., ::-1, :], fk], axis=-2)


def _write_profiles(prod, run, path, settings):
    from .surface import PROFILE_OFFSET

    """``eta_hull.nc``: per body, the elevation along its waterline, eta_<body>(time, x_<body>) per snapshot
    and its time mean eta_mean_<body>(mean_time, x_<body>) over the window (one ``mean_time`` record with
    bounds)."""
    import xarray as xr

    t0, t1 = prod.mean_window
    mt = {**_time_attrs(), "bounds": "mean_time_bnds", "long_name": "middle of the time-mean window"}
    del mt["axis"]  # one time axis per file: the snapshots'
    data, coords = {}, {"time": ("time", np.asarray(prod.time, dtype=np.float64), _time_attrs()),
                        "mean_time": ("mean_time", [0.5 * (t0 + t1)], mt)}
    for pr in prod.profiles:
        xn, yn = f"x_{pr.body}", f"y_waterline_{pr.body}"
        coords[xn] = (xn, pr.x, {**_xy_attrs("X"), "long_name": f"longitudinal station on the waterline of {pr.body}"})
        coords[yn] = (xn, pr.y, {"units": "m", "long_name": f"transverse position of the station (the waterline "
                                 f"of {pr.body} at z = {pr.level:g} m, plus {PROFILE_OFFSET:g} dx)"})
        attrs = _eta_attrs(f"wave elevation along the waterline of {pr.body} (hull wave profile)")
        attrs["coordinates"] = yn
        data[f"eta_{pr.body}"] = (("time", xn), np.asarray(pr.eta, dtype=np.float32), attrs)
        mattrs = {**attrs, "cell_methods": "mean_time: mean",
                  "long_name": f"time-mean wave elevation along the waterline of {pr.body}"}
        data[f"eta_mean_{pr.body}"] = (("mean_time", xn), np.asarray(pr.eta_mean, dtype=np.float32)[None], mattrs)
    ds = xr.Dataset(data, coords=coords, attrs=global_attrs(run, "Hull wave profile", settings))
    ds["mean_time_bnds"] = (("mean_time", "nv"), np.array([[t0, t1]], dtype=np.float64))
    _write(ds, path, list(data), {})
