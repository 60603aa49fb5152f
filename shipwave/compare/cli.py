"""``shipwave compare KIND ... --out DIR``: metrics.json and figures of one comparison.

Kinds: ``series`` (probe time series against mapped experimental gauges),
``cut`` (longitudinal wave cut), ``field`` (elevation map, contour panels),
``front`` (dam-break surge front, Martin & Moyce 1952), ``hydrostatic``
(still-water tank against rho0 g H), ``jet`` (Break1/Break2 plunging jet and
mass balance against the seed's Table I), ``hull-profile`` (wave profile along
a hull against the Wigley experiments), ``resistance`` (Cw against the Wigley
resistance tests and Michell), ``wave-pattern`` (Kelvin angle, transverse
wavelength, map correlation and upstream noise against the thin-ship map; ship
frame: bow at x = 0).  Exit codes: 0 done, 2 bad input.
"""
import json
import sys
from pathlib import Path


def add_parser(sub):
    p = sub.add_parser("compare", help="compare a simulated product with reference data (metrics JSON + figures)",
                       description=__doc__.split("\n\n")[0])
    ks = p.add_subparsers(dest="kind", required=True)

    def common(q):
        q.add_argument("--out", required=True, help="output folder (metrics.json, figures)")
        q.add_argument("--case", default=None, help="case name for titles and tables (default: from the inputs)")
        q.add_argument("--target", action="append", default=[], metavar="METRIC=VALUE",
                       help="pass threshold on |value| of a summary metric (repeatable)")
        q.set_defaults(func=main_args)

    s = ks.add_parser("series", help="probe time series against experimental gauges (matched by position)")
    s.add_argument("--sim", required=True, help="probes.csv (time_s,<probe>_<quantity>_<unit>,...) or eta_probes.nc")
    s.add_argument("--mapping", required=True, help="column mapping YAML, e.g. config/reference/spheric_test2.yaml")
    s.add_argument("--run-json", default=None, help="run.json of the run (probe positions from its scene)")
    common(s)
    c = ks.add_parser("cut", help="longitudinal wave cut against a reference table (x, eta)")
    c.add_argument("--sim", required=True, help="eta_cuts.nc")
    c.add_argument("--reference", required=True, help="table with a header line and columns x [m], eta [m]")
    c.add_argument("--y", type=float, required=True, help="y of the cut [m] (the nearest simulated cut is used)")
    c.add_argument("--time", type=float, default=None, help="simulated time [s] (default: last snapshot)")
    c.add_argument("--format", default="csv", choices=["csv", "whitespace", "csv_decimal_comma"])
    common(c)
    f = ks.add_parser("field", help="elevation map against a gridded (NetCDF) or scattered (x, y, eta) reference")
    f.add_argument("--sim", required=True, help="eta_mean.nc or eta_grid.nc")
    f.add_argument("--reference", required=True, help="NetCDF with eta(y, x) or a table x, y, eta [m]")
    f.add_argument("--time", type=float, default=None, help="simulated time [s] (default: last record)")
    f.add_argument("--format", default="csv", choices=["csv", "whitespace", "csv_decimal_comma"])
    common(f)
    fr = ks.add_parser("front", help="dam-break surge front against Martin & Moyce (1952)")
    fr.add_argument("--run", required=True, help="run folder")
    fr.add_argument("--column-width", type=float, required=True, help="water column width a [m]")
    fr.add_argument("--z-max", type=float, default=None,
                    help="leave out points with Z_exp > z_max (far wall; default shipwave.dam_break.Z_MAX = 5)")
    common(fr)
    h = ks.add_parser("hydrostatic", help="still-water tank: bottom pressure vs rho0 g H, surface drift")
    h.add_argument("--run", required=True, help="run folder")
    h.add_argument("--depth", type=float, required=True, help="still-water depth H [m]")
    h.add_argument("--eta-mean", default=None, help="eta_mean.nc of the run (level-set surface against H)")
    common(h)
    j = ks.add_parser("jet", help="Break1/Break2: plunging-jet height, crest and mass balance (seed Table I)")
    j.add_argument("--run", required=True, help="run folder of an open-channel run with the ruled wall")
    j.add_argument("--window", type=float, nargs=2, default=None, metavar=("T0", "T1"),
                   help="time window of the mass balance [s] (default: t > 4 s to the end)")
    common(j)
    hp = ks.add_parser("hull-profile", help="wave profile along a hull against the Wigley experiments (U. Tokyo, SRI)")
    hp.add_argument("--sim", required=True, help="eta_hull.nc of shipwave extract (eta_mean_<body>(x_<body>))")
    hp.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L) (selects the experiment)")
    hp.add_argument("--body", default=None, help="body name in eta_hull.nc (default: the only one)")
    hp.add_argument("--length", type=float, default=None, help="ship length L [m] (default: from the run's scene)")
    hp.add_argument("--gravity", type=float, default=None, help="g [m/s^2] (default: from the run's scene)")
    hp.add_argument("--bow-x", type=float, default=None,
                    help="x of the bow in the scene frame [m] (default: from the scene's Wigley body, else 0)")
    hp.add_argument("--reference", default=None,
                    help="profile table instead of the packaged one: '%%x,Curve1[,Curve2]', x/L with the bow at -0.5, "
                         "2 g zeta/U^2")
    common(hp)
    rs = ks.add_parser("resistance", help="wave resistance Cw against the Wigley resistance tests and Michell")
    rs.add_argument("--sim", required=True, help="wave_resistance.nc of the run (cw_pressure_mean, cw_reaction_mean)")
    rs.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L)")
    rs.add_argument("--michell", default=None, help="thin-ship reference file of 'shipwave reference' (Michell Cw)")
    common(rs)
    wp = ks.add_parser("wave-pattern", help="time-mean map against the thin-ship map: Kelvin angle, lambda_T, "
                                            "correlation, upstream noise, contour map (seed Fig. 13)")
    wp.add_argument("--sim", required=True, help="eta_mean_full.nc (or eta_mean.nc) of shipwave extract")
    wp.add_argument("--reference", required=True, help="thin-ship reference map of 'shipwave reference --out FILE.nc'")
    wp.add_argument("--fn", type=float, required=True, help="Froude number U/sqrt(g L)")
    wp.add_argument("--x-window", type=float, nargs=2, default=None, metavar=("X0", "X1"),
                    help="x range analysed [m] (default: the bow to the steady-region limit of the run)")
    wp.add_argument("--y-window", type=float, nargs=2, default=None, metavar=("Y0", "Y1"),
                    help="|y| range of the cuts of the Kelvin-angle fit [m] (default: away from the hull, inside "
                         "the x window)")
    wp.add_argument("--length", type=float, default=None, help="ship length L [m] (default: from the reference file)")
    wp.add_argument("--gravity", type=float, default=None, help="g [m/s^2] (default: from the files)")
    wp.add_argument("--upstream-margin", type=float, default=None,
                    help="upstream noise over x <= -margin [m] (default 0.1 L)")
    common(wp)
    return p


