"""Ship-wave validation: one ship case at one scale through run -> extract -> reference -> compare, and
the checks of a hull in a stream, into one ``metrics.json``.

Usage (from the repository root):

    python validation/ship/run.py --case config/cases/wigley_fn0.316.yaml --scale 2 --out results/validation/ship/wigley_fn0316_s2
    python validation/ship/run.py --case ... --scale 2 --run-dir DIR --out ...     # an existing run of that scene

Products in ``--out``: ``run/`` (the solver run, unless --run-dir), ``extract/`` (eta maps, hull profile,
Cw), ``reference/michell.nc`` (the thin-ship field of the same hull, band-limited to the run's dx),
``compare/<kind>/`` (metrics and figures of shipwave compare hull-profile / resistance / wave-pattern) and
``metrics.json``: the comparisons' summaries plus

* mass flux out/in over the time-mean window (least-squares slopes of the cumulative masses),
* the largest number of fluid particles inside the hull at any snapshot (winding number > 0.5),
* the start-up transient: the pressure x-force on the hull, mean and spread in each unit of t sqrt(g/L),
* the run's particles, D/dx, steps, wall time, core-hours and the CPU model.

The committed copy of each case's ``metrics.json`` is ``validation/ship/<name>.json`` (docs/validation.md
quotes it).
"""
import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from solver.io.run_record import cpu_model

ROOT = Path(__file__).resolve().parents[2]


def shipwave_command(argv):
    """Run ``shipwave ARGV`` in this process (the library behind the CLI); stop the script if it fails."""
    from shipwave.cli import main

    code = main([str(a) for a in argv])
    if code != 0:
        raise SystemExit(f"validation/ship: shipwave {' '.join(map(str, argv))} exited {code}")


def mass_flux_ratio(diag, window):
    t = diag["time"]
    sel = (t >= window[0]) & (t <= window[1])
    f_in = np.polyfit(t[sel], diag["mass_in"][sel], 1)[0]
    f_out = np.polyfit(t[sel], diag["mass_out"][sel], 1)[0]
    return float(f_out / f_in), float(f_in), float(f_out)


def particles_inside(run_dir, elements):
    from solver.io import read_snapshot

    worst, per = 0, []
    for p in sorted((Path(run_dir) / "snapshots").glob("particles_*.h5")):
        s = read_snapshot(p)
        x = s["position"][s["kind"] == 0] if "kind" in s else s["position"]
        n = int((elements.winding_number(x) > 0.5).sum())
        per.append((float(s["time"]), n))
        worst = max(worst, n)
    return worst, per


def startup(diag, L, g):
    """Per unit of t sqrt(g/L): mean and standard deviation of Cw-proportional force_hull_x (N)."""
    t = diag["time"] * math.sqrt(g / L)
    out = []
    for k in range(int(t.max())):
        sel = (t >= k) & (t < k + 1)
        if sel.any() and "force_hull_x" in diag:
            out.append({"t_sqrt_g_over_L": [k, k + 1], "force_x_mean": float(diag["force_hull_x"][sel].mean()),
                        "force_x_std": float(diag["force_hull_x"][sel].std())})
    return out




