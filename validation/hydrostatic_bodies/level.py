"""Pressure-fit water level far from a body, per snapshot of a run.

    python validation/hydrostatic_bodies/level.py RUN_DIR --design-level 0.126 [--x-centre 0.63] [--x-clear 0.56]

The level is where a straight-line fit of p(z) over the particles with |x - x_centre| > x_clear and
p > 0.2 rho0 g (design level - bottom) reaches zero: the hydrostatic free surface the pressures say,
independent of where the top particles sit.  Prints one line per snapshot and the mean after t = 0
(docs/validation.md, Wigley section: a level below the design waterline takes displacement off a
surface-piercing hull, waterplane area x offset).
"""
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def fitted_level(x, p, x_centre, x_clear, p_min):
    """Zero of the least-squares line p(z) over the far particles with p > p_min [m]."""
    far = (np.abs(x[:, 0] - x_centre) > x_clear) & (p > p_min)
    if far.sum() < 10:
        raise ValueError(f"only {int(far.sum())} particles beyond x_clear with p > {p_min:g} Pa: lower --x-clear")
    slope, intercept = np.polyfit(x[far, 2], p[far], 1)
    return -intercept / slope


def main(argv=None):
    from _cli import run_parser  # the sibling module (this folder is on sys.path when run as a script)

    ap = run_parser(__doc__)
    ap.add_argument("--bottom", type=float, default=0.0, help="tank floor [m]")
    ap.add_argument("--x-centre", type=float, default=0.63, help="body centre along x [m]")
    ap.add_argument("--x-clear", type=float, default=0.56, help="particles farther than this in x from the centre [m]")
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from solver.io import read_snapshot

    files = sorted(args.run_dir.glob("**/*.h5"))
    if not files:
        print(f"level.py: no snapshot (*.h5) under {args.run_dir}: give the run's --out folder", file=sys.stderr)
        return 2
    p_min = 0.2 * args.rho0 * args.g * (args.design_level - args.bottom)
    levels = []
    for f in files:
        s = read_snapshot(f)
        lvl = fitted_level(s["position"], s["pressure"], args.x_centre, args.x_clear, p_min)
        levels.append(lvl)
        print(f"t = {float(s['time']):.3f} s  level {lvl:.4f} m  ({1e3 * (lvl - args.design_level):+.2f} mm)")
    if len(levels) > 1:
        later = np.array(levels[1:]) - args.design_level
        print(f"after t = 0: mean {1e3 * later.mean():+.2f} mm (range {1e3 * later.min():+.2f} to {1e3 * later.max():+.2f} mm)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
