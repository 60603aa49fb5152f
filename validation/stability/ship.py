"""Stability of the ship scene on stiff and extreme settings: the standard Wigley in the uniform stream.

    python validation/stability/ship.py --out results/validation/stability/ship \\
        --json validation/stability/ship_metrics.json [--threads 1]

``config/cases/wigley_fn0.316.yaml`` at ``--scale 4`` (D/dx = 1.5, 4 852 particles, packed hull, ramp
1.6) to t sqrt(g/L) = 4, one setting pushed at a time: the Froude number 0.2 to 0.6 (inflow speed and
the reference speed of c0 together), c0 at 5 and 20 times the reference speed, alpha 0 and 0.05, no
density diffusion, CFL 1.0 and the schema's limit 3.2.  Each row ends completed or with the blow-up
guard's cause and step; recorded: the largest density deviation, the hull's x-force mean over
t sqrt(g/L) = 3-4 as Cw = F_x/(rho0 U^2 S / 2) with S the hull stage's wetted surface (half hull, half
force), mass flux out/in over the same window, steps and wall time.
"""
import json
import sys
import time
import warnings
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from envelope import ROOT, Metrics, parse_args  # noqa: E402  (validation/ is not a package)

SCENE = ROOT / "config" / "cases" / "wigley_fn0.316.yaml"
SCALE = 4.0
T_END = 4.0
WINDOW = (3.0, 4.0)


def _fn(fn):
    return {"open_boundaries.inflow.velocity": fn, "physics.u_max": fn}


CASES = {
    "reference (Fn 0.316, c0 = 10 U_ref, alpha 0.01, delta 0.1, CFL 1.5)": {},
    "Fn 0.2": _fn(0.2),
    "Fn 0.45": _fn(0.45),
    "Fn 0.6": _fn(0.6),
    "c0 = 5 U_ref": {"physics.c0_factor": 5.0},
    "c0 = 20 U_ref": {"physics.c0_factor": 20.0},
    "alpha = 0": {"numerics.alpha": 0.0},
    "alpha = 0.05": {"numerics.alpha": 0.05},
    "delta = 0 (no density diffusion)": {"numerics.density_diffusion": "none"},
    "CFL 1.0": {"numerics.cfl": 1.0},
    "CFL 3.2 (the schema's limit)": {"numerics.cfl": 3.2},
}


def run_case(name, over, out, threads):
    import shipwave
    from solver.io import read_diagnostics

    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        rec = shipwave.run(SCENE, out=out, scale=SCALE, t_end=T_END, threads=threads, overrides=over)
    wall = time.perf_counter() - t0
    d = read_diagnostics(out / "diagnostics.csv")
    bodies = json.loads((out / "run.json").read_text())
    w = (d["time"] >= WINDOW[0]) & (d["time"] <= WINDOW[1])
    row = {"setting": name, "overrides": over, "status": rec["status"], "error": rec["error"],
           "steps": rec["steps"], "time_reached": rec["time_reached"], "wall_time_s": wall,
           "c0": bodies["scene"]["c0"], "max_density_deviation": float(np.max(d["max_density_deviation"])),
           "gradient_fallbacks_max": int(np.max(d["gradient_fallbacks"])),
           "wall_corrections_end": int(d["wall_corrections"][-1])}
    if rec["status"] == "completed" and w.sum() >= 2:  # Cw as shipwave extract computes it
        from shipwave.extract.resistance import wave_resistance
        from shipwave.extract.run_data import load_run

        (res,) = wave_resistance(load_run(out), WINDOW)
        row["cw_pressure_window"] = res["cw_pressure_mean"]
        row["cw_reaction_window"] = res["cw_reaction_mean"]
        row["mass_flux_out_over_in"] = float(np.mean(d["mass_flux_out"][w]) / np.mean(d["mass_flux_in"][w]))
    return row


def main(argv=None):
    args = parse_args(__doc__, "results/validation/stability/ship", argv,
                      extra=lambda ap: ap.add_argument("--threads", type=int, default=None))
    metrics = Metrics(args, __file__, scene=str(SCENE.relative_to(ROOT)), names=CASES, scale=SCALE, t_end=T_END,
                      window=WINDOW)
    for i, (name, over) in enumerate(metrics.selected(CASES)):
        row = run_case(name, over, Path(args.out) / f"case{i:02d}", args.threads)
        metrics.add(name, row, json.dumps({k: row[k] for k in ("setting", "status", "steps", "max_density_deviation")}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
