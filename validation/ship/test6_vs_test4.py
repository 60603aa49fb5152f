"""Test6 against Test4 (seed section V.B, its Figs. 15-16): the two-band pattern against the one-resolution
pattern at the same coarse spacing, and what the band costs.

Usage (from the repository root; both runs done, e.g. by the Table III campaign at scale 8):

    python validation/ship/test6_vs_test4.py --test4 results/test4/8/run --test6 results/test6/8/run \\
        --out results/validation/ship/test6_vs_test4 --json validation/ship/test6_vs_test4.json

Both runs' time-mean elevation over the same window (``--average``, default t sqrt(g/L) = 3-4: Test6 ends at
4) on one grid (``--spacing``, default Test4's dx; ``shipwave extract``), and

* the RMS of their difference over the wave-pattern window (``--x-window``, ``--y-window``: Test4's, where
  its steady pattern lies) and over the whole map outside the hull, relative to the largest |eta| of Test4
  there (the acceptance: <= 10 %);
* particles, pair evaluations (run.json's ``pair_interactions``: both passes) and wall time of each, and
  the pair evaluations an all-fine domain would make: the fluid volume in fine cells times Test4's pairs
  per particle and evaluation (h/dx = 1.33 in both; Test4's coarser lattice has relatively more surface
  particles with fewer neighbours, so the estimate is low and the saving it gives conservative), over as
  many evaluations as Test6 made (the acceptance: >= 2.5 x fewer);
* from Test6's last checkpoint, the particles per band and the coarse particles within 2h of the free
  surface (solver.multi_resolution, the hull filled for the indicator and the buffers as neighbours).

The Kelvin angle and transverse wavelength of each come from ``validation/ship/run.py`` (docs/validation.md).
"""
import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run import shipwave_command  # noqa: E402  (validation/ is not a package; validation/ship/run.py)

ROOT = Path(__file__).resolve().parents[2]


def mean_map(run_dir, out, window, spacing):
    """The time-mean elevation of a run on the grid of ``spacing`` [m]: ``(x, y, eta)`` (eta NaN where no
    surface, e.g. inside the hull)."""
    import xarray as xr

    shipwave_command(["extract", run_dir, "--out", out, "--average", *window, "--spacing", spacing])
    with xr.open_dataset(Path(out) / "eta_mean.nc") as ds:
        return ds["x"].values, ds["y"].values, np.asarray(ds["eta"].values[0], dtype=float)


def difference(x, y, a, b, x_window=None, y_window=None):
    """RMS of ``b - a`` over the cells where both are finite (within the windows [m] when given), relative to
    the largest |a| there; ``(rms / max, rms, max, cells)``."""
    X, Y = np.meshgrid(x, y)
    sel = np.isfinite(a) & np.isfinite(b)
    if x_window is not None:
        sel &= (X >= x_window[0]) & (X <= x_window[1])
    if y_window is not None:
        sel &= (Y >= y_window[0]) & (Y <= y_window[1])
    rms = float(np.sqrt(np.mean((b[sel] - a[sel]) ** 2)))
    top = float(np.abs(a[sel]).max())
    return rms / top, rms, top, int(sel.sum())


def band_state(run_dir):
    """Particles per band and coarse particles within 2h of the free surface at Test6's last checkpoint (the
    scene reloaded as the run loaded it, shipwave.restart)."""
    from shipwave.restart import load_restart
    from shipwave.scenes import build_scene
    from solver import Simulation

    cfg, checkpoint, _ = load_restart(run_dir, warn=lambda m: None)
    sim = Simulation(build_scene(cfg), t_end=cfg.run.t_end, progress_interval_s=0)
    sim.resume_from(checkpoint)
    return {"time": checkpoint[0], **sim.boundary("multi_resolution").measure(sim)}


