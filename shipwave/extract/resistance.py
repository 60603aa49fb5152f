r"""Wave (pressure) resistance of the hulls of a ship run: ``wave_resistance.nc``.

The x-force on each body is in ``diagnostics.csv`` twice: from the element pressures,
:math:`F=-\sum_s p_sS_s\mathbf n_s` (``force_<body>_x``), and as the reaction to the body's terms in the
fluid's discrete momentum balance (``reaction_<body>_x``; docs/architecture.md, Bodies).  In the ship
frame the stream runs along +x, so the resistance is :math:`R=F_x` and

.. math:: C_w=\frac{R}{\tfrac12\rho_0U^2S},

with :math:`S` the wetted surface of the hull below the still-water level from the hull stage
(``bodies.h5``).  The SPH fluid is inviscid up to the artificial viscosity, so this pressure resistance
is the wave resistance plus a small viscous-pressure part; it compares with the experiments'
resistance-based :math:`C_w` (total minus frictional).  In a half domain the simulated elements are the
part of the hull in front of the symmetry plane and the force is theirs: :math:`S` is scaled by the same
fraction of the wetted area (elements behind a mirror plane are not simulated).
"""
import numpy as np


def simulated_fraction(elements, body, level, walls):
    """Fraction of the wetted area (element centroids below ``level``) of ``body`` in front of every
    mirror wall (``walls``: {axis: (lo, hi)}), i.e. the part of the hull the solver keeps (1/2 for a hull
    cut by its symmetry plane)."""
    sel = (elements.body == body) & (elements.centroid[:, 2] < level)
    keep = sel.copy()
    for a, (lo, hi) in walls.items():
        if lo is not None:
            keep &= elements.centroid[:, a] >= lo
        if hi is not None:
            keep &= elements.centroid[:, a] <= hi
    total = elements.area[sel].sum()
    return float(elements.area[keep].sum() / total) if total > 0 else 0.0


def wave_resistance(run, window):
    """Per body with a wetted surface: its Cw time series from the pressure and the reaction force, and
    their means over ``window`` = (t0, t1) [s].  Needs an open channel (the stream U) and bodies.h5."""
    from solver.io.diagnostics import read_diagnostics

    from .images import walls_from_scene
    from .surface import reference_level

    cfg = run.scene_config
    ob = cfg.get("open_boundaries")
    bodies = run.bodies()
    if not ob or bodies is None:
        return []
    elements, hydro = bodies
    U = float(ob["inflow"]["velocity"])
    rho0 = float(cfg["physics"]["rho0"])
    g = float(np.linalg.norm(cfg["physics"]["gravity"]))
    d = read_diagnostics(run.path / "diagnostics.csv")
    t = np.asarray(d["time"], dtype=float)
    sel = (t >= window[0] - 1e-12) & (t <= window[1] + 1e-12)
    walls = walls_from_scene(cfg)
    out = []
    for b, name in enumerate(elements.body_names):
        S = hydro.get(name, {}).get("wetted_surface")
        if not S or f"force_{name}_x" not in d:
            continue
        level = hydro[name].get("waterline_z", reference_level(cfg))
        frac = simulated_fraction(elements, b, level, walls)
        q = 0.5 * rho0 * U * U * S * frac
        rec = {"body": name, "time": t, "U": U, "rho0": rho0, "wetted_surface": S, "simulated_fraction": frac,
               "froude_number": U / np.sqrt(g * hydro[name]["length_wl"]) if g > 0 and hydro[name].get("length_wl")
               else float("nan"),
               "window": (float(t[sel].min()), float(t[sel].max())) if sel.any() else None}
        for src, col in (("pressure", f"force_{name}_x"), ("reaction", f"reaction_{name}_x")):
            if col in d:
                cw = np.asarray(d[col], dtype=float) / q
                rec[f"cw_{src}"] = cw
                rec[f"cw_{src}_mean"] = float(cw[sel].mean()) if sel.any() else float("nan")
                rec[f"cw_{src}_std"] = float(cw[sel].std()) if sel.any() else float("nan")
        out.append(rec)
    return out


def write_resistance(rec, run, path, settings):
    """``wave_resistance_<body>.nc`` (CF-1.11) of one body: ``cw_pressure(time)``, ``cw_reaction(time)`` and
    their window means ``cw_pressure_mean``, ``cw_reaction_mean`` (scalars; attributes ``mean_window_s``,
    ``standard_deviation``); every variable carries the body, U, rho0, S, the simulated fraction and Fn."""
    import xarray as xr

    from .netcdf import _time_attrs, _write, global_attrs

    b = rec["body"]
    common = {"units": "1", "body": b, "stream_velocity": rec["U"], "reference_density": rec["rho0"],
              "wetted_surface": rec["wetted_surface"],
              "simulated_fraction_of_wetted_surface": rec["simulated_fraction"], "froude_number": rec["froude_number"]}
    data = {}
    for src, what in (("pressure", "the element pressures, -sum p S n_x"),
                      ("reaction", "the reaction to the body's terms in the fluid's momentum balance")):
        if f"cw_{src}" not in rec:
            continue
        data[f"cw_{src}"] = (("time",), rec[f"cw_{src}"],
                             {**common, "long_name": f"wave resistance coefficient R/(rho U^2 S/2) of {b} from {what}"})
        data[f"cw_{src}_mean"] = ((), rec[f"cw_{src}_mean"],
                                  {**common, "long_name": f"time mean of cw_{src}",
                                   "mean_window_s": list(rec["window"]) if rec["window"] else [],
                                   "standard_deviation": rec[f"cw_{src}_std"]})
    ds = xr.Dataset(data, coords={"time": ("time", np.asarray(rec["time"], dtype=np.float64), _time_attrs())},
                    attrs=global_attrs(run, f"Wave resistance of {b}", settings))
    _write(ds, path, [], {})  # float64, no fill: a coefficient of order 1e-3 keeps its digits
    return path