def _targets(items):
    out = {}
    for it in items:
        k, sep, v = it.partition("=")
        out[k.strip()] = float(v)
        if not sep:
            raise ValueError(it)
    return out


def _case_name(run):
    """Scene name from a run folder or run.json (None if there is none)."""
    if run is None:
        return None
    p = Path(run) / "run.json" if Path(run).is_dir() else Path(run)
    try:
        return json.loads(p.read_text())["scene"]["name"]
    except (OSError, ValueError, KeyError):
        return None


def main_args(args) -> int:
    from .kinds import (compare_cut, compare_field, compare_front, compare_hull_profile, compare_hydrostatic,
                        compare_jet, compare_resistance, compare_series, compare_wave_pattern)
    from .reference import ReferenceError, load_mapping

    try:
        targets = _targets(args.target)
    except ValueError as exc:
        print(f"shipwave compare: --target {exc}: expected METRIC=VALUE, e.g. --target rms_Z=0.6.", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for opt in ("sim", "run", "reference", "michell"):
        v = getattr(args, opt, None)
        if v is not None and not Path(v).exists():
            print(f"shipwave compare: --{opt} {v}: not found. Fix: give the product of the earlier stage "
                  "(shipwave run / shipwave extract) or the reference file.", file=sys.stderr)
            return 2
    case = args.case or _case_name(getattr(args, "run", None) or getattr(args, "run_json", None))
    try:
        if args.kind == "series":
            doc = compare_series(args.sim, load_mapping(args.mapping), out, case, args.run_json, targets)
        elif args.kind == "cut":
            doc = compare_cut(args.sim, args.reference, args.y, out, case, args.time, args.format, targets)
        elif args.kind == "field":
            doc = compare_field(args.sim, args.reference, out, case, args.time, args.format, targets)
        elif args.kind == "front":
            doc = compare_front(args.run, args.column_width, out, case, args.z_max, targets)
        elif args.kind == "jet":
            doc = compare_jet(args.run, out, case, args.window, targets)
        elif args.kind == "hull-profile":
            doc = compare_hull_profile(args.sim, args.fn, out, case, args.body, args.length, args.gravity,
                                       args.reference, args.bow_x, targets)
        elif args.kind == "resistance":
            doc = compare_resistance(args.sim, args.fn, out, case, args.michell, targets)
        elif args.kind == "wave-pattern":
            doc = compare_wave_pattern(args.sim, args.reference, args.fn, out, case, args.x_window, args.y_window,
                                       args.length, args.gravity, args.upstream_margin, targets)
        else:
            doc = compare_hydrostatic(args.run, args.depth, out, case, args.eta_mean, targets)
    except (ReferenceError, ValueError, KeyError) as exc:
        print(f"shipwave compare {args.kind}: {exc}", file=sys.stderr)
        return 2
    from solver.io import write_json_atomic

    write_json_atomic(out / "metrics.json", doc)
    rows = "; ".join(f"{r['metric']} = " + ("n/a" if r["value"] is None else f"{r['value']:.4g} {r['unit']}")
                     + (f" (target {r['target']:g})" if r["target"] is not None else "") for r in doc["summary"])
    print(f"shipwave compare {args.kind}: {case}: {rows} -> {out / 'metrics.json'}")
    return 0
