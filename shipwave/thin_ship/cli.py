"""``shipwave reference``: the thin-ship reference of one hull at one Froude number, as one NetCDF file.

    shipwave reference --hull wigley [--beam B --draft T] --fn FN --out FILE.nc
    shipwave reference --hull HULL.h5 [--bow-x X] --fn FN --out FILE.nc
    shipwave reference --scene SHIP_SCENE.yaml [--scene-scale S] --out FILE.nc   (hull, Fn, g, dx, grid from it)
        [--length L] [--gravity g] [--x-range X0 X1] [--y-range Y0 Y1] [--spacing S]
        [--lambda-min LM | --dx DX] [--t-max T] [--profile-epsilon E] [--profile-spacing D]

Michell's Cw, the Kelvin free-wave field eta(time, y, x) and the linear profile along the hull
(:mod:`.netcdf` lists the variables).  Defaults are non-dimensional: L = 1, g = 1, U = Fn sqrt(g L).
Exit codes: 0 written, 2 bad input (one paragraph naming the option and the fix; nothing written).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

#: lambda_min = LAMBDA_MIN_PER_DX * dx.  Why 4: the SPH field is smoothed at least twice by the kernel
#: (the colour-function level set and the SPH interpolation of the flow).  A Wendland C2 kernel with
#: h = 1.33 dx (the scene default) has a per-axis standard deviation sigma = sqrt(4/15) h = 0.69 dx;
#: two passes act like a Gaussian of sigma_2 = 0.97 dx, whose transfer function exp(-kappa^2 sigma_2^2/2)
#: is exp(-(kappa/kappa_c)^2) with kappa_c = sqrt(2)/sigma_2, i.e. lambda_min = 2 pi sigma_2/sqrt(2) = 4.3 dx.
#: Rounded to 4; it also reproduces the band-limited Kelvin cut values of the Alliance-ratio Wigley at
#: dx = L/100 (an independent computation; docs/validation.md, Thin-ship reference).
LAMBDA_MIN_PER_DX = 4.0
#: default window in units of L: half a length ahead of the bow to 2 L behind the stern (x), +-L (y), L/50
DEFAULT_X_RANGE_L = (-0.5, 3.0)
DEFAULT_Y_HALF_L = 1.0
DEFAULT_SPACING_L = 0.02
#: standard (ITTC) Wigley ratios when --beam/--draft are not given
WIGLEY_B_L, WIGLEY_T_L = 0.1, 0.0625


class _Bad(Exception):
    pass


def add_parser(sub):
    p = sub.add_parser("reference", help="thin-ship reference: Michell Cw, Kelvin free-wave field, hull profile (NetCDF)",
                       description="Linear thin-ship theory (Michell 1898, Havelock, Tuck 1989) for a Wigley hull or a "
                                   "hull file of 'shipwave hull', in the scene frame (bow at x = 0, x downstream).")
    p.add_argument("--hull", default=None, help="'wigley' or a hull file written by 'shipwave hull --out FILE.h5'")
    p.add_argument("--fn", type=float, default=None, help="Froude number U/sqrt(g L) (> 0)")
    p.add_argument("--scene", default=None,
                   help="a ship scene file: its hull (a Wigley body), Fn, g, dx (the band limit) and fluid region "
                        "(the grid) are the defaults of the options above (the options win)")
    p.add_argument("--scene-scale", type=float, default=1.0, help="the --scale of the SPH run of --scene (default 1)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="the --set overrides of the SPH run of --scene (repeatable), so the scene loads as the run's")
    p.add_argument("--out", required=True, help="output NetCDF file, e.g. results/reference/wigley_fn0.35.nc")
    p.add_argument("--beam", type=float, default=None, help="Wigley beam B [m] (default 0.1 L)")
    p.add_argument("--draft", type=float, default=None, help="Wigley draft T [m] (default 0.0625 L)")
    p.add_argument("--length", type=float, default=None,
                   help="ship length L [m] (Wigley only; default 1; a hull file's L is its wetted length)")
    p.add_argument("--gravity", type=float, default=None, help="g [m/s^2] (default 1: non-dimensional)")
    p.add_argument("--bow-x", type=float, default=None,
                   help="hull file: x of the bow in the file's frame [m] (default: the foremost wetted point; "
                        "'shipwave hull --wigley' puts midship at 0, so its bow is at -L/2)")
    p.add_argument("--x-range", type=float, nargs=2, metavar=("X0", "X1"), help="grid extent in x [m] (default -0.5 L .. 3 L)")
    p.add_argument("--y-range", type=float, nargs=2, metavar=("Y0", "Y1"), help="grid extent in y [m] (default -L .. L)")
    p.add_argument("--spacing", type=float, default=None, help="grid spacing [m] (default L/50)")
    band = p.add_mutually_exclusive_group()
    band.add_argument("--lambda-min", type=float, default=None,
                      help="band limit: shortest wavelength kept [m]; the field is filtered by exp(-(kappa/kappa_c)^2), "
                           "kappa_c = 2 pi/lambda_min (default: none)")
    band.add_argument("--dx", type=float, default=None,
                      help=f"SPH particle spacing [m]: band limit lambda_min = {LAMBDA_MIN_PER_DX:g} dx")
    p.add_argument("--t-max", type=float, default=None,
                   help="range |tan theta| of the wave integral (default 32 without a band limit, else where the "
                        "filter is e^-16)")
    p.add_argument("--profile-epsilon", type=float, default=None,
                   help="Rayleigh damping of the FFT hull profile [1/m] (default 0.5/L)")
    p.add_argument("--profile-spacing", type=float, default=None,
                   help="FFT grid spacing of the hull profile [m] (default L/100; its stations are the grid columns)")
    p.set_defaults(func=main_args)
    return p


def _positive(name, v, what):
    if v is not None and not (math.isfinite(v) and v > 0):
        raise _Bad(f"--{name} {v:g}: must be a positive number ({what}). Fix: give --{name} > 0.")


def _hull(args):
    from .hulls import ElementHull, WigleyHull

    if args.hull.lower() == "wigley":
        L = 1.0 if args.length is None else args.length
        _positive("length", L, "the ship length in metres")
        B = WIGLEY_B_L * L if args.beam is None else args.beam
        T = WIGLEY_T_L * L if args.draft is None else args.draft
        _positive("beam", B, "the Wigley beam in metres")
        _positive("draft", T, "the Wigley draft in metres")
        if args.bow_x is not None:
            raise _Bad(f"--bow-x {args.bow_x:g}: only for a hull file (the Wigley is built with its bow at x = 0). "
                       "Fix: leave --bow-x out.")
        return WigleyHull(L, B, T)
    for opt in ("beam", "draft", "length"):
        if getattr(args, opt) is not None:
            raise _Bad(f"--{opt} {getattr(args, opt):g}: only for --hull wigley; the hull file {args.hull} fixes its "
                       f"own {opt}. Fix: leave --{opt} out, or make a hull file with other dimensions "
                       "('shipwave hull --wigley --L ... --B ... --T ...').")
    from shipwave.hull.errors import HullError
    from shipwave.hull.io import read_elements

    try:
        el = read_elements(args.hull)
    except HullError as exc:
        raise _Bad(f"--hull: {exc} (or give --hull wigley)") from None
    try:
        return ElementHull(el, bow_x=args.bow_x)
    except ValueError as exc:
        raise _Bad(f"--hull {args.hull}: {exc}. Fix: give a hull that crosses the still water z = "
                   f"{el.attrs.get('waterline_z', 0)} of its file.") from None


def _settings(args, hull):
    _positive("fn", args.fn, "the Froude number U/sqrt(g L)")
    _positive("gravity", args.gravity, "g in m/s^2")
    _positive("spacing", args.spacing, "the grid spacing in metres")
    _positive("lambda-min", args.lambda_min, "the shortest wavelength kept, in metres")
    _positive("dx", args.dx, "the SPH particle spacing in metres")
    _positive("t-max", args.t_max, "the |tan theta| range")
    _positive("profile-epsilon", args.profile_epsilon, "the Rayleigh damping in 1/m")
    _positive("profile-spacing", args.profile_spacing, "the FFT grid spacing in metres")
    for opt in ("x_range", "y_range"):
        v = getattr(args, opt)
        if v is not None and not (math.isfinite(v[0]) and math.isfinite(v[1]) and v[1] > v[0]):
            raise _Bad(f"--{opt.replace('_', '-')} {v[0]:g} {v[1]:g}: the second value must be larger than the first. "
                       f"Fix: give the range in metres as LOW HIGH.")
    out = Path(args.out)
    if not out.parent.is_dir():
        raise _Bad(f"--out {out}: the folder {out.parent} does not exist. Fix: create it first.")
    if out.is_dir():
        raise _Bad(f"--out {out}: is a folder. Fix: give a file name, e.g. {out / 'reference.nc'}.")


def _from_scene(args):
    """Fill the options not given from a ship scene (``--scene``): the first Wigley body (its bow at x = 0 of the
    scene frame), Fn = U/sqrt(g L) of the inflow, g, the SPH dx at ``--scene-scale`` and the fluid region
    (x from the inlet to the outlet, y mirrored to the full width, the spacing of the scene's maps)."""
    from shipwave.config import SceneError, load_scene, parse_override

    try:
        cfg = load_scene(args.scene, scale=args.scene_scale, overrides=dict(parse_override(s) for s in args.set))
    except SceneError as exc:
        raise _Bad(f"--scene: {exc}") from None
    wig = [b for b in cfg.bodies if b.kind == "wigley"]
    if not wig or cfg.open_boundaries is None:
        raise _Bad(f"--scene {args.scene}: not a ship scene (a Wigley body in an open channel). Fix: give --hull and "
                   "--fn instead.")
    b = wig[0]
    L, pos = float(b.param("length", 1.0)), b.param("position", (0.0, 0.0, 0.0))
    if abs(pos[0] - 0.5 * L) > 1e-9 * L or abs(pos[2] - cfg.still_water_level) > 1e-9 * L:
        raise _Bad(f"--scene {args.scene}: the hull {b.name} is not in the ship frame (bow at x = 0 on the still "
                   "water). Fix: place it at position [L/2, 0, still-water level], or give --hull and --fn.")
    g = cfg.physics.g
    defaults = {"hull": "wigley", "length": L, "beam": float(b.param("beam", 0.186)),
                "draft": float(b.param("draft", 0.063)), "gravity": g,
                "fn": cfg.open_boundaries.velocity / math.sqrt(g * L), "dx": cfg.numerics.dx,
                "x_range": (cfg.open_boundaries.inflow_position, cfg.open_boundaries.outflow_position),
                "y_range": (-cfg.domain.max[1], cfg.domain.max[1]),
                "spacing": cfg.extract.spacing or cfg.numerics.dx}
    for k, v in defaults.items():
        if getattr(args, k) is None:
            setattr(args, k, v)
    if args.lambda_min is not None:
        args.dx = None


def main_args(args) -> int:
    import numpy as np

    from .kelvin import free_wave_grid
    from .michell import michell_resistance
    from .netcdf import write_reference
    from .profile import hull_profile

    try:
        if args.scene is not None:
            _from_scene(args)
        args.gravity = 1.0 if args.gravity is None else args.gravity
        if args.hull is None or args.fn is None:
            raise _Bad("--hull and --fn are needed (or --scene SCENE). Fix: e.g. --hull wigley --fn 0.316, or "
                       "--scene config/cases/wigley_fn0.316.yaml.")
        hull = _hull(args)
        _settings(args, hull)
    except _Bad as exc:
        print(f"shipwave reference: {exc}", file=sys.stderr)
        return 2
    L, g, fn = hull.L, args.gravity, args.fn
    h = DEFAULT_SPACING_L * L if args.spacing is None else args.spacing
    x0, x1 = (DEFAULT_X_RANGE_L[0] * L, DEFAULT_X_RANGE_L[1] * L) if args.x_range is None else args.x_range
    y0, y1 = (-DEFAULT_Y_HALF_L * L, DEFAULT_Y_HALF_L * L) if args.y_range is None else args.y_range
    x = x0 + h * np.arange(int(math.floor((x1 - x0) / h + 1e-9)) + 1)
    y = y0 + h * np.arange(int(math.floor((y1 - y0) / h + 1e-9)) + 1)
    lam_min = args.lambda_min if args.dx is None else LAMBDA_MIN_PER_DX * args.dx
    mi = michell_resistance(hull, fn, gravity=g)
    eta, info = free_wave_grid(hull, fn, x, y, gravity=g, lambda_min=lam_min, t_max=args.t_max)
    xs, ys, eh, pinfo = hull_profile(hull, fn, gravity=g, epsilon=args.profile_epsilon, spacing=args.profile_spacing)
    band = ("none" if lam_min is None else
            f"exp(-(kappa/kappa_c)^2), kappa = K0 sec^2 theta, kappa_c = 2 pi/lambda_min, lambda_min = {lam_min:g} m"
            + (f" = {LAMBDA_MIN_PER_DX:g} dx, dx = {args.dx:g} m" if args.dx is not None else ""))
    settings = {"hull": hull.kind if hull.kind != "wigley" else "wigley", **hull.describe(),
                "froude_number": fn, "length_m": L, "gravity_m_s2": g, "speed_m_s": mi.U, "K0_per_m": mi.K0,
                "band_limit": band, "lambda_min_m": lam_min, "sph_dx_m": args.dx,
                "lambda_min_per_dx": LAMBDA_MIN_PER_DX if args.dx is not None else None,
                "grid_spacing_m": h, "x_range_m": [float(x[0]), float(x[-1])], "y_range_m": [float(y[0]), float(y[-1])],
                "kelvin_t_max": info["t_max"], "kelvin_n_t": info["n_t"], "kelvin_points_per_period": info["points_per_period"],
                "michell_lambda_max": mi.lambda_max, "michell_tail_fraction": mi.tail_fraction,
                "profile_epsilon_per_m": pinfo["epsilon"], "profile_spacing_m": pinfo["spacing"],
                "profile_box_m": list(pinfo["box"]), "argv": sys.argv[1:]}
    write_reference(args.out, x, y, eta, (xs, ys, eh), mi, settings)
    print(f"shipwave reference: {settings['hull']} L {L:g} m, Fn {fn:g} (U {mi.U:.4g} m/s): 10^3 Cw = {1e3 * mi.Cw:.4f} "
          f"(S {mi.wetted_surface:.6g} m^2); Kelvin field {len(x)} x {len(y)} (band limit: "
          f"{'none' if lam_min is None else f'lambda_min {lam_min:g} m'}); hull profile {len(xs)} stations -> {args.out}")
    return 0
