"""The thin-ship reference as ONE CF-1.11 NetCDF file, in the layout of the SPH products.

Variables (scene frame: bow at x = 0, x downstream, y transverse, z up, still water z = 0; SI units)::

    eta(time, y, x)               free-wave (Kelvin) elevation [m], one time record; NaN inside the hull
    eta_hull(x_hull)              linear elevation along the waterline y = y_hull(x_hull) [m] (FFT field)
    y_hull(x_hull)                waterline half-breadth [m] (auxiliary coordinate of eta_hull)
    wave_resistance_coefficient   Michell Cw = R_w/(1/2 rho U^2 S) [1]
    wetted_surface                S, both sides below z = 0 [m^2]

The grid, time and eta attributes and the writer (zlib 4 + shuffle, float32, fill -9999, atomic)
are those of :mod:`shipwave.extract.netcdf`, so ``shipwave compare`` reads theory and SPH alike.
"""
from __future__ import annotations

import json

import numpy as np

from shipwave.extract.netcdf import _eta_attrs, _time_attrs, _write, _xy_attrs

__all__ = ["write_reference"]


def write_reference(path, x, y, eta, profile, michell, settings):
    """Write the reference file.

    Parameters
    ----------
    path : path-like
    x, y : (nx,), (ny,) [m]
    eta : (ny, nx) [m]
    profile : (x_hull, y_hull, eta_hull) arrays [m]
    michell : :class:`.michell.MichellResult`
    settings : dict -- everything that made the numbers (recorded as JSON and as plain attributes)
    """
    import xarray as xr

    from shipwave import __version__
    from solver.io import provenance, utc_now

    now = provenance()
    git = now.get("git") or {}
    x_hull, y_hull, eta_hull = profile
    eta_a = _eta_attrs("free-wave (Kelvin) elevation of the thin ship, linear theory")
    eta_a["comment"] = ("wave part of Michell's thin-ship solution (residue form, derived in "
                        "shipwave/thin_ship/kelvin.py; Havelock 1932): "
                        "zeta = (2K0/pi) Re int sec^3 J e^{i K0 sec^2 (x cos + y sin)} d theta; "
                        f"band limit: {settings['band_limit']}; NaN inside the hull's waterline; "
                        "reference datum: z = 0 of the scene frame (the still water level)")
    hull_a = _eta_attrs("linear thin-ship elevation along the hull's waterline")
    hull_a.update(coordinates="y_hull",
                  comment=("full linear field (wave + local part) by 2-D FFT with Rayleigh damping "
                           f"epsilon = {settings['profile_epsilon_per_m']:g} 1/m, grid {settings['profile_spacing_m']:g} m, "
                           f"periodic box {settings['profile_box_m'][0]:g} x {settings['profile_box_m'][1]:g} m, "
                           "taken at y = y_hull(x_hull) (trigonometric interpolation in y); "
                           "reference datum: z = 0 (still water)"))
    xa = {"units": "m", "standard_name": "projection_x_coordinate",
          "long_name": "longitudinal position of the waterline station in the scene frame (bow at 0)"}
    ya = {"units": "m", "standard_name": "projection_y_coordinate",
          "long_name": "waterline half-breadth y = f(x, 0) of the hull (y >= 0 side)"}
    time_a = _time_attrs()
    time_a["comment"] = "steady linear theory: one record; neither the time value nor the reference date has a meaning"
    ds = xr.Dataset(
        {"eta": (("time", "y", "x"), np.asarray(eta, dtype=np.float32)[None], eta_a),
         "eta_hull": (("x_hull",), np.asarray(eta_hull, dtype=np.float32), hull_a),
         "wave_resistance_coefficient": ((), np.float64(michell.Cw),
                                         {"units": "1", "long_name": "Michell wave resistance coefficient "
                                          "R_w / (0.5 rho U^2 S), S the wetted surface of both sides below z = 0",
                                          "wetted_surface_m2": float(michell.wetted_surface),
                                          "comment": "Michell (1898) integral, lambda = cosh u near 1, tail beyond "
                                                     f"lambda = {michell.lambda_max:g} added as c/(4 lambda^4) "
                                                     f"({michell.tail_fraction:.2e} of the total)"}),
         "wetted_surface": ((), np.float64(michell.wetted_surface),
                            {"units": "m2", "long_name": "wetted surface of the hull below z = 0, both sides"}),
         "wave_resistance_per_density": ((), np.float64(michell.Rw_over_rho),
                                         {"units": "m4 s-2", "long_name": "Michell wave resistance over water density "
                                                                          "R_w / rho"})},
        coords={"time": ("time", np.array([0.0]), time_a),
                "y": ("y", np.asarray(y, dtype=np.float64), _xy_attrs("Y")),
                "x": ("x", np.asarray(x, dtype=np.float64), _xy_attrs("X")),
                "x_hull": ("x_hull", np.asarray(x_hull, dtype=np.float64), xa),
                "y_hull": ("x_hull", np.asarray(y_hull, dtype=np.float64), ya)},
        attrs={"Conventions": "CF-1.11",
               "title": f"Thin-ship (Michell/Kelvin) reference: {settings['hull']} at Fn {settings['froude_number']:g}",
               "institution": "shipwave project",
               "source": f"shipwave {__version__} thin_ship reference (linear thin-ship theory, numpy)",
               "history": f"{utc_now()} shipwave reference " + " ".join(settings.get("argv", [])),
               "references": "Michell 1898, Phil. Mag. 45; Havelock 1932/1934, Proc. R. Soc. A; Tuck 1989, "
                             "J. Eng. Math. 23; Newman 1977, Marine Hydrodynamics; Doctors & Beck 1987, J. Ship Res. "
                             "31(1); derivation and checks: shipwave/thin_ship, docs/validation.md "
                             "(Thin-ship reference)",
               "comment": "frame: bow (forward perpendicular) at x = 0 on the still water, x downstream, "
                          "y transverse, z up, still water z = 0",
               "froude_number": float(settings["froude_number"]), "length_m": float(settings["length_m"]),
               "gravity_m_s2": float(settings["gravity_m_s2"]), "speed_m_s": float(settings["speed_m_s"]),
               "K0_per_m": float(settings["K0_per_m"]), "band_limit": settings["band_limit"],
               "lambda_min_m": float(settings["lambda_min_m"]) if settings["lambda_min_m"] is not None else -1.0,
               "reference_settings": json.dumps(settings, sort_keys=True, default=float),
               "git_revision": str(git.get("revision")), "git_dirty": str(git.get("dirty")),
               "versions": json.dumps(now.get("versions", {}), sort_keys=True)})
    _write(ds, path, ["eta", "eta_hull"], {"eta": (1, len(y), len(x))})
    return path