def _effective_reynolds(rec, U, L):
    """The alpha term's viscosity nu = alpha h c0 / 10 (3D) and U L / nu: the run's effective Reynolds number."""
    sc = rec.get("scene") or {}
    nu = sc.get("artificial_viscosity_m2_s")
    if nu is None:  # a run.json written before the summary quoted it
        alpha = ((rec.get("scene_config") or {}).get("numerics") or {}).get("alpha", 0.0)
        nu = alpha * sc["h"] * sc["c0"] / 10.0
    return {"artificial_viscosity_m2_s": nu, "reynolds_number_artificial": U * L / nu if nu > 0 else None}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", required=True, help="ship scene file, e.g. config/cases/wigley_fn0.316.yaml")
    ap.add_argument("--scale", type=float, default=1.0)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="scene overrides of the run (shipwave run --set), repeatable")
    ap.add_argument("--out", required=True)
    ap.add_argument("--run-dir", default=None, help="an existing completed run of --case at --scale")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--average", type=float, nargs=2, default=None, help="time-mean window (default: the scene's)")
    ap.add_argument("--pattern-window", type=float, nargs=4, default=None, metavar=("X0", "X1", "Y0", "Y1"),
                    help="x and |y| window of the wave-pattern fits (default: the steady region of the run)")
    args = ap.parse_args(argv)
    from shipwave.config import load_scene, parse_override
    from shipwave.extract.run_data import load_run
    from solver.io import write_json_atomic
    from solver.io.diagnostics import read_diagnostics

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cfg = load_scene(args.case, scale=args.scale, overrides=dict(parse_override(s) for s in args.set))
    sets = [a for s in args.set for a in ("--set", s)]
    run_dir = Path(args.run_dir) if args.run_dir else out / "run"
    if args.run_dir is None:
        shipwave_command(["run", args.case, "--out", run_dir, "--scale", args.scale, "--quiet", *sets,
             *(["--threads", args.threads] if args.threads else [])])
    avg = list(args.average or cfg.extract.mean_window or [])
    shipwave_command(["extract", run_dir, "--out", out / "extract", *(["--average", *avg] if avg else [])])
    (out / "reference").mkdir(exist_ok=True)
    shipwave_command(["reference", "--scene", args.case, "--scene-scale", args.scale, *sets, "--out", out / "reference" / "michell.nc"])
    wig = next(b for b in cfg.bodies if b.kind == "wigley")
    L, T = float(wig.param("length", 1.0)), float(wig.param("draft", 0.063))
    fn = cfg.open_boundaries.velocity / math.sqrt(cfg.physics.g * L)
    comps = {"resistance": ["--sim", out / "extract" / "wave_resistance_hull.nc", "--michell",
                            out / "reference" / "michell.nc"],
             "wave-pattern": ["--sim", out / "extract" / "eta_mean_full.nc", "--reference",
                              out / "reference" / "michell.nc"]}
    if args.pattern_window:
        w = args.pattern_window
        comps["wave-pattern"] += ["--x-window", w[0], w[1], "--y-window", w[2], w[3]]
    from shipwave.analysis.hull_profile import PROFILE_FILES  # the Froude numbers with U. Tokyo profiles

    if any(abs(fn - f) < 1e-6 for f in PROFILE_FILES) and abs(float(wig.param("beam", 0.186)) / L - 0.1) < 1e-9:
        comps["hull-profile"] = ["--sim", out / "extract" / "eta_hull.nc"]
    metrics = {"case": cfg.name, "scene": str(args.case), "scale": args.scale, "froude_number": fn,
               "dx": cfg.numerics.dx, "D_over_dx": T / cfg.numerics.dx, "comparisons": {}}
    for kind, a in comps.items():
        shipwave_command(["compare", kind, *a, "--fn", f"{fn:.6g}", "--out", out / "compare" / kind, "--case", cfg.name])
        metrics["comparisons"][kind] = json.loads((out / "compare" / kind / "metrics.json").read_text())
    run = load_run(run_dir)
    rec = run.record
    diag = read_diagnostics(run_dir / "diagnostics.csv")
    window = avg or [0.5 * rec.get("t_end", diag["time"][-1]), diag["time"][-1]]
    ratio, f_in, f_out = mass_flux_ratio(diag, window)
    el, _ = run.bodies()
    worst, per = particles_inside(run_dir, el)
    argv = (rec.get("provenance") or {}).get("argv") or []
    threads = int(argv[argv.index("--threads") + 1]) if "--threads" in argv[:-1] else None
    metrics.update({
        "mean_window": window, "mass_flux_out_over_in": ratio, "mass_flux_in": f_in, "mass_flux_out": f_out,
        "particles_inside_hull_max": worst, "particles_inside_hull_per_snapshot": per,
        "startup": startup(diag, L, cfg.physics.g),
        "n_particles": rec.get("n_particles"), "steps": rec.get("steps"), "wall_time_s": rec.get("wall_time_s"),
        "threads": threads, "core_hours": (rec.get("wall_time_s") or 0) * (threads or 2) / 3600.0,
        "cpu": cpu_model(),
        "run_command": argv, "overrides": ((rec.get("scene_config") or {}).get("provenance") or {}).get("overrides"),
        **_effective_reynolds(rec, fn * math.sqrt(cfg.physics.g * L), L),
    })
    write_json_atomic(out / "metrics.json", metrics)
    summary = {k: [(r["metric"], r["value"]) for r in v["summary"]] for k, v in metrics["comparisons"].items()}
    print(json.dumps({"mass_flux_out_over_in": ratio, "particles_inside_hull_max": worst, **summary}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
