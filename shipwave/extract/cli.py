"""``shipwave extract RUN_DIR --out DIR``: the free-surface products of one run (see :mod:`.netcdf`).

Exit codes: 0 done, 2 bad input (the message names the file or option and the fix).
"""
import sys
from pathlib import Path


def add_parser(sub):
    p = sub.add_parser("extract", help="free-surface elevation (grid, time mean, probes, cuts) as CF NetCDF",
                       description="Colour-function level set eta(x, y, t) from the particle snapshots of a run.")
    p.add_argument("run_dir", help="folder written by 'shipwave run --out DIR'")
    p.add_argument("--out", required=True, help="output folder for eta_grid.nc, eta_mean.nc, eta_cuts.nc, eta_probes.nc")
    p.add_argument("--spacing", type=float, default=None, help="grid spacing [m] (default: the run's dx)")
    p.add_argument("--x-range", type=float, nargs=2, metavar=("X0", "X1"), help="grid extent in x [m] (default: domain)")
    p.add_argument("--y-range", type=float, nargs=2, metavar=("Y0", "Y1"), help="grid extent in y [m] (default: domain)")
    p.add_argument("--z-range", type=float, nargs=2, metavar=("Z0", "Z1"),
                   help="vertical march range [m]: from below the deepest trough to above the highest crest "
                        "(default: domain)")
    p.add_argument("--probe", action="append", default=[], metavar="NAME=X,Y",
                   help="wave probe (repeatable), e.g. --probe H1=0.496,0.5 (default: one at the domain centre)")
    p.add_argument("--cut", action="append", type=float, default=[], metavar="Y",
                   help="longitudinal cut at this y [m] (repeatable; default: mid-domain)")
    p.add_argument("--average", type=float, nargs=2, metavar=("T0", "T1"),
                   help="time window of the mean [s] (default: second half of the run)")
    p.add_argument("--threads", type=int, default=None, help="numba threads (default: all cores)")
    p.set_defaults(func=main_args)
    return p


def _bad(msg):
    print(f"shipwave extract: {msg}", file=sys.stderr)
    return 2


def _probe(text):
    name, sep, xy = text.partition("=")
    parts = xy.split(",")
    if not sep or not name or len(parts) != 2:
        raise ValueError(text)
    return (name.strip(), float(parts[0]), float(parts[1]))


def main_args(args) -> int:
    from .netcdf import write_products
    from .run_data import RunDataError, load_run
    from .surface import ExtractSpec, extract

    if args.threads is not None:
        from shipwave.runner import set_threads

        set_threads(args.threads)
    try:
        probes = [_probe(p) for p in args.probe]
    except ValueError as exc:
        return _bad(f"--probe {exc}: expected NAME=X,Y in metres, e.g. --probe H1=0.496,0.5.")
    names = [p[0] for p in probes]
    if len(set(names)) != len(names):
        return _bad(f"--probe: names must be unique, got {names}. Fix: give each probe its own name.")
    for opt in ("x_range", "y_range", "z_range", "average"):
        v = getattr(args, opt)
        if v is not None and not v[1] > v[0]:
            return _bad(f"--{opt.replace('_', '-')} {v[0]} {v[1]}: the second value must be larger than the first.")
    if args.spacing is not None and not args.spacing > 0:
        return _bad(f"--spacing {args.spacing}: must be > 0 (metres).")
    try:
        run = load_run(args.run_dir)
    except RunDataError as exc:
        return _bad(str(exc))
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        return _bad(f"--out {out}: exists and is not a folder. Fix: give a folder for the NetCDF files.")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # e.g. under a regular file, on a read-only or virtual file system (/proc)
        return _bad(f"--out {out}: the folder cannot be created ({exc.strerror or exc}). Fix: give an output "
                    "folder on a writable disk, e.g. --out results/extract.")
    spec = ExtractSpec(args.spacing, args.x_range, args.y_range, args.z_range, probes, list(args.cut), args.average)
    t0, t1 = spec.resolve(run).average
    if t0 > run.snapshots[-1][0] + 1e-12:
        return _bad(f"{run.path}: the time-mean window [{t0:g}, {t1:g}] s (--average, or the scene's "
                    f"extract.mean_window) starts after the last snapshot, t = {run.snapshots[-1][0]:g} s. Fix: give "
                    "--average T0 T1 inside the run.")
    prod = extract(run, spec)
    s = prod.spec
    settings = {"spacing_m": s.spacing, "x_range_m": s.x_range, "y_range_m": s.y_range, "z_range_m": s.z_range,
                "probes": [list(p) for p in s.probes], "cuts_y_m": s.cuts, "mean_window_s": list(prod.mean_window),
                "method": "colour function C = sum V_j W(x - r_j), highest C = 0.5 crossing, march step dx/2",
                "overturning_columns_per_snapshot": prod.overturning_columns.tolist()}
    try:
        paths = write_products(prod, run, out, settings)
    except OSError as exc:  # a full disk: every product is written atomically, so no partial file is left
        return _bad(f"--out {out}: writing the products failed ({exc.strerror or exc}); no partial file was left. "
                    "Fix: free disk space, or give --out on a disk with room.")
    from .resistance import wave_resistance, write_resistance

    for rec in wave_resistance(run, prod.mean_window):  # ship runs: Cw of each hull from diagnostics.csv
        paths[f"resistance_{rec['body']}"] = write_resistance(rec, run, out / f"wave_resistance_{rec['body']}.nc",
                                                              settings)
    import numpy as np

    n_nan = int(np.isnan(prod.eta).sum())
    print(f"shipwave extract: {len(prod.time)} snapshots, grid {prod.eta.shape[2]} x {prod.eta.shape[1]} "
          f"({n_nan} dry or unresolved cells), {len(prod.probe_names)} probes, {len(prod.cut_y)} cuts, mean over "
          f"t = {prod.mean_window[0]:g}..{prod.mean_window[1]:g} s -> {', '.join(str(p) for p in paths.values())}")
    return 0