def run_numbers(run_dir):
    rec = json.loads((Path(run_dir) / "run.json").read_text())
    out = {k: rec.get(k) for k in ("n_particles", "steps", "rhs_evaluations", "pair_interactions", "wall_time_s")}
    mr = rec.get("multi_resolution")
    if mr:
        out["particles_per_band_initial"] = mr["particles_per_band"]
        out["pair_evaluations_run_total"] = mr["pair_evaluations_run_total"]
        out["band_depth"] = mr["band_depth"]
    out["cpu"] = rec.get("provenance", {}).get("cpu")
    return out, rec


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--test4", required=True, help="Test4's run folder")
    ap.add_argument("--test6", required=True, help="Test6's run folder")
    ap.add_argument("--out", required=True)
    ap.add_argument("--json", default=None, help="also write the metrics here")
    ap.add_argument("--average", type=float, nargs=2, default=[3.0, 4.0])
    ap.add_argument("--spacing", type=float, default=None, help="map spacing [m] (default: Test4's dx)")
    ap.add_argument("--x-window", type=float, nargs=2, default=[0.0, 0.95])
    ap.add_argument("--y-window", type=float, nargs=2, default=[0.12, 0.5])
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    n4, rec4 = run_numbers(args.test4)
    n6, rec6 = run_numbers(args.test6)
    dx4 = float(rec4["scene_config"]["numerics"]["dx"])
    dx6 = float(rec6["scene_config"]["numerics"]["dx"])
    spacing = args.spacing or dx4
    x, y, eta4 = mean_map(args.test4, out / "test4_extract", args.average, spacing)
    x6, y6, eta6 = mean_map(args.test6, out / "test6_extract", args.average, spacing)
    if x.shape != x6.shape or y.shape != y6.shape or np.abs(x - x6).max() > 1e-9 or np.abs(y - y6).max() > 1e-9:
        raise SystemExit("validation/ship: the two runs' maps are not on one grid (different domains?)")
    win = difference(x, y, eta4, eta6, args.x_window, args.y_window)
    full = difference(x, y, eta4, eta6, (rec4["scene_config"]["open_boundaries"]["inflow"]["position"], x.max()))
    # the all-fine domain: Test6's fluid volume in fine cells, at Test4's pairs per particle and evaluation
    ppb = n6["particles_per_band_initial"]
    coarse_cells = float(np.prod(rec6["multi_resolution"]["coarse_spacing"][0]))
    n_all_fine = ppb["fine"] + ppb["coarse"] * coarse_cells / dx6**3
    pairs_per_particle4 = n4["pair_interactions"] / (2 * n4["rhs_evaluations"] * n4["n_particles"])
    all_fine_pairs = 2 * n6["rhs_evaluations"] * n_all_fine * pairs_per_particle4
    metrics = {
        "command": "python validation/ship/test6_vs_test4.py " + " ".join(argv or sys.argv[1:]),
        "average": args.average, "spacing_m": spacing, "x_window": args.x_window, "y_window": args.y_window,
        "mean_eta_difference_rms_over_max_window": win[0], "mean_eta_difference_rms_window": win[1],
        "test4_max_abs_eta_window": win[2], "cells_window": win[3],
        "mean_eta_difference_rms_over_max_map": full[0], "mean_eta_difference_rms_map": full[1],
        "test4_max_abs_eta_map": full[2], "cells_map": full[3],
        "test4": n4, "test6": n6,
        "test6_band_state_last_checkpoint": band_state(args.test6),
        "all_fine": {"particles": n_all_fine, "pairs_per_particle_per_pass_test4": pairs_per_particle4,
                     "pair_evaluations": all_fine_pairs,
                     "over_test6_pair_evaluations": all_fine_pairs / n6["pair_interactions"]},
        "test6_over_test4": {"particles": n6["n_particles"] / n4["n_particles"],
                             "pair_evaluations": n6["pair_interactions"] / n4["pair_interactions"],
                             "wall_time": n6["wall_time_s"] / n4["wall_time_s"]},
    }
    text = json.dumps(metrics, indent=2)
    (out / "metrics.json").write_text(text)
    if args.json:
        Path(args.json).write_text(text)
    print(f"mean eta difference RMS / max |eta4|: window {win[0]:.3f}, whole map {full[0]:.3f}")
    print(f"pair evaluations: Test6 {n6['pair_interactions']:.3g}, Test4 {n4['pair_interactions']:.3g}, "
          f"all-fine {all_fine_pairs:.3g} ({all_fine_pairs / n6['pair_interactions']:.2f} x Test6's)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
